# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_table2
description: 'The paper set with the tip contact stiffness, the rod mass and the (mirrored) disc positions calibrated to the
  modal frequencies of Table 2 (linearised at the preloaded equilibrium, pig_exudyn.modes). Base set: paper; fitted: contact.stiffness,
  disc.rod_mass, disc.front_position.'
base: paper
parameters:
  body:
    com_offset:
      value: 0 mm
      source: fixed for the calibration (studies/calibrate_table2.yaml)
  contact:
    stiffness:
      value: 38655.9 N/m
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [10000 N/m, 1e+06
        N/m], start 100000 N/m
  disc:
    rod_mass:
      value: 0.000733312 kg
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [0.0005 kg, 0.02
        kg], start 0.005 kg
    front_position:
      value: 0.0932216 m
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [0.06 m, 0.099 m],
        start 0.08 m
    rear_position:
      value: -0.0932216 m
      source: linked to the calibrated disc.front_position (x -1)
calibration:
  calibration_file: studies/calibrate_table2.yaml
  base_parameter_set: paper
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target
  status: '1: `gtol` termination condition is satisfied.'
  evaluations: 32
  wall_time_s: 29.04
  weighted_rms_relative_residual: 0.02442348986525894
  parameters:
  - key: contact.stiffness
    unit: N/m
    start: 100000.0
    min: 10000.0
    max: 1000000.0
    fitted: 38655.93580297702
    links: null
    at_bound: false
  - key: disc.rod_mass
    unit: kg
    start: 0.005
    min: 0.0005
    max: 0.02
    fitted: 0.0007333122721756999
    links: null
    at_bound: false
  - key: disc.front_position
    unit: m
    start: 0.08
    min: 0.06
    max: 0.099
    fitted: 0.0932215589309155
    links:
      disc.rear_position: -1.0
    at_bound: false
  targets:
  - name: table2_mode3
    kind: frequency
    target: 2.75
    unit: Hz
    weight: 0.0
    source: Table 2, 3rd mode
    note: no counterpart in the model (compared with its lowest elastic mode); not fitted
    selector:
      modes:
      - elastic
      rank: 1
    metric: null
    case: null
    model_start: 47.95633276579212
    model_fitted: 39.57353530541772
    residual_start: 16.438666460288044
    residual_fitted: 13.390376474697353
  - name: table2_mode4
    kind: frequency
    target: 38.55
    unit: Hz
    weight: 1.0
    source: Table 2, 4th mode
    note: ''
    selector:
      modes:
      - heave
      - lateral
      rank: 1
    metric: null
    case: null
    model_start: 47.95633276579212
    model_fitted: 39.57353530541772
    residual_start: 0.24400344398941953
    residual_fitted: 0.026550850983598547
  - name: table2_mode5
    kind: frequency
    target: 40.77
    unit: Hz
    weight: 1.0
    source: Table 2, 5th mode
    note: ''
    selector:
      modes:
      - heave
      - lateral
      rank: 2
    metric: null
    case: null
    model_start: 48.05113565173398
    model_fitted: 39.63782121816193
    residual_start: 0.1785905237118954
    residual_fitted: -0.027769898990386833
  - name: table2_mode6
    kind: frequency
    target: 63.55
    unit: Hz
    weight: 1.0
    source: Table 2, 6th mode
    note: ''
    selector:
      modes:
      - pitch
      - yaw
      rank: 1
    metric: null
    case: null
    model_start: 67.36692780414249
    model_fitted: 65.2450771775423
    residual_start: 0.06006180651679771
    residual_fitted: 0.026673126318525604
  - name: table2_mode7
    kind: frequency
    target: 67.25
    unit: Hz
    weight: 1.0
    source: Table 2, 7th mode
    note: ''
    selector:
      modes:
      - pitch
      - yaw
      rank: 2
    metric: null
    case: null
    model_start: 67.45716834727648
    model_fitted: 65.35387957710975
    residual_start: 0.0030805702197245935
    residual_fitted: -0.028195099225133812
  - name: table2_mode8
    kind: frequency
    target: 470.16
    unit: Hz
    weight: 1.0
    source: Table 2, 8th mode
    note: ''
    selector:
      modes:
      - disc
      rank: 1
    metric: null
    case: null
    model_start: 187.46001581121484
    model_fitted: 470.15788776608747
    residual_start: -0.6012846354194
    residual_fitted: -4.492585316818613e-06
  sensitivity:
    definition: d ln(model value) / d ln(parameter) at the fitted point (forward differences)
    parameters:
    - contact.stiffness
    - disc.rod_mass
    - disc.front_position
    rows:
      table2_mode3:
      - 0.297076
      - -0.001459
      - 0.001255
      table2_mode4:
      - 0.297076
      - -0.001459
      - 0.001255
      table2_mode5:
      - 0.298499
      - -0.001437
      - 0.000872
      table2_mode6:
      - 0.300732
      - -0.005176
      - 0.950218
      table2_mode7:
      - 0.301958
      - -0.005139
      - 0.950068
      table2_mode8:
      - -0.0541
      - -0.441225
      - 0.005203
