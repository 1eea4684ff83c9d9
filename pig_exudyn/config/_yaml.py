"""The one YAML reader of the package: strict, bounded, YAML 1.2 scalars, one-line errors.

Study, calibration and parameter-set files, ``--set`` values and the package's reference data all
pass through here, so they share these rules:

* **YAML 1.2 core scalars**, not PyYAML's YAML 1.1: ``true``/``false`` are the only booleans (``no``,
  ``on``, ``y`` stay text), ``010`` is ten (not octal eight), ``1:00`` is text (not sixty), ``1e5`` is a
  number (PyYAML 1.1 reads it as text), dates stay text.
* **Duplicate keys are refused** (PyYAML silently keeps the last); a key given beside a merge key
  (``<<: *defaults``) replaces the merged one, as YAML's merge key says.
* **Anchors, aliases and merge keys** (``set: &d {...}`` then ``<<: *d`` or ``*d``) are read, each
  alias as a copy of what it names, within the bounds below counted *after* expansion: an alias bomb
  (nine aliases of nine aliases of ...) is refused once it passes :data:`MAX_NODES`, at the cost of
  reading the bytes that hold it. An alias inside its own anchor (a recursive structure) is refused.
* **Bounded**: at most :data:`MAX_DEPTH` levels of nesting (deeper input would exhaust Python's
  recursion), :data:`MAX_NODES` values and :data:`MAX_BYTES` of text. The events come from libyaml
  where PyYAML has it (six times faster than PyYAML's own scanner), so the worst input within these
  bounds reads in seconds.

Every problem is a :class:`~pig_exudyn.errors.ConfigError` naming the file, the line and what is wrong.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.constructor import SafeConstructor
from yaml.reader import Reader
from yaml.resolver import Resolver

from pig_exudyn.errors import ConfigError, clip, echo

try:  # libyaml's parser: the same events, without PyYAML's pure-Python scanner
    from yaml._yaml import CParser as _CParser
except ImportError:  # PyYAML built without libyaml: the pure-Python parser, slower, same rules
    _CParser = None

MAX_DEPTH = 32  #: nesting levels accepted (a study needs ~4), aliases expanded
#: [bytes] largest file or value read: eight times a 1 MB study (a long description, hundreds of
#: cases); libyaml reads it in about a second
MAX_BYTES = 8_000_000
#: values (scalars, lists, mappings) of one document, aliases expanded: a 5,000-case study (the
#: case limit) of a dozen values each is 60,000; composing the limit takes ~2 s (measured: a flat list
#: of 1,000,000 values took 16 s of CPU on a loaded 2-core machine)
MAX_NODES = 250_000

_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_FLOAT = re.compile(
    r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")
_MERGE = re.compile(r"^(?:<<)$")
_MERGE_TAG = "tag:yaml.org,2002:merge"

if _CParser is not None:

    class _Base(Composer, _CParser, SafeConstructor, Resolver):
        """libyaml's events composed in Python (so the composer below can bound them)."""

        def __init__(self, stream):
            _CParser.__init__(self, stream)
            Composer.__init__(self)
            SafeConstructor.__init__(self)
            Resolver.__init__(self)

else:  # pragma: no cover - PyYAML always ships libyaml on the platforms the package supports
    _Base = yaml.SafeLoader


class _StrictLoader(_Base):
    """A safe loader with YAML 1.2 core-schema scalars, bounded expansion and depth, no duplicate keys."""

    yaml_implicit_resolvers: dict = {}

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0  # nesting of the node being composed
        self._deepest = 0  # deepest nesting reached (aliases expanded) since the anchor being composed began
        self._nodes = 0  # values composed so far, aliases expanded
        self._extent: dict[int, tuple[int, int]] = {}  # id of an anchored node -> (values, levels)
        self.aliased = False

    def compose_node(self, parent, index):
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            return self._compose_alias(event, parent, index)
        anchor = getattr(event, "anchor", None)
        if anchor in self.anchors:  # YAML would let the second replace the first: a slip in a study
            first = self.anchors[anchor].start_mark.line + 1
            raise _Problem(f"anchor &{clip(anchor, 60)} defined twice (first at line {first})", event.start_mark)
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _Problem(f"nested deeper than {MAX_DEPTH} levels", event.start_mark)
        self._count(1, event.start_mark)
        before, outer_deepest = self._nodes, self._deepest
        self._deepest = self._depth
        try:
            node = super().compose_node(parent, index)
        finally:
            self._depth -= 1
        if anchor:
            self._extent[id(node)] = (self._nodes - before + 1, self._deepest - self._depth)
        self._deepest = max(self._deepest, outer_deepest)
        return node

    def _compose_alias(self, event, parent, index):
        node = self.anchors.get(event.anchor)
        if node is not None:  # an undefined alias is PyYAML's own error
            if id(node) not in self._extent:
                raise _Problem(
                    f"alias *{clip(event.anchor, 60)} inside its own anchor (a recursive structure)", event.start_mark
                )
            size, levels = self._extent[id(node)]
            if self._depth + levels > MAX_DEPTH:
                raise _Problem(
                    f"nested deeper than {MAX_DEPTH} levels (alias *{clip(event.anchor, 60)} expanded)",
                    event.start_mark,
                )
            self._count(size, event.start_mark)
            self._deepest = max(self._deepest, self._depth + levels)
            self.aliased = True
        return super().compose_node(parent, index)

    def _count(self, size: int, mark) -> None:
        self._nodes += size
        if self._nodes > MAX_NODES:
            raise _Problem(f"more than {MAX_NODES:,} values (aliases expanded)", mark)

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == _MERGE_TAG:
                continue  # merged keys may be replaced by the mapping's own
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
    ("merge", _MERGE, "<"),
):
    _StrictLoader.add_implicit_resolver(f"tag:yaml.org,2002:{_tag}", _pattern, list(_first))
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_yaml_int)


def _unshared(value: Any) -> Any:
    """``value`` with every list and mapping its own (an alias builds the same object twice otherwise)."""
    if isinstance(value, dict):
        return {key: _unshared(item) for key, item in value.items()}
    if isinstance(value, list):
        return [_unshared(item) for item in value]
    return value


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
        raise ConfigError(f"larger than {MAX_BYTES // 1_000_000} MB", source=source)
    _check_characters(text, source)
    try:
        loader = _StrictLoader(text)
        try:
            data = loader.get_single_data()
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        # one line (ReaderError spans two)
        problem = clip(" ".join(str(getattr(exc, "problem", None) or exc).split()), 200)
        kind = "YAML" if isinstance(exc, _Problem) else "YAML syntax error"
        raise ConfigError(f"{kind}{where}: {problem}", source=source) from None
    except RecursionError:
        raise ConfigError(f"YAML nested deeper than {MAX_DEPTH} levels", source=source) from None
    return _unshared(data) if loader.aliased else data


def _check_characters(text: str, source: str) -> None:
    """Refuse the characters YAML does not allow (control characters, lone surrogates), naming the first."""
    bad = Reader.NON_PRINTABLE.search(text)
    if bad is None:
        return
    line = text.count("\n", 0, bad.start()) + 1
    column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
    raise ConfigError(
        f"YAML syntax error at line {line}, column {column}: unacceptable character #x{ord(bad.group()):04x}: "
        "special characters are not allowed",
        source=source,
    )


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
            raise ConfigError(f"{what} larger than {MAX_BYTES // 1_000_000} MB", source=str(path))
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
