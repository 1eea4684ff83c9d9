"""The trust line of a case: converged or not, the energy balance against the weld event, the drive's part.

:func:`case_trust` joins what a reader needs before quoting a case's peaks
(:class:`~pig_exudyn.results.trust.CaseTrust`, the ``trust`` key of its summary entry):

* **converged** - inside the convergence coverage (:mod:`pig_exudyn.analysis.coverage`), else the
  nearest covered value of each setting outside and how far it lies (relative);
* **the energy balance against the weld event** - the balance (kinetic + potential + dissipated
  energy - drive work) drifts by :func:`weld_event_energy`'s ``energy_drift_j`` over the passage
  window; the weld event's energy is the **kinetic-energy dip** over that window (the largest fall of
  the kinetic energy, what the beads take from the body's motion). The run-long
  ``energy_balance_residual`` divides the drift by the whole run's friction work instead, and so reads
  a hundred times smaller;
* **the drive and its share of each peak** - ``drive.mode`` and, per axial peak, the drive's own push
  at the peak's instant over the peak (:func:`drive_part_at_peak`; the same split as the fidelity
  page's); the drive acts along the pipe axis, so it has no direct part in a vertical or pitch peak;
* **warnings** - the case's, in the user's terms.

The passage window (:func:`passage_window`) runs from the front disc's event window (5 ms before its
bead contact or predicted window) to :data:`PASSAGE_TAIL_S` after the rear disc's passage (the later of
its bead contact and the end of its predicted window): it holds both passages and the ring-down after
the rear one, where the schedule returns to its coarse steps.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from pig_exudyn.analysis.coverage import check_coverage
from pig_exudyn.analysis.metrics import PEAK_METRICS, STANDARD_GRAVITY, disc_windows
from pig_exudyn.results.summary import CaseMetrics, CaseSummary
from pig_exudyn.results.timeseries import TimeSeries
from pig_exudyn.results.trust import TRUST_KEY, CaseTrust

PASSAGE_TAIL_S = 0.05  #: [s] the passage window lasts this long after the rear disc's passage (its ring-down)
NO_PUSH = 1e-6  #: [m/s^2] a drive acceleration below this is no push (the steady force is read back to ~1e-9 N)
AXIAL_PEAKS = tuple(m for m in PEAK_METRICS if m.column.startswith("axial_acc"))  #: the peaks the drive pushes
ENERGY_COLUMNS = ("kinetic_energy_j", "potential_energy_j", "dissipated_energy_j", "drive_work_j")


def passage_window(metrics: CaseMetrics, end_s: float) -> tuple[float, float] | None:
    """[s] from the front disc's event window to :data:`PASSAGE_TAIL_S` after the rear disc's passage.

    Parameters
    ----------
    metrics : CaseMetrics
        The case's weld contact times and predicted windows.
    end_s : float
        [s] end of the record.

    Returns
    -------
    tuple of float or None
        (start, end) [s]; None if no disc met the bead.
    """
    windows = disc_windows(metrics, end_s)
    if not windows:
        return None
    start = min(w[0] for w in windows.values())
    ends = []
    for disc in ("front", "rear"):
        hit, predicted = metrics.weld_time_s(disc), metrics.predicted_window_s(disc)
        ends += [t for t in (hit, predicted[1] if predicted and hit is not None else None) if t is not None]
    return float(start), float(min(end_s, max(ends) + PASSAGE_TAIL_S))


def weld_event_energy(series: TimeSeries, window: tuple[float, float]) -> dict[str, float | None]:
    """The weld event's energy (the kinetic-energy dip) and the energy balance's drift over ``window``.

    Parameters
    ----------
    series : TimeSeries
        The case's series with its energy columns (NaN without the energy sensors).
    window : tuple of float
        [s] the passage window (:func:`passage_window`).

    Returns
    -------
    dict
        ``weld_event_energy_j`` [J]: the largest fall of the kinetic energy inside the window (from a
        sample to any later one); ``energy_drift_j`` [J]: the largest change of the balance from the
        window's first sample; ``energy_residual_of_weld_event`` [-]: their ratio. All None without the
        energy columns (or samples in the window).
    """
    none = dict.fromkeys(("weld_event_energy_j", "energy_drift_j", "energy_residual_of_weld_event"))
    if not all(series.has(c) for c in ENERGY_COLUMNS):
        return none
    keep = (series.time >= window[0]) & (series.time <= window[1])
    kinetic = np.asarray(series["kinetic_energy_j"], dtype=float)[keep]
    balance = sum(np.asarray(series[c], dtype=float)[keep] for c in ENERGY_COLUMNS[:3]) - series["drive_work_j"][keep]
    if kinetic.size < 2 or not (np.all(np.isfinite(kinetic)) and np.all(np.isfinite(balance))):
        return none
    dip = float(np.max(np.maximum.accumulate(kinetic) - kinetic))
    drift = float(np.max(np.abs(balance - balance[0])))
    return {
        "weld_event_energy_j": dip,
        "energy_drift_j": drift,
        "energy_residual_of_weld_event": drift / dip if dip > 0.0 else None,
    }


def drive_part_at_peak(
    acceleration: np.ndarray, drive_force: np.ndarray, steady_force: float, mass: float
) -> tuple[int, float, float]:
    """Split an axial acceleration's peak into the drive's own push and the rest (what the discs pass on).

    The drive acts on the body; its force over the steady one, divided by the body mass, is its own
    part of the body's axial acceleration, read at the instant of the peak.

    Parameters
    ----------
    acceleration : numpy.ndarray
        Axial acceleration [m/s^2].
    drive_force : numpy.ndarray
        Drive force on the body [N], same samples.
    steady_force : float
        [N] the drive force of steady sliding.
    mass : float
        [kg] the body mass.

    Returns
    -------
    tuple of (int, float, float)
        Index of the peak, its magnitude [m/s^2] and the drive's part in the peak's direction [m/s^2]
        (above the magnitude where the discs pull back).
    """
    acceleration = np.asarray(acceleration, dtype=float)
    drive = (np.asarray(drive_force, dtype=float) - steady_force) / mass
    drive[np.abs(drive) < NO_PUSH] = 0.0
    at = int(np.nanargmax(np.abs(acceleration)))
    return at, float(abs(acceleration[at])), math.copysign(1.0, acceleration[at]) * float(drive[at])


def drive_shares(series: TimeSeries, steady_force: float | None, mass: float | None) -> dict[str, float]:
    """Peak key -> the drive's share [-] of each axial whole-record peak (empty without the columns).

    Parameters
    ----------
    series : TimeSeries
        The case's series (``drive_force_n`` and the axial accelerations).
    steady_force : float or None
        [N] the steady drive force (summary ``steady_drive_force_n``).
    mass : float or None
        [kg] ``body.mass``.

    Returns
    -------
    dict
        E.g. ``{"peak_axial_acc_com_g": 0.89}``: 1 is a peak the drive pushes alone.
    """
    if steady_force is None or not mass or not series.has("drive_force_n"):
        return {}
    shares = {}
    for metric in (m for m in AXIAL_PEAKS if series.has(m.column)):
        _, peak, drive = drive_part_at_peak(series[metric.column], series["drive_force_n"], steady_force, mass)
        if peak > 0.0:
            shares[metric.key] = drive / peak
    return shares


def measured_trust(series: TimeSeries, entry: CaseSummary) -> dict[str, Any]:
    """The trust fields read from a case's series: the passage window, its energies, the drive's shares.

    Parameters
    ----------
    series : TimeSeries
        The case's series.
    entry : CaseSummary
        Its summary entry (metrics and ``body.mass`` among its parameters).

    Returns
    -------
    dict
        Fields of :class:`~pig_exudyn.results.trust.CaseTrust`; empty for an entry without metrics.
    """
    metrics = entry.metrics
    if metrics is None or series.time.size == 0:
        return {}
    window = passage_window(metrics, float(series.time[-1]))
    found: dict[str, Any] = {"passage_window_s": window}
    if window is not None:
        found.update(weld_event_energy(series, window))
    found["drive_share_of_peak"] = drive_shares(series, metrics.steady_drive_force_n, entry.parameter("body.mass"))
    return found


def case_trust(
    entry: CaseSummary, flat: Mapping[str, Any] | None, warnings: Sequence[str] = (), measured: Mapping | None = None
) -> CaseTrust:
    """The trust record of a case: coverage, energy against the weld event, drive, warnings.

    Parameters
    ----------
    entry : CaseSummary
        The case's entry; its ``trust`` key (if any) gives the fields read from the series at run time.
    flat : mapping or None
        The case's configuration, dotted key -> SI value; None: coverage not checked.
    warnings : sequence of str
        The case's warnings.
    measured : mapping, optional
        :func:`measured_trust` of the series, read now (else the entry's stored fields).

    Returns
    -------
    CaseTrust
        The record.
    """
    stored = CaseTrust.from_dict(entry.extra.get(TRUST_KEY)).to_dict()
    fields = {**stored, **{k: v for k, v in (measured or {}).items() if v is not None}}
    if flat is not None:
        check = check_coverage(flat)
        fields.update(converged=check.inside, coverage_nearest=check.nearest(), coverage_distance_rel=check.distance())
        fields["drive_mode"] = flat.get("drive.mode")
    fields["drive_mode"] = fields.get("drive_mode") or entry.parameter("drive.mode")
    fields["warnings"] = list(dict.fromkeys(warnings))
    return CaseTrust.from_dict(fields)


def drive_g_at_peak(series: TimeSeries, steady_force: float, mass: float) -> tuple[int, float, float]:
    """(index, axial peak [g], the drive's part [g]) of the body's axial acceleration (fidelity page)."""
    at, peak, drive = drive_part_at_peak(series["axial_acc_com_m_s2"], series["drive_force_n"], steady_force, mass)
    return at, peak / STANDARD_GRAVITY, drive / STANDARD_GRAVITY
