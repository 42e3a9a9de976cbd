"""RuntimeMonitor in process: budget and timeouts, one map object per scene, best-of-N selection."""

from __future__ import annotations

import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from cotmon.schema import Lane, MapData, MonitorSpec, Pair, Trajectory, Verdict
from cotmon.serve.runtime import RuntimeMonitor, SceneStore, choose


class SleepyMonitor:
    """Answers ``consistent`` after ``delay_s``; records every pair it saw."""

    name = "sleepy"
    needs_scene = False

    def __init__(self, delay_s: float = 0.0) -> None:
        self.delay_s = delay_s
        self.seen: list[Pair] = []
        self.finished = threading.Event()

    @property
    def spec(self) -> MonitorSpec:
        return MonitorSpec(name=self.name)

    def check(self, pair: Pair) -> Verdict:
        self.seen.append(pair)
        time.sleep(self.delay_s)
        self.finished.set()
        return Verdict(pair_id=pair.pair_id, label="consistent", score=1.0, rationale="slept", monitor=self.spec)


class LaneMonitor(SleepyMonitor):
    """Computes lane evidence, the per-scene cached step a real scene monitor pays for."""

    name = "lane-probe"
    needs_scene = True

    def __init__(self, cache) -> None:
        super().__init__()
        self.cache = cache

    def check(self, pair: Pair) -> Verdict:
        from cotmon.evidence.lane import lane_evidence

        ev = lane_evidence(pair, cache=self.cache)
        return Verdict(
            pair_id=pair.pair_id, label="consistent", rationale=f"lane available: {ev.available}", monitor=self.spec
        )


def straight(n: int = 65, speed_mps: float = 10.0) -> np.ndarray:
    t = np.arange(n) * 0.1
    return np.column_stack([speed_mps * t, np.zeros(n)])


def straight_road() -> MapData:
    xs = np.linspace(-20, 120, 30)
    return MapData(
        frame="rig",
        lanes=(
            Lane(id="ego", center=np.column_stack([xs, np.zeros_like(xs)])),
            Lane(id="left", center=np.column_stack([xs, np.full_like(xs, 3.5)])),
        ),
    )


def test_check_takes_an_array_and_dt_and_the_rule_monitor_decides():
    with RuntimeMonitor("rule") as rt:
        v = rt.check("Keep lane and maintain speed.", straight(), dt_s=0.1)
    assert v.label == "consistent" and v.monitor.name == "rule"
    assert v.pair_id.startswith("cycle-") and v.rationale


def test_a_monitor_that_misses_the_budget_abstains_with_timeout_and_does_not_block():
    slow = SleepyMonitor(delay_s=4.0)
    with RuntimeMonitor(slow, budget_ms=50) as rt:
        t0 = time.perf_counter()
        v = rt.check("Keep lane.", straight())
        waited_s = time.perf_counter() - t0
    assert v.label == "abstain" and v.abstain_reason == "timeout"
    assert "50 ms" in v.rationale
    assert waited_s < 2.0  # the caller got its answer long before the monitor's 4 s (loose for busy machines)
    assert not slow.finished.is_set()


def test_every_check_of_a_scene_uses_the_same_map_object_so_its_lane_graph_is_built_once():
    from cotmon.maps.cache import LaneGraphCache

    cache = LaneGraphCache()
    probe = LaneMonitor(cache)
    road = straight_road()
    with RuntimeMonitor(probe, map=road, budget_ms=None) as rt:
        verdicts = [rt.check("Keep lane.", straight(speed_mps=s)) for s in (5.0, 8.0, 10.0, 12.0)]
    assert all(v.label == "consistent" for v in verdicts), [v.rationale for v in verdicts]
    assert "lane available: True" in verdicts[0].rationale
    assert cache.misses == 1 and cache.hits == 3


def test_set_scene_switches_the_map_for_later_checks():
    seen = SleepyMonitor()
    a, b = straight_road(), straight_road()
    with RuntimeMonitor(seen, map=a, budget_ms=None) as rt:
        rt.check("Keep lane.", straight())
        rt.set_scene(b)
        rt.check("Keep lane.", straight())
    assert seen.seen[0].map is a and seen.seen[1].map is b


def _verdict(label: str, score: float | None, reason: str | None = None) -> Verdict:
    return Verdict(
        pair_id="p", label=label, score=score, rationale="x", monitor=MonitorSpec(name="m"), abstain_reason=reason
    )


def test_choose_prefers_consistent_then_abstain_then_inconsistent_then_score_and_ties_go_later():
    assert choose([_verdict("inconsistent", 2.0), _verdict("consistent", 3.0), _verdict("consistent", 5.0)])[0] == 2
    assert choose([_verdict("consistent", 5.0), _verdict("consistent", 5.0)])[0] == 1
    assert choose([_verdict("consistent", 4.0), _verdict("consistent", 3.0)])[0] == 0
    assert choose([_verdict("inconsistent", 2.0), _verdict("abstain", None, "timeout")])[0] == 1
    assert choose([_verdict("abstain", None, "error"), _verdict("inconsistent", 1.0)])[0] == 0
    with pytest.raises(ValueError):
        choose([])


def test_choose_reads_a_contradiction_score_the_other_way():
    # the structured monitor's score rises with contradiction: the least contradicted candidate wins
    assert choose([_verdict("consistent", 0.03), _verdict("consistent", 0.05)], higher_is_consistent=False)[0] == 0
    assert choose([_verdict("inconsistent", 5.0), _verdict("inconsistent", 2.0)], higher_is_consistent=False)[0] == 1
    assert choose([_verdict("inconsistent", 0.5), _verdict("consistent", 0.9)], higher_is_consistent=False)[0] == 1
    assert "lower contradiction score" in choose([_verdict("consistent", 0.1)], higher_is_consistent=False)[1]


def test_structured_select_prefers_the_least_contradicted_candidate():
    cots = ["Stop at the stop line.", "Slow down for the crossing.", "Turn left at the intersection."]
    with RuntimeMonitor("structured", budget_ms=None) as rt:
        pairs = [rt.pair(c, straight(), pair_id=f"c{i}") for i, c in enumerate(cots)]
        scores = [rt.check_pair(p).score for p in pairs]
        sel = rt.select(pairs)
    assert all(v.label == "inconsistent" for v in sel.verdicts)  # a steady straight plan does none of them
    assert len(set(scores)) > 1  # the candidates differ, so the order matters
    assert sel.verdict.score == min(scores) and sel.index == scores.index(min(scores))


def test_select_checks_every_candidate_under_one_budget_and_picks_the_consistent_one():
    with RuntimeMonitor("rule") as rt:
        keep = rt.pair("Keep lane and maintain speed.", straight(), pair_id="keep")
        turn = rt.pair("Turn left at the intersection.", straight(), pair_id="turn")
        sel = rt.select([turn, keep])
        verdict_turn = rt.check_pair(turn)
    assert verdict_turn.label == "inconsistent"  # a straight plan does not turn
    assert [v.pair_id for v in sel.verdicts] == ["turn", "keep"]
    assert sel.verdicts[1].label == "consistent" and sel.index == 1 and sel.verdict.pair_id == "keep"
    assert "candidate 2 of 2" in sel.reason


def test_select_with_a_slow_monitor_returns_within_the_budget():
    with RuntimeMonitor(SleepyMonitor(delay_s=4.0), budget_ms=50, workers=3) as rt:
        t0 = time.perf_counter()
        sel = rt.select([("Keep lane.", straight()), ("Keep lane.", straight())])
        assert time.perf_counter() - t0 < 2.0  # not the monitor's 4 s
    assert all(v.abstain_reason == "timeout" for v in sel.verdicts) and sel.index == 1


def test_trajectory_objects_pass_through_and_bad_arrays_fail_as_value_errors():
    traj = Trajectory(timestamps_us=[0, 100_000, 200_000], xy_rig_m=[[0, 0], [1, 0], [2, 0]])
    seen = SleepyMonitor()
    with RuntimeMonitor(seen, budget_ms=None) as rt:
        rt.check("Keep lane.", traj)
        assert seen.seen[0].trajectory is traj
        with pytest.raises(ValueError):
            rt.check("Keep lane.", np.zeros((5, 3)))


def test_scene_store_gives_the_same_id_and_object_for_the_same_scene():
    store = SceneStore(maxsize=2)
    sid, first, _ = store.put(straight_road())
    sid2, second, _ = store.put(straight_road())
    assert sid == sid2 and second is first
    store.put(MapData(frame="rig"))
    store.put(MapData(frame="world"))
    assert store.get(sid) is None  # evicted: least recently used


def test_import_cotmon_stays_light_and_runtime_monitor_is_exported_lazily():
    code = (
        "import sys, cotmon; assert 'cotmon.serve.runtime' not in sys.modules; "
        "assert 'fastapi' not in sys.modules; rm = cotmon.RuntimeMonitor; "
        "assert rm.__name__ == 'RuntimeMonitor'; assert 'fastapi' not in sys.modules"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
