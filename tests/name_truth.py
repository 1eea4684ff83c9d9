"""What a case's name says about its settings, read back from the name alone (importable as ``name_truth``).

The reading is independent of how pig_exudyn makes names: a sweep's label ``velocity-1.5m_s`` is
parsed into ``1.5 m/s`` and converted with pint, a design's ``morris-003-a1`` is looked up in the
design's own points, and the short tokens of the shipped hand-named cases (``v1.5``, ``h5e-5``,
``gas5MPa``, ``ring16``, ``com_front`` ...) are read with the table :data:`TOKENS`, each token with
the dotted key and unit the shipped study files use it for.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.config.design import Design
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.config.study import Study, StudyCase
from pig_exudyn.config.units import to_si

_NUMBER = r"\d+(?:\.\d+)?"
_BOUNDARY_BEFORE = r"(?:^|(?<=[_-]))"
_BOUNDARY_AFTER = r"(?=$|[_-])"


def _equal(key: str, expected: Any) -> Callable[[Mapping[str, Any]], bool]:
    def check(flat: Mapping[str, Any]) -> bool:
        value = flat[key]
        if isinstance(expected, float):
            return math.isclose(value, expected, rel_tol=1e-9, abs_tol=0.0)
        return value == expected

    return check


def _both(*checks: Callable[[Mapping[str, Any]], bool]) -> Callable[[Mapping[str, Any]], bool]:
    return lambda flat: all(check(flat) for check in checks)


#: token pattern -> (what it claims, check of the flat SI configuration built from the match)
TOKENS: tuple[tuple[str, Callable[[re.Match], tuple[str, Callable[[Mapping[str, Any]], bool]]]], ...] = (
    (rf"v(?P<x>{_NUMBER})", lambda m: (f"drive.velocity {m['x']} m/s", _equal("drive.velocity", float(m["x"])))),
    (rf"h(?P<x>{_NUMBER}e-\d+)", lambda m: (f"solver.step {m['x']} s", _equal("solver.step", float(m["x"])))),
    (
        rf"gas(?P<x>{_NUMBER})MPa",
        lambda m: (
            f"natural gas at {m['x']} MPa",
            _both(_equal("flow.medium", "natural_gas"), _equal("flow.pressure", float(m["x"]) * 1e6)),
        ),
    ),
    (r"water", lambda m: ("flow.medium water", _equal("flow.medium", "water"))),
    (rf"dx(?P<x>{_NUMBER})", lambda m: (f"flow.cell_length {m['x']} m", _equal("flow.cell_length", float(m["x"])))),
    (
        rf"bead(?P<x>{_NUMBER})mm",
        lambda m: (f"weld.height {m['x']} mm", _equal("weld.height", float(m["x"]) * 1e-3)),
    ),
    (
        r"ring(?P<x>\d+)",
        lambda m: (
            f"an ANCF ring of {m['x']} elements",
            _both(_equal("disc.model", "ancf_ring"), _equal("disc.ancf.elements", int(m["x"]))),
        ),
    ),
    (r"segments", lambda m: ("disc.model segments", _equal("disc.model", "segments"))),
    (r"(?P<x>redundant|minimal)", lambda m: (f"model.coordinates {m['x']}", _equal("model.coordinates", m["x"]))),
    (r"(?P<x>kelvin|impact)", lambda m: (f"contact.law {m['x']}", _equal("contact.law", m["x"]))),
    (r"trap(?:ezoidal)?", lambda m: ("solver.type trapezoidal", _equal("solver.type", "trapezoidal"))),
    (r"fixed", lambda m: ("solver.schedule fixed", _equal("solver.schedule", "fixed"))),
    (
        r"ga(?P<a>\d)(?P<b>\d)",
        lambda m: (
            f"generalized-alpha at rho {m['a']}.{m['b']}",
            _both(
                _equal("solver.type", "generalized_alpha"),
                _equal("solver.spectral_radius", float(f"{m['a']}.{m['b']}")),
            ),
        ),
    ),
    (r"flow", lambda m: ("drive.mode flow", _equal("drive.mode", "flow"))),
    (
        r"com_(?P<x>front|middle|rear)",
        lambda m: (
            f"centre of mass {m['x']}",
            lambda flat: {"front": flat["body.com_offset"] > 0, "middle": flat["body.com_offset"] == 0}.get(
                m["x"], flat["body.com_offset"] < 0
            ),
        ),
    ),
)


def hand_name_claims(case: StudyCase) -> list[tuple[str, bool]]:
    """(claim, true?) of every token of :data:`TOKENS` in a hand-given case name."""
    flat = case.config.flat()
    claims = []
    for pattern, reading in TOKENS:
        for match in re.finditer(_BOUNDARY_BEFORE + pattern + _BOUNDARY_AFTER, case.name):
            claim, check = reading(match)
            claims.append((claim, bool(check(flat))))
    return claims


def _label_value(key: str, text: str) -> Any:
    """``1.5m_s`` of ``drive.velocity`` -> 1.5 [m/s]; a choice or name as it is."""
    spec = PARAMETER_SPECS[key]
    if spec.kind in ("choice", "name", "bool"):
        return text
    match = re.fullmatch(r"([-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?)(.*)", text)
    assert match, f"{text!r} is no number with a unit"
    number, unit = match.groups()
    return to_si(f"{number} {unit.replace('_', '/')}".strip(), spec.unit, key=key)


def sweep_name_claims(case: StudyCase, keys: list[str]) -> list[tuple[str, bool]]:
    """(claim, true?) of each ``<key>-<value>`` label of a swept case's name, in the sweep's key order."""
    labels = [k.split(".")[-1] for k in keys]
    pattern = "_".join(rf"{re.escape(label)}-(?P<v{i}>.+?)" for i, label in enumerate(labels))
    match = re.fullmatch(r"(?:(?P<case>.+)_)??" + pattern, case.name)
    if match is None:
        return [(f"a label of each of {', '.join(keys)}", False)]
    flat = case.config.flat()
    claims = []
    for i, key in enumerate(keys):
        text = match[f"v{i}"]
        if key == "parameters":
            own = getattr(case, "parameter_set", None)
            claims.append((f"parameter set {text}", own is not None and own.name == text))
            continue
        value = _label_value(key, text)
        true = math.isclose(flat[key], value, rel_tol=1e-9) if isinstance(value, float) else flat[key] == value
        claims.append((f"{key} {text}", bool(true)))
    return claims


def design_name_claims(study: Study, case: StudyCase) -> list[tuple[str, bool]]:
    """(claim, true?) of a design case's name: its point's sampled values and its condition."""
    design = study.design
    match = re.fullmatch(r"[a-z]+-(?P<point>\d+)(?:-a(?P<at>\d+))?", case.name)
    if match is None:
        return [("<method>-<point>[-a<condition>]", False)]
    flat = case.config.flat()
    row = _points(design)[int(match["point"])]
    claims = [
        (f"{r.key} of point {match['point']}", math.isclose(flat[r.key], float(v), rel_tol=1e-9))
        for r, v in zip(design.ranges, row)
    ]
    if match["at"] is not None:
        j = int(match["at"])
        claims.append((design.at.label(j), math.isclose(flat[design.at.key], design.at.values[j], rel_tol=1e-9)))
    return claims


@functools.lru_cache(maxsize=8)
def _points(design: Design) -> np.ndarray:
    """A design's points, drawn once per design (not once per case)."""
    return design.points()


def name_lies(study: Study) -> dict[str, list[str]]:
    """Case name -> the claims of its name its configuration contradicts (or that no part of it is read).

    A design's names are read against its points, a sweep's labels against the sweep's keys (those
    of ``--sweep`` too), a hand-given name by its tokens.
    """
    keys = _sweep_keys(study) if study.kind == "sweep" else list(getattr(study, "sweep_given", {}))
    lies = {}
    for case in study.cases:
        if study.kind == "design":
            claims = design_name_claims(study, case)
        elif study.kind == "base":
            claims = [("base", case.name == "base")]
        else:
            claims = (hand_name_claims(case) if study.kind == "cases" else []) + (
                sweep_name_claims(case, keys) if keys else []
            )
        false = [claim for claim, true in claims if not true]
        if false or not claims:
            lies[case.name] = false or ["no part of the name is read"]
    return lies


def _sweep_keys(study: Study) -> list[str]:
    """The keys of the sweep that ran, in order: the study.yaml a run records (``--sweep`` applied)."""
    import yaml

    recorded = getattr(study, "recorded_text", None)
    text = recorded() if recorded is not None else Path(study.source).read_text(encoding="utf-8")
    return list(yaml.safe_load(text)["sweep"])
