"""Events in sampled results: the extremes inside a time window, the discs' weld-passage windows, lift-off.

Pure functions on numpy arrays; results are frozen dataclasses whose fields carry their units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PeakEvent:
    """Extreme values of a signal inside one time window (a disc's weld passage or the whole record)."""

    event: str  #: "record", "front disc" or "rear disc"
    start_s: float  #: [s] window start
    end_s: float  #: [s] window end
    max_value: float  #: [unit]
    max_time_s: float  #: [s]
    min_value: float  #: [unit]
    min_time_s: float  #: [s]
    unit: str

    @property
    def peak_abs(self) -> float:
        """Largest magnitude in the window [unit]."""
        return max(abs(self.max_value), abs(self.min_value))

    @property
    def peak_abs_time_s(self) -> float:
        """Time of the largest magnitude [s]."""
        return self.max_time_s if abs(self.max_value) >= abs(self.min_value) else self.min_time_s


# ---------------------------------------------------------------- spectra
# ---------------------------------------------------------------- peaks


def peak_event(
    time: np.ndarray, values: np.ndarray, start_s: float, end_s: float, *, event: str = "record", unit: str = ""
) -> PeakEvent | None:
    """Maximum and minimum of ``values`` for ``start_s <= time <= end_s`` and their times.

    Returns
    -------
    PeakEvent or None
        None if no sample lies in the window.
    """
    mask = (time >= start_s) & (time <= end_s)
    if not mask.any():
        return None
    t, v = time[mask], values[mask]
    i, j = int(np.argmax(v)), int(np.argmin(v))
    return PeakEvent(event, float(start_s), float(end_s), float(v[i]), float(t[i]), float(v[j]), float(t[j]), unit)


def disc_event_windows(
    end_s: float, front_start_s: float | None, rear_start_s: float | None, margin_s: float = 0.005
) -> dict[str, tuple[float, float]]:
    """Time windows that attribute the response to the disc that caused it.

    The front-disc window runs from ``margin_s`` before the front disc reaches the weld to
    ``margin_s`` before the rear disc does (it holds the front pulse and its ringing); the
    rear-disc window from there to the end of the record.

    Parameters
    ----------
    end_s : float
        End of the record [s].
    front_start_s, rear_start_s : float or None
        When each disc first touches the weld [s]; None if it never does.
    margin_s : float
        Lead before each contact [s].

    Returns
    -------
    dict
        ``{"front disc": (start, end), "rear disc": (start, end)}`` [s], only the discs that touch.
    """
    windows: dict[str, tuple[float, float]] = {}
    rear = None if rear_start_s is None else max(0.0, rear_start_s - margin_s)
    if front_start_s is not None:
        front = max(0.0, front_start_s - margin_s)
        windows["front disc"] = (front, end_s if rear is None else rear)
    if rear is not None:
        windows["rear disc"] = (rear, end_s)
    return windows


# ---------------------------------------------------------------- contact loss


@dataclass(frozen=True)
class LiftOff:
    """When a contact force is zero: the intervals [s] of a record in which it carries nothing."""

    intervals: tuple[tuple[float, float], ...]  #: [s] (start, end) of each lift-off

    @property
    def first_s(self) -> float | None:
        """[s] start of the first lift-off; None if the contact never opened."""
        return self.intervals[0][0] if self.intervals else None

    @property
    def longest_s(self) -> float | None:
        """[s] duration of the longest lift-off; None if the contact never opened."""
        return max(end - start for start, end in self.intervals) if self.intervals else None


def lift_off(time: np.ndarray, force: np.ndarray, threshold_n: float = 0.0) -> LiftOff:
    """Find the intervals in which a normal force is at most ``threshold_n`` (the tip has left the wall).

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    force : ndarray
        Normal force of one contact [N] (zero when the tip touches nothing).
    threshold_n : float
        Largest force counted as "no contact" [N].

    Returns
    -------
    LiftOff
        An interval starts at the first sample without force and ends at the next sample with
        force (or at the end of the record); step resolution.

    Examples
    --------
    >>> import numpy as np
    >>> lift_off(np.arange(6.0), np.array([1.0, 0.0, 0.0, 2.0, 2.0, 0.0])).intervals
    ((1.0, 3.0), (5.0, 5.0))
    """
    time, force = np.asarray(time, dtype=float), np.asarray(force, dtype=float)
    off = force <= threshold_n
    if not off.any():
        return LiftOff(())
    edges = np.diff(off.astype(np.int8))
    starts = list(np.flatnonzero(edges == 1) + 1)
    ends = list(np.flatnonzero(edges == -1) + 1)
    if off[0]:
        starts.insert(0, 0)
    if off[-1]:
        ends.append(time.size - 1)
    return LiftOff(tuple((float(time[a]), float(time[b])) for a, b in zip(starts, ends)))


# ---------------------------------------------------------------- a disc at the bead


@dataclass(frozen=True)
class BeadContact:
    """One disc's contact with the weld bead: when it began, peaked and ended."""

    first_touch_s: float  #: [s] first sample with a bead normal force
    peak_force_time_s: float  #: [s] sample of the largest bead normal force
    peak_force_n: float  #: [N] that force
    last_touch_s: float  #: [s] last sample with a bead normal force


def bead_contact(time: np.ndarray, weld_force: np.ndarray) -> BeadContact | None:
    """First touch, peak and last touch of a disc's normal force on the weld bead.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    weld_force : ndarray
        The disc's normal force on the bead [N] (zero while no tip touches it).

    Returns
    -------
    BeadContact or None
        Step resolution; None if the force is never positive (the disc never touched the bead).

    Examples
    --------
    >>> import numpy as np
    >>> bead_contact(np.arange(6.0), np.array([0.0, 1.0, 3.0, 0.0, 2.0, 0.0]))
    BeadContact(first_touch_s=1.0, peak_force_time_s=2.0, peak_force_n=3.0, last_touch_s=4.0)
    """
    time, force = np.asarray(time, dtype=float), np.asarray(weld_force, dtype=float)
    touching = np.flatnonzero(force > 0.0)
    if touching.size == 0:
        return None
    peak = int(np.argmax(force))
    return BeadContact(float(time[touching[0]]), float(time[peak]), float(force[peak]), float(time[touching[-1]]))
