# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_fit_250hz
description: 'paper_table2 with the paper drive''s pulse (amplitude and its growth with speed), the rod length and the contact
  stiffness fitted to the peaks of Sec. 5.1 at 1.5 and 3.5 m/s, read from 250 Hz samples as the paper output them, and to
  Table 2. Base set: paper_table2; fitted: drive.pulse_amplitude, drive.pulse_velocity_exponent, disc.rod_length, contact.stiffness.'
base: paper_table2
parameters:
  drive:
    mode:
      value: paper
      source: fixed for the calibration (studies/calibrate_paper_fit_250hz.yaml)
    pulse_amplitude:
      value: 289.317 N
      source: calibrated (studies/calibrate_paper_fit_250hz.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06 g, vertical_max_front_v1.5
        6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5 76800 deg/s², table2_mode4
        38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms
        relative residual 26.62 %; bounds [50 N, 600 N], start 290 N
    pulse_velocity_exponent:
      value: '0.70073'
      source: calibrated (studies/calibrate_paper_fit_250hz.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06 g, vertical_max_front_v1.5
        6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5 76800 deg/s², table2_mode4
        38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms
        relative residual 26.62 %; bounds [0.05, 2.5], start 0.7
  solver:
    end_time:
      value: 1 s
      source: fixed for the calibration (studies/calibrate_paper_fit_250hz.yaml)
  output:
    energy:
      value: false
      source: fixed for the calibration (studies/calibrate_paper_fit_250hz.yaml)
  disc:
    rod_length:
      value: 0.0150601 m
      source: calibrated (studies/calibrate_paper_fit_250hz.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06 g, vertical_max_front_v1.5
        6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5 76800 deg/s², table2_mode4
        38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms
        relative residual 26.62 %; bounds [0.012 m, 0.022 m], start 0.015 m
  contact:
    stiffness:
      value: 47644.6 N/m
      source: calibrated (studies/calibrate_paper_fit_250hz.yaml) to axial_peak_v1.5 9.09 g, axial_peak_v3.5 20.06 g, vertical_max_front_v1.5
        6.06 g, vertical_max_rear_v1.5 4.27 g, pitch_min_front_v1.5 -70100 deg/s², pitch_max_rear_v1.5 76800 deg/s², table2_mode4
        38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55 Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms
        relative residual 26.62 %; bounds [20000 N/m, 1e+06 N/m], start 47000 N/m
calibration:
  calibration_file: studies/calibrate_paper_fit_250hz.yaml
  base_parameter_set: paper_table2
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target (by magnitude for a negative
    target)
  status: '3: `xtol` termination condition is satisfied.'
  evaluations: 21
  wall_time_s: 203.7
  weighted_rms_relative_residual: 0.26616969393511386
  tolerance: 0.25
  parameters:
  - key: drive.pulse_amplitude
    unit: N
    start: 290.0
    min: 50.0
    max: 600.0
    fitted: 289.3171603401708
    links: null
    at_bound: false
  - key: drive.pulse_velocity_exponent
    unit: ''
    start: 0.7
    min: 0.05
    max: 2.5
    fitted: 0.7007297232408322
    links: null
    at_bound: false
  - key: disc.rod_length
    unit: m
    start: 0.015
    min: 0.012
    max: 0.022
    fitted: 0.0150601313939973
    links: null
    at_bound: false
  - key: contact.stiffness
    unit: N/m
    start: 47000.0
    min: 20000.0
    max: 1000000.0
    fitted: 47644.648035957216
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 9.09710442139198
    model_fitted: 9.054937267853614
    residual_start: 0.000781564509568852
    residual_fitted: -0.003857286264728945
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 3.5 m/s
      body.com_offset: 0 mm
    model_start: 7.3445022914021365
    model_fitted: 7.309634683324667
    residual_start: -0.6338732656329942
    residual_fitted: -0.6356114315391492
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 2.55049053360841
    model_fitted: 2.801139136610238
    residual_start: -0.5791269746520775
    residual_fitted: -0.5377658190412149
    within_tolerance: false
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 4.231290126282137
    model_fitted: 3.854285106894733
    residual_start: -0.0090655441962207
    residual_fitted: -0.09735711782324745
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
      reading: paper_rate
      by_magnitude: true
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: -50965.62995951918
    model_fitted: -54657.90194449443
    residual_start: -0.2729582031452328
    residual_fitted: -0.22028670549936621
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 0 mm
    model_start: 79790.54341689381
    model_fitted: 76230.50749464236
    residual_start: 0.03893936740747146
    residual_fitted: -0.007415266996844328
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
    model_fitted: 42.71720903327809
    residual_start: 0.10384131125148713
    residual_fitted: 0.10809880760773259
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
    model_start: 42.57775066497947
    model_fitted: 42.74279313577739
    residual_start: 0.04434021743878993
    residual_fitted: 0.04838835260675464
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
    model_fitted: 70.40107567597597
    residual_start: 0.10348207810538153
    residual_fitted: 0.107806068858788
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
    model_start: 70.1703800765691
    model_fitted: 70.44669014700962
    residual_start: 0.043425726045637214
    residual_fitted: 0.0475344259778382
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
    model_fitted: 606.6320791614716
    residual_start: 0.2941164894499048
    residual_fitted: 0.2902673114715661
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 2.5 m/s
      body.com_offset: 0 mm
    model_start: 3.8584768784871777
    model_fitted: 3.6781438216959694
    residual_start: -0.8034397922319318
    residual_fitted: -0.8126263972645966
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 31892.39867318564
    model_fitted: 33804.41569426548
    residual_start: 0.29119022968362906
    residual_fitted: 0.3685998256787644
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 89195.33696382817
    model_fitted: 105711.96793166632
    residual_start: 2.118718075658328
    residual_fitted: 2.696222654953368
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
      reading: paper_rate
      by_magnitude: false
    case:
      drive.velocity: 1.5 m/s
      body.com_offset: 40 mm
    model_start: 5.734820833483044
    model_fitted: 6.201931440571804
    residual_start: -0.17126866568164098
    residual_fitted: -0.10376713286534624
    within_tolerance: true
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
    model_start: 6.999912501094506
    model_fitted: 6.999912501094506
    residual_start: -0.2553284573303718
    residual_fitted: -0.2553284573303718
    within_tolerance: false
  sensitivity:
    definition: d ln(model value) / d ln(parameter) at the fitted point (forward differences)
    parameters:
    - drive.pulse_amplitude
    - drive.pulse_velocity_exponent
    - disc.rod_length
    - contact.stiffness
    rows:
      axial_peak_v1.5:
      - 1.005021
      - 0.0
      - -0.282607
      - -0.088749
      axial_peak_v3.5:
      - 1.673753
      - 1.000135
      - 0.297412
      - -0.229321
      vertical_max_front_v1.5:
      - -2.180931
      - 0.0
      - 5.935607
      - 3.130898
      vertical_max_rear_v1.5:
      - -40.210995
      - 0.0
      - -1.225928
      - -10.764688
      pitch_min_front_v1.5:
      - -1.65011
      - 0.0
      - 4.10172
      - 2.453375
      pitch_max_rear_v1.5:
      - -41.836089
      - 0.0
      - -9.569973
      - -7.583901
      table2_mode4:
      - 0.0
      - 0.0
      - -0.036748
      - 0.291026
      table2_mode5:
      - 0.0
      - 0.0
      - -0.033928
      - 0.291666
      table2_mode6:
      - 0.0
      - 0.0
      - -0.033343
      - 0.294541
      table2_mode7:
      - 0.0
      - 0.0
      - -0.030472
      - 0.295156
      table2_mode8:
      - 0.0
      - 0.0
      - -0.762034
      - -0.013536
