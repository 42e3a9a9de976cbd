"""Built-in monitors. Each import registers itself; add new monitors here (one line each)."""

from cotmon.monitors import replay  # noqa: F401
