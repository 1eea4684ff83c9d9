"""The paper values a calibration's ``paper:`` targets fit: what a target reads of one, and its checks.

A paper target names a value of ``pig_exudyn/reference/paper_values.yaml`` by id
(:func:`paper_value`), one of its numbers (:func:`paper_part`: the value or the frequency; a band
is no target), and is run in the paper value's case (:func:`check_paper_case`: the velocity and the
centre-of-mass position). The values themselves are loaded by the analysis layer and passed in
(:class:`QuotedValue`); the rest of the calibration file is read by
:mod:`pig_exudyn.config.calibration_parsing`.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from typing import Any, Protocol

from pig_exudyn.config.records import PigConfig
from pig_exudyn.errors import ConfigError

#: the two numbers of a spectral paper value
PARTS = ("value", "frequency")


class QuotedValue(Protocol):
    """What a paper target reads of a paper value (:class:`pig_exudyn.analysis.paper_values.PaperValue`).

    The values are passed in by the caller: this layer sits below the analysis that loads them.
    """

    id: str
    velocity: float  #: [m/s]
    com: str  #: "front", "middle" or "rear"
    measure: str
    unit: str
    where: str  #: section and figure
    value: float | None
    frequency_hz: float | None  #: [Hz]
    note: str


def paper_value(paper_id: Any, values: Mapping[str, QuotedValue], key: str, source: str) -> QuotedValue:
    """The paper value of ``paper_id``; an unknown id is refused with the nearest ids."""
    pv = values.get(paper_id) if isinstance(paper_id, str) else None
    if pv is not None:
        return pv
    near = difflib.get_close_matches(str(paper_id), list(values), n=3)
    hint = f"; did you mean {', '.join(near)}?" if near else ""
    raise ConfigError(
        f"{paper_id!r} is not an id of the paper values (pig_exudyn/reference/paper_values.yaml){hint}",
        source=source,
        key=key,
    )


def paper_part(part: Any, pv: QuotedValue, key: str, source: str) -> str:
    """Which number of ``pv`` a target fits: its value or its frequency (bands have neither)."""
    if pv.measure.endswith("_band"):
        raise ConfigError(
            f"paper value {pv.id} is a band ({pv.measure}: a low and a high edge), not a target",
            source=source,
            key=key.rsplit(".", 1)[0] + ".paper",
        )
    if part is None:
        return "value" if pv.value is not None else "frequency"
    if part not in PARTS:
        raise ConfigError(f"{part!r} is not a part; choose one of {', '.join(PARTS)}", source=source, key=key)
    if getattr(pv, "value" if part == "value" else "frequency_hz") is None:
        raise ConfigError(f"paper value {pv.id} ({pv.measure}) has no {part}", source=source, key=key)
    return part


def com_position(offset_m: float, atol: float = 1e-9) -> str:
    """'front', 'middle' or 'rear' for a centre-of-mass offset [m]: the rule of the analysis's com_position,
    repeated here because this layer sits below the analysis."""
    return "front" if offset_m > atol else "rear" if offset_m < -atol else "middle"


def check_paper_case(pv: QuotedValue, config: PigConfig, key: str, source: str) -> None:
    """Refuse a case that is not the paper value's (velocity within 1e-3, centre-of-mass position)."""
    velocity = config.drive.velocity
    if not math.isclose(velocity, pv.velocity, rel_tol=1e-3):
        raise ConfigError(
            f"{velocity:g} m/s is not the case of paper value {pv.id} ({pv.velocity:g} m/s)",
            source=source,
            key=f"{key}.drive.velocity",
        )
    position = com_position(config.body.com_offset)
    if position != pv.com:
        rule = {"front": "> 0", "middle": "0", "rear": "< 0"}[pv.com]
        raise ConfigError(
            f"{1000 * config.body.com_offset:g} mm puts the centre of mass in the {position}; paper "
            f"value {pv.id} is for the {pv.com} (body.com_offset {rule})",
            source=source,
            key=f"{key}.body.com_offset",
        )
