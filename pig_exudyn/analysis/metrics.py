"""Scalar results of a solved case: peaks, weld contact times, steady forces, energy residual.

Every peak is read from the step-resolution series: the weld spike is narrow, and a coarser
sample under-reads it.
"""
from __future__ import annotations

import math

import numpy as np

from pig_exudyn.results.records import CaseResult

STANDARD_GRAVITY = 9.80665  #: [m/s^2] for accelerations quoted in g


def peak_abs(values: np.ndarray) -> float:
    """Largest magnitude of a signal."""
    return float(np.max(np.abs(values))) if values.size else math.nan


def weld_contact_time(time: np.ndarray, weld_force: np.ndarray) -> float | None:
    """Time [s] at which a disc's bead normal force peaks; None if the disc never touched the bead."""
    if weld_force.size == 0 or np.max(weld_force) <= 0.0:
        return None
    return float(time[int(np.argmax(weld_force))])


def pre_weld_mask(result: CaseResult, margin_s: float = 0.01) -> np.ndarray:
    """Samples of steady sliding: after the first 10 ms and before the front disc's weld window."""
    t = result.series.time
    first = result.steady.pulse_windows_s[0][0]
    return (t > margin_s) & (t < first - margin_s)


def case_metrics(result: CaseResult) -> dict[str, float | None]:
    """The per-case numbers of ``summary.json`` (SI, accelerations in g, pitch in deg/s^2)."""
    s = result.series
    steady = pre_weld_mask(result)
    mu = result.config.contact.mu_dynamic
    normal_steady = s["normal_force_front_disc_n"][steady] + s["normal_force_rear_disc_n"][steady]
    balance = s["kinetic_energy_j"] + s["potential_energy_j"] + s["dissipated_energy_j"] - s["drive_work_j"]
    flow = max(float(np.max(np.abs(s["drive_work_j"]))), float(np.max(s["dissipated_energy_j"])), 1e-12)
    return {
        "peak_axial_acc_com_g": peak_abs(s["axial_acc_com_m_s2"]) / STANDARD_GRAVITY,
        "peak_vertical_acc_com_g": peak_abs(s["vertical_acc_com_m_s2"]) / STANDARD_GRAVITY,
        "peak_pitch_acc_com_deg_s2": math.degrees(peak_abs(s["pitch_acc_com_rad_s2"])),
        "peak_axial_acc_front_g": peak_abs(s["axial_acc_front_m_s2"]) / STANDARD_GRAVITY,
        "peak_vertical_acc_front_g": peak_abs(s["vertical_acc_front_m_s2"]) / STANDARD_GRAVITY,
        "front_disc_weld_time_s": weld_contact_time(s.time, s["weld_force_front_disc_n"]),
        "rear_disc_weld_time_s": weld_contact_time(s.time, s["weld_force_rear_disc_n"]),
        "predicted_front_weld_window_s": list(result.steady.pulse_windows_s[0]),
        "predicted_rear_weld_window_s": list(result.steady.pulse_windows_s[1]),
        "energy_balance_residual": float(np.max(np.abs(balance - balance[0])) / flow),
        "steady_drive_force_n": float(np.mean(s["drive_force_n"][steady])) if steady.any() else None,
        "steady_friction_force_n": result.steady.friction_force_n,
        "steady_mu_dynamic_normal_force_n": float(mu * np.mean(normal_steady)) if steady.any() else None,
        "min_axial_velocity_m_s": float(np.min(s["axial_velocity_m_s"])),
        "max_axial_velocity_m_s": float(np.max(s["axial_velocity_m_s"])),
    }
