"""Judge backends for the LLM monitors: an OpenAI-compatible backend plus retries, cache and limits.

Public surface: ``JudgeConfig`` / ``PRESETS`` / ``resolve_judge_config`` (what to call), ``Judge`` (how to
call it), ``parse_reply`` (what counts as an answer), ``ResponseCache`` and ``judge_status``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

from cotmon.errors import ConfigError
from cotmon.judges.cache import ResponseCache, cache_key, default_cache_path
from cotmon.judges.config import (
    ENV_VARS,
    PRESETS,
    SEED_BASE,
    JudgeConfig,
    api_key_for,
    resolve_judge_config,
    seed_for_repeat,
)
from cotmon.judges.judge import Judge, JudgeCall, open_cache
from cotmon.judges.parse import Judgement, ReplyError, parse_reply
from cotmon.judges.retry import RetryPolicy

__all__ = [
    "ENV_VARS",
    "PRESETS",
    "SEED_BASE",
    "Judge",
    "JudgeCall",
    "JudgeConfig",
    "Judgement",
    "ReplyError",
    "ResponseCache",
    "RetryPolicy",
    "api_key_for",
    "cache_key",
    "default_cache_path",
    "judge_status",
    "open_cache",
    "parse_reply",
    "resolve_judge_config",
    "seed_for_repeat",
]


def judge_status(
    monitor_names: Sequence[str] = ("llm", "f-llm"),
    options: Mapping[str, Any] | None = None,
    env: Mapping[str, str] | None = None,
) -> str:
    """One or two lines for `cotmon demo` / `--help`: is an LLM judge usable, and if not, how to enable it.

    Makes no network call; "configured" means a preset is chosen (``options["judge"]`` or ``COTMON_JUDGE``)
    and its key, if it needs one, is set.
    """
    env = os.environ if env is None else env
    names = ", ".join(monitor_names) or "llm, f-llm"
    try:
        cfg = resolve_judge_config(options, env)
    except ConfigError:
        return (
            f"{names}: not enabled (no judge configured). Enable with --judge PRESET or COTMON_JUDGE; "
            f"presets: {', '.join(PRESETS)}. A local one: `make local-judge`, then --judge local "
            "(COTMON_LOCAL_JUDGE_URL or --base-url points at it). --dry-run writes the prompts without a judge."
        )
    where = cfg.base_url or "the OpenAI default endpoint"
    try:
        api_key_for(cfg, env)
    except ConfigError:
        return (
            f"{names}: judge {cfg.preset} ({cfg.model} at {where}) is chosen but ${cfg.api_key_env} is "
            "not set; export it or use --dry-run."
        )
    return f"{names}: available with judge {cfg.preset} ({cfg.model} at {where})."
