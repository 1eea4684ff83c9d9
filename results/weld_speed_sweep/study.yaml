name: weld_speed_sweep
description: >-
  Weld height 1-4 mm x motion velocity 0.5-4 m/s (4 x 8 = 32 cases), centre of mass in the middle.
  The drive holds the set velocity (drive.mode velocity): with the paper's open-loop force pulses the
  PIG rolls back from a 4 mm bead at 0.5 m/s and the rear disc never reaches it. end_time 1.5 s: at
  0.5 m/s the rear disc meets the weld at about 1.15 s (preload prediction), later where the bead
  slows the PIG (1.27 s at 4 mm), with its ringing inside the record; faster cases simply run on past
  the weld. Contact law: the parameter set's (impact). Steps: the set's weld-window schedule with its
  converged fine step (1.25e-5 s across each passage); a window lasts until the body has travelled
  past the bead, so the ~0.1 s climb of a 4 mm bead at 0.5 m/s stays in fine steps. The step ladders
  at 0.5 and 4 m/s over a 4 mm bead in studies/step_convergence.yaml bound this sweep's corners.
parameters: paper
set: {body.com_offset: 0 mm, drive.mode: velocity}
solver: {type: generalized_alpha, spectral_radius: 0.8, end_time: 1.5 s}   # step and schedule: the set's
sweep:
  weld.height: [1 mm, 2 mm, 3 mm, 4 mm]
  drive.velocity: [0.5 m/s, 1 m/s, 1.5 m/s, 2 m/s, 2.5 m/s, 3 m/s, 3.5 m/s, 4 m/s]
