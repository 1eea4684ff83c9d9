"""Whether a run lasts until its discs have passed the weld, from the configuration alone.

At t = 0 the PIG slides at ``drive.velocity`` (the preload's steady state, no start-up: the drive
acts from the first step), its body centre at x = 0 and each disc's tips in the disc's hinge plane
(``disc.front_position``, ``disc.rear_position``). Each disc's contact window with the bead follows
from :meth:`pig_exudyn.geometry.WeldBead.contact_window`, the one prediction the preload also makes
(from the tips' steady positions, which lean back by well under a millimetre). A run that ends
before a disc has left the bead lacks that disc's event; its peaks are not the weld's:

* ``validate`` warns (:func:`pig_exudyn.config.checks.config_warnings`) with the end time needed;
* ``run`` records :meth:`WeldReach.record` in the case's summary entry (``missed_weld``), and the
  sweep report and the sensitivity tables leave such cases out, counted.

A disc that starts on or past the bead never meets it, whatever the end time: that is said without
advice to lengthen ``solver.end_time``. The flow drive does not hold ``drive.velocity``; its
prediction is that of the initial speed. A passage slows the PIG, so the later disc comes a little
later than predicted (4.5 ms at 1.5 m/s, :mod:`pig_exudyn.simulate.schedule`): the end time stated
is a least one.

A bore step (``pipe.step``) is judged by its taper's windows
(:meth:`pig_exudyn.geometry.BoreStep.contact_window`) when it is passed after the bead or alone.

With a bead train (``weld.train``) the run is judged at its last bead: a run that passes it has
passed them all (the first lies ahead of the front disc, :func:`pig_exudyn.config.checks.train_problems`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from pig_exudyn.config.records import PigConfig
from pig_exudyn.geometry import BoreStep, weld_beads

#: what happens to a disc in a run: passes the bead, is on it when the run ends, never reaches it
#: before the end, or starts on or past it (never meets it in any run)
DISC_STATES = ("passes", "cut", "short", "past")
#: how a case misses the weld: no disc reaches it, the front reaches it but the rear does not, the run
#: ends with a disc on the bead, a disc starts on or past it ("" = both discs pass)
MISS_KINDS = {
    "none": "no disc reaches the weld",
    "rear": "the front disc reaches the weld, the rear does not",
    "cut": "the run ends with a disc on the weld",
    "past": "a disc starts on or past the weld",
}


@dataclass(frozen=True)
class DiscReach:
    """One disc's predicted contact window with the bead and the run's end (SI)."""

    disc: str  #: "front" or "rear"
    tip_x: float  #: [m] the tips' axial position at t = 0
    enter_s: float  #: [s] first touch of the bead
    leave_s: float  #: [s] last touch of the bead
    end_time_s: float  #: [s] solver.end_time

    @property
    def state(self) -> str:
        """One of :data:`DISC_STATES`."""
        if self.enter_s < 0.0:  # a negative time means "before the start": the disc is already there
            return "past"
        if self.enter_s >= self.end_time_s:
            return "short"
        return "cut" if self.leave_s > self.end_time_s else "passes"

    @property
    def reaches(self) -> bool:
        """Whether the disc touches the bead in the run."""
        return self.state in ("passes", "cut")


@dataclass(frozen=True)
class WeldReach:
    """Which discs of a case pass the bead before the run ends, and the end time that would let them."""

    end_time_s: float  #: [s] solver.end_time
    velocity: float  #: [m/s] drive.velocity
    weld_position: float  #: [m] weld.position (the bead's crest), or pipe.step_position for a bore step
    discs: tuple[DiscReach, ...]  #: front, rear; empty without a bead (nothing to miss)
    feature: str = "weld"  #: what the run is judged at: "weld" or "bore step"

    @property
    def part(self) -> str:
        """What a disc touches of the feature: the bead of a weld, the taper of a bore step."""
        return "bead" if self.feature == "weld" else "taper"

    @property
    def missed(self) -> tuple[str, ...]:
        """The discs that do not pass the bead in the run (front first)."""
        return tuple(d.disc for d in self.discs if d.state != "passes")

    @property
    def kind(self) -> str:
        """How the case misses the weld (a key of :data:`MISS_KINDS`); "" when both discs pass."""
        states = [d.state for d in self.discs]
        if not self.missed:
            return ""
        if "past" in states:
            return "past"
        if not any(d.reaches for d in self.discs):
            return "none"
        return "cut" if "cut" in states else "rear"

    @property
    def needed_end_time_s(self) -> float | None:
        """[s] The least end time at which every disc that can meet the bead has left it; None if none can."""
        leaving = [d.leave_s for d in self.discs if d.state in ("short", "cut")]
        return max(leaving) if leaving else None

    def message(self) -> str:
        """The warning in user terms (keys and values); "" when both discs pass."""
        if not self.kind:
            return ""
        past = [d for d in self.discs if d.state == "past"]
        parts = [_past_text(past, self.weld_position, self.feature)] if past else []
        later = [d for d in self.discs if d.state in ("short", "cut")]
        if later:
            parts.append(self._later_text(later))
        return "; ".join(parts)

    def _later_text(self, later: list[DiscReach]) -> str:
        at = f"at drive.velocity {self.velocity:g} m/s"
        feature, part = self.feature, self.part
        times = ", ".join(f"the {d.disc} disc would meet the {part} at {d.enter_s:.3g} s" for d in later)
        if self.kind == "none":
            head = f"no disc reaches the {feature} before solver.end_time {self.end_time_s:g} s ends the run "
            head += f"({at} {times})"
        elif self.kind == "rear":
            head = (
                f"the front disc reaches the {feature} but the rear disc does not before solver.end_time "
                f"{self.end_time_s:g} s ({at} {times})"
            )
        else:
            which = " and ".join(f"{d.disc} disc" for d in later if d.state == "cut")
            head = f"the run ends (solver.end_time {self.end_time_s:g} s) while the {which} is on the {feature}"
            if any(d.state == "short" for d in later):
                head += f" ({at} {times})"
        need = self.needed_end_time_s
        return f"{head}; lengthen solver.end_time to at least {round_up(need)} s (the last disc leaves the {part} then)"

    def record(self) -> dict[str, Any]:
        """The ``missed_weld`` entry of a case's summary (JSON types); {} when both discs pass."""
        if not self.kind:
            return {}
        return {
            "kind": self.kind,
            "discs": list(self.missed),
            "end_time_s": self.end_time_s,
            "needed_end_time_s": self.needed_end_time_s,
            "message": self.message(),
        }


def weld_reach(cfg: PigConfig) -> WeldReach:
    """Predict which discs of ``cfg`` pass the bead before ``solver.end_time`` (see the module docstring).

    Parameters
    ----------
    cfg : PigConfig
        A resolved configuration.

    Returns
    -------
    WeldReach
        Per disc its window [s] and state; no discs without a bead.
    """
    beads = weld_beads(cfg)
    bead = next((b for b in reversed(beads) if b.exists), beads[-1])  # a train: its last bead, passed last
    step = BoreStep.from_config(cfg)
    end, velocity = cfg.solver.end_time, cfg.drive.velocity
    if step.exists and (not bead.exists or step.start > bead.position):
        feature, position, name = step, step.start, "bore step"  # passed after the bead (or alone): the last
    elif bead.exists:
        feature, position, name = bead, bead.position, "weld"
    else:
        return WeldReach(end, velocity, bead.position, ())
    discs = []
    for disc, tip_x in (("front", cfg.disc.front_position), ("rear", cfg.disc.rear_position)):
        enter, leave = feature.contact_window(tip_x, cfg.contact.tip_radius, velocity)
        discs.append(DiscReach(disc, tip_x, enter, leave, end))
    return WeldReach(end, velocity, position, tuple(discs), name)


def _past_text(discs: list[DiscReach], position: float, feature: str = "weld") -> str:
    names = " and ".join(d.disc for d in discs) + (" discs" if len(discs) > 1 else " disc")
    keys = ", ".join(f"disc.{d.disc}_position {d.tip_x:g} m" for d in discs)
    key, part = ("weld.position", "bead") if feature == "weld" else ("pipe.step_position", "taper")
    return (
        f"the {names} ({keys}) start{'s' if len(discs) == 1 else ''} on or past the {feature} ({key} "
        f"{position:g} m): {'it never meets' if len(discs) == 1 else 'they never meet'} the {part}, whatever "
        f"solver.end_time; place the {feature} ahead of both discs"
    )


def round_up(seconds: float, digits: int = 3) -> str:
    """Return ``seconds`` rounded up to ``digits`` significant digits, as text (a least end time must not round down).

    Parameters
    ----------
    seconds : float
        A positive time [s].
    digits : int
        Significant digits [-].

    Returns
    -------
    str
        E.g. ``"0.581"`` for 0.58086.

    Examples
    --------
    >>> round_up(0.58086), round_up(0.57949), round_up(2.0)
    ('0.581', '0.58', '2')
    """
    quantum = 10.0 ** (math.floor(math.log10(seconds)) - digits + 1)
    return f"{math.ceil(seconds / quantum - 1e-9) * quantum:.{digits}g}"
