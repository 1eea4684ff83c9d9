name: line_bore_step
description: >-
  A bore step on a line - 100 m of natural-gas line (the paper's PIG and bore, 5 MPa, 2 m/s set by the
  inlet's mass flow) whose wall thickens at 50 m: the bore narrows by 0.8 mm in radius over a 30 degree
  taper (assumption: a heavier-wall crossing, 9.5 to 10.3 mm wall; ASME B31.4/B31.8 allow tapers of 14
  to 30 degrees), the 8 girth welds drawn from the seed as in line_method_100m. The discs pass the taper
  and then slide squeezed 1.3 mm instead of 0.5 mm: the reduced line takes the step's work and the
  higher friction past it, every feature past the step is passed in the narrower bore; run both ways -
  continuous (one multibody run over the stepped wall and every weld) and two_scale - and compared
  feature by feature
parameters: paper
set: {drive.mode: flow, flow.medium: natural_gas, flow.pressure: 5 MPa, drive.velocity: 2 m/s}
solver: {type: generalized_alpha, spectral_radius: 0.8, window_margin: 20 ms}
line:
  length: 100 m
  joint_length: 12.2 m
  joint_jitter: 0.3 m
  seed: 7
  bead_height: {mean: 1.2 mm, spread: 0.3 mm, bound: 1.6 mm}
  features:
    - {kind: bore_step, position: 50 m, step: -0.8 mm}
  method: both
  cell_length: 2 m
  table_speeds: [1.5 m/s, 2 m/s, 2.5 m/s]
  passages: all
