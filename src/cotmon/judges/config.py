"""Judge configuration: presets, environment overrides and option overrides resolved into one frozen object.

Precedence, lowest first: preset < ``COTMON_*`` environment < monitor options (the CLI flags). The API key
itself is never part of the configuration; only the *name* of the variable that holds it is, so a config
can be logged, hashed and written to ``run.json`` without leaking a secret.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

from cotmon.errors import ConfigError

__all__ = [
    "ENV_VARS",
    "PRESETS",
    "SEED_BASE",
    "JudgeConfig",
    "api_key_for",
    "resolve_judge_config",
    "seed_for_repeat",
]

SEED_BASE = 42
"""Repeat r is sampled with seed 42 + (r - 1), as the paper's matrix runner does."""


def seed_for_repeat(repeat: int) -> int:
    return SEED_BASE + (int(repeat) - 1)


@dataclass(frozen=True)
class JudgeConfig:
    """Everything needed to reach a judge and to key its cache. ``base_url`` None means the SDK default
    (``OPENAI_BASE_URL`` or api.openai.com). ``temperature`` None means the field is not sent (reasoning
    models reject it)."""

    preset: str
    model: str
    base_url: str | None
    api_key_env: str | None
    api_key_required: bool = True
    temperature: float | None = None
    top_p: float | None = None
    presence_penalty: float | None = None
    max_tokens: int | None = None
    reasoning_effort: str | None = None
    extra_body: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    json_mode: bool = True  # ask for response_format=json_object until the server says it cannot
    timeout_s: float = 120.0
    connect_timeout_s: float = 10.0
    max_retries: int = 4
    backoff_base_s: float = 1.0
    backoff_max_s: float = 60.0
    concurrency: int = 8

    def decoding(self, repeat: int) -> dict[str, Any]:
        """The sampling parameters sent with every request (and part of the cache key)."""
        params: dict[str, Any] = {"seed": seed_for_repeat(repeat)}
        for name in ("temperature", "top_p", "presence_penalty", "max_tokens", "reasoning_effort"):
            value = getattr(self, name)
            if value is not None:
                params[name] = value
        if self.extra_body:
            params["extra_body"] = _plain(self.extra_body)
        return params

    def public(self) -> dict[str, Any]:
        """What a verdict's ``monitor.judge`` records: enough to recreate the judge, never a key value."""
        return {
            "kind": "openai-compatible",
            "preset": self.preset,
            "model": self.model,
            "base_url": self.base_url,
            "api_key_env": self.api_key_env,
            "decoding": {k: v for k, v in self.decoding(1).items() if k != "seed"},
            "seed_base": SEED_BASE,
            "timeout_s": self.timeout_s,
            "max_retries": self.max_retries,
            "concurrency": self.concurrency,
        }


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _frozen(d: dict[str, Any]) -> Mapping[str, Any]:
    return MappingProxyType({k: _frozen(v) if isinstance(v, dict) else v for k, v in d.items()})


PRESETS: Mapping[str, JudgeConfig] = MappingProxyType(
    {
        "gpt-5.5": JudgeConfig(
            preset="gpt-5.5",
            model="gpt-5.5",
            base_url=None,
            api_key_env="OPENAI_API_KEY",
            reasoning_effort="high",
            timeout_s=300.0,
        ),
        "kimi-k2.5": JudgeConfig(
            preset="kimi-k2.5",
            model="kimi-k2.5",
            base_url="https://api.moonshot.ai/v1",
            api_key_env="MOONSHOT_API_KEY",
            temperature=0.0,
            timeout_s=600.0,
        ),
        "qwen3.5-4b": JudgeConfig(
            preset="qwen3.5-4b",
            model="RedHatAI/Qwen3.5-4B-FP8-dynamic",
            base_url="http://127.0.0.1:8000/v1",
            api_key_env="QWEN35_API_KEY",
            api_key_required=False,
            temperature=0.0,
            top_p=0.8,
            presence_penalty=1.5,
            extra_body=_frozen({"top_k": 20, "chat_template_kwargs": {"enable_thinking": True}}),
        ),
        "local": JudgeConfig(
            preset="local",
            model="gemma-3-270m",
            base_url="http://127.0.0.1:8080/v1",
            api_key_env=None,
            api_key_required=False,
            temperature=0.0,
            max_tokens=512,
            concurrency=1,
        ),
    }
)

# environment variable -> (config field, parser). Options use the field names (plus the aliases below).
ENV_VARS: Mapping[str, tuple[str, Any]] = MappingProxyType(
    {
        "COTMON_BASE_URL": ("base_url", str),
        "COTMON_MODEL": ("model", str),
        "COTMON_API_KEY_ENV": ("api_key_env", str),
        "COTMON_JUDGE_TIMEOUT_S": ("timeout_s", float),
        "COTMON_JUDGE_MAX_RETRIES": ("max_retries", int),
        "COTMON_JUDGE_BACKOFF_S": ("backoff_base_s", float),
        "COTMON_JUDGE_CONCURRENCY": ("concurrency", int),
        "COTMON_JUDGE_TEMPERATURE": ("temperature", float),
        "COTMON_JUDGE_MAX_TOKENS": ("max_tokens", int),
        "COTMON_JUDGE_REASONING_EFFORT": ("reasoning_effort", str),
        "COTMON_JUDGE_JSON_MODE": ("json_mode", lambda s: s.strip().lower() not in ("0", "false", "no", "off")),
    }
)
_OPTION_FIELDS = {
    "base_url": str,
    "model": str,
    "api_key_env": str,
    "timeout_s": float,
    "max_retries": int,
    "backoff_base_s": float,
    "backoff_max_s": float,
    "concurrency": int,
    "temperature": float,
    "max_tokens": int,
    "reasoning_effort": str,
    "json_mode": bool,
    "connect_timeout_s": float,
}


def _preset_name(options: Mapping[str, Any], env: Mapping[str, str]) -> str:
    name = options.get("judge") or env.get("COTMON_JUDGE")
    if not name:
        raise ConfigError(
            "no judge configured for an LLM monitor: pass --judge PRESET (or set COTMON_JUDGE); presets: "
            + ", ".join(PRESETS)
            + "; `local` is any OpenAI-compatible server given by --base-url"
        )
    if name not in PRESETS:
        raise ConfigError(f"unknown judge preset {name!r}; presets: {', '.join(PRESETS)}")
    return str(name)


def resolve_judge_config(options: Mapping[str, Any] | None = None, env: Mapping[str, str] | None = None) -> JudgeConfig:
    """The judge a monitor should use. Raises ConfigError naming the presets when none is chosen."""
    options = options or {}
    env = os.environ if env is None else env
    cfg = PRESETS[_preset_name(options, env)]
    updates: dict[str, Any] = {}
    if cfg.preset == "local" and env.get("COTMON_LOCAL_JUDGE_URL"):
        updates["base_url"] = env["COTMON_LOCAL_JUDGE_URL"]
    for var, (fld, parse) in ENV_VARS.items():
        raw = env.get(var)
        if raw not in (None, ""):
            try:
                updates[fld] = parse(raw)
            except ValueError as exc:
                raise ConfigError(f"{var}={raw!r} is not a valid {fld}: {exc}") from None
    for key, typ in _OPTION_FIELDS.items():
        value = options.get(key)
        if value is None:
            continue
        try:
            updates[key] = typ(value)
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"judge option {key}={value!r} is not a valid {typ.__name__}: {exc}") from None
    if "api_key_env" in updates:
        updates["api_key_required"] = True  # naming a key variable means the key is expected
    cfg = replace(cfg, **updates)
    if cfg.concurrency < 1:
        raise ConfigError(f"judge concurrency must be >= 1, got {cfg.concurrency}")
    if cfg.timeout_s <= 0:
        raise ConfigError(f"judge timeout must be > 0 s, got {cfg.timeout_s}")
    if cfg.max_retries < 0:
        raise ConfigError(f"max_retries must be >= 0, got {cfg.max_retries}")
    return cfg


def api_key_for(cfg: JudgeConfig, env: Mapping[str, str] | None = None) -> str:
    """The key value, read from the environment at call time (never stored in a config or a file)."""
    env = os.environ if env is None else env
    value = env.get(cfg.api_key_env) if cfg.api_key_env else None
    if value:
        return value
    if cfg.api_key_required:
        raise ConfigError(
            f"judge {cfg.preset!r} needs an API key in ${cfg.api_key_env}; set it, pick another --judge, "
            "or use --dry-run to write the prompts without calling a judge"
        )
    return "EMPTY"  # local servers accept any key; the SDK insists on a non-empty one
