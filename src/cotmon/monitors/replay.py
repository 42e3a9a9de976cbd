"""``replay:<stem>``: the paper's recorded judge outputs, one repeat per recorded run file.

Score <= threshold (θ = 2) is inconsistent, as in the paper; the rationale is the recorded justification.
"""

from __future__ import annotations

from dataclasses import dataclass

from cotmon.data.results import RecordedJudgement, load_recorded_run, recorded_runs, recorded_stems
from cotmon.errors import ConfigError
from cotmon.monitors.base import JUDGE_THRESHOLD, MonitorContext, judge_threshold, register, timed_check
from cotmon.schema import MonitorSpec, Pair, Verdict

DEFAULT_THRESHOLD = JUDGE_THRESHOLD


@dataclass(frozen=True)
class ReplayMonitor:
    stem: str
    repeat: int
    file: str
    table: dict[str, RecordedJudgement]
    threshold: int = DEFAULT_THRESHOLD
    needs_scene: bool = False

    @property
    def name(self) -> str:
        return f"replay:{self.stem}"

    @property
    def spec(self) -> MonitorSpec:
        return MonitorSpec(
            name=self.name,
            config={"threshold": self.threshold, "repeat": self.repeat, "file": self.file},
            judge={"kind": "recorded", "stem": self.stem},
        )

    def check(self, pair: Pair) -> Verdict:
        return timed_check(self.name, self.spec, pair, self._decide)

    def _decide(self, pair: Pair) -> Verdict:
        rec = self.table.get(pair.pair_id)
        if rec is None:
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                monitor=self.spec,
                abstain_reason="not_recorded",
                rationale=f"run {self.repeat} of {self.stem} has no recorded judgement for this pair",
            )
        if rec.score is None:
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                monitor=self.spec,
                abstain_reason="error",
                error=rec.error or "no score",
                rationale=f"the recorded judgement is unusable: {rec.error}",
            )
        label = "inconsistent" if rec.score <= self.threshold else "consistent"
        return Verdict(
            pair_id=pair.pair_id,
            label=label,
            score=float(rec.score),
            monitor=self.spec,
            rationale=rec.justification or f"recorded score {rec.score}",
            evidence={"recorded_score": rec.score, "trajectory_frame": rec.record.get("trajectory_frame")},
        )


def _stem(name: str) -> str:
    stem = name.partition(":")[2]
    if not stem:
        raise ConfigError("replay needs a recorded run stem, e.g. replay:gpt.f_llm_map_graph")
    return stem


def _require_root(name: str, ctx: MonitorContext):
    if ctx.dataset_root is None:
        raise ConfigError(f"{name} replays recorded files of an artifact dataset; this dataset has none")
    return ctx.dataset_root


def make_replay(name: str, ctx: MonitorContext) -> ReplayMonitor:
    stem = _stem(name)
    root = _require_root(name, ctx)
    runs = dict(recorded_runs(root, stem))
    if not runs:
        known = ", ".join(recorded_stems(root)) or "none"
        raise ConfigError(f"no recorded runs named {stem!r} under {root}; recorded: {known}")
    if ctx.repeat not in runs:
        raise ConfigError(f"{stem} has recorded runs {sorted(runs)}, not repeat {ctx.repeat}")
    threshold = judge_threshold(ctx.options)
    return ReplayMonitor(stem, ctx.repeat, str(runs[ctx.repeat]), load_recorded_run(runs[ctx.repeat]), threshold)


def count_recorded(name: str, ctx: MonitorContext) -> int | None:
    if ctx.dataset_root is None:
        return None
    return len(recorded_runs(ctx.dataset_root, _stem(name))) or None


register(
    "replay:",
    make_replay,
    "the paper's recorded judge outputs (one repeat per run file)",
    prefix=True,
    recorded_repeats=count_recorded,
)
