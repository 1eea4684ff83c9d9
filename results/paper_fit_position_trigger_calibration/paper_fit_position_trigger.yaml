# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_fit_position_trigger
description: 'paper_fit''s calibration with the drive pulses placed by the body''s travel (drive.pulse_trigger position):
  paper_table2 with the paper drive''s pulse (amplitude and its growth with speed), the rod length and the contact stiffness
  fitted to the peaks of Sec. 5.1 at 1.5 and 3.5 m/s and to Table 2. Base set: paper_table2; fitted: drive.pulse_amplitude,
  drive.pulse_velocity_exponent, disc.rod_length, contact.stiffness.'
base: paper_table2
parameters:
  drive:
    mode:
      value: paper
      source: fixed for the calibration (studies/calibrate_paper_fit_position_trigger.yaml)
    pulse_trigger:
      value: position
      source: fixed for the calibration (studies/calibrate_paper_fit_position_trigger.yaml)
    pulse_amplitude:
      value: 409.796 N
      source: calibrated (studies/calibrate_paper_fit_position_trigger.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 11.23 %; bounds [50 N, 600 N], start 290 N
    pulse_velocity_exponent:
      value: '0.782308'
      source: calibrated (studies/calibrate_paper_fit_position_trigger.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 11.23 %; bounds [0.05, 2.5], start 0.7
  solver:
    end_time:
      value: 1 s
      source: fixed for the calibration (studies/calibrate_paper_fit_position_trigger.yaml)
  output:
    energy:
      value: false
      source: fixed for the calibration (studies/calibrate_paper_fit_position_trigger.yaml)
  disc:
    rod_length:
      value: 0.0159439 m
      source: calibrated (studies/calibrate_paper_fit_position_trigger.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 11.23 %; bounds [0.012 m, 0.022 m], start 0.015 m
  contact:
    stiffness:
      value: 78815.2 N/m
      source: calibrated (studies/calibrate_paper_fit_position_trigger.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06
        g, vertical_max_front_v1.5 6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5
        76800 deg/s², table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8
        470.16 Hz; weighted rms relative residual 11.23 %; bounds [20000 N/m, 1e+06 N/m], start 47000 N/m
calibration:
  calibration_file: studies/calibrate_paper_fit_position_trigger.yaml
  base_parameter_set: paper_table2
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target (by magnitude for a negative
    target)
  status: '3: `xtol` termination condition is satisfied.'
  evaluations: 29
  wall_time_s: 222.41
  weighted_rms_relative_residual: 0.11226936351871829
  tolerance: 0.25
  parameters:
  - key: drive.pulse_amplitude
    unit: N
    start: 290.0
    min: 50.0
    max: 600.0
    fitted: 409.79609461952595
    links: null
    at_bound: false
  - key: drive.pulse_velocity_exponent
    unit: ''
    start: 0.7
    min: 0.05
    max: 2.5
    fitted: 0.7823081005045757
    links: null
    at_bound: false
  - key: disc.rod_length
    unit: m
    start: 0.015
    min: 0.012
    max: 0.022
    fitted: 0.015943933973908347
    links: null
    at_bound: false
  - key: contact.stiffness
    unit: N/m
    start: 47000.0
    min: 20000.0
    max: 1000000.0
    fitted: 78815.15667090945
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
    model_start: 4.473515173383819
    model_fitted: 8.361366437396278
    residual_start: -0.5078641173395139
    residual_fitted: -0.08015770765717516
    within_tolerance: true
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
    model_start: 11.325720495725362
    model_fitted: 20.03435493228243
    residual_start: -0.4354077519578583
    residual_fitted: -0.0012784181314840104
    within_tolerance: true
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
    model_start: 4.3295115305868155
    model_fitted: 4.6587675476838655
    residual_start: -0.28555915336851223
    residual_fitted: -0.23122647727989012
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
    model_start: 3.823706866389207
    model_fitted: 3.8993661789947995
    residual_start: -0.10451829826950644
    residual_fitted: -0.08679948969676816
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
    model_start: -72292.83763479495
    model_fitted: -77811.26330094236
    residual_start: 0.03128156397710346
    residual_fitted: 0.11000375607621055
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
    model_start: 73525.35413711659
    model_fitted: 76811.49060813211
    residual_start: -0.04263861800629438
    residual_fitted: 0.00014961729338684412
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
    model_start: 42.553082548744825
    model_fitted: 48.29151705789237
    residual_start: 0.10384131125148713
    residual_fitted: 0.25269823755881643
    within_tolerance: false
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
    model_start: 42.57775066497947
    model_fitted: 48.34767383858875
    residual_start: 0.04434021743878993
    residual_fitted: 0.18586396464529661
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
    model_start: 70.126286063597
    model_fitted: 79.7300657709714
    residual_start: 0.10348207810538153
    residual_fitted: 0.2546037100074177
    within_tolerance: false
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
    model_start: 70.1703800765691
    model_fitted: 79.82382833468952
    residual_start: 0.043425726045637214
    residual_fitted: 0.18697142505114533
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
    model_start: 608.4418086797673
    model_fitted: 562.172796354662
    residual_start: 0.2941164894499048
    residual_fitted: 0.19570528406215315
    within_tolerance: true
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
    model_start: 8.121706806981143
    model_fitted: 14.456597588229466
    residual_start: -0.586260478503253
    residual_fitted: -0.26354571634083207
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
    model_start: 41794.35886942132
    model_fitted: 45702.500945759784
    residual_start: 0.6920793064543044
    residual_fitted: 0.8503036820145662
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
    model_start: 97600.38036380691
    model_fitted: 104801.03581576525
    residual_start: 2.4126007120212205
    residual_fitted: 2.664371881670114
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
    model_start: 8.335258514797951
    model_fitted: 8.988752315930915
    residual_start: 0.20451712641588896
    residual_fitted: 0.2989526468108259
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
    model_fitted: 8.99988750140722
    residual_start: -0.04256515942476378
    residual_fitted: -0.04256515942476378
    within_tolerance: true
  sensitivity:
    definition: d ln(model value) / d ln(parameter) at the fitted point (forward differences)
    parameters:
    - drive.pulse_amplitude
    - drive.pulse_velocity_exponent
    - disc.rod_length
    - contact.stiffness
    rows:
      axial_peak_v1.5:
      - 1.459621
      - 0.0
      - 0.64703
      - -0.129445
      axial_peak_v3.5:
      - 1.236366
      - 0.825148
      - 0.29953
      - -0.1287
      vertical_max_front_v1.5:
      - 0.011364
      - 0.0
      - -0.956751
      - 0.200122
      vertical_max_rear_v1.5:
      - -1.287396
      - 0.0
      - -1.474559
      - 0.630626
      pitch_min_front_v1.5:
      - 0.036062
      - 0.0
      - -1.282515
      - 0.187319
      pitch_max_rear_v1.5:
      - -0.837607
      - 0.0
      - -0.312536
      - 0.375208
      table2_mode4:
      - 0.0
      - 0.0
      - -0.100808
      - 0.206912
      table2_mode5:
      - 0.0
      - 0.0
      - -0.096522
      - 0.207581
      table2_mode6:
      - 0.0
      - 0.0
      - -0.097588
      - 0.209611
      table2_mode7:
      - 0.0
      - 0.0
      - -0.093629
      - 0.210172
      table2_mode8:
      - 0.0
      - 0.0
      - -0.953687
      - -0.060558
