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
    drive.velocity: 1.99982851 m/s
    flow.pressure: 1999917.67 Pa
    solver.end_time: 0.390029156 s
- name: f0003_girth_weld
  set:
    weld.height: 0.000995073354 m
    drive.velocity: 1.99895048 m/s
    flow.pressure: 1999832.88 Pa
    solver.end_time: 0.390178512 s
- name: f0004_girth_weld
  set:
    weld.height: 0.00139887799 m
    drive.velocity: 1.99995943 m/s
    flow.pressure: 1999784.69 Pa
    solver.end_time: 0.390006897 s
- name: f0009_girth_weld
  set:
    weld.height: 0.00111335205 m
    drive.velocity: 2.0009625 m/s
    flow.pressure: 1999555.99 Pa
    solver.end_time: 0.389836453 s
- name: f0013_girth_weld
  set:
    weld.height: 0.00130666638 m
    drive.velocity: 2.00165548 m/s
    flow.pressure: 1999375.81 Pa
    solver.end_time: 0.389718801 s
- name: f0016_girth_weld
  set:
    weld.height: 0.00159893143 m
    drive.velocity: 2.00113504 m/s
    flow.pressure: 1999251.59 Pa
    solver.end_time: 0.389807153 s
- name: f0018_girth_weld
  set:
    weld.height: 0.000746955923 m
    drive.velocity: 2.00089929 m/s
    flow.pressure: 1999163.75 Pa
    solver.end_time: 0.389847189 s
- name: f0019_girth_weld
  set:
    weld.height: 0.00139161818 m
    drive.velocity: 2.00050261 m/s
    flow.pressure: 1999119.52 Pa
    solver.end_time: 0.389914577 s
- name: f0027_girth_weld
  set:
    weld.height: 0.000841924179 m
    drive.velocity: 1.9998756 m/s
    flow.pressure: 1998774.61 Pa
    solver.end_time: 0.390021149 s
- name: f0028_girth_weld
  set:
    weld.height: 0.00141205461 m
    drive.velocity: 2.00034121 m/s
    flow.pressure: 1998728.8 Pa
    solver.end_time: 0.389942004 s
- name: f0029_girth_weld
  set:
    weld.height: 0.00144515403 m
    drive.velocity: 2.000686 m/s
    flow.pressure: 1998681.99 Pa
    solver.end_time: 0.38988342 s
- name: f0030_girth_weld
  set:
    weld.height: 0.000976921561 m
    drive.velocity: 2.00052778 m/s
    flow.pressure: 1998638.52 Pa
    solver.end_time: 0.389910301 s
- name: f0033_dent
  set:
    weld.height: 1e-05 m
    weld.length: 0.15 m
    weld.hilo_height: 0.003 m
    weld.hilo_start: 2.14159265 rad
    weld.hilo_end: 4.14159265 rad
    weld.hilo_ramp: 0.5 rad
    drive.velocity: 2.00131681 m/s
    flow.pressure: 1998515.39 Pa
    solver.end_time: 0.389776289 s
- name: f0036_girth_weld
  set:
    weld.height: 0.00105536866 m
    drive.velocity: 2.00071067 m/s
    flow.pressure: 1998418.73 Pa
    solver.end_time: 0.389879229 s
- name: f0046_girth_weld
  set:
    weld.height: 0.00106426551 m
    drive.velocity: 2.00167654 m/s
    flow.pressure: 1997971.3 Pa
    solver.end_time: 0.389715227 s
- name: f0054_girth_weld
  set:
    weld.height: 0.00141873055 m
    drive.velocity: 2.00880933 m/s
    flow.pressure: 1997630.5 Pa
    solver.end_time: 0.388508982 s
- name: f0055_girth_weld
  set:
    weld.height: 0.00133360416 m
    drive.velocity: 1.99895603 m/s
    flow.pressure: 1997575.38 Pa
    solver.end_time: 0.390177567 s
- name: f0060_girth_weld
  set:
    weld.height: 0.00120707478 m
    drive.velocity: 2.00211773 m/s
    flow.pressure: 1997360.47 Pa
    solver.end_time: 0.389640367 s
- name: f0061_girth_weld
  set:
    weld.height: 0.00132012481 m
    drive.velocity: 2.00250763 m/s
    flow.pressure: 1997316.13 Pa
    solver.end_time: 0.389574237 s
- name: f0063_girth_weld
  set:
    weld.height: 0.00115620468 m
    drive.velocity: 2.00222376 m/s
    flow.pressure: 1997223.34 Pa
    solver.end_time: 0.38962238 s
- name: f0064_girth_weld
  set:
    weld.height: 0.00117556276 m
    drive.velocity: 2.00102819 m/s
    flow.pressure: 1997173.2 Pa
    solver.end_time: 0.389825297 s
- name: f0067_girth_weld
  set:
    weld.height: 0.00101646692 m
    drive.velocity: 1.99977667 m/s
    flow.pressure: 1997037.02 Pa
    solver.end_time: 0.390037971 s
- name: f0068_girth_weld
  set:
    weld.height: 0.000967305565 m
    drive.velocity: 2.00106589 m/s
    flow.pressure: 1997000.55 Pa
    solver.end_time: 0.389818896 s
- name: f0072_girth_weld
  set:
    weld.height: 0.000901638387 m
    drive.velocity: 2.00193892 m/s
    flow.pressure: 1996824.81 Pa
    solver.end_time: 0.389670704 s
