"""Is a case inside the settings whose peaks the shipped step-convergence study showed converged?

``pig_exudyn/reference/convergence_coverage.yaml`` states the range (contact law and exponent, the
largest contact stiffness, the speeds, the largest fine step, the weld height) that
``studies/step_convergence.yaml`` covers, with the study result it was read from; a test holds the
file to the committed result. A case outside it still runs, but its summary and the terminal say
so: its peaks may depend on the step.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from typing import Any

from pig_exudyn.config._yaml import parse_yaml

COVERAGE_FILE = "reference/convergence_coverage.yaml"


@dataclass(frozen=True)
class Coverage:
    """The settings range of the step-convergence study (SI)."""

    laws: tuple[str, ...]  #: contact laws whose ladders converged
    exponent: float  #: [-] the contact exponent studied
    max_stiffness: float  #: [N/m^e] largest contact stiffness studied
    min_velocity: float  #: [m/s]
    max_velocity: float  #: [m/s]
    max_step: float  #: [s] largest fine step within tolerance at every speed
    max_weld_height: float  #: [m]
    tolerance: float  #: [-] the peaks' accepted error against their extrapolate
    source: str  #: the study result it was read from


@functools.lru_cache(maxsize=1)
def load_coverage() -> Coverage:
    """The shipped coverage (package data)."""
    text = resources.files("pig_exudyn").joinpath(COVERAGE_FILE).read_text(encoding="utf-8")
    data = parse_yaml(text, COVERAGE_FILE)
    return Coverage(
        tuple(data["laws"]),
        float(data["exponent"]),
        float(data["max_stiffness_si"]),
        float(data["min_velocity_m_s"]),
        float(data["max_velocity_m_s"]),
        float(data["max_step_s"]),
        float(data["max_weld_height_m"]),
        float(data["tolerance"]),
        str(data["source"]),
    )


def outside_coverage(flat: Mapping[str, Any], coverage: Coverage | None = None) -> list[str]:
    """Warn once per setting of a resolved case (dotted key -> SI value) outside the studied range.

    Parameters
    ----------
    flat : mapping
        The case's configuration, dotted key -> SI value (:meth:`PigConfig.flat`).
    coverage : Coverage, optional
        The ranges shown step-converged; default: :func:`load_coverage`.

    Returns
    -------
    list of str
        One warning per setting outside the ranges (contact law and exponent, stiffness, velocity,
        step, weld height); empty inside them.
    """
    c = coverage or load_coverage()
    warnings = []

    def warn(key: str, text: str) -> None:
        warnings.append(
            f"{key}: {text}; peaks were shown step-converged only inside {c.source} (to {100 * c.tolerance:g} %)"
        )

    if flat["contact.law"] not in c.laws:
        warn("contact.law", f"{flat['contact.law']} was not shown converged (converged: {', '.join(c.laws)})")
    if flat["contact.exponent"] != c.exponent:
        warn("contact.exponent", f"{flat['contact.exponent']:g} differs from the studied {c.exponent:g}")
    if flat["contact.stiffness"] > c.max_stiffness * (1 + 1e-9):
        warn("contact.stiffness", f"{flat['contact.stiffness']:g} is stiffer than the studied {c.max_stiffness:g}")
    if not c.min_velocity * (1 - 1e-9) <= flat["drive.velocity"] <= c.max_velocity * (1 + 1e-9):
        warn("drive.velocity", f"{flat['drive.velocity']:g} m/s is outside {c.min_velocity:g}-{c.max_velocity:g} m/s")
    if flat["solver.step"] > c.max_step * (1 + 1e-9):
        warn("solver.step", f"{flat['solver.step']:g} s is coarser than the converged {c.max_step:g} s")
    if flat["weld.height"] > c.max_weld_height * (1 + 1e-9):
        warn(
            "weld.height", f"{1e3 * flat['weld.height']:g} mm is higher than the studied {1e3 * c.max_weld_height:g} mm"
        )
    return warnings
