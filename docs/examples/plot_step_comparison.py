"""
Two steps compared
==================

The peaks' step convergence in miniature: the same 1.5 m/s case (bead 0.15 m ahead, 0.1 s) with a
fine step of 5e-5 s and of 1.25e-5 s (the shipped default, from ``studies/step_convergence.yaml``)
across the weld passage. A ``sweep:`` over ``solver.step`` makes the two cases.
"""

import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import pig_exudyn as pig  # noqa: E402
from pig_exudyn.analysis.metrics import PEAK_METRICS, si_to_g, weld_contact_time  # noqa: E402

STUDY = """
name: two_steps
parameters: paper
set: {drive.mode: paper, drive.velocity: 1.5 m/s, weld.position: 0.15 m}
solver: {end_time: 0.1 s}
sweep: {solver.step: [5e-5 s, 1.25e-5 s]}
"""
path = Path(tempfile.mkdtemp()) / "two_steps.yaml"
path.write_text(STUDY)
study = pig.load_study(path)
results = [pig.run_case(case.config, name=case.name) for case in study.cases]

# %%
# Each peak at both steps and the coarse step's deviation from the fine one.
print(f"{'peak':42s} {'5e-5 s':>10s} {'1.25e-5 s':>10s} {'deviation':>10s}")
for metric in PEAK_METRICS:
    coarse, fine = (metric.from_si(abs(r.series[metric.column]).max()) for r in results)
    print(f"{metric.label + ' [' + metric.unit + ']':42s} {coarse:10.3f} {fine:10.3f} {(coarse / fine - 1):10.1%}")

# %%
# The axial acceleration at the centre of mass around the front disc's weld contact time (the
# instant its bead force peaks): the coarser step smooths the narrow spikes, which is where the
# axial peak differs most.
fig, ax = plt.subplots(figsize=(7, 3.5))
for case, result in zip(study.cases, results):
    t = result.series.time
    contact = weld_contact_time(t, result.series["weld_force_front_disc_n"])
    near = (t > contact - 0.010) & (t < contact + 0.006)
    ax.plot((t[near] - contact) * 1e3, si_to_g(result.series["axial_acc_com_m_s2"][near]), lw=0.9, label=case.name)
ax.set_xlabel("time from the front disc's weld contact (peak bead force) [ms]")
ax.set_ylabel("axial acceleration, centre of mass [g]")
ax.legend()
fig.tight_layout()
