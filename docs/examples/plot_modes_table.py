"""
A table of modes
================

:func:`pig_exudyn.compute_modes` linearises the full model at its preloaded equilibrium (steady
sliding at the set velocity, gravity on) and classifies every mode: rigid motions of the body,
heave and pitch on the discs, and the discs' own modes with their nodal diameters. No time
integration is needed, so this is quick.
"""

import tempfile
from pathlib import Path

import pig_exudyn as pig

STUDY = """
name: modes
parameters: paper
set: {drive.velocity: 1.5 m/s}
"""
path = Path(tempfile.mkdtemp()) / "modes.yaml"
path.write_text(STUDY)
case = pig.load_study(path).cases[0]
modal = pig.compute_modes(case.config, name=case.name, sliding=False, compare_exudyn=False)

print(f"{modal.coordinates} coordinates, {modal.constraints} constraint equations")
print(f"{'mode':>4s}  {'frequency [Hz]':>14s}  kind")
for mode in modal.modes[:16]:
    print(f"{mode.order:4d}  {mode.frequency_hz:14.2f}  {mode.label}")
