name: weld_speed_sweep
description: >-
  Weld height 1-4 mm x motion velocity 0.5-4 m/s (4 x 8 = 32 cases), centre of mass in the middle.
  The drive holds the set velocity (drive.mode velocity): with the paper's open-loop force pulses the
  PIG rolls back from a 4 mm bead at 0.5 m/s and the rear disc never reaches it. end_time 1.5 s: at
  0.5 m/s the rear disc meets the weld at about 1.15 s (preload prediction), later where the bead
  slows the PIG (1.27 s at 4 mm), with its ringing inside the record; faster cases simply run on past
  the weld. Contact law: the parameter set's (impact). Fixed steps of 5e-5 s, not the set's
  weld_windows schedule: that schedule puts its fine steps where the preload predicts the passages,
  and where the bead slows the PIG (0.5 m/s, 3-4 mm: the rear disc 0.1 s later than predicted) the
  contact falls into coarse 2e-4 s steps (axial peak 49 g instead of 7.5 g with fixed 1.25e-5 s at
  4 mm). 5e-5 s keeps the cost sane; it read the 3.5 m/s axial peak 4 % low in the step-convergence
  study. Outside 1.5-3.5 m/s and above 2 mm the cases lie outside that study's coverage, and say so.
parameters: paper
set: {body.com_offset: 0 mm, drive.mode: velocity}
solver: {type: generalized_alpha, spectral_radius: 0.8, schedule: fixed, step: 5e-5 s, end_time: 1.5 s}
sweep:
  weld.height: [1 mm, 2 mm, 3 mm, 4 mm]
  drive.velocity: [0.5 m/s, 1 m/s, 1.5 m/s, 2 m/s, 2.5 m/s, 3 m/s, 3.5 m/s, 4 m/s]
