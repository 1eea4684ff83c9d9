"""The undamped modes of a case together with their shape vectors, for drawing them (raw data).

:func:`raw_mode_shapes` takes the same steps, in the same order, as
:func:`pig_exudyn.simulate.linearise.eigen_solution` (preloaded equilibrium, axial and roll pins off,
linearisation with the complete stiffness, undamped eigen-solution sorted by frequency, energy
groups), and keeps what that one drops: the rebuilt system at its equilibrium and the mode
shapes over the ODE2 coordinates. The damped modes at steady sliding and Exudyn's comparison
frequencies are not computed (they do not change the undamped modes). The modes are named by
:func:`pig_exudyn.analysis.modal.mode_shapes`.
"""

from __future__ import annotations

from pig_exudyn.config.records import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.results.modal import RawModeShapes
from pig_exudyn.simulate.linearise import equilibrium_system, linearise, raw_modes, undamped_eigen


def raw_mode_shapes(cfg: PigConfig, name: str = "case") -> RawModeShapes:
    """Compute the undamped modes of ``eigen_solution`` together with their shape vectors.

    Parameters
    ----------
    cfg : PigConfig
        The case.
    name : str
        Case name, carried along for titles and file names.

    Returns
    -------
    RawModeShapes
        The modes, the mass-normalised shape vectors, the equilibrium coordinates and the system.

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
    modes, shapes = raw_modes(system, q0, eigenvalues, vectors)
    return RawModeShapes(name, cfg, system, q0, modes, shapes)
