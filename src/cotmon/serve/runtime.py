"""In-loop monitoring: check every planning cycle within a time budget, pick among resamples, never block.

``RuntimeMonitor`` is what a simulator or an on-car process embeds. It holds one scene's ``MapData``
object and puts that same object in every pair, so the lane-graph cache (keyed by the object) builds the
scene's graph once. Checks run on worker threads; the caller waits at most ``budget_ms`` and otherwise gets
an ``abstain`` verdict with reason ``timeout`` — the late result is discarded, the car is never held up.
A verdict is information for a log or for ``select``; nothing here raises an alarm or stops the car.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import threading
import time
from collections import OrderedDict
from collections.abc import Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from pathlib import Path
from typing import Any

import numpy as np

from cotmon.evaluate.runner import check_pair
from cotmon.monitors.base import Monitor, MonitorContext, create_monitor, higher_score_is_consistent
from cotmon.schema import Actor, MapData, Pair, Trajectory, Verdict
from cotmon.serve.models import Selection

__all__ = [
    "DEFAULT_BUDGET_MS",
    "BudgetRunner",
    "RuntimeMonitor",
    "SceneStore",
    "choose",
    "make_trajectory",
    "safe_check",
    "timeout_verdict",
]

DEFAULT_BUDGET_MS = 100.0
"""One 10 Hz planning cycle: a verdict that arrives later than the next plan is of no use in the loop."""

_LABEL_RANK = {"consistent": 2, "abstain": 1, "inconsistent": 0}


def timeout_verdict(monitor: Monitor, pair: Pair, budget_ms: float, elapsed_ms: float) -> Verdict:
    return Verdict(
        pair_id=pair.pair_id,
        label="abstain",
        abstain_reason="timeout",
        monitor=monitor.spec,
        latency_ms=elapsed_ms,
        rationale=f"{monitor.name} did not decide within the {budget_ms:g} ms budget; "
        "the check was abandoned and its late result is discarded",
    )


def safe_check(monitor: Monitor, pair: Pair) -> Verdict:
    """``check_pair`` (exactly what ``cotmon eval`` runs), with any escaping exception as an abstention:
    a runtime caller gets a verdict, never a traceback."""
    try:
        return check_pair(monitor, pair)
    except Exception as exc:
        return Verdict(
            pair_id=pair.pair_id,
            label="abstain",
            abstain_reason="error",
            monitor=monitor.spec,
            error=f"{type(exc).__name__}: {exc}",
            rationale=f"{monitor.name} could not check this pair: {exc}",
        )


class BudgetRunner:
    """Runs checks on a small thread pool and waits for each at most its budget.

    A monitor that hangs occupies a worker until it returns; later checks queue behind it and time out
    too, which is the point: the caller's loop keeps its rate whatever the monitor does.
    """

    def __init__(self, workers: int = 2, budget_ms: float | None = DEFAULT_BUDGET_MS) -> None:
        if budget_ms is not None and not (budget_ms > 0 and math.isfinite(budget_ms)):
            raise ValueError("budget_ms must be a positive number of milliseconds, or None for no limit")
        self.budget_ms = budget_ms
        self._pool = ThreadPoolExecutor(max_workers=max(1, workers), thread_name_prefix="cotmon-check")

    def submit(self, monitor: Monitor, pair: Pair) -> Future[Verdict]:
        return self._pool.submit(safe_check, monitor, pair)

    def run(self, monitor: Monitor, pair: Pair, budget_ms: float | None = None) -> Verdict:
        return self.run_many(monitor, [pair], budget_ms)[0]

    def run_many(self, monitor: Monitor, pairs: Sequence[Pair], budget_ms: float | None = None) -> list[Verdict]:
        """Check all pairs concurrently under one shared deadline (a cycle has one budget, not N)."""
        budget = self.budget_ms if budget_ms is None else budget_ms
        t0 = time.perf_counter()
        futures = [self.submit(monitor, p) for p in pairs]
        out = []
        for pair, fut in zip(pairs, futures, strict=True):
            remaining = None if budget is None else max(0.0, budget / 1e3 - (time.perf_counter() - t0))
            try:
                out.append(fut.result(timeout=remaining))
            except FutureTimeout:
                fut.cancel()  # frees the slot if it never started; a running check is left to finish
                out.append(timeout_verdict(monitor, pair, budget, (time.perf_counter() - t0) * 1e3))
        return out

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


def choose(verdicts: Sequence[Verdict], *, higher_is_consistent: bool = True) -> tuple[int, str]:
    """Index of the candidate to execute, and why.

    Order: consistent > abstain > inconsistent (a plan not known to be bad beats one known to be bad);
    within a label the more consistent score wins: the higher one for judge and rule scores, the lower one
    for a contradiction score such as the structured monitor's (``higher_is_consistent=False``; see
    ``monitors.base.higher_score_is_consistent``); no score ranks lowest; ties go to the later sample, as in
    the artifact's online monitor.
    """
    if not verdicts:
        raise ValueError("select needs at least one candidate")
    sign = 1.0 if higher_is_consistent else -1.0

    def key(i: int) -> tuple[int, float, int]:
        v = verdicts[i]
        score = sign * v.score if v.score is not None and math.isfinite(v.score) else -math.inf
        return (_LABEL_RANK[v.label], score, i)

    best = max(range(len(verdicts)), key=key)
    v = verdicts[best]
    score = "no score" if v.score is None else f"score {v.score:g}"
    reason = f"candidate {best + 1} of {len(verdicts)}: {v.label}, {score}"
    if v.label == "abstain":
        reason += f" ({v.abstain_reason})"
    order = "higher score" if higher_is_consistent else "lower contradiction score"
    return best, reason + f"; order: consistent > abstain > inconsistent, then {order}, ties to the later sample"


def make_trajectory(
    trajectory: Trajectory | Any,
    *,
    timestamps_us: Any = None,
    dt_s: float = 0.1,
    xy_world_m: Any = None,
    yaw0_world_rad: float | None = None,
) -> Trajectory:
    """A ``Trajectory`` from itself or from an (N, 2) rig-frame array plus timestamps (or a fixed ``dt_s``)."""
    if isinstance(trajectory, Trajectory):
        return trajectory
    xy = np.asarray(trajectory, dtype=np.float64)
    if timestamps_us is None:
        if not (dt_s > 0 and math.isfinite(dt_s)):
            raise ValueError("dt_s must be a positive number of seconds")
        timestamps_us = np.round(np.arange(len(xy)) * dt_s * 1e6).astype(np.int64)
    return Trajectory(timestamps_us=timestamps_us, xy_rig_m=xy, xy_world_m=xy_world_m, yaw0_world_rad=yaw0_world_rad)


class RuntimeMonitor:
    """Check each planning cycle's (CoT, trajectory) against one scene, within a time budget.

    ``monitor``: a registered name (``rule``, ``replay:<stem>`` with ``dataset_root``...) or a Monitor.
    ``map``/``actors``: the scene, kept as one object so per-scene caches hit; ``set_scene`` switches.
    ``budget_ms``: how long ``check``/``select`` may take (None: wait for the monitor, however long).
    """

    def __init__(
        self,
        monitor: str | Monitor = "rule",
        map: MapData | None = None,
        actors: Sequence[Actor] | None = None,
        *,
        context: MonitorContext | None = None,
        dataset_root: str | Path | None = None,
        budget_ms: float | None = DEFAULT_BUDGET_MS,
        workers: int = 2,
    ) -> None:
        if isinstance(monitor, str):
            if context is None:
                context = MonitorContext(dataset_root=Path(dataset_root) if dataset_root else None)
            monitor = create_monitor(monitor, context)
        self.monitor: Monitor = monitor
        self._runner = BudgetRunner(workers=workers, budget_ms=budget_ms)
        self._ids = itertools.count(1)
        self.map: MapData | None = None
        self.actors: tuple[Actor, ...] | None = None
        self.set_scene(map, actors)

    @property
    def budget_ms(self) -> float | None:
        return self._runner.budget_ms

    def set_scene(self, map: MapData | None, actors: Sequence[Actor] | None = None) -> None:
        """Use this scene for later checks (a new rollout or map tile)."""
        self.map = map
        self.actors = tuple(actors) if actors is not None else None

    def pair(self, cot: str, trajectory: Trajectory | Any, *, pair_id: str | None = None, **traj: Any) -> Pair:
        """The Pair a check sees: the cycle's CoT and plan on the current scene's map object."""
        return Pair(
            pair_id=pair_id or f"cycle-{next(self._ids)}",
            cot=cot,
            trajectory=make_trajectory(trajectory, **traj),
            map=self.map,
            actors=self.actors,
        )

    def check(
        self,
        cot: str,
        trajectory: Trajectory | Any,
        *,
        pair_id: str | None = None,
        budget_ms: float | None = None,
        timestamps_us: Any = None,
        dt_s: float = 0.1,
        xy_world_m: Any = None,
        yaw0_world_rad: float | None = None,
    ) -> Verdict:
        """Verdict on one cycle; ``abstain`` (reason ``timeout``) if the monitor misses the budget."""
        pair = self.pair(
            cot,
            trajectory,
            pair_id=pair_id,
            timestamps_us=timestamps_us,
            dt_s=dt_s,
            xy_world_m=xy_world_m,
            yaw0_world_rad=yaw0_world_rad,
        )
        return self.check_pair(pair, budget_ms=budget_ms)

    def check_pair(self, pair: Pair, *, budget_ms: float | None = None) -> Verdict:
        return self._runner.run(self.monitor, pair, budget_ms)

    def select(self, candidates: Sequence[Pair | tuple[str, Any]], *, budget_ms: float | None = None) -> Selection:
        """Pick the candidate to execute among N samples (CoT, trajectory) of one cycle; see ``choose``.

        All candidates are checked concurrently under one budget; a candidate still undecided at the
        deadline is an abstention (``timeout``). The result only orders candidates: it is never an alarm.
        """
        pairs = [c if isinstance(c, Pair) else self.pair(c[0], c[1]) for c in candidates]
        if not pairs:
            raise ValueError("select needs at least one candidate")
        verdicts = self._runner.run_many(self.monitor, pairs, budget_ms)
        index, reason = choose(verdicts, higher_is_consistent=higher_score_is_consistent(self.monitor))
        return Selection(index=index, verdict=verdicts[index], verdicts=tuple(verdicts), reason=reason)

    def close(self) -> None:
        self._runner.close()

    def __enter__(self) -> RuntimeMonitor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SceneStore:
    """Uploaded scenes by id: one MapData object per scene for the service's whole life (LRU-bounded).

    The id is a content hash, so uploading the same scene again returns the same id and the same object
    (and the lane-graph cache keeps hitting). Evicted scenes must be uploaded again.
    """

    def __init__(self, maxsize: int = 64) -> None:
        self.maxsize = maxsize
        self._items: OrderedDict[str, tuple[MapData, tuple[Actor, ...] | None]] = OrderedDict()
        self._lock = threading.Lock()

    @staticmethod
    def scene_id(map_data: MapData, actors: Sequence[Actor] | None) -> str:
        h = hashlib.sha256(map_data.model_dump_json().encode())
        h.update(b"|actors|")
        if actors is not None:
            for a in actors:
                h.update(a.model_dump_json().encode())
        return "scn-" + h.hexdigest()[:24]

    def put(self, map_data: MapData, actors: Sequence[Actor] | None = None) -> tuple[str, MapData, tuple | None]:
        sid = self.scene_id(map_data, actors)
        with self._lock:
            if sid in self._items:
                self._items.move_to_end(sid)
                return (sid, *self._items[sid])
            entry = (map_data, tuple(actors) if actors is not None else None)
            self._items[sid] = entry
            while len(self._items) > self.maxsize:
                self._items.popitem(last=False)
        return (sid, *entry)

    def get(self, sid: str) -> tuple[MapData, tuple[Actor, ...] | None] | None:
        with self._lock:
            entry = self._items.get(sid)
            if entry is not None:
                self._items.move_to_end(sid)
            return entry

    def delete(self, sid: str) -> bool:
        with self._lock:
            return self._items.pop(sid, None) is not None

    def __len__(self) -> int:
        return len(self._items)
