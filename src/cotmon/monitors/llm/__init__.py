"""The ``llm`` and ``f-llm`` monitors: an OpenAI-compatible judge scores CoT–trajectory alignment."""

from cotmon.monitors.llm.dry_run import prompt_sizes, write_dry_run
from cotmon.monitors.llm.monitor import DEFAULT_THRESHOLD, LLMMonitor, LLMSettings, make_llm_monitor
from cotmon.monitors.llm.prompts import PROMPT_VERSION, build_messages

__all__ = [
    "DEFAULT_THRESHOLD",
    "PROMPT_VERSION",
    "LLMMonitor",
    "LLMSettings",
    "build_messages",
    "make_llm_monitor",
    "prompt_sizes",
    "write_dry_run",
]
