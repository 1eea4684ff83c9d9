"""
Contact laws compared
=====================

The tips' normal contact law is one key, ``contact.law``: ``kelvin`` (linear spring-damper),
``hunt_crossley`` or ``impact`` (the ADAMS IMPACT form, the shipped default: its damping is ramped
in over ``contact.damping_depth``, so the force is continuous at touch-down). A ``cases:`` list
runs the 1.5 m/s case (bead 0.15 m ahead, 0.1 s) with the kelvin and the impact law.
"""

import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import pig_exudyn as pig  # noqa: E402
from pig_exudyn.analysis.metrics import METRIC_BY_KEY, weld_contact_time  # noqa: E402

STUDY = """
name: contact_laws
parameters: paper
set: {drive.mode: paper, drive.velocity: 1.5 m/s, weld.position: 0.15 m}
solver: {end_time: 0.1 s}
cases:
  - {name: kelvin, set: {contact.law: kelvin}}
  - {name: impact, set: {contact.law: impact}}
"""
path = Path(tempfile.mkdtemp()) / "contact_laws.yaml"
path.write_text(STUDY)
study = pig.load_study(path)
results = {case.name: pig.run_case(case.config, name=case.name) for case in study.cases}

for key in ("peak_axial_acc_com_g", "peak_vertical_acc_front_g", "peak_pitch_acc_com_deg_s2"):
    metric = METRIC_BY_KEY[key]
    values = ", ".join(f"{n} {metric.from_si(abs(r.series[metric.column]).max()):.3f}" for n, r in results.items())
    print(f"{metric.label} [{metric.unit}]: {values}")

# %%
# The normal force of the front disc's tips on wall and bead, summed, as the disc rides over it.
fig, ax = plt.subplots(figsize=(7, 3.5))
for name, result in results.items():
    t = result.series.time
    contact = weld_contact_time(t, result.series["weld_force_front_disc_n"])
    near = (t > contact - 0.003) & (t < contact + 0.012)
    ax.plot((t[near] - contact) * 1e3, result.series["normal_force_front_disc_n"][near], label=name)
ax.set_xlabel("time from the front disc's weld contact (peak bead force) [ms]")
ax.set_ylabel("normal force, front disc [N]")
ax.legend()
fig.tight_layout()
