"""Step schedules of the dynamic solve: which step size over which stretch of simulated time.

``solver.schedule``:

* ``fixed`` - one segment, ``solver.step`` from 0 to ``solver.end_time`` (Exudyn still halves a
  step where Newton fails and grows it back after good steps).
* ``weld_windows`` - the fine ``solver.step`` across each disc's predicted weld contact window
  (``SteadyState.pulse_windows_s``, from the preload) widened by ``solver.window_margin`` on both
  sides - the approach, the passage and its ring-down - ``solver.coarse_step`` between the
  passages (the state the next disc meets the bead in depends on how the last passage rang down),
  and ``solver.outer_step`` before the first and after the last passage (steady sliding, and the
  tail that no later passage depends on). Fine stretches are widened outward to whole coarse
  steps; overlapping fine stretches merge.

The preload predicts the windows for a PIG sliding on at its initial velocity; a weld passage slows
it, so the later windows come late (measured at 1.5 m/s: the rear disc 4.5 ms after its prediction).
:func:`reprojected_windows` predicts them again from the state reached (distance travelled,
velocity), which the runner does after each fine stretch. The runner keeps a window open while the
body has not travelled past it or its disc still touches the bead (a PIG slowed on a tall bead at low
speed climbs it for several predicted windows), and with the constant-flow drive, which pulls the body
back onto the preload's clock, it covers the first prediction as well.

Pure functions of numbers (no Exudyn): :func:`weld_window_segments` turns windows into segments.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class StepSegment:
    """A stretch of simulated time solved with one (maximum) step size."""

    start_s: float  #: [s]
    end_s: float  #: [s]
    step_s: float  #: [s] step size Exudyn starts each step with (it may halve it on Newton failure)

    @property
    def steps(self) -> int:
        """Number of steps of size ``step_s`` in the segment (rounded)."""
        return max(1, round((self.end_s - self.start_s) / self.step_s))


def fixed_segments(end_time: float, step: float) -> list[StepSegment]:
    """The ``fixed`` schedule: one segment over [0, end_time] [s] with ``step`` [s]."""
    return [StepSegment(0.0, end_time, step)]


def weld_window_segments(
    start_time: float,
    end_time: float,
    windows: Iterable[Sequence[float]],
    fine_step: float,
    coarse_step: float,
    margin: float,
    lead_step: float | None = None,
    tail_step: float | None = None,
) -> list[StepSegment]:
    """The ``weld_windows`` schedule: fine steps over the windows plus margins, coarse steps elsewhere.

    Parameters
    ----------
    start_time, end_time : float
        The stretch to plan [s] (a whole run: 0 to ``solver.end_time``).
    windows : iterable of (start, end)
        Predicted weld contact windows [s]; windows outside [start_time, end_time] are clipped or dropped.
    fine_step, coarse_step : float
        Step sizes [s] inside and outside the widened windows; ``coarse_step >= fine_step``.
    margin : float
        Fine-step time [s] kept before each window's start and after its end.
    lead_step, tail_step : float, optional
        Step [s] of the stretch before the first and after the last fine stretch (``coarse_step``
        if None); with no window at all the whole stretch takes ``tail_step``.

    Returns
    -------
    list of StepSegment
        Contiguous segments from ``start_time`` to ``end_time``, alternating coarse and fine (none empty).
    """
    if not 0.0 < fine_step <= coarse_step:
        raise ValueError(f"need 0 < fine step {fine_step:g} s <= coarse step {coarse_step:g} s")
    fine = _merged(
        _snapped(start - margin, end + margin, coarse_step, start_time, end_time)
        for start, end in windows
        if end + margin > start_time and start - margin < end_time
    )
    segments: list[StepSegment] = []
    time = start_time
    for start, end in fine:
        if start > time:
            segments.append(StepSegment(time, start, coarse_step if segments else lead_step or coarse_step))
        segments.append(StepSegment(start, end, fine_step))
        time = end
    if time < end_time:
        segments.append(StepSegment(time, end_time, tail_step or coarse_step))
    return segments


def reprojected_windows(
    windows: Iterable[Sequence[float]], velocity: float, time: float, travelled: float, velocity_now: float
) -> list[tuple[float, float]]:
    """Windows predicted for constant ``velocity`` from t = 0, predicted again from the state at ``time``.

    Parameters
    ----------
    windows : iterable of (start, end)
        Windows [s] of a body moving at ``velocity`` [m/s] from t = 0 (the preload's prediction).
    velocity : float
        Velocity of that prediction [m/s].
    time : float
        Now [s].
    travelled, velocity_now : float
        Axial distance the body has moved since t = 0 [m] and its axial velocity now [m/s].

    Returns
    -------
    list of (start, end)
        The same windows [s] for a body going on at ``velocity_now``; none if it does not move forward.
    """
    if velocity_now <= 0.0:
        return []
    return [
        (time + (velocity * start - travelled) / velocity_now, time + (velocity * end - travelled) / velocity_now)
        for start, end in windows
    ]


def _snapped(start: float, end: float, grid: float, start_time: float, end_time: float) -> tuple[float, float]:
    """[start, end] widened outward to whole ``grid`` steps from ``start_time``, clipped to [start_time, end_time]."""
    first = start_time + math.floor((start - start_time) / grid + 1e-9) * grid
    last = start_time + math.ceil((end - start_time) / grid - 1e-9) * grid
    return max(start_time, first), min(end_time, last)


def _merged(intervals: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
    """Sorted union of closed intervals."""
    merged: list[tuple[float, float]] = []
    for start, end in sorted(intervals):
        if merged and start <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], end))
        else:
            merged.append((start, end))
    return merged
