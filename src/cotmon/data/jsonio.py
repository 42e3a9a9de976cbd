"""JSON reading with errors that name the file. Big scene files go through orjson."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import orjson

from cotmon.errors import DataError


def read_json(path: Path, *, fast: bool = False) -> Any:
    """Parse a JSON file. ``fast`` uses orjson (no NaN literals); the default accepts NaN so that
    validation, not the parser, reports a NaN coordinate with its field name."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise DataError("file not found", file=str(path)) from None
    except OSError as exc:
        raise DataError(f"cannot read: {exc.strerror}", file=str(path)) from None
    try:
        return orjson.loads(raw) if fast else json.loads(raw)
    except (orjson.JSONDecodeError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataError(f"malformed JSON ({exc})", file=str(path)) from None


def json_objects(path: str | Path, key: str) -> Iterator[tuple[int, dict]]:
    """(line number, object) of a small JSON Lines file of objects that each carry a string ``key``; blank
    lines are skipped, and a bad line is a DataError naming the file, the line and the field."""
    for i, line in enumerate(Path(path).read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except ValueError as exc:
            raise DataError(f"not JSON ({exc})", file=str(path), entry=f"line {i}") from None
        if not isinstance(row, dict) or not isinstance(row.get(key), str):
            raise DataError(f"needs a string '{key}'", file=str(path), entry=f"line {i}", field=key)
        yield i, row


def dumps_line(obj: Any) -> bytes:
    """One JSON line (orjson; numpy arrays become lists)."""
    return orjson.dumps(obj, option=orjson.OPT_SERIALIZE_NUMPY) + b"\n"
