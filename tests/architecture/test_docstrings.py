"""The public API's docstrings: numpy style, Parameters and Returns, a unit on every physical parameter.

Two lists are checked. The curated names are ``pig_exudyn.__all__`` without ``__version__``, the one
list the documentation's API page (``docs/conf.py``) reads too. Each layer's public names are found
mechanically (:func:`layer_public_names`): every function or class defined in a layer
(``pig_exudyn.<layer>``) and imported by name from another layer, with the public methods of each such
class; a name one layer uses from another is that layer's interface, so the list follows the code.

The check is numpydoc's own validator (:func:`numpydoc.validate.validate`): it parses the docstring with
the parser Sphinx renders it with and compares it with the real signature, so a parameter added to a
function but not to its docstring fails here. (ruff's pydocstyle rules under ``convention = "numpy"``
check the layout only: that convention switches D417, "every argument documented", off.) A few pure
functions carry an ``Examples`` section; :func:`test_docstring_examples_run` runs them as doctests.
"""

from __future__ import annotations

import ast
import dataclasses
import doctest
import importlib
import inspect
import re
import typing
from pathlib import Path

import pytest

import pig_exudyn

numpydoc_validate = pytest.importorskip("numpydoc.validate", reason="numpydoc is a docs dependency (.[docs])")

PACKAGE = Path(pig_exudyn.__file__).resolve().parent

#: the layers: sub-packages and the two single-module layers
LAYERS = (
    "config",
    "geometry",
    "errors",
    "results",
    "analysis",
    "report",
    "viz",
    "flow",
    "model",
    "simulate",
    "workflows",
    "cli",
)

#: modules whose docstring examples run as doctests (pure functions, no Exudyn solve)
DOCTEST_MODULES = (
    "pig_exudyn.config.units",
    "pig_exudyn.config.study",
    "pig_exudyn.config.study_cases",
    "pig_exudyn.geometry",
    "pig_exudyn.geometry.bore_step",
    "pig_exudyn.errors",
    "pig_exudyn.analysis.filters",
    "pig_exudyn.analysis.spectra",
    "pig_exudyn.analysis.events",
    "pig_exudyn.analysis.metrics",
    "pig_exudyn.results.formatting",
    "pig_exudyn.results.timeseries",
)


def public_api() -> list[str]:
    """The curated names: ``pig_exudyn.__all__`` without the version (docs/conf.py renders the same list)."""
    return [n for n in pig_exudyn.__all__ if n != "__version__"]


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "pig_exudyn" and parts[1] in LAYERS else None


def cross_layer_imports() -> set[tuple[str, str]]:
    """Every ``from pig_exudyn.<layer>... import name`` in the package whose importer sits in another layer.

    Returns
    -------
    set of tuple of str
        ``(module, name)`` pairs as the import statements spell them.
    """
    found = set()
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        importer = _layer(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                layer = _layer(node.module)
                if layer is not None and layer != importer:
                    found.update((node.module, alias.name) for alias in node.names)
    return found


def _imported(module: str, name: str) -> object:
    """What ``from module import name`` binds (a sub-module too)."""
    try:
        return getattr(importlib.import_module(module), name)
    except AttributeError:
        return importlib.import_module(f"{module}.{name}")


def _is_record(cls: type) -> bool:
    """A dataclass, or a class without its own ``__init__``: the class docstring is enough."""
    return dataclasses.is_dataclass(cls) or "__init__" not in vars(cls)


def layer_public_names() -> dict[str, object]:
    """Each layer's public names: functions and classes one layer imports by name from another.

    A name re-exported by a module of another layer counts once, under the module that defines it;
    a class brings its public methods and properties.

    Returns
    -------
    dict of str to object
        Qualified name (``module.qualname``) to the function, class, method or property, sorted.
    """
    names: dict[str, object] = {}
    for module, name in cross_layer_imports():
        obj = _imported(module, name)
        if not (inspect.isfunction(obj) or inspect.isclass(obj)) or _layer(obj.__module__) is None:
            continue  # a constant, a module, or a name from outside the package
        qualified = f"{obj.__module__}.{obj.__qualname__}"
        names[qualified] = obj
        if inspect.isclass(obj):
            for attribute, member in vars(obj).items():
                member = member.__func__ if isinstance(member, (staticmethod, classmethod)) else member
                if not attribute.startswith("_") and (inspect.isfunction(member) or isinstance(member, property)):
                    names[f"{qualified}.{attribute}"] = member
    return dict(sorted(names.items()))


#: numpydoc checks that every checked function must pass: a docstring (GL08), a one-line summary
#: (SS01-SS03, SS05), every parameter documented (PR01), none unknown (PR02), each with a type and a
#: description (PR04, PR07), a Returns section (RT01) with a description (RT03), sections in order (GL07)
REQUIRED = ("GL07", "GL08", "SS01", "SS02", "SS03", "SS05", "PR01", "PR02", "PR04", "PR07", "RT01", "RT03")
#: a record (dataclass) or a property: its docstring and summary line are enough
REQUIRED_RECORD = ("GL07", "GL08", "SS01", "SS02", "SS03", "SS05")

#: a parameter annotated with one of these is a physical number: its description needs ``[unit]``
PHYSICAL_TYPES = ("float", "ndarray", "np.ndarray")
UNIT = re.compile(r"\[[^\]]+\]")


def _function(name: str):
    return getattr(pig_exudyn, name)


def _qualified(name: str) -> str:
    return f"{_function(name).__module__}.{name}"


def _annotations(func) -> dict[str, str]:
    try:
        return {k: str(v) for k, v in typing.get_type_hints(func).items()}
    except Exception:  # a name imported for type checking only: the annotation as written
        return {k: str(v) for k, v in getattr(func, "__annotations__", {}).items()}


def physical_parameters_without_unit(func) -> list[str]:
    """Parameters of ``func`` annotated as a float or array whose docstring line has no ``[unit]``.

    Parameters
    ----------
    func : callable
        A documented function.

    Returns
    -------
    list of str
        The names of the offending parameters ("[-]" marks a dimensionless number).
    """
    from numpydoc.docscrape import FunctionDoc

    hints = _annotations(func) if not isinstance(func, type) else {}
    described = {  # "positions, velocities : ndarray" documents two parameters
        name.strip(): " ".join(p.desc) for p in FunctionDoc(func)["Parameters"] for name in p.name.split(",")
    }
    missing = []
    for name in inspect.signature(func).parameters:
        annotation = hints.get(name, "")
        if any(re.search(rf"\b{re.escape(kind)}\b", annotation) for kind in PHYSICAL_TYPES):
            if not UNIT.search(described.get(name.lstrip("*"), "")):
                missing.append(name)
    return missing


def _problems(qualified: str, obj) -> list[str]:
    record = isinstance(obj, property) or (inspect.isclass(obj) and _is_record(obj))
    required = REQUIRED_RECORD if record else REQUIRED
    result = numpydoc_validate.validate(qualified)
    return [f"{code}: {message}" for code, message in result["errors"] if code in required]


def test_the_checked_names_are_the_curated_api():
    assert public_api() == list(pig_exudyn._API)


@pytest.mark.parametrize("name", public_api())
def test_curated_docstring_is_numpy_style(name):
    problems = _problems(_qualified(name), _function(name))
    assert not problems, f"pig_exudyn.{name}: " + "; ".join(problems)


@pytest.mark.parametrize("name", public_api())
def test_curated_physical_parameters_carry_a_unit(name):
    assert physical_parameters_without_unit(_function(name)) == []


LAYER_NAMES = layer_public_names()


def test_the_layer_list_is_found():
    # 200+ names today
    assert len(LAYER_NAMES) > 200


@pytest.mark.parametrize("qualified", list(LAYER_NAMES))
def test_layer_docstring_is_numpy_style(qualified):
    problems = _problems(qualified, LAYER_NAMES[qualified])
    assert not problems, f"{qualified}: " + "; ".join(problems)


@pytest.mark.parametrize("qualified", [q for q, obj in LAYER_NAMES.items() if inspect.isfunction(obj)])
def test_layer_physical_parameters_carry_a_unit(qualified):
    assert physical_parameters_without_unit(LAYER_NAMES[qualified]) == []


@pytest.mark.parametrize("module", DOCTEST_MODULES)
def test_docstring_examples_run(module):
    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0


def _good(end_time: float, name: str = "x") -> float:
    """Return the end time.

    Parameters
    ----------
    end_time : float
        Simulated time [s].
    name : str
        A name.

    Returns
    -------
    float
        The end time [s].
    """
    return end_time


def _bad(end_time: float, velocity: float) -> float:
    """Return the end time.

    Parameters
    ----------
    end_time : float
        Simulated time.
    velocity : float
        Speed [m/s].

    Returns
    -------
    float
        The end time [s].
    """
    return end_time


def test_the_unit_rule_catches_a_missing_unit():
    assert physical_parameters_without_unit(_good) == []
    assert physical_parameters_without_unit(_bad) == ["end_time"]
