"""Exception types of pig_exudyn.

The library raises these and never prints; the CLI turns them into one line on stderr and the
error's :attr:`PigError.exit_code` (:data:`EXIT_FAILURE` 1 for a failed simulation or task,
:data:`EXIT_BAD_INPUT` 2 for bad input, :data:`EXIT_INTERRUPTED` 130 for an interrupted run,
:data:`EXIT_TERMINATED` 143 for one ended by SIGTERM). Every error the package raises on purpose is a
:class:`PigError`.
"""

from __future__ import annotations

import errno
from typing import ClassVar

EXIT_FAILURE = 1  #: a simulation or a task failed
EXIT_BAD_INPUT = 2  #: bad input: a file, a key, a value or an option the user can fix
EXIT_INTERRUPTED = 130  #: interrupted (Ctrl-C; 128 + SIGINT, as a shell reports it)
EXIT_TERMINATED = 143  #: terminated (SIGTERM from ``timeout`` or a batch scheduler; 128 + SIGTERM)

ECHO_LIMIT = 80  #: [characters] longest echo of a user's value in an error message
KEY_LIMIT = 120  #: [characters] longest key named in an error message (a key may be user text)
MESSAGE_LIMIT = 2000  #: [characters] longest error message (file, key and text): one readable line
#: [characters] longest stored error (a failed case's, from summary.json) echoed on a terminal line;
#: the file keeps it whole
STORED_ERROR_LIMIT = 300


def echo(value: object, limit: int = ECHO_LIMIT) -> str:
    """Return ``repr(value)``, shortened to at most ``limit`` characters, for an error message.

    A value echoed in full could be a megabyte of text or a list of a million items; the start is
    what identifies it.

    Parameters
    ----------
    value : object
        Any value (a self-referencing structure echoes as its type).
    limit : int
        Largest length of the result.

    Returns
    -------
    str
        The representation, its start followed by ``...`` when cut.
    """
    try:
        text = repr(value)
    except RecursionError:  # a self-referencing structure
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[: max(limit - 3, 1)] + "..."


def clip(text: str, limit: int = ECHO_LIMIT) -> str:
    """Shorten ``text`` to at most ``limit`` characters (an ellipsis marks the cut).

    Parameters
    ----------
    text : str
        Any text.
    limit : int
        Largest length of the result.

    Returns
    -------
    str
        ``text`` itself, or its start followed by ``...``.

    Examples
    --------
    >>> clip("abcdefghij", 6)
    'abc...'
    """
    return text if len(text) <= limit else text[: limit - 3] + "..."


def stored_error(text: object, limit: int = STORED_ERROR_LIMIT) -> str:
    """A stored error message as one terminal line: whitespace runs made one space, at most ``limit`` characters.

    Parameters
    ----------
    text : object
        The error as stored (any text, possibly many lines).
    limit : int
        Largest length of the result.

    Returns
    -------
    str
        The one line; a cut one ends in ``... (in full in summary.json)``.

    Examples
    --------
    >>> stored_error("Newton failed   at t = 0.2 s")
    'Newton failed at t = 0.2 s'
    """
    line = " ".join(str(text).split())
    if len(line) <= limit:
        return line
    return clip(line, limit) + " (in full in summary.json)"


class PigError(Exception):
    """Base class of every error raised by pig_exudyn; ``exit_code`` is what the CLI exits with."""

    exit_code: ClassVar[int] = EXIT_FAILURE


class ConfigError(PigError):
    """Bad input: a study file, a parameter set or an override that cannot be used.

    The message names the file (where known), the key, the value and what is allowed; echoed values
    are shortened (:func:`echo`), a key to :data:`KEY_LIMIT` and the whole message to
    :data:`MESSAGE_LIMIT` characters.

    Parameters
    ----------
    message : str
        What is wrong and what is allowed.
    source : str, optional
        The file (or option) the input came from; the message starts with it.
    key : str, optional
        The dotted key at fault; it follows the source.
    """

    exit_code: ClassVar[int] = EXIT_BAD_INPUT

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None):
        self.source = source
        self.key = clip(str(key), KEY_LIMIT) if key is not None else None
        prefix = f"{source}: " if source else ""
        keypart = f"{self.key}: " if self.key else ""
        super().__init__(clip(f"{prefix}{keypart}{message}", MESSAGE_LIMIT))


class StorageError(PigError):
    """A result could not be written for want of space (a full disk or quota); what was valid is kept.

    The user's to fix (exit 2, like a path that cannot be written); the message names the folder,
    and :attr:`folder` holds it, so the CLI can add the command that continues.

    Parameters
    ----------
    message : str
        What was being written and what was kept.
    folder : Path or str, optional
        The folder that could not be written.
    """

    exit_code: ClassVar[int] = EXIT_BAD_INPUT

    def __init__(self, message: str, folder: object = None):
        self.folder = folder
        super().__init__(clip(message, MESSAGE_LIMIT))


#: the errno values of a write refused for want of space: the disk is full, the quota used up
NO_SPACE_ERRNOS = frozenset(code for code in (errno.ENOSPC, getattr(errno, "EDQUOT", None)) if code is not None)


def is_out_of_space(exc: BaseException) -> bool:
    """Tell whether ``exc`` is a write refused for want of space (ENOSPC, EDQUOT).

    Parameters
    ----------
    exc : BaseException
        Any exception.

    Returns
    -------
    bool
        True for an ``OSError`` whose errno is in :data:`NO_SPACE_ERRNOS`.
    """
    return isinstance(exc, OSError) and exc.errno in NO_SPACE_ERRNOS


def out_of_space(folder: object, kept: str) -> StorageError:
    """The one-line error of a full disk while ``folder`` was written; ``kept`` says what stays valid.

    Parameters
    ----------
    folder : Path or str
        The folder being written.
    kept : str
        What is left as it was (e.g. "the old folder is unchanged").

    Returns
    -------
    StorageError
        To raise; its message names the folder and asks for space.
    """
    return StorageError(
        f"no space left on the device of {folder}: {kept}; free space, then run the command again", folder
    )


class SimulationError(PigError):
    """The Exudyn solver failed or produced non-finite results."""

    exit_code: ClassVar[int] = EXIT_FAILURE


class AnalysisError(PigError, ValueError):
    """The numbers given cannot answer the question asked of them (e.g. fewer steps than a method needs).

    Bad input (exit 2); also a ``ValueError``, which it was before it had a class of its own.
    """

    exit_code: ClassVar[int] = EXIT_BAD_INPUT


class ExecutionError(PigError):
    """A task run in a process of its own did not return its result (see :mod:`pig_exudyn.workflows.executor`)."""

    exit_code: ClassVar[int] = EXIT_FAILURE


class Interrupted(PigError):
    """The work was interrupted (Ctrl-C or a shutdown) before it finished."""

    exit_code: ClassVar[int] = EXIT_INTERRUPTED


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived; raised where Ctrl-C's KeyboardInterrupt would be, so the same cleanup runs.

    A :class:`KeyboardInterrupt` so that every handler of an interruption (lock release, staging
    cleanup, the resume hint) handles it too; only the words and the exit code differ.
    """

    exit_code: ClassVar[int] = EXIT_TERMINATED
    reason: ClassVar[str] = "terminated (SIGTERM)"
