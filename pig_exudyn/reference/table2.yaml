# Paper Table 2: the first eight modes of the ADAMS model, and the rule that pairs each with a mode
# of the linearised model (read by pig_exudyn.analysis.modal.load_table2).
#
# order:         Table 2 order (1-based)
# frequency_hz:  as printed [Hz]
# modes, rank:   the model mode compared with it: the rank-th lowest (1-based) of the modes whose kind
#                is one of `modes` ("elastic" = any mode at or above the rigid-mode limit, "rigid" =
#                any below it, "disc" = any disc mode; see pig_exudyn.analysis.modal.ModeSelector)
# fitted:        used as a calibration target by the shipped calibration (studies/calibrate_table2.yaml)
# matching_rule: the rule in words; {rigid_mode_hz} is replaced by the rigid-mode limit [Hz]
source: paper Table 2 (first eight modes of the ADAMS model)
matching_rule: >-
  Table 2's 1st and 2nd modes are rigid-body modes (model: rigid axial, rigid roll, below
  {rigid_mode_hz} Hz); its 4th/5th (38.55, 40.77 Hz) are the model's heave and lateral modes in
  frequency order, its 6th/7th (63.55, 67.25 Hz) its pitch and yaw modes in frequency order, its 8th
  (470.16 Hz) its lowest disc mode; its 3rd (2.75 Hz) has no counterpart in the model (nothing lies
  between the rigid modes and the heave/lateral pair) and is shown against the lowest elastic mode,
  not fitted.
modes:
  - {order: 1, frequency_hz: 1.84e-13, modes: [rigid axial], rank: 1, fitted: false,
     note: "rigid-body mode: free axial motion"}
  - {order: 2, frequency_hz: 5.34e-8, modes: [rigid roll], rank: 1, fitted: false,
     note: "rigid-body mode: free roll"}
  - {order: 3, frequency_hz: 2.75, modes: [elastic], rank: 1, fitted: false,
     note: "no counterpart: the model has no mode between its rigid modes and its heave/lateral pair
       (shown: its lowest elastic mode); not fitted"}
  - {order: 4, frequency_hz: 38.55, modes: [heave, lateral], rank: 1, fitted: true,
     note: "lower of the body-translation pair"}
  - {order: 5, frequency_hz: 40.77, modes: [heave, lateral], rank: 2, fitted: true,
     note: "upper of the body-translation pair"}
  - {order: 6, frequency_hz: 63.55, modes: [pitch, yaw], rank: 1, fitted: true,
     note: "lower of the body-tilt pair"}
  - {order: 7, frequency_hz: 67.25, modes: [pitch, yaw], rank: 2, fitted: true,
     note: "upper of the body-tilt pair"}
  - {order: 8, frequency_hz: 470.16, modes: [disc], rank: 1, fitted: true,
     note: "the lowest disc mode (first mode above the body modes)"}
