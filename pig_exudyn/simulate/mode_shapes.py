"""The undamped modes of a case together with their shape vectors, for drawing them.

:func:`compute_mode_shapes` takes the same steps, in the same order, as
:func:`pig_exudyn.simulate.linearise.compute_modes` (preloaded equilibrium, axial and roll pins off,
linearisation with the complete stiffness, undamped eigen-solution sorted by frequency,
classification), and keeps what that one drops: the rebuilt system at its equilibrium and the mode
shapes over the ODE2 coordinates. The damped modes at steady sliding and Exudyn's comparison
frequencies are not computed (they do not change the undamped modes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pig_exudyn.analysis.modal import Mode
from pig_exudyn.config.specs import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.simulate.linearise import classified_modes, equilibrium_system, linearise, undamped_eigen


@dataclass
class ModeShapes:
    """The modes of one case with their shapes, and the rebuilt system at its equilibrium."""

    name: str
    config: PigConfig
    system: Any  #: PigSystem at the preloaded equilibrium (pins off)
    q0: np.ndarray  #: (n,) equilibrium ODE2 coordinates [m, rad]
    modes: tuple[Mode, ...]  #: as :func:`pig_exudyn.simulate.linearise.compute_modes` gives them
    vectors: np.ndarray  #: (n, n_modes) mode shapes over the ODE2 coordinates, column i = modes[i]

    def shape(self, order: int) -> np.ndarray:
        """The raw (mass-normalised) shape of the 1-based mode ``order``."""
        return self.vectors[:, order - 1]


def compute_mode_shapes(cfg: PigConfig, name: str = "case") -> ModeShapes:
    """The undamped modes of ``compute_modes`` together with their shape vectors.

    Parameters
    ----------
    cfg : PigConfig
        The case.
    name : str
        Case name, carried along for titles and file names.

    Raises
    ------
    SimulationError
        The equilibrium or the eigen-solution failed, or a frequency is not finite.
    """
    import exudyn as exu

    system, q0 = equilibrium_system(cfg)
    try:
        eigenvalues, vectors, _ = undamped_eigen(linearise(system, q0))
    except exu.ExudynError as exc:
        raise SimulationError(f"linearisation failed: {exc}") from None
    modes, shapes = classified_modes(system, q0, eigenvalues, vectors)
    return ModeShapes(name, cfg, system, q0, modes, shapes)
