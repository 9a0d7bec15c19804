"""How every ``phasebal`` command reports a user mistake.

One paragraph on stderr that names the cause and the fix, then exit code 2:
never a traceback for a bad mission, a missing file or an unwritable
directory.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

import typer
from rich.console import Console
from rich.text import Text

#: Exit codes of every command (README, "Exit codes").
EXIT_DONE = 0
#: A failure during a run (a flight aborted in the air, a simulation that could not finish).
EXIT_RUN_FAILED = 1
#: Refused input: a bad mission, option or file, a check before take-off.
EXIT_USER_ERROR = 2
#: Interrupted: Ctrl-C or SIGTERM.
EXIT_INTERRUPTED = 130

_err = Console(stderr=True, highlight=False)

if TYPE_CHECKING:
    from .mission import Mission


def fail(message: str, code: int = EXIT_USER_ERROR) -> NoReturn:
    """Print ``error: message`` on stderr and exit with ``code``.

    A message of several lines (a mission with several problems) prints one
    ``error:`` line per problem.
    """
    for line in message.splitlines() or [""]:
        _err.print(Text(f"error: {line}"), soft_wrap=True)
    raise typer.Exit(code)


def writable_run_dir(path: Path) -> Path:
    """Create the run directory ``path`` and prove it writable, or fail naming it."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".phasebal-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        fail(
            f"cannot write the run directory {path}: {exc.strerror or exc}. "
            "Choose another --out directory, or fix its permissions."
        )
    return path


def claim_run_dir(path: Path, kind: str, mission: Mission, force: bool = False) -> Path:
    """Claim ``path`` for a new run (:func:`phasebal.run_dir.claim`), or fail naming the fix."""
    from .run_dir import RunDirError, claim

    try:
        claim(path, kind, mission, force=force)
    except RunDirError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(
            f"cannot write the run directory {path}: {exc.strerror or exc}. "
            "Choose another --out directory, or fix its permissions."
        )
    return writable_run_dir(path)
