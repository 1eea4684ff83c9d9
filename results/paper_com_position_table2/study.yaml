name: paper_com_position_table2
description: Paper section 5.2 with the parameter set calibrated to Table 2 (paper_table2) - centre of mass front, middle, rear at 1.5 m/s
parameters: paper_table2
# the paper gives no offsets for "front" and "rear": assumption +-40 mm, half-way to each disc plane
set: {weld.height: 2 mm, drive.velocity: 1.5 m/s, drive.mode: paper}
solver: {type: generalized_alpha, spectral_radius: 0.8, end_time: 1 s}   # step and schedule: the parameter set's converged defaults
cases:
  - {name: com_front, set: {body.com_offset: 40 mm}}
  - {name: com_middle, set: {body.com_offset: 0 mm}}
  - {name: com_rear, set: {body.com_offset: -40 mm}}
