"""Typed records of the modes of a case (numpy only, no Exudyn).

Two kinds live here. The *raw* records are what the linearisation
(:mod:`pig_exudyn.simulate.linearise`) finds: eigenvalues, kinetic-energy groups and segment
patterns per mode, complex eigenvalues at steady sliding. The *named* records are what the
classification (:mod:`pig_exudyn.analysis.modal`) makes of them: each mode with its kind, disc and
nodal diameter. Both sides import this module, so neither has to import the other.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pig_exudyn.config.records import PigConfig

__all__ = ["DampedMode", "EigenSolution", "ModalAnalysis", "Mode", "ModeShapes", "RawMode", "RawModeShapes"]


@dataclass(frozen=True)
class RawMode:
    """One undamped mode as the eigen-solution gives it, before it is named."""

    frequency_hz: float  #: [Hz] sqrt(abs(omega^2)) / 2 pi
    eigenvalue: float  #: omega^2 [1/s^2], signed
    energy: dict[str, float]  #: kinetic-energy fraction per group [-]
    patterns: dict[str, np.ndarray]  #: segment amplitudes per disc group (for the nodal diameter)


@dataclass(frozen=True)
class EigenSolution:
    """The raw eigen data of one case: undamped modes by frequency, sliding eigenvalues, comparison."""

    name: str
    config: PigConfig
    coordinates: int  #: ODE2 coordinates of the model
    constraints: int  #: algebraic equations
    modes: tuple[RawMode, ...]  #: ascending in frequency
    sliding_eigenvalues: np.ndarray | None = None  #: complex [1/s] of the first-order system; None = not computed
    exudyn_frequencies_hz: tuple[float, ...] = field(default_factory=tuple)  #: ComputeODE2Eigenvalues
    stiffness_asymmetry: float = 0.0  #: ||K - K^T|| / ||K|| of the projected complete stiffness [-]


@dataclass(frozen=True)
class Mode:
    """One undamped mode of the linearised model."""

    order: int  #: 1-based, by frequency
    frequency_hz: float  #: [Hz] sqrt(abs(omega^2)) / 2 pi
    eigenvalue: float  #: omega^2 [1/s^2], signed
    kind: str  #: e.g. "rigid axial", "heave", "pitch", "rod flapping", "disc breathing"
    label: str  #: kind with its disc, nodal diameter or second group
    disc: str | None  #: "front", "rear", "both" for disc modes
    nodal_diameter: int | None  #: dominant circumferential harmonic of a disc mode
    energy: dict[str, float]  #: kinetic-energy fraction per group [-]

    @property
    def stable(self) -> bool:
        """True unless omega^2 < 0 (a linearly unstable equilibrium in this mode)."""
        return self.eigenvalue >= 0.0


@dataclass(frozen=True)
class DampedMode:
    """A damped mode at steady sliding (complex eigenvalue lambda)."""

    frequency_hz: float  #: [Hz] abs(Im lambda) / 2 pi
    damping_ratio: float  #: [-] -Re lambda / abs(lambda)


@dataclass(frozen=True)
class ModalAnalysis:
    """Modes of one case."""

    name: str
    config: PigConfig
    coordinates: int  #: ODE2 coordinates of the model
    constraints: int  #: algebraic equations
    modes: tuple[Mode, ...]
    sliding: tuple[DampedMode, ...] = field(default_factory=tuple)
    exudyn_frequencies_hz: tuple[float, ...] = field(default_factory=tuple)  #: ComputeODE2Eigenvalues, for comparison
    stiffness_asymmetry: float = 0.0  #: ||K - K^T|| / ||K|| of the projected complete stiffness [-]

    @property
    def frequencies_hz(self) -> list[float]:
        """Undamped frequencies [Hz], ascending."""
        return [m.frequency_hz for m in self.modes]


@dataclass
class RawModeShapes:
    """The raw undamped modes of one case with their shapes and the system at its equilibrium."""

    name: str
    config: PigConfig
    system: Any  #: PigSystem at the preloaded equilibrium (pins off)
    q0: np.ndarray  #: (n,) equilibrium ODE2 coordinates [m, rad]
    modes: tuple[RawMode, ...]  #: ascending in frequency
    vectors: np.ndarray  #: (n, n_modes) mode shapes over the ODE2 coordinates, column i = modes[i]


@dataclass
class ModeShapes:
    """The named modes of one case with their shapes, and the rebuilt system at its equilibrium."""

    name: str
    config: PigConfig
    system: Any  #: PigSystem at the preloaded equilibrium (pins off)
    q0: np.ndarray  #: (n,) equilibrium ODE2 coordinates [m, rad]
    modes: tuple[Mode, ...]  #: as :func:`pig_exudyn.workflows.modes.compute_modes` gives them
    vectors: np.ndarray  #: (n, n_modes) mode shapes over the ODE2 coordinates, column i = modes[i]
    #: the system drawn for it where ``system`` has other coordinates (a kinematic tree is drawn as bodies)
    drawn: Any = None
    #: coordinate rows (m, n) of ``system`` as ``drawn``'s (m, n_drawn); with ``drawn``
    view: Any = None

    def shape(self, order: int) -> np.ndarray:
        """Return the raw (mass-normalised) shape of the 1-based mode ``order``.

        Parameters
        ----------
        order : int
            Mode number, 1 for the lowest.

        Returns
        -------
        numpy.ndarray
            The column ``order - 1`` of :attr:`vectors`, one entry per system coordinate.
        """
        return self.vectors[:, order - 1]
