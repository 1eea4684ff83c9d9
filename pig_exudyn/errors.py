"""Exception types of pig_exudyn.

The library raises these and never prints; the CLI turns them into one line on stderr and an exit
code (2 for bad input, 1 for a failed simulation).
"""
from __future__ import annotations


class PigError(Exception):
    """Base class of every error raised by pig_exudyn."""


class ConfigError(PigError):
    """Bad input: a study file, a parameter set or an override that cannot be used.

    The message names the file (where known), the key, the value and what is allowed.
    """

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None):
        self.source = source
        self.key = key
        prefix = f"{source}: " if source else ""
        keypart = f"{key}: " if key else ""
        super().__init__(f"{prefix}{keypart}{message}")


class SimulationError(PigError):
    """The Exudyn solver failed or produced non-finite results."""
