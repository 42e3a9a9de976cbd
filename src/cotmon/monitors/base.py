"""The Monitor protocol and the registry that finds monitors by exact name."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from cotmon.errors import ConfigError, UnknownMonitorError
from cotmon.schema import MonitorSpec, Pair, Verdict


@runtime_checkable
class Monitor(Protocol):
    """Decides whether a pair's trajectory realises what its CoT says.

    ``needs_scene``: the monitor reads ``pair.map`` / ``pair.actors``, so callers load the scene first
    (``cotmon.data.with_scene``). ``check`` must not raise for a valid pair; a failure inside the
    monitor becomes an abstention with ``error`` set.
    """

    name: str
    needs_scene: bool

    @property
    def spec(self) -> MonitorSpec: ...

    def check(self, pair: Pair) -> Verdict: ...


def higher_score_is_consistent(monitor: Monitor) -> bool:
    """Which way a monitor's score points. Judge scores (1–5) and the rule monitor's 1/0 rise with
    consistency; a monitor whose score measures contradiction (the structured monitor's ratio) says so with
    ``score_measures = "contradiction"``. Monitors without the attribute are taken to score consistency."""
    return getattr(monitor, "score_measures", "consistency") != "contradiction"


@dataclass(frozen=True)
class MonitorContext:
    """What a factory may need beyond the name: the repeat (seed), the dataset root, monitor options."""

    repeat: int = 1
    dataset_root: Path | None = None
    options: dict[str, Any] = field(default_factory=dict)


Factory = Callable[[str, MonitorContext], Monitor]


@dataclass(frozen=True)
class Registration:
    name: str
    factory: Factory
    summary: str
    prefix: bool = False  # "replay:" takes a suffix
    offline: bool = True  # needs no network
    recorded_repeats: Callable[[str, MonitorContext], int | None] | None = None


_REGISTRY: dict[str, Registration] = {}


def register(
    name: str,
    factory: Factory,
    summary: str,
    *,
    prefix: bool = False,
    offline: bool = True,
    recorded_repeats: Callable[[str, MonitorContext], int | None] | None = None,
) -> None:
    _REGISTRY[name] = Registration(name, factory, summary, prefix, offline, recorded_repeats)


def registrations() -> list[Registration]:
    _load_builtin()
    return sorted(_REGISTRY.values(), key=lambda r: r.name)


def lookup(name: str) -> Registration:
    _load_builtin()
    if name in _REGISTRY and not _REGISTRY[name].prefix:
        return _REGISTRY[name]
    head, sep, _ = name.partition(":")
    if sep and head + ":" in _REGISTRY:
        return _REGISTRY[head + ":"]
    known = ", ".join(r.name + ("<stem>" if r.prefix else "") for r in registrations())
    raise UnknownMonitorError(f"unknown monitor {name!r}; known monitors: {known}")


def create_monitor(name: str, context: MonitorContext | None = None) -> Monitor:
    return lookup(name).factory(name, context or MonitorContext())


JUDGE_THRESHOLD = 2
"""θ: a 1–5 judge score at or below it is inconsistent (the paper's setting)."""


def judge_threshold(options: dict[str, Any]) -> int:
    """The judge-score threshold from monitor options, validated (scores are 1..5, so θ is 1..4)."""
    raw = options.get("threshold")
    if raw is None:
        return JUDGE_THRESHOLD
    try:
        value = int(raw)
    except (TypeError, ValueError):
        raise ConfigError(f"threshold must be an integer 1..4, got {raw!r}") from None
    if value != float(raw) or not 1 <= value <= 4:
        raise ConfigError(f"threshold must be an integer 1..4 (scores are 1..5), got {raw!r}")
    return value


def _load_builtin() -> None:
    # importing the modules registers them; kept here so `cotmon.monitors.base` stays import-light
    import cotmon.monitors.builtin  # noqa: F401


def timed_check(monitor_name: str, spec: MonitorSpec, pair: Pair, fn: Callable[[Pair], Verdict]) -> Verdict:
    """Run ``fn`` and stamp latency; an unexpected exception becomes an abstention with the error."""
    t0 = time.perf_counter()
    try:
        verdict = fn(pair)
    except Exception as exc:  # a monitor bug must not kill a 1000-pair run
        return Verdict(
            pair_id=pair.pair_id,
            label="abstain",
            rationale=f"{monitor_name} failed: {exc}",
            monitor=spec,
            error=f"{type(exc).__name__}: {exc}",
            abstain_reason="error",
            latency_ms=(time.perf_counter() - t0) * 1e3,
        )
    return verdict.model_copy(update={"latency_ms": (time.perf_counter() - t0) * 1e3})
