"""Command line: ``pig-exudyn validate|run STUDY.yaml``.

Each subcommand parses its options and calls the public API. Exit codes: 0 success, 1 a simulation
failed (the other cases still ran), 2 bad input (one line on stderr, no traceback unless --debug),
130 interrupted (Ctrl-C; one line, for ``run`` the command that resumes it), 143 terminated (SIGTERM,
handled as Ctrl-C is: the same cleanup and line). Usage errors are one line too; an unexpected error
is one line naming it (exit 1; ``--debug`` shows the traceback).
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import shlex
import signal
import sys
import threading
from importlib import metadata
from pathlib import Path

from pig_exudyn.cli.checks import check_jobs
from pig_exudyn.cli.modes import MODES_COMMANDS, add_modes_commands
from pig_exudyn.cli.options import add_set_option, add_sweep_option
from pig_exudyn.cli.viz import VIEWER_COMMANDS, add_viewer_commands
from pig_exudyn.config.study import Study, load_study, parse_cli_overrides
from pig_exudyn.config.study_cases import parse_cli_sweep
from pig_exudyn.errors import (
    EXIT_BAD_INPUT,
    EXIT_INTERRUPTED,
    ConfigError,
    PigError,
    StorageError,
    Terminated,
    clip,
    stored_error,
)

log = logging.getLogger("pig_exudyn")


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line on stderr (exit 2), like every other error."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


def version_text() -> str:
    """``pig-exudyn 0.2.0 (Exudyn 1.13.6)``, read from the installed distributions (Exudyn is not imported)."""
    from pig_exudyn import __version__

    try:
        exudyn = metadata.version("exudyn")
    except metadata.PackageNotFoundError:
        exudyn = "not installed"
    return f"pig-exudyn {__version__} (Exudyn {exudyn})"


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="pig-exudyn", description="PIG girth-weld studies with Exudyn")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    parser.add_argument("--version", action="version", version=version_text())
    sub = parser.add_subparsers(dest="command", required=True)
    _add_validate_command(sub)
    _add_run_command(sub)
    _add_report_commands(sub)
    add_viewer_commands(sub)
    add_modes_commands(sub)
    return parser


def _add_validate_command(sub) -> None:
    validate = sub.add_parser("validate", help="check a study (or calibration) file without running it")
    validate.add_argument("study", type=Path)
    add_set_option(validate)
    add_sweep_option(validate)
    validate.add_argument(
        "--case",
        dest="cases",
        action="append",
        default=[],
        metavar="NAME",
        help="list and --show only this case (repeat for several; every case is still checked)",
    )
    validate.add_argument(
        "--show", action="store_true", help="print every resolved SI value per case, with its unit and source"
    )


def _add_run_command(sub) -> None:
    run = sub.add_parser("run", help="run every case of a study")
    run.add_argument("study", type=Path)
    run.add_argument("--out", type=Path, default=None, help="result folder (default results/<name>)")
    run.add_argument(
        "--force",
        action="store_true",
        help="rerun every case of an existing result folder (files run does not write are kept)",
    )
    run.add_argument(
        "--resume",
        action="store_true",
        help="continue an existing result folder: run only the cases not finished with the same configuration",
    )
    run.add_argument("--retry-failed", action="store_true", help="as --resume, and rerun the failed cases too")
    add_set_option(
        run,
        "override a dotted key for every case, e.g. --set solver.end_time='0.1 s' (not one the study "
        "varies: see --sweep)",
    )
    add_sweep_option(run)
    run.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="cases run in parallel (one process each; with --executor dask: local workers)",
    )
    run.add_argument(
        "--executor",
        choices=("local", "dask"),
        default="local",
        help="local process pool (default) or dask.distributed (pip install 'pig_exudyn[dask]')",
    )
    run.add_argument(
        "--scheduler",
        default=None,
        metavar="tcp://HOST:PORT",
        help="with --executor dask: join this running scheduler instead of starting a local cluster",
    )
    run.add_argument(
        "--case-timeout",
        type=float,
        default=None,
        metavar="SECONDS",
        help="wall-time limit of one case; a case over it fails, the others run on",
    )
    for flag, default, what in (  # bounded waits of --executor dask (pig_exudyn.workflows.dask_executor)
        ("--connect-timeout", 10, "limit of joining the --scheduler, its handshake included"),
        ("--worker-timeout", 60, "with cases left and no Dask worker for this long, the run stops (exit 2)"),
    ):
        run.add_argument(flag, type=float, default=None, metavar="SECONDS", help=f"{what} (default {default} s)")
    run.add_argument(
        "--case",
        dest="cases",
        action="append",
        default=[],
        metavar="NAME",
        help="run only this case of the study (repeat for several)",
    )
    run.add_argument("--no-progress", action="store_true", help="no progress bars")
    run.add_argument(
        "--no-report",
        action="store_true",
        help="no report at the end (write it later with pig-exudyn report); the tables are written",
    )
    run.add_argument(
        "--solution",
        action="store_true",
        help="also write an Exudyn solution file per case (same as --set output.solution_file=true)",
    )


def _add_report_commands(sub) -> None:
    """``report`` (the report of one result folder) and ``fidelity`` (the page over several)."""
    report = sub.add_parser(
        "report",
        help="write the report of a result folder (no simulation): report.md/.html, "
        "or sweep_report.md/.html for a sweep or design of more than 8 cases",
    )
    report.add_argument("result_dir", type=Path)
    report.add_argument(
        "--option",
        dest="options",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="report option (pig_exudyn.report.study_report.ReportOptions), e.g. --option psd_segment_s=0.5",
    )
    fidelity = sub.add_parser(
        "fidelity",
        help="the fidelity page: every number and claim of the paper beside each "
        "parameter set, the screening and the fits (from result folders)",
    )
    fidelity.add_argument("spec", type=Path, help="fidelity file (studies/fidelity.yaml)")
    fidelity.add_argument("--out", type=Path, default=None, help="page folder (default results/<name>)")
    fidelity.add_argument("--force", action="store_true", help="replace an existing page folder")


def cmd_validate(args: argparse.Namespace) -> int:
    from pig_exudyn.config.calibration_parsing import is_calibration_file
    from pig_exudyn.config.fidelity_spec import is_fidelity_file

    if is_calibration_file(args.study):
        return _validate_calibration(args)
    if is_fidelity_file(args.study):
        return _validate_fidelity(args)
    study = load_study(args.study, parse_cli_overrides(args.overrides), parse_cli_sweep(args.sweeps), cases=args.cases)
    if study.line is not None or any(c.line for c in study.cases):
        from pig_exudyn.workflows.line import line_study_points

        line_study_points(study)  # the features' rules, as run applies them
    print(f"{args.study}: valid, {len(study.cases)} case(s): {listed_names([c.name for c in study.cases])}")
    print_config_warnings(study)
    if args.show:
        from pig_exudyn.workflows.report import resolved_values_table

        sets = {s.name: s for s in (c.parameter_set or study.parameter_set for c in study.cases)}
        for parameter_set in sets.values():  # a study comparing parameter sets lists each
            _print_parameter_files(parameter_set)
        for case in study.cases:
            print(resolved_values_table(f"case {case.name}", case.config, case.origins))
    return 0


def _validate_calibration(args: argparse.Namespace) -> int:
    from pig_exudyn.workflows.calibrate import load_calibration

    if args.overrides or args.sweeps or args.cases:
        raise ConfigError(
            "applies to study files; a calibration file fixes its overrides under set:",
            source=str(args.study),
            key="--set" if args.overrides else "--sweep" if args.sweeps else "--case",
        )
    spec = load_calibration(args.study)
    print(
        f"{args.study}: valid calibration {spec.name!r}: fits {', '.join(p.key for p in spec.parameters)} "
        f"to {len(spec.targets)} target(s), from parameter set {spec.parameter_set.name}"
    )
    if args.show:
        from pig_exudyn.workflows.report import resolved_values_table

        _print_parameter_files(spec.parameter_set)
        print(resolved_values_table("start point", spec.config, spec.origins))
    return 0


def _validate_fidelity(args: argparse.Namespace) -> int:
    from pig_exudyn.config.fidelity_spec import load_fidelity_spec

    if args.overrides or args.sweeps or args.cases:
        raise ConfigError(
            "applies to study files; a fidelity file names result folders only",
            source=str(args.study),
            key="--set" if args.overrides else "--sweep" if args.sweeps else "--case",
        )
    spec = load_fidelity_spec(args.study)
    screening = f"screening {spec.screening.name}, " if spec.screening else ""
    print(
        f"{args.study}: valid fidelity file {spec.name!r}: {screening}{len(spec.calibrations)} calibration(s), "
        f"set(s) {', '.join(s.name for s in spec.sets)}"
    )
    return 0


#: most case names ``validate`` lists on its line; the rest are counted
LISTED_CASES = 20


def listed_names(names: list[str], limit: int = LISTED_CASES) -> str:
    """The first ``limit`` of ``names`` and how many more (a 5,000-case study on one line is unreadable)."""
    rest = len(names) - limit
    return ", ".join(names[:limit]) + (
        f" ... and {rest} more (pig-exudyn validate --show lists them)" if rest > 0 else ""
    )


def print_config_warnings(study: Study) -> None:
    """One stderr line per doubtful value the study allows (:func:`pig_exudyn.config.checks.config_warnings`).

    And one per parameter-set file of the study's set (or a base) that a folder earlier on the search
    path hides (:meth:`~pig_exudyn.config.parameter_sets.ParameterSet.shadow_notes`).
    """
    for note in study.parameter_set.shadow_notes():
        print(f"pig-exudyn: warning: {note}", file=sys.stderr)
    cases: dict[str, list[str]] = {}
    for case in study.cases:
        for warning in case.warnings:
            cases.setdefault(warning, []).append(case.name)
    for warning, names in cases.items():
        which = "every case" if len(names) == len(study.cases) else clip("case(s) " + ", ".join(names), 200)
        print(f"pig-exudyn: warning: {which}: {warning}", file=sys.stderr)


def _print_parameter_files(parameter_set) -> None:
    for name, path in parameter_set.files.items():
        print(f"parameter set {name}: {path}")


def cmd_run(args: argparse.Namespace) -> int:
    overrides = parse_cli_overrides(args.overrides)
    if args.solution:
        overrides["output.solution_file"] = True
    study = load_study(args.study, overrides, parse_cli_sweep(args.sweeps), cases=args.cases)
    # Exudyn and the executors only once the study is valid: bad input is refused in a fraction of a second
    from pig_exudyn.workflows.study import ExecutorOptions, StudyClusterLost, StudyInterrupted, run_study

    if args.scheduler is None:  # a remote cluster's size is its own
        check_jobs(args.jobs)
    out = args.out or Path("results") / study.name
    executor = ExecutorOptions(
        args.executor, args.jobs, args.scheduler, args.case_timeout, args.connect_timeout, args.worker_timeout
    )
    if study.line is not None or any(c.line for c in study.cases):
        return _run_line(args, study, out, executor)
    try:
        summary = run_study(
            study,
            out,
            force=args.force,
            resume=args.resume,
            retry_failed=args.retry_failed,
            executor=executor,
            show_progress=not args.no_progress and sys.stderr.isatty(),
            report=not args.no_report,
        )
    except StudyInterrupted as exc:
        print(f"pig-exudyn: {exc}; resume with: {resume_command(args, out)}", file=sys.stderr)
        return exc.exit_code
    except (StorageError, StudyClusterLost) as exc:  # a full disk, a lost cluster: finished cases kept
        print(f"pig-exudyn: error: {exc}: {resume_command(args, out)}", file=sys.stderr)
        return exc.exit_code
    failed = summary.failed
    for case in failed:
        print(f"pig-exudyn: case {case.name} failed: {stored_error(case.error)}", file=sys.stderr)
    for case in summary.cases:
        for warning in case.extra.get("warnings") or ():
            print(f"pig-exudyn: warning: case {case.name}: {warning}", file=sys.stderr)
    flagged = [case for case in summary.cases if case.ok and case.extra.get("flags")]
    for case in flagged:
        for flag in case.extra["flags"]:
            print(f"pig-exudyn: flagged: case {case.name}: {flag}", file=sys.stderr)
    good = len(summary.cases) - len(failed) - len(flagged)
    also = f", {len(flagged)} flagged as unphysical (see flags in summary.json)" if flagged else ""
    print(f"{study.name}: {good}/{len(summary.cases)} case(s) ok{also} -> {out}")
    return 1 if failed else 0


def _run_line(args: argparse.Namespace, study: Study, out: Path, executor) -> int:
    """``run`` of a line study: each case a whole line (pig_exudyn.workflows.line), then its report."""
    from pig_exudyn.workflows.line import run_line_study

    runs = run_line_study(
        study,
        out,
        executor=executor,
        force=args.force,
        resume=args.resume,
        show_progress=not args.no_progress and sys.stderr.isatty(),
        report=not args.no_report,
    )
    for run in runs:
        verdict = "inside spec" if run.readings.inside else "NOT inside spec"
        print(f"{study.name}/{run.name}: {verdict}, arrival {run.readings.arrival_time_s:.5g} s -> {run.folder}")
    return 0


def resume_command(args: argparse.Namespace, out: Path) -> str:
    """The ``run`` command that continues an interrupted run: same study, overrides, executor; --resume."""
    words = ["pig-exudyn", "run", str(args.study), "--out", str(out), "--resume"]
    words += [w for item in args.overrides for w in ("--set", item)]
    words += [w for item in getattr(args, "sweeps", []) for w in ("--sweep", item)]
    words += [w for name in getattr(args, "cases", []) for w in ("--case", name)]
    options = {"--solution": args.solution, "--no-report": args.no_report}
    words += [flag for flag, given in options.items() if given]
    values = {
        "--jobs": args.jobs if args.jobs != 1 else None,
        "--executor": args.executor if args.executor != "local" else None,
        "--scheduler": args.scheduler,
        "--case-timeout": args.case_timeout,
        "--connect-timeout": getattr(args, "connect_timeout", None),
        "--worker-timeout": getattr(args, "worker_timeout", None),
    }
    for flag, value in values.items():
        if value is not None:
            words += [flag, f"{value:g}" if isinstance(value, float) else str(value)]
    return shlex.join(words)


def cmd_report(args: argparse.Namespace) -> int:
    from pig_exudyn.workflows.report import report_options, write_reports  # no Exudyn: a report runs anywhere

    try:
        options = report_options(parse_cli_overrides(args.options, option="--option"))
    except ConfigError as exc:  # the option's name is the key; the command line is where it was given
        raise ConfigError(str(exc), source=None if exc.source else "--option") from None
    written = write_reports(args.result_dir, options)
    print(f"report: {written['html']} ({len(written['figures'])} figures)")
    return 0


def cmd_fidelity(args: argparse.Namespace) -> int:
    from pig_exudyn.config.fidelity_spec import load_fidelity_spec
    from pig_exudyn.workflows.fidelity import build_fidelity

    spec = load_fidelity_spec(args.spec)
    out = args.out or Path("results") / spec.name
    written = build_fidelity(spec, out, force=args.force, progress=log.info)
    print(f"fidelity: {written['html']}")
    return 0


COMMANDS = {
    "validate": cmd_validate,
    "run": cmd_run,
    "report": cmd_report,
    "fidelity": cmd_fidelity,
    **VIEWER_COMMANDS,
    **MODES_COMMANDS,
}


def error_line(exc: PigError) -> str:
    """The one stderr line of a project error: bad input as ``error:``, an interruption as itself."""
    if exc.exit_code == EXIT_BAD_INPUT:
        return f"pig-exudyn: error: {' '.join(str(exc).splitlines())}"  # always one line
    if exc.exit_code == EXIT_INTERRUPTED:
        return f"pig-exudyn: {exc}"
    return f"pig-exudyn: simulation error: {exc}"


def _raise_terminated(signum, frame) -> None:
    # a second SIGTERM must not cut the cleanup of the first short (a scheduler follows with SIGKILL)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    raise Terminated()


@contextlib.contextmanager
def sigterm_as_interrupt():
    """While the block runs, SIGTERM raises :class:`~pig_exudyn.errors.Terminated` (a KeyboardInterrupt).

    ``timeout`` and batch schedulers stop a job with SIGTERM, whose default ends Python at once: no
    lock released, staging left behind. Raised as an interruption, it gets Ctrl-C's cleanup. Only the
    main thread may set a handler; elsewhere (a caller's thread) the block runs unchanged.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code instead of exiting (testable in-process)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse exits 2 on bad usage, 0 on --help
        return int(exc.code or 0)
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    with sigterm_as_interrupt():
        return _dispatch(args, argv)


def _dispatch(args: argparse.Namespace, argv: list[str] | None) -> int:
    """Run the command; every error becomes its one line and exit code (the traceback with --debug)."""
    try:
        return COMMANDS[args.command](args)
    except PigError as exc:  # the error's class says the exit code (pig_exudyn.errors)
        if args.debug:
            raise
        again = f": {shlex.join(['pig-exudyn', *(sys.argv[1:] if argv is None else argv)])}"
        print(error_line(exc) + (again if isinstance(exc, StorageError) else ""), file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt as exc:
        if args.debug:
            raise
        if isinstance(exc, Terminated):
            print(f"pig-exudyn: {exc.reason}", file=sys.stderr)
            return exc.exit_code
        print("pig-exudyn: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:  # a path that cannot be read or written: the user's to fix
        if args.debug:
            raise
        where = f": {exc.filename}" if exc.filename else ""
        print(f"pig-exudyn: error: {clip(exc.strerror or str(exc), 200)}{clip(str(where), 300)}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: still one line, the traceback with --debug
        if args.debug:
            raise
        text = clip(" ".join(f"{type(exc).__name__}: {exc}".split()), 300)
        print(f"pig-exudyn: internal error: {text} (rerun with --debug for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
