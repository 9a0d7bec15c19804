"""The codes a drone reports as its last error, as protocol/phasebal.xml defines them.

``last_error`` (PB_STATUS, log ``phasebal.lastErr``) and the ``detail`` of an
ack carry one code from four enums of the definition, never a hand copy:

- PB_LAW_STATUS (< 64): the control core's status (pbStatus_t), naming a
  mission key or a step input;
- PB_APP_CHECK (64..79): the app refused the mission (nothing flew);
- PB_FAILSAFE (80..): the drone left the mission by itself and landed;
- PB_APP_NOTE: notes that do not land (a silent peer, another protocol version).

:func:`error_text` names any code for a person, :func:`is_failsafe` says
whether it is a failsafe; a code no enum holds is reported as unknown (a
drone newer than this ground station).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from .generated import phasebal as gen


class ErrorKind(str, enum.Enum):
    """Which enum of the definition a code belongs to."""

    LAW_STATUS = "PB_LAW_STATUS"
    APP_CHECK = "PB_APP_CHECK"
    FAILSAFE = "PB_FAILSAFE"
    NOTE = "PB_APP_NOTE"


@dataclass(frozen=True)
class ErrorCode:
    """One code: its value, name without the enum prefix, kind and description."""

    code: int
    name: str
    kind: ErrorKind
    description: str

    @property
    def text(self) -> str:
        """``"failsafe HEARTBEAT: ground heartbeat older than ..."``-style one-liner."""
        label = {
            ErrorKind.LAW_STATUS: "configuration status",
            ErrorKind.APP_CHECK: "app check",
            ErrorKind.FAILSAFE: "failsafe",
            ErrorKind.NOTE: "note",
        }[self.kind]
        return f"{label} {self.name}: {self.description.rstrip('.')}"


def _load() -> dict[int, ErrorCode]:
    codes: dict[int, ErrorCode] = {}
    for kind in ErrorKind:
        prefix = kind.value + "_"
        for value, entry in gen.enums[kind.value].items():
            if entry.name.endswith("_ENUM_END"):
                continue
            if value in codes and value != 0:
                raise RuntimeError(f"code {value} is defined twice in protocol/phasebal.xml")
            if value == 0 and kind is not ErrorKind.LAW_STATUS:
                continue
            codes[value] = ErrorCode(value, entry.name[len(prefix):], kind, entry.description)
    return codes


#: Every code by value (0 is PB_LAW_STATUS_OK: no error).
ERROR_CODES: dict[int, ErrorCode] = _load()
#: The codes that are failsafes (the drone lands by itself).
FAILSAFE_CODES: frozenset[int] = frozenset(
    c.code for c in ERROR_CODES.values() if c.kind is ErrorKind.FAILSAFE
)


def error_code(code: int) -> ErrorCode | None:
    """The definition of ``code``, or None for a code this ground station does not know."""
    return ERROR_CODES.get(int(code))


def is_failsafe(code: int) -> bool:
    """True if ``code`` is a PB_FAILSAFE (the drone leaves the mission and lands)."""
    return int(code) in FAILSAFE_CODES


def error_text(code: int) -> str:
    """One line naming ``code`` for a person ("none" for 0)."""
    code = int(code)
    if code == 0:
        return "none"
    known = ERROR_CODES.get(code)
    if known is None:
        return (f"unknown code {code} (the drone runs a newer app than this ground station: "
                "install the ground station of the same release)")
    return known.text
