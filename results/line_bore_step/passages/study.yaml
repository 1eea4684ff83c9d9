name: passages
description: the full passages at the line's state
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
- name: f0000_girth_weld
  set:
    weld.height: 0.00130420853 m
    drive.velocity: 1.99966224 m/s
    flow.pressure: 4999904.25 Pa
    solver.end_time: 0.390057428 s
- name: f0001_girth_weld
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 2.00159938 m/s
    flow.pressure: 4999838.69 Pa
    solver.end_time: 0.389728322 s
- name: f0002_girth_weld
  set:
    weld.height: 0.00109834265 m
    drive.velocity: 2.00152541 m/s
    flow.pressure: 4999705.32 Pa
    solver.end_time: 0.389740878 s
- name: f0003_girth_weld
  set:
    weld.height: 0.000995073354 m
    drive.velocity: 2.00036871 m/s
    flow.pressure: 4999595.66 Pa
    solver.end_time: 0.389937331 s
- name: f0004_bore_step
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 2.00022832 m/s
    flow.pressure: 4999599.61 Pa
    solver.end_time: 0.389961189 s
- name: f0005_girth_weld
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 1.9393848 m/s
    flow.pressure: 4998412.86 Pa
    solver.end_time: 0.400626653 s
- name: f0006_girth_weld
  set:
    weld.height: 0.00121430875 m
    disc.interference: 0.0013 m
    drive.velocity: 1.96527569 m/s
    flow.pressure: 4999900.48 Pa
    solver.end_time: 0.396007434 s
- name: f0007_girth_weld
  set:
    weld.height: 0.000526741843 m
    disc.interference: 0.0013 m
    drive.velocity: 2.00969724 m/s
    flow.pressure: 4999541.64 Pa
    solver.end_time: 0.388359424 s
- name: f0008_girth_weld
  set:
    weld.height: 0.00138596929 m
    disc.interference: 0.0013 m
    drive.velocity: 2.01082408 m/s
    flow.pressure: 4999127.92 Pa
    solver.end_time: 0.388169812 s
