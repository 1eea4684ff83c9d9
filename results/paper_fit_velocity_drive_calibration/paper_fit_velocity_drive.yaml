# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_fit_velocity_drive
description: 'paper_table2 with the velocity drive''s gain, the contact stiffness and damping and the rod length fitted to
  the peaks of Sec. 5.1 at 1.5 and 3.5 m/s and to Table 2. Base set: paper_table2; fitted: drive.gain_velocity, contact.damping,
  disc.rod_length, contact.stiffness.'
base: paper_table2
parameters:
  drive:
    mode:
      value: velocity
      source: fixed for the calibration (studies/calibrate_paper_fit_velocity_drive.yaml)
    gain_position:
      value: 2e5 N/m
      source: fixed for the calibration (studies/calibrate_paper_fit_velocity_drive.yaml)
    gain_velocity:
      value: 1470.26 N*s/m
      source: calibrated (studies/calibrate_paper_fit_velocity_drive.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 23.13 %; bounds [1000 N*s/m, 50000 N*s/m], start 20000 N*s/m
  solver:
    end_time:
      value: 1 s
      source: fixed for the calibration (studies/calibrate_paper_fit_velocity_drive.yaml)
  output:
    energy:
      value: false
      source: fixed for the calibration (studies/calibrate_paper_fit_velocity_drive.yaml)
  contact:
    damping:
      value: 81.0553 N*s/m
      source: calibrated (studies/calibrate_paper_fit_velocity_drive.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 23.13 %; bounds [5 N*s/m, 300 N*s/m], start 30 N*s/m
    stiffness:
      value: 40186.7 N/m
      source: calibrated (studies/calibrate_paper_fit_velocity_drive.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 23.13 %; bounds [20000 N/m, 1e+06 N/m], start 38656 N/m
  disc:
    rod_length:
      value: 0.0128155 m
      source: calibrated (studies/calibrate_paper_fit_velocity_drive.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 23.13 %; bounds [0.012 m, 0.022 m], start 0.02 m
calibration:
  calibration_file: studies/calibrate_paper_fit_velocity_drive.yaml
  base_parameter_set: paper_table2
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target (by magnitude for a negative
    target)
  status: '3: `xtol` termination condition is satisfied.'
  evaluations: 31
  wall_time_s: 215.63
  weighted_rms_relative_residual: 0.23128052297734036
  tolerance: 0.25
  parameters:
  - key: drive.gain_velocity
    unit: N*s/m
    start: 20000.0
    min: 1000.0
    max: 50000.0
    fitted: 1470.2603337843236
    links: null
    at_bound: false
  - key: contact.damping
    unit: N*s/m
    start: 30.0
    min: 5.0
    max: 300.0
    fitted: 81.05530695240887
    links: null
    at_bound: false
  - key: disc.rod_length
    unit: m
    start: 0.02
    min: 0.012
    max: 0.022
    fitted: 0.012815501706806145
    links: null
    at_bound: false
  - key: contact.stiffness
    unit: N/m
    start: 38656.0
    min: 20000.0
    max: 1000000.0
    fitted: 40186.67213938093
    links: null
    at_bound: false
  targets:
  - name: axial_peak_v1.5
    kind: paper
    role: fitted
    target: 9.09
    unit: g
    weight: 1.0
    source: Sec. 5.1 (1), Fig. 6a
    note: ''
    selector: null
    metric: null
    paper:
      id: axial_peak_v1.5
      quantity: axial_com
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 1.9313948893730235
    model_fitted: 5.716863408062389
    residual_start: -0.7875253147004375
    residual_fitted: -0.37108213332646983
    within_tolerance: false
  - name: axial_peak_v3.5
    kind: paper
    role: fitted
    target: 20.06
    unit: g
    weight: 1.0
    source: Sec. 5.1 (1), Fig. 6g
    note: ''
    selector: null
    metric: null
    paper:
      id: axial_peak_v3.5
      quantity: axial_com
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 3.5 m/s
      body.com_offset: 0 mm
    model_start: 2.2382358553021446
    model_fitted: 7.997500406985619
    residual_start: -0.8884229384196339
    residual_fitted: -0.6013210166009163
    within_tolerance: false
  - name: vertical_max_front_v1.5
    kind: paper
    role: fitted
    target: 6.06
    unit: g
    weight: 1.0
    source: Sec. 5.1 (3), Fig. 8a
    note: ''
    selector: null
    metric: null
    paper:
      id: vertical_max_front_v1.5
      quantity: vertical_com
      measure: max
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 3.0342250668782316
    model_fitted: 4.810537402697834
    residual_start: -0.49930279424451623
    residual_fitted: -0.20618194674953225
    within_tolerance: true
  - name: vertical_max_rear_v1.5
    kind: paper
    role: fitted
    target: 4.27
    unit: g
    weight: 1.0
    source: Sec. 5.1 (3), Fig. 8a
    note: ''
    selector: null
    metric: null
    paper:
      id: vertical_max_rear_v1.5
      quantity: vertical_com
      measure: max
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 3.3179697154532626
    model_fitted: 4.507601766416756
    residual_start: -0.22295791207183538
    residual_fitted: 0.05564444178378372
    within_tolerance: true
  - name: pitch_min_front_v1.5
    kind: paper
    role: fitted
    target: -70100.0
    unit: deg/s²
    weight: 1.0
    source: Sec. 5.1 (2), Fig. 7a
    note: printed without a sign; a minimum of a signal swinging about zero is read as −7.01e4 deg/s²
    selector: null
    metric: null
    paper:
      id: pitch_min_front_v1.5
      quantity: pitch_com
      measure: min
      part: value
      reading: step
      by_magnitude: true
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: -46560.90876041433
    model_fitted: -76529.96094932042
    residual_start: -0.33579302766883984
    residual_fitted: 0.09172554849244535
    within_tolerance: true
  - name: pitch_max_rear_v1.5
    kind: paper
    role: fitted
    target: 76800.0
    unit: deg/s²
    weight: 1.0
    source: Sec. 5.1 (2), Fig. 7a
    note: ''
    selector: null
    metric: null
    paper:
      id: pitch_max_rear_v1.5
      quantity: pitch_com
      measure: max
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 74580.46847905761
    model_fitted: 82868.64047567462
    residual_start: -0.028900150012270653
    residual_fitted: 0.07901875619367994
    within_tolerance: true
  - name: table2_mode4
    kind: frequency
    role: fitted
    target: 38.55
    unit: Hz
    weight: 0.5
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
    model_start: 39.57263843402757
    model_fitted: 40.68650068766222
    residual_start: 0.026527585837291055
    residual_fitted: 0.055421548318086135
    within_tolerance: true
  - name: table2_mode5
    kind: frequency
    role: fitted
    target: 40.77
    unit: Hz
    weight: 0.5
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
    model_start: 39.63784101957461
    model_fitted: 40.69600844659137
    residual_start: -0.0277694133045228
    residual_fitted: -0.001814852916571797
    within_tolerance: true
  - name: table2_mode6
    kind: frequency
    role: fitted
    target: 63.55
    unit: Hz
    weight: 0.5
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
    model_start: 65.24513773591453
    model_fitted: 66.97930827311556
    residual_start: 0.02667407924334427
    residual_fitted: 0.05396236464383267
    within_tolerance: true
  - name: table2_mode7
    kind: frequency
    role: fitted
    target: 67.25
    unit: Hz
    weight: 0.5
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
    model_start: 65.35393964826558
    model_fitted: 66.99737033109275
    residual_start: -0.028194205973746018
    residual_fitted: -0.003756575002338241
    within_tolerance: true
  - name: table2_mode8
    kind: frequency
    role: fitted
    target: 470.16
    unit: Hz
    weight: 0.5
    source: Table 2, 8th mode
    note: ''
    selector:
      modes:
      - disc
      rank: 1
    metric: null
    paper: null
    case: null
    model_start: 470.15792143437545
    model_fitted: 625.6501135837691
    residual_start: -4.420975039501644e-06
    residual_fitted: 0.33071744423976746
    within_tolerance: false
  held_out:
  - name: axial_peak_v2.5
    kind: paper
    role: held out
    target: 19.63
    unit: g
    weight: 0.0
    source: Sec. 5.1 (1), Fig. 6d
    note: ''
    selector: null
    metric: null
    paper:
      id: axial_peak_v2.5
      quantity: axial_com
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 2.5 m/s
      body.com_offset: 0 mm
    model_start: 1.5225437797344288
    model_fitted: 6.789216210033571
    residual_start: -0.9224379123925405
    residual_fitted: -0.6541407941908522
    within_tolerance: false
  - name: pitch_front_first_pulse_com_front
    kind: paper
    role: held out
    target: 24700.0
    unit: deg/s²
    weight: 0.0
    source: Sec. 5.2 (2), Fig. 10a
    note: 'the paper does not name the disc of each pulse: the first pulse in time is taken as the front disc''s'
    selector: null
    metric: null
    paper:
      id: pitch_front_first_pulse_com_front
      quantity: pitch_front
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 31807.529829186024
    model_fitted: 43137.7989375044
    residual_start: 0.28775424409660016
    residual_fitted: 0.7464695926115141
    within_tolerance: false
  - name: pitch_front_second_pulse_com_front
    kind: paper
    role: held out
    target: 28600.0
    unit: deg/s²
    weight: 0.0
    source: Sec. 5.2 (2), Fig. 10a
    note: the second pulse in time is taken as the rear disc's
    selector: null
    metric: null
    paper:
      id: pitch_front_second_pulse_com_front
      quantity: pitch_front
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 92701.16416104039
    model_fitted: 105466.30805540748
    residual_start: 2.2412994461902236
    residual_fitted: 2.6876331487904714
    within_tolerance: false
  - name: vertical_front_pulse_com_front
    kind: paper
    role: held out
    target: 6.92
    unit: g
    weight: 0.0
    source: Sec. 5.2 (3), Fig. 11a
    note: ''
    selector: null
    metric: null
    paper:
      id: vertical_front_pulse_com_front
      quantity: vertical_front
      measure: peak_abs
      part: value
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 5.292231521639536
    model_fitted: 8.961933131077519
    residual_start: -0.23522665872261037
    residual_fitted: 0.29507704206322527
    within_tolerance: false
  - name: axial_fundamental_v1.5
    kind: paper
    role: held out
    target: 9.4
    unit: Hz
    weight: 0.0
    source: Sec. 5.1 (1), Fig. 6b
    note: ''
    selector: null
    metric: null
    paper:
      id: axial_fundamental_v1.5
      quantity: axial_com
      measure: fundamental
      part: frequency
      reading: step
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 8.99988750140722
    model_fitted: 16.999787502658084
    residual_start: -0.04256515942476378
    residual_fitted: 0.8084880321976684
    within_tolerance: false
  sensitivity:
    definition: d ln(model value) / d ln(parameter) at the fitted point (forward differences)
    parameters:
    - drive.gain_velocity
    - contact.damping
    - disc.rod_length
    - contact.stiffness
    rows:
      axial_peak_v1.5:
      - -1.328596
      - -0.780143
      - 0.327865
      - 0.367011
      axial_peak_v3.5:
      - 0.018684
      - -0.330439
      - -0.199033
      - -0.101127
      vertical_max_front_v1.5:
      - 0.020087
      - 0.110421
      - -0.670927
      - 0.264318
      vertical_max_rear_v1.5:
      - -0.025444
      - 0.181681
      - 0.202218
      - 0.343496
      pitch_min_front_v1.5:
      - 0.077117
      - 0.153192
      - -0.774764
      - 0.374912
      pitch_max_rear_v1.5:
      - 0.058797
      - 0.352643
      - 0.907881
      - 0.365774
      table2_mode4:
      - 0.0
      - 0.0
      - -0.013478
      - 0.321205
      table2_mode5:
      - 0.0
      - 0.0
      - -0.012325
      - 0.32148
      table2_mode6:
      - 0.0
      - 0.0
      - -0.010469
      - 0.324836
      table2_mode7:
      - 0.0
      - 0.0
      - -0.00922
      - 0.32511
      table2_mode8:
      - 0.0
      - 0.0
      - -0.062904
      - 0.195393
