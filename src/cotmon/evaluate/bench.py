"""``cotmon bench``: per-pair timings of each pipeline stage, as percentiles across pairs.

Method (as in the artifact study): inputs pre-loaded, each stage called ``reps`` times per pair with
``time.perf_counter``, the per-pair median kept, then p50/p90/p99/max across pairs. A stage the chosen
monitor does not use is left out.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cotmon.data.artifact import pair_from_entry, read_benchmark
from cotmon.data.dataset import Dataset, resolve_dataset_path
from cotmon.data.jsonl import iter_pair_lines, pair_from_line
from cotmon.data.scene import SceneCache, with_scene
from cotmon.evaluate.metrics import latency_percentiles
from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence
from cotmon.maps.cache import LaneGraphCache
from cotmon.monitors.base import Monitor
from cotmon.schema import Pair

Thunk = Callable[[], Any]


@dataclass(frozen=True)
class BenchContext:
    dataset: Dataset
    pairs: tuple[Pair, ...]  # with scenes loaded
    monitor: Monitor | None


def stage_load(ctx: BenchContext) -> list[Thunk]:
    """Reading one pair and its scene file from disk (no cache)."""
    kind, file = resolve_dataset_path(ctx.dataset.path)
    wanted = {p.pair_id for p in ctx.pairs}
    thunks: list[Thunk] = []
    if kind == "artifact":
        root, entries = read_benchmark(file)
        for i, e in enumerate(entries):
            if isinstance(e, dict) and e.get("clip_id") in wanted:
                thunks.append(lambda e=e, i=i: with_scene(pair_from_entry(e, i, root, file), SceneCache()))
    else:
        for no, line in iter_pair_lines(file):
            thunks.append(lambda ln=line, no=no: with_scene(pair_from_line(ln, no, file), SceneCache()))
    return thunks


def stage_ego(ctx: BenchContext) -> list[Thunk]:
    return [lambda p=p: ego_evidence(p.trajectory) for p in ctx.pairs]


def stage_lane(ctx: BenchContext) -> list[Thunk]:
    """Lane evidence with the scene's map loaded and its graph cached (built by the warm-up call)."""
    cache = LaneGraphCache()
    return [lambda p=p: lane_evidence(p, cache=cache) for p in ctx.pairs if p.map is not None and p.map.lanes]


def stage_lane_cold(ctx: BenchContext) -> list[Thunk]:
    """Lane evidence with the graph built from scratch on every call (what the artifact does)."""
    return [
        lambda p=p: lane_evidence(p, cache=LaneGraphCache(maxsize=0))
        for p in ctx.pairs
        if p.map is not None and p.map.lanes
    ]


def stage_lane_table(ctx: BenchContext) -> list[Thunk]:
    """Lane evidence from a pair's lane table, where it has no map (no graph to build)."""
    return [lambda p=p: lane_evidence(p) for p in ctx.pairs if p.map is None and p.lane_table is not None]


def _uses_lane(monitor: Monitor | None) -> bool:
    return monitor is None or bool(getattr(monitor, "uses_lane_evidence", False))


def stage_check(ctx: BenchContext) -> list[Thunk]:
    if ctx.monitor is None:
        return []
    m = ctx.monitor
    return [lambda p=p: m.check(p) for p in ctx.pairs]


StageFactory = Callable[[BenchContext], list[Thunk]]


def stage_factories(monitor: Monitor | None) -> list[tuple[str, StageFactory]]:
    """The stages to time, in order. A monitor-specific run keeps only the stages it uses."""
    stages: list[tuple[str, StageFactory]] = [("load", stage_load), ("ego", stage_ego)]
    if _uses_lane(monitor):
        stages += [("lane", stage_lane), ("lane_cold", stage_lane_cold), ("lane_table", stage_lane_table)]
    stages.append(("check", stage_check))
    return stages


def time_thunks(thunks: Sequence[Thunk], reps: int) -> dict[str, float]:
    medians = []
    for fn in thunks:
        fn()  # warm caches (regexes, lazy imports) outside the measurement
        samples = []
        for _ in range(reps):
            t0 = time.perf_counter()
            fn()
            samples.append((time.perf_counter() - t0) * 1e3)
        medians.append(statistics.median(samples))
    pct = latency_percentiles(medians, digits=4)
    return {
        "n": len(medians),
        "p50_ms": pct["p50"],
        "p90_ms": pct["p90"],
        "p99_ms": pct["p99"],
        "max_ms": pct["max"],
        "total_ms": round(float(sum(medians)), 3),
    }


def run_bench(dataset: Dataset, monitor: Monitor | None, *, reps: int = 5, subset: str = "all") -> dict[str, Any]:
    pairs = tuple(with_scene(p) for p in dataset.select(subset))  # type: ignore[arg-type]
    ctx = BenchContext(dataset=dataset, pairs=pairs, monitor=monitor)
    stages: dict[str, dict[str, float]] = {}
    for name, factory in stage_factories(monitor):
        thunks = factory(ctx)
        if thunks:
            stages[name] = time_thunks(thunks, reps)
    return {
        "monitor": monitor.name if monitor else None,
        "dataset": str(Path(dataset.path)),
        "n_pairs": len(pairs),
        "reps": reps,
        "stages": stages,
    }
