name: passages
description: the full passages at the line's state
parameters: paper
set:
  drive.mode: flow
  flow.medium: natural_gas
  drive.velocity: 2 m/s
  solver.type: generalized_alpha
  solver.spectral_radius: 0.8
  solver.window_margin: 20 ms
  flow.pressure: 2 MPa
cases:
- name: f0001_girth_weld
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 1.9998288 m/s
    flow.pressure: 1999917.66 Pa
    solver.end_time: 0.390029106 s
- name: f0003_girth_weld
  set:
    weld.height: 0.000995073354 m
    drive.velocity: 1.99894888 m/s
    flow.pressure: 1999832.89 Pa
    solver.end_time: 0.390178784 s
- name: f0004_girth_weld
  set:
    weld.height: 0.00139887799 m
    drive.velocity: 1.99995961 m/s
    flow.pressure: 1999784.69 Pa
    solver.end_time: 0.390006866 s
- name: f0009_girth_weld
  set:
    weld.height: 0.00111335205 m
    drive.velocity: 2.00096166 m/s
    flow.pressure: 1999556 Pa
    solver.end_time: 0.389836597 s
- name: f0013_girth_weld
  set:
    weld.height: 0.00130666638 m
    drive.velocity: 2.0016545 m/s
    flow.pressure: 1999375.82 Pa
    solver.end_time: 0.389718968 s
- name: f0016_girth_weld
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2.00113512 m/s
    flow.pressure: 1999251.59 Pa
    solver.end_time: 0.389807139 s
- name: f0018_girth_weld
  set:
    weld.height: 0.000746955923 m
    drive.velocity: 2.00089953 m/s
    flow.pressure: 1999163.75 Pa
    solver.end_time: 0.389847148 s
- name: f0019_girth_weld
  set:
    weld.height: 0.00139161818 m
    drive.velocity: 2.00050279 m/s
    flow.pressure: 1999119.51 Pa
    solver.end_time: 0.389914547 s
- name: f0027_girth_weld
  set:
    weld.height: 0.000841924179 m
    drive.velocity: 1.99987537 m/s
    flow.pressure: 1998774.61 Pa
    solver.end_time: 0.390021188 s
- name: f0028_girth_weld
  set:
    weld.height: 0.00141205461 m
    drive.velocity: 2.00034287 m/s
    flow.pressure: 1998728.81 Pa
    solver.end_time: 0.389941722 s
- name: f0029_girth_weld
  set:
    weld.height: 0.00144515403 m
    drive.velocity: 2.00068581 m/s
    flow.pressure: 1998681.99 Pa
    solver.end_time: 0.389883453 s
- name: f0030_girth_weld
  set:
    weld.height: 0.000976921561 m
    drive.velocity: 2.00052772 m/s
    flow.pressure: 1998638.52 Pa
    solver.end_time: 0.389910311 s
- name: f0033_dent
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 2.00131662 m/s
    flow.pressure: 1998515.39 Pa
    solver.end_time: 0.389776322 s
- name: f0036_girth_weld
  set:
    weld.height: 0.00105536866 m
    drive.velocity: 2.00071056 m/s
    flow.pressure: 1998418.73 Pa
    solver.end_time: 0.389879248 s
- name: f0046_girth_weld
  set:
    weld.height: 0.00106426551 m
    drive.velocity: 2.00167652 m/s
    flow.pressure: 1997971.31 Pa
    solver.end_time: 0.38971523 s
- name: f0054_girth_weld
  set:
    weld.height: 0.00141873055 m
    drive.velocity: 2.00880902 m/s
    flow.pressure: 1997630.5 Pa
    solver.end_time: 0.388509034 s
- name: f0055_girth_weld
  set:
    weld.height: 0.00133360416 m
    drive.velocity: 1.99895584 m/s
    flow.pressure: 1997575.38 Pa
    solver.end_time: 0.390177599 s
- name: f0060_girth_weld
  set:
    weld.height: 0.00120707478 m
    drive.velocity: 2.00212907 m/s
    flow.pressure: 1997360.43 Pa
    solver.end_time: 0.389638443 s
- name: f0061_girth_weld
  set:
    weld.height: 0.00132012481 m
    drive.velocity: 2.00250485 m/s
    flow.pressure: 1997316.1 Pa
    solver.end_time: 0.389574708 s
- name: f0063_girth_weld
  set:
    weld.height: 0.00115620468 m
    drive.velocity: 2.00222306 m/s
    flow.pressure: 1997223.34 Pa
    solver.end_time: 0.389622499 s
- name: f0064_girth_weld
  set:
    weld.height: 0.00117556276 m
    drive.velocity: 2.00105268 m/s
    flow.pressure: 1997173.41 Pa
    solver.end_time: 0.389821139 s
- name: f0067_girth_weld
  set:
    weld.height: 0.00101646692 m
    drive.velocity: 1.99978014 m/s
    flow.pressure: 1997037.01 Pa
    solver.end_time: 0.39003738 s
- name: f0068_girth_weld
  set:
    weld.height: 0.000967305565 m
    drive.velocity: 2.00106618 m/s
    flow.pressure: 1997000.55 Pa
    solver.end_time: 0.389818847 s
- name: f0072_girth_weld
  set:
    weld.height: 0.000901638387 m
    drive.velocity: 2.00194054 m/s
    flow.pressure: 1996824.82 Pa
    solver.end_time: 0.389670429 s
