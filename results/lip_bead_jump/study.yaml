# Mechanism 3 of the fidelity review: the lip jumps the bead.
# Run: pig-exudyn run studies/lip_bead_jump.yaml --jobs 2
#
# Hypothesis: a rod tip can follow the bead's back face only while the disc pushes it outward faster than
# the surface falls away: its centripetal need v^2 / (R_w + r_tip) (R_w = 7.25 mm, the bead's arc of Eq. 17;
# r_tip = 3 mm) against what the disc's restoring force gives its effective mass. Above that speed the tip
# leaves the back face, the rebound half of the axial impulse (the back face pushing the PIG forward) is
# lost, and the axial peak stops growing: the paper's 9.09 -> 19.63 -> 20.06 g (Sec. 5.1 (1)). The paper
# gives no rod mass (the paper set assumes 5 g), so the rod mass is swept with the speed.
# Read: per disc, the axial velocity change the bead gives through the discs (the body's axial acceleration
# less the drive's deviation from steady, over its mass) over the front face (first touch to the tip over
# the bead's crest) and over the back face (crest to last touch), and the tips' time off the wall.
# Drive: the paper drive without pulses (drive.pulse_amplitude 0 N): a constant push equal to the steady
# friction, so every axial change comes through the discs. 0.5 s: both discs pass the weld at 1.5 m/s.
# Numerics: the set's converged fine step (1.25e-5 s over each passage; converged to 6.25e-6 s up to
# 3.5 m/s, results/step_convergence); at 6.5 m/s a tip crosses the bead in 1.5 ms, so the two corner cases
# of the fastest speed are run again at half the step.
name: lip_bead_jump
description: >-
  Speed 1.5-6.5 m/s x rod mass 5 / 10 / 20 g, the paper set without drive pulses, centre of mass in the
  middle: the axial velocity change through the discs over the bead's front and back face per disc, the
  tips' lift-off, the axial peak; the fastest speed's corners again at half the fine step.
parameters: paper
set: {drive.mode: paper, drive.pulse_amplitude: 0 N, body.com_offset: 0 mm}
solver: {end_time: 0.5 s}
compare: [drive.velocity, disc.rod_mass, solver.step]
cases:
  - {name: v1.5_rod5g, set: {drive.velocity: 1.5 m/s, disc.rod_mass: 5 g}}
  - {name: v2.5_rod5g, set: {drive.velocity: 2.5 m/s, disc.rod_mass: 5 g}}
  - {name: v3.5_rod5g, set: {drive.velocity: 3.5 m/s, disc.rod_mass: 5 g}}
  - {name: v5_rod5g, set: {drive.velocity: 5 m/s, disc.rod_mass: 5 g}}
  - {name: v6.5_rod5g, set: {drive.velocity: 6.5 m/s, disc.rod_mass: 5 g}}
  - {name: v1.5_rod10g, set: {drive.velocity: 1.5 m/s, disc.rod_mass: 10 g}}
  - {name: v2.5_rod10g, set: {drive.velocity: 2.5 m/s, disc.rod_mass: 10 g}}
  - {name: v3.5_rod10g, set: {drive.velocity: 3.5 m/s, disc.rod_mass: 10 g}}
  - {name: v5_rod10g, set: {drive.velocity: 5 m/s, disc.rod_mass: 10 g}}
  - {name: v6.5_rod10g, set: {drive.velocity: 6.5 m/s, disc.rod_mass: 10 g}}
  - {name: v1.5_rod20g, set: {drive.velocity: 1.5 m/s, disc.rod_mass: 20 g}}
  - {name: v2.5_rod20g, set: {drive.velocity: 2.5 m/s, disc.rod_mass: 20 g}}
  - {name: v3.5_rod20g, set: {drive.velocity: 3.5 m/s, disc.rod_mass: 20 g}}
  - {name: v5_rod20g, set: {drive.velocity: 5 m/s, disc.rod_mass: 20 g}}
  - {name: v6.5_rod20g, set: {drive.velocity: 6.5 m/s, disc.rod_mass: 20 g}}
  - {name: v6.5_rod5g_h6.25e-6, set: {drive.velocity: 6.5 m/s, disc.rod_mass: 5 g, solver.step: 6.25e-6 s}}
  - {name: v6.5_rod20g_h6.25e-6, set: {drive.velocity: 6.5 m/s, disc.rod_mass: 20 g, solver.step: 6.25e-6 s}}
