"""Plain helpers shared by several test modules (importable as ``helpers``: tests/ is on sys.path
because its conftest.py sits in a folder without ``__init__.py``)."""

from __future__ import annotations

import time
from collections.abc import Callable

#: [s] how often wait_for asks its predicate
POLL_S = 0.05


def wait_for(predicate: Callable[[], object], timeout: float = 300.0, what: str = "") -> None:
    """Return once ``predicate()`` is true; fail the test after ``timeout`` [s], naming ``what`` it waited for."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(POLL_S)
