# Mechanism 1 of the fidelity review: a stiff lip-on-bead impact as ADAMS computes it.
# Run: pig-exudyn run studies/adams_impact_convergence.yaml --jobs 2
#
# Hypothesis: the paper's axial peaks (9.09 / 19.63 / 20.06 g, Sec. 5.1 (1)) are the impact of a rod tip on
# the bead under ADAMS View's default solid-to-solid contact (the parameter set adams_defaults: IMPACT,
# k = 1e5 N/mm^2.2, e = 2.2, c_max = 10 N*s/mm over d_max = 0.1 mm, ADAMS friction). A Hertz-type impact peak
# grows as v^(2e/(e+1)) = v^1.375: x2.02 from 1.5 to 2.5 m/s against the paper's x2.16.
# Numerics: the contact is ~4 orders stiffer than the paper set's (linearised at 20-500 N per tip,
# 2e6-1.2e7 N/m: a tip rings at 3-8 kHz), so the ladder halves the fine step of the weld windows from
# 1e-5 s down to 6.25e-7 s (about 20 steps per contact period) and a peak counts as converged where the two
# finest steps agree within 2 %. 0.5 s: both discs pass the weld at every speed (as step_convergence).
name: adams_impact_convergence
description: >-
  ADAMS View's default contact (parameter set adams_defaults) at 1.5, 2.5 and 3.5 m/s, paper drive, centre
  of mass in the middle: a ladder of weld-window steps 1e-5 / 5e-6 / 2.5e-6 / 1.25e-6 / 6.25e-7 s
  (generalized-alpha), each peak's convergence, read raw, through CFC 60 and at 250 Hz over the sampling phase.
parameters: adams_defaults
set: {drive.mode: paper, body.com_offset: 0 mm}
solver: {end_time: 0.5 s, type: generalized_alpha, schedule: weld_windows}
compare: [drive.velocity, solver.step]
cases:
  - {name: v1.5_h1e-5, set: {drive.velocity: 1.5 m/s, solver.step: 1e-5 s}}
  - {name: v1.5_h5e-6, set: {drive.velocity: 1.5 m/s, solver.step: 5e-6 s}}
  - {name: v1.5_h2.5e-6, set: {drive.velocity: 1.5 m/s, solver.step: 2.5e-6 s}}
  - {name: v1.5_h1.25e-6, set: {drive.velocity: 1.5 m/s, solver.step: 1.25e-6 s}}
  - {name: v1.5_h6.25e-7, set: {drive.velocity: 1.5 m/s, solver.step: 6.25e-7 s}}
  - {name: v2.5_h1e-5, set: {drive.velocity: 2.5 m/s, solver.step: 1e-5 s}}
  - {name: v2.5_h5e-6, set: {drive.velocity: 2.5 m/s, solver.step: 5e-6 s}}
  - {name: v2.5_h2.5e-6, set: {drive.velocity: 2.5 m/s, solver.step: 2.5e-6 s}}
  - {name: v2.5_h1.25e-6, set: {drive.velocity: 2.5 m/s, solver.step: 1.25e-6 s}}
  - {name: v2.5_h6.25e-7, set: {drive.velocity: 2.5 m/s, solver.step: 6.25e-7 s}}
  - {name: v3.5_h1e-5, set: {drive.velocity: 3.5 m/s, solver.step: 1e-5 s}}
  - {name: v3.5_h5e-6, set: {drive.velocity: 3.5 m/s, solver.step: 5e-6 s}}
  - {name: v3.5_h2.5e-6, set: {drive.velocity: 3.5 m/s, solver.step: 2.5e-6 s}}
  - {name: v3.5_h1.25e-6, set: {drive.velocity: 3.5 m/s, solver.step: 1.25e-6 s}}
  - {name: v3.5_h6.25e-7, set: {drive.velocity: 3.5 m/s, solver.step: 6.25e-7 s}}
