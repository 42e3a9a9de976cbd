"""The structured monitor: LLM-free, explainable, claim-by-claim."""

from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.monitor import StructuredMonitor

__all__ = ["StructuredConfig", "StructuredMonitor"]
