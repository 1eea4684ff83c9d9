"""A whole pipeline in a study: the ``line.*`` keys, validated, and the line's welds laid out from a seed.

A study's ``line`` mapping (or dotted ``line.*`` keys in its ``set``) describes the line the PIG runs:

.. code-block:: yaml

    line:
      length: 1 km                 # [m] at most MAX_LINE_LENGTH
      joint_length: 12.2 m         # [m] one pipe joint between two girth welds
      joint_jitter: 0.3 m          # [m] each joint is joint_length + U(-jitter, +jitter), seeded
      seed: 7                      # the weld population (positions and heights) is this seed's
      bead_height: {mean: 1.2 mm, spread: 0.3 mm, bound: 1.6 mm}   # or one value: 2 mm
      inclination: [[0 m, 0 deg], [400 m, 2 deg]]                  # piecewise constant from each position
      method: two_scale            # continuous | two_scale | both (the two compared)
      cell_length: 2 m             # [m] the reduced line's flow grid (its waves, not a passage's pulses)
      table_speeds: [0.5 m/s, 1 m/s, 2 m/s, 3 m/s, 4 m/s]   # the passage table's entry speeds
      passages: all                # full passages at every feature, or a seeded sample of this many
      speed_window: [0.5 m/s, 4 m/s]                        # the tool's inspection speed window
      sample_rate: 1 kHz           # the tool's axial sampling rate
      max_spacing: 3 mm            # the specification's largest axial sample spacing v / f_s
      features:
        - {kind: dent, position: 412 m, depth: 6 mm, length: 150 mm, clock: 90 deg}
        - {kind: bore_step, position: 700 m, step: -2 mm}

:func:`parse_line` converts every value to SI (:func:`pig_exudyn.config.units.to_si`) and refuses, in
one line naming the key, a feature beyond the line's end, overlapping features, a jitter not
smaller than the joint, a line longer than :data:`MAX_LINE_LENGTH`, an unknown key or kind.
:func:`weld_positions` and :func:`bead_heights` draw the girth-weld population from the seed
(numpy's ``default_rng``): the same seed gives the same line on every machine.

No Exudyn.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pig_exudyn.config.units import to_si
from pig_exudyn.errors import ConfigError

MAX_LINE_LENGTH = 1.0e6  #: [m] the longest line a study may give: 1000 km, the flow column's own bound
#: [m] a 40 ft pipe joint, about 82 girth welds per km (assumption: the common double-random length)
DEFAULT_JOINT_LENGTH = 12.2
#: [m] API 1104 (20th ed., 7.8.2): the crown "should not be raised above the parent metal by more than 1/16 in.
#: (1.6 mm)" - a recommended practice for the outside cap; the bead a PIG meets is the root inside, which the
#: standard does not bound, so this bound of the drawn heights is an assumption (a study may give its own)
API_1104_CAP = 1.6e-3
LINE_METHODS = ("continuous", "two_scale", "both")  #: both: two scales and, as their reference, continuous
LINE_KEYS = (
    "length",
    "joint_length",
    "joint_jitter",
    "seed",
    "bead_height",
    "inclination",
    "method",
    "features",
    "cell_length",
    "table_speeds",
    "passages",
    "speed_window",
    "sample_rate",
    "max_spacing",
)
DEFAULT_TABLE_SPEEDS = (0.5, 1.0, 2.0, 3.0, 4.0)  #: [m/s] assumption: spans an MFL tool's window (0.5-4 m/s)
DEFAULT_LINE_CELL = 2.0  #: [m] the reduced line's flow cells (its convergence: results/line_method)
DEFAULT_SPEED_WINDOW = (0.5, 4.0)  #: [m/s] assumption: a typical MFL tool's window (see analysis.quality)
DEFAULT_SAMPLE_RATE = 1000.0  #: [Hz] assumption: an MFL tool sampling at 1 kHz (2 mm at 2 m/s)
DEFAULT_MAX_SPACING = 3e-3  #: [m] assumption: a high-resolution MFL specification's 3 mm axial spacing
#: feature kind -> its keys (beside ``kind`` and ``position``) and their SI units
FEATURE_KEYS: dict[str, dict[str, str]] = {
    "girth_weld": {"height": "m"},
    "dent": {"depth": "m", "length": "m", "clock": "rad"},
    "bore_step": {"step": "m"},
}


@dataclass(frozen=True)
class BeadHeights:
    """The girth welds' bead heights: a normal distribution truncated to [0, bound] (spread 0: one value)."""

    mean: float  #: [m]
    spread: float = 0.0  #: [m] standard deviation before truncation
    bound: float = API_1104_CAP  #: [m] no bead is taller


@dataclass(frozen=True)
class LineFeature:
    """One feature at a position: a girth weld of its own, a dent or a bore step (SI)."""

    kind: str  #: one of :data:`FEATURE_KEYS`
    position: float  #: [m] its centre from the line's start
    values: Mapping[str, float] = field(default_factory=dict)  #: its keys of :data:`FEATURE_KEYS` [SI]

    @property
    def extent(self) -> tuple[float, float]:
        """[m] the stretch of line it occupies: its length about its position (a step or weld: a point)."""
        half = 0.5 * float(self.values.get("length", 0.0))
        return (self.position - half, self.position + half)


@dataclass(frozen=True)
class LineSpec:
    """A validated line (SI): its length, joints, weld population, inclination, features and method."""

    length: float  #: [m]
    joint_length: float = DEFAULT_JOINT_LENGTH  #: [m]
    joint_jitter: float = 0.0  #: [m] half-width of the uniform jitter of each joint
    seed: int = 0
    bead_height: BeadHeights = BeadHeights(2e-3, 0.0, math.inf)  #: the paper's 2 mm bead by default
    inclination: tuple[tuple[float, float], ...] = ((0.0, 0.0),)  #: ([m] from, [rad] angle up the line)
    method: str = "two_scale"
    features: tuple[LineFeature, ...] = ()
    cell_length: float = DEFAULT_LINE_CELL  #: [m]
    table_speeds: tuple[float, ...] = DEFAULT_TABLE_SPEEDS  #: [m/s] increasing
    passages: int | None = None  #: full passages: None at every feature, else a seeded sample of this many
    speed_window: tuple[float, float] = DEFAULT_SPEED_WINDOW  #: [m/s]
    sample_rate: float = DEFAULT_SAMPLE_RATE  #: [Hz]
    max_spacing: float = DEFAULT_MAX_SPACING  #: [m]


def weld_positions(spec: LineSpec) -> np.ndarray:
    """The girth welds' positions [m]: joint after joint from the line's start, each jittered, up to its end.

    Parameters
    ----------
    spec : LineSpec
        The line.

    Returns
    -------
    numpy.ndarray
        Increasing positions in (0, length) [m]; the draw depends on ``spec.seed`` alone.
    """
    rng = np.random.default_rng([spec.seed, 0])  # stream 0: the joints
    count = int(math.ceil(spec.length / max(spec.joint_length - spec.joint_jitter, 1e-9))) + 1
    joints = spec.joint_length + rng.uniform(-spec.joint_jitter, spec.joint_jitter, count)
    positions = np.cumsum(joints)
    return positions[positions < spec.length]


def bead_heights(spec: LineSpec, count: int) -> np.ndarray:
    """The bead heights [m] of ``count`` girth welds, drawn from ``spec.bead_height`` with ``spec.seed``.

    A normal distribution truncated to [0, bound] by redrawing what falls outside (the truncated
    normal's own definition); a zero spread gives the mean at every weld.

    Parameters
    ----------
    spec : LineSpec
        The line.
    count : int
        How many welds.

    Returns
    -------
    numpy.ndarray
        Heights [m], shape (count,).
    """
    beads = spec.bead_height
    if beads.spread == 0.0:
        return np.full(count, beads.mean)
    rng = np.random.default_rng([spec.seed, 1])  # stream 1: the heights, independent of the joints
    heights = rng.normal(beads.mean, beads.spread, count)
    for _ in range(1000):
        outside = (heights < 0.0) | (heights > beads.bound)
        if not outside.any():
            break
        heights[outside] = rng.normal(beads.mean, beads.spread, int(outside.sum()))
    return np.clip(heights, 0.0, beads.bound)


def inclination_at(spec: LineSpec, position: np.ndarray | float) -> np.ndarray:
    """The line's inclination at a position: each entry holds from its position to the next.

    Parameters
    ----------
    spec : LineSpec
        The line.
    position : float or numpy.ndarray
        [m] from the line's start.

    Returns
    -------
    numpy.ndarray
        [rad] up the line, positive uphill.
    """
    starts = np.array([p for p, _ in spec.inclination])
    angles = np.array([a for _, a in spec.inclination])
    index = np.searchsorted(starts, np.asarray(position, dtype=float), side="right") - 1
    return angles[np.clip(index, 0, None)]


def inclination_lookup(spec: LineSpec) -> Callable[[float], float]:
    """:func:`inclination_at` for one position at a time, without numpy per call.

    The reduced line asks for the inclination twice a step, over 10^5 steps and more a kilometre;
    this lookup bisects plain lists (the same entries, the same answer).

    Parameters
    ----------
    spec : LineSpec
        The line.

    Returns
    -------
    callable
        ``at(position)`` [m] -> [rad] up the line.
    """
    starts = [float(p) for p, _ in spec.inclination]
    angles = [float(a) for _, a in spec.inclination]

    def at(position: float) -> float:
        return angles[max(bisect.bisect_right(starts, position) - 1, 0)]

    return at


# ---------------------------------------------------------------- parsing


def parse_line(data: Mapping[str, Any], source: str | None = None) -> LineSpec:
    """Validate a study's ``line`` mapping and convert it to SI.

    Parameters
    ----------
    data : mapping
        The ``line`` mapping (keys of :data:`LINE_KEYS`, values with units).
    source : str, optional
        The file, for the error message.

    Returns
    -------
    LineSpec
        The line.

    Raises
    ------
    ConfigError
        One line naming the key: an unknown key, a value without its unit or out of range, a jitter not
        smaller than the joint, a line longer than :data:`MAX_LINE_LENGTH`, a feature beyond the line's
        end or overlapping another.
    """
    if not isinstance(data, Mapping):
        raise ConfigError("must be a mapping of line keys", source=source, key="line")
    unknown = sorted(set(data) - set(LINE_KEYS))
    if unknown:
        raise ConfigError(f"unknown key; known: {', '.join(LINE_KEYS)}", source=source, key=f"line.{unknown[0]}")
    if "length" not in data:
        raise ConfigError("is required (the line's length, e.g. 1 km)", source=source, key="line.length")
    length = _positive(data["length"], "line.length", source)
    if length > MAX_LINE_LENGTH:
        raise ConfigError(
            f"{length / 1e3:g} km is longer than the {MAX_LINE_LENGTH / 1e3:g} km a study may give",
            source=source,
            key="line.length",
        )
    joint = _positive(data.get("joint_length", f"{DEFAULT_JOINT_LENGTH} m"), "line.joint_length", source)
    jitter = to_si(data.get("joint_jitter", "0 m"), "m", key="line.joint_jitter", source=source)
    if not 0.0 <= jitter < joint:
        raise ConfigError(
            f"must lie in [0, joint_length = {joint:g} m): a joint is joint_length +- the jitter",
            source=source,
            key="line.joint_jitter",
        )
    method = str(data.get("method", "two_scale"))
    if method not in LINE_METHODS:
        raise ConfigError(f"{method!r} is not one of {', '.join(LINE_METHODS)}", source=source, key="line.method")
    features = _features(data.get("features") or (), length, source)
    return _with_run_keys(
        data,
        source,
        LineSpec(
            length,
            joint,
            jitter,
            _seed(data.get("seed", 0), source),
            _bead_heights(data.get("bead_height", "2 mm"), source),
            _inclination(data.get("inclination") or (("0 m", "0 deg"),), length, source),
            method,
            features,
        ),
    )


def _with_run_keys(data: Mapping[str, Any], source: str | None, spec: LineSpec) -> LineSpec:
    """The keys of how the line is run: its flow grid, the passage table, the sample, the speed window."""
    from dataclasses import replace

    cell = _positive(data.get("cell_length", f"{DEFAULT_LINE_CELL} m"), "line.cell_length", source)
    speeds = _speeds(data.get("table_speeds", [f"{v} m/s" for v in DEFAULT_TABLE_SPEEDS]), "line.table_speeds", source)
    if len(speeds) < 2 or list(speeds) != sorted(set(speeds)) or speeds[0] <= 0.0:
        raise ConfigError("needs at least two positive, increasing speeds", source=source, key="line.table_speeds")
    window = _speeds(data.get("speed_window", [f"{v} m/s" for v in DEFAULT_SPEED_WINDOW]), "line.speed_window", source)
    if len(window) != 2 or not 0.0 <= window[0] < window[1]:
        raise ConfigError("must be [low, high] with 0 <= low < high", source=source, key="line.speed_window")
    passages = data.get("passages", "all")
    if passages == "all":
        passages = None
    elif isinstance(passages, bool) or not isinstance(passages, int) or passages < 1:
        raise ConfigError("must be all or a positive number of passages", source=source, key="line.passages")
    rate = to_si(data.get("sample_rate", f"{DEFAULT_SAMPLE_RATE} Hz"), "Hz", key="line.sample_rate", source=source)
    spacing = _positive(data.get("max_spacing", f"{DEFAULT_MAX_SPACING} m"), "line.max_spacing", source)
    if not rate > 0.0:
        raise ConfigError("must be positive", source=source, key="line.sample_rate")
    return replace(spec, cell_length=cell, table_speeds=speeds, passages=passages, speed_window=tuple(window),
                   sample_rate=rate, max_spacing=spacing)  # fmt: skip


def _speeds(value: Any, key: str, source: str | None) -> tuple[float, ...]:
    if not isinstance(value, Sequence) or isinstance(value, str):
        raise ConfigError("must be a list of speeds", source=source, key=key)
    return tuple(to_si(v, "m/s", key=f"{key}[{i}]", source=source) for i, v in enumerate(value))


def _positive(value: Any, key: str, source: str | None) -> float:
    si = to_si(value, "m", key=key, source=source)
    if not si > 0.0:
        raise ConfigError("must be positive", source=source, key=key)
    return si


def _seed(value: Any, source: str | None) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ConfigError("must be a non-negative integer", source=source, key="line.seed")
    return value


def _bead_heights(value: Any, source: str | None) -> BeadHeights:
    """One height (every weld the same) or ``{mean, spread, bound}`` (bound defaults to API 1104's cap)."""
    key = "line.bead_height"
    if not isinstance(value, Mapping):
        height = to_si(value, "m", key=key, source=source)
        if height < 0.0:
            raise ConfigError("must not be negative", source=source, key=key)
        return BeadHeights(height, 0.0, max(height, 0.0))
    unknown = sorted(set(value) - {"mean", "spread", "bound"})
    if unknown:
        raise ConfigError("unknown key; known: mean, spread, bound", source=source, key=f"{key}.{unknown[0]}")
    mean = to_si(value.get("mean", "0 m"), "m", key=f"{key}.mean", source=source)
    spread = to_si(value.get("spread", "0 m"), "m", key=f"{key}.spread", source=source)
    bound = to_si(value.get("bound", f"{API_1104_CAP} m"), "m", key=f"{key}.bound", source=source)
    if not 0.0 <= mean <= bound or spread < 0.0:
        raise ConfigError(
            f"needs 0 <= mean <= bound and spread >= 0 (mean {mean:g} m, spread {spread:g} m, bound {bound:g} m)",
            source=source,
            key=key,
        )
    return BeadHeights(mean, spread, bound)


def _inclination(value: Any, length: float, source: str | None) -> tuple[tuple[float, float], ...]:
    key = "line.inclination"
    if not isinstance(value, Sequence) or isinstance(value, str) or not value:
        raise ConfigError("must be a list of [position, angle] pairs", source=source, key=key)
    pairs = []
    for i, pair in enumerate(value):
        if not isinstance(pair, Sequence) or isinstance(pair, str) or len(pair) != 2:
            raise ConfigError("must be a [position, angle] pair", source=source, key=f"{key}[{i}]")
        position = to_si(pair[0], "m", key=f"{key}[{i}]", source=source)
        angle = to_si(pair[1], "rad", key=f"{key}[{i}]", source=source)
        if not 0.0 <= position < length or abs(angle) > 0.5 * math.pi:
            raise ConfigError(
                "needs a position on the line and an angle within +-90 deg", source=source, key=f"{key}[{i}]"
            )
        pairs.append((position, angle))
    if [p for p, _ in pairs] != sorted({p for p, _ in pairs}):
        raise ConfigError("positions must increase", source=source, key=key)
    if pairs[0][0] > 0.0:
        pairs.insert(0, (0.0, 0.0))
    return tuple(pairs)


def _feature(item: Any, i: int, length: float, source: str | None) -> LineFeature:
    key = f"line.features[{i}]"
    if not isinstance(item, Mapping) or item.get("kind") not in FEATURE_KEYS:
        raise ConfigError(f"needs a kind, one of {', '.join(FEATURE_KEYS)}", source=source, key=f"{key}.kind")
    kind = str(item["kind"])
    allowed = FEATURE_KEYS[kind]
    unknown = sorted(set(item) - {"kind", "position", *allowed})
    if unknown:
        known = ", ".join(["position", *allowed])
        raise ConfigError(f"unknown key of a {kind}; known: {known}", source=source, key=f"{key}.{unknown[0]}")
    missing = [k for k in ("position", *allowed) if k not in item]
    if missing:
        raise ConfigError(f"a {kind} needs {', '.join(missing)}", source=source, key=f"{key}.{missing[0]}")
    position = to_si(item["position"], "m", key=f"{key}.position", source=source)
    values = {k: to_si(item[k], unit, key=f"{key}.{k}", source=source) for k, unit in allowed.items()}
    feature = LineFeature(kind, position, values)
    start, end = feature.extent
    if start < 0.0 or end > length:
        raise ConfigError(
            f"lies at {start:g}-{end:g} m, beyond the line's 0-{length:g} m", source=source, key=f"{key}.position"
        )
    return feature


def _features(items: Any, length: float, source: str | None) -> tuple[LineFeature, ...]:
    if not isinstance(items, Sequence) or isinstance(items, str):
        raise ConfigError("must be a list of features", source=source, key="line.features")
    features = [_feature(item, i, length, source) for i, item in enumerate(items)]
    order = sorted(range(len(features)), key=lambda i: features[i].extent)
    for a, b in zip(order, order[1:]):
        if features[b].extent[0] <= features[a].extent[1]:
            raise ConfigError(
                f"overlaps line.features[{a}] ({features[a].kind} at {features[a].position:g} m)",
                source=source,
                key=f"line.features[{b}]",
            )
    return tuple(features[i] for i in order)
