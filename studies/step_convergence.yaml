name: step_convergence
description: >-
  Grid (step) convergence of the reported peaks at 1.5, 2.5 and 3.5 m/s for the Kelvin contact law and
  the IMPACT law with exponent 1 (the same linear penalty, damping ramped in over the first 0.1 mm):
  a ladder of fine steps 5e-5 / 2.5e-5 / 1.25e-5 / 6.25e-6 / 3.125e-6 s under the weld-window schedule
  (generalized-alpha), each peak's observed order, Richardson extrapolate and GCI; at the shipped
  step, the trapezoidal rule against generalized-alpha and the schedule against the fixed fine step.
  0.5 s: both discs pass the weld at every speed.
parameters: paper
set: {drive.mode: paper, body.com_offset: 0 mm, contact.exponent: 1}
solver: {end_time: 0.5 s, type: generalized_alpha, schedule: weld_windows}
compare: [contact.law, drive.velocity, solver.type, solver.schedule, solver.step]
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
