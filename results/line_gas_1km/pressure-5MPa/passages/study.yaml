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
  flow.pressure: 5 MPa
cases:
- name: f0001_girth_weld
  set:
    weld.height: 0.000498643153 m
    drive.velocity: 2.00002446 m/s
    flow.pressure: 4999802.99 Pa
    solver.end_time: 0.389995841 s
- name: f0003_girth_weld
  set:
    weld.height: 0.000995073354 m
    drive.velocity: 1.99980747 m/s
    flow.pressure: 4999595.89 Pa
    solver.end_time: 0.390032734 s
- name: f0004_girth_weld
  set:
    weld.height: 0.00139887799 m
    drive.velocity: 2.00012228 m/s
    flow.pressure: 4999486.03 Pa
    solver.end_time: 0.389979213 s
- name: f0009_girth_weld
  set:
    weld.height: 0.00111335205 m
    drive.velocity: 2.00069414 m/s
    flow.pressure: 4998950.11 Pa
    solver.end_time: 0.389882038 s
- name: f0013_girth_weld
  set:
    weld.height: 0.00130666638 m
    drive.velocity: 2.00109998 m/s
    flow.pressure: 4998528.09 Pa
    solver.end_time: 0.389813106 s
- name: f0016_girth_weld
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2.00067002 m/s
    flow.pressure: 4998220.73 Pa
    solver.end_time: 0.389886135 s
- name: f0018_girth_weld
  set:
    weld.height: 0.000746955923 m
    drive.velocity: 2.0006157 m/s
    flow.pressure: 4998009.64 Pa
    solver.end_time: 0.389895363 s
- name: f0019_girth_weld
  set:
    weld.height: 0.00139161818 m
    drive.velocity: 2.00050959 m/s
    flow.pressure: 4997903.84 Pa
    solver.end_time: 0.389913391 s
- name: f0027_girth_weld
  set:
    weld.height: 0.000841924179 m
    drive.velocity: 2.00049003 m/s
    flow.pressure: 4997073.63 Pa
    solver.end_time: 0.389916716 s
- name: f0028_girth_weld
  set:
    weld.height: 0.00141205461 m
    drive.velocity: 2.00073409 m/s
    flow.pressure: 4996965.76 Pa
    solver.end_time: 0.389875251 s
- name: f0029_girth_weld
  set:
    weld.height: 0.00144515403 m
    drive.velocity: 2.000878 m/s
    flow.pressure: 4996858.36 Pa
    solver.end_time: 0.389850806 s
- name: f0030_girth_weld
  set:
    weld.height: 0.000976921561 m
    drive.velocity: 2.00085705 m/s
    flow.pressure: 4996754.05 Pa
    solver.end_time: 0.389854364 s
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
- name: f0036_girth_weld
  set:
    weld.height: 0.00105536866 m
    drive.velocity: 2.00088492 m/s
    flow.pressure: 4996231.04 Pa
    solver.end_time: 0.38984963 s
- name: f0046_girth_weld
  set:
    weld.height: 0.00106426551 m
    drive.velocity: 2.00142237 m/s
    flow.pressure: 4995173.67 Pa
    solver.end_time: 0.389758369 s
- name: f0054_girth_weld
  set:
    weld.height: 0.00141873055 m
    drive.velocity: 2.00451648 m/s
    flow.pressure: 4994347.15 Pa
    solver.end_time: 0.389233928 s
- name: f0055_girth_weld
  set:
    weld.height: 0.00133360416 m
    drive.velocity: 2.00057101 m/s
    flow.pressure: 4994231.69 Pa
    solver.end_time: 0.389902955 s
- name: f0060_girth_weld
  set:
    weld.height: 0.00120707478 m
    drive.velocity: 2.00196759 m/s
    flow.pressure: 4993710.34 Pa
    solver.end_time: 0.389665839 s
- name: f0061_girth_weld
  set:
    weld.height: 0.00132012481 m
    drive.velocity: 2.00219875 m/s
    flow.pressure: 4993605.3 Pa
    solver.end_time: 0.389626623 s
- name: f0063_girth_weld
  set:
    weld.height: 0.00115620468 m
    drive.velocity: 2.00208025 m/s
    flow.pressure: 4993388.84 Pa
    solver.end_time: 0.389646725 s
- name: f0064_girth_weld
  set:
    weld.height: 0.00117556276 m
    drive.velocity: 2.00174744 m/s
    flow.pressure: 4993280.54 Pa
    solver.end_time: 0.389703194 s
- name: f0067_girth_weld
  set:
    weld.height: 0.00101646692 m
    drive.velocity: 2.00115438 m/s
    flow.pressure: 4992958.27 Pa
    solver.end_time: 0.389803868 s
- name: f0068_girth_weld
  set:
    weld.height: 0.000967305565 m
    drive.velocity: 2.0016107 m/s
    flow.pressure: 4992861.82 Pa
    solver.end_time: 0.389726401 s
- name: f0072_girth_weld
  set:
    weld.height: 0.000901638387 m
    drive.velocity: 2.00206293 m/s
    flow.pressure: 4992442.13 Pa
    solver.end_time: 0.389649663 s
