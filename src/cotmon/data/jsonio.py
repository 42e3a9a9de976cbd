"""JSON reading with errors that name the file. Big scene files go through orjson."""

from __future__ import annotations

import json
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


def dumps_line(obj: Any) -> bytes:
    """One JSON line (orjson; numpy arrays become lists)."""
    return orjson.dumps(obj, option=orjson.OPT_SERIALIZE_NUMPY) + b"\n"
