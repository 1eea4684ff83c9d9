"""Command line of the replay tools: ``pig-exudyn view CASE``, ``pig-exudyn animate CASE`` and
``pig-exudyn animate-modes STUDY.yaml``.

:func:`add_viewer_commands` registers the subcommands on the main parser's subparsers;
:data:`VIEWER_COMMANDS` maps their names to thin handlers ``cmd_x(args) -> int`` that parse the
options and call :func:`pig_exudyn.workflows.viz.view_case` / :func:`pig_exudyn.workflows.viz.animate_case` /
:func:`pig_exudyn.workflows.mode_animation.animate_modes` (or, with ``--interactive``,
:func:`pig_exudyn.workflows.viz.view_modes`): the command line calls ``workflows`` only.
Bad input raises :class:`pig_exudyn.errors.ConfigError` (the main CLI prints it as one line and
exits 2), including "no display" for ``view``.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
from pathlib import Path

from pig_exudyn.cli.options import add_set_option, add_sweep_option
from pig_exudyn.errors import ConfigError

#: the events ``animate --at`` centres a still or a clip on (those of :data:`pig_exudyn.viz.frames.EVENTS`)
AT_EVENTS = ("front-touch", "rear-touch", "front-peak", "rear-peak")


def add_viewer_commands(subparsers) -> None:
    """Add the ``view`` and ``animate`` subcommands to ``subparsers`` (from ``add_subparsers``)."""
    view = subparsers.add_parser(
        "view",
        help="replay a solved case in Exudyn's SolutionViewer (needs a display)",
        description="Rebuild the system of RESULT_DIR/CASE from its config.json, load its "
        "solution.sol (run with --solution) and open Exudyn's SolutionViewer.",
    )
    view.add_argument("case", type=Path, metavar="RESULT_DIR/CASE")
    view.add_argument("--contact-forces", action="store_true", help="draw the tips' elastic contact forces")
    view.add_argument("--every", type=int, default=1, metavar="N", help="show every N-th stored row (default 1)")
    view.add_argument("--no-track", action="store_true", help="fixed camera instead of following the PIG")

    animate = subparsers.add_parser(
        "animate",
        help="render the weld passage of a solved case headless to GIF or MP4",
        description="Render frames of RESULT_DIR/CASE (needs solution.sol) and encode them. Default time window: "
        "the disc's predicted weld passage, widened a little; default slow motion: one frame per "
        "stored row.",
    )
    animate.add_argument("case", type=Path, metavar="RESULT_DIR/CASE")
    animate.add_argument(
        "--out",
        type=Path,
        default=None,
        help="output file (default CASE/animation.FORMAT; with --frame CASE/still_<T>ms.png)",
    )
    add_still_options(animate)
    animate.add_argument(
        "--format",
        dest="fmt",
        choices=("gif", "mp4"),
        default=None,
        help="gif (Pillow) or mp4 (ffmpeg); default from --out's suffix, else gif",
    )
    animate.add_argument("--from", dest="t_start", default=None, metavar="T0", help="first time, e.g. 0.2 or '200 ms'")
    animate.add_argument("--to", dest="t_end", default=None, metavar="T1", help="last time, e.g. 0.25 or '250 ms'")
    animate.add_argument(
        "--slowmo",
        type=float,
        default=None,
        metavar="K",
        help="video seconds per simulated second (default: one frame per stored row)",
    )
    animate.add_argument("--fps", type=float, default=25.0, help="frames per second of the video (default 25)")
    animate.add_argument(
        "--view",
        choices=("both", "side", "zoom"),
        default="both",
        help="both: side view, zoomed disc and acceleration trace (matplotlib); "
        "side: the PIG; zoom: one disc at the bead (default both)",
    )
    animate.add_argument(
        "--disc",
        choices=("front", "rear"),
        default=None,
        help="disc of the default time window and the zoomed view (default: the --at event's, else front)",
    )
    animate.add_argument(
        "--renderer",
        choices=("auto", "matplotlib", "exudyn"),
        default="auto",
        help="exudyn: Exudyn's OpenGL renderer (under xvfb-run without a display), side or zoom "
        "view only; auto: exudyn where possible, else matplotlib (default auto)",
    )
    animate.add_argument(
        "--exaggerate",
        type=float,
        default=10.0,
        metavar="E",
        help="matplotlib side view: radial deviations and bead drawn E times larger (default 10)",
    )
    animate.add_argument("--size", default="960x720", metavar="WxH", help="frame size in pixels (default 960x720)")
    add_animate_modes_command(subparsers)


def add_still_options(animate) -> None:
    """Add ``--frame`` (one still) and ``--at`` (the event a still or clip is centred on) to the ``animate`` parser."""
    animate.add_argument(
        "--frame",
        dest="frame",
        nargs="?",
        const="",
        default=None,
        metavar="T",
        help="write one PNG of the frame at time T (e.g. 0.287 or '287 ms') or at an event (as --at) instead "
        "of a video; with --at and no T: at that event",
    )
    animate.add_argument(
        "--at",
        choices=AT_EVENTS,
        default=None,
        help="centre the clip (or, with --frame, the still) on a disc's first touch of the bead (front-touch, "
        "rear-touch) or its peak bead force (front-peak, rear-peak), as the run found them; also the "
        "zoomed disc unless --disc is given",
    )


def add_animate_modes_command(subparsers) -> None:
    """Add ``animate-modes`` (mode-shape animations of a study's cases) to ``subparsers``."""
    modes = subparsers.add_parser(
        "animate-modes",
        help="render the full model's mode shapes headless, one GIF/MP4 per mode",
        description="Linearise every case (or --case) at its preloaded equilibrium like 'pig-exudyn modes', then "
        "render one cycle q0 + A sin(2 pi k/K) phi of each chosen mode (side view and a section of the "
        "mode's disc) into OUT/<case>_modeNN.gif|mp4, and list the files in OUT/modes_animation.md.",
    )
    modes.add_argument("study", type=Path, metavar="STUDY.yaml")
    modes.add_argument("--case", default=None, metavar="NAME", help="one case of the study (default: every case)")
    modes.add_argument(
        "--modes",
        default=None,
        metavar="LIST",
        help="1-based mode numbers, e.g. 1,2,5-7 (see 'pig-exudyn modes' for the numbering)",
    )
    modes.add_argument(
        "--first",
        type=int,
        default=None,
        metavar="N",
        help="the first N modes (default: the first 8; not with --modes)",
    )
    modes.add_argument("--out", type=Path, default=None, help="output folder (default results/<study>_modes)")
    modes.add_argument(
        "--format", dest="fmt", choices=("gif", "mp4"), default="gif", help="gif (Pillow) or mp4 (ffmpeg) (default gif)"
    )
    modes.add_argument(
        "--amplitude",
        default="1 mm",
        metavar="A",
        help="largest true displacement of a drawn point, with a unit (default '1 mm')",
    )
    modes.add_argument("--frames-per-cycle", type=int, default=24, metavar="K", help="frames of one cycle (default 24)")
    modes.add_argument(
        "--exaggerate",
        type=float,
        default=None,
        metavar="E",
        help="every displacement drawn E times larger (default: A drawn as 10 mm, x10 for 1 mm)",
    )
    modes.add_argument("--fps", type=float, default=12.0, help="frames per second of the video (default 12)")
    modes.add_argument(
        "--interactive",
        action="store_true",
        help="open Exudyn's AnimateModes dialog on one case instead of writing files (needs a display)",
    )
    modes.add_argument("--size", default="1000x440", metavar="WxH", help="frame size in pixels (default 1000x440)")
    add_set_option(modes)
    add_sweep_option(modes)


def parse_time(text: str | None, key: str) -> float | None:
    """A time option: a bare number in seconds or a quantity with a unit ('250 ms') -> [s]."""
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        from pig_exudyn.config.units import to_si

        return to_si(text, "s", key=key)


def parse_size(text: str) -> tuple[int, int]:
    """'960x720' -> (960, 720)."""
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if match is None:
        raise ConfigError(f"{text!r} is not a size; use WIDTHxHEIGHT, e.g. 960x720", key="--size")
    return int(match.group(1)), int(match.group(2))


def cmd_view(args: argparse.Namespace) -> int:
    from pig_exudyn.workflows.viz import view_case

    view_case(args.case, show_contact_forces=args.contact_forces, row_increment=args.every, track=not args.no_track)
    return 0


def still_event(args: argparse.Namespace) -> str | None:
    """The event a still (``--frame``) is taken at: ``--frame EVENT``, or ``--at EVENT`` with a bare ``--frame``.

    Raises
    ------
    ConfigError
        A bare ``--frame`` without ``--at``, or ``--frame T`` beside ``--at``.
    """
    if args.frame in AT_EVENTS:
        if args.at is not None and args.at != args.frame:
            raise ConfigError(f"{args.at} differs from --frame {args.frame}; give the event once", key="--at")
        return args.frame
    if args.frame == "":
        if args.at is None:
            raise ConfigError(f"give a time T (e.g. '287 ms') or an event ({', '.join(AT_EVENTS)})", key="--frame")
        return args.at
    if args.at is not None:
        raise ConfigError("a still at --frame T is not centred on an event; give --frame T or --at EVENT", key="--at")
    return None


def event_disc(args: argparse.Namespace, event: str | None) -> str:
    """``--disc``, else the disc of the event (``front-peak`` -> front), else the front disc."""
    return args.disc or (event.split("-")[0] if event else "front")


def cmd_animate(args: argparse.Namespace) -> int:
    from pig_exudyn.workflows.viz import AnimationOptions, animate_case, case_event_time, render_still

    width, height = parse_size(args.size)
    if args.frame is not None:
        check_still_options(args)
        event = still_event(args)
        t = case_event_time(args.case, event) if event else parse_time(args.frame, "--frame")
        renderer = "matplotlib" if args.renderer == "auto" else args.renderer  # render_still refuses exudyn
        disc = event_disc(args, event)
        options = AnimationOptions(
            view=args.view, renderer=renderer, disc=disc, exaggeration=args.exaggerate, width=width, height=height
        )
        path = render_still(args.case, t, args.out, dataclasses.replace(options, at=event))
        print(f"still: {path} (t = {t:.4f} s{f', {event}' if event else ''}, matplotlib)")
        return 0
    fmt = args.fmt
    if fmt is None:  # from --out's suffix; animate_case refuses any suffix but .gif and .mp4
        suffix = args.out.suffix.lower().lstrip(".") if args.out is not None else ""
        fmt = suffix if suffix in ("gif", "mp4") else "gif"
    options = AnimationOptions(
        t_start=parse_time(args.t_start, "--from"),
        t_end=parse_time(args.t_end, "--to"),
        slowmo=args.slowmo,
        fps=args.fps,
        fmt=fmt,
        view=args.view,
        renderer=args.renderer,
        disc=event_disc(args, args.at),
        exaggeration=args.exaggerate,
        width=width,
        height=height,
        at=args.at,
    )
    result = animate_case(args.case, args.out, options)
    centred = f", centred on {args.at} at {case_event_time(args.case, args.at):.4f} s" if args.at else ""
    print(
        f"animation: {result.path} ({result.frames} frames, {result.renderer}, t = {result.t_start:.4f}-"
        f"{result.t_end:.4f} s{centred}, slow motion x{result.slowmo:.0f} at {result.fps:g} fps)"
    )
    return 0


def check_still_options(args: argparse.Namespace) -> None:
    """``--frame T`` writes one PNG: the options of a video are refused rather than ignored."""
    for option, value in (
        ("--format", args.fmt),
        ("--from", args.t_start),
        ("--to", args.t_end),
        ("--slowmo", args.slowmo),
    ):
        if value is not None:
            raise ConfigError("applies to a video; --frame T writes one still (a .png)", key=option)


def cmd_animate_modes(args: argparse.Namespace) -> int:
    from pig_exudyn.config.study import load_study, parse_cli_overrides
    from pig_exudyn.config.study_cases import parse_cli_sweep
    from pig_exudyn.config.units import to_si
    from pig_exudyn.workflows.mode_animation import INDEX_MD, animate_modes, parse_mode_list
    from pig_exudyn.workflows.viz import ModeAnimationOptions, format_frequency

    width, height = parse_size(args.size)
    orders = parse_mode_list(args.modes) if args.modes is not None else None
    if orders is not None and args.first is not None:
        raise ConfigError("give either --modes or --first, not both", key="--modes")
    options = ModeAnimationOptions(
        amplitude=to_si(args.amplitude, "m", key="--amplitude"),
        frames_per_cycle=args.frames_per_cycle,
        fmt=args.fmt,
        fps=args.fps,
        exaggeration=args.exaggerate,
        width=width,
        height=height,
    )
    options.check()  # before the study's cases are resolved and linearised
    study = load_study(args.study, parse_cli_overrides(args.overrides), parse_cli_sweep(args.sweeps))
    if args.interactive:
        from pig_exudyn.workflows.mode_animation import select_cases
        from pig_exudyn.workflows.viz import view_modes

        case = select_cases(study, args.case)[0]
        view_modes(case.config, case.name, amplitude=options.amplitude)
        return 0
    out = args.out or Path("results") / f"{study.name}_modes"

    def report(entry) -> None:
        hz = format_frequency(entry.frequency_hz)
        print(f"{entry.case} mode {entry.mode}: {hz} Hz, {entry.label} -> {out / entry.file}")

    written = animate_modes(
        study, out, case=args.case, orders=orders, first=args.first, options=options, progress=report
    )
    print(f"{study.name}: {len(written)} mode animation(s), index {out / INDEX_MD}")
    return 0


VIEWER_COMMANDS = {"view": cmd_view, "animate": cmd_animate, "animate-modes": cmd_animate_modes}
