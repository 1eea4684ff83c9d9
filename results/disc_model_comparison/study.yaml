name: disc_model_comparison
description: >-
  The paper's 8-segment sealing disc against its rim as a flexible ANCF ring (disc.model:
  ancf_ring, pig_exudyn.model.ancf) of 8, 16, 32 and 64 cable elements, at 1.5 and 3.5 m/s
  (centre of mass in the middle, paper drive). The ring hangs on the body by the segment disc's
  k1/c1 and k3/c3 per unit length and replaces k2 by its own hoop stiffness (E A sized to match).
  Every ring mesh keeps the same 64 contact points, 7.1 mm apart (8, 4, 2, 1 per element), so
  refining the mesh refines the beam alone. 0.5 s covers both weld passages at both velocities
  (front and rear disc at ~0.28 and ~0.39 s at 1.5 m/s, ~0.12 and ~0.16 s at 3.5 m/s). Both
  disc models evaluate their contact in one compiled call (contact.evaluation: vectorised), so
  the wall times compare the models, not Python against compiled code. Both run in redundant
  coordinates (model.coordinates), the one form the ring has, so the wall times compare like with like.
  Tables of peaks, wall time and the ring's mesh convergence of the axial peak:
  python -m pig_exudyn.analysis.disc_models results/disc_model_comparison
parameters: paper
set: {weld.height: 2 mm, body.com_offset: 0 mm, drive.mode: paper, contact.evaluation: vectorised, model.coordinates: redundant}
solver: {end_time: 0.5 s}
compare: [disc.model, disc.ancf.elements]
cases:
  - {name: v1.5_segments, set: {drive.velocity: 1.5 m/s}}
  - {name: v1.5_ring8, set: {drive.velocity: 1.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 8, disc.ancf.points_per_element: 8}}
  - {name: v1.5_ring16, set: {drive.velocity: 1.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 16, disc.ancf.points_per_element: 4}}
  - {name: v1.5_ring32, set: {drive.velocity: 1.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 32, disc.ancf.points_per_element: 2}}
  - {name: v1.5_ring64, set: {drive.velocity: 1.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 64, disc.ancf.points_per_element: 1}}
  - {name: v3.5_segments, set: {drive.velocity: 3.5 m/s}}
  - {name: v3.5_ring8, set: {drive.velocity: 3.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 8, disc.ancf.points_per_element: 8}}
  - {name: v3.5_ring16, set: {drive.velocity: 3.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 16, disc.ancf.points_per_element: 4}}
  - {name: v3.5_ring32, set: {drive.velocity: 3.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 32, disc.ancf.points_per_element: 2}}
  - {name: v3.5_ring64, set: {drive.velocity: 3.5 m/s, disc.model: ancf_ring, disc.ancf.elements: 64, disc.ancf.points_per_element: 1}}
