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
- name: f0004_girth_weld
  set:
    weld.height: 0.00139887799 m
    drive.velocity: 2.00015715 m/s
    flow.pressure: 4999495.47 Pa
    solver.end_time: 0.389973286 s
- name: f0005_girth_weld
  set:
    weld.height: 0.00121430875 m
    drive.velocity: 1.99919873 m/s
    flow.pressure: 4999428.17 Pa
    solver.end_time: 0.39013627 s
- name: f0006_girth_weld
  set:
    weld.height: 0.000526741843 m
    drive.velocity: 2.00005444 m/s
    flow.pressure: 4999286.05 Pa
    solver.end_time: 0.389990746 s
- name: f0007_girth_weld
  set:
    weld.height: 0.00138596929 m
    drive.velocity: 1.99994189 m/s
    flow.pressure: 4999178.05 Pa
    solver.end_time: 0.390009879 s
