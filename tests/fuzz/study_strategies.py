"""Hypothesis strategies for hostile study files and ``--set`` values, built from PARAMETER_SPECS.

An input is a :class:`FuzzInput`: the bytes of a study file, the ``--set`` items of the command line
and the classes of hostility it holds (for the closing count). The classes:

* ``type``    - a value of the wrong type for its key (a list for a mass, a number for a choice, ...);
* ``unit``    - unit strings: valid ones, wrong dimensions, logarithmic units, garbage, odd powers;
* ``range``   - numbers at and beyond the physical ranges (0, negative, 1e300, NaN, inf);
* ``nesting`` - values nested in lists and mappings, up to far beyond the reader's depth limit;
* ``alias``   - YAML anchors, aliases and merge keys, recursive and redefined anchors, alias bombs of
  any width and depth;
* ``geometry`` - discs off the body, the bead behind the front disc, inertias a body in the bore
  cannot have (the rules between keys);
* ``size``    - long texts, long lists, sweeps whose case count passes the limit;
* ``name``    - study and case names: reserved, hidden, too long, with separators, not text;
* ``structure`` - unknown keys, wrong shapes of set/solver/sweep/cases/compare, duplicate keys;
* ``text``    - the YAML text itself mutated (cut, characters inserted, tabs, bytes that are not UTF-8);
* ``cli``     - ``--set`` items: malformed, unknown keys, the same confusions as above.
"""

from __future__ import annotations

from dataclasses import dataclass

import yaml
from hypothesis import strategies as st

from pig_exudyn.config.names import RESERVED_CASE_NAMES
from pig_exudyn.config.specs import PARAMETER_SPECS

KEYS = sorted(PARAMETER_SPECS)
CLASSES = ("type", "unit", "range", "nesting", "alias", "geometry", "size", "name", "structure", "text", "cli")
#: the keys of the geometry and inertia rules (pig_exudyn.config.checks), with a unit to give them in
GEOMETRY_KEYS = {
    "disc.front_position": "m",
    "disc.rear_position": "m",
    "weld.position": "m",
    "weld.length": "m",
    "body.length": "m",
    "body.mass": "kg",
    "body.inertia_axial": "kg*m^2",
    "body.inertia_transverse": "kg*m^2",
    "pipe.inner_diameter": "m",
    "contact.stiffness": "N/m",
}
#: YAML that shares settings, valid or not: merge keys, aliases of sets, recursive and redefined anchors
ALIAS_SNIPPETS = [
    "anchor: &a [1, 2]\nalias: *a\n",
    "set: &s {weld.height: 2 mm}\n",
    "x: *undefined\n",
    "y: !!python/name:os.system ''\n",
    "shared: &s {weld.height: 1.5 mm}\ncases:\n"
    "  - {name: a, set: {<<: *s, drive.velocity: 2 m/s}}\n  - {name: b, set: *s}\n",
    "cases:\n  - {name: a, set: &s {drive.velocity: 2 m/s}}\n  - {name: b, set: {<<: [*s, {weld.height: 1 mm}]}}\n",
    "r: &r [1, *r]\n",
    "m: &m {<<: *m}\n",
    "d1: &d {b: 1}\nd2: &d {b: 2}\n",
    "s: &s 1\nt: {<<: *s}\n",
    "s: &s {a: 1}\nt: {<<: *s, a: 2, a: 3}\n",
]


@dataclass(frozen=True)
class FuzzInput:
    """One hostile input: the study file's bytes, the --set items, and the classes it exercises."""

    text: bytes
    sets: tuple[str, ...]
    classes: frozenset[str]


# ---------------------------------------------------------------- values


NUMBERS = st.one_of(
    st.sampled_from(
        [
            "1",
            "0",
            "-1",
            "2.5",
            ".5",
            "1e5",
            "1e-5",
            "3.",
            "1e300",
            "-1e300",
            "1e-300",
            "nan",
            "inf",
            "-inf",
            "1e999",
            "0x10",
            "010",
            "+3",
        ]
    ),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(10**30), max_value=10**30).map(str),
)
PREFIXES = ("", "m", "k", "u", "M", "G", "n", "c", "µ")
WRONG_UNITS = (
    "kg",
    "m",
    "s",
    "N",
    "Pa",
    "Hz",
    "rad",
    "deg",
    "degC",
    "K",
    "A",
    "mol",
    "cd",
    "W",
    "J",
    "m^2",
    "1/s",
    "kg*m^2",
    "N*s",
    "N/m",
    "N*m/rad",
    "m/s",
    "m/s^2",
    "%",
    "°",
    "percent",
    "ppm",
    "count",
    "bit",
)
LOG_UNITS = ("dB", "dBm", "dBW", "dBu", "Np", "neper", "decibel", "decade", "octave", "oct", "mdB", "kNp")
GARBAGE_UNITS = (
    "klg",
    "meter meter",
    "m^",
    "^2",
    "m**999",
    "m^999",
    "(m",
    "m)",
    "m/",
    "*m",
    "1/1/m",
    "m^(1/2)",
    "m^-1.5",
    "m s",
    "2 3 m",
    "m^2^2",
    "9^9^9",
    "e",
    "inf",
    "nan m",
    "1,5 m",
    "m;",
    "\u202em",
    "м",
    "N/mm^2.2",
    "N/m^1.5",
    "(N/m)^2",
    "((m))",
    "m/s/s/s/s",
    "1/m",
    "m*" * 30 + "m",
)


def unit_strings(key: str) -> st.SearchStrategy[tuple[str, str]]:
    """(value text, class) for a quantity key: its own unit (prefixed), wrong dimensions, log units, garbage."""
    unit = PARAMETER_SPECS[key].unit
    own = st.sampled_from(PREFIXES).map(
        lambda p: (p + unit) if unit and unit[0].isalpha() and "*" not in unit[:2] else unit
    )
    log = st.one_of(
        st.sampled_from(LOG_UNITS),
        st.sampled_from(LOG_UNITS).map(lambda u: f"{u}*{unit or 'm'}"),
        st.sampled_from(LOG_UNITS).map(lambda u: f"{unit or 'm'}/{u}"),
    )
    units = st.one_of(
        own.map(lambda u: (u, "range")),
        st.sampled_from(WRONG_UNITS).map(lambda u: (u, "unit")),
        log.map(lambda u: (u, "unit")),
        st.sampled_from(GARBAGE_UNITS).map(lambda u: (u, "unit")),
        st.text(max_size=12).map(lambda u: (u, "unit")),
        st.just(("", "unit")),
    )
    return st.tuples(NUMBERS, units, st.sampled_from([" ", "", "  ", "\t"])).map(
        lambda t: (f"{t[0]}{t[2]}{t[1][0]}".strip(), t[1][1])
    )


CONFUSED = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**40), max_value=10**40),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=20),
    st.sampled_from(["yes", "no", "on", "off", "y", "true", "~", "null", "1:00", "2026-01-01", "0o17", ".inf"]),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
)


def nested(value: object, depth: int) -> object:
    for level in range(depth):
        value = [value] if level % 2 == 0 else {"x": value}
    return value


@st.composite
def key_value(draw, key: str | None = None) -> tuple[str, object, str]:
    """(dotted key, value, class) with a value for that key: right, confused, unit string or nested."""
    key = key or draw(st.sampled_from(KEYS))
    spec = PARAMETER_SPECS[key]
    choice = draw(st.integers(0, 9))
    if choice <= 3 and spec.kind in ("quantity", "int"):
        text, kind = draw(unit_strings(key))
        return key, text, kind
    if choice <= 3 and spec.kind == "choice":
        return key, draw(st.one_of(st.sampled_from(spec.choices), st.text(max_size=10))), "type"
    if choice <= 3:
        return key, draw(st.one_of(st.booleans(), st.sampled_from(["yes", "no", "true", "on"]))), "type"
    if choice <= 7:
        return key, draw(CONFUSED), "type"
    if choice == 8:
        return key, draw(st.floats(allow_nan=True, allow_infinity=True) | NUMBERS), "range"
    depth = draw(st.integers(1, 40))
    return key, nested(draw(CONFUSED), depth), "nesting"


BAD_KEYS = st.one_of(
    st.sampled_from(KEYS).map(lambda k: k[:-1]),
    st.sampled_from(KEYS).map(lambda k: k.upper()),
    st.sampled_from(KEYS).map(lambda k: k.split(".")[-1]),
    st.text(max_size=15).filter(lambda k: ": " not in k),
    st.integers(-5, 5),
)


# ---------------------------------------------------------------- study structure


NAMES = st.one_of(
    st.from_regex(r"[A-Za-z][A-Za-z0-9_.=-]{0,20}", fullmatch=True),
    st.sampled_from(
        [
            *RESERVED_CASE_NAMES,
            ".hidden",
            "-x",
            "..",
            ".",
            "a/b",
            "../etc",
            "/etc",
            "a b",
            "CON",
            "nul.txt",
            "",
            "Summary.JSON",
        ]
    ),
    st.integers(1, 200).map(lambda n: "n" * n),
    st.text(max_size=30),
    st.none(),
    st.integers(),
    st.lists(st.text(max_size=3), max_size=2),
)


@st.composite
def overrides(draw, max_keys: int = 4) -> tuple[dict, set[str]]:
    classes, mapping = set(), {}
    for _ in range(draw(st.integers(0, max_keys))):
        if draw(st.integers(0, 9)) == 0:
            mapping[draw(BAD_KEYS)] = draw(CONFUSED)
            classes.add("structure")
            continue
        key, value, kind = draw(key_value())
        mapping[key] = value
        classes.add(kind)
    return mapping, classes


@st.composite
def sweep_block(draw) -> tuple[dict, set[str]]:
    classes, sweep = {"size"}, {}
    for _ in range(draw(st.integers(1, 4))):
        key = draw(st.sampled_from(KEYS))
        count = draw(st.integers(0, 39).map(lambda i: {0: 5001, 1: 120}.get(i, i if i < 20 else i % 5)))
        values = []
        for _ in range(min(count, 12)):
            _, value, kind = draw(key_value(key))
            values.append(value)
            classes.add(kind)
        values += [f"{i} {PARAMETER_SPECS[key].unit}".strip() for i in range(len(values), count)]
        sweep[key] = values if draw(st.integers(0, 9)) else draw(CONFUSED)
    return sweep, classes


@st.composite
def cases_block(draw) -> tuple[object, set[str]]:
    classes, cases = {"name"}, []
    for _ in range(draw(st.integers(0, 19).map(lambda i: 5001 if i == 0 else i % 6))):  # rarely past the limit
        if len(cases) > 8:  # a long list: plain, distinct cases (its size is the point)
            cases.append({"name": f"c{len(cases)}"})
            continue
        case = {"name": draw(NAMES)}
        if draw(st.booleans()):
            case["set"], more = draw(overrides(3))
            classes |= more
        if draw(st.integers(0, 9)) == 0:
            case[draw(st.text(max_size=6))] = draw(CONFUSED)
            classes.add("structure")
        cases.append(case if draw(st.integers(0, 14)) else draw(CONFUSED))
    if len(cases) > 8:
        classes.add("size")
    return cases, classes


@st.composite
def design_block(draw) -> tuple[object, set[str]]:
    key = draw(st.sampled_from([k for k in KEYS if PARAMETER_SPECS[k].kind == "quantity"]))
    unit = PARAMETER_SPECS[key].unit
    block = {
        "method": draw(st.sampled_from(["latin_hypercube", "sobol", "morris", "saltelli", "grid", 3])),
        "samples": draw(st.one_of(st.integers(-2, 40), st.just(10**6), CONFUSED)),
        "seed": draw(st.one_of(st.integers(0, 5), CONFUSED)),
        "ranges": {
            key: draw(
                st.one_of(
                    st.just([f"1 {unit}".strip(), f"2 {unit}".strip()]),
                    st.lists(st.builds(lambda kv: kv[1], key_value(key)), max_size=3),
                    CONFUSED,
                )
            )
        },
    }
    return block, {"structure", "size"}


@st.composite
def study_mapping(draw) -> tuple[dict, set[str]]:
    classes: set[str] = set()
    data: dict = {}
    name = draw(st.one_of(st.just("fuzz"), NAMES))
    if name != "fuzz":
        classes.add("name")
    if draw(st.integers(0, 19)):
        data["name"] = name
    if draw(st.integers(0, 3)) == 0:
        data["parameters"] = draw(
            st.one_of(
                st.sampled_from(["paper", "paper_table2", "adams_defaults", "nowhere", "../paper", "PAPER", ""]),
                CONFUSED,
            )
        )
        classes.add("structure")
    if draw(st.booleans()):
        data["set"], more = draw(overrides())
        classes |= more
    if draw(st.booleans()):
        solver, more = draw(overrides(3))
        data["solver"] = {k.split(".", 1)[-1] if isinstance(k, str) else k: v for k, v in solver.items()}
        classes |= more
    form = draw(st.integers(0, 5))
    if form == 1:
        data["sweep"], more = draw(sweep_block())
        classes |= more
    elif form == 2:
        data["cases"], more = draw(cases_block())
        classes |= more
    elif form == 3:
        data["design"], more = draw(design_block())
        classes |= more
    if draw(st.integers(0, 4)) == 0:
        data["compare"] = draw(st.one_of(st.lists(st.one_of(st.sampled_from(KEYS), BAD_KEYS), max_size=3), CONFUSED))
        classes.add("structure")
    if draw(st.integers(0, 5)) == 0:
        data["description"] = draw(
            st.one_of(st.text(max_size=50), st.integers(1, 20000).map(lambda n: "d" * n), CONFUSED)
        )
        classes.add("size")
    if draw(st.integers(0, 9)) == 0:
        extra = draw(st.one_of(st.text(max_size=8), st.sampled_from(["sweeps", "case", "fit", "targets"])))
        data[extra] = draw(CONFUSED)
        classes.add("structure")
    if draw(st.integers(0, 14)) == 0:
        data = draw(CONFUSED)  # not a mapping at all
        classes.add("structure")
    return data, classes


# ---------------------------------------------------------------- the text


_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's emitter: the pure-Python one is most of the time


def dump(data: object) -> str:
    return yaml.dump(data, Dumper=_DUMPER, default_flow_style=None, allow_unicode=True, sort_keys=False, width=120)


def alias_bomb(levels: int, width: int = 9) -> str:
    lines = ["description:", f"  - &a0 [{', '.join(['lol'] * width)}]"]
    lines += [f"  - &a{i} [{', '.join([f'*a{i - 1}'] * width)}]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


@st.composite
def mutated_text(draw, text: str) -> tuple[bytes, set[str]]:
    """The YAML text, sometimes changed by one hostile edit."""
    kind = draw(st.integers(0, 14))
    if kind == 0 and text:
        cut = draw(st.integers(0, len(text)))
        return text[:cut].encode(), {"text"}
    if kind == 1:
        position = draw(st.integers(0, len(text)))
        insert = draw(
            st.one_of(
                st.text(min_size=1, max_size=4),
                st.sampled_from(
                    ["\t", ":", "{", "[", "&", "*", "!!python/object:os.system", "%", "---\n", "\x00", "'", '"']
                ),
            )
        )
        return (text[:position] + insert + text[position:]).encode("utf-8", "surrogatepass"), {"text"}
    if kind == 2:
        lines = text.splitlines()
        if lines:
            line = draw(st.sampled_from(lines))
            return (text + line + "\n").encode(), {"text", "structure"}  # a duplicated key
    if kind == 3:
        return text.encode() + draw(st.binary(min_size=1, max_size=8)), {"text"}
    if kind == 4:
        depth = draw(st.sampled_from([30, 33, 100, 450, 3000]))
        return (text + "\nx_deep: " + "[" * depth + "]" * depth + "\n").encode(), {"nesting"}
    if kind == 5:
        anchor = "&a [1, 2]\nalias: *a\n" if draw(st.booleans()) else ""
        body = alias_bomb(draw(st.integers(2, 9))) if not anchor else "anchored: " + anchor
        return (text + "\n" + body).encode(), {"alias"}
    if kind == 6:
        return (text + "\nset: {drive.velocity: '" + "x" * draw(st.integers(1000, 200_000)) + "'}\n").encode(), {"size"}
    return text.encode(), set()


@st.composite
def cli_items(draw) -> tuple[tuple[str, ...], set[str]]:
    items = []
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.integers(0, 7))
        if kind == 0:
            items.append(
                draw(st.one_of(st.text(max_size=10), st.sampled_from(["=", "=1", "drive.velocity", " =2", "a==b"])))
            )
        elif kind == 1:
            items.append(f"{draw(BAD_KEYS)}={draw(st.text(max_size=10))}")
        elif kind == 2:
            depth = draw(st.sampled_from([5, 33, 600]))
            items.append(f"{draw(st.sampled_from(KEYS))}={'[' * depth}{']' * depth}")
        else:
            key, value, _ = draw(key_value())
            text = value if isinstance(value, str) else yaml.safe_dump(value, default_flow_style=True).strip()
            if text.endswith("\n...") or text.endswith("..."):
                text = text.rsplit("...", 1)[0].strip()
            items.append(f"{key}={text}")
    return tuple(items), {"cli"} if items else set()


BASE = {"name": "fuzz", "parameters": "paper", "solver": {"end_time": "0.1 s"}}


@st.composite
def focused_study(draw, focus: str) -> tuple[str, tuple[str, ...], set[str]]:
    """A valid study with one hostile element of class ``focus``: (YAML text, --set items, classes)."""
    data = {**BASE, "solver": dict(BASE["solver"])}
    sets: tuple[str, ...] = ()
    classes = {focus}
    if focus in ("type", "unit", "range"):
        quantities = [k for k in KEYS if PARAMETER_SPECS[k].kind in ("quantity", "int")]
        key = draw(st.sampled_from(quantities if focus != "type" else KEYS))
        if focus == "type":
            value = draw(CONFUSED)
        else:
            value, kind = draw(unit_strings(key))
            classes.add(kind)
        where = draw(st.integers(0, 3))
        if where == 0:
            data["set"] = {key: value}
        elif where == 1:
            data["cases"] = [{"name": "a", "set": {key: value}}, {"name": "b"}]
        elif where == 2:
            data["sweep"] = {key: [value, draw(unit_strings(key))[0]]}
        else:
            sets = (
                f"{key}={value}"
                if isinstance(value, str)
                else f"{key}={yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()}",
            )
            classes.add("cli")
    elif focus == "nesting":
        key, value, _ = draw(key_value())
        data["set"] = {key: nested(value, draw(st.integers(1, 45)))}
    elif focus == "size":
        data.update(
            draw(
                st.one_of(
                    sweep_block().map(lambda b: {"sweep": b[0]}),
                    cases_block().map(lambda b: {"cases": b[0]}),
                    st.integers(1000, 300_000).map(lambda n: {"description": "d" * n}),
                    st.integers(10, 5000).map(lambda n: {"compare": ["solver.step"] * n}),
                )
            )
        )
    elif focus == "name":
        if draw(st.booleans()):
            data["name"] = draw(NAMES)
        else:
            data["cases"] = [{"name": draw(NAMES)}, {"name": draw(NAMES)}]
    elif focus == "structure":
        mapping, more = draw(study_mapping())
        data, classes = mapping, classes | more
    elif focus == "cli":
        sets, _ = draw(cli_items())
    elif focus == "geometry":
        keys = draw(st.lists(st.sampled_from(sorted(GEOMETRY_KEYS)), min_size=1, max_size=3, unique=True))
        magnitude = st.floats(-12, 4).map(lambda e: 10.0**e) | st.floats(-20.0, 20.0, allow_nan=False)
        data["set"] = {key: f"{draw(magnitude):.6g} {GEOMETRY_KEYS[key]}" for key in keys}
    text = dump(data)
    if focus == "alias":
        text += "\n" + (
            alias_bomb(draw(st.integers(2, 12)), draw(st.sampled_from([2, 9, 60])))
            if draw(st.booleans())
            else draw(st.sampled_from(ALIAS_SNIPPETS))
        )
    elif focus == "text":
        encoded, more = draw(mutated_text(text))
        return encoded, sets, classes | more
    return text.encode("utf-8", "surrogatepass"), sets, classes


@st.composite
def fuzz_inputs(draw) -> FuzzInput:
    """A hostile study file and command line (see the module docstring for the classes).

    Most inputs are a valid study with one hostile element (so that each class reaches the checks
    behind the first), one in five mixes everything at once.
    """
    if draw(st.integers(0, 4)) == 0:
        data, classes = draw(study_mapping())
        text, more = draw(mutated_text(dump(data)))
        sets, cli = draw(cli_items())
        return FuzzInput(text, sets, frozenset(classes | more | cli))
    text, sets, classes = draw(focused_study(draw(st.sampled_from(CLASSES))))
    return FuzzInput(text, sets, frozenset(classes))
