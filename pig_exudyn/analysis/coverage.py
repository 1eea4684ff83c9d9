"""Is a case inside the settings whose peaks the shipped convergence studies showed converged?

``pig_exudyn/reference/convergence_coverage.yaml`` states a box over every setting the convergence
depends on - drive mode and speed, bead height, contact law, exponent and stiffness, the disc model,
its springs and dampers (as factors of the paper set's), the fine step - each bound with the studies
(``studies/*convergence*.yaml``) it comes from; a test holds the file to their committed results.
:func:`check_coverage` names every setting of a case outside the box with the nearest covered value
and how far it lies (relative); :func:`outside_coverage` gives the same as one warning per setting, in
the user's terms (``drive.velocity = 6 m/s is outside the converged range 1.5-3.5 m/s``). A case
outside still runs, but its summary, its report's trust line and the terminal say so: its peaks may
depend on the step.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from typing import Any

from pig_exudyn.config._yaml import parse_yaml
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.config.units import to_si
from pig_exudyn.results.formatting import format_value

COVERAGE_FILE = "reference/convergence_coverage.yaml"
_SLACK = 1e-9  #: [-] relative: a value this close to a bound is on it (SI conversions round)


@dataclass(frozen=True)
class Bound:
    """The covered values of one setting: a range [SI] or a list of choices."""

    key: str  #: dotted key
    low: float | None = None  #: [SI] smallest covered value; None: no lower bound
    high: float | None = None  #: [SI] largest covered value; None: no upper bound
    values: tuple[str, ...] = ()  #: the covered choices of a choice key (then no range)
    unit: str = ""  #: the unit the bound is quoted in (the coverage file's)
    per_unit: float = 1.0  #: [SI per ``unit``]
    paper: float | None = None  #: [SI] the paper set's value, when the range is given as factors of it
    sources: tuple[str, ...] = ()  #: the convergence studies the bound comes from

    def show(self, value: float) -> str:
        """``value`` [SI] in the bound's unit, e.g. ``"25 N/mm"``."""
        return f"{format_value(value / self.per_unit, 4)} {self.unit}".strip()

    def range_text(self) -> str:
        """The covered values in the bound's unit (``"1.5-3.5 m/s"``, ``"up to 1.25e-05 s"``, ``"impact"``)."""
        if self.values:
            return ", ".join(self.values)
        if self.low is None:
            return f"up to {self.show(self.high)}"
        if self.high is None:
            return f"from {self.show(self.low)}"
        if self.low == self.high:
            return self.show(self.low)
        lo, hi = (format_value(v / self.per_unit, 4) for v in (self.low, self.high))
        return f"{lo}-{hi} {self.unit}".strip()


@dataclass(frozen=True)
class Coverage:
    """The box of settings the convergence studies showed converged, with where each bound comes from."""

    bounds: tuple[Bound, ...]
    tolerance: float  #: [-] the peaks' accepted error against their reference
    studies: dict[str, dict[str, str]]  #: study name -> result folder, what it varied and held, what it found

    def bound(self, key: str) -> Bound:
        """The bound of ``key`` (KeyError if the box has none)."""
        return next(b for b in self.bounds if b.key == key)

    @property
    def max_step(self) -> float:
        """[s] the largest fine step shown converged."""
        return self.bound("solver.step").high

    @property
    def laws(self) -> tuple[str, ...]:
        """The contact laws whose ladders converged."""
        return self.bound("contact.law").values


@dataclass(frozen=True)
class Outside:
    """One setting of a case outside the box."""

    key: str  #: dotted key
    value: Any  #: the case's value [SI], or its choice
    nearest: Any  #: the nearest covered value [SI], or the covered choices joined
    distance: float | None  #: [-] relative, ``abs(value - nearest) / abs(nearest)``; None for a choice
    text: str  #: the warning, in the user's terms


@dataclass(frozen=True)
class CoverageCheck:
    """A case against the box: the settings outside it (none: inside)."""

    outside: tuple[Outside, ...]

    @property
    def inside(self) -> bool:
        """Whether every setting is covered."""
        return not self.outside

    def nearest(self) -> dict[str, Any]:
        """Dotted key -> nearest covered value [SI] (or choices), of the settings outside."""
        return {o.key: o.nearest for o in self.outside}

    def distance(self) -> dict[str, float | None]:
        """Dotted key -> relative distance [-] to the nearest covered value (None for a choice)."""
        return {o.key: o.distance for o in self.outside}


def _bound(key: str, data: Mapping[str, Any]) -> Bound:
    sources = tuple(data.get("from") or ())
    if "values" in data:
        return Bound(key, values=tuple(str(v) for v in data["values"]), sources=sources)
    si = PARAMETER_SPECS[key].unit
    given = data.get("paper") or data.get("min") or data.get("max")
    unit = str(given).split(" ", 1)[1] if " " in str(given) else ""
    per_unit = to_si(f"1 {unit}" if unit else 1, si, key=key, source=COVERAGE_FILE)

    def si_value(name: str) -> float | None:
        return None if data.get(name) is None else to_si(data[name], si, key=f"{key}.{name}", source=COVERAGE_FILE)

    if "paper" in data:
        paper = si_value("paper")
        low, high = paper * float(data["min_factor"]), paper * float(data["max_factor"])
        return Bound(key, low, high, unit=unit, per_unit=per_unit, paper=paper, sources=sources)
    return Bound(key, si_value("min"), si_value("max"), unit=unit, per_unit=per_unit, sources=sources)


@functools.lru_cache(maxsize=1)
def load_coverage() -> Coverage:
    """The shipped coverage (package data)."""
    text = resources.files("pig_exudyn").joinpath(COVERAGE_FILE).read_text(encoding="utf-8")
    data = parse_yaml(text, COVERAGE_FILE)
    bounds = tuple(_bound(key, spec) for key, spec in data["box"].items())
    studies = {name: {k: str(v) for k, v in spec.items()} for name, spec in data["studies"].items()}
    return Coverage(bounds, float(data["tolerance"]), studies)


def _choice_outside(bound: Bound, key: str, value: Any) -> Outside | None:
    if str(value) in bound.values:
        return None
    text = f"{key} = {value} was not shown converged (converged: {bound.range_text()})"
    return Outside(key, value, ", ".join(bound.values), None, text)


def _range_outside(bound: Bound, value: float) -> Outside | None:
    nearest = None
    if bound.low is not None and value < bound.low * (1 - _SLACK):
        nearest = bound.low
    elif bound.high is not None and value > bound.high * (1 + _SLACK):
        nearest = bound.high
    if nearest is None:
        return None
    distance = abs(value - nearest) / abs(nearest) if nearest else None
    factor = f" ({format_value(value / bound.paper, 3)} x the paper set's)" if bound.paper else ""
    away = f"{100 * distance:.3g} % away" if distance is not None else "away"
    if bound.low == bound.high:
        where = f"differs from the one converged value {bound.range_text()} ({away})"
    else:
        where = f"is outside the converged range {bound.range_text()} (nearest {bound.show(nearest)}, {away})"
    text = f"{bound.key} = {bound.show(value)}{factor} {where}"
    return Outside(bound.key, value, nearest, distance, text)


def _disc_models(flat: Mapping[str, Any]) -> dict[str, str]:
    """The model of each disc (``disc.front.model`` / ``disc.rear.model``, ``inherit`` = ``disc.model``)."""
    models = {"disc.model": flat["disc.model"]}
    for side in ("front", "rear"):
        own = flat.get(f"disc.{side}.model", "inherit")
        if own not in ("inherit", flat["disc.model"]):
            models[f"disc.{side}.model"] = own
    return models


def check_coverage(flat: Mapping[str, Any], coverage: Coverage | None = None) -> CoverageCheck:
    """Every setting of a resolved case (dotted key -> SI value) outside the box, with the nearest covered value.

    Parameters
    ----------
    flat : mapping
        The case's configuration, dotted key -> SI value (:meth:`PigConfig.flat`).
    coverage : Coverage, optional
        The box; default: :func:`load_coverage`.

    Returns
    -------
    CoverageCheck
        The settings outside, in the box's order; none inside it.
    """
    c = coverage or load_coverage()
    found = []
    for bound in c.bounds:
        if bound.values:
            choices = _disc_models(flat) if bound.key == "disc.model" else {bound.key: flat[bound.key]}
            found += [o for key, value in choices.items() if (o := _choice_outside(bound, key, value))]
        elif (o := _range_outside(bound, float(flat[bound.key]))) is not None:
            found.append(o)
    return CoverageCheck(tuple(found))


def outside_coverage(flat: Mapping[str, Any], coverage: Coverage | None = None) -> list[str]:
    """One warning per setting of a resolved case outside the box, naming the key, its value and the range.

    Parameters
    ----------
    flat : mapping
        The case's configuration, dotted key -> SI value (:meth:`PigConfig.flat`).
    coverage : Coverage, optional
        The box; default: :func:`load_coverage`.

    Returns
    -------
    list of str
        E.g. ``"drive.velocity = 6 m/s is outside the converged range 1.5-3.5 m/s (nearest converged
        3.5 m/s, 71.4 % away); its peaks may depend on the step"``; empty inside the box.
    """
    return [f"{o.text}; its peaks may depend on the step" for o in check_coverage(flat, coverage).outside]
