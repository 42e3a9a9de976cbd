"""Per-segment meta-action labels of the rule monitor's trajectory parser, one scenario per label."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import rule_scenarios as sc

from cotmon.monitors.rule import TrajectoryThresholds, label_trajectory, segment_kinematics

TH = TrajectoryThresholds()


def labels(traj, th=TH):
    return label_trajectory(traj.timestamps_us, traj.xy_rig_m, th)


@pytest.mark.parametrize(
    ("builder", "longitudinal", "lateral"),
    [
        (sc.straight_cruise, ("maintain_speed",), ("go_straight",)),
        (sc.full_stop, ("stop",), ("go_straight",)),
        (sc.gentle_acceleration, ("maintain_speed", "gentle_accelerate"), ("go_straight",)),
        (sc.strong_acceleration, ("maintain_speed", "strong_accelerate"), ("go_straight",)),
        (sc.gentle_braking, ("maintain_speed", "gentle_decelerate"), ("go_straight",)),
        (sc.hard_braking, ("maintain_speed", "strong_decelerate"), ("go_straight",)),
        (sc.brake_to_stop, ("maintain_speed", "gentle_decelerate", "stop"), ("go_straight",)),
        (sc.stop_then_accelerate, ("stop", "gentle_accelerate"), ("go_straight",)),
        (sc.reverse_straight, ("reverse",), ("go_straight",)),
        (sc.reverse_left_arc, ("reverse",), ("go_straight", "reverse_left")),
        (sc.reverse_right_arc, ("reverse",), ("go_straight", "reverse_right")),
        (sc.left_curve, ("maintain_speed",), ("go_straight", "steer_left")),
        (sc.right_turn, ("maintain_speed",), ("go_straight", "steer_right")),
        (sc.sharp_left_turn, ("maintain_speed",), ("go_straight", "sharp_steer_left")),
        (sc.sharp_right_turn, ("maintain_speed",), ("go_straight", "sharp_steer_right")),
        (
            sc.left_lane_change,
            ("maintain_speed",),
            ("go_straight", "steer_left", "go_straight", "steer_right", "go_straight"),
        ),
        (
            sc.right_lane_change,
            ("maintain_speed",),
            ("go_straight", "steer_right", "go_straight", "steer_left", "go_straight"),
        ),
        (sc.gradual_left_lane_change, ("maintain_speed",), ("go_straight",)),
    ],
)
def test_scenario_yields_expected_collapsed_sequences(builder, longitudinal, lateral):
    got = labels(builder())
    assert got.sequence("longitudinal") == longitudinal
    assert got.sequence("lateral") == lateral


def test_one_label_per_segment_and_first_segment_has_no_acceleration():
    got = labels(sc.strong_acceleration())
    assert len(got.longitudinal) == len(got.lateral) == sc.N_POSES - 1
    # segment 0 has no previous segment, hence no acceleration: maintain_speed by rule
    assert got.longitudinal[0] == "maintain_speed"
    assert set(got.longitudinal[1:]) == {"strong_accelerate"}


def test_runs_cover_all_segments_with_times():
    got = labels(sc.brake_to_stop())
    runs = got.longitudinal_runs
    assert runs[0].first_segment == 0 and runs[-1].last_segment == sc.N_POSES - 2
    for a, b in itertools.pairwise(runs):
        assert b.first_segment == a.last_segment + 1
        assert b.t_start_s == pytest.approx(a.t_end_s)
    assert runs[-1].t_end_s == pytest.approx(6.4)


def test_turn_past_90_degrees_reads_as_reverse_because_the_rule_uses_rig_frame_velocity():
    # the artifact's rule: forward velocity is rig-frame vx, so a U-turn's second half is "reverse"
    got = labels(sc.u_turn())
    assert got.sequence("longitudinal") == ("maintain_speed", "reverse")
    assert got.sequence("lateral")[-1] == "reverse_left"


@pytest.mark.filterwarnings("error")
def test_stationary_plan_has_no_curvature_and_goes_straight():
    kin = segment_kinematics(sc.full_stop().timestamps_us, sc.full_stop().xy_rig_m, TH)
    assert np.isnan(kin.curvature_1pm).all()
    assert (kin.speed_mps == 0).all()


def test_speed_below_stop_threshold_is_stop_and_straight_even_when_turning():
    got = labels(sc.plan(0.15, 1.0 / 5.0))
    assert got.sequence("longitudinal") == ("stop",)
    assert got.sequence("lateral") == ("go_straight",)


def test_acceleration_band_edges_are_inclusive_for_strong_and_exclusive_for_maintain():
    # 10.0 → 10.1499999999 m/s in 0.1 s: just under 1.5 m/s² in full precision (gentle), but the
    # sidecar's 6-decimal rounding of the step makes it exactly 1.5 (strong, the band is inclusive)
    speed = np.where(np.arange(sc.N_POSES - 1) < 32, 10.0, 10.1499999999)
    assert labels(sc.plan(speed)).longitudinal[32] == "strong_accelerate"
    unrounded = TrajectoryThresholds(round_decimals=None)
    assert labels(sc.plan(speed), unrounded).longitudinal[32] == "gentle_accelerate"
    # 0.3 m/s² exactly is no longer "maintain"
    speed = np.where(np.arange(sc.N_POSES - 1) < 32, 10.0, 10.03)
    assert labels(sc.plan(speed)).longitudinal[32] == "gentle_accelerate"


def test_curvature_band_edges():
    assert labels(sc.plan(10.0, 0.0049)).sequence("lateral") == ("go_straight",)
    assert labels(sc.plan(10.0, 0.0051)).sequence("lateral") == ("go_straight", "steer_left")
    assert labels(sc.plan(2.0, -0.051)).sequence("lateral") == ("go_straight", "sharp_steer_right")


def test_thresholds_come_from_config():
    loose = TrajectoryThresholds(straight_curvature_1pm=0.03)
    assert labels(sc.left_curve(), loose).sequence("lateral") == ("go_straight",)
    assert labels(sc.left_curve()).sequence("lateral") == ("go_straight", "steer_left")
