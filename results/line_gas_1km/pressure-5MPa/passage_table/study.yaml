name: passage_table
description: the line's passage table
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
- name: weld_499um_v1
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 1 m/s
    solver.end_time: 0.73 s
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
- name: weld_499um_v3
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 3 m/s
    solver.end_time: 0.276666667 s
- name: weld_1049um_v1
  set:
    weld.height: 0.00104878729 m
    drive.velocity: 1 m/s
    solver.end_time: 0.73 s
- name: weld_1049um_v1.5
  set:
    weld.height: 0.00104878729 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_1049um_v2
  set:
    weld.height: 0.00104878729 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_1049um_v2.5
  set:
    weld.height: 0.00104878729 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_1049um_v3
  set:
    weld.height: 0.00104878729 m
    drive.velocity: 3 m/s
    solver.end_time: 0.276666667 s
- name: weld_1599um_v1
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 1 m/s
    solver.end_time: 0.73 s
- name: weld_1599um_v1.5
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: weld_1599um_v2
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: weld_1599um_v2.5
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: weld_1599um_v3
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 3 m/s
    solver.end_time: 0.276666667 s
- name: dent_0033_v1
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 1 m/s
    solver.end_time: 0.73 s
- name: dent_0033_v1.5
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 1.5 m/s
    solver.end_time: 0.503333333 s
- name: dent_0033_v2
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 2 m/s
    solver.end_time: 0.39 s
- name: dent_0033_v2.5
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 2.5 m/s
    solver.end_time: 0.322 s
- name: dent_0033_v3
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 3 m/s
    solver.end_time: 0.276666667 s
