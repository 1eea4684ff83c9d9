name: passages_half_step
description: the step check of the largest passages
parameters: paper
set:
  drive.mode: flow
  flow.medium: natural_gas
  flow.pressure: 5 MPa
  drive.velocity: 2 m/s
  solver.type: generalized_alpha
  solver.spectral_radius: 0.8
  solver.window_margin: 20 ms
cases:
- name: f0004_girth_weld
  set:
    weld.height: 0.00139887799 m
    drive.velocity: 2.00015715 m/s
    flow.pressure: 4999495.47 Pa
    solver.end_time: 0.389973286 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0007_girth_weld
  set:
    weld.height: 0.00138596929 m
    drive.velocity: 1.99994189 m/s
    flow.pressure: 4999178.05 Pa
    solver.end_time: 0.390009879 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
