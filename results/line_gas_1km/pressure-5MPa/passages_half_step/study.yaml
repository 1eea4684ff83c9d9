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
    drive.velocity: 2.00067002 m/s
    flow.pressure: 4998220.73 Pa
    solver.end_time: 0.389886135 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0029_girth_weld
  set:
    weld.height: 0.00144515403 m
    drive.velocity: 2.000878 m/s
    flow.pressure: 4996858.36 Pa
    solver.end_time: 0.389850806 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0033_dent
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 2.00122397 m/s
    flow.pressure: 4996463.92 Pa
    solver.end_time: 0.389792053 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
