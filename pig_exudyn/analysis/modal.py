"""Modes of the linearised PIG: classification, Table 2 matching (numpy only, no Exudyn).

The eigen-solution itself is :mod:`pig_exudyn.simulate.linearise`, which returns raw eigen data
(:class:`pig_exudyn.results.modal.EigenSolution`); this module names what it found
(:func:`modal_analysis`). The records of both live in :mod:`pig_exudyn.results.modal`.

Classification
--------------
Each mode shape is turned into modal velocities (the eigenvector used as velocity at the
equilibrium) and split into kinetic-energy groups, read from Exudyn's outputs
(:class:`pig_exudyn.simulate.linearise.ModeShapeReader`): the PIG body's own translation x/y/z
(axial/lateral/heave) and rotation about x/y/z (roll/pitch/yaw), each segment's radial slide
relative to the body (block + rod mass) and its rod's rotation relative to the block
(``M l^2/3``), summed per disc. Fractions are of the sum of the groups. A mode whose body groups
hold at least half is named after the largest body group ("rigid ..." below
:data:`RIGID_MODE_HZ`); otherwise it is a disc mode, "disc breathing"/"disc radial" or
"rod flapping" after the larger segment group, with its disc (front/rear/both) and nodal diameter
(the dominant circumferential harmonic of the segment amplitudes; 0 = all in phase).

Table 2
-------
The paper's Table 2 (the first eight modes of the ADAMS model) and the rule pairing each entry with
a model mode are data, ``pig_exudyn/reference/table2.yaml``, read by :func:`load_table2`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from importlib import resources
from typing import Any

import numpy as np

from pig_exudyn.analysis.theory import analytic_pig_modes
from pig_exudyn.config._yaml import parse_yaml
from pig_exudyn.config.calibration_spec import DISC_KINDS
from pig_exudyn.results.modal import (
    DampedMode,
    EigenSolution,
    ModalAnalysis,
    Mode,
    ModeShapes,
    RawMode,
    RawModeShapes,
)

__all__ = [
    "BODY_GROUPS",
    "DISC_GROUPS",
    "DISC_KINDS",
    "RIGID_MODE_HZ",
    "DampedMode",
    "ModalAnalysis",
    "Mode",
    "ModeSelector",
    "ReferenceMode",
    "Table2",
    "analysis_record",
    "classify_mode",
    "classify_modes",
    "damped_modes",
    "load_table2",
    "match_table2",
    "modal_analysis",
    "mode_shapes",
    "nodal_diameter",
]

#: Modes below this frequency are free rigid-body motions [Hz] (Table 2: 1.84e-13, 5.34e-8 Hz).
RIGID_MODE_HZ = 0.5
#: Kinetic-energy group of the body -> the motion it names.
BODY_GROUPS = {
    "body_x": "axial",
    "body_y": "lateral",
    "body_z": "heave",
    "roll": "roll",
    "pitch": "pitch",
    "yaw": "yaw",
}
DISC_GROUPS = ("front_radial", "front_rod", "rear_radial", "rear_rod")  #: segment energy groups


@dataclass(frozen=True)
class ModeSelector:
    """Which model mode a reference frequency is compared with: the ``rank``-th lowest (1-based)
    of the modes whose kind is one of ``kinds`` ("elastic" = any mode >= RIGID_MODE_HZ,
    "disc" = any disc mode, "rigid" = any mode below it)."""

    kinds: tuple[str, ...]
    rank: int = 1

    def matches(self, mode: Mode) -> bool:
        """Tell whether ``mode`` is of one of the selected kinds.

        Parameters
        ----------
        mode : Mode
            A classified mode.

        Returns
        -------
        bool
            True if a kind matches (``elastic`` and ``rigid`` by :data:`RIGID_MODE_HZ`, ``disc`` by the disc kinds).
        """
        for kind in self.kinds:
            if kind == "elastic" and mode.frequency_hz >= RIGID_MODE_HZ:
                return True
            if kind == "rigid" and mode.frequency_hz < RIGID_MODE_HZ:
                return True
            if kind == "disc" and mode.kind in DISC_KINDS:
                return True
            if mode.kind == kind:
                return True
        return False

    def select(self, modes: Iterable[Mode]) -> Mode | None:
        """Return the ``rank``-th matching mode of ``modes`` (in their order), or None if there are fewer.

        Parameters
        ----------
        modes : iterable of Mode
            Modes in ascending frequency.

        Returns
        -------
        Mode or None
            The selected mode.
        """
        chosen = [m for m in modes if self.matches(m)]
        return chosen[self.rank - 1] if len(chosen) >= self.rank else None


@dataclass(frozen=True)
class ReferenceMode:
    """A reference frequency (Table 2) with its matching rule."""

    order: int  #: Table 2 order
    frequency_hz: float  #: [Hz]
    selector: ModeSelector
    fitted: bool  #: used as a calibration target by default
    note: str


@dataclass(frozen=True)
class Table2:
    """The paper's Table 2 with its matching rule (``reference/table2.yaml``)."""

    source: str
    matching_rule: str
    modes: tuple[ReferenceMode, ...]

    @property
    def frequencies_hz(self) -> tuple[float, ...]:
        """Table 2's frequencies [Hz] in its order."""
        return tuple(ref.frequency_hz for ref in self.modes)


@functools.lru_cache(maxsize=1)
def load_table2() -> Table2:
    """Table 2 and its matching rule, read from the package data ``reference/table2.yaml``."""
    text = resources.files("pig_exudyn").joinpath("reference/table2.yaml").read_text(encoding="utf-8")
    data = parse_yaml(text, "reference/table2.yaml")
    modes = tuple(
        ReferenceMode(
            int(entry["order"]),
            float(entry["frequency_hz"]),
            ModeSelector(tuple(entry["modes"]), int(entry.get("rank", 1))),
            bool(entry["fitted"]),
            str(entry["note"]),
        )
        for entry in data["modes"]
    )
    rule = " ".join(data["matching_rule"].split()).replace("{rigid_mode_hz}", f"{RIGID_MODE_HZ}")
    return Table2(str(data["source"]), rule, modes)


# ---------------------------------------------------------------------------------------------
# Classification
# ---------------------------------------------------------------------------------------------


def nodal_diameter(amplitudes: np.ndarray) -> int:
    """Dominant circumferential harmonic j (0 .. n/2) of amplitudes at n equally spaced segments."""
    spectrum = np.abs(np.fft.rfft(np.asarray(amplitudes, dtype=float)))
    return int(np.argmax(spectrum))


def classify_mode(
    energy: dict[str, float], frequency_hz: float, patterns: dict[str, np.ndarray] | None = None
) -> tuple[str, str, str | None, int | None]:
    """(kind, label, disc, nodal diameter) of a mode from its energy fractions (see module docstring).

    Parameters
    ----------
    energy : dict
        Kinetic-energy fraction [-] per group (:data:`BODY_GROUPS` keys and :data:`DISC_GROUPS`).
    frequency_hz : float
        The mode's frequency [Hz]; below :data:`RIGID_MODE_HZ` a body mode is "rigid ...".
    patterns : dict, optional
        Segment amplitudes per disc group, for the nodal diameter of a disc mode.
    """
    body = {name: energy.get(group, 0.0) for group, name in BODY_GROUPS.items()}
    body_share = sum(body.values())
    if body_share >= 0.5:
        return _body_mode(body, body_share, frequency_hz)
    radial = energy.get("front_radial", 0.0) + energy.get("rear_radial", 0.0)
    rod = energy.get("front_rod", 0.0) + energy.get("rear_rod", 0.0)
    group = "radial" if radial >= rod else "rod"
    front = energy.get(f"front_{group}", 0.0)
    rear = energy.get(f"rear_{group}", 0.0)
    share = front / (front + rear) if front + rear > 0 else 0.5
    disc = "front" if share >= 0.8 else "rear" if share <= 0.2 else "both"
    nodal = None
    if patterns is not None:
        key = f"{'front' if front >= rear else 'rear'}_{group}"
        nodal = nodal_diameter(patterns[key])
    if group == "radial":
        kind = "disc breathing" if nodal == 0 else "disc radial"
    else:
        kind = "rod flapping"
    label = f"{kind} ({disc} disc{'s' if disc == 'both' else ''}" + (f", j={nodal})" if nodal is not None else ")")
    return kind, label, disc, nodal


def _body_mode(body: dict[str, float], body_share: float, frequency_hz: float) -> tuple[str, str, None, None]:
    """A body mode: named after its largest group, labelled with a second group that holds a quarter or more."""
    ranked = sorted(body.items(), key=lambda item: -item[1])
    kind = ("rigid " if frequency_hz < RIGID_MODE_HZ else "") + ranked[0][0]
    second = ranked[1]
    label = f"{kind} + {second[0]}" if second[1] >= 0.25 * body_share and second[1] >= 0.15 else kind
    return kind, label, None, None


def damped_modes(eigenvalues: np.ndarray) -> tuple[DampedMode, ...]:
    """Oscillatory damped modes, ascending in frequency, from the complex eigenvalues [1/s].

    Real (over-damped) roots and the negative-frequency half of each conjugate pair are dropped.
    """
    values = eigenvalues[np.isfinite(eigenvalues)]
    oscillatory = values[values.imag / (2.0 * math.pi) > 1e-3]
    oscillatory = oscillatory[np.argsort(oscillatory.imag)]
    return tuple(DampedMode(float(v.imag / (2.0 * math.pi)), float(-v.real / abs(v))) for v in oscillatory)


def classify_modes(raw: Iterable[RawMode]) -> tuple[Mode, ...]:
    """Name each raw mode (:func:`classify_mode`), numbered 1, 2, ... in the order given (by frequency)."""
    modes = []
    for order, mode in enumerate(raw, start=1):
        kind, label, disc, nodal = classify_mode(mode.energy, mode.frequency_hz, mode.patterns)
        modes.append(Mode(order, mode.frequency_hz, mode.eigenvalue, kind, label, disc, nodal, mode.energy))
    return tuple(modes)


def modal_analysis(solution: EigenSolution) -> ModalAnalysis:
    """The named modes of one case from its raw eigen data (undamped and, if computed, at sliding).

    Parameters
    ----------
    solution : EigenSolution
        What :func:`pig_exudyn.simulate.linearise.eigen_solution` found: undamped modes by
        frequency [Hz] with their energy groups, complex eigenvalues at sliding [1/s] or None.

    Returns
    -------
    ModalAnalysis
        Every undamped mode with its kind, label, disc and nodal diameter (:func:`classify_mode`);
        the oscillatory damped modes at sliding (:func:`damped_modes`), empty if not computed.
    """
    sliding = () if solution.sliding_eigenvalues is None else damped_modes(solution.sliding_eigenvalues)
    return ModalAnalysis(
        solution.name,
        solution.config,
        solution.coordinates,
        solution.constraints,
        classify_modes(solution.modes),
        sliding,
        solution.exudyn_frequencies_hz,
        solution.stiffness_asymmetry,
    )


def mode_shapes(raw: RawModeShapes) -> ModeShapes:
    """Name the modes of one case's raw mode shapes (shapes and system unchanged).

    Parameters
    ----------
    raw : RawModeShapes
        The solver's mode shapes.

    Returns
    -------
    ModeShapes
        The same shapes with classified modes.
    """
    return ModeShapes(raw.name, raw.config, raw.system, raw.q0, classify_modes(raw.modes), raw.vectors)


# ---------------------------------------------------------------------------------------------
# Table 2 matching and the JSON record
# ---------------------------------------------------------------------------------------------


def match_table2(analysis: ModalAnalysis, references: Iterable[ReferenceMode] | None = None) -> list[dict[str, Any]]:
    """Pair Table 2's modes with the model's by its matching rule (one row per reference).

    Parameters
    ----------
    analysis : ModalAnalysis
        The case's modal analysis.
    references : iterable of ReferenceMode, optional
        Default: :func:`load_table2`'s modes.

    Returns
    -------
    list of dict
        Per reference: its order and frequency [Hz], the matched model mode (order, frequency [Hz],
        kind; None if none matches) and the relative difference [-].
    """
    rows = []
    for ref in load_table2().modes if references is None else references:
        mode = ref.selector.select(analysis.modes)
        difference = None
        if mode is not None and ref.frequency_hz > 1e-3:  # a rigid-body reference has no meaningful ratio
            difference = (mode.frequency_hz - ref.frequency_hz) / ref.frequency_hz
        rows.append(
            {
                "table2_order": ref.order,
                "table2_hz": ref.frequency_hz,
                "fitted": ref.fitted,
                "note": ref.note,
                "model_order": mode.order if mode else None,
                "model_hz": mode.frequency_hz if mode else None,
                "model_kind": mode.label if mode else None,
                "relative_difference": difference,
            }
        )
    return rows


#: Parameter sections recorded with each case's modes.
RECORDED_SECTIONS = ("body", "disc", "contact", "drive", "environment")


def analysis_record(analysis: ModalAnalysis, shown: int = 40) -> dict[str, Any]:
    """Return the JSON entry of one case (``modes.json``); ``shown`` limits the modes listed in full.

    Parameters
    ----------
    analysis : ModalAnalysis
        The case's modal analysis.
    shown : int
        Number of modes (and damped sliding modes) listed with all their fields.

    Returns
    -------
    dict of str to any
        Frequencies [Hz], kinds, the analytic modes, the Table 2 match and the recorded parameters.
    """
    return {
        "name": analysis.name,
        "status": "ok",
        "error": None,
        "coordinates": analysis.coordinates,
        "constraints": analysis.constraints,
        "dof": len(analysis.modes),
        "frequencies_hz": analysis.frequencies_hz,
        "kinds": [m.label for m in analysis.modes],
        "exudyn_frequencies_hz": list(analysis.exudyn_frequencies_hz),
        "stiffness_asymmetry": analysis.stiffness_asymmetry,
        "modes": [{**asdict(m), "stable": m.stable} for m in analysis.modes[:shown]],
        "analytic": [asdict(m) for m in analytic_pig_modes(analysis.config)],
        "table2_match": match_table2(analysis),
        "sliding_damped": [asdict(m) for m in analysis.sliding[:shown]],
        "parameters": {k: v for k, v in analysis.config.flat().items() if k.split(".")[0] in RECORDED_SECTIONS},
    }
