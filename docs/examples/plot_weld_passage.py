"""
Axial acceleration around the weld
==================================

One case of the paper's velocity study (section 5.1: 1.5 m/s, centre of mass in the middle,
2 mm bead) shortened to 0.1 s, with the bead 0.15 m ahead so the front disc reaches it after about
45 ms. The axial acceleration at the centre of mass is shown at step resolution and through the
CFC 60 filter the reports quote by default, around the front disc's weld contact time (the instant
its bead force peaks, as in ``summary.json``).
"""

import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import pig_exudyn as pig  # noqa: E402
from pig_exudyn.analysis.filters import apply_filter, low_pass_filter  # noqa: E402
from pig_exudyn.analysis.metrics import peak_abs, si_to_g, weld_contact_time  # noqa: E402

# %%
# A study file names a parameter set and overrides, in any unit pint understands. Without a
# ``sweep:`` or ``cases:`` it is one case.
STUDY = """
name: weld_passage
parameters: paper
set: {drive.mode: paper, drive.velocity: 1.5 m/s, body.com_offset: 0 mm, weld.height: 2 mm,
      weld.position: 0.15 m}
solver: {type: generalized_alpha, spectral_radius: 0.8, end_time: 0.1 s}
"""
path = Path(tempfile.mkdtemp()) / "weld_passage.yaml"
path.write_text(STUDY)
study = pig.load_study(path)
case = study.cases[0]
print(case.name, "| fine step", case.config.solver.step, "s | schedule", case.config.solver.schedule)

# %%
# Solve it: build, preload to steady sliding, integrate over the weld-window step schedule.
result = pig.run_case(case.config, name=case.name)
series = result.series
time = series.time
axial = series["axial_acc_com_m_s2"]
filtered = apply_filter(axial, 1.0 / series.sample_step, low_pass_filter("CFC60"))
contact = weld_contact_time(time, series["weld_force_front_disc_n"])
window_start, window_end = result.steady.pulse_windows_s[0]
print(f"front disc: predicted contact window {window_start * 1e3:.1f}-{window_end * 1e3:.1f} ms")
print(f"front disc: bead force peaks at {contact * 1e3:.1f} ms")
print(f"peak |axial|: {si_to_g(peak_abs(axial)):.2f} g raw, {si_to_g(peak_abs(filtered)):.2f} g CFC 60")

# %%
# The ±15 ms around the front disc's weld contact time. The drive's triangular pulse spans the
# predicted contact window (from about -8 ms); the spikes lie at its start and just after the peak
# bead force.
window = (time > contact - 0.015) & (time < contact + 0.015)
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot((time[window] - contact) * 1e3, si_to_g(axial[window]), lw=0.8, label="step resolution")
ax.plot((time[window] - contact) * 1e3, si_to_g(filtered[window]), lw=1.5, label="CFC 60")
ax.set_xlabel("time from the front disc's weld contact [ms]")
ax.set_ylabel("axial acceleration, centre of mass [g]")
ax.legend()
fig.tight_layout()
