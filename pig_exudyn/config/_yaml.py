"""The one YAML reader of the package: strict, bounded, YAML 1.2 scalars, one-line errors.

Study, calibration and parameter-set files, ``--set`` values and the package's reference data all
pass through here, so they share these rules:

* **YAML 1.2 core scalars**, not PyYAML's YAML 1.1: ``true``/``false`` are the only booleans (``no``,
  ``on``, ``y`` stay text), ``010`` is ten (not octal eight), ``1:00`` is text (not sixty), ``1e5`` is a
  number (PyYAML 1.1 reads it as text), dates stay text.
* **Duplicate keys are refused** (PyYAML silently keeps the last).
* **No anchors or aliases**: a study has no use for them, and a nested alias bomb expands
  exponentially in whatever walks the result.
* **Bounded**: at most :data:`MAX_DEPTH` levels of nesting (deeper input would exhaust Python's
  recursion) and :data:`MAX_BYTES` of text.

Every problem is a :class:`~pig_exudyn.errors.ConfigError` naming the file, the line and what is wrong.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from pig_exudyn.errors import ConfigError, clip, echo

MAX_DEPTH = 32  #: nesting levels accepted (a study needs ~4)
MAX_BYTES = 1_000_000  #: [bytes] largest file or value read

_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_FLOAT = re.compile(
    r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 core-schema scalars, no aliases, bounded depth, no duplicate keys."""

    yaml_implicit_resolvers: dict = {}
    _depth = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise _Problem("anchors and aliases (*name) are not supported", event.start_mark)
        event = self.peek_event()
        if getattr(event, "anchor", None):
            raise _Problem("anchors and aliases (&name) are not supported", event.start_mark)
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _Problem(f"nested deeper than {MAX_DEPTH} levels", event.start_mark)
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                duplicate = key in seen
            except TypeError:  # an unhashable key (a list or mapping used as a key)
                raise _Problem("a key must be a plain value, not a list or mapping", key_node.start_mark) from None
            if duplicate:
                raise _Problem(f"duplicate key {_short(key)}", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):
        text = self.construct_scalar(node)
        try:
            if text.startswith(("0o", "0x")):
                return int(text[2:], 8 if text[1] == "o" else 16)
            return int(text, 10)
        except ValueError:  # Python refuses integers of more than 4300 digits
            raise _Problem(f"an integer of {len(text)} digits is too long", node.start_mark) from None


class _Problem(yaml.YAMLError):
    def __init__(self, problem: str, mark):
        super().__init__(problem)
        self.problem, self.problem_mark = problem, mark


for _tag, _pattern, _first in (
    ("bool", _BOOL, "tTfF"),
    ("int", _INT, "-+0123456789"),
    ("float", _FLOAT, "-+0123456789."),
    ("null", _NULL, ["~", "n", "N", ""]),
):
    _StrictLoader.add_implicit_resolver(f"tag:yaml.org,2002:{_tag}", _pattern, list(_first))
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_yaml_int)


def _short(value: Any, limit: int = 60) -> str:
    return echo(value, limit)


def parse_yaml(text: str, source: str) -> Any:
    """Parse YAML ``text`` (from ``source``, named in errors) by the rules of this module.

    Parameters
    ----------
    text : str
        The YAML document.
    source : str
        Where the text comes from (a file, an option), named in an error.

    Returns
    -------
    any
        The parsed value (mappings, lists, scalars).

    Raises
    ------
    ConfigError
        Text too large, a syntax error, a construct this module refuses, or nesting too deep.
    """
    if len(text.encode("utf-8", "replace")) > MAX_BYTES:
        raise ConfigError(f"larger than {MAX_BYTES // 1000} kB", source=source)
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - _StrictLoader is a SafeLoader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        # one line (ReaderError spans two)
        problem = clip(" ".join(str(getattr(exc, "problem", None) or exc).split()), 200)
        kind = "YAML" if isinstance(exc, _Problem) else "YAML syntax error"
        raise ConfigError(f"{kind}{where}: {problem}", source=source) from None
    except RecursionError:
        raise ConfigError(f"YAML nested deeper than {MAX_DEPTH} levels", source=source) from None


def read_yaml_file(path: Path, what: str) -> Any:
    """Read and parse the YAML file ``path``; ``what`` ("study file", ...) names it in errors.

    Parameters
    ----------
    path : Path
        The file.
    what : str
        What the file is, in an error.

    Returns
    -------
    any
        The parsed value (see :func:`parse_yaml`).

    Raises
    ------
    ConfigError
        Missing, too large, unreadable or not UTF-8, or not valid YAML.
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{what} not found", source=str(path))
    try:
        if path.stat().st_size > MAX_BYTES:
            raise ConfigError(f"{what} larger than {MAX_BYTES // 1000} kB", source=str(path))
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:  # unreadable, or not UTF-8 text
        raise ConfigError(f"cannot read the {what} ({exc})", source=str(path)) from None
    return parse_yaml(text, str(path))


def read_yaml_mapping(path: Path, what: str, keys: str) -> dict:
    """The top-level mapping of a YAML file; ``keys`` lists what it should hold, for the error message."""
    data = read_yaml_file(path, what)
    if not isinstance(data, dict):
        raise ConfigError(f"a {what} must be a mapping of keys ({keys})", source=str(path))
    return data


def has_top_level_key(path: str | Path, keys: tuple[str, ...]) -> bool:
    """Tell whether the YAML file ``path`` holds a mapping with one of ``keys`` at its top level.

    An unreadable file holds none (reading it as what it then is reports why).

    Parameters
    ----------
    path : str or Path
        A YAML file.
    keys : tuple of str
        The keys that mark the kind of file.

    Returns
    -------
    bool
        True if one of ``keys`` is a top-level key of the file's mapping.
    """
    try:
        data = read_yaml_mapping(Path(path), "file", "")
    except ConfigError:
        return False
    return any(key in data for key in keys)
