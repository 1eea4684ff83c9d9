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
    drive.velocity: 2.00159536 m/s
    flow.pressure: 4999838.62 Pa
    solver.end_time: 0.389729004 s
- name: f0002_girth_weld
  set:
    weld.height: 0.00109834265 m
    drive.velocity: 2.0015235 m/s
    flow.pressure: 4999705.34 Pa
    solver.end_time: 0.389741202 s
- name: f0003_girth_weld
  set:
    weld.height: 0.000995073354 m
    drive.velocity: 2.00036889 m/s
    flow.pressure: 4999595.67 Pa
    solver.end_time: 0.389937301 s
- name: f0004_bore_step
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 2.00022867 m/s
    flow.pressure: 4999599.63 Pa
    solver.end_time: 0.38996113 s
- name: f0005_girth_weld
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 1.93938473 m/s
    flow.pressure: 4998412.87 Pa
    solver.end_time: 0.400626665 s
- name: f0006_girth_weld
  set:
    weld.height: 0.00121430875 m
    disc.interference: 0.0013 m
    drive.velocity: 1.96537528 m/s
    flow.pressure: 4999895.54 Pa
    solver.end_time: 0.395989902 s
- name: f0007_girth_weld
  set:
    weld.height: 0.000526741843 m
    disc.interference: 0.0013 m
    drive.velocity: 2.00970223 m/s
    flow.pressure: 4999540.8 Pa
    solver.end_time: 0.388358583 s
- name: f0008_girth_weld
  set:
    weld.height: 0.00138596929 m
    disc.interference: 0.0013 m
    drive.velocity: 2.01088684 m/s
    flow.pressure: 4999126.68 Pa
    solver.end_time: 0.388159257 s
