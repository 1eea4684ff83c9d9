name: paper_velocity
description: Paper section 5.1 - three motion velocities, centre of mass in the middle
parameters: paper
set: {weld.height: 2 mm, body.com_offset: 0 mm, drive.mode: paper}
solver: {type: generalized_alpha, spectral_radius: 0.8, end_time: 1 s}   # step and schedule: the parameter set's converged defaults
sweep: {drive.velocity: [1.5 m/s, 2.5 m/s, 3.5 m/s]}
