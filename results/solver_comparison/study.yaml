name: solver_comparison
description: >-
  One paper case (1.5 m/s, centre of mass in the middle; 0.5 s, both discs pass the weld) with
  generalized-alpha at spectral radii 0.6, 0.8, 1.0 and the implicit trapezoidal rule, each on a
  ladder of steps; the finest generalized-alpha run (rho 0.8, 1.25e-5 s) is the reference.
parameters: paper
set: {drive.velocity: 1.5 m/s, body.com_offset: 0 mm, drive.mode: paper}
solver: {end_time: 0.5 s}
compare: [solver.type, solver.spectral_radius, solver.step]
cases:
  - {name: ga08_h1e-4, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.8, solver.step: 1e-4 s}}
  - {name: ga08_h5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.8, solver.step: 5e-5 s}}
  - {name: ga08_h2.5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.8, solver.step: 2.5e-5 s}}
  - {name: ga08_h1.25e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.8, solver.step: 1.25e-5 s}}
  - {name: ga06_h1e-4, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.6, solver.step: 1e-4 s}}
  - {name: ga06_h5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.6, solver.step: 5e-5 s}}
  - {name: ga06_h2.5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 0.6, solver.step: 2.5e-5 s}}
  - {name: ga10_h5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 1.0, solver.step: 5e-5 s}}
  - {name: ga10_h2.5e-5, set: {solver.type: generalized_alpha, solver.spectral_radius: 1.0, solver.step: 2.5e-5 s}}
  - {name: trap_h1e-4, set: {solver.type: trapezoidal, solver.step: 1e-4 s}}
  - {name: trap_h5e-5, set: {solver.type: trapezoidal, solver.step: 5e-5 s}}
  - {name: trap_h2.5e-5, set: {solver.type: trapezoidal, solver.step: 2.5e-5 s}}
