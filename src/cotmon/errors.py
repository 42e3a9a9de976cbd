"""One exception tree for everything cotmon raises on purpose.

Callers catch ``CotmonError`` for "the input or configuration is wrong"; anything else is a bug.
"""

from __future__ import annotations

__all__ = ["ConfigError", "CotmonError", "DataError", "JudgeError", "MapError", "UnknownMonitorError"]


class CotmonError(Exception):
    """Base of every error cotmon raises deliberately."""


class DataError(CotmonError, ValueError):
    """Bad input data. Names the file, the entry and the field so a person can find it."""

    def __init__(
        self, message: str, *, file: str | None = None, entry: str | None = None, field: str | None = None
    ) -> None:
        self.file = file
        self.entry = entry
        self.field = field
        self.reason = message
        where = []
        if file:
            where.append(f"file {file}")
        if entry:
            where.append(f"entry {entry}")
        if field:
            where.append(f"field {field}")
        prefix = ", ".join(where)
        super().__init__(f"{prefix}: {message}" if prefix else message)


class MapError(DataError):
    """Malformed map geometry (names the file and the element)."""


class ConfigError(CotmonError, ValueError):
    """A monitor, judge or command was configured inconsistently."""


class UnknownMonitorError(ConfigError, KeyError):
    """A monitor name that is not registered; the message lists the known ones."""

    def __str__(self) -> str:  # KeyError would repr() the message
        return str(self.args[0])


class JudgeError(CotmonError):
    """A judge call failed or its reply could not be used as a verdict."""
