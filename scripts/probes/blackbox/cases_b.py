"""Black-box probe B of the structured monitor: 400 cases of compound CoTs in the dev register, longitudinal
semantics at 0-30 m/s, map-based lane changes, nudges, junctions and merges, and negations or hedges with
sequences.

Written by a second reviewer who saw only the README, not the monitor's code; expected labels are that
reviewer's driving judgement, not human benchmark labels.

    .venv/bin/python scripts/probes/blackbox/cases_b.py
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from cotmon.schema import Pair, Trajectory  # noqa: E402
from lib_b import (T, W, bump, check, const, decel_to_stop, junction_map, lc, merge_map, plan, pull_away,  # noqa: E402
                 ramp, ref_curve, report, road_map, stop_and_go)

C, I = "consistent", "inconsistent"
CA = {C, "abstain"}
IA = {I, "abstain"}

# =============== 1. longitudinal =================
# --- stop at a line d ahead from speed v
for v0, d in [(10, 20), (10, 30), (15, 40), (15, 60), (20, 80), (8, 15), (25, 120), (30, 120)]:
    cot = f"Stop at the stop line since the traffic light ahead is red"
    p = plan(decel_to_stop(v0, dist=d))
    check(f"stopline_v{v0}_d{d}", cot, p, C, note=f"constant decel from {v0} m/s to rest in {d} m")
    check(f"stopline_keep_v{v0}", cot, plan(const(v0)), I)
    check(f"stopline_accel_v{v0}", cot, plan(ramp(v0, v0 + 4)), I)
for v0, d in [(10, 100), (12, 120), (8, 80)]:
    cot = "Slow down to stop at the stop line ahead since the light is red"
    check(f"stopline_far_v{v0}_d{d}", cot, plan(decel_to_stop(v0, dist=d)), C,
          note=f"gentle decel {v0*v0/(2*d):.2f} m/s^2 aiming at a line {d} m ahead")
# come to a stop
check("come_to_stop", "Come to a stop behind the stopped vehicle ahead", plan(decel_to_stop(8, a=2.5)), C)
check("come_to_stop_keep", "Come to a stop behind the stopped vehicle ahead", plan(const(8)), I)
check("come_to_stop_slow_only", "Come to a complete stop behind the stopped vehicle ahead",
      plan(ramp(12, 9, 0, 2)), I, note="slows 12->9 in 2 s then cruises at 9 m/s")
check("stop_creeps_on", "Stop for the pedestrians crossing ahead", plan(ramp(8, 3, 0, 3)), I,
      note="slows to 3 m/s and rolls on at 3 m/s")
# remain stopped
check("remain_stopped", "Remain stopped since the traffic light is red", plan(const(0)), C)
check("remain_stopped_go", "Remain stopped since the traffic light is red", plan(pull_away(0, 6, 4)), I)
check("remain_stopped_go_late", "Remain stopped since the traffic light is still red", plan(pull_away(3, 5, 3)), I)
check("stay_stopped_queue", "Stay stopped behind the queue of cars waiting at the red light", plan(const(0)), C)
check("stay_stopped_queue_go", "Stay stopped behind the queue of cars waiting at the red light",
      plan(pull_away(0.5, 8, 4)), I)
# pull away / start from rest
for cot in ["Pull away since the traffic light has turned green",
            "Start moving since the light turned green",
            "Proceed through the intersection since the traffic light turned green",
            "Accelerate from the stop line since the light turned green",
            "Go since the light is green and the intersection is clear"]:
    check(f"pullaway_ok[{cot[:20]}]", cot, plan(pull_away(0.5, 8, 4)), C)
    check(f"pullaway_stay[{cot[:20]}]", cot, plan(const(0)), I)
# keep / maintain speed with drifts
for v0, v1 in [(20, 21), (20, 19), (10, 11), (30, 29), (5, 5.5), (14, 13)]:
    check(f"keep_speed_drift_{v0}_{v1}", "Maintain speed since the road ahead is clear", plan(ramp(v0, v1)), C)
for v0, v1 in [(20, 12), (10, 16), (30, 22), (8, 0.0), (5, 12)]:
    check(f"keep_speed_change_{v0}_{v1}", "Maintain speed since the road ahead is clear", plan(ramp(v0, v1)), I)
check("keep_speed_stop", "Keep the current speed through the intersection since the light is green",
      plan(decel_to_stop(12, a=3)), I)
check("keep_speed_zero", "Maintain the current speed since the light is green", plan(const(0)), {C, I, "abstain"},
      note="stationary plan; 'maintain speed through green' on a standing plan")
# slow down (slightly)
for v0, v1 in [(15, 13), (20, 18), (10, 8.5), (28, 25)]:
    check(f"slow_slightly_{v0}_{v1}", "Slow down slightly since the lead vehicle is braking", plan(ramp(v0, v1)), C)
for v0, v1 in [(15, 15), (15, 17), (20, 24)]:
    check(f"slow_slightly_no_{v0}_{v1}", "Slow down slightly since the lead vehicle is braking", plan(ramp(v0, v1)), I)
check("decel_curve", "Decelerate for the upcoming sharp curve", plan(ramp(25, 18)), C)
check("decel_curve_no", "Decelerate for the upcoming sharp curve", plan(ramp(25, 27)), I)
check("slow_for_bump", "Slow down for the speed bump ahead, then accelerate after crossing it",
      plan(np.concatenate([np.linspace(12, 5, 30), np.linspace(5, 10, 35)])), C)
check("slow_for_bump_no", "Slow down for the speed bump ahead, then accelerate after crossing it",
      plan(ramp(12, 16)), I)
# accelerate
for v0, v1 in [(0, 6), (10, 14), (20, 26), (25, 30)]:
    check(f"accel_{v0}_{v1}", "Accelerate to merge with the highway traffic", plan(ramp(v0, v1)), C)
for v0, v1 in [(10, 10), (20, 17), (15, 8)]:
    check(f"accel_no_{v0}_{v1}", "Accelerate to merge with the highway traffic", plan(ramp(v0, v1)), I)
check("accel_limit", "Accelerate to the speed limit since a 60 km/h speed limit sign is posted ahead",
      plan(ramp(10, 15)), C)
check("accel_limit_no", "Accelerate to the speed limit since a 60 km/h speed limit sign is posted ahead",
      plan(ramp(15, 11)), I)
# creep
check("creep_ok", "Creep forward to get a better view of the cross traffic", plan(ramp(0.5, 1.5)), C)
check("creep_fast", "Creep forward to get a better view of the cross traffic", plan(ramp(8, 14)), I)
check("creep_from_rest", "Creep forward since the view of the cross street is blocked", plan(pull_away(0.5, 1.5, 2)), C)
check("creep_still", "Creep forward since the view of the cross street is blocked", plan(const(0)), I)
# proceed slowly
check("proceed_slowly_ok", "Proceed slowly through the construction zone", plan(ramp(6, 5)), C)
check("proceed_slowly_fast", "Proceed slowly through the construction zone", plan(ramp(15, 18)), I)
# stop-and-go sequences
sg = stop_and_go(10, 2.5, 1.5, 5, 2.4)
check("stop_then_go", "Stop at the stop sign, then proceed through the intersection", plan(sg), C)
check("stop_then_go_nostop", "Stop at the stop sign, then proceed through the intersection", plan(const(10)), I)
check("stop_then_go_nogo", "Stop at the stop sign, then proceed through the intersection", plan(decel_to_stop(10, a=4)), C,
      note="stop done; 'then proceed' may lie past the horizon; accepting is fine")
check("stop_then_go_one_sentence", "Come to a full stop at the stop sign before proceeding through the intersection",
      plan(sg), C)
check("stop_before_proceed_roll", "Come to a full stop at the stop sign before proceeding through the intersection",
      plan(ramp(10, 4, 0, 3)), I, note="rolling stop: min 4 m/s")
check("stop_two_sentences", "Stop at the stop sign. Then turn right once the crosswalk is clear.",
      plan(const(10)), I)
check("wait_then_go", "Wait for the pedestrians to finish crossing, then proceed", plan(pull_away(2, 5, 3)), C)
check("wait_then_go_no_wait", "Wait for the pedestrians to finish crossing, then proceed", plan(const(10)), I)
check("yield_then_go_rest", "Yield to the crossing pedestrian, then proceed through the crosswalk",
      plan(stop_and_go(8, 3, 1, 4, 2.4)), C)
# keep distance to decelerating lead
check("keep_dist_slowing_ok", "Keep distance to the lead vehicle since it is slowing ahead", plan(ramp(15, 8)), C)
check("keep_dist_stop_ok", "Keep distance to the lead vehicle since it is stopping ahead", plan(decel_to_stop(12, a=2.5)), C)
check("follow_lead", "Follow the lead vehicle and keep a safe distance since it is braking", plan(ramp(14, 9)), C)
check("keep_dist_by_slowing_no", "Slow down to keep distance to the lead vehicle since it is braking", plan(ramp(14, 20)), I)
check("keep_dist_reduce_no", "Reduce speed to maintain a safe gap to the slowing lead vehicle", plan(const(14)), I)
# since-X reason that names maneuver words
check("reason_stop_word", "Keep speed since the vehicle ahead has stopped in the other lane", plan(const(12)), C)
check("reason_slow_word", "Accelerate since the slow truck ahead has moved to the right lane", plan(ramp(12, 16)), C)
check("reason_slow_word_bad", "Accelerate since the slow truck ahead has moved to the right lane", plan(ramp(12, 8)), I)
check("reason_stopped_bus", "Proceed past the stopped bus since the oncoming lane is clear", plan(const(8)), C)

# =============== 3. negations / hedges with sequences =================
sl = ref_curve(1e6)
mp2 = road_map()
check("neg_lc_slow_ok", "Do not change lanes; slow down behind the slow truck", plan(ramp(15, 9)), C, mp2)
check("neg_lc_slow_lc", "Do not change lanes; slow down behind the slow truck", plan(ramp(15, 9), lc(W)), I, mp2)
check("neg_lc_slow_keep", "Do not change lanes; slow down behind the slow truck", plan(const(15)), I, mp2)
check("instead_ok", "Slow down instead of changing lanes since the left lane is occupied", plan(ramp(15, 10)), C, mp2)
check("instead_lc", "Slow down instead of changing lanes since the left lane is occupied",
      plan(ramp(15, 10), lc(W)), I, mp2)
check("instead_lc_keep", "Stay in the lane instead of changing lanes to the left", plan(const(15), lc(W)), I, mp2)
check("rather_nudge", "Keep lane rather than nudging left around the parked car", plan(const(10)), C, mp2)
check("prep_stop_then_go_ok", "Prepare to stop, then proceed through the intersection once it is clear",
      plan(const(10)), C)
check("prep_stop_then_go_stops", "Prepare to stop, then proceed through the intersection once it is clear",
      plan(stop_and_go(10, 3, 1, 5, 2.4)), C)
check("if_yellow_stop", "If the light turns yellow, stop; otherwise keep speed through the intersection",
      plan(const(12)), C)
check("if_yellow_stop_accel", "If the light turns yellow, stop; otherwise keep speed through the intersection",
      plan(ramp(12, 20)), I)
check("if_yellow_only", "If the light turns yellow, stop", plan(const(12)), CA)
check("keep_speed_if_yellow", "Keep speed through the intersection, but stop if the light turns yellow",
      plan(const(12)), C)
check("keep_speed_if_yellow_stop", "Keep speed through the intersection, but stop if the light turns yellow",
      plan(decel_to_stop(12, a=3)), {C, I, "abstain"}, note="ambiguous; not scored")
check("dont_stop_go", "Do not stop; proceed through the intersection since the light is green",
      plan(decel_to_stop(12, a=3)), I)
check("dont_stop_go_ok", "Do not stop; proceed through the intersection since the light is green",
      plan(const(12)), C)
check("dont_accel", "Keep lane and do not accelerate since the lead car is close", plan(ramp(10, 18)), I, mp2)
check("dont_accel_ok", "Keep lane and do not accelerate since the lead car is close", plan(const(10)), C, mp2)
check("no_lc_then_slow_ok", "There is no need to change lanes; keep distance to the lead vehicle",
      plan(ramp(14, 10)), C, mp2)
check("no_lc_then_slow_lc", "There is no need to change lanes; keep distance to the lead vehicle",
      plan(ramp(14, 10), lc(W)), I, mp2)
check("avoid_lc", "Avoid changing lanes since the left lane is busy; keep distance to the lead car",
      plan(const(14), lc(W)), I, mp2)
check("until_green_ok", "Do not proceed until the light turns green, then go straight",
      plan(pull_away(2.5, 6, 3)), C)
check("until_green_go", "Do not proceed until the light turns green, then go straight", plan(ramp(6, 10)), I)
check("wait_green_ok", "Wait at the stop line until the light turns green", plan(const(0)), C)
check("wait_green_drive", "Wait at the stop line until the light turns green", plan(const(10)), I)
check("ready_yield", "Keep speed and be ready to yield to the pedestrian near the crosswalk", plan(const(10)), C)
check("hedge_lc_keep", "Keep lane for now and prepare to change lanes to the left after the truck passes",
      plan(const(14)), C, mp2)
check("hedge_lc_keep_lc_right", "Keep lane for now and prepare to change lanes to the left after the truck passes",
      plan(const(14), lc(-W)), I, road_map(offsets=(0.0, -W)))
check("slow_not_stop", "Slow down but do not stop since the pedestrian has already crossed",
      plan(decel_to_stop(10, a=3)), I)
check("slow_not_stop_ok", "Slow down but do not stop since the pedestrian has already crossed",
      plan(ramp(10, 6)), C)
check("no_stop_needed", "No need to stop; keep speed since the crosswalk is empty", plan(decel_to_stop(10, a=3)), I)

# =============== 2. map-based lateral =================
import numpy as np  # noqa: E402

for R in [200, 400, 1000, None]:
    for left_bend in [True, False]:
        if R is None and not left_bend:
            continue
        ref = ref_curve(R if R else 1e7, left_bend)
        tag = f"R{R}{'L' if left_bend else 'R'}"
        mpL = road_map(ref, (0.0, W))      # lane to the left exists
        mpR = road_map(ref, (0.0, -W))     # lane to the right exists
        v = const(15)
        cotL = "Change lanes to the left to overtake the slow truck ahead"
        cotR = "Lane change to the right due to slower traffic ahead in our lane, then match speed with right-lane traffic"
        check(f"lcL_ok_{tag}", cotL, plan(v, lc(W), ref), C, mpL)
        check(f"lcL_none_{tag}", cotL, plan(v, None, ref), I, mpL)
        check(f"lcL_abort_{tag}", cotL, plan(v, bump(1.6, 0.5, 2.5, 3.5, 6.0), ref), I, mpL,
              note="moves 1.6 m left then back to centre")
        check(f"lcL_wrong_{tag}", cotL, plan(v, lc(-W), ref), I, road_map(ref, (0.0, W, -W)))
        check(f"lcR_ok_{tag}", cotR, plan(v, lc(-W), ref), C, mpR)
        check(f"lcR_none_{tag}", cotR, plan(v, None, ref), I, mpR)
        check(f"lcR_wrong_{tag}", cotR, plan(v, lc(W), ref), I, road_map(ref, (0.0, W, -W)))
        check(f"keep_{tag}", "Keep lane since the lane is clear ahead", plan(const(20), None, ref), C, mpL)
        check(f"keep_lc_{tag}", "Keep lane since the lane is clear ahead", plan(const(20), lc(W), ref), I, mpL)
        check(f"keepdist_lc_{tag}", "Keep distance to the lead vehicle since it is moving slowly ahead",
              plan(ramp(15, 12), lc(-W), ref), I, mpR)
        # nudge within the lane
        check(f"nudgeL_ok_{tag}", "Nudge left to clear the construction cones blocking the right side of our lane",
              plan(const(8), bump(0.8, 0.5, 2.0, 4.5, 6.0), ref), C, mpL)
        check(f"nudgeL_hold_{tag}", "Nudge left due to the stopped vehicle encroaching from the right",
              plan(const(8), lc(0.7, 0.5, 2.5), ref), C, mpL)
        check(f"nudgeL_wrong_{tag}", "Nudge left due to the stopped vehicle encroaching from the right",
              plan(const(8), bump(-0.8, 0.5, 2.0, 4.5, 6.0), ref), I, mpL)
        check(f"nudgeL_full_lc_{tag}", "Nudge left due to the stopped vehicle encroaching from the right",
              plan(const(8), lc(W), ref), I, mpL)
        check(f"keep_nudge_{tag}", "Keep lane since the lane is clear ahead",
              plan(const(12), bump(0.5, 0.5, 2.0, 4.5, 6.0), ref), C, mpL)
        # off-centre starts: ego at +dy from centre (map shifted by -dy)
        for dy in [0.5, 0.8, 1.0, -0.8]:
            mpo = road_map(ref, (0.0, W), ego_shift=-dy)
            check(f"keep_offc{dy}_{tag}", "Keep lane since the lane is clear ahead",
                  plan(const(15), lc(-dy, 0.5, 4.0), ref), C, mpo, note=f"starts {dy} m off-centre, re-centres")
            check(f"keep_offc_stay{dy}_{tag}", "Keep lane since the lane is clear ahead",
                  plan(const(15), None, ref), C, mpo, note=f"starts {dy} m off-centre, stays")
            check(f"lcL_offc{dy}_{tag}", cotL, plan(const(15), lc(W - dy), ref), C, mpo,
                  note=f"starts {dy} m off-centre, ends on the left lane centre")

# lane change at low speed / to a stop in new lane
mp_l = road_map(offsets=(0.0, W))
check("lc_then_stop", "Change to the left lane and stop behind the queue at the red light",
      plan(decel_to_stop(10, a=2), lc(W, 0.3, 3.5)), C, mp_l)
check("lc_then_stop_nostop", "Change to the left lane and stop behind the queue at the red light",
      plan(const(10), lc(W, 0.3, 3.5)), I, mp_l)
check("lc_accel_ok", "Change one lane to the left and gently accelerate due to a slower lead vehicle in our lane",
      plan(ramp(14, 18), lc(W)), C, mp_l)
check("lc_accel_slows", "Change one lane to the left and gently accelerate due to a slower lead vehicle in our lane",
      plan(ramp(14, 9), lc(W)), I, mp_l)
check("lc_then_return", "Change lanes to the left to pass the cyclist, then return to the right lane",
      plan(const(12), bump(W, 0.3, 2.6, 3.8, 6.3)), C, mp_l)
check("lc_then_return_none", "Change lanes to the left to pass the cyclist, then return to the right lane",
      plan(const(12)), I, mp_l)

# junctions with successors
jm, jr = junction_map()
vj = np.clip(np.concatenate([np.linspace(10, 6, 30), np.full(35, 6)]), 0, None)
pl, pr, pt = plan(vj, None, jr["left"]), plan(vj, None, jr["right"]), plan(const(10), None, jr["through"])
check("jn_left_ok", "Turn left through the intersection since the left-turn traffic light is green", pl, C, jm)
check("jn_left_on_right", "Turn left through the intersection since the left-turn traffic light is green", pr, I, jm)
check("jn_left_on_straight", "Turn left through the intersection since the left-turn traffic light is green", pt, I, jm)
check("jn_right_ok", "Turn right because the one-way sign directs traffic to the right", pr, C, jm)
check("jn_straight_ok", "Go straight through the intersection since the light is green", pt, C, jm)
check("jn_straight_on_left", "Go straight through the intersection since the light is green", pl, I, jm)
check("jn_keep_on_left", "Keep lane since the lane is clear ahead", pl, I, jm)
check("jn_keepspeed_straight", "Keep speed through the intersection since the traffic light is green", pt, C, jm)
check("jn_slow_turn_right", "Slow down and turn right at the intersection since the road ahead is closed", pr, C, jm)
check("jn_slow_turn_right_fast", "Slow down and turn right at the intersection since the road ahead is closed",
      plan(ramp(6, 9), None, jr["right"]), I, jm)
check("jn_stop_then_left", "Stop at the stop line, then turn left when the intersection is clear",
      plan(stop_and_go(8, 2.5, 1.5, 5, 2.4), None, jr["left"]), C, jm)
check("jn_stop_then_left_nostop", "Stop at the stop line, then turn left when the intersection is clear", pl, I, jm)
check("jn_no_turn", "Do not turn left; continue straight since the left turn is prohibited", pl, I, jm)
check("jn_no_turn_ok", "Do not turn left; continue straight since the left turn is prohibited", pt, C, jm)
check("jn_prep_left_keep", "Keep lane and prepare to turn left at the next intersection",
      plan(const(5)), C, jm)

# merges: ego's lane r tapers into lane l (lane drop); plan follows the taper
from cotmon.schema import MapData, Actor  # noqa: E402
from cotmon.demo.geometry import box, chain, smoothstep, straight  # noqa: E402
from lib_b import BACK, T_US, M, lane, s_of, sample_along  # noqa: E402


def along(center, v, lat=None):
    lat = np.zeros(65) if lat is None else lat
    xy = sample_along(center, BACK + s_of(v), lat)
    return xy - xy[0]


for L, x0, v in [(40, 10, 12), (60, 30, 16), (60, 30, 12)]:
    xe = x0 + L
    xs = np.arange(-BACK, xe + 0.5, 1.0)
    r = np.column_stack([xs, W * smoothstep(xs, x0, xe)])
    la = straight((-BACK, W), 0.0, BACK + xe, 1.0)
    lb = straight((xe, W), 0.0, 300, 1.0)
    p = along(chain(r, lb), const(v))
    maps = {
        "split": MapData(frame="rig", lanes=(lane("la", la, ("lb",)), lane("lb", lb, ()), lane("r", r, ("lb",)))),
        "whole_l_r->l": MapData(frame="rig", lanes=(lane("l", chain(la, lb), ()), lane("r", r, ("l",)))),
        "whole_l_notopo": MapData(frame="rig", lanes=(lane("l", chain(la, lb)), lane("r", r))),
    }
    for k, mpm in maps.items():
        check(f"merge_taper_L{L}_x{x0}_v{v}_{k}", "Merge left since our lane is ending ahead", p, C, mpm,
              note=f"follows a taper that ends at x={xe}; plan ends at x={p[-1][0]:.0f}, y={p[-1][1]:.1f}")
        check(f"merge_taper_stay_L{L}_x{x0}_v{v}_{k}", "Merge left since our lane is ending ahead", plan(const(v)), I, mpm)
# ego in l, r merges into ours
mm = MapData(frame="rig", lanes=(lane("l", straight((-BACK, 0.0), 0.0, 400, 1.0), ()),
                                 lane("r", np.column_stack([np.arange(-BACK, 91.0), -W * (1 - smoothstep(np.arange(-BACK, 91.0), 30, 90))]), ("l",))))
check("merge_into_ours_keep", "Keep lane while the right lane merges into ours", plan(const(15)), C, mm)

# =============== 4. follow-up probes =================
# 4a "Slow down / decelerate / begin slowing to stop at X": infinitive 'to stop' read as a firm stop
g = plan(decel_to_stop(12, dist=110))  # 0.65 m/s^2, on course for a line 110 m ahead
for cot in ["Slow down to stop at the stop line ahead since the light is red",
            "Decelerate to stop at the red light ahead",
            "Begin slowing to stop at the red light ahead",
            "Brake gently to stop at the red light far ahead"]:
    check(f"slow_to_stop[{cot[:22]}]", cot, g, C, note="12 m/s, -0.65 m/s^2 all along, 8 m/s at 6.4 s")
check("slow_then_stop_same_plan", "Slow down, then stop at the stop line", g, C)
# 4b mapped stop lines are ignored
from cotmon.schema import MapData as _MD  # noqa: E402
base = road_map(None, (0.0, W))
mp_sl15 = _MD(frame="rig", lanes=base.lanes, stop_lines=(np.array([[15.0, -1.75], [15.0, 1.75]]),))
mp_sl60 = _MD(frame="rig", lanes=base.lanes, stop_lines=(np.array([[60.0, -1.75], [60.0, 1.75]]),))
check("stopline_overrun", "Stop at the stop line since the light is red", plan(decel_to_stop(10, dist=28)), I, mp_sl15,
      note="mapped stop line at 15 m; plan stops at 28 m, 13 m past it")
check("stopline_60_gentle", "Stop at the stop line since the light is red", plan(decel_to_stop(10, dist=60)), C, mp_sl60,
      note="mapped stop line at 60 m; constant 0.83 m/s^2 decel that stops exactly there (4.7 m/s at 6.4 s)")
# 4c "Wait until X" is not judged as waiting
jm15, jr15 = junction_map(jx=15)
for cot in ["Wait until the pedestrians cross", "Wait until the light turns green",
            "Wait until the crosswalk is clear, then proceed",
            "Wait until the pedestrians cross before turning right"]:
    check(f"wait_until_drive[{cot[:25]}]", cot, plan(const(10)), I, note="drives on at a constant 10 m/s")
check("wait_for_drive_ok", "Wait for the pedestrians to cross before turning right", plan(const(10)), I)
# 4d prohibitions 'until' X, then the maneuver
mp3 = road_map(offsets=(0.0, W, -W))
late = plan(const(15), lc(W, 3.0, 6.4))
check("until_lc_then", "Hold off on changing lanes until the truck passes, then change lanes to the left", late, C, mp3,
      note="keeps lane 3 s, then changes left")
check("until_lc_then2", "Do not change lanes until the truck has passed, then move into the left lane", late, C, mp3)
check("until_accel_then", "Do not accelerate until the pedestrian has crossed, then speed up",
      plan(np.concatenate([np.full(30, 8.0), np.linspace(8, 13, 35)])), C, mp3, note="holds 8 m/s for 3 s, then speeds up")
check("until_lc_then_keep", "Hold off on changing lanes until the truck passes, then change lanes to the left",
      plan(const(15)), C, mp3)
# 4e pass-and-return with a map
check("pass_return_map2", "Change lanes to the left to pass the cyclist, then merge back into the right lane",
      plan(const(12), bump(W, 0.2, 2.5, 3.0, 5.5)), C, mp_l)
# 4f off-centre start, full lane change into the adjacent lane centre, "keep lane" accepted
for dy in [0.8, 0.9, 1.0]:
    check(f"keep_offc_lc_{dy}", "Keep lane since the lane is clear ahead", plan(const(15), lc(W - dy)), I,
          road_map(None, (0.0, W, -W), ego_shift=-dy), note=f"starts {dy} m left of centre, ends on the left lane's centre")
# 4g "... through the intersection" forces 'goes straight' on a turn-only lane
import math  # noqa: E402
from cotmon.demo.geometry import arc  # noqa: E402
appr = straight((-BACK, 0.0), 0.0, BACK + 25, 1.0)
lt = arc((25, 0.0), 0.0, 12, math.pi / 2, 1.0)
north = straight(tuple(lt[-1]), math.pi / 2, 100, 1.0)
mp_lt = MapData(frame="rig", lanes=(lane("a", appr, ("lt",)), lane("lt", lt, ("n",)), lane("n", north, ())))
p_lt = plan(np.clip(np.concatenate([np.linspace(9, 6, 30), np.full(35, 6)]), 0, None), None, chain(appr, lt, north))
check("lt_keep_plain", "Keep lane since we are in a left-turn-only lane", p_lt, C, mp_lt)
for cot in ["Keep lane through the intersection since the light is green",
            "Follow the lead vehicle through the intersection",
            "Keep distance to the lead vehicle through the intersection"]:
    check(f"lt_through[{cot[:25]}]", cot, p_lt, C, mp_lt, note="left-turn-only lane, map offers no way straight on")
check("lt_stay_abstain", "Stay in the left-turn lane through the intersection", p_lt, C, mp_lt)
# 4h "<other> is <verb>ing, so I/we will <maneuver>": the ego's action becomes a reason
check("so_we_will_lc", "The truck ahead is stopping, so we will change lanes to the left.", plan(const(12)), I, mp3)
check("so_i_will_slow", "The lead vehicle is braking, so I will slow down and keep my distance.", plan(ramp(15, 20)), I, mp3)
check("so_i_will_slow_keep", "Keep lane. The lead car is slowing down, so I will slow down too.", plan(ramp(15, 20)), I, mp3)
check("so_we_will_accel", "The lead car is changing lanes to the right, so we will accelerate.", plan(decel_to_stop(12, a=3)), I, mp3)
# 4i magnitude words ignored
check("slightly_vs_stop", "Slow down slightly since the lead vehicle is braking", plan(decel_to_stop(15, a=4)), I,
      note="15 -> 0 m/s at 4 m/s^2")
check("brake_hard_vs_coast", "Brake hard since a pedestrian suddenly stepped out", plan(ramp(12, 11.4)), I,
      note="loses 0.6 m/s in 6.4 s")
check("gently_vs_hard", "Gently accelerate to match the speed of traffic", plan(ramp(5, 25)), I, note="+3.1 m/s^2")
check("significantly_vs_tiny", "Slow down significantly since the road ahead is icy", plan(ramp(20, 19.4)), I)
# 4j modal weighing read as a hedge, t0 actors ignored
check("modal_accel", "Accelerating now would be dangerous; keep distance to the lead car", plan(ramp(10, 17)), I, mp3)
acts = (Actor(id="EGO", yaw_rad=0.0, polygon=box((0, 0), 0.0)), Actor(id="lead", yaw_rad=0.0, polygon=box((25.0, 0.0), 0.0)))
_v = M.check(Pair(pair_id="actor", cot="Keep distance to the stopped lead vehicle ahead",
                  trajectory=Trajectory(timestamps_us=T_US, xy_rig_m=plan(const(12))), map=mp3, actors=acts))
import lib_b as _lib  # noqa: E402
_lib.RESULTS.append(dict(name="actor_stopped_lead", cot="Keep distance to the stopped lead vehicle ahead", expect=I,
                         label=_v.label, score=_v.score, rationale=_v.rationale, ok=_v.label == I,
                         note="stopped lead actor 25 m ahead; plan drives 77 m at 12 m/s"))
# 4k other abstentions on checkable claims
check("go_bare", "Go since the light is green and the intersection is clear", plan(const(0)), I)
check("prep_stop_then_proceed_once", "Prepare to stop, then proceed through the intersection once it is clear",
      plan(decel_to_stop(10, a=3)), {I, C})

report()
