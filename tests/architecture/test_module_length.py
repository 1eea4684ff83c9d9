"""Short modules: no module of the package is over MAX_MODULE_LINES lines; a longer one is split along its seams."""

from __future__ import annotations

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
PACKAGE = REPO_ROOT / "pig_exudyn"

#: longest allowed module [lines], docstring and imports included
MAX_MODULE_LINES = 600


def module_lines(path: Path) -> int:
    """Lines of a module file."""
    return len(path.read_text(encoding="utf-8").splitlines())


def long_modules(root: Path, limit: int = MAX_MODULE_LINES) -> list[str]:
    """``path (n lines)`` of every module under ``root`` longer than ``limit``."""
    return [
        f"{path.relative_to(root.parent)} ({module_lines(path)} lines)"
        for path in sorted(root.rglob("*.py"))
        if module_lines(path) > limit
    ]


def test_no_module_is_over_the_limit():
    offenders = long_modules(PACKAGE)
    assert not offenders, f"modules over {MAX_MODULE_LINES} lines (split them along their seams):\n" + "\n".join(
        offenders
    )


def test_the_check_finds_a_long_module(tmp_path):
    package = tmp_path / "package"
    package.mkdir()
    (package / "short.py").write_text("x = 1\n" * 3)
    (package / "long.py").write_text("x = 1\n" * 4)
    assert long_modules(package, limit=3) == ["package/long.py (4 lines)"]
