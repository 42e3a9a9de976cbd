"""``summary.json``: per-run metrics, coverage, the representative (median-F1) run and aggregates."""

from __future__ import annotations

import statistics
from collections import defaultdict
from collections.abc import Sequence
from typing import Any

from cotmon.evaluate.metrics import bootstrap_f1_ci, confusion, percentile
from cotmon.evaluate.store import VerdictRecord
from cotmon.schema import Pair, RunStats, RunSummary


def representative_repeat(f1_by_repeat: dict[int, float]) -> int:
    """The median-F1 run; for an even count the lower middle; ties on that F1 go to the lowest repeat."""
    ordered = sorted(f1_by_repeat.items(), key=lambda kv: (kv[1], kv[0]))
    median_f1 = ordered[(len(ordered) - 1) // 2][1]
    return min(r for r, f in f1_by_repeat.items() if f == median_f1)


def run_stats(
    monitor: str, repeat: int, pairs: Sequence[Pair], records: dict[str, VerdictRecord]
) -> tuple[RunStats, list[str]]:
    labelled = [p for p in pairs if p.truth_inconsistent is not None]
    truth, flagged, missing = [], [], []
    abstained = errors = 0
    latencies = []
    for p in labelled:
        rec = records.get(p.pair_id)
        truth.append(bool(p.truth_inconsistent))
        if rec is None:
            missing.append(p.pair_id)
            flagged.append(False)
            continue
        flagged.append(rec.flagged)
        if rec.error:
            errors += 1
        elif rec.label == "abstain":
            abstained += 1
        if rec.latency_ms is not None:
            latencies.append(rec.latency_ms)
    c = confusion(truth, flagged)
    stats = RunStats(
        monitor=monitor,
        repeat=repeat,
        n=len(labelled),
        abstained=abstained,
        errors=errors,
        missing=len(missing),
        tp=c.tp,
        fp=c.fp,
        fn=c.fn,
        tn=c.tn,
        precision=round(c.precision, 4),
        recall=round(c.recall, 4),
        f1=round(c.f1, 4),
        f1_ci95=bootstrap_f1_ci(truth, flagged),
        accuracy=round(c.accuracy, 4),
        balanced_accuracy=round(c.balanced_accuracy, 4),
        kappa=round(c.kappa, 4),
        latency_ms={"p50": percentile(latencies, 50), "p99": percentile(latencies, 99)},
    )
    return stats, missing


def judge_stats(records: Sequence[VerdictRecord]) -> dict[str, Any] | None:
    calls = [r.evidence.get("judge") for r in records if isinstance(r.evidence.get("judge"), dict)]
    if not calls:
        return None
    lat = [c.get("latency_ms") for c in calls if not c.get("cached") and c.get("latency_ms") is not None]
    return {
        "requests": len(calls),
        "http_calls": sum(int(c.get("calls") or 0) for c in calls),
        "cache_hits": sum(1 for c in calls if c.get("cached")),
        "prompt_tokens": sum(int(c.get("prompt_tokens") or 0) for c in calls),
        "completion_tokens": sum(int(c.get("completion_tokens") or 0) for c in calls),
        "latency_ms": {"p50": percentile(lat, 50), "p90": percentile(lat, 90), "p99": percentile(lat, 99)},
        "model": calls[0].get("model"),
        "preset": calls[0].get("preset"),
    }


def build_summary(
    dataset: str,
    subset: str,
    pairs: Sequence[Pair],
    records: Sequence[VerdictRecord],
    *,
    skipped_invalid: Sequence[dict] = (),
    run_order: Sequence[tuple[str, int]] = (),
) -> RunSummary:
    by_run: dict[tuple[str, int], dict[str, VerdictRecord]] = defaultdict(dict)
    for rec in records:
        by_run[(rec.monitor, rec.repeat)][rec.pair_id] = rec
    # the runs asked for (a verdict file may also hold other monitors' lines); all of them if unspecified
    keys = list(dict.fromkeys(run_order)) if run_order else sorted(by_run)
    runs, missing_map = [], {}
    for monitor, repeat in keys:
        stats, missing = run_stats(monitor, repeat, pairs, by_run.get((monitor, repeat), {}))
        runs.append(stats)
        if missing:
            missing_map[f"{monitor}#{repeat}"] = missing
    representative, aggregate = {}, {}
    for monitor in dict.fromkeys(r.monitor for r in runs):
        mine = [r for r in runs if r.monitor == monitor]
        f1s = {r.repeat: r.f1 for r in mine}
        rep = representative_repeat(f1s)
        representative[monitor] = {"repeat": rep, "f1": f1s[rep]}
        values = list(f1s.values())
        agg: dict[str, Any] = {
            "n_runs": len(values),
            "f1_mean": round(statistics.fmean(values), 4),
            "f1_sd": round(statistics.stdev(values), 4) if len(values) > 1 else 0.0,
            "f1_min": min(values),
            "f1_max": max(values),
        }
        js = judge_stats([rec for rec in records if rec.monitor == monitor])
        if js:
            agg["judge"] = js
        aggregate[monitor] = agg
    return RunSummary(
        dataset=dataset,
        subset=subset,
        n_pairs=len(pairs),
        runs=tuple(runs),
        representative=representative,
        aggregate=aggregate,
        missing=missing_map,
        skipped_invalid=list(skipped_invalid),
    )
