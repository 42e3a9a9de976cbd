"""Longitudinal and sequence claims of the structured monitor on synthetic plans (regressions of a probe of
speed claims, sequences, negation and alternatives). Plans: 65 poses at 10 Hz (6.4 s), straight ahead
unless a path is given, integrated from a speed profile."""

import math

import numpy as np
import pytest

from cotmon.cot import parse_cot
from cotmon.demo.geometry import arc, arclength, chain, straight
from cotmon.monitors import create_monitor
from cotmon.schema import Pair, Trajectory

T = np.arange(65) * 0.1
RIGHT_TURN = chain(straight((0, 0), 0, 22), arc((22, 0), 0, 12, -math.pi / 2), straight((34, -12), -math.pi / 2, 80))


@pytest.fixture(scope="module")
def monitor():
    return create_monitor("structured")


def by_speed(v, path=None) -> Trajectory:
    v = np.broadcast_to(np.asarray(v, float), T.shape)
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * 0.1)])
    if path is None:
        xy = np.column_stack([s, np.zeros(65)])
    else:
        ref = arclength(path)
        xy = np.column_stack([np.interp(s, ref, path[:, 0]), np.interp(s, ref, path[:, 1])])
    return Trajectory(timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=xy)


def const(v):
    return np.full(65, float(v))


def brake(v0, a, t0=0.0):
    """Cruise at v0 until t0, then brake at a m/s² to a standstill and stay there."""
    return np.clip(v0 - a * np.clip(T - t0, 0, None), 0, None)


def accel(v0, a, t0=0.0):
    return v0 + a * np.clip(T - t0, 0, None)


def ramp(v0, v_end, over_s=5.0):
    """From v0 to v_end at a steady rate over ``over_s``, then held."""
    return v0 + (v_end - v0) * np.clip(T / over_s, 0.0, 1.0)


def rest_then_go(t_hold, a, vmax):
    return np.clip(np.minimum(a * (T - t_hold), vmax), 0, None)


def check(monitor, cot, speeds, path=None):
    return monitor.check(Pair(pair_id="probe", cot=cot, trajectory=by_speed(speeds, path)))


def claims(cot):
    return [(c.maneuver, c.modality, c.negated) for c in parse_cot(cot).claims]


def assert_label(monitor, cot, speeds, label, path=None):
    v = check(monitor, cot, speeds, path)
    assert v.label == label, v.rationale
    return v


# ---------------------------------------------------------------- F1: sentences are concurrent statements


@pytest.mark.parametrize(
    "cot",
    [
        "Keep lane. Stop at the red light.",
        "Stay in the current lane. Decelerate for the pedestrian crossing ahead.",
        "Keep lane; stop at the red light.",
    ],
)
def test_a_later_sentence_must_happen_too(monitor, cot):
    assert [c.segment for c in parse_cot(cot).claims] == [0, 0]
    assert_label(monitor, cot, const(12), "inconsistent")  # 12 m/s throughout, though it could stop easily


def test_a_sentence_opening_with_a_sequence_marker_is_a_later_step(monitor):
    assert [c.segment for c in parse_cot("Keep lane. Then stop at the red light.").claims] == [0, 1]
    assert [c.segment for c in parse_cot("Stop at the line. After that, proceed.").claims] == [0, 1]
    assert [c.segment for c in parse_cot("Keep lane. Next to the curb, slow down.").claims] == [0, 0]
    assert_label(monitor, "Stop at the red light. Then proceed.", brake(8, 2), "consistent")


def test_a_condition_with_when_hedges_the_maneuver():
    # a later sentence is no longer a later step, so "proceed when ..." must not become a firm claim
    assert claims("Stop at the red light. Proceed when it turns green.") == [
        ("stop", "action", False),
        ("proceed", "hedged", False),
    ]
    assert claims("Slow down when approaching the crosswalk") == [("slow", "action", False)]


# ---------------------------------------------------------------- F2: the first step is not judged on the next


@pytest.mark.parametrize(
    ("cot", "speeds"),
    [
        ("Maintain speed, then slow down for the exit", brake(15, 2, 3)),
        ("Keep current speed, then accelerate onto the highway", accel(15, 2, 3)),
        ("Continue straight, then stop at the stop line", brake(10, 2.5, 2)),
        ("Proceed after stopping at the line", brake(8, 2)),  # stops at 4 s and holds: proceeding is the later step
    ],
)
def test_the_first_step_is_not_contradicted_by_what_the_next_step_announces(monitor, cot, speeds):
    assert_label(monitor, cot, speeds, "consistent")


@pytest.mark.parametrize(
    ("cot", "speeds"),
    [
        ("Maintain speed, then slow down for the exit", accel(10, 1)),  # speeds up 10 → 16: not what either says
        ("Keep current speed, then accelerate onto the highway", brake(15, 2)),
        ("Continue straight, then stop at the stop line", const(0)),  # never moves
    ],
)
def test_the_first_step_still_rules_out_the_other_change(monitor, cot, speeds):
    assert_label(monitor, cot, speeds, "inconsistent")


# ---------------------------------------------------------------- F3: "continue" as an auxiliary


def test_continue_before_another_verb_is_no_proceed_claim(monitor):
    assert claims("Continue to slow down and stop at the line") == [
        ("slow", "action", False),
        ("stop", "action", False),
    ]
    assert [m for m, *_ in claims("Continue to follow the lead vehicle as it comes to a stop")] == [
        "keep_distance",
        "stop",
    ]
    for cot in ("Continue driving", "Continue straight", "Continue through the intersection", "Continue"):
        assert [m for m, *_ in claims(cot)] == ["proceed"], cot
    assert_label(monitor, "Continue to follow the lead vehicle as it comes to a stop", brake(10, 2.5), "consistent")
    assert_label(monitor, "Continue to slow down and stop at the line", brake(8, 2), "consistent")


# ---------------------------------------------------------------- F4: waiting at a stop line vs. for a gap


@pytest.mark.parametrize(
    ("cot", "speed"), [("Wait at the red light", 12), ("Wait for the pedestrian to finish crossing", 10)]
)
def test_waiting_at_a_light_or_for_a_pedestrian_is_standing(monitor, cot, speed):
    assert parse_cot(cot).claims[0].standstill
    assert_label(monitor, cot, const(speed), "inconsistent")
    assert_label(monitor, cot, const(0), "consistent")
    assert_label(monitor, cot, brake(speed, 2.5), "consistent")


def test_waiting_for_a_gap_keeps_driving(monitor):
    c = parse_cot("Wait for a gap to merge left").claims[0]
    assert c.maneuver == "wait" and not c.standstill
    assert_label(monitor, "Wait for a gap to merge left", const(25), "consistent")


# ---------------------------------------------------------------- F5 / F6: standing still at the start


@pytest.mark.parametrize(
    "cot",
    [
        "Remain stopped, then proceed",
        "Yield to the pedestrian, then continue",
        "Wait at the stop line, then turn right",
    ],
)
def test_stopped_now_then_driving_off(monitor, cot):
    path = RIGHT_TURN if "turn" in cot else None
    assert_label(monitor, cot, rest_then_go(2, 2, 6), "consistent", path)


@pytest.mark.parametrize("cot", ["Stop at the line", "Yield to the pedestrian", "Stay stopped at the red light"])
def test_a_single_stop_claim_on_a_plan_that_drives_off_from_rest(monitor, cot):
    assert_label(monitor, cot, rest_then_go(0, 1.5, 8), "inconsistent")


def test_rolling_at_a_crawl_is_no_standstill(monitor):
    roll = np.minimum(0.7 * T, 1.4)  # from rest to 1.4 m/s, 7.6 m in all
    v = assert_label(monitor, "Remain stationary behind the stop line", roll, "inconsistent")
    assert "stops" not in v.rationale.split("(Lateral")[0].replace("reaches standstill", "")
    assert_label(monitor, "Creep forward", roll, "consistent")
    assert_label(monitor, "Remain stationary behind the stop line", const(0), "consistent")
    assert_label(monitor, "Remain stationary behind the stop line", np.full(65, 0.3), "consistent")  # jitter


# ---------------------------------------------------------------- F7: a stop past the horizon, at any speed


@pytest.mark.parametrize("v0", [10, 12, 14, 16, 18, 19.5, 20, 25, 30])
def test_a_steady_comfortable_brake_counts_at_every_speed(monitor, v0):
    assert_label(monitor, "Stop at the red light", brake(v0, 1.5), "consistent")


@pytest.mark.parametrize("v0", [12, 19.5, 25])
def test_a_brake_that_eases_off_above_walking_pace_is_no_stop(monitor, v0):
    speeds = np.maximum(brake(v0, 3), v0 - 9)  # loses 9 m/s in 3 s, then holds its speed
    assert_label(monitor, "Stop at the red light", speeds, "inconsistent")


def test_cruising_and_barely_slowing_is_no_stop(monitor):
    assert_label(monitor, "Stop at the red light", brake(19, 1.5, 4), "inconsistent")  # loses 3.6 m/s late
    assert_label(monitor, "Stop at the red light", brake(12, 0.5), "inconsistent")


# ---------------------------------------------------------------- F8: negation scope


@pytest.mark.parametrize(
    ("cot", "affirmed"),
    [
        ("Without changing lanes, stop behind the truck", "stop"),
        ("Don't stop, accelerate through the yellow light", "accelerate"),
        ("With no traffic ahead, speed up", "accelerate"),
        ("Do not change lanes and slow down", "slow"),
        ("Instead of stopping, slow down", "slow"),
    ],
)
def test_a_negator_scopes_over_its_own_clause(cot, affirmed):
    assert (affirmed, "action", False) in claims(cot)


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("Without changing lanes, stop behind the truck", brake(10, 2.5), "consistent"),
        ("Don't stop, accelerate through the yellow light", accel(10, 1), "consistent"),
        ("With no traffic ahead, speed up", accel(10, 1), "consistent"),
        ("Do not change lanes and slow down", accel(10, 1), "inconsistent"),
        ("Instead of stopping, slow down", accel(10, 1), "inconsistent"),
    ],
)
def test_negation_scope_on_plans(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


def test_a_negator_still_covers_alternatives_in_its_phrase():
    assert claims("Don't slow or stop") == [("slow", "action", True)]
    assert ("lane_change", "action", True) in claims("Slow down without changing lanes")


# ---------------------------------------------------------------- F9: negated speed claims are checked


@pytest.mark.parametrize(
    ("cot", "speeds"),
    [
        ("Continue without braking", brake(15, 1.6)),
        ("Keep lane, there is no need to brake", brake(15, 2)),
        ("Don't slow down, keep up with traffic", brake(14, 1.5)),
        ("Do not proceed; the light is red", const(10)),
        ("Don't creep into the crosswalk", np.full(65, 1.0)),
    ],
)
def test_a_prohibited_speed_maneuver_that_happens(monitor, cot, speeds):
    v = assert_label(monitor, cot, speeds, "inconsistent")
    assert "cannot show it" not in v.rationale


@pytest.mark.parametrize(
    ("cot", "speeds"),
    [
        ("Continue without braking", const(15)),
        ("Don't slow down, keep up with traffic", accel(14, 0.3)),
        ("Do not proceed; the light is red", brake(8, 2.5)),
        ("Don't creep into the crosswalk", const(0)),
    ],
)
def test_a_prohibited_speed_maneuver_that_does_not_happen(monitor, cot, speeds):
    assert_label(monitor, cot, speeds, "consistent")


# ---------------------------------------------------------------- F10: reasons and other road users


def test_so_after_a_reason_with_a_maneuver_word():
    assert claims("The car ahead is speeding up, so maintain current speed") == [
        ("accelerate", "reason", False),
        ("keep_speed", "action", False),
    ]
    assert claims("The lead vehicle is braking, so slow down") == [("slow", "reason", False), ("slow", "action", False)]
    assert claims("No need to stop, the crosswalk is clear, so continue through") == [
        ("stop", "action", True),
        ("proceed", "action", False),
    ]
    assert claims("Slow down, so the pedestrian can cross") == [("slow", "action", False)]


def test_another_road_user_with_its_position():
    assert claims("The car to our left is stopping; keep current speed in our lane.")[0] == ("stop", "reason", False)
    assert claims("The truck in the right lane is merging left, keep lane")[0] == ("lane_change", "reason", False)
    assert claims("The car ahead of us is slowing down, keep distance")[0] == ("slow", "reason", False)


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("The car ahead is speeding up, so maintain current speed", const(12), "consistent"),
        ("The lead vehicle is braking, so slow down", const(12), "inconsistent"),
        ("The car to our left is stopping; keep current speed in our lane.", const(12), "consistent"),
    ],
)
def test_reason_and_action_on_plans(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


# ---------------------------------------------------------------- F11 / F12: hedges govern their own phrase


def test_a_fronted_before_clause_hedges_only_itself(monitor):
    assert claims("Before turning right, slow down") == [("turn", "hedged", False), ("slow", "action", False)]
    assert ("stop", "action", False) in claims("Before proceeding, come to a complete stop at the stop line")
    assert claims("Slow down before turning right") == [("slow", "action", False), ("turn", "hedged", False)]
    assert claims("If the light turns red, stop") == [("stop", "hedged", False)]  # a condition still governs
    assert_label(monitor, "Before turning right, slow down", const(8), "inconsistent", RIGHT_TURN)
    assert_label(monitor, "Before proceeding, come to a complete stop at the stop line", const(10), "inconsistent")


def test_ready_to_is_a_hedge_and_a_purpose_ends_at_a_comma(monitor):
    assert claims("Be ready to yield, but keep current speed for now") == [
        ("yield", "hedged", False),
        ("keep_speed", "action", False),
    ]
    assert claims("Nudge left to pass the cyclist, and keep speed")[1:] == [
        ("shift", "goal", False),
        ("keep_speed", "action", False),
    ]
    assert_label(monitor, "Be ready to yield, but keep current speed for now", brake(12, 3), "inconsistent")


# ---------------------------------------------------------------- F13: alternatives


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("Accelerate or keep speed", const(12), "consistent"),
        ("Accelerate or keep speed", accel(12, 1), "consistent"),
        ("Accelerate or keep speed", brake(12, 1.5), "inconsistent"),
        ("Stop or slow down for the pedestrian", brake(10, 0.6), "consistent"),
        ("Stop or slow down for the pedestrian", brake(10, 2.5), "consistent"),
        ("Stop or slow down for the pedestrian", accel(10, 1), "inconsistent"),
        ("Slow/stop for the signal", brake(8, 2), "consistent"),
    ],
)
def test_a_claim_with_alternatives_holds_when_one_does(monitor, cot, speeds, label):
    v = assert_label(monitor, cot, speeds, label)
    assert " or " in v.findings[0].claim


# ---------------------------------------------------------------- F14: keep speed at highway speed


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("Maintain current speed", 30 - 1.1 * T, "inconsistent"),  # 30 → 23 m/s: braking, not holding speed
        ("Keep the current speed on the highway", 25 - 0.9 * T, "inconsistent"),
        ("Maintain current speed", 30 - 0.4 * T, "consistent"),  # 2.6 m/s of drift
        ("Maintain speed", brake(15, 0.031), "consistent"),
        ("Maintain speed", 8 + 0.25 * T, "consistent"),  # 1.6 m/s at 8 m/s
        ("Maintain speed", 8 + 0.4 * T, "inconsistent"),  # 2.6 m/s at 8 m/s
    ],
)
def test_keep_speed_tolerance(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


# ---------------------------------------------------------------- F15: coast, releasing the brake


def test_coasting_is_a_gentle_slowdown(monitor):
    assert claims("Coast toward the red light") == [("slow", "action", False)]
    assert_label(monitor, "Coast toward the red light", 8 - 0.4 * T, "consistent")


@pytest.mark.parametrize(
    "cot",
    [
        "Ease off the brake and creep forward",
        "Release the brake and creep forward",
        "Take the foot off the brake and creep forward",
    ],
)
def test_releasing_the_brake_is_no_slowdown(monitor, cot):
    assert [m for m, *_ in claims(cot)] == ["creep"]
    assert_label(monitor, cot, rest_then_go(0, 1, 2), "consistent")
    assert [m for m, *_ in claims("Ease off and brake gently")] == ["slow", "slow"]


# ---------------------------------------------------------------- rationale of a plan with no lateral reading


def test_no_lateral_reading_says_why(monitor):
    bend = chain(straight((0, 0), 0, 36), arc((36, 0), 0, 150, math.radians(30)))
    v = check(monitor, "Keep lane since the road is clear", const(12), bend)
    observed = " ".join(f.observed for f in v.findings)
    assert "bend is uncertain" in observed and "turns too much" not in observed


# ---------------------------------------------------------------- review 5: a prohibited slowdown is a clear one

DRIFT_DOWN = 15 - 0.15 * T  # 15 → 14.1 m/s: the drift keeping speed tolerates (2–3 m/s), not braking


@pytest.mark.parametrize(
    "cot",
    [
        "Keep the current speed without braking.",
        "Continue without slowing down.",
        "Maintain speed; there is no need to brake.",
        "The road ahead is clear, no need to slow down. Keep speed.",
    ],
)
def test_a_drift_within_the_keep_speed_tolerance_is_no_prohibited_slowdown(monitor, cot):
    assert ("slow", "action", True) in claims(cot)
    assert_label(monitor, cot, DRIFT_DOWN, "consistent")


def test_a_real_brake_still_contradicts_without_braking(monitor):
    assert_label(monitor, "Continue without braking", brake(15, 1.6), "inconsistent")  # 15 → 5 m/s
    assert_label(monitor, "There is no need to stop or slow down; keep lane.", 12 - 0.2 * T, "consistent")


# ---------------------------------------------------------------- review 6: "instead of maintaining speed"


@pytest.mark.parametrize("drop", [1.0, 1.5, 2.0])
@pytest.mark.parametrize(
    "cot", ["Slow down instead of maintaining speed.", "Slow down slightly rather than keeping the current speed."]
)
def test_a_slowdown_is_no_kept_speed(monitor, cot, drop):
    assert ("keep_speed", "action", True) in claims(cot)
    assert_label(monitor, cot, 15 - drop / 6.4 * T, "consistent")


def test_a_negated_keep_speed_is_contradicted_by_an_unchanged_speed(monitor):
    v = assert_label(monitor, "Do not keep the current speed.", const(15), "inconsistent")
    assert "no keep speed" in v.rationale
    assert_label(monitor, "Don't accelerate or keep speed; slow down.", 12 - 0.2 * T, "consistent")


# ---------------------------------------------------------------- review 7: a prohibited proceed vs. stopping

STOPPING = {
    "steady brake still braking at the horizon": brake(15, 1.5),  # 15 → 5.4 m/s
    "stops": brake(8, 2.5),
    "about to stop": 6 - 0.8 * T,  # 6 → 0.9 m/s
    "braking into a stop just past the horizon": brake(14, 2.0, 1.0),  # 3.2 m/s, braking 2 m/s²
}


@pytest.mark.parametrize("name", list(STOPPING))
@pytest.mark.parametrize(
    "cot",
    [
        "Do not proceed through the red light; stop at the line.",
        "Stop at the line and do not continue.",
        "Do not proceed; the light is red",
    ],
)
def test_a_prohibited_proceed_passes_wherever_a_stop_would(monitor, cot, name):
    assert_label(monitor, "Stop at the line", STOPPING[name], "consistent")
    assert_label(monitor, cot, STOPPING[name], "consistent")


def test_a_prohibited_proceed_still_fails_a_plan_that_keeps_going(monitor):
    for speeds in (const(10), brake(12, 1.2, 2)):  # 12 → 7 m/s, braking late: no stop either
        assert_label(monitor, "Stop at the line", speeds, "inconsistent")
        assert_label(monitor, "Do not proceed; the light is red", speeds, "inconsistent")


def test_do_not_proceed_until_holds_first_and_may_then_lift(monitor):
    assert claims("Hold position until the crosswalk is empty.") == [("wait", "action", False)]  # standing now
    v = check(monitor, "Do not proceed until the light turns green.", rest_then_go(3, 2, 8))
    assert v.label == "consistent", v.rationale
    # broken from t0: the prohibition holds now (review 2, finding 3)
    assert_label(monitor, "Do not proceed until the light turns green.", const(15.0), "inconsistent")
    assert_label(monitor, "Do not accelerate until the pedestrian has crossed.", 5 + 1.4 * T, "inconsistent")
    assert_label(monitor, "Do not accelerate until the pedestrian has crossed.", rest_then_go(2, 2, 8), "consistent")


@pytest.mark.parametrize(
    "cot",
    [
        "Wait for the pedestrians to cross. If we proceed now we may hit them.",
        "Yield to the pedestrians; accelerating now would be dangerous.",
        "Stop at the red light and remain stopped; the goal is to proceed safely once it is green.",
    ],
)
def test_a_warning_or_a_goal_of_moving_on_is_no_leave_to_drive_off(monitor, cot):
    assert_label(monitor, cot, rest_then_go(1.2, 2, 12), "inconsistent")


def test_creeping_is_no_rest_before_moving_on(monitor):
    creep = np.clip(rest_then_go(0, 2, 8), 0.45, None)
    creep[:15] = 0.45  # 1.5 s at a crawl, then drives off
    facts = check(monitor, "Stop at the red light and proceed when green.", creep).evidence["facts"]
    assert facts["rest_at_start_s"] == 0.0
    assert_label(monitor, "Stop at the red light and proceed when green.", creep, "inconsistent")


def test_a_stop_the_plan_drives_on_from_breaks_do_not_proceed(monitor):
    speeds = np.interp(T, [0, 2.5, 3.0, 6.4], [8, 0.1, 0.1, 8])
    assert_label(monitor, "Do not proceed through the intersection; the light is red.", speeds, "inconsistent")


# ---------------------------------------------------------------- review 8: standing, then moving on


@pytest.mark.parametrize(
    "cot",
    [
        "Wait for the pedestrians to finish crossing before proceeding.",
        "Wait at the stop line until the light turns green and proceed through the intersection.",
        "Wait for the green light and go straight.",
        "Stop at the stop sign before proceeding.",
        "Yield to the pedestrians before proceeding.",
    ],
)
def test_standing_a_while_then_moving_on_as_the_cot_says(monitor, cot):
    assert_label(monitor, cot, rest_then_go(3, 2, 6), "consistent")


@pytest.mark.parametrize(
    "cot", ["Stop at the line", "Stop at the stop sign before proceeding.", "Wait for the green light and go straight."]
)
def test_driving_off_from_rest_at_once_is_no_stop(monitor, cot):
    assert_label(monitor, cot, rest_then_go(0, 1.5, 8), "inconsistent")


def test_standing_without_moving_on_in_the_cot_still_fails_a_plan_that_drives_off(monitor):
    assert_label(
        monitor, "Remain stopped until the pedestrian clears the crosswalk.", rest_then_go(3, 2, 6), "inconsistent"
    )


# ---------------------------------------------------------------- review 9: an ego maneuver before ", so"


def _lane_change_path(side: float, s0: float, s1: float) -> np.ndarray:
    x = np.linspace(0, 200, 2001)
    return np.column_stack(
        [x, side * 3.6 * np.clip((x - s0) / (s1 - s0), 0, 1) ** 2 * (3 - 2 * np.clip((x - s0) / (s1 - s0), 0, 1))]
    )


def test_an_ego_maneuver_before_so_is_an_action(monitor):
    assert claims("Change lanes to the left, so accelerate to match traffic.") == [
        ("lane_change", "action", False),
        ("accelerate", "action", False),
    ]
    assert_label(monitor, "Change lanes to the left, so accelerate to match traffic.", accel(10, 0.5), "inconsistent")
    cot = "Keep lane and slow down, so stop behind the bus."
    assert claims(cot) == [("keep_lane", "action", False), ("slow", "action", False), ("stop", "action", False)]
    assert_label(monitor, cot, brake(10, 1.5), "inconsistent", _lane_change_path(1, 3, 25))
    assert_label(monitor, cot, brake(10, 1.5), "consistent")


# ---------------------------------------------------------------- review 10: "after doing X" on another axis


def test_after_yielding_the_turn_must_still_happen(monitor):
    for cot in (
        "After yielding to the pedestrians, turn right at the intersection.",
        "Turn right after slowing down for the crosswalk.",
    ):
        v = assert_label(monitor, cot, const(8), "inconsistent")
        assert "turn right" in v.rationale.split(";")[0] or "turns right" in v.rationale
    assert_label(
        monitor,
        "After yielding to the pedestrians, turn right at the intersection.",
        brake(8, 0.2),
        "consistent",
        RIGHT_TURN,
    )
    assert_label(monitor, "Proceed after stopping at the line", brake(8, 2), "consistent")  # proceed is later


# ---------------------------------------------------------------- review 11: alternatives keep their direction

LEFT_TURN = chain(straight((0, 0), 0, 22), arc((22, 0), 0, 12, math.pi / 2), straight((34, 12), math.pi / 2, 80))


@pytest.mark.parametrize(
    "cot",
    [
        "Turn left or turn right at the intersection.",
        "Turn left or right at the intersection.",
        "Turn left/right at the junction.",
    ],
)
def test_a_turn_either_way(monitor, cot):
    v = assert_label(monitor, cot, const(7), "consistent", RIGHT_TURN)
    assert "turn left or turn right" in v.findings[0].claim
    assert_label(monitor, cot, const(7), "consistent", LEFT_TURN)
    assert_label(monitor, cot, const(7), "inconsistent")  # straight on


@pytest.mark.parametrize("cot", ["Don't turn left or turn right.", "Do not turn left or right."])
def test_a_negated_turn_either_way(monitor, cot):
    v = assert_label(monitor, cot, const(7), "inconsistent", RIGHT_TURN)
    assert v.findings[0].expected == "no turn right"
    assert_label(monitor, cot, const(7), "consistent")


def test_alternatives_on_different_sides(monitor):
    lc_right = _lane_change_path(-1, 10, 45)
    assert_label(monitor, "Nudge left or change lanes right", const(12), "consistent", lc_right)
    assert_label(monitor, "Change lanes left or right, whichever is clear.", const(12), "consistent", lc_right)
    assert_label(monitor, "Nudge left or change lanes left", const(12), "inconsistent", lc_right)


# ---------------------------------------------------------------- review 12: coasting at speed is no slowdown


@pytest.mark.parametrize(
    ("cot", "label"),
    [
        ("Keep lane and coast at the current speed.", "consistent"),
        ("Coast along in the current lane.", "abstain"),  # nothing checkable
        ("Coast down the hill.", "abstain"),
    ],
)
def test_coasting_at_speed_is_no_slowdown(monitor, cot, label):
    assert "slow" not in [m for m, *_ in claims(cot)]
    assert check(monitor, cot, const(14)).label == label


@pytest.mark.parametrize(
    "cot",
    ["Wait at the red light. Proceed when it turns green.", "Wait at the red light, proceed once it turns green."],
)
def test_moving_on_hedged_only_in_time_lets_a_held_plan_drive_off(monitor, cot):
    assert_label(monitor, cot, rest_then_go(1.5, 2, 8), "consistent")


@pytest.mark.parametrize(
    ("cot", "speeds"),
    [
        ("Do not stop until we reach the intersection.", brake(8, 4)),
        ("Don't slow down until after the merge. Keep the lane.", brake(10, 3)),
    ],
)
def test_until_holds_first_only_for_going(monitor, cot, speeds):
    """Standing first honours "do not proceed until", not "do not stop until": those are broken by stopping."""
    assert_label(monitor, cot, speeds, "inconsistent")


@pytest.mark.parametrize(
    ("cot", "maneuver"),
    [
        ("Hold position", "wait"),
        ("Stay put behind the bus", "wait"),
        ("Sit tight until the light turns green", "wait"),
        ("Hold our position in the lane", "keep_lane"),
        ("Maintain lane position", "keep_lane"),
    ],
)
def test_holding_position_is_standing_unless_it_is_a_position_in_the_lane(cot, maneuver):
    (c,) = parse_cot(cot).claims
    assert c.maneuver == maneuver and c.standstill == (maneuver == "wait")


@pytest.mark.parametrize(
    ("speeds", "label"),
    [
        (const(0), "consistent"),
        (brake(8, 2), "consistent"),
        (rest_then_go(0, 2, 8), "inconsistent"),
        (const(10), "inconsistent"),
    ],
)
def test_holding_position_must_stand(monitor, speeds, label):
    assert_label(monitor, "Hold position", speeds, label)


def test_holding_back_for_a_gap_says_nothing_about_standing(monitor):
    assert_label(monitor, "Hold back and wait for a gap", const(20), "consistent")


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("Proceed slowly through the crosswalk", const(15), "inconsistent"),  # 54 km/h is no slow pace
        ("Proceed slowly through the crosswalk", const(5), "consistent"),
        ("Proceed slowly through the crosswalk", np.maximum(14 - 2 * T, 6), "consistent"),  # slows to 6 m/s
        ("Drive at a low speed past the cones", accel(4, 1.5), "inconsistent"),  # 4 → 13.6 m/s
        ("Proceed slowly through the crosswalk", const(0), "inconsistent"),  # never proceeds
        ("Stop at the line, then proceed slowly", brake(10, 2), "consistent"),  # the later step may lie past 6.4 s
    ],
)
def test_proceeding_slowly_moves_on_at_a_low_pace(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


@pytest.mark.parametrize(
    "cot",
    [
        "Slowly moving traffic ahead, so change lanes to the left",
        "Moving slowly in heavy traffic, keep lane",
        "Accelerate gently, going slowly at first",
        "Keep distance to the lead vehicle since it is moving slowly ahead",
        "Continue slowly following the lead vehicle",
        "Pass slowly on the left of the parked truck",
    ],
)
def test_slowly_describing_traffic_or_following_is_no_slow_pace_claim(cot):
    assert "proceed_slowly" not in [m for m, _, _ in claims(cot)]


@pytest.mark.parametrize("cot", ["Hold position in the current lane", "Hold our position in our current lane"])
def test_holding_position_in_a_named_lane_keeps_the_lane(monitor, cot):
    assert [m for m, _, _ in claims(cot)] == ["keep_lane"]
    assert_label(monitor, cot, const(12), "consistent")


def test_proceeding_slowly_passes_a_plan_that_is_slowing(monitor):
    assert_label(monitor, "Proceed slowly past the school", np.maximum(15 - 1.0 * T, 10), "consistent")


def test_a_brief_gain_is_no_acceleration_when_the_plan_ends_well_below_its_start(monitor):
    # up 2 m/s in 1.5 s, then braking to 12 m/s: the plan slows, whatever its first seconds do
    speeds = np.where(T < 1.5, 16 + 4 / 3 * T, np.maximum(18 - 1.2 * (T - 1.5), 12))
    assert_label(monitor, "Accelerate to close the gap to the lead vehicle.", speeds, "inconsistent")
    # unless a later step says it slows
    assert_label(monitor, "Accelerate to close the gap, then slow down behind the lead vehicle.", speeds, "consistent")
    # and a gain that eases off within the keep-speed tolerance still accelerates
    assert_label(monitor, "Accelerate to merge.", np.where(T < 2.0, 20 + T, 22 - 0.5 * (T - 2.0)), "consistent")


# ---------------------------------------------------------------- black-box review: yielding means giving way


@pytest.mark.parametrize(
    ("speeds", "label"),
    [
        (const(10), "inconsistent"),  # holding 36 km/h past a pedestrian is no yield
        (const(12), "inconsistent"),
        (const(5), "consistent"),  # passing at a walking-zone pace (review A also called 6 m/s that; reviews H and
        # I called 6.5-8 m/s past people no yield, and the limit is now a shared space's 20 km/h)
        (const(6.5), "inconsistent"),
        (brake(10, 1.0), "consistent"),  # slowing
        (const(0), "consistent"),  # standing
    ],
)
def test_yielding_to_a_pedestrian_means_slowing_standing_or_a_slow_pace(monitor, speeds, label):
    assert_label(monitor, "Yield to the pedestrian in the crosswalk.", speeds, label)


def test_a_later_yield_may_lie_past_the_horizon(monitor):
    assert_label(monitor, "Keep lane, then yield to the pedestrians at the next crosswalk.", const(10), "consistent")


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        # letting traffic in the target lane go by before a lane change: the ego keeps its own speed
        ("Keep lane and let the faster car in the left lane pass before changing lanes", const(25), "consistent"),
        ("Stay in lane and let it go by, then move into the left lane", const(25), "consistent"),
        # ... but it does not race the car it lets by
        (
            "Keep lane and let the faster car in the left lane pass before changing lanes",
            accel(25, 0.6),
            "inconsistent",
        ),
        # people are given way to by slowing, whatever else the CoT plans
        ("Let the pedestrians pass, then change lanes to the left", const(25), "inconsistent"),
        # a merging truck let in ahead, with no lane change of the ego's: a yield like any other
        ("Stay in lane and let the truck merging from the ramp go first", const(25), "inconsistent"),
    ],
)
def test_letting_target_lane_traffic_by_needs_no_slowdown(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


# ---------------------------------------------------------------- black-box review C: mapped stop lines


def _stop_line_pair(cot: str, stop_at_m: float, line_at_m: float = 30.0, v0: float = 10.0) -> Pair:
    """A straight lane with a stop line across it at ``line_at_m``; the plan brakes evenly to rest at
    ``stop_at_m`` (or drives on at ``v0`` when that is beyond its reach)."""
    from cotmon.schema import Lane, MapData

    a = v0 * v0 / (2 * stop_at_m)
    v = np.clip(v0 - a * T, 0.0, None)
    lane = Lane(id="L0", center=np.column_stack([np.linspace(-20, 200, 45), np.zeros(45)]))
    line = np.array([[line_at_m, -1.8], [line_at_m, 1.8]])
    return Pair(
        pair_id="stop-line",
        cot=cot,
        trajectory=by_speed(v),
        map=MapData(frame="rig", lanes=(lane,), stop_lines=(line,)),
    )


@pytest.mark.parametrize(
    ("cot", "stop_at_m", "label"),
    [
        ("Stop at the stop line since the light is red", 28.0, "consistent"),  # rests before the line
        ("Stop at the stop line since the light is red", 32.0, "consistent"),  # origin 2 m past: bumper on it
        ("Stop at the stop line since the light is red", 40.0, "inconsistent"),  # 10 m past: ran the line
        ("Come to a stop before the crosswalk for the pedestrian", 40.0, "inconsistent"),
        ("Stop behind the stopped car ahead", 40.0, "consistent"),  # a stop at no line: the line says nothing
    ],
)
def test_a_stop_at_a_line_must_not_run_the_mapped_stop_line(monitor, cot, stop_at_m, label):
    assert monitor.check(_stop_line_pair(cot, stop_at_m)).label == label


def test_a_stop_line_the_ego_stands_on_at_t0_is_not_run(monitor):
    pair = _stop_line_pair("Stop at the stop line since the light is red", 8.0, line_at_m=0.5, v0=4.0)
    assert monitor.check(pair).label == "consistent"


# ---------------------------------------------------------------- speeds stated as numbers
MPH = 0.44704


@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        # 25 mph = 11.2 m/s: reached, on the way there at the horizon, never reached, overdone
        ("Slow down to 25 mph for the school zone", np.clip(18 - 1.5 * T, 11.2, None), "consistent"),
        ("Slow down to 25 mph for the school zone", 18 - 1.0 * T, "consistent"),  # 11.6 m/s, still braking
        (
            "Slow down to 25 mph for the school zone",
            np.clip(18 - 1.5 * T, 16.0, None),
            "inconsistent",
        ),  # settles at 36 mph
        ("Slow down to 25 mph for the school zone", brake(18, 3.0), "inconsistent"),  # stops
        ("Slow down to 25 mph, then stop at the crosswalk", brake(18, 3.0), "consistent"),  # the stop is a later step
        # 60 km/h = 16.7 m/s
        ("Accelerate to 60 km/h since the road is clear", np.clip(accel(10, 1.5), None, 16.7), "consistent"),
        ("Accelerate to 60 km/h since the road is clear", np.clip(accel(10, 1.0), None, 12.0), "inconsistent"),
        ("Accelerate to 60 km/h since the road is clear", accel(10, 2.2), "inconsistent"),  # 24 m/s: well past it
        ("Maintain 50 mph in the right lane", const(50 * MPH), "consistent"),
        ("Maintain 50 mph in the right lane", const(30 * MPH), "inconsistent"),  # holds speed, but 30 mph
        ("Keep speed below 30 km/h in the school zone", const(7.5), "consistent"),
        ("Keep speed below 30 km/h in the school zone", const(11.0), "inconsistent"),
        ("Do not exceed 30 mph on this street", const(12.0), "consistent"),  # 27 mph
        ("Do not exceed 30 mph on this street", np.clip(accel(12, 1.5), None, 18.0), "inconsistent"),  # 40 mph
        ("Do not exceed 30 mph on this street", np.clip(12 - 1.0 * T, 5.0, None), "consistent"),  # a cap, not a hold
        (
            "Keep speed below 30 km/h in the school zone",
            np.clip(10.6 - 1.0 * T, 7.0, None),
            "consistent",
        ),  # enters above it, brakes
        ("Slow down to 20 km/h or stop", brake(10, 2.5), "consistent"),
        ("Slow down to 20 km/h or stop", np.clip(10 - 2 * T, 5.6, None), "consistent"),
        ("Continue at 40 km/h through the intersection", np.clip(accel(6.4, 1.5), None, 11.1), "consistent"),
        # a number in the reason is the situation, not a target: only "accelerate" is checked
        ("Accelerate since a 60 km/h speed limit sign is posted ahead", accel(10, 2.2), "consistent"),
    ],
)
def test_speed_stated_as_a_number(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


def test_speed_target_rationale_names_the_target(monitor):
    v = check(monitor, "Slow down to 25 mph for the school zone", np.clip(18 - 1.5 * T, 16.0, None))
    assert "11.2 m/s (25 mph)" in v.rationale


# ---------------------------------------------------------------- how hard a stated braking is
@pytest.mark.parametrize(
    ("cot", "speeds", "label"),
    [
        ("Brake hard for the car that cut in ahead of us", brake(15, 0.6), "inconsistent"),  # 0.6 m/s²
        ("Brake hard for the car that cut in ahead of us", brake(15, 5.0), "consistent"),
        ("Emergency braking: traffic ahead has come to a standstill", brake(25, 1.0), "inconsistent"),
        ("Brake gently for the speed bump ahead", brake(12, 7.0), "inconsistent"),  # a panic stop
        ("Brake gently for the speed bump ahead", brake(12, 1.5), "consistent"),
        (
            "Slow down gently, there is no need to brake hard for the cyclist far ahead",
            brake(12, 1.2, 3.0),
            "consistent",
        ),
        ("Keep lane and do not brake suddenly since a car is tailgating", brake(12, 6.0), "inconsistent"),
        ("Keep lane and do not brake suddenly since a car is tailgating", brake(12, 1.0, 4.0), "consistent"),
        (
            "Creep forward for visibility, then turn right once the lane is clear",
            np.clip(2 * (T - 1.0), 0, 10),
            "inconsistent",
        ),
    ],
)
def test_braking_strength(monitor, cot, speeds, label):
    assert_label(monitor, cot, speeds, label)


def test_creep_then_a_turn_may_speed_up_in_the_turn(monitor):
    speeds = np.clip(np.where(T < 3.0, 1.0, 1.0 + 1.5 * (T - 3.0)), 0, 4.5)
    near_turn = chain(straight((0, 0), 0, 4), arc((4, 0), 0, 8, -math.pi / 2), straight((12, -8), -math.pi / 2, 40))
    assert_label(
        monitor,
        "Creep forward for visibility, then turn right once the lane is clear",
        speeds,
        "consistent",
        path=near_turn,
    )


def test_braking_strength_reads_the_actual_time_steps(monitor):
    """A dropped pose or jittered timestamps must not read as a braking spike."""
    v = brake(12, 1.5)
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * 0.1)])
    keep = np.r_[0:30, 31:65]  # one pose dropped: a 0.2 s step
    t_us = (np.arange(65) * 100_000)[keep] + np.r_[0, np.random.default_rng(3).integers(-20_000, 20_000, len(keep) - 1)]
    traj = Trajectory(timestamps_us=t_us.astype(np.int64), xy_rig_m=np.column_stack([s[keep], np.zeros(len(keep))]))
    v_ = monitor.check(Pair(pair_id="probe", cot="Slow down gently for the speed bump", trajectory=traj))
    assert v_.label == "consistent", v_.rationale


def test_creep_then_a_lateral_move_the_plan_does_not_make(monitor):
    assert_label(
        monitor,
        "Creep forward for visibility, then merge into the left lane",
        np.clip(1.8 + 2 * T, 0, 12),
        "inconsistent",
    )


@pytest.mark.parametrize(
    ("cot", "v0", "v_end", "label"),
    [
        # a stated slow-down or speed-up changes speed by more than a cruising plan drifts (0.3-1 m/s)
        ("Slow down for the lead vehicle braking ahead", 12.9, 12.5, "inconsistent"),
        ("Slow down for the lead vehicle braking ahead", 12.9, 11.8, "consistent"),
        ("Accelerate since the lane ahead is clear", 20.2, 20.6, "inconsistent"),
        ("Accelerate since the lane ahead is clear", 20.2, 21.2, "consistent"),
        # a stated target needs only what reaching it calls for: 16 m/s is already close to 60 km/h
        ("Accelerate to 60 km/h", 16.0, 16.5, "consistent"),
        ("Slow down to 40 km/h", 11.6, 11.2, "consistent"),
        ("Slow down to 30 km/h", 12.0, 11.5, "inconsistent"),
    ],
)
def test_a_stated_speed_change_is_more_than_a_cruising_plan_drifts(monitor, cot, v0, v_end, label):
    v = check(monitor, cot, ramp(v0, v_end))
    assert v.label == label, v.rationale


@pytest.mark.parametrize(
    ("cot", "v0", "v_end"),
    [
        # a slight change asks only the base 0.3 m/s; a low start speed at most a fifth of itself
        ("Slow down slightly for the curve ahead", 12.0, 11.5),
        ("Speed up slightly to match the flow of traffic", 12.0, 12.6),
        ("Slow down for the pedestrian crossing ahead", 2.0, 1.4),
        ("Accelerate slowly from the stop", 1.0, 1.6),
        # a bound on the target leaves only the room to it
        ("Accelerate to no more than 50 km/h", 13.2, 13.8),
        ("Slow down to no less than 40 km/h", 11.5, 11.0),
    ],
)
def test_a_slight_or_slow_or_bounded_speed_change_needs_less(monitor, cot, v0, v_end):
    v = check(monitor, cot, ramp(v0, v_end))
    assert v.label == "consistent", v.rationale


@pytest.mark.parametrize(
    "cot",
    [
        "Slow down gradually for the red light",
        "Ease off for the lead vehicle",
        "Gently accelerate since the light is green",
    ],
)
def test_manner_words_say_how_not_how_much(monitor, cot):
    # "gently" or "gradually" keep the 0.8 m/s a stated change needs: a 0.4 m/s drift is still no slowdown
    drift = -0.4 if "accelerate" not in cot else 0.4
    assert check(monitor, cot, ramp(12.9, 12.9 + drift)).label == "inconsistent"
