name: step_convergence
description: >-
  Grid (step) convergence of the reported peaks at 1.5, 2.5 and 3.5 m/s for the Kelvin contact law and
  the IMPACT law with exponent 1 (the same linear penalty, damping ramped in over the first 0.1 mm):
  a ladder of fine steps 5e-5 / 2.5e-5 / 1.25e-5 / 6.25e-6 / 3.125e-6 s under the weld-window schedule
  (generalized-alpha), each peak's observed order, Richardson extrapolate and GCI; at the shipped
  step, the trapezoidal rule against generalized-alpha and the schedule against the fixed fine step.
  0.5 s: both discs pass the weld at every speed. Two more ladders of the IMPACT law bound the weld
  speed sweep (studies/weld_speed_sweep.yaml): 0.5 and 4 m/s over a 4 mm bead with the constant-flow
  drive (with the paper's open-loop pulses the PIG rolls back from a 4 mm bead at 0.5 m/s); 1.5 s at
  0.5 m/s, where the rear disc meets the bead at ~1.27 s.
parameters: paper
set: {drive.mode: paper, body.com_offset: 0 mm, contact.exponent: 1}
solver: {end_time: 0.5 s, type: generalized_alpha, schedule: weld_windows}
compare: [contact.law, drive.velocity, weld.height, drive.mode, solver.type, solver.schedule, solver.step]
cases:
  - {name: kelvin_v1.5_h5e-5, set: {contact.law: kelvin, drive.velocity: 1.5 m/s, solver.step: 5e-5 s}}
  - {name: kelvin_v1.5_h2.5e-5, set: {contact.law: kelvin, drive.velocity: 1.5 m/s, solver.step: 2.5e-5 s}}
  - {name: kelvin_v1.5_h1.25e-5, set: {contact.law: kelvin, drive.velocity: 1.5 m/s, solver.step: 1.25e-5 s}}
  - {name: kelvin_v1.5_h6.25e-6, set: {contact.law: kelvin, drive.velocity: 1.5 m/s, solver.step: 6.25e-6 s}}
  - {name: kelvin_v1.5_h3.125e-6, set: {contact.law: kelvin, drive.velocity: 1.5 m/s, solver.step: 3.125e-6 s}}
  - {name: kelvin_v2.5_h5e-5, set: {contact.law: kelvin, drive.velocity: 2.5 m/s, solver.step: 5e-5 s}}
  - {name: kelvin_v2.5_h2.5e-5, set: {contact.law: kelvin, drive.velocity: 2.5 m/s, solver.step: 2.5e-5 s}}
  - {name: kelvin_v2.5_h1.25e-5, set: {contact.law: kelvin, drive.velocity: 2.5 m/s, solver.step: 1.25e-5 s}}
  - {name: kelvin_v2.5_h6.25e-6, set: {contact.law: kelvin, drive.velocity: 2.5 m/s, solver.step: 6.25e-6 s}}
  - {name: kelvin_v2.5_h3.125e-6, set: {contact.law: kelvin, drive.velocity: 2.5 m/s, solver.step: 3.125e-6 s}}
  - {name: kelvin_v3.5_h5e-5, set: {contact.law: kelvin, drive.velocity: 3.5 m/s, solver.step: 5e-5 s}}
  - {name: kelvin_v3.5_h2.5e-5, set: {contact.law: kelvin, drive.velocity: 3.5 m/s, solver.step: 2.5e-5 s}}
  - {name: kelvin_v3.5_h1.25e-5, set: {contact.law: kelvin, drive.velocity: 3.5 m/s, solver.step: 1.25e-5 s}}
  - {name: kelvin_v3.5_h6.25e-6, set: {contact.law: kelvin, drive.velocity: 3.5 m/s, solver.step: 6.25e-6 s}}
  - {name: kelvin_v3.5_h3.125e-6, set: {contact.law: kelvin, drive.velocity: 3.5 m/s, solver.step: 3.125e-6 s}}
  - {name: impact_v1.5_h5e-5, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 5e-5 s}}
  - {name: impact_v1.5_h2.5e-5, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 2.5e-5 s}}
  - {name: impact_v1.5_h1.25e-5, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 1.25e-5 s}}
  - {name: impact_v1.5_h6.25e-6, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 6.25e-6 s}}
  - {name: impact_v1.5_h3.125e-6, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 3.125e-6 s}}
  - {name: impact_v2.5_h5e-5, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 5e-5 s}}
  - {name: impact_v2.5_h2.5e-5, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 2.5e-5 s}}
  - {name: impact_v2.5_h1.25e-5, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 1.25e-5 s}}
  - {name: impact_v2.5_h6.25e-6, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 6.25e-6 s}}
  - {name: impact_v2.5_h3.125e-6, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 3.125e-6 s}}
  - {name: impact_v3.5_h5e-5, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 5e-5 s}}
  - {name: impact_v3.5_h2.5e-5, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 2.5e-5 s}}
  - {name: impact_v3.5_h1.25e-5, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 1.25e-5 s}}
  - {name: impact_v3.5_h6.25e-6, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 6.25e-6 s}}
  - {name: impact_v3.5_h3.125e-6, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 3.125e-6 s}}
  - {name: impact_v1.5_h1.25e-5_trapezoidal, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 1.25e-5 s, solver.type: trapezoidal}}
  - {name: impact_v2.5_h1.25e-5_trapezoidal, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 1.25e-5 s, solver.type: trapezoidal}}
  - {name: impact_v3.5_h1.25e-5_trapezoidal, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 1.25e-5 s, solver.type: trapezoidal}}
  - {name: impact_v1.5_h1.25e-5_fixed, set: {contact.law: impact, drive.velocity: 1.5 m/s, solver.step: 1.25e-5 s, solver.schedule: fixed}}
  - {name: impact_v2.5_h1.25e-5_fixed, set: {contact.law: impact, drive.velocity: 2.5 m/s, solver.step: 1.25e-5 s, solver.schedule: fixed}}
  - {name: impact_v3.5_h1.25e-5_fixed, set: {contact.law: impact, drive.velocity: 3.5 m/s, solver.step: 1.25e-5 s, solver.schedule: fixed}}
  - {name: impact_v0.5_w4mm_h5e-5, set: {contact.law: impact, drive.velocity: 0.5 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 5e-5 s, solver.end_time: 1.5 s}}
  - {name: impact_v0.5_w4mm_h2.5e-5, set: {contact.law: impact, drive.velocity: 0.5 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 2.5e-5 s, solver.end_time: 1.5 s}}
  - {name: impact_v0.5_w4mm_h1.25e-5, set: {contact.law: impact, drive.velocity: 0.5 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 1.25e-5 s, solver.end_time: 1.5 s}}
  - {name: impact_v0.5_w4mm_h6.25e-6, set: {contact.law: impact, drive.velocity: 0.5 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 6.25e-6 s, solver.end_time: 1.5 s}}
  - {name: impact_v0.5_w4mm_h3.125e-6, set: {contact.law: impact, drive.velocity: 0.5 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 3.125e-6 s, solver.end_time: 1.5 s}}
  - {name: impact_v4_w4mm_h5e-5, set: {contact.law: impact, drive.velocity: 4 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 5e-5 s}}
  - {name: impact_v4_w4mm_h2.5e-5, set: {contact.law: impact, drive.velocity: 4 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 2.5e-5 s}}
  - {name: impact_v4_w4mm_h1.25e-5, set: {contact.law: impact, drive.velocity: 4 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 1.25e-5 s}}
  - {name: impact_v4_w4mm_h6.25e-6, set: {contact.law: impact, drive.velocity: 4 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 6.25e-6 s}}
  - {name: impact_v4_w4mm_h3.125e-6, set: {contact.law: impact, drive.velocity: 4 m/s, weld.height: 4 mm, drive.mode: velocity, solver.step: 3.125e-6 s}}
