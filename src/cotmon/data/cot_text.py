"""Chain-of-thought normalisation: stringified Python lists and real lists become one plain string."""

from __future__ import annotations

import ast
from typing import Any


def normalise_cot(raw: Any) -> str:
    """Flatten a CoT given as a string, a list of strings, or a string holding a Python list literal.

    The literal is parsed with ``ast.literal_eval`` (literals only, never code); text that merely looks
    like a list but does not parse is kept as written. List items are joined with a space.
    """
    if isinstance(raw, str):
        text = raw.strip()
        if text.startswith("[") and text.endswith("]"):
            try:
                parsed = ast.literal_eval(text)
            except (ValueError, SyntaxError, MemoryError, RecursionError):
                parsed = None
            if isinstance(parsed, list | tuple) and all(isinstance(p, str) for p in parsed):
                return _join(parsed)
        return " ".join(text.split())
    if isinstance(raw, list | tuple):
        if not all(isinstance(p, str) for p in raw):
            raise TypeError("every item of a chain-of-thought list must be a string")
        return _join(raw)
    raise TypeError(f"a chain-of-thought must be a string or a list of strings, not {type(raw).__name__}")


def _join(parts: list[str] | tuple[str, ...]) -> str:
    return " ".join(" ".join(p.split()) for p in parts if p.strip())
