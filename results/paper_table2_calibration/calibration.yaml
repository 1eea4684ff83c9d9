# Calibration of the parameters the paper does not state to its Table 2 (modes of the ADAMS model).
# Run: pig-exudyn calibrate studies/calibrate_table2.yaml --jobs 2
# Writes ./parameters/paper_table2.yaml (a user folder on the parameter-set search path; another
# with --parameters-dir) and the report folder results/paper_table2_calibration/ (calibration.json,
# calibration.md, a copy of the set). The package ships this calibration's result as its own set
# pig_exudyn/config/parameters/paper_table2.yaml, which `parameters: paper_table2` loads first; a set
# recalibrated here loads by that name only under a new `name:` (the command says so when it runs).
#
# Matching rule (pig_exudyn/reference/table2.yaml, read by pig_exudyn.analysis.modal): Table 2's 1st
# and 2nd modes are rigid-body modes (the model's free axial motion and roll); its 4th/5th are the
# model's heave and lateral modes in frequency order, its 6th/7th its pitch and yaw modes in frequency
# order, its 8th the model's lowest disc mode. Its 3rd (2.75 Hz) has no counterpart: the model has
# nothing between its rigid modes and its heave/lateral pair; it is listed with weight 0 (reported,
# not fitted).
#
# Fitted (unstated in the paper, each with physical bounds): the tip contact stiffness (sets the disc
# supports: heave, lateral, pitch, yaw), the rod mass (rod flapping, the lowest disc mode) and the
# disc planes' distance from the centre, front and rear mirrored (the tilt/translation frequency
# ratio: Table 2's 1.65 is out of reach with discs 160 mm apart, which give ~1.40; with the spacing
# fixed the best fit leaves +-5..10 %). The five fitted entries carry three independent pieces of
# information (the translation pair, the tilt pair - each pair is split by 5.6 % in Table 2, which a
# model symmetric about its axis cannot reproduce - and the disc mode), so three parameters are fitted.
# Not fitted: the rod length (with the rod mass it only sets the flapping frequency: a fourth
# parameter is degenerate and runs to a bound), the block mass (no target is sensitive to it:
# d ln f / d ln m_block < 0.02 for all), Table 1's values.
# Cross-check of the spacing: the drive-force spectrum of Fig. 5b peaks first at 7.9 Hz, one pulse
# per disc passage: at 1.5 m/s that is 190 mm between the discs (the 9.4 Hz of Sec. 5.1 gave 160 mm).
name: paper_table2
description: >-
  The paper set with the tip contact stiffness, the rod mass and the (mirrored) disc positions
  calibrated to the modal frequencies of Table 2 (linearised at the preloaded
  equilibrium, pig_exudyn.simulate.linearise).
parameters: paper
set: {body.com_offset: 0 mm}
fit:
  contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}
  disc.rod_mass: {start: 5 g, min: 0.5 g, max: 20 g}
  disc.front_position: {start: 80 mm, min: 60 mm, max: 99 mm, link: {disc.rear_position: -1}}
targets:
  - {name: table2_mode3, frequency: 2.75 Hz, modes: [elastic], rank: 1, weight: 0, source: "Table 2, 3rd mode",
     note: "no counterpart in the model (compared with its lowest elastic mode); not fitted"}
  - {name: table2_mode4, frequency: 38.55 Hz, modes: [heave, lateral], rank: 1, source: "Table 2, 4th mode"}
  - {name: table2_mode5, frequency: 40.77 Hz, modes: [heave, lateral], rank: 2, source: "Table 2, 5th mode"}
  - {name: table2_mode6, frequency: 63.55 Hz, modes: [pitch, yaw], rank: 1, source: "Table 2, 6th mode"}
  - {name: table2_mode7, frequency: 67.25 Hz, modes: [pitch, yaw], rank: 2, source: "Table 2, 7th mode"}
  - {name: table2_mode8, frequency: 470.16 Hz, modes: [disc], rank: 1, source: "Table 2, 8th mode"}
optimizer: {max_evaluations: 80, relative_step: 0.01, tolerance: 1e-6}
