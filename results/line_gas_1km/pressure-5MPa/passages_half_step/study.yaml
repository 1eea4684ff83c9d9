name: passages_half_step
description: the step check of the largest passages
parameters: paper
set:
  drive.mode: flow
  flow.medium: natural_gas
  drive.velocity: 2 m/s
  solver.type: generalized_alpha
  solver.spectral_radius: 0.8
  solver.window_margin: 20 ms
  flow.pressure: 5 MPa
cases:
- name: f0016_girth_weld
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2.00067014 m/s
    flow.pressure: 4998220.73 Pa
    solver.end_time: 0.389886115 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0029_girth_weld
  set:
    weld.height: 0.00144515403 m
    drive.velocity: 2.00087798 m/s
    flow.pressure: 4996858.36 Pa
    solver.end_time: 0.389850809 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
