"""Runtime monitoring: the in-loop ``RuntimeMonitor`` and the HTTP service (``create_app``).

Exports are lazy so that ``import cotmon`` and ``RuntimeMonitor`` never pull in FastAPI; only
``create_app`` needs the ``serve`` extra.
"""

from __future__ import annotations

from typing import Any

__all__ = ["RuntimeMonitor", "SceneStore", "Selection", "create_app"]


def __getattr__(name: str) -> Any:
    if name in ("RuntimeMonitor", "SceneStore", "Selection"):
        from cotmon.serve import runtime

        return getattr(runtime, name)
    if name == "create_app":
        from cotmon.serve.app import create_app

        return create_app
    raise AttributeError(f"module 'cotmon.serve' has no attribute {name!r}")
