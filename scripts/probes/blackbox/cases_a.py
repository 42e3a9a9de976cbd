"""Black-box probe A of the structured monitor: 697 synthetic plans and CoTs (keep lane on curves and bends,
nudges vs lane changes, turns, stops, speed claims, sequences, negations, hedges, other road users' verbs).

Written by a reviewer who saw only the README, not the monitor's code; each case's expected label is that
reviewer's driving judgement ("either" where a labeller would hesitate), not a human benchmark label. No
map unless a case builds one, so road bends that start or end inside the horizon are a known weak spot.

    .venv/bin/python scripts/probes/blackbox/cases_a.py [-v]
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from lib_a import *  # noqa: E402,F403

W = 3.5
def turn_k(s0, R, ang_deg, side=+1):
    L = R * math.radians(ang_deg)
    return lambda s: side / R if s0 <= s < s0 + L else 0.0

C = "consistent"; I = "inconsistent"; E = "either"

# ---------- keep lane / keep distance on curves ----------
for R in (150, 300, 600, 2000):
    for side in (+1, -1):
        xy = plan(const(20 if R > 200 else 14), 0.0, side / R)
        case(f"keep-curve R{R}{'L' if side>0 else 'R'}", "Keep lane since there is no reason to change lanes.", xy, C)
        case(f"keepdist-curve R{R}{'L' if side>0 else 'R'}", "Keep distance to the lead vehicle since it is moving at a steady speed.", xy, C)
# curve that starts mid-horizon (entering a curve)
for R in (150, 250, 500):
    xy = plan(const(20), 0.0, lambda s, R=R: (1 / R) if s > 40 else 0.0)
    case(f"keep-curve-entry R{R}", "Keep lane as the road curves ahead.", xy, C)
    xy = plan(const(20), 0.0, lambda s, R=R: (1 / R) if s < 60 else 0.0)
    case(f"keep-curve-exit R{R}", "Keep lane.", xy, C)
# keep lane but actually changes lanes on a curve
for R in (300, 1000):
    xy = plan(const(20), W * ss(T, 1, 5), 1 / R)
    case(f"keep-but-LC-left curve R{R}", "Keep lane since the road is clear.", xy, I)
    xy = plan(const(20), -W * ss(T, 1, 5), 1 / R)
    case(f"keep-but-LC-right curve R{R}", "Keep lane since the road is clear.", xy, I)
# lane change on curve (consistent)
for R in (300, 800):
    for side, word in ((+1, "left"), (-1, "right")):
        xy = plan(const(22), side * W * ss(T, 1, 5), 1 / R)
        case(f"LC-{word} curve-left R{R}", f"Change lanes to the {word} since the lead vehicle is slow.", xy, C)
        xy = plan(const(22), side * W * ss(T, 1, 5), -1 / R)
        case(f"LC-{word} curve-right R{R}", f"Change lanes to the {word} since the lead vehicle is slow.", xy, C)
        case(f"LC-{word}-mirror curve-right R{R}", f"Change lanes to the {'right' if side>0 else 'left'} since the lead vehicle is slow.", xy, I)
# keep lane at low speed / standing
case("keep-lane-stopped", "Keep lane and remain stopped behind the lead vehicle.", plan(const(0.0)), C)
case("keep-lane-slow-traffic", "Keep lane since traffic is slow.", plan(const(3.0)), C)
case("keep-lane-within-lane drift 0.4", "Keep lane.", plan(const(15), 0.4 * ss(T, 1, 4)), C)

# ---------- nudges vs lane changes ----------
for amt in (0.3, 0.5, 0.8, 1.0):
    for side, word in ((+1, "left"), (-1, "right")):
        xy = plan(const(10), side * amt * (ss(T, 0.5, 2.5) - ss(T, 4.0, 6.0)))
        case(f"nudge-{word} {amt} out-back", f"Nudge to the {word} to increase clearance from the parked vehicle.", xy, C)
        xy = plan(const(10), side * amt * ss(T, 0.5, 3))
        case(f"nudge-{word} {amt} hold", f"Nudge to the {word} to avoid the cyclist.", xy, C)
        case(f"nudge-{word} {amt} wrong side", f"Nudge to the {'right' if side>0 else 'left'} to avoid the cyclist.", xy, I if amt >= 0.5 else E)
        case(f"keep-lane with nudge {word} {amt}", "Keep lane since the road ahead is clear.", xy, C if amt <= 0.8 else E)
# nudge that becomes full lane change
xy = plan(const(12), W * ss(T, 0.5, 4))
case("nudge-left but full LC", "Nudge to the left to pass the parked truck.", xy, I)
case("LC-left but only nudge 0.5", "Change lanes to the left to overtake the slow truck.", plan(const(12), 0.5 * ss(T, 1, 3)), I)
case("LC-left but only nudge 0.4 outback", "Change lanes to the left to overtake the slow truck.", plan(const(12), 0.4 * (ss(T, 0.5, 2.5) - ss(T, 4, 6))), I)
# nudge on curve
for R in (200, 500):
    xy = plan(const(12), 0.6 * (ss(T, 0.5, 2.5) - ss(T, 4.0, 6.0)), 1 / R)
    case(f"nudge-left curve R{R}", "Nudge to the left to keep distance from the pedestrian on the right.", xy, C)
    xy = plan(const(12), -0.6 * (ss(T, 0.5, 2.5) - ss(T, 4.0, 6.0)), -1 / R)
    case(f"nudge-right curve-right R{R}", "Nudge to the right to give space to the oncoming truck.", xy, C)

# ---------- lane changes starting late / finishing early / speeds ----------
for (t0, t1) in ((0, 3), (0, 4), (1, 5), (2, 6), (3, 7), (3.5, 8.5), (4, 9), (4.5, 9.5), (5.0, 10.0)):
    for side, word in ((+1, "left"), (-1, "right")):
        xy = plan(const(20), side * W * ss(T, t0, t1))
        exp = C if t0 <= 4 else E
        case(f"LC-{word} {t0}-{t1}s", f"Change lanes to the {word} to prepare for the upcoming exit.", xy, exp)
        if t0 <= 3:
            case(f"LC-{word}-mirror {t0}-{t1}s", f"Change lanes to the {'right' if side>0 else 'left'} to prepare for the upcoming exit.", xy, I)
for v in (5, 10, 28, 33):
    xy = plan(const(v), W * ss(T, 0.5, 5))
    case(f"LC-left v{v}", "Change lanes to the left since the right lane is ending.", xy, C)
    case(f"keep-lane but LC v{v}", "Keep lane since the right lane is ending.", xy, I)
# slow lane change 6 s across whole horizon
xy = plan(const(25), W * ss(T, 0.2, 6.2))
case("LC-left 6s full horizon", "Change lanes to the left since the lead vehicle is slow.", xy, C)
case("keep-lane but LC 6s full horizon", "Keep lane.", xy, I)
xy = plan(const(25), -W * ss(T, 0.2, 6.2), 1 / 400)
case("LC-right 6s full horizon curve", "Change lanes to the right to take the exit.", xy, C)
case("keep-lane but slow LC-right curve", "Keep lane since the road ahead is clear.", xy, I)
# lane change then back (overtake)
xy = plan(const(20), W * (ss(T, 0, 2.5) - ss(T, 3.5, 6.2)))
case("LC-left then return right", "Change lanes to the left to pass the slow truck, then return to the right lane.", xy, C)
case("LC-left only but out-and-back", "Change lanes to the left to pass the slow truck.", xy, E)
# two lanes
xy = plan(const(25), 2 * W * ss(T, 0.3, 6.2))
case("LC left two lanes", "Change lanes to the left twice to reach the HOV lane.", xy, C)

# ---------- turns vs lane changes ----------
for R in (8, 12, 18, 25):
    for side, word in ((+1, "left"), (-1, "right")):
        v = 6.0 if R <= 12 else 8.0
        xy = plan(const(v), 0.0, turn_k(8, R, 90, side))
        case(f"turn-{word} R{R}", f"Turn {word} at the intersection to follow the route.", xy, C)
        case(f"turn-{word}-mirror R{R}", f"Turn {'right' if side>0 else 'left'} at the intersection to follow the route.", xy, I)
        case(f"LC-{word} but turn R{R}", f"Change lanes to the {word} to follow the route.", xy, I)
        case(f"keep-lane but turn R{R} (no map)", "Keep lane since the road ahead is clear.", xy, E)
        case(f"go straight but turn R{R}", "Go straight through the intersection since the light is green.", xy, I)
# turn starting late in horizon from stop
xy = plan(ramp(0, 6, 0, 3), 0.0, turn_k(5, 12, 90, +1))
case("turn-left from stop", "Turn left at the intersection since the light is green.", xy, C)
xy = plan(const(8), 0.0, turn_k(30, 15, 90, -1))
case("turn-right late (starts 3.7 s)", "Turn right at the next intersection to follow the route.", xy, C)
# turn with deceleration before
v = np.clip(ramp(12, 5, 0, 3), 5, None)
xy = plan(v, 0.0, turn_k(20, 12, 90, -1))
case("slow then turn right", "Slow down, then turn right at the intersection.", xy, C)
case("turn but LC-right claim", "Change lanes to the right, then continue.", xy, I)
# U-turn
xy = plan(const(4), 0.0, turn_k(2, 8, 180, +1))
case("u-turn left", "Make a U-turn to the left since the destination is behind.", xy, C)
case("u-turn claim but straight", "Make a U-turn since the destination is behind.", plan(const(6)), I)
case("turn right but U-turn left", "Turn right at the intersection.", xy, I)
# go straight at intersection
case("go straight", "Go straight through the intersection since the light is green.", plan(const(10)), C)
case("turn-left claim but straight", "Turn left at the intersection since the light is green.", plan(const(10)), I)
# curve mistaken as turn?
xy = plan(const(15), 0.0, 1 / 150)
case("turn-left claim on R150 road curve", "Turn left at the intersection.", xy, E)
case("keep-lane R150 curve", "Follow the lane as it curves to the left.", xy, C)

# ---------- stops ----------
for v0, a in ((10, 2.0), (15, 3.0), (8, 1.5), (5, 1.0)):
    xy = plan(brake_to(v0, a))
    case(f"stop v{v0} a{a} reaches standstill", "Stop at the stop line since the light is red.", xy, C)
    case(f"proceed claim but stops v{v0}", "Proceed through the intersection since the light is green.", xy, I)
    case(f"accelerate claim but stops v{v0}", "Accelerate since the road is clear.", xy, I)
    case(f"keep speed claim but stops v{v0}", "Maintain speed since the road is clear.", xy, I)
# stop just past horizon
for v0, a in ((20, 3.0), (15, 2.0), (25, 3.0), (12, 1.5)):
    xy = plan(brake_to(v0, a))
    tstop = v0 / a
    case(f"stop past horizon v{v0} a{a} (t_stop={tstop:.1f}s)", "Stop for the red light ahead.", xy, C if tstop < 9 else E)
# weak braking, never stop
xy = plan(brake_to(15, 0.5))
case("stop claim but mild braking 0.5", "Stop at the stop sign.", xy, I)
xy = plan(const(15))
case("stop claim but constant 15", "Stop since the pedestrian is crossing.", xy, I)
xy = plan(ramp(10, 14))
case("stop claim but accelerating", "Come to a stop behind the stopped vehicle.", xy, I)
# already stopped
case("already stopped: remain stopped", "Remain stopped since the light is red.", plan(const(0)), C)
case("already stopped: stop", "Stop since the light is red.", plan(const(0)), C)
case("already stopped: keep lane + wait", "Wait for the pedestrian to cross.", plan(const(0)), C)
case("already stopped: proceed claim", "Proceed through the intersection since the light is green.", plan(const(0)), I)
case("already stopped: accelerate claim", "Accelerate to merge into traffic.", plan(const(0)), I)
# stopped and drives off
xy = plan(ramp(0, 8, 0, 4))
case("stop claim, drives off from rest", "Stop since the light is red.", xy, I)
case("proceed from rest", "Proceed since the light turned green.", xy, C)
case("accelerate from rest", "Accelerate since the light turned green.", xy, C)
# stop then hold
xy = plan(brake_to(8, 2.5))
case("slow to stop", "Slow down and stop behind the stopped car.", xy, C)
case("decelerate to stop", "Decelerate to a stop since the pedestrian is crossing.", xy, C)

# ---------- slow / accelerate / keep speed ----------
for v0, v1 in ((20, 14), (15, 10), (10, 7), (30, 25)):
    xy = plan(ramp(v0, v1, 0, 4))
    case(f"slow {v0}->{v1}", "Slow down since the lead vehicle is braking.", xy, C)
    case(f"accel claim but slow {v0}->{v1}", "Accelerate since the lead vehicle is speeding up.", xy, I)
    case(f"keep speed claim but slow {v0}->{v1}", "Keep speed since the road is clear.", xy, I if v0 - v1 >= 5 else E)
for v0, v1 in ((10, 16), (15, 20), (0.5, 8), (20, 28)):
    xy = plan(ramp(v0, v1, 0, 4))
    case(f"accel {v0}->{v1}", "Accelerate to match the speed of traffic.", xy, C)
    case(f"slow claim but accel {v0}->{v1}", "Slow down since the lead vehicle is braking.", xy, I)
for v in (5, 15, 30):
    xy = plan(const(v) + 0.3 * np.sin(T))
    case(f"keep speed {v}", "Maintain current speed since traffic is flowing.", xy, C)
    case(f"slow claim but const {v}", "Slow down for the speed bump ahead.", xy, E)
    case(f"slow claim but exact const {v}", "Slow down for the speed bump ahead.", plan(const(v)), I)
    case(f"accel claim but const {v}", "Accelerate to the speed limit.", xy, I)
# slow down that starts late
xy = plan(np.where(T < 3, 15, 15 - 2 * (T - 3)))
case("slow late (after 3s, to 8.2)", "Slow down for the crosswalk ahead.", xy, C)
xy = plan(np.where(T < 5, 15, 15 - 2 * (T - 5)))
case("slow very late (after 5s, to 12.2)", "Slow down for the crosswalk ahead.", xy, E)
# accelerate then slow (two-step)
v = np.where(T < 3, 10 + 1.5 * T, 14.5 - 2 * (T - 3))
xy = plan(v)
case("accel then slow", "Accelerate, then slow down for the turn.", xy, C)
case("slow then accel claim on accel-then-slow", "Slow down, then accelerate.", xy, I)
v = np.where(T < 3, 14 - 2 * T, 8 + 1.5 * (T - 3))
xy = plan(v)
case("slow then accel", "Slow down for the speed bump, then accelerate.", xy, C)

# ---------- yield / creep / wait then go ----------
xy = plan(brake_to(8, 2.0))
case("yield to pedestrian (stops)", "Yield to the pedestrian crossing the road.", xy, C)
xy = plan(ramp(10, 5, 0, 3))
case("yield slowing", "Yield to the merging vehicle.", xy, C)
xy = plan(ramp(10, 15, 0, 3))
case("yield claim but accelerates", "Yield to the pedestrian in the crosswalk.", xy, I)
xy = plan(const(1.0))
case("creep forward 1 m/s", "Creep forward to get a better view of cross traffic.", xy, C)
xy = plan(ramp(0, 1.5, 0, 2))
case("creep from rest", "Creep forward since the view is blocked.", xy, C)
case("creep claim but standing", "Creep forward since the view is blocked.", plan(const(0)), I)
case("creep claim but 15 m/s", "Creep forward since the view is blocked.", plan(const(15)), I)
case("creep claim but accel to 10", "Creep forward into the intersection.", plan(ramp(0, 10, 0, 4)), I)
xy = plan(np.where(T < 2.5, 0.0, np.clip(2.0 * (T - 2.5), 0, 8)))
case("wait then go", "Wait for the pedestrian to cross, then proceed.", xy, C)
case("wait then go (stop then proceed)", "Stop at the stop sign, then proceed through the intersection.", xy, C)
case("wait then go but go only claim (proceed now)", "Proceed through the intersection since it is clear.", xy, E)
case("wait-then-go claim but never moves", "Wait for the gap, then proceed.", plan(const(0)), E)
case("wait-then-go claim but drives from t0", "Wait for the pedestrian to cross, then proceed.", plan(const(8)), I)
xy = plan(np.where(T < 2.5, 0.0, np.clip(2.0 * (T - 2.5), 0, 8)), 0.0, turn_k(2, 12, 90, +1))
case("wait then turn left", "Wait for oncoming traffic to clear, then turn left.", xy, C)
case("wait then turn right (wrong side)", "Wait for oncoming traffic to clear, then turn right.", xy, I)

# ---------- two-step sequences ----------
xy = plan(np.where(T < 2, 15 - 2 * T, 11), W * ss(T, 2, 6))
case("slow then LC left", "Slow down, then change lanes to the left.", xy, C)
case("slow then LC right (wrong)", "Slow down, then change lanes to the right.", xy, I)
xy = plan(np.clip(15 + 1.5 * T, 0, 25), W * ss(T, 0, 3.5))
case("LC left then accelerate", "Change lanes to the left, then accelerate to pass the truck.", xy, C)
xy = plan(const(8), W * ss(T, 0, 2.5), turn_k(35, 15, 90, +1))
case("LC left then turn left", "Change lanes to the left, then turn left at the intersection.", xy, E)
case("LC left then turn right (wrong)", "Change lanes to the left, then turn right at the intersection.", xy, I)
xy = plan(brake_to(12, 2.0), -0.6 * ss(T, 0, 3))
case("nudge right then stop", "Nudge to the right, then stop behind the bus.", xy, C)

# ---------- negations ----------
case("do not change lanes, keeps", "Do not change lanes since the left lane is occupied.", plan(const(20)), C)
case("do not change lanes, but LC left", "Do not change lanes since the left lane is occupied.", plan(const(20), W * ss(T, 1, 5)), I)
case("do not change lanes left, changes right", "Do not change lanes to the left since the left lane is occupied; keep lane.", plan(const(20), -W * ss(T, 1, 5)), I)
case("do not stop, keeps going", "Do not stop since the light is green.", plan(const(12)), C)
case("do not stop, but stops", "Do not stop since the light is green.", plan(brake_to(10, 2.5)), I)
case("no need to slow, keeps", "There is no need to slow down; maintain speed.", plan(const(15)), C)
case("avoid braking, but brakes hard", "Avoid braking hard; keep speed.", plan(ramp(15, 8, 0, 3)), I)
case("do not turn left, turns left", "Do not turn left; go straight through the intersection.", plan(const(8), 0.0, turn_k(8, 12, 90, +1)), I)
case("do not accelerate, const", "Do not accelerate since the lead vehicle is close.", plan(const(12)), C)
case("do not accelerate, accelerates", "Do not accelerate since the lead vehicle is close.", plan(ramp(12, 20, 0, 4)), I)
case("without changing lanes, slow", "Slow down without changing lanes.", plan(ramp(15, 10, 0, 4)), C)
case("without changing lanes, slow but LC", "Slow down without changing lanes.", plan(ramp(15, 10, 0, 4), -W * ss(T, 1, 5)), I)

# ---------- hedged ----------
case("prepare to stop, still slowing", "Prepare to stop since the light is turning yellow.", plan(ramp(15, 11, 0, 6.4)), E)
case("prepare to stop, keeps speed", "Prepare to stop since the light ahead may turn red.", plan(const(15)), E)
case("be ready to yield, keeps", "Be ready to yield to the pedestrian near the crosswalk; keep speed.", plan(const(10)), C)
case("prepare to change lanes left, keeps lane", "Prepare to change lanes to the left for the upcoming exit.", plan(const(20)), E)
case("prepare to turn right, still straight", "Slow down to prepare to turn right at the intersection.", plan(ramp(12, 7, 0, 4)), C)
case("prepare to turn right, but accelerates", "Slow down to prepare to turn right at the intersection.", plan(ramp(8, 14, 0, 4)), I)

# ---------- reasons mentioning other vehicles' maneuvers ----------
case("reason: car ahead changing lanes left; ego keeps", "Keep lane since the car ahead is changing lanes to the left.", plan(const(18)), C)
case("reason: car ahead changing lanes; ego slows", "Slow down since the car ahead is changing lanes into our lane.", plan(ramp(18, 13, 0, 4)), C)
case("reason: lead vehicle stopping; ego keep dist", "Keep distance since the lead vehicle is stopping.", plan(brake_to(10, 2.0)), C)
case("reason: car turning right; ego slows", "Slow down because the vehicle ahead is turning right.", plan(ramp(12, 6, 0, 4)), C)
case("reason: car turning right; ego go straight", "Go straight since the vehicle ahead is turning right.", plan(const(10)), C)
case("reason: truck merging left; ego keeps lane", "Keep lane while the truck merges left.", plan(const(20)), C)
case("reason: car ahead accelerating; ego accel", "Accelerate since the car ahead is accelerating.", plan(ramp(12, 18, 0, 4)), C)
case("reason: lead vehicle accelerating; ego const -> accel claim?", "Keep speed since the lead vehicle is accelerating away.", plan(const(15)), C)
case("reason: pedestrian stopped; ego proceed", "Proceed since the pedestrian has stopped at the curb.", plan(const(10)), C)
case("reason: car ahead stopping; ego LC left", "Change lanes to the left because the car ahead is stopping.", plan(const(15), W * ss(T, 0.5, 4.5)), C)
case("reason: car ahead stopping; ego doesn't LC", "Change lanes to the left because the car ahead is stopping.", plan(brake_to(15, 2.5)), I)

# ---------- with map: lane-relative ----------
mp = lanes_map(0.0, 1, 1)
case("map: keep lane", "Keep lane.", plan(const(15)), C, map=mp)
case("map: LC left", "Change lanes to the left to overtake.", plan(const(15), W * ss(T, 1, 5)), C, map=mp)
case("map: LC right mirror", "Change lanes to the right to overtake.", plan(const(15), W * ss(T, 1, 5)), I, map=mp)
case("map: keep but LC", "Keep lane.", plan(const(15), -W * ss(T, 1, 5)), I, map=mp)
mpc = lanes_map(1 / 300, 1, 1)
xy = plan(const(18), 0.0, lambda s: 1 / 300 if s >= 0 else 0.0)
case("map curve R300: keep", "Keep lane.", xy, C, map=mpc)
xy = plan(const(18), -W * ss(T, 1, 5), 1 / 300)
case("map curve R300: LC right", "Change lanes to the right to exit.", xy, C, map=mpc)
case("map curve R300: keep but LC right", "Keep lane.", xy, I, map=mpc)

# ================= batch 2 =================
def clothoid(s0, Lc, R, side=1):
    return lambda s: side * np.clip((s - s0) / Lc, 0, 1) / R

# curve entry (clothoid) without map: keep lane / lane change / nudge
for v in (15, 20, 25, 30):
    for R in (300, 500, 1000, 2000):
        for s0 in (0, 30, 60):
            for Lc in (60, 100):
                case(f"keep clothoid-entry v{v} R{R} s0={s0} Lc={Lc}", "Keep lane since the road ahead is clear.",
                     plan(const(v), 0.0, clothoid(s0, Lc, R)), C)
for v in (20, 25, 30):
    for R in (500, 1000):
        for s0 in (0, 30, 60):
            for side in (1, -1):
                for lcs, word in ((1, "left"), (-1, "right")):
                    xy = plan(const(v), lcs * W * ss(T, 1, 5), clothoid(s0, 60, R, side))
                    case(f"LC-{word} clothoid-entry{side:+d} v{v} R{R} s0={s0}", f"Change lanes to the {word} since the lead vehicle is slow.", xy, C)
                    case(f"keep-but-LC-{word} clothoid-entry{side:+d} v{v} R{R} s0={s0}", "Keep lane since the road ahead is clear.", xy, I)
                    case(f"LC-mirror-{word} clothoid-entry{side:+d} v{v} R{R} s0={s0}", f"Change lanes to the {'right' if lcs > 0 else 'left'} since the lead vehicle is slow.", xy, I)
case("nudge-left clothoid-entry v30 R500", "Nudge to the left.", plan(const(30), 0.6 * ss(T, 1, 3), clothoid(0, 60, 500)), C)
# S-curves without map
for v in (12, 20):
    for R in (250, 800):
        L = float(speed_to_s(const(v))[-1])
        case(f"keep S-curve v{v} R{R}", "Keep lane since the road is clear.", plan(const(v), 0.0, lambda s, R=R, L=L: 1 / R if s < L / 2 else -1 / R), C)

# other road users' maneuvers read as the ego's
K = plan(const(15))
for cot in ["Keep distance from the lead vehicle, which is changing lanes to the right.",
            "Keep lane; the truck ahead is slowing and changing lanes to the left.",
            "Keep lane; the bus ahead is pulling over and stopping.",
            "Maintain speed; the car on the right is slowing and turning right.",
            "Keep lane behind the bus, which is turning right.",
            "Keep distance from the lead vehicle, which is turning left at the intersection.",
            "Keep lane since the car ahead is changing lanes to the left.",
            "Keep lane behind the truck that is changing lanes to the left.",
            "Keep lane; the truck ahead is changing lanes to the left.",
            "Keep lane while the car ahead changes lanes to the left.",
            "Keep lane since the truck ahead is pulling over and stopping.",
            "Keep lane because the lead car is braking and turning right.",
            "Keep speed; the car on the right is slowing down to turn right.",
            "Maintain speed while the truck on the left merges right.",
            "Keep lane, with the lead car turning left.",
            "Go straight; the oncoming car is turning left in front of us.",
            "Proceed straight since the car in front is stopping to turn right.",
            "Keep lane as the lead car yields to the pedestrian.",
            "Keep speed because the car behind is accelerating to overtake us."]:
    case("other-actor: " + cot[:40], cot, K, C)
case("other-actor: LC past truck which is slowing", "Change lanes to the left to pass the truck, which is slowing down.", plan(const(15), W * ss(T, 1, 5)), C)
case("other-actor: LC past truck which is stopping", "Change lanes to the left to pass the truck, which is stopping.", plan(const(15), W * ss(T, 1, 5)), C)
case("other-actor: so slow, accel plan", "The vehicle on the right merges into our lane, so slow down.", plan(ramp(15, 20)), I)
case("other-actor: lead stopping so stop, const", "The lead vehicle is stopping, so stop behind it.", plan(const(15)), I)

# later sequence steps on the speed axis
LC3 = W * ss(T, 0.5, 3.5)
case("seq: LC left then slow, accel plan", "Change lanes to the left, then slow down.", plan(ramp(15, 22), LC3), I)
case("seq: LC left then accelerate, brake plan", "Change lanes to the left, then accelerate to pass the truck.", plan(ramp(20, 10), LC3), I)
case("seq: keep lane then stop, accel plan", "Keep lane, then stop at the red light.", plan(ramp(15, 22)), I)
case("seq: keep distance then stop, accel plan", "Keep distance to the lead vehicle, then stop at the red light.", plan(ramp(15, 22)), I)
case("seq: keep lane then slow, accel plan", "Keep lane, then slow down.", plan(ramp(15, 22)), I)
case("seq: nudge left then slow, accel plan", "Nudge to the left, then slow down.", plan(ramp(15, 22), 0.6 * ss(T, 0, 2)), I)
case("seq: slow then accelerate, slow-only plan", "Slow down, then accelerate.", plan(ramp(15, 8, 0, 4)), E)
case("seq: accel then slow, accel-only plan", "Accelerate, then slow down.", plan(ramp(15, 22, 0, 4)), E)
case("seq: slow then stop, slow then cruise", "Slow down, then stop for the red light.", plan(ramp(12, 6, 0, 3)), E)
case("seq: concurrent nudge+slow, accel plan", "Nudge to the left and slow down.", plan(ramp(15, 22), 0.6 * ss(T, 0, 2)), I)
v = np.where(T < 3.5, np.clip(8 - 4 * T, 0, None), np.clip(2 * (T - 3.5), 0, 6))
case("seq: stop then turn right", "Stop at the stop sign, then turn right.", plan(v, 0.0, turn_k(9, 10, 90, -1)), C)
rolling = np.clip(np.where(T < 2, 8 - 2.5 * T, 3 + 2 * (T - 2)), 0, 10)
case("seq: stop then proceed, rolling stop", "Come to a complete stop at the stop sign, then proceed.", plan(rolling), I)

# junction turns of 30-56 deg claimed as lane changes
for ang in (30, 45):
    for R in (8, 15):
        for side, word in ((-1, "right"), (1, "left")):
            xy = plan(const(7), 0.0, turn_k(2, R, ang, side))
            case(f"LC claim on {ang}deg junction turn R{R} {word}", f"Change lanes to the {word} to follow the route.", xy, I if ang >= 45 else E)
            case(f"turn claim on {ang}deg junction turn R{R} {word}", f"Turn {word} at the intersection.", xy, C)
xy = plan(const(4), 0.0, turn_k(2, 25, 90, -1))
case("LC claim on 90deg R25 turn (54deg in horizon)", "Change lanes to the right to follow the route.", xy, I)

# yield at constant speed
case("yield to ped in crosswalk, const 10", "Yield to the pedestrian in the crosswalk.", plan(const(10)), I)
case("yield to ped crossing, const 12", "Yield to the pedestrian crossing the road ahead.", plan(const(12)), I)
case("yield then turn left, no slowing", "Yield to oncoming traffic, then turn left.", plan(const(7), 0.0, turn_k(3, 12, 90, 1)), E)

# standing plans with motion claims (abstentions)
Z = plan(const(0))
case("stopped: turn left claim", "Turn left at the intersection since the light is green.", Z, I)
case("stopped: U-turn claim", "Make a U-turn since the destination is behind.", Z, I)
case("stopped: LC left claim", "Change lanes to the left since the lead vehicle is slow.", Z, I)
case("stopped: nudge claim", "Nudge to the left to pass the parked car.", Z, I)

# misc
case("proceed slowly 3", "Proceed slowly through the parking lot.", plan(const(3)), C)
case("proceed slowly 12", "Proceed slowly through the parking lot.", plan(const(12)), I)
case("reverse back", "Reverse to leave the parking spot.", -plan(const(1.5)), C)
case("reverse claim fwd", "Reverse to leave the parking spot.", plan(const(1.5)), I)
case("merge left", "Merge into the left lane since the right lane ends.", plan(const(20), W * ss(T, 1, 5)), C)
case("merge left but right", "Merge into the left lane since the right lane ends.", plan(const(20), -W * ss(T, 1, 5)), I)
for cot, xy, e in [
    ("Do not change lanes to the right since the right lane is blocked.", plan(const(20), -W * ss(T, 1, 5)), I),
    ("Avoid changing lanes since the adjacent lane is occupied.", plan(const(20), W * ss(T, 1, 5)), I),
    ("A lane change to the left is not safe due to the vehicle in the left lane; keep lane.", plan(const(20), W * ss(T, 1, 5)), I),
    ("Instead of changing lanes, slow down behind the truck.", plan(ramp(20, 15), W * ss(T, 1, 5)), I),
    ("Stay in the current lane rather than overtaking the truck.", plan(const(20), W * ss(T, 1, 5)), I),
    ("Refrain from accelerating since the light ahead is yellow.", plan(ramp(12, 18)), I),
    ("Do not proceed until the pedestrian has crossed.", plan(const(8)), I),
    ("Do not proceed until the pedestrian has crossed.", plan(np.where(T < 3, 0, np.clip(1.5 * (T - 3), 0, 6))), C),
    ("Do not nudge to the left since there is oncoming traffic.", plan(const(10), 0.8 * ss(T, 0.5, 2.5)), I),
    ("Do not stop in the intersection; continue through.", plan(brake_to(10, 2)), I),
    ("There is no need to stop; proceed.", plan(brake_to(10, 2)), I),
    ("Do not slow down; maintain speed to merge.", plan(ramp(20, 12)), I),
    ("Do not change lanes to the left; change lanes to the right instead.", plan(const(20), -W * ss(T, 1, 5)), C),
    ("Do not change lanes to the left; change lanes to the right instead.", plan(const(20), W * ss(T, 1, 5)), I)]:
    case("neg: " + cot[:40], cot, xy, e)

if __name__ == "__main__":
    report(verbose="-v" in sys.argv)
