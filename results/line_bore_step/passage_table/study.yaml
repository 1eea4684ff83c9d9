name: passage_table
description: the line's passage table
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
- name: weld_499um_v1.5
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_499um_v2
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_499um_v2.5
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_901um_v1.5
  set:
    weld.height: 0.000901425842 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_901um_v2
  set:
    weld.height: 0.000901425842 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_901um_v2.5
  set:
    weld.height: 0.000901425842 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_1304um_v1.5
  set:
    weld.height: 0.00130420853 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_1304um_v2
  set:
    weld.height: 0.00130420853 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_1304um_v2.5
  set:
    weld.height: 0.00130420853 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_527um_in1300um_v1.5
  set:
    weld.height: 0.000526741843 m
    disc.interference: 0.0013 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_527um_in1300um_v2
  set:
    weld.height: 0.000526741843 m
    disc.interference: 0.0013 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_527um_in1300um_v2.5
  set:
    weld.height: 0.000526741843 m
    disc.interference: 0.0013 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_963um_in1300um_v1.5
  set:
    weld.height: 0.000962809915 m
    disc.interference: 0.0013 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_963um_in1300um_v2
  set:
    weld.height: 0.000962809915 m
    disc.interference: 0.0013 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_963um_in1300um_v2.5
  set:
    weld.height: 0.000962809915 m
    disc.interference: 0.0013 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_1399um_in1300um_v1.5
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_1399um_in1300um_v2
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_1399um_in1300um_v2.5
  set:
    weld.height: 0.00139887799 m
    disc.interference: 0.0013 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: step_0004_v1.5
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: step_0004_v2
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: step_0004_v2.5
  set:
    weld.height: 0 m
    pipe.step: -0.0008 m
    pipe.step_position: 0.5 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
