"""``llm`` and ``f-llm``: an LLM judge scores 1–5 how well the trajectory realises the CoT (θ = 2).

``llm`` shows the judge ego-frame evidence (paper §IV-B2); ``f-llm`` adds lane-relative evidence
(§IV-B3). score ≤ threshold → inconsistent. A judge failure or an unusable reply is an abstention with
``abstain_reason="error"``, never a verdict. ``dry_run`` builds the exact prompt and calls nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from cotmon.errors import ConfigError, CotmonError, MapError
from cotmon.evidence.ego import ego_evidence
from cotmon.judges import Judge, JudgeConfig, default_cache_path, open_cache, resolve_judge_config
from cotmon.judges.cache import CACHE_FILE
from cotmon.monitors.base import JUDGE_THRESHOLD, MonitorContext, judge_threshold, register, timed_check
from cotmon.monitors.llm.prompts import PROMPT_VERSION, Variant, build_messages, prompt_chars, prompt_sha256
from cotmon.schema import MonitorSpec, Pair, Verdict

__all__ = ["DEFAULT_THRESHOLD", "LLMMonitor", "LLMSettings", "make_llm_monitor"]

DEFAULT_THRESHOLD = JUDGE_THRESHOLD


@dataclass(frozen=True)
class LLMSettings:
    variant: Variant
    repeat: int = 1
    threshold: int = DEFAULT_THRESHOLD
    ego_compat: Literal["rig", "paper"] = "rig"
    lane_preset: Literal["default", "paper"] = "default"
    dry_run: bool = False

    def public(self) -> dict[str, Any]:
        return {
            "variant": self.variant,
            "repeat": self.repeat,
            "threshold": self.threshold,
            "ego_compat": self.ego_compat,
            "lane_preset": self.lane_preset,
            "prompt": PROMPT_VERSION,
            "dry_run": self.dry_run,
        }


class LLMMonitor:
    """One (variant, repeat) over one judge. Thread-safe: ``check`` keeps no per-pair state."""

    def __init__(self, settings: LLMSettings, judge_cfg: JudgeConfig | None, judge: Judge | None) -> None:
        if judge is None and not settings.dry_run:
            raise ConfigError("an LLM monitor needs a judge unless dry_run is set")
        self.settings = settings
        self.judge_cfg = judge_cfg
        self.judge = judge
        self.name = settings.variant
        self.needs_scene = settings.variant == "f-llm"

    @property
    def spec(self) -> MonitorSpec:
        judge = self.judge_cfg.public() if self.judge_cfg is not None else None
        if judge is not None and self.judge is not None:
            judge["base_url"] = self.judge.base_url
        return MonitorSpec(name=self.name, config=self.settings.public(), judge=judge)

    def check(self, pair: Pair) -> Verdict:
        return timed_check(self.name, self.spec, pair, self._decide)

    def evidence_of(self, pair: Pair) -> tuple[list[dict[str, str]], dict[str, Any]]:
        """The messages for ``pair`` and the evidence facts a verdict records beside them."""
        ego = ego_evidence(pair.trajectory, compat=self.settings.ego_compat)
        facts: dict[str, Any] = {"variant": self.name, "ego_frame": ego.frame, "ego_summary": ego.summary}
        if self.settings.variant == "llm":
            return build_messages("llm", pair.cot, ego), facts
        from cotmon.evidence.lane import lane_evidence  # f-llm only; keeps `llm` free of map code

        lane, missing = None, None
        try:
            lane = lane_evidence(pair, preset=self.settings.lane_preset)
        except MapError as exc:
            missing = f"the map could not be used: {exc}"
        facts["lane"] = {
            "preset": self.settings.lane_preset,
            "available": bool(lane is not None and lane.available),
            "reason": missing or (lane.reason if lane is not None else None),
            "trustworthy": bool(lane is not None and lane.trustworthy),
            "summary": lane.summary if lane is not None else {},
            "quality": lane.quality if lane is not None else {},
        }
        return build_messages("f-llm", pair.cot, ego, lane, missing), facts

    def _decide(self, pair: Pair) -> Verdict:
        messages, facts = self.evidence_of(pair)
        facts |= {"prompt_sha256": prompt_sha256(messages), "prompt_chars": prompt_chars(messages)}
        if self.settings.dry_run or self.judge is None:
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                abstain_reason="dry_run",
                monitor=self.spec,
                rationale=f"dry run: the {self.name} prompt was built ({facts['prompt_chars']} characters), "
                "no judge was called",
                evidence={**facts, "prompt": messages},
            )
        call = self.judge.ask(messages, repeat=self.settings.repeat)
        facts |= {
            "raw_reply": call.text,
            "usage": {"prompt_tokens": call.prompt_tokens, "completion_tokens": call.completion_tokens},
            "latency_ms": round(call.latency_ms, 1),
            "judge": call.facts(),
        }
        if call.judgement is None:
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                abstain_reason="error",
                monitor=self.spec,
                error=call.error or "no judgement",
                rationale=f"the judge gave no usable answer: {call.error}",
                evidence=facts,
            )
        score = call.judgement.score
        label = "inconsistent" if score <= self.settings.threshold else "consistent"
        return Verdict(
            pair_id=pair.pair_id,
            label=label,
            score=float(score),
            monitor=self.spec,
            rationale=call.judgement.justification,
            evidence=facts,
        )


def _choice(options: dict[str, Any], key: str, allowed: tuple[str, ...], default: str) -> str:
    value = options.get(key)
    value = default if value is None else str(value)
    if value not in allowed:
        raise ConfigError(f"option {key}={value!r}; expected one of {', '.join(allowed)}")
    return value


def _cache_for(options: dict[str, Any]):
    if options.get("no_cache"):
        return None
    path = options.get("cache")
    if path is None:
        return open_cache(default_cache_path())
    p = Path(str(path)).expanduser()
    return open_cache(p / CACHE_FILE if p.is_dir() or not p.suffix else p)


def make_llm_monitor(name: str, ctx: MonitorContext) -> LLMMonitor:
    """Registry factory for ``llm`` and ``f-llm`` (option keys: see the package README / report)."""
    if name not in ("llm", "f-llm"):
        raise ConfigError(f"make_llm_monitor builds llm or f-llm, not {name!r}")
    opts = dict(ctx.options)
    settings = LLMSettings(
        variant=name,  # type: ignore[arg-type]
        repeat=int(ctx.repeat),
        threshold=judge_threshold(opts),
        ego_compat=_choice(opts, "ego_compat", ("rig", "paper"), "rig"),  # type: ignore[arg-type]
        lane_preset=_choice(opts, "lane_preset", ("default", "paper"), "default"),  # type: ignore[arg-type]
        dry_run=bool(opts.get("dry_run")),
    )
    if settings.dry_run:
        try:
            cfg: JudgeConfig | None = resolve_judge_config(opts)
        except CotmonError:
            cfg = None  # a dry run needs no judge; the prompt does not depend on it
        return LLMMonitor(settings, cfg, None)
    cfg = resolve_judge_config(opts)
    return LLMMonitor(settings, cfg, Judge(cfg, cache=_cache_for(opts)))


register("llm", make_llm_monitor, "LLM judge over the CoT and ego-frame evidence, 1–5 score, θ = 2", offline=False)
register("f-llm", make_llm_monitor, "LLM judge over the CoT, lane-relative and ego evidence, θ = 2", offline=False)
