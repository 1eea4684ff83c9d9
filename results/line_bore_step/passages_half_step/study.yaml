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
- name: f0008_girth_weld
  set:
    weld.height: 0.00138596929 m
    disc.interference: 0.0013 m
    drive.velocity: 2.01088684 m/s
    flow.pressure: 4999126.68 Pa
    solver.end_time: 0.388159257 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0005_girth_weld
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 1.93938473 m/s
    flow.pressure: 4998412.87 Pa
    solver.end_time: 0.400626665 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
- name: f0004_bore_step
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 2.00022867 m/s
    flow.pressure: 4999599.63 Pa
    solver.end_time: 0.38996113 s
    solver.step: 6.25e-06 s
    solver.coarse_step: 0.0001 s
