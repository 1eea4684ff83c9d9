# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_table2
description: 'The paper set with the tip contact stiffness, the rod mass and the (mirrored) disc positions calibrated to the
  modal frequencies of Table 2 (linearised at the preloaded equilibrium, pig_exudyn.simulate.linearise). Base set: paper;
  fitted: contact.stiffness, disc.rod_mass, disc.front_position.'
base: paper
parameters:
  body:
    com_offset:
      value: 0 mm
      source: fixed for the calibration (studies/calibrate_table2.yaml)
  contact:
    stiffness:
      value: 38656 N/m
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
      value: 0.0932214 m
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [0.06 m, 0.099 m],
        start 0.08 m
    rear_position:
      value: -0.0932214 m
      source: linked to the calibrated disc.front_position (x -1)
calibration:
  calibration_file: studies/calibrate_table2.yaml
  base_parameter_set: paper
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target (by magnitude for a negative
    target)
  status: '1: `gtol` termination condition is satisfied.'
  evaluations: 33
  wall_time_s: 105.96
  weighted_rms_relative_residual: 0.02442348300775688
  tolerance: 0.25
  parameters:
  - key: contact.stiffness
    unit: N/m
    start: 100000.0
    min: 10000.0
    max: 1000000.0
    fitted: 38656.04275672056
    links: null
    at_bound: false
  - key: disc.rod_mass
    unit: kg
    start: 0.005
    min: 0.0005
    max: 0.02
    fitted: 0.000733312242193076
    links: null
    at_bound: false
  - key: disc.front_position
    unit: m
    start: 0.08
    min: 0.06
    max: 0.099
    fitted: 0.09322139380537965
    links:
      disc.rear_position: -1.0
    at_bound: false
  targets:
  - name: table2_mode3
    kind: frequency
    role: reported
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
    paper: null
    case: null
    model_start: 47.95633198104381
    model_fitted: 39.573567941002715
    residual_start: 16.43866617492502
    residual_fitted: 13.390388342182804
    within_tolerance: false
  - name: table2_mode4
    kind: frequency
    role: fitted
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
    paper: null
    case: null
    model_start: 47.95633198104381
    model_fitted: 39.573567941002715
    residual_start: 0.24400342363278377
    residual_fitted: 0.026551697561678793
    within_tolerance: true
  - name: table2_mode5
    kind: frequency
    role: fitted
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
    paper: null
    case: null
    model_start: 48.05113445194773
    model_fitted: 39.637854658578945
    residual_start: 0.1785904942837314
    residual_fitted: -0.027769078769218983
    within_tolerance: true
  - name: table2_mode6
    kind: frequency
    role: fitted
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
    paper: null
    case: null
    model_start: 67.36692799850222
    model_fitted: 65.24502218770385
    residual_start: 0.06006180957517267
    residual_fitted: 0.026672261018156663
    within_tolerance: true
  - name: table2_mode7
    kind: frequency
    role: fitted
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
    paper: null
    case: null
    model_start: 67.45716523879774
    model_fitted: 65.3538258133796
    residual_start: 0.0030805239969924503
    residual_fitted: -0.028195898685805194
    within_tolerance: true
  - name: table2_mode8
    kind: frequency
    role: fitted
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
    paper: null
    case: null
    model_start: 187.46001876117572
    model_fitted: 470.1578183295906
    residual_start: -0.6012846291450236
    residual_fitted: -4.640272267767414e-06
    within_tolerance: true
  held_out: []
  sensitivity:
    definition: d ln(model value) / d ln(parameter) at the fitted point (forward differences)
    parameters:
    - contact.stiffness
    - disc.rod_mass
    - disc.front_position
    rows:
      table2_mode3:
      - 0.297076
      - -0.00146
      - 0.001254
      table2_mode4:
      - 0.297076
      - -0.00146
      - 0.001254
      table2_mode5:
      - 0.298496
      - -0.001439
      - 0.00087
      table2_mode6:
      - 0.300731
      - -0.005178
      - 0.950219
      table2_mode7:
      - 0.301955
      - -0.00514
      - 0.950066
      table2_mode8:
      - -0.054099
      - -0.441224
      - 0.005203
