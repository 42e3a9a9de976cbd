"""Built-in monitors. Each import registers itself; add new monitors here (one line each)."""

import cotmon.monitors.rule  # noqa: F401
import cotmon.monitors.structured.monitor  # noqa: F401
from cotmon.monitors import replay  # noqa: F401
