# Which unstated parameters drive the paper's headline responses (Sec. 5.1): Morris screening.
# Run: pig-exudyn run studies/fidelity_screening.yaml --jobs 2     (234 cases; the fidelity page reads it)
#
# Every range is physical, with its reason:
#   contact.stiffness      3e4-1e6 N/m (log): Hertz contact of a 1-6 mm polyurethane tip (E 20-80 MPa) on
#                          steel, linearised at 5-50 N; the paper set's 1e5 N/m sits inside. (ADAMS View's
#                          default, 1e5 N/mm^2.2, is a steel-on-steel value: issue evidence 41-50 g.)
#   contact.damping        5-300 N*s/m (log): 0.1-5 x critical damping of a 10 g block+rod on 1e5 N/m
#   contact.damping_depth  0.02-0.5 mm (log): over how much penetration the damping ramps in. This spans the
#                          law family at exponent 1: -> 0 is the kelvin law (damping switched on at touch-down);
#                          beyond the ~0.2 mm preload penetration it behaves like Hunt-Crossley (damping ~ depth)
#   contact.tip_radius     1-6 mm: rounded lip edge of a 4 mm lip (paper: not given)
#   disc.rod_length        12-22 mm: free lip length of a 150 mm sealing disc (sets the axial tip stiffness k3/l^2)
#   disc.block_mass        1-20 g (log): an eighth of a 10-160 g disc body
#   disc.rod_mass          0.5-20 g (log): an eighth of a 4-160 g lip
#   disc.interference      0.2-0.6 mm: radial oversize of a sealing disc, 0.3-0.8 % of the 150 mm bore
#                          The upper ends of these two are a feasibility bound, not a guess: a rod is a column on
#                          its hinge spring and folds back when its tip preload F times its length l exceeds k3
#                          (Table 1: 20 N*mm/deg = 1.15 N*m/rad). At 1e6 N/m the tip carries ~73 N per mm of
#                          interference; 0.6 mm and 22 mm keep F*l below k3 (1.5 mm with 30 mm failed the preload)
#   disc.front_position    60-99 mm, disc.rear_position -99..-60 mm: the discs on the 200 mm body (Table 1), each
#                          sampled on its own (their spacing and their asymmetry about the centre both vary)
#   drive.pulse_amplitude  0-600 N: Fig. 5a gives the pulse shape but no scale; 600 N would lift 3.14 kg at 19 g
#   drive.pulse_velocity_exponent 0-2: whether the pulse grows with speed (0 no, 1 like the momentum, 2 like a
#                          dynamic pressure); the amplitude above is the pulse at 1.5 m/s
# Held: the contact law (impact, exponent 1: a stiffness in N/m^e changes its meaning with e, so e is compared
# as a discrete choice in the calibration), the drive mode (paper: friction + pulses; the velocity drive is a
# separate fit), Table 1's values, the weld (Table 1).
# Numerics: the parameter set's converged schedule (fine step 1.25e-5 s across each weld passage). That
# convergence was shown at contact stiffness <= 1e5 N/m; above it the cases say so (coverage warning) and the
# fidelity page checks the stiffest points of the screening at half the step.
name: fidelity_screening
description: >-
  Morris screening (6 trajectories, 12 keys: 78 points, each at 1.5, 2.5 and 3.5 m/s) of the parameters
  the paper does not state, centre of mass in the middle, paper drive, 1 s as the paper.
parameters: paper
set: {body.com_offset: 0 mm, drive.mode: paper, output.energy: false}
solver: {end_time: 1 s}
design:
  method: morris
  trajectories: 6
  levels: 4
  seed: 14
  ranges:
    contact.stiffness: {min: 3e4 N/m, max: 1e6 N/m, scale: log}
    contact.damping: {min: 5 N*s/m, max: 300 N*s/m, scale: log}
    contact.damping_depth: {min: 0.02 mm, max: 0.5 mm, scale: log}
    contact.tip_radius: [1 mm, 6 mm]
    disc.rod_length: [12 mm, 22 mm]
    disc.block_mass: {min: 1 g, max: 20 g, scale: log}
    disc.rod_mass: {min: 0.5 g, max: 20 g, scale: log}
    disc.interference: [0.2 mm, 0.6 mm]
    disc.front_position: [60 mm, 99 mm]
    disc.rear_position: [-99 mm, -60 mm]
    drive.pulse_amplitude: [0 N, 600 N]
    drive.pulse_velocity_exponent: [0, 2]
  at: {drive.velocity: [1.5 m/s, 2.5 m/s, 3.5 m/s]}
