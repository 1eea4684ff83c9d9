# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.
name: paper_table2
description: 'The paper set with the tip contact stiffness, the rod mass and the (mirrored) disc positions calibrated to the
  modal frequencies of Table 2 (linearised at the preloaded equilibrium, pig_exudyn.modes). Base set: paper; fitted: contact.stiffness,
  disc.rod_mass, disc.front_position.'
parameters:
  body:
    mass:
      value: 3.14 kg
      source: Table 1 (model mass)
    length:
      value: 200 mm
      source: Table 1 (model length)
    inertia_axial:
      value: 3614.14 kg*mm^2
      source: Table 1 ('mm^4' read as kg*mm^2; the smaller value belongs to the long axis of a 200 mm x 150 mm body)
    inertia_transverse:
      value: 9496.21 kg*mm^2
      source: Table 1 (x and y axis values, pitch and yaw)
    com_offset:
      value: 0 mm
      source: fixed for the calibration (studies/calibrate_table2.yaml)
    front_mark:
      value: 100 mm
      source: 'assumption: the ''front mark point'' of Sec. 5.2 is the front end of the body, half the Table 1 length ahead
        of its centre'
  pipe:
    inner_diameter:
      value: 150 mm
      source: Table 1
  weld:
    height:
      value: 2 mm
      source: Table 1
    length:
      value: 10 mm
      source: Table 1
    position:
      value: 0.5 m
      source: 'assumption: Sec. 4.1 places the weld in the middle of the pipe; 0.5 m ahead of the body centre, the front disc
        meets it at ~0.28 s and the rear at ~0.40 s at 1.5 m/s'
  disc:
    segments:
      value: 8
      source: Sec. 4.1 (eight mass-block/rod systems per disc)
    front_position:
      value: 0.0932216 m
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [0.06 m, 0.099 m],
        start 0.08 m
    rear_position:
      value: -0.0932216 m
      source: linked to the calibrated disc.front_position (x -1)
    interference:
      value: 0.5 mm
      source: 'assumption: radial oversize of the free disc over the pipe bore; gives ~70 N of sliding friction for the 3.14
        kg body'
    rod_length:
      value: 20 mm
      source: 'assumption: free lip length of a 150 mm sealing disc'
    block_mass:
      value: 5 g
      source: 'assumption: an eighth of the ~80 g polyurethane disc body'
    rod_mass:
      value: 0.000733312 kg
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [0.0005 kg, 0.02
        kg], start 0.005 kg
    rod_thickness:
      value: 4 mm
      source: 'assumption: lip thickness; only sets the rod''s small inertia about its own axis'
    k_radial:
      value: 50 N/mm
      source: Table 1 (radial spring stiffness k1)
    c_radial:
      value: 0.01 N*s/mm
      source: Table 1 (radial spring damping c1)
    k_axial:
      value: 20 N*mm/deg
      source: Table 1 (axial spring stiffness k3, a rotational spring of the rod hinge)
    c_axial:
      value: 0.01 N*mm*s/deg
      source: 'assumption: Table 1 prints 0.01 N*s/deg, which is a torque damping only as N*mm*s/deg'
    k_circumferential:
      value: 50 N/mm
      source: Table 1 (circumferential spring stiffness k2)
    c_circumferential:
      value: 0.01 N*s/mm
      source: Table 1 (circumferential spring damping c2)
  contact:
    tip_radius:
      value: 3 mm
      source: 'assumption: rounded lip edge'
    stiffness:
      value: 38655.9 N/m
      source: calibrated (studies/calibrate_table2.yaml) to table2_mode4 38.55 Hz, table2_mode5 40.77 Hz, table2_mode6 63.55
        Hz, table2_mode7 67.25 Hz, table2_mode8 470.16 Hz; weighted rms relative residual 2.44 %; bounds [10000 N/m, 1e+06
        N/m], start 100000 N/m
    damping:
      value: 30 N*s/m
      source: 'assumption: about half critical damping of a 10 g block+rod on the contact stiffness'
    mu_static:
      value: 0.3
      source: Sec. 4.1 (static friction coefficient)
    mu_dynamic:
      value: 0.25
      source: Sec. 4.1 (dynamic friction coefficient)
    stribeck_velocity:
      value: 0.01 m/s
      source: 'assumption: width of the static-to-dynamic friction transition'
    regularization_velocity:
      value: 1 mm/s
      source: 'assumption: slip velocity at which regularised Coulomb friction reaches 76 % of its value (tanh)'
  drive:
    mode:
      value: paper
      source: 'Sec. 4.2 / Fig. 5a: force equal to the steady friction plus two triangular pulses at the weld'
    velocity:
      value: 1.5 m/s
      source: Sec. 4.2 (1.5, 2.5, 3.5 m/s studied)
    force:
      value: 0 N
      source: 'assumption: extra force over the steady friction in constant_force mode'
    pulse_amplitude:
      value: 120 N
      source: 'assumption: Fig. 5a gives no scale; sized so the PIG leaves the weld near its motion velocity at 1.5 m/s (measured
        1.33-1.55 m/s)'
    gain_velocity:
      value: 300 N*s/m
      source: 'assumption: velocity-mode proportional gain (constant-flow drive, ~0.1 s time constant on 3.14 kg)'
    gain_position:
      value: 3000 N/m
      source: 'assumption: velocity-mode integral gain (on position error), critically damped with gain_velocity'
  environment:
    gravity:
      value: 9.81 m/s^2
      source: standard gravity, acting in -z
  solver:
    type:
      value: generalized_alpha
      source: Exudyn implicit generalized-alpha (the paper used ADAMS WSTIFF/SI2, Sec. 4.2)
    spectral_radius:
      value: 0.8
      source: 'assumption: mild numerical damping; 1.0 was unstable on this model'
    step:
      value: 5e-5 s
      source: 'assumption: resolves the ~1 ms weld contact of a disc tip at 3.5 m/s'
    end_time:
      value: 1 s
      source: Sec. 4.2 (simulation time 1 s)
    output_step:
      value: 0 s
      source: 0 = every integration step (the weld spike is ~1 ms wide)
    newton_relative_tolerance:
      value: 1e-6
      source: 'measured: peaks within 0.03 % of 1e-8 on the 1.5 m/s case, 8 % less wall time (1e-5 moved a pitch peak by 3.6
        % in another case)'
    newton_absolute_tolerance:
      value: 1e-8
      source: measured together with the relative tolerance
    newton_contractivity:
      value: 0.2
      source: 'measured: 0.2 instead of Exudyn''s 0.5 halves the Newton iterations at 2.5 m/s (61207 -> 30021, wall 14.3 ->
        7.9 s for 0.6 s), peaks within 0.01 %'
    linear_solver:
      value: sparse
      source: 'measured (benchmarks/solver_speed.py): Eigen sparse LU faster than dense on this model'
  output:
    solution_file:
      value: false
      source: 'off by default: positions of a 1 s case at the default period are ~8 MB'
    solution_write_period:
      value: 2e-4 s
      source: 'assumption: 5 kHz replay resolves a disc''s ~5 ms weld passage at 3.5 m/s with ~15 frames'
calibration:
  calibration_file: studies/calibrate_table2.yaml
  base_parameter_set: paper
  method: scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target
  status: '1: `gtol` termination condition is satisfied.'
  evaluations: 32
  wall_time_s: 28.26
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
