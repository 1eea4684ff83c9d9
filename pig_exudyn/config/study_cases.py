"""How a study's cases are made: its ``sweep:`` or ``cases:`` list, and ``--sweep`` from the command line.

A sweep is the cartesian product of its keys' values; its cases are named after the values
(``velocity-1.5m_s_height-2mm``), so a name says what the case was run with. A ``cases:`` list
names its own cases; each may give its own ``parameters:`` (a parameter set, looked up as the
study's is) beside its ``set:``. A sweep may vary ``parameters`` too (``sweep: {parameters: [paper,
my_soft]}``: cases ``parameters-paper``, ``parameters-my_soft``).

``--sweep KEY=V1,V2,...`` (:func:`parse_cli_sweep`) varies a key from the command line, with the
values as a study file gives them (``--sweep drive.velocity="2 m/s,3 m/s"``):

* a study without variation becomes a sweep over the key;
* in a sweep it replaces the values of the same key (the key keeps its place in the product) or
  adds the key as one more factor of the product; the other swept keys stay as they are;
* in a ``cases:`` list every case is run at every value (``com_front_velocity-2m_s``); a key one of
  the cases sets is refused (that case's value would be lost);
* a ``design:`` is refused (its points are sampled: a condition list belongs in ``design.at``).

``--set`` gives every case one value. On a key the study varies (:func:`varied_keys`) it would
turn the cases into copies under names that say otherwise, so it is refused, naming the key and
the ways that work: ``--case NAME`` (one of the study's cases) or ``--sweep KEY=V1,V2``.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from pig_exudyn.config._yaml import parse_yaml
from pig_exudyn.config.design import check_case_count
from pig_exudyn.config.names import name_problem
from pig_exudyn.errors import ConfigError, echo

#: what the set:, solver:, sweep: and cases[i].set: blocks of a study hold
DOTTED_MAPPING = "a mapping of dotted keys to values"
CASE_KEYS = ("name", "parameters", "set")
PARAMETERS = "parameters"  #: the key that names a parameter set, in a case, a sweep and --sweep
SWEEP_OPTION = "--sweep"


@dataclass(frozen=True)
class CaseLayer:
    """One case before it is resolved: its name, its raw overrides and its own parameter set, if any."""

    name: str
    overrides: dict[str, Any]  #: dotted key -> raw value, from the study file
    given: dict[str, Any] = field(default_factory=dict)  #: dotted key -> raw value, from --sweep
    parameters: str | None = None  #: the case's own parameter set (None: the study's)
    parameters_key: str = PARAMETERS  #: where it was named ("cases[1].parameters", "sweep.parameters", ...)
    parameters_source: str | None = None  #: the file (or option) that named it


def mapping_value(
    value: Any, key: str, source: str | None = None, *, what: str = "a mapping", none_is_empty: bool = True
) -> dict[str, Any] | None:
    """Copy a mapping read from a file (a YAML block, a JSON object); the one check of its kind.

    Parameters
    ----------
    value : any
        The value read.
    key : str
        Its key in the file, named in the error.
    source : str, optional
        The file, named in the error.
    what : str
        What the value must be, in the error ("a mapping of dotted keys to values").
    none_is_empty : bool
        A missing value (None) is an empty dict; ``False``: it stays None.

    Returns
    -------
    dict of str to any or None
        A copy of ``value``; for None an empty dict, or None with ``none_is_empty=False``.

    Raises
    ------
    ConfigError
        ``value`` is neither None nor a mapping.
    """
    if value is None:
        return {} if none_is_empty else None
    if not isinstance(value, Mapping):
        raise ConfigError(f"{echo(value)} must be {what}", source=source, key=key)
    return dict(value)


def parse_cli_sweep(items: Sequence[str]) -> dict[str, list[Any]]:
    """Turn ``["drive.velocity=2 m/s,3 m/s"]`` into ``{"drive.velocity": ["2 m/s", "3 m/s"]}``.

    Parameters
    ----------
    items : sequence of str
        ``KEY=V1,V2,...`` items of ``--sweep``; each value is read as a YAML scalar (as ``--set``
        reads its value), a unit string stays text.

    Returns
    -------
    dict of str to list
        Dotted key (or ``parameters``) -> its raw values, in the order given.

    Raises
    ------
    ConfigError
        An item without ``=``, key or values, a key given twice, an empty or repeated value.

    Examples
    --------
    >>> parse_cli_sweep(["drive.velocity=2 m/s, 3 m/s", "disc.segments=6,8"])
    {'drive.velocity': ['2 m/s', '3 m/s'], 'disc.segments': [6, 8]}
    """
    sweep: dict[str, list[Any]] = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key or not text.strip():
            raise ConfigError(f"{echo(item)} must look like KEY=V1,V2,...", source=SWEEP_OPTION)
        if key in sweep:
            raise ConfigError("is given twice; list all its values in one --sweep", source=SWEEP_OPTION, key=key)
        words = [w.strip() for w in text.split(",")]
        if not all(words) or len(set(words)) != len(words):
            raise ConfigError(f"{echo(text)} must list distinct values, none empty", source=SWEEP_OPTION, key=key)
        sweep[key] = [_scalar(w, key) for w in words]
    return sweep


def _scalar(word: str, key: str) -> Any:
    try:
        value = parse_yaml(word, f"{SWEEP_OPTION} {key}")
    except ConfigError as exc:
        if "YAML syntax error" not in str(exc):
            raise
        return word
    return word if isinstance(value, (list, dict)) or value is None else value


def study_sweep(data: Mapping[str, Any], source: str) -> dict[str, list[Any]]:
    """The study file's ``sweep:`` block, each key's values checked to be a non-empty list."""
    sweep = mapping_value(data.get("sweep", {}), "sweep", source, what=DOTTED_MAPPING)
    for key, values in sweep.items():
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{echo(values)} must be a non-empty list of values", source=source, key=f"sweep.{key}")
    return sweep


def merged_sweep(sweep: Mapping[str, list[Any]], cli_sweep: Mapping[str, list[Any]]) -> dict[str, list[Any]]:
    """The sweep a study runs: the file's, each ``--sweep`` key replacing its values or added after the others."""
    return {**sweep, **cli_sweep}


def case_layers(data: Mapping[str, Any], source: str, cli_sweep: Mapping[str, list[Any]]) -> list[CaseLayer]:
    """The cases of a ``sweep:``, a ``cases:`` list or a study without either, with ``--sweep`` applied.

    Parameters
    ----------
    data : mapping
        The study file's top-level mapping.
    source : str
        The study file, named in errors.
    cli_sweep : mapping
        ``--sweep`` keys and their raw values (:func:`parse_cli_sweep`).

    Returns
    -------
    list of CaseLayer
        One per case, in the study's order.

    Raises
    ------
    ConfigError
        A malformed sweep or case, two cases of one name, a ``--sweep`` key a case sets.
    """
    if "cases" in data:
        layers = _explicit_cases(data["cases"], source)
        return _cases_times_sweep(layers, cli_sweep, source) if cli_sweep else layers
    sweep = study_sweep(data, source)
    if not sweep and not cli_sweep:
        return [CaseLayer("base", {})]
    return _sweep_cases(merged_sweep(sweep, cli_sweep), set(cli_sweep), source)


def _sweep_cases(sweep: dict[str, list[Any]], from_cli: set[str], source: str) -> list[CaseLayer]:
    """The cartesian product of ``sweep``, each case named after its values."""
    where = SWEEP_OPTION if from_cli else source
    check_case_count(math.prod(len(v) for v in sweep.values()), where, "sweep")
    keys = list(sweep)
    layers, seen = [], set()
    for combination in itertools.product(*(sweep[k] for k in keys)):
        values = dict(zip(keys, combination))
        name = "_".join(case_label(k, v) for k, v in values.items())
        _check_generated_name(name, seen, where)
        study = {k: v for k, v in values.items() if k not in from_cli and k != PARAMETERS}
        given = {k: v for k, v in values.items() if k in from_cli and k != PARAMETERS}
        named = PARAMETERS in values
        cli_set = PARAMETERS in from_cli
        layers.append(
            CaseLayer(
                name,
                study,
                given,
                values.get(PARAMETERS) if named else None,
                PARAMETERS if cli_set else f"sweep.{PARAMETERS}",
                SWEEP_OPTION if cli_set else source,
            )
        )
    return layers


def _check_generated_name(name: str, seen: set[str], where: str) -> None:
    if name in seen:  # the cases would share one result folder
        raise ConfigError(
            f"two swept values give the same case name {echo(name)}; sweep distinct values", source=where, key="sweep"
        )
    problem = name_problem(name, case=True)
    if problem:
        raise ConfigError(
            f"the swept values give the case name {echo(name)}, and it {problem}; give the cases "
            "with cases: [{name, set}] instead",
            source=where,
            key="sweep",
        )
    seen.add(name)


def _cases_times_sweep(layers: list[CaseLayer], cli_sweep: Mapping[str, list[Any]], source: str) -> list[CaseLayer]:
    """Every case of a ``cases:`` list at every ``--sweep`` value: ``<case>_<label>``."""
    for key in cli_sweep:
        setting = next((c for c in layers if key in c.overrides or (key == PARAMETERS and c.parameters)), None)
        if setting is not None:
            raise ConfigError(
                f"case {setting.name} of {source} sets it; run the cases that share a value with --case NAME, "
                "or sweep a key no case sets",
                source=SWEEP_OPTION,
                key=key,
            )
    check_case_count(len(layers) * math.prod(len(v) for v in cli_sweep.values()), SWEEP_OPTION, "sweep")
    keys = list(cli_sweep)
    expanded, seen = [], set()
    for layer in layers:
        for combination in itertools.product(*(cli_sweep[k] for k in keys)):
            values = dict(zip(keys, combination))
            name = "_".join([layer.name, *(case_label(k, v) for k, v in values.items())])
            _check_generated_name(name, seen, SWEEP_OPTION)
            own = values.get(PARAMETERS)
            expanded.append(
                CaseLayer(
                    name,
                    layer.overrides,
                    {k: v for k, v in values.items() if k != PARAMETERS},
                    own if own is not None else layer.parameters,
                    PARAMETERS if own is not None else layer.parameters_key,
                    SWEEP_OPTION if own is not None else layer.parameters_source,
                )
            )
    return expanded


def _explicit_cases(cases: Any, source: str) -> list[CaseLayer]:
    if not isinstance(cases, list) or not cases:
        raise ConfigError("cases must be a non-empty list of {name, set}", source=source, key="cases")
    check_case_count(len(cases), source, "cases")
    layers, seen = [], set()
    for i, case in enumerate(cases):
        if not isinstance(case, dict) or "name" not in case:
            raise ConfigError("each case needs a name", source=source, key=f"cases[{i}]")
        extra = sorted(map(str, set(case) - set(CASE_KEYS)))  # YAML keys may be ints
        if extra:
            raise ConfigError(
                f"unknown case key; allowed: {', '.join(CASE_KEYS)}", source=source, key=f"cases[{i}].{extra[0]}"
            )
        name = case["name"]
        if isinstance(name, (int, float)) and not isinstance(name, bool):
            name = str(name)  # "name: 1" and "name: 1.5" are meant as text
        if not isinstance(name, str) or not name:
            raise ConfigError(f"{echo(name)} must be a non-empty string", source=source, key=f"cases[{i}].name")
        problem = name_problem(name, case=True)
        if problem or name in seen:
            raise ConfigError(
                f"{echo(name)} must be a unique folder name: it {problem or 'is the name of an earlier case'}",
                source=source,
                key=f"cases[{i}].name",
            )
        seen.add(name)
        overrides = mapping_value(case.get("set", {}), f"cases[{i}].set", source, what=DOTTED_MAPPING)
        own = case.get(PARAMETERS)
        layers.append(CaseLayer(name, overrides, {}, own, f"cases[{i}].{PARAMETERS}", source))
    return layers


def case_label(key: str, value: Any) -> str:
    """Return the folder-safe label of a swept key and value, e.g. ``velocity-1.5m_s``.

    Parameters
    ----------
    key : str
        The dotted key (its last part names the label) or ``parameters``.
    value : any
        The raw value as given (a unit string, a number, a choice, a set's name).

    Returns
    -------
    str
        ``<last part of key>-<value>``, spaces and ``*`` dropped, ``/`` as ``_``.
    """
    text = f"{str(key).split('.')[-1]}-{value}".replace(" ", "").replace("/", "_").replace("*", "")
    return re.sub(r"[^A-Za-z0-9_.=-]", "", text)


def varied_keys(kind: str, layers: Sequence[CaseLayer]) -> dict[str, str]:
    """The dotted keys a study varies between its cases, each with what varies it.

    A swept or sampled key is varied however many cases are run (the case names and the design
    record state its values); a key of a ``cases:`` list is varied where its value differs between
    ``layers`` (a key that some cases set and others not counts as differing).

    Parameters
    ----------
    kind : str
        How the study gives its cases: "sweep", "cases", "design" or "base".
    layers : sequence of CaseLayer
        The cases that are run (all of the study's, or those ``--case`` names).

    Returns
    -------
    dict of str to str
        Dotted key -> what varies it ("the study's sweep varies it", "--sweep varies it", ...).
    """
    varied = {key: "--sweep varies it" for layer in layers for key in layer.given}
    if kind in ("sweep", "design"):
        what = "the study's sweep varies it" if kind == "sweep" else "the study's design samples it"
        for layer in layers:
            for key in layer.overrides:
                varied.setdefault(key, what)
        return varied
    keys = {key for layer in layers for key in layer.overrides}
    for key in sorted(keys):
        values = {repr(layer.overrides[key]) if key in layer.overrides else None for layer in layers}
        if len(values) > 1:  # None: a case that does not set it (it has the study's value)
            varied.setdefault(key, "the study's cases give it different values")
    return varied


def check_cli_overrides(cli: Mapping[str, Any], kind: str, layers: Sequence[CaseLayer]) -> None:
    """Refuse a ``--set`` of a key the study varies (:func:`varied_keys`): one line naming the ways that work.

    Parameters
    ----------
    cli : mapping
        The ``--set`` keys and values.
    kind : str
        How the study gives its cases (see :func:`varied_keys`).
    layers : sequence of CaseLayer
        The cases that are run.

    Raises
    ------
    ConfigError
        The first such key, from ``--set``.
    """
    varied = varied_keys(kind, layers)
    for key in cli:
        if key in varied:
            raise ConfigError(
                f"{varied[key]}, and --set would give every case one value under names that say otherwise; "
                f"run one case with --case NAME, or give the values with --sweep {key}=V1,V2",
                source="--set",
                key=key,
            )
