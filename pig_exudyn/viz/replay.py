"""Replay a solved case: rebuild its system from ``config.json``, load ``solution.sol``, view it.

A result folder of a case (see :mod:`pig_exudyn.workflows.study`) holds the resolved SI configuration and,
with ``--solution``, an Exudyn binary solution file of the position coordinates. :func:`load_case` has the
caller's :data:`SystemBuilder` rebuild the identical system (the same builder, then the same steady-state
preload solve: :func:`pig_exudyn.workflows.viz.replay_system`; this package draws, it neither builds nor
solves) and refuses a file that does not fit it: another coordinate count, or other initial coordinates (a
file from another package version, or an edited config.json). :func:`view_case` opens Exudyn's
``SolutionViewer`` on it with the PIG drawn (:func:`pig_exudyn.viz.exudyn_graphics.add_graphics`), but only
after :func:`pig_exudyn.viz.display.display_problem` has found a usable X display: Exudyn aborts the whole
process when it is asked to open a window without one.
"""

from __future__ import annotations

import importlib
import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.records import FLOW_ONLY_PREFIXES, NEUTRAL_DEFAULTS, PigConfig
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.integrity import check_recorded_file, read_checked_json
from pig_exudyn.results.layout import CONFIG_FILE, SOLUTION_FILE, SUMMARY_FILE
from pig_exudyn.results.summary import read_study_summary
from pig_exudyn.viz.display import NO_DISPLAY_HINT, display_problem
from pig_exudyn.viz.exudyn_graphics import add_graphics, configure_visualization

log = logging.getLogger("pig_exudyn")

#: largest difference [m or rad] between the file's first row and the rebuilt preloaded state
INITIAL_STATE_TOLERANCE = 1e-9

#: The contact of a ring disc's points at rest: ``(ring handle, point centres (M, 3) [m])`` ->
#: ``(elastic contact forces (M, 3) [N], normal forces (M,) [N])``, as the ring's contact law gives them.
RingContact = Callable[[Any, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class DrawnSystem:
    """A system rebuilt for drawing, with what drawing it needs of the model that built it."""

    system: Any  #: PigSystem, preloaded like the solved one (or the bodies standing for its coordinates)
    ring_contact: RingContact | None = None  #: the ring discs' contact law (needed when ``system.rings``)
    #: the system that wrote the solution, where the drawn one has other coordinates (``model.coordinates: minimal``)
    solved_system: Any = None
    #: the stored coordinate rows (m, n_solved) as the drawn system's (m, n_drawn); with ``solved_system``
    view: Callable[[np.ndarray], np.ndarray] | None = None


#: Rebuilds the preloaded system of a configuration for drawing. A module-level function: the
#: Exudyn renderer's child process finds it again by its qualified name (:func:`builder_reference`).
SystemBuilder = Callable[[PigConfig], DrawnSystem]


def builder_reference(build: SystemBuilder) -> str:
    """``module:qualified.name`` of a module-level builder, for a child process (:func:`resolve_builder`).

    Parameters
    ----------
    build : SystemBuilder
        A function defined at the top level of a module.

    Returns
    -------
    str
        Its module and qualified name, joined by ``:``.

    Raises
    ------
    ConfigError
        ``build`` is a lambda or a local function, which no other process can find.
    """
    module, name = getattr(build, "__module__", None), getattr(build, "__qualname__", "")
    if not module or not name or "<" in name:
        raise ConfigError(f"the system builder {build!r} is not a module-level function")
    return f"{module}:{name}"


def resolve_builder(reference: str) -> SystemBuilder:
    """The builder named by :func:`builder_reference`.

    Parameters
    ----------
    reference : str
        ``module:qualified.name``.

    Returns
    -------
    SystemBuilder
        The function of that name, its module imported.
    """
    module, _, name = reference.partition(":")
    target: Any = importlib.import_module(module)
    for part in name.split("."):
        target = getattr(target, part)
    return target


# ---------------------------------------------------------------- configuration and solution


def config_from_record(record: Mapping[str, Any], *, source: str = CONFIG_FILE) -> PigConfig:
    """Rebuild the configuration of a case from its ``config.json`` record.

    Parameters
    ----------
    record : mapping
        Dotted key -> ``{"value": SI value, "source": text}`` (as written by the runner), or
        dotted key -> SI value.
    source : str
        Name of the record's file, for error messages.

    Returns
    -------
    PigConfig
        The validated configuration; its :meth:`PigConfig.flat` equals the record's values.

    Raises
    ------
    ConfigError
        Keys missing or unknown (a record of another package version), or a value out of range.
    """
    values = {key: (entry["value"] if isinstance(entry, Mapping) else entry) for key, entry in record.items()}
    # any complete parameter set serves as the base: every value is replaced and validated again
    base = resolve_config(load_parameter_set("paper"))
    if values.get("drive.mode") != "flow":  # a record from before the flow drive: its keys act on nothing here
        inert = {k: v for k, v in base.flat().items() if k.startswith(FLOW_ONLY_PREFIXES) and k not in values}
        values.update(inert)
    for key, neutral, depending in NEUTRAL_DEFAULTS:  # a record from before the key: it behaved as the default
        if key not in values:
            values[key] = neutral
            values.update({k: v for k, v in base.flat().items() if k in depending and k not in values})
    missing = sorted(set(PARAMETER_SPECS) - set(values))
    unknown = sorted(set(values) - set(PARAMETER_SPECS))
    if missing or unknown:
        parts = ([f"lacks {', '.join(missing)}"] if missing else []) + (
            [f"has unknown {', '.join(unknown)}"] if unknown else []
        )
        raise ConfigError(f"{'; '.join(parts)} (written by another pig_exudyn version?)", source=source)
    try:
        return base.replace(**values)
    except ConfigError as exc:
        raise ConfigError(str(exc), source=source) from None


def load_solution(path: Path) -> dict[str, Any]:
    """Read an Exudyn solution file (text or binary) with ``exudyn.utilities.LoadSolutionFile``.

    Raises
    ------
    ConfigError
        Missing, empty or unreadable file.
    """
    from exudyn.utilities import LoadSolutionFile

    path = Path(path)
    if not path.is_file():
        raise ConfigError(
            "no solution file; run the study with --solution (or output.solution_file: true)", source=str(path)
        )
    check_recorded_file(path)  # a file of another size or digest than the case wrote is refused, named
    try:
        solution = LoadSolutionFile(str(path), verbose=False)
    except Exception as exc:  # LoadSolutionFile raises ValueError, IndexError, ... on a bad file
        raise ConfigError(
            f"not a readable Exudyn solution file ({type(exc).__name__}: {exc})", source=str(path)
        ) from None
    data = np.atleast_2d(np.asarray(solution["data"], dtype=float))
    if solution["nRows"] < 1 or data.shape[0] < 1:
        raise ConfigError("the solution file holds no rows", source=str(path))
    solution["data"] = data
    return solution


def check_solution_fits(
    system, solution: Mapping[str, Any], *, source: str = SOLUTION_FILE, tolerance: float = INITIAL_STATE_TOLERANCE
) -> None:
    """Refuse a solution that was not written by the rebuilt ``system``.

    The file must hold exactly the system's position (ODE2) coordinates, and its first row must be
    the system's preloaded initial state (a system from :func:`pig_exudyn.workflows.viz.replay_system`).

    Raises
    ------
    ConfigError
        Column count or initial coordinates differ.
    """
    import exudyn as exu

    n_ode2 = system.mbs.systemData.ODE2Size()
    columns = [int(c) for c in solution["columnsExported"]]
    if columns[0] != n_ode2 or solution["data"].shape[1] < 1 + n_ode2:
        raise ConfigError(
            f"holds {columns[0]} position coordinates but the rebuilt system has {n_ode2}; "
            "the file was written by another model or package version",
            source=source,
        )
    initial = np.asarray(system.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    first = solution["data"][0, 1 : 1 + n_ode2]
    deviation = float(np.max(np.abs(first - initial))) if n_ode2 else 0.0
    if not deviation <= tolerance:  # also catches NaN
        raise ConfigError(
            f"its first row differs from the rebuilt preloaded state by {deviation:.3g} "
            f"(> {tolerance:g}); "
            "the file does not belong to this config.json or package version",
            source=source,
        )


@dataclass
class ReplayCase:
    """A rebuilt case and its stored solution, ready to be drawn at any stored time."""

    folder: Path
    name: str
    config: Any  #: PigConfig of the case
    system: Any  #: PigSystem rebuilt and preloaded like the solved one
    solution: dict[str, Any]  #: LoadSolutionFile output (``data`` rows: time, coordinates)
    summary: dict[str, Any] | None  #: the case's entry of the study's summary.json, if found
    ring_contact: RingContact | None = None  #: the ring discs' contact law (:class:`DrawnSystem`)

    @property
    def times(self) -> np.ndarray:
        """Stored times [s]."""
        return self.solution["data"][:, 0]

    @property
    def n_coordinates(self) -> int:
        """The number of position (ODE2) coordinates per stored row (the file's ``columnsExported[0]``)."""
        return int(self.solution["columnsExported"][0])

    def coordinates_at(self, t: float) -> np.ndarray:
        """Position coordinates at time ``t`` [s], linearly interpolated between stored rows.

        Rows are ~0.2 ms apart; the rotation parameters change by far less than a degree between
        two rows, so linear interpolation of them is exact to drawing accuracy.

        Parameters
        ----------
        t : float
            Simulated time [s]; before the first or after the last stored row, that row is returned.

        Returns
        -------
        ndarray
            The :attr:`n_coordinates` ODE2 coordinates at ``t`` [m for positions, rad for rotation
            parameters], a new array.
        """
        data, times = self.solution["data"], self.times
        q = data[:, 1 : 1 + self.n_coordinates]
        if t <= times[0]:
            return q[0].copy()
        if t >= times[-1]:
            return q[-1].copy()
        i = int(np.searchsorted(times, t, side="right")) - 1
        span = times[i + 1] - times[i]
        w = (t - times[i]) / span if span > 0 else 0.0
        return (1.0 - w) * q[i] + w * q[i + 1]

    def set_state(self, q: np.ndarray, t: float) -> None:
        """Put coordinates ``q`` into the system's visualization state (read by the drawing code).

        Parameters
        ----------
        q : ndarray
            The ODE2 coordinates, as :meth:`coordinates_at` returns them [m for positions, rad for
            rotation parameters].
        t : float
            Simulated time [s] set with them.
        """
        import exudyn as exu

        data = self.system.mbs.systemData
        data.SetODE2Coordinates(list(q), configuration=exu.ConfigurationType.Visualization)
        data.SetTime(float(t), configurationType=exu.ConfigurationType.Visualization)

    def ring_contact_at_rest(self, ring, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Elastic contact forces (M, 3) [N] and normal forces (M,) [N] of a ring disc's points at rest.

        Parameters
        ----------
        ring : AncfRing
            One of ``system.rings``.
        points : numpy.ndarray
            (M, 3) [m] the ring's contact point centres.

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            Forces (M, 3) [N] and normal forces (M,) [N] of the case's :data:`RingContact`.

        Raises
        ------
        ConfigError
            The case was assembled without its rings' contact law.
        """
        if self.ring_contact is None:
            raise ConfigError(f"case {self.name} was rebuilt without its ring discs' contact law")
        return self.ring_contact(ring, points)


def load_case(case_dir: Path, *, build: SystemBuilder) -> ReplayCase:
    """Rebuild the system of a solved case and load its solution file.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol``.
    build : SystemBuilder
        Rebuilds the preloaded system the solution starts from
        (:func:`pig_exudyn.workflows.viz.replay_system`).

    Returns
    -------
    ReplayCase
        The rebuilt case with its solution.

    Raises
    ------
    ConfigError
        Missing or unreadable files, or a solution that does not fit the rebuilt system.
    """
    folder = check_case_folder(case_dir)
    config_path = folder / CONFIG_FILE
    record = read_checked_json(config_path)  # refused, naming it, if damaged
    if not isinstance(record, Mapping):
        raise ConfigError(f"damaged {CONFIG_FILE}: must map dotted keys to {{value, source}}", source=str(config_path))
    cfg = config_from_record(record, source=str(config_path))
    solution = load_solution(folder / SOLUTION_FILE)
    drawn = build(cfg)  # the solution starts from this preloaded state
    check_solution_fits(drawn.solved_system or drawn.system, solution, source=str(folder / SOLUTION_FILE))
    if drawn.view is not None:
        solution = _viewed_solution(solution, drawn.view)
    return ReplayCase(folder, folder.name, cfg, drawn.system, solution, summary_entry(folder), drawn.ring_contact)


def _viewed_solution(solution: dict[str, Any], view: Callable[[np.ndarray], np.ndarray]) -> dict[str, Any]:
    """The solution with its position coordinates replaced by ``view`` of them (the drawn system's)."""
    n_stored = int(solution["columnsExported"][0])
    data = solution["data"]
    drawn = view(data[:, 1 : 1 + n_stored])
    viewed = dict(solution)
    viewed["data"] = np.column_stack([data[:, :1], drawn, data[:, 1 + n_stored :]])
    viewed["columnsExported"] = [drawn.shape[1]] + list(solution["columnsExported"][1:])
    return viewed


def check_case_folder(case_dir: Path) -> Path:
    """Check that ``case_dir`` holds a case's config.json and solution.sol (cheap; nothing is loaded).

    Raises
    ------
    ConfigError
        Not a case folder (the message lists the cases if it is a study folder), or no solution file.
    """
    folder = Path(case_dir)
    if not (folder / CONFIG_FILE).is_file():
        hint = ""
        if (folder / SUMMARY_FILE).is_file():
            hint = f"; this is a study folder, give one of its cases: {', '.join(_case_names(folder))}"
        raise ConfigError(f"no {CONFIG_FILE} here: not a case folder of a result{hint}", source=str(folder))
    if not (folder / SOLUTION_FILE).is_file():
        raise ConfigError(
            f"no {SOLUTION_FILE}; run the study with --solution (or output.solution_file: true)", source=str(folder)
        )
    return folder


def _case_names(study_folder: Path) -> list[str]:
    return sorted(p.parent.name for p in study_folder.glob(f"*/{CONFIG_FILE}"))


def summary_entry(case_folder: Path) -> dict[str, Any] | None:
    """The case's entry of the study's summary.json (as written), None if there is none or it is unreadable.

    Parameters
    ----------
    case_folder : Path
        ``RESULT_DIR/CASE``; the summary is read from ``RESULT_DIR``.

    Returns
    -------
    dict or None
        The entry's keys (:meth:`pig_exudyn.results.summary.CaseSummary.to_dict`: keys of older
        summaries under their present names).
    """
    try:
        entry = read_study_summary(case_folder.parent).case(case_folder.name)
    except ConfigError:
        return None
    return entry.to_dict() if entry is not None else None


# ---------------------------------------------------------------- the viewer


def pipe_extent(case: ReplayCase, margin: float = 0.25) -> tuple[float, float]:
    """Axial range [m] of the pipe to draw: where the PIG goes, plus ``margin``, and the weld."""
    x = case.solution["data"][:, 1]  # body node axial displacement
    x0 = case.config.body.com_offset
    lo = min(float(np.min(x)) + x0, case.config.weld.position) - margin
    hi = max(float(np.max(x)) + x0, case.config.weld.position) + margin
    return lo, hi


def view_case(
    case_dir: Path,
    *,
    build: SystemBuilder,
    show_contact_forces: bool = False,
    row_increment: int = 1,
    track: bool = True,
    environ: Mapping[str, str] | None = None,
) -> None:
    """Open Exudyn's SolutionViewer on a solved case.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` with config.json and solution.sol.
    build : SystemBuilder
        Rebuilds the case's preloaded system (:func:`load_case`).
    show_contact_forces : bool
        Draw the tips' elastic contact forces.
    row_increment : int
        Show every n-th stored row.
    track : bool
        Camera follows the PIG.
    environ : mapping, optional
        Environment whose display is checked (default ``os.environ``), see
        :func:`pig_exudyn.viz.display.display_problem`.

    Raises
    ------
    ConfigError
        No usable display (checked before anything opens), or the case cannot be replayed.
    """
    check_case_folder(case_dir)  # a wrong path is reported before the display
    problem = display_problem(environ)
    if problem:
        raise ConfigError(f"cannot open the viewer: {problem}; {NO_DISPLAY_HINT}")
    if row_increment < 1:
        raise ConfigError(f"{row_increment} is out of range; must be >= 1", key="--every")
    case = load_case(case_dir, build=build)
    add_graphics(
        case.system, pipe_extent(case), show_contact_forces=show_contact_forces, ring_contact=case.ring_contact_at_rest
    )
    sc = case.system.system_container
    configure_visualization(sc, case.system, track=track)
    import exudyn.interactive as interactive

    sc.renderer.Start()
    try:
        interactive.SolutionViewer(
            case.system.mbs,
            case.solution,
            rowIncrement=row_increment,
            title=f"pig-exudyn: {case.folder.parent.name}/{case.name}",
        )
    finally:
        sc.renderer.Stop()
