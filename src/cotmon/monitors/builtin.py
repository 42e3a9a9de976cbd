"""Built-in monitors. Each import registers itself; add new monitors here (one line each)."""

from cotmon.monitors import replay, rule  # noqa: F401
from cotmon.monitors.llm import monitor as llm_monitor  # noqa: F401
from cotmon.monitors.structured import monitor as structured_monitor  # noqa: F401
