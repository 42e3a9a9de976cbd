"""The structured monitor on the synthetic demo scenes (labelled by construction) and on the dev split."""

import numpy as np
import pytest

from cotmon.data import with_scene
from cotmon.demo import demo_pairs
from cotmon.evaluate.metrics import bootstrap_f1_ci, confusion
from cotmon.evaluate.validity import mirror_cot, mirrored_detection, vacuity
from cotmon.monitors import create_monitor
from cotmon.schema import Pair


@pytest.fixture(scope="module")
def monitor():
    return create_monitor("structured")


def by_id(pairs, suffix) -> Pair:
    return next(p for p in pairs if p.pair_id.endswith(suffix))


def test_every_demo_pair_is_decided_as_constructed(monitor):
    pairs = demo_pairs()
    wrong = [p.pair_id for p in pairs if (monitor.check(p).label == "inconsistent") == p.labels.consistent]
    assert wrong == []


def test_rationale_names_the_claim_and_the_observation(monitor):
    v = monitor.check(by_id(demo_pairs(), "nudge-left-mismatch2"))  # "change lane left" on a nudge
    assert v.label == "inconsistent"
    assert "lane change left" in v.rationale and "comes back" in v.rationale and "a nudge" in v.rationale
    assert any(not f.passed for f in v.findings) and all(f.claim and f.expected and f.observed for f in v.findings)


def test_nudge_rules_out_nothing_happening_and_a_full_lane_change(monitor):
    pairs = demo_pairs()
    keep = by_id(pairs, "keep-lane-match1")
    change = by_id(pairs, "lane-change-left-match1")
    nudge_cot = "Nudge left to give the parked car more room."
    assert monitor.check(keep.model_copy(update={"cot": nudge_cot})).label == "inconsistent"
    assert monitor.check(change.model_copy(update={"cot": nudge_cot})).label == "inconsistent"
    assert monitor.check(by_id(pairs, "nudge-left-match1").model_copy(update={"cot": nudge_cot})).label == "consistent"


def test_keep_lane_rules_out_lane_changes_and_turns(monitor):
    pairs = demo_pairs()
    cot = "Keep lane since the road ahead is clear."
    for motion in ("lane-change-left-match1", "lane-change-right-match1", "turn-left-match1", "turn-right-match1"):
        assert monitor.check(by_id(pairs, motion).model_copy(update={"cot": cot})).label == "inconsistent", motion
    assert monitor.check(by_id(pairs, "curve-keep-lane-match1").model_copy(update={"cot": cot})).label == "consistent"


def test_curve_following_is_not_a_lane_change_without_a_map(monitor):
    curve = by_id(demo_pairs(), "curve-keep-lane-match1").model_copy(update={"map": None, "actors": None})
    v = monitor.check(curve)
    assert v.label == "consistent" and "virtual lane" in v.rationale
    assert abs(v.evidence["facts"]["lateral_final_m"]) < 1.0  # raw ego-frame y is tens of metres


def test_no_checkable_claim_abstains_with_a_reason(monitor):
    p = by_id(demo_pairs(), "keep-lane-match1").model_copy(update={"cot": "Adjust speed due to the traffic ahead."})
    v = monitor.check(p)
    assert v.label == "abstain" and v.abstain_reason == "no_claim"


def test_score_orders_contradictions(monitor):
    pairs = demo_pairs()
    scores = [(monitor.check(p).score, p.labels.consistent) for p in pairs]
    worst_consistent = max(s for s, ok in scores if ok)
    assert worst_consistent < 1.0 <= min(s for s, ok in scores if not ok)


def test_mirrored_cots_are_flagged_and_no_demo_cot_is_vacuous(monitor):
    pairs = demo_pairs()
    result = mirrored_detection(monitor, pairs)
    assert result.n >= 5 and result.rate == 1.0
    assert mirror_cot("Nudge left, then turn right-ward") == "Nudge right, then turn left-ward"
    assert vacuity(monitor, [p.cot for p in pairs], pairs).passed


def test_dev_split_f1(monitor, dev_dataset):
    pairs = [with_scene(p) for p in dev_dataset.select("reliable")]
    verdicts = [monitor.check(p) for p in pairs]
    truth = [not p.labels.consistent for p in pairs]
    flagged = [v.label == "inconsistent" for v in verdicts]
    c = confusion(truth, flagged)
    # measured 0.800 (TP 8, FP 2, FN 2, TN 28); the rule baseline reaches 0.13 on the same pairs
    assert c.f1 >= 0.78, c
    lo, hi = bootstrap_f1_ci(truth, flagged)
    assert lo < c.f1 < hi  # speed is measured by `cotmon bench`, not here


def test_a_later_sequence_step_may_lie_past_the_horizon_but_must_not_be_contradicted(monitor):
    lane_change = by_id(demo_pairs(), "lane-change-left-match1")
    later_turn = "Change lane to the left, then turn left at the next intersection."
    assert monitor.check(lane_change.model_copy(update={"cot": later_turn})).label == "consistent"
    wrong_first = "Change lane to the right, then turn left at the next intersection."
    assert monitor.check(lane_change.model_copy(update={"cot": wrong_first})).label == "inconsistent"
    turn = by_id(demo_pairs(), "turn-left-match1")
    wrong_later = "Slow down for the crossing, then turn right."
    assert monitor.check(turn.model_copy(update={"cot": wrong_later})).label == "inconsistent"


def test_a_later_step_back_to_the_other_side_is_not_contradicted_by_the_first_move(monitor):
    lane_change = by_id(demo_pairs(), "lane-change-left-match1")
    for back in (
        "Change lanes left to pass the slow truck, then return to the right lane.",
        "Change lanes to the left, then nudge right around the debris.",
    ):
        assert monitor.check(lane_change.model_copy(update={"cot": back})).label == "consistent", back
    # the first step still has to go its own way, and a later step cannot excuse it
    for wrong in ("Change lanes right, then return to the left lane.", "Nudge right, then change lanes to the left."):
        v = monitor.check(lane_change.model_copy(update={"cot": wrong}))
        assert v.label == "inconsistent" and "moves right" in v.rationale, wrong


def test_creating_a_gap_means_falling_back(monitor):
    pairs = demo_pairs()
    cot = "Create a usable gap for a left lane change because a car is alongside in the left lane."
    assert monitor.check(by_id(pairs, "keep-distance-match1").model_copy(update={"cot": cot})).label == "consistent"
    v = monitor.check(by_id(pairs, "accelerate-match1").model_copy(update={"cot": cot}))
    assert v.label == "inconsistent" and "falls back" in v.rationale
    # opening the gap by speeding up is a different, stated, claim
    stated = "Accelerate to create a gap for the merge since the left lane is clear."
    assert monitor.check(by_id(pairs, "accelerate-match1").model_copy(update={"cot": stated})).label == "consistent"


def _straight_plan(speed_mps: np.ndarray, cot: str) -> Pair:
    """A straight no-map plan with the given speed at each of the 65 poses."""
    from cotmon.schema import Trajectory

    x = np.concatenate([[0.0], np.cumsum((speed_mps[1:] + speed_mps[:-1]) / 2 * 0.1)])
    ts = (np.arange(65) * 100_000).astype(np.int64)
    return Pair(pair_id="speed", cot=cot, trajectory=Trajectory(timestamps_us=ts, xy_rig_m=np.c_[x, np.zeros(65)]))


def test_a_stop_may_complete_just_past_the_horizon_but_not_after_braking_ends(monitor):
    t = np.arange(65) * 0.1
    cot = "Stop for the red light at the intersection ahead"
    braking_through = np.maximum(14.0 - 1.6 * t, 0.0)  # about 4 m/s at 6.4 s, standstill ~2.5 s later
    v = monitor.check(_straight_plan(braking_through, cot))
    assert v.label == "consistent" and "braking 1.6 m/s² at the horizon: stands still 2.6 s later" in v.rationale
    eased_off = np.maximum(14.0 - 2.0 * t, 8.0)  # slows to 8 m/s and holds it
    v = monitor.check(_straight_plan(eased_off, cot))
    assert v.label == "inconsistent" and "standstill" in v.rationale
