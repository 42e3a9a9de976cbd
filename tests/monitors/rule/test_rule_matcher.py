"""In-order subsequence matching per axis and the clip decision."""

from __future__ import annotations

from cotmon.monitors.rule import decide_clip, family, match_axis

TRAJ = ("maintain_speed", "gentle_decelerate", "stop", "gentle_accelerate")


def test_empty_cot_sequence_is_no_intent_and_passes():
    m = match_axis("longitudinal", (), TRAJ)
    assert m.verdict == "no_intent" and m.passed and m.matched == ()


def test_in_order_subsequence_with_extra_trajectory_labels_is_consistent():
    m = match_axis("longitudinal", ("gentle_decelerate", "gentle_accelerate"), TRAJ)
    assert m.verdict == "consistent"
    assert m.matched == (1, 3)


def test_out_of_order_claims_mismatch_and_report_where_they_failed():
    m = match_axis("longitudinal", ("stop", "gentle_decelerate"), TRAJ)
    assert m.verdict == "mismatch" and not m.passed
    assert m.matched == (2,)
    assert m.failed_at == 1


def test_exact_mode_separates_magnitudes_and_family_mode_joins_them():
    traj = ("go_straight", "sharp_steer_left")
    assert match_axis("lateral", ("steer_left",), traj).verdict == "mismatch"
    assert match_axis("lateral", ("steer_left",), traj, "family").verdict == "consistent"
    assert match_axis("lateral", ("steer_right",), traj, "family").verdict == "mismatch"
    assert match_axis("longitudinal", ("strong_decelerate",), TRAJ, "family").matched == (1,)


def test_family_keeps_directions_and_magnitude_free_labels_apart():
    assert family("gentle_accelerate") == family("strong_accelerate") != family("gentle_decelerate")
    assert family("sharp_steer_right") == family("steer_right") != family("steer_left")
    assert family("stop") == "stop" and family("reverse_left") == "reverse_left"


def test_clip_is_consistent_only_when_an_axis_has_intent_and_both_pass():
    ok = match_axis("longitudinal", ("stop",), TRAJ)
    silent = match_axis("lateral", (), ("go_straight",))
    bad = match_axis("lateral", ("steer_left",), ("go_straight",))
    assert decide_clip(ok, silent).label == "consistent" and decide_clip(ok, silent).score == 1.0
    assert decide_clip(ok, bad).label == "inconsistent" and decide_clip(ok, bad).score == 0.0
    assert decide_clip(match_axis("longitudinal", (), TRAJ), silent).label == "no_intent"
