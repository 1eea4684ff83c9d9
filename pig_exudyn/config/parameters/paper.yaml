# Named parameter set "paper": the PIG of the reference paper
# ("Dynamic characteristics of the pipeline inspection gauge under girth weld excitation in
# submarine pipeline"). Every value carries its unit and its source: a table or equation of the
# paper, or "assumption: why" where the paper gives no number. Units are converted to SI at load.
name: paper
description: >-
  Table 1 of the paper; the values the paper does not state are assumptions chosen from the
  paper's figures, its spectra and the physics of a polyurethane disc, each explained below.
parameters:
  body:
    mass: {value: 3.14 kg, source: "Table 1 (model mass)"}
    length: {value: 200 mm, source: "Table 1 (model length)"}
    inertia_axial: {value: 3614.14 kg*mm^2, source: "Table 1 ('mm^4' read as kg*mm^2; the smaller value belongs to the long axis of a 200 mm x 150 mm body)"}
    inertia_transverse: {value: 9496.21 kg*mm^2, source: "Table 1 (x and y axis values, pitch and yaw)"}
    com_offset: {value: 0 mm, source: "Table 1 centre of mass (0, 0, 0) = middle; positive towards the front disc"}
    front_mark: {value: 100 mm, source: "assumption: the 'front mark point' of Sec. 5.2 is the front end of the body, half the Table 1 length ahead of its centre"}
  pipe:
    inner_diameter: {value: 150 mm, source: "Table 1"}
    roughness: {value: 0.045 mm, source: "commercial steel pipe (Moody 1944; White, Fluid Mechanics, Table 6.1); used by the flow drive only"}
    wall_thickness: {value: 9.5 mm, source: "assumption: 6-inch line pipe, 168.3 mm OD x 9.5 mm wall (API 5L), whose 149.3 mm bore is Table 1's 150 mm; used by the flow drive's liquid wave speed only"}
    youngs_modulus: {value: 207 GPa, source: "carbon steel line pipe (API 5L); used by the flow drive's liquid wave speed only"}
    ovality: {value: 0, source: "Table 1 gives a round bore (150 mm); an ovalised section R(theta) = R0 (1 + ovality cos(2 (theta - ovality_angle))) is set by a study (studies/ring_obstacle.yaml)"}
    ovality_angle: {value: 0 deg, source: "assumption: the widest diameter vertical (clock angle 0 = top); acts only with ovality > 0"}
    step: {value: 0 mm, source: "Table 1's pipe has one bore; a bore step (a change of wall thickness, negative narrowing) is set by a study or a line's bore_step feature"}
    step_position: {value: 0.3 m, source: "assumption: where a step's taper begins, 0.3 m ahead of the body centre: at 1.5 m/s the front disc meets it at ~0.15 s and the rear at ~0.25 s, both before the weld at 0.5 m; acts only with step != 0"}
    step_taper: {value: 30 deg, source: "ASME B31.4 Fig. 434.8.6-2 and B31.8 Appendix I Fig. I-5: a taper between unequal walls no steeper than 30 deg (nor flatter than 14 deg); the steepest allowed; acts only with step != 0"}
  weld:
    height: {value: 2 mm, source: "Table 1"}
    length: {value: 10 mm, source: "Table 1"}
    position: {value: 0.5 m, source: "assumption: Sec. 4.1 places the weld in the middle of the pipe; 0.5 m ahead of the body centre, the front disc meets it at ~0.28 s and the rear at ~0.40 s at 1.5 m/s"}
    hilo_height: {value: 0 mm, source: "Table 1's bead is axisymmetric (no hi-lo); a study sets the extra height of a hi-lo sector (studies/ring_obstacle.yaml)"}
    hilo_start: {value: 315 deg, source: "assumption: a sector centred at the top (315 deg to 45 deg through 0); acts only with hilo_height > 0"}
    hilo_end: {value: 405 deg, source: "assumption: 90 deg of circumference (an end past 360 deg runs through the top); acts only with hilo_height > 0"}
    hilo_ramp: {value: 10 deg, source: "assumption: the extra height ramps in over 10 deg about each sector edge (a misalignment of two pipe ends changes gradually round the joint; a step would leave a tip lying on an edge to round-off)"}
  disc:
    segments: {value: 8, source: "Sec. 4.1 (eight mass-block/rod systems per disc)"}
    front_position: {value: 80 mm, source: "assumption: discs 160 mm apart, inferred from the 9.4 Hz fundamental of the axial spectrum at 1.5 m/s (Sec. 5.1: 1.5 m/s / 9.4 Hz = 0.16 m)"}
    rear_position: {value: -80 mm, source: "assumption: symmetric to the front disc about the body centre"}
    interference: {value: 0.5 mm, source: "assumption: radial oversize of the free disc over the pipe bore; gives ~70 N of sliding friction for the 3.14 kg body"}
    rod_length: {value: 20 mm, source: "assumption: free lip length of a 150 mm sealing disc"}
    block_mass: {value: 5 g, source: "assumption: an eighth of the ~80 g polyurethane disc body"}
    rod_mass: {value: 5 g, source: "assumption: an eighth of the ~40 g disc lip"}
    rod_thickness: {value: 4 mm, source: "assumption: lip thickness; only sets the rod's small inertia about its own axis"}
    k_radial: {value: 50 N/mm, source: "Table 1 (radial spring stiffness k1)"}
    c_radial: {value: 0.01 N*s/mm, source: "Table 1 (radial spring damping c1)"}
    k_axial: {value: 20 N*mm/deg, source: "Table 1 (axial spring stiffness k3, a rotational spring of the rod hinge)"}
    c_axial: {value: 0.01 N*mm*s/deg, source: "assumption: Table 1 prints 0.01 N*s/deg, which is a torque damping only as N*mm*s/deg"}
    k_circumferential: {value: 50 N/mm, source: "Table 1 (circumferential spring stiffness k2)"}
    c_circumferential: {value: 0.01 N*s/mm, source: "Table 1 (circumferential spring damping c2)"}
    model: {value: segments, source: "Sec. 2 and 4.1: the paper's disc of eight mass-block/rod segments; ancf_ring models the rim as a flexible ANCF ring (pig_exudyn.model.ancf)"}
    front.model: {value: inherit, source: "the front disc takes disc.model (segments or ancf_ring mix the two models)"}
    rear.model: {value: inherit, source: "the rear disc takes disc.model"}
    ancf.elements: {value: 16, source: "assumption: 16 cubic cable elements put the ring's lowest in-plane and out-of-plane bending frequencies within 0.2 % of the analytic ones (tests/integration/test_ancf_ring.py)"}
    ancf.points_per_element: {value: 4, source: "assumption: 4 contact points per element (its first node included): 64 points 7.1 mm apart on the rim at 16 elements, closer than the 10 mm bead, which a coarser mesh is refused for"}
    ancf.youngs_modulus: {value: 40 MPa, source: "assumption: cast polyurethane of a sealing disc, Shore ~85A (E ~ 30-50 MPa), the value this set's contact stiffness assumes"}
    ancf.density: {value: 1200 kg/m^3, source: "assumption: cast polyurethane elastomer, 1.1-1.25 g/cm^3; the ring then weighs 37 g, about the eight rods' 40 g (the blocks' mass has no counterpart)"}
    ancf.width: {value: 8.2 mm, source: "assumption: a square rim section, because the 3D cable has one bending stiffness for both planes (a real lip, axially thinner than it is tall, bends differently in the two); side chosen so the ring's hoop stiffness E*A = 2.7 kN equals what k2 gives a uniformly compressed 8-segment disc, E*A = 2 n k2 sin^2(pi/n) R / pi at R = 72.5 mm (pig_exudyn.model.ancf)"}
    ancf.thickness: {value: 8.2 mm, source: "assumption: radial side of the square rim section (see ancf.width)"}
  contact:
    tip_radius: {value: 3 mm, source: "assumption: rounded lip edge"}
    law: {value: impact, source: "measured (studies/step_convergence.yaml): the ADAMS IMPACT form with exponent 1 - the same linear penalty as kelvin, its damping ramped in by a cubic STEP over damping_depth - is continuous at touch-down, so its peaks converge with the step (at 3.5 m/s, fixed steps 1e-4 ... 3.1e-6 s: axial 4.85 / 4.95 / 5.04 / 5.159 / 5.158 / 5.165 g) and generalized-alpha and trapezoidal agree to 0.01 %; the kelvin law's damping jumps at touch-down (c x approach speed) and its 3.5 m/s pitch peak still moved 2.7 % between 1.25e-5 and 6.25e-6 s"}
    stiffness: {value: 1.0e5 N/m, source: "assumption: Hertz contact of a 3 mm polyurethane tip (E ~ 40 MPa) on steel, linearised at ~15 N"}
    exponent: {value: 1, source: "assumption: the linearised stiffness above (the kelvin law needs 1; Hertz would be 1.5, ADAMS View's default 2.2)"}
    damping: {value: 30 N*s/m, source: "assumption: about half critical damping of a 10 g block+rod on the contact stiffness"}
    damping_depth: {value: 0.1 mm, source: "ADAMS View default d_max (penetration at which the IMPACT damping reaches c_max); the preload penetration (~0.2 mm) is beyond it, so in steady sliding the damping is the full 30 N*s/m as with the kelvin law"}
    hc_alpha: {value: 0.9 s/m, source: "assumption: makes the Hunt-Crossley damping 1.5*alpha*k*d equal the 30 N*s/m above at the preload penetration d = 0.22 mm; by Lankarani-Nikravesh (1.5*alpha = 3(1 - e_r^2)/(4 v_impact), J. Mech. Des. 112 (1990) 369) a restitution e_r = 0.91 at 0.1 m/s; used by the hunt_crossley law only"}
    friction: {value: stribeck, source: "assumption: regularised Coulomb friction with a Stribeck transition from mu_static to mu_dynamic"}
    mu_static: {value: 0.3, source: "Sec. 4.1 (static friction coefficient)"}
    mu_dynamic: {value: 0.25, source: "Sec. 4.1 (dynamic friction coefficient)"}
    stribeck_velocity: {value: 0.01 m/s, source: "assumption: width of the static-to-dynamic friction transition"}
    regularization_velocity: {value: 1 mm/s, source: "assumption: slip velocity at which regularised Coulomb friction reaches 76 % of its value (tanh)"}
    stiction_velocity: {value: 0.1 m/s, source: "ADAMS View default stiction transition velocity (mu reaches mu_static); used by the adams friction law only"}
    friction_transition_velocity: {value: 1 m/s, source: "ADAMS View default friction transition velocity (mu reaches mu_dynamic); used by the adams friction law only"}
    evaluation: {value: vectorised, source: "measured (benchmarks/speed.py, 1.5-3.5 m/s, fixed 5e-5 s): every tip in one compiled call (pig_exudyn.model.contact_vectorised) takes 0.66-0.89 of the CPU time of a Python user function per tip (per_tip, kept as the reference law), same steps and Newton iterations, peaks equal to 1e-8"}
  drive:
    mode: {value: paper, source: "Sec. 4.2 / Fig. 5a: force equal to the steady friction plus two triangular pulses at the weld"}
    velocity: {value: 1.5 m/s, source: "Sec. 4.2 (1.5, 2.5, 3.5 m/s studied)"}
    force: {value: 0 N, source: "assumption: extra force over the steady friction in constant_force mode"}
    pulse_amplitude: {value: 120 N, source: "assumption: Fig. 5a gives no scale; sized so the PIG leaves the weld near its motion velocity at 1.5 m/s (measured 1.33-1.55 m/s)"}
    pulse_velocity_exponent: {value: 0, source: "assumption: Fig. 5a shows the drive force at one speed only; 0 = the same pulse at every speed (1 would scale it like the momentum, 2 like a dynamic pressure)"}
    pulse_trigger: {value: time, source: "Sec. 4.2 / Fig. 5a: the drive force is given over time; the pulses lie over the contact windows the preload predicts at the set velocity (position: where the body has actually travelled that far)"}
    pulse_reference_velocity: {value: 1.5 m/s, source: "assumption: the speed at which the pulse is pulse_amplitude; Fig. 5a's speed, the paper's lowest (Sec. 4.2)"}
    gain_velocity: {value: 300 N*s/m, source: "assumption: velocity-mode proportional gain (constant-flow drive, ~0.1 s time constant on 3.14 kg)"}
    gain_position: {value: 3000 N/m, source: "assumption: velocity-mode integral gain (on position error), critically damped with gain_velocity"}
  flow:
    medium: {value: natural_gas, source: "assumption: the paper's submarine pipeline (Sec. 1) carries oil or gas; gas at transmission pressure is the default (media/natural_gas.yaml); used by drive.mode flow only"}
    process: {value: isentropic, source: "assumption: the pressure waves of a weld passage last milliseconds, too short for heat exchange with the wall, so a gas column's wave speed is the isentropic one (Wylie & Streeter, Fluid Transients in Systems, 1993, Ch. 9)"}
    pressure: {value: 5 MPa, source: "assumption: a gas transmission line at 50 bar at the PIG's front face"}
    bypass_area: {value: 0 m^2, source: "Sec. 1 / Fig. 1b: the paper's sealing discs close the bore (no bypass)"}
    bypass_discharge_coefficient: {value: 0.61, source: "sharp-edged orifice, C_d ~ 0.61 (ISO 5167-2; Idelchik, Handbook of Hydraulic Resistance)"}
    upstream_length: {value: 200 m, source: "assumption: the medium column modelled behind the PIG; a sound wave's round trip (1 s in gas, 0.3 s in water) exceeds a weld passage, and the inlet stands for the rest of the line"}
    downstream_length: {value: 200 m, source: "assumption: the medium column modelled ahead of the PIG, to the outlet"}
    cell_length: {value: 0.1 m, source: "measured (studies/flow_convergence.yaml, results/flow_convergence): half the PIG's length; the reported peaks at each medium and speed of studies/flow_media.yaml against the grid twice as fine (0.05 m)"}
    cfl: {value: 0.9, source: "explicit first-order Godunov scheme, stable for Courant numbers up to 1 (LeVeque, Finite Volume Methods for Hyperbolic Problems, 2002, Sec. 4.4)"}
    inlet: {value: mass_flow, source: "assumption: a compressor or pump station holding its delivery"}
    inlet_ramp_time: {value: 0 s, source: "assumption: the inlet held at its steady value (no ramp)"}
    inlet_ramp_factor: {value: 1, source: "assumption: the inlet held at its steady value"}
  model:
    coordinates: {value: minimal, source: "the paper's 38 coordinates (Sec. 2) in one kinematic tree (pig_exudyn.model.tree); measured (results/coordinate_comparison): the same peaks as the redundant form (every rigid body with its six coordinates, tied by joints) to the digits reported at the three paper speeds, a 3 mm bead and the flow drive, at a third of its wall time; an ANCF ring disc needs redundant"}
  environment:
    gravity: {value: 9.81 m/s^2, source: "standard gravity, acting in -z"}
  solver:
    type: {value: generalized_alpha, source: "Exudyn implicit generalized-alpha (the paper used ADAMS WSTIFF/SI2, Sec. 4.2)"}
    spectral_radius: {value: 0.8, source: "assumption: mild numerical damping; 1.0 was unstable on this model"}
    step: {value: 1.25e-5 s, source: "measured (studies/step_convergence.yaml, results/step_convergence): with the impact law every acceleration and pitch peak at 1.5, 2.5 and 3.5 m/s is within 2 % of its Richardson extrapolate at 1.25e-5 s (5e-5 s was 4 % low on the 3.5 m/s axial peak); under the weld_windows schedule this is the step across each weld passage"}
    end_time: {value: 1 s, source: "Sec. 4.2 (simulation time 1 s)"}
    output_step: {value: 0 s, source: "0 = every integration step (the weld spike is ~1 ms wide)"}
    newton_relative_tolerance: {value: 1e-6, source: "measured: peaks within 0.03 % of 1e-8 on the 1.5 m/s case, 8 % less wall time (1e-5 moved a pitch peak by 3.6 % in another case)"}
    newton_absolute_tolerance: {value: 1e-8, source: "measured together with the relative tolerance"}
    newton_contractivity: {value: 0.2, source: "measured: 0.2 instead of Exudyn's 0.5 halves the Newton iterations at 2.5 m/s (61207 -> 30021, wall 14.3 -> 7.9 s for 0.6 s), peaks within 0.01 %"}
    linear_solver: {value: sparse, source: "measured (benchmarks/solver_speed.py): Eigen sparse LU faster than dense on this model"}
    schedule: {value: weld_windows, source: "measured (studies/step_convergence.yaml; tests/integration/test_step_schedule.py; benchmarks/speed.py): the fine step over each disc's weld passage (plus window_margin), coarse_step between the passages, outer_step before the first and after the last gives the fixed fine step's peaks within 1 % at 1.5-3.5 m/s for a fraction of its CPU time; fixed = solver.step throughout"}
    coarse_step: {value: 2e-4 s, source: "measured (weld 0.2 m ahead, 1.5/2.5/3.5 m/s, 5 ms margin): peaks within 0.04 % of the fixed 5e-5 s; 5e-4 s moved the 1.5 m/s axial peak by -3 % (the front passage's ring-down, under-resolved, changes the state the rear disc meets the bead in)"}
    outer_step: {value: 1e-3 s, source: "measured (1 s paper cases, 1.5 and 3.5 m/s, vectorised contact): acceleration peaks within 0.02 % of the fixed 5e-5 s, pitch-angle peak within 0.25 %, CPU 1.8 instead of 3.5-4.2 s per simulated second with coarse_step throughout; 2e-3 s saved nothing more (more Newton iterations per step). The tail is sampled at 1 kHz (spectra there resolved to 500 Hz)"}
    window_margin: {value: 5 ms, source: "measured with coarse_step 2e-4 s: 2 ms let bead contact fall into coarse steps at 1.5 m/s (a passage slows the PIG and lasts longer than predicted: 10.8 instead of 8.1 ms for the rear disc) and moved peaks by 3 %; 5 ms and 10 ms within 0.04 %"}
    stretch_step: {value: 0 s, source: "off (0: outer_step throughout; the committed results ran so); measured (benchmarks/coordinates.py): steady sliding takes 2e-2 s steps at one Newton iteration each, normal forces steady to 1e-13 (minimal coordinates)"}
    ringdown_level: {value: 1e-2, source: "measured (1.5 m/s paper case): the tail switched to outer_step 1e-3 s while the rear disc still rang (its tips' normal forces changing by 40 % of the steady value per outer step) and its numerical damping took 2.7 mJ out of the energy balance; held in coarse_step until the change per outer step is below 1 % of the steady force, the tail adds what coarse_step throughout adds (0.1 mJ)"}
    stretch_tolerance: {value: 1e-3, source: "assumption: steady when every disc's normal force is within 0.1 % of its preloaded value and the axial velocity moved by less than 0.1 % over the last check (the criterion named in the speed issue)"}
  output:
    solution_file: {value: false, source: "off by default: positions of a 1 s case at the default period are ~8 MB"}
    solution_write_period: {value: 2e-4 s, source: "assumption: 5 kHz replay resolves a disc's ~5 ms weld passage at 3.5 m/s with ~15 frames"}
    energy: {value: true, source: "record the ~160 energy sensors and form the energy balance; false (sweeps) leaves them out, the four energy columns are then NaN and the summary's energy_balance_residual null"}
    timeseries: {value: parquet, source: "measured (studies/paper_velocity.yaml, three 1 s cases): timeseries.parquet (zstd; float32 where 6e-8 relative rounding is far below the ~1 % step-convergence error, float64 for time, axial position and energies) is ~4.2 MB per case against ~30 MB of timeseries.csv (the three-case study folder 14 MB instead of 97 MB); csv writes the older format, none no series (the summary's peaks are computed before writing either way; the report then leaves out the figures that need a series)"}
