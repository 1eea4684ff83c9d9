name: weld_sweep_step_convergence
description: >-
  Grid (step) convergence at the corners of the weld speed sweep (studies/weld_speed_sweep.yaml): 0.5 and
  4 m/s over a 4 mm bead, constant-flow drive (with the paper's open-loop pulses the PIG rolls back from
  a 4 mm bead at 0.5 m/s), IMPACT law with exponent 1 (the set's), a ladder of fine steps 5e-5 /
  2.5e-5 / 1.25e-5 / 6.25e-6 / 3.125e-6 s under the weld-window schedule (generalized-alpha). At
  0.5 m/s the front disc climbs the bead for ~0.1 s, four times its predicted window, and the rear disc
  meets it at ~1.27 s: 1.5 s simulated; at 4 m/s 0.5 s. The box inside which the shipped step is shown
  converged (studies/step_convergence.yaml, reference/convergence_coverage.yaml) is not widened by
  these corners alone.
parameters: paper
set: {drive.mode: velocity, body.com_offset: 0 mm, weld.height: 4 mm, contact.law: impact, contact.exponent: 1}
solver: {type: generalized_alpha, schedule: weld_windows}
compare: [drive.velocity, solver.step]
cases:
  - {name: v0.5_h5e-5, set: {drive.velocity: 0.5 m/s, solver.step: 5e-5 s, solver.end_time: 1.5 s}}
  - {name: v0.5_h2.5e-5, set: {drive.velocity: 0.5 m/s, solver.step: 2.5e-5 s, solver.end_time: 1.5 s}}
  - {name: v0.5_h1.25e-5, set: {drive.velocity: 0.5 m/s, solver.step: 1.25e-5 s, solver.end_time: 1.5 s}}
  - {name: v0.5_h6.25e-6, set: {drive.velocity: 0.5 m/s, solver.step: 6.25e-6 s, solver.end_time: 1.5 s}}
  - {name: v0.5_h3.125e-6, set: {drive.velocity: 0.5 m/s, solver.step: 3.125e-6 s, solver.end_time: 1.5 s}}
  - {name: v4_h5e-5, set: {drive.velocity: 4 m/s, solver.step: 5e-5 s, solver.end_time: 0.5 s}}
  - {name: v4_h2.5e-5, set: {drive.velocity: 4 m/s, solver.step: 2.5e-5 s, solver.end_time: 0.5 s}}
  - {name: v4_h1.25e-5, set: {drive.velocity: 4 m/s, solver.step: 1.25e-5 s, solver.end_time: 0.5 s}}
  - {name: v4_h6.25e-6, set: {drive.velocity: 4 m/s, solver.step: 6.25e-6 s, solver.end_time: 0.5 s}}
  - {name: v4_h3.125e-6, set: {drive.velocity: 4 m/s, solver.step: 3.125e-6 s, solver.end_time: 0.5 s}}
