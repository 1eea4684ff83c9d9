"""Short functions: no function or method of the package has a body over MAX_BODY_LINES lines."""

from __future__ import annotations

import ast
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
PACKAGE = REPO_ROOT / "pig_exudyn"

#: longest allowed body [lines], from the line after the signature to the last line, docstring included
MAX_BODY_LINES = 80


def body_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Lines of a function's body: from its first statement to its last line."""
    return node.end_lineno - node.body[0].lineno + 1


def long_functions(root: Path, limit: int = MAX_BODY_LINES) -> list[str]:
    """``path:line name (n lines)`` of every function under ``root`` whose body is longer than ``limit``."""
    found = []
    for path in sorted(root.rglob("*.py")):
        tree = ast.parse(path.read_text(), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and body_lines(node) > limit:
                found.append(f"{path.relative_to(root.parent)}:{node.lineno} {node.name} ({body_lines(node)} lines)")
    return found


def test_no_function_body_is_over_80_lines():
    offenders = long_functions(PACKAGE)
    assert not offenders, f"functions over {MAX_BODY_LINES} lines (split them): " + "; ".join(offenders)


def test_the_walk_finds_a_long_function(tmp_path):
    package = tmp_path / "pkg"
    package.mkdir()
    statements = "".join(f"        x{i} = {i}\n" for i in range(MAX_BODY_LINES))
    source = f"def short():\n    return 1\n\n\nclass C:\n    def long(self):\n{statements}        return 0\n"
    (package / "long.py").write_text(source)
    assert long_functions(package) == [f"pkg/long.py:6 long ({MAX_BODY_LINES + 1} lines)"]
    (package / "long.py").write_text(source.replace("        return 0\n", ""))
    assert long_functions(package) == []  # exactly MAX_BODY_LINES is allowed
