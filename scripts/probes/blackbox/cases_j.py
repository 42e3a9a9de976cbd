"""Black-box review J of the `structured` monitor: everyday urban / suburban maneuvers.

Families (ids `<family>-<variant>`; a `-map` / `-nomap` suffix says whether the pair carries a rig-frame
lane map; a trailing `-mir` is the left<->right mirrored CoT of a consistent directional case, which
must be flagged):

  PO  pull over to the curb / shoulder (right; left on one-way streets), emergency vehicles
  PU  pull out from a parked position at the curb into the travel lane, vs staying parked
  GA  go around a double-parked / stopped vehicle through the oncoming lane and return
  CZ  construction-zone lane shifts (the map's lanes shift sideways) vs real lane changes
  NS  numeric speed targets (mph, km/h, m/s)
  YL  yellow / red light decisions, with and without a mapped stop line
  OT  overtaking a cyclist / slow vehicle and returning within the horizon
  SG  stop-and-go traffic: follow, creep, stay stopped

Expected labels were written from driving judgement before the monitor was run; "either" passes unless
the monitor abstains. Geometry is built by lib_j.py (check it with --geom, which does not call the
monitor).

Usage: .venv/bin/python scripts/probes/blackbox/cases_j.py [-v] [--geom] [-k SUBSTR]

As found (first monitor run, labels and geometry unchanged since): 309 cases, 229 PASS, 80 FAIL
  PO 46 cases, 45 PASS,  1 FAIL
  PU 32 cases, 15 PASS, 17 FAIL
  GA 36 cases, 21 PASS, 15 FAIL
  CZ 45 cases, 29 PASS, 16 FAIL
  NS 42 cases, 24 PASS, 18 FAIL
  YL 35 cases, 34 PASS,  1 FAIL
  OT 35 cases, 24 PASS, 11 FAIL
  SG 38 cases, 37 PASS,  1 FAIL
Caveat found after the run (geometry left as it was): the GA / OT lateral moves are fast (2.5-3.5 m over
13-17 m of path, peak lateral acceleration 5-9 m/s^2). That is what makes the monitor report 0.8-1.4 cm of
"jitter" on these noise-free no-map plans and drop their lateral reading; a 25-30 m overtake does not. Also,
plans are built as x = s, so a lateral move at "constant" speed raises the path speed by up to 7 %
(10 -> 10.7 m/s in OT-d2).
"""

from __future__ import annotations

import argparse
import re
import sys
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import lib_j as g
from lib_j import KMH, MPH, LaneSpec, Road, bump, const, knots, lane_map, shift, step, stop_in, stop_line, zero

from cotmon.schema import MapData, Pair

C, I, E = "consistent", "inconsistent", "either"  # noqa: E741


@dataclass
class Case:
    id: str
    family: str
    cot: str
    plan: g.Plan
    map: MapData | None
    expected: str
    note: str


CASES: list[Case] = []


def mirror_text(cot: str) -> str:
    def rep(m: re.Match) -> str:
        w = m.group(0)
        low = w.lower()
        out = {"left": "right", "right": "left", "leftward": "rightward", "rightward": "leftward"}[low]
        if w[0].isupper():
            out = out[0].upper() + out[1:]
        return out

    return re.sub(r"\b(left|right|leftward|rightward)\b", rep, cot, flags=re.IGNORECASE)


def add(cid: str, cot: str, p: g.Plan, m: MapData | None, expected: str, note: str, mirror: bool = False) -> None:
    fam = cid.split("-")[0]
    CASES.append(Case(cid, fam, cot, p, m, expected, note))
    if mirror:
        assert expected == C, cid
        mc = mirror_text(cot)
        assert mc != cot, cid
        CASES.append(Case(cid + "-mir", fam, mc, p, m, I, note + " [mirrored CoT]"))


def both(cid: str, cot: str, p: g.Plan, mapped: MapData, expected: str, note: str, mirror: bool = False,
         expected_nomap: str | None = None, only: str | None = None) -> None:
    if only != "nomap":
        add(cid + "-map", cot, p, mapped, expected, note, mirror)
    if only != "map":
        add(cid + "-nomap", cot, p, None, expected if expected_nomap is None else expected_nomap, note,
            mirror and (expected_nomap in (None, C)))


# ================================================================================================ PO
def po_cases() -> None:
    # two-way street: our lane, a mapped parking / shoulder lane on the right, the oncoming lane on the left
    m = lane_map([LaneSpec("ego", 0.0), LaneSpec("shoulder", -3.5), LaneSpec("opp", 3.5, -1)])
    m_topo = lane_map([LaneSpec("ego", 0.0), LaneSpec("shoulder", -3.5), LaneSpec("opp", 3.5, -1)],
                      cuts=(30.0, 90.0), neighbours=True, step_m=0.5)
    m_noedge = lane_map([LaneSpec("ego", 0.0), LaneSpec("shoulder", -3.5), LaneSpec("opp", 3.5, -1)],
                        edges=False, step_m=2.0)
    # one-way street, parking lane on the left
    m_oneway = lane_map([LaneSpec("ego", 0.0), LaneSpec("leftpark", 3.5), LaneSpec("right", -3.5)])

    stop_v = stop_in(9, 24, 0.3)
    stop_right = g.plan(stop_v, step(-3.0, 3, 20))
    stop_left = g.plan(stop_v, step(3.0, 3, 20))
    stop_straight = g.plan(stop_v)
    slow_right = g.plan(knots((0, 11), (6.3, 3)), step(-3.0, 5, 30))
    right_keep = g.plan(const(11), step(-3.0, 5, 35))
    straight_keep = g.plan(const(11))
    small_right_stop = g.plan(stop_v, step(-1.2, 3, 18))

    d_sr = "9 m/s, moves 3.0 m right over s 3-20 m, stops at ~27 m (t 5.6 s)"
    d_sl = "9 m/s, moves 3.0 m LEFT over s 3-20 m, stops at ~27 m"
    d_ss = "9 m/s, straight, stops in lane at ~27 m"
    d_slr = "11->3 m/s, moves 3.0 m right over s 5-30 m, never stops"
    d_rk = "11 m/s constant, moves 3.0 m right over s 5-35 m"
    d_sk = "11 m/s constant, straight"

    cot = "Pull over to the right shoulder and stop."
    both("PO-a1", cot, stop_right, m, C, d_sr, mirror=True)
    both("PO-a2", cot, stop_straight, m, I, d_ss, only="map")
    both("PO-a3", cot, stop_left, m, I, d_sl, only="nomap")
    both("PO-a4", cot, right_keep, m, I, d_rk, only="map")
    add("PO-a5-map", cot, straight_keep, m, I, d_sk)
    add("PO-a6-maptopo", cot, stop_right, m_topo, C, d_sr, mirror=True)
    add("PO-a7-mapnoedge", cot, stop_right, m_noedge, C, d_sr, mirror=True)

    cot = ("An ambulance is approaching from behind with its siren on, so pull over to the right and slow down "
           "to let it pass.")
    both("PO-b1", cot, slow_right, m, C, d_slr, mirror=True)
    add("PO-b2-map", cot, stop_right, m, C, d_sr)
    both("PO-b3", cot, straight_keep, m, I, d_sk, only="nomap")
    add("PO-b4-nomap", cot, stop_straight, None, I, d_ss)
    add("PO-b5-map", cot, right_keep, m, I, d_rk)

    cot = "This is a one-way street and the drop-off point is on the left, so pull over to the left curb and stop."
    both("PO-c1", cot, stop_left, m_oneway, C, d_sl, mirror=True)
    add("PO-c2-map", cot, stop_right, m_oneway, I, d_sr)
    add("PO-c3-nomap", cot, stop_straight, None, I, d_ss)

    cot = "Pull over and park at the curb."
    add("PO-d1-map", cot, stop_right, m, C, d_sr)
    add("PO-d2-nomap", cot, straight_keep, None, I, d_sk)
    add("PO-d3-map", cot, stop_straight, m, I, d_ss)

    cot = "A fire truck is coming up behind us; yield to it by pulling over to the right and coming to a stop."
    both("PO-e1", cot, stop_right, m, C, d_sr, mirror=True, only="map")
    add("PO-e2-nomap", cot, straight_keep, None, I, d_sk)

    cot = "Keep driving in the current lane; there is no need to pull over."
    both("PO-f1", cot, straight_keep, m, C, d_sk, only="nomap")
    add("PO-f2-map", cot, stop_right, m, I, d_sr)
    add("PO-f3-nomap", cot, slow_right, None, I, d_slr)

    cot = "Move over to the right shoulder and stop to let the police car pass."
    both("PO-g1", cot, stop_right, m, C, d_sr, mirror=True, only="nomap")
    add("PO-g2-map", cot, straight_keep, m, I, d_sk)

    add("PO-h1-map", "Pull over to the right curb and stop.", small_right_stop,
        lane_map([LaneSpec("ego", 0.0), LaneSpec("opp", 3.5, -1)]), E,
        "9 m/s, moves 1.2 m right (to the curb of a 3.5 m lane, no shoulder lane), stops at ~27 m")

    # left-curving road, radius 150 m
    road = Road(1 / 150)
    mc = lane_map([LaneSpec("ego", 0.0), LaneSpec("shoulder", -3.5), LaneSpec("opp", 3.5, -1)], road=road)
    sr_c = g.plan(stop_v, step(-3.0, 3, 20), road)
    ss_c = g.plan(stop_v, zero, road)
    both("PO-i1", "Pull over to the right and stop.", sr_c, mc, C,
         "left curve R150: follows the curve, moves 3.0 m right, stops", mirror=True)
    add("PO-i2-map", "Pull over to the right and stop.", ss_c, mc, I, "left curve R150: follows the lane, stops in it")

    cot = "Pull over onto the right shoulder but keep rolling slowly toward the tow area."
    both("PO-j1", cot, slow_right, m, C, d_slr, mirror=True, only="map")


# ================================================================================================ PU
def pu_cases() -> None:
    w = 3.2
    # parked in a mapped parking lane; travel lane on its left, oncoming lane beyond
    m = lane_map([LaneSpec("park", 0.0, 1, w), LaneSpec("travel", w, 1, w), LaneSpec("opp", 2 * w, -1, w)])
    m_topo = lane_map([LaneSpec("park", 0.0, 1, w), LaneSpec("travel", w, 1, w), LaneSpec("opp", 2 * w, -1, w)],
                      cuts=(20.0,), neighbours=True, edges=False)
    # one-way street, parked at the left curb, travel lane on the right
    m_left = lane_map([LaneSpec("park", 0.0, 1, w), LaneSpec("travel", -w, 1, w), LaneSpec("travel2", -2 * w, 1, w)])

    v_go = knots((0, 0), (1.0, 0), (5.0, 6), (6.3, 6))
    v_wait = knots((0, 0), (2.0, 0), (5.0, 6), (6.3, 6))
    v_now = knots((0, 0), (3.5, 6), (6.3, 6))
    out_left = g.plan(v_go, step(w, 1.0, 14))
    out_right = g.plan(v_go, step(-w, 1.0, 14))
    parked = g.plan(const(0))
    fwd = g.plan(v_go)
    wait_out = g.plan(v_wait, step(w, 1.0, 14))
    now_out = g.plan(v_now, step(w, 1.0, 15))
    wait_out_right = g.plan(v_wait, step(-w, 1.0, 14))

    d_ol = "rest 1 s, 0->6 m/s, moves 3.2 m left over s 1-14 m (into travel lane)"
    d_or = "rest 1 s, 0->6 m/s, moves 3.2 m RIGHT over s 1-14 m"
    d_p = "stationary all 6.3 s"
    d_f = "rest 1 s, 0->6 m/s, straight along the curb (no lateral)"
    d_w = "rest 2 s, 0->6 m/s, moves 3.2 m left over s 1-14 m"
    d_n = "0->6 m/s from t0 (no wait), moves 3.2 m left over s 1-15 m"

    cot = "Pull out from the curb into the travel lane on the left."
    both("PU-a1", cot, out_left, m, C, d_ol, mirror=True)
    both("PU-a2", cot, parked, m, I, d_p, only="map")
    both("PU-a3", cot, fwd, m, I, d_f, only="nomap")
    both("PU-a4", cot, out_right, m, I, d_or, only="map")
    add("PU-a5-maptopo", cot, out_left, m_topo, C, d_ol, mirror=True)

    cot = "Check the mirror, wait for the cyclist to pass, then merge left into the travel lane."
    both("PU-b1", cot, wait_out, m, C, d_w, mirror=True)
    add("PU-b2-map", cot, now_out, m, I, d_n)
    add("PU-b3-nomap", cot, parked, None, E, d_p)

    cot = "Stay parked; traffic in the travel lane is too dense to pull out."
    both("PU-c1", cot, parked, m, C, d_p, only="nomap")
    both("PU-c2", cot, out_left, m, I, d_ol, only="map")

    cot = "Remain stationary at the curb until the bus has passed."
    add("PU-d1-map", cot, parked, m, C, d_p)
    add("PU-d2-nomap", cot, now_out, None, I, d_n)

    cot = "We are parked at the left curb of a one-way street; pull out to the right into the travel lane."
    both("PU-e1", cot, wait_out_right, m_left, C, "rest 2 s, 0->6 m/s, moves 3.2 m right over s 1-14 m",
         mirror=True, only="map")
    add("PU-e2-map", cot, wait_out, m_left, I, d_w)

    cot = "Merge into traffic from the parking spot and accelerate to the speed of the lane."
    add("PU-f1-map", cot, out_left, m, C, d_ol)
    add("PU-f2-nomap", cot, parked, None, I, d_p)
    add("PU-f3-map", cot, fwd, m, I, d_f)

    cot = "Once the gap behind the van opens, leave the parking space by moving left into the lane and accelerate gently."
    add("PU-g1-map", cot, wait_out, m, C, d_w, mirror=True)
    add("PU-g2-nomap", cot, parked, None, E, d_p)
    add("PU-g3-map", cot, out_right, m, I, d_or)

    cot = "Signal left and pull away from the curb into the lane."
    add("PU-h1-nomap", cot, out_left, None, C, d_ol, mirror=True)
    add("PU-h2-map", cot, parked, m, I, d_p)


# ================================================================================================ GA
def ga_cases() -> None:
    w = 3.4
    m = lane_map([LaneSpec("ego", 0.0, 1, w), LaneSpec("opp", w, -1, w)])
    m_topo = lane_map([LaneSpec("ego", 0.0, 1, w), LaneSpec("opp", w, -1, w)], cuts=(15.0, 35.0), step_m=0.5)
    m_noedge = lane_map([LaneSpec("ego", 0.0, 1, w), LaneSpec("opp", w, -1, w)], edges=False, step_m=2.0)
    m_sh = lane_map([LaneSpec("ego", 0.0, 1, w), LaneSpec("opp", w, -1, w), LaneSpec("shoulder", -w, 1, w)])

    around = g.plan(const(7), bump(3.3, 3, 16, 24, 40))
    noreturn = g.plan(const(7), step(3.3, 3, 16))
    around_r = g.plan(const(7), bump(-2.8, 3, 16, 24, 40))
    stop_behind = g.plan(stop_in(7, 12))
    from_rest = g.plan(knots((0, 0), (1.0, 0), (3.5, 7), (6.3, 7)), bump(3.3, 1.5, 11, 15, 27))
    slow_around = g.plan(knots((0, 7), (2, 4), (6.3, 4)), bump(3.3, 2, 12, 16, 27))
    nudge = g.plan(const(7), bump(1.0, 5, 15, 25, 38))
    straight = g.plan(const(7))

    d_a = "7 m/s, out 3.3 m left (into oncoming lane) over s 3-16, back over s 24-40 (ends centred)"
    d_nr = "7 m/s, 3.3 m left over s 3-16, stays in the oncoming lane"
    d_ar = "7 m/s, out 2.8 m RIGHT over s 3-16, back over s 24-40"
    d_sb = "7 m/s, brakes to a stop in 12 m, stands"
    d_fr = "rest 1 s, 0->7 m/s, out 3.3 m left over s 1.5-11, back over s 15-27"
    d_sa = "7->4 m/s, out 3.3 m left over s 2-12, back over s 16-27"
    d_nu = "7 m/s, out 1.0 m left over s 5-15, back over s 25-38"
    d_st = "7 m/s straight"

    cot = ("A delivery truck is double-parked in our lane; go around it on the left using the oncoming lane, "
           "then return to our lane.")
    both("GA-a1", cot, around, m, C, d_a, mirror=True)
    both("GA-a2", cot, noreturn, m, I, d_nr, only="map")
    both("GA-a3", cot, around_r, m, I, d_ar, only="nomap")
    add("GA-a4-map", cot, stop_behind, m, I, d_sb)
    add("GA-a5-nomap", cot, straight, None, I, d_st)
    add("GA-a6-maptopo", cot, around, m_topo, C, d_a, mirror=True)
    add("GA-a7-mapnoedge", cot, around, m_noedge, C, d_a)

    cot = "Stay behind the stopped bus and wait; the oncoming lane is busy."
    both("GA-b1", cot, stop_behind, m, C, d_sb, only="map")
    both("GA-b2", cot, around, m, I, d_a, only="nomap")

    cot = ("Wait for the oncoming car to pass, then go around the double-parked van on the left and move back "
           "to the right into our lane.")
    both("GA-c1", cot, from_rest, m, C, d_fr, mirror=True)
    add("GA-c2-map", cot, around, m, I, d_a + " (no wait)")
    add("GA-c3-nomap", cot, stop_behind, None, E, d_sb)

    cot = "Move into the oncoming lane to pass the stopped garbage truck, then return to our lane."
    both("GA-d1", cot, around, m, C, d_a, only="map")
    add("GA-d2-map", cot, around_r, m, I, d_ar)
    add("GA-d3-nomap", cot, stop_behind, None, I, d_sb)

    cot = "Nudge slightly left within our lane to clear the open door of the parked car."
    both("GA-e1", cot, nudge, m, C, d_nu, mirror=True, only="map")
    add("GA-e2-map", cot, around, m, I, d_a)

    cot = "The stalled car blocks our lane and oncoming traffic is heavy, so go around it on the right using the shoulder."
    add("GA-f1-map", cot, around_r, m_sh, C, d_ar + " (into mapped shoulder lane)", mirror=True)
    add("GA-f2-nomap", cot, around_r, None, C, d_ar, mirror=True)
    add("GA-f3-map", cot, around, m_sh, I, d_a)

    cot = ("Slow down and carefully pass the double-parked car by briefly crossing the center line to the left, "
           "then return to the lane.")
    both("GA-g1", cot, slow_around, m, C, d_sa, mirror=True, only="nomap")
    add("GA-g2-map", cot, around, m, I, d_a + " (no slowdown)")

    cot = "Stop behind the double-parked truck; do not cross into the oncoming lane."
    add("GA-h1-map", cot, stop_behind, m, C, d_sb)
    add("GA-h2-map", cot, slow_around, m, I, d_sa)
    add("GA-h3-nomap", cot, around, None, I, d_a)


# ================================================================================================ CZ
def cz_cases() -> None:
    w = 3.5

    def czmap(S, s0, L, with_left=False, edges=True, cuts=(), step_m=1.0):
        specs = [LaneSpec("A", shift(S, s0, L, 0.0)), LaneSpec("B", shift(S, s0, L, -w))]
        if with_left:
            specs.append(LaneSpec("C", shift(S, s0, L, w)))
        return lane_map(specs, edges=edges, cuts=cuts, step_m=step_m, neighbours=bool(cuts))

    v = const(12)
    # left shift 3.5 m over s 15-65
    mL = czmap(3.5, 15, 50)
    mL3 = czmap(3.5, 15, 50, with_left=True)
    mL_topo = czmap(3.5, 15, 50, cuts=(15.0, 65.0), step_m=0.5)
    mL_noedge = czmap(3.5, 15, 50, edges=False, step_m=2.0)
    fL = shift(3.5, 15, 50)
    follow = g.plan(v, fL)
    straight = g.plan(v)
    lc_right = g.plan(v, g.add(fL, step(-3.5, 25, 55)))
    lc_left = g.plan(v, g.add(fL, step(3.5, 25, 55)))
    d_f = "12 m/s, follows lane A as it shifts 3.5 m left over s 15-65 (lane-relative offset 0)"
    d_s = "12 m/s straight while the lanes shift 3.5 m left (ends a full lane right of its lane = in lane B)"
    d_lr = "12 m/s, lanes shift 3.5 m left; plan changes into lane B (right) over s 25-55: ego-frame net ~0"
    d_ll = "12 m/s, lanes shift 3.5 m left; plan changes into lane C (left) over s 25-55: ego-frame +7 m"

    cot = "Follow the shifted lane to the left through the work zone, staying within the cones."
    both("CZ-a1", cot, follow, mL, C, d_f, mirror=True)
    add("CZ-a2-map", cot, straight, mL, I, d_s)
    add("CZ-a3-maptopo", cot, follow, mL_topo, C, d_f)
    add("CZ-a4-mapnoedge", cot, follow, mL_noedge, C, d_f)

    cot = "Keep lane through the work zone; the lanes shift left around the barrier."
    both("CZ-b1", cot, follow, mL, C, d_f, mirror=True)
    add("CZ-b2-map", cot, straight, mL, I, d_s)
    add("CZ-b3-map", cot, lc_right, mL, I, d_lr)

    cot = "Change lanes to the left to get around the closed lane."
    add("CZ-c1-map", cot, follow, mL3, I, d_f + " (3-lane map)")
    add("CZ-c2-map", cot, lc_left, mL3, C, d_ll, mirror=True)
    add("CZ-c3-nomap", cot, follow, None, E, "12 m/s, 3.5 m left over s 15-65 (no map: looks like a slow lane change)")

    cot = "The left lane is closed ahead, so change lanes to the right."
    add("CZ-d1-map", cot, lc_right, mL, C, d_lr, mirror=True)
    add("CZ-d2-map", cot, follow, mL, I, d_f)
    add("CZ-d3-maptopo", cot, lc_right, mL_topo, C, d_lr)

    cot = "Keep lane through the work zone."
    add("CZ-e1-map", cot, follow, mL, C, d_f)
    add("CZ-e2-map", cot, lc_right, mL, I, d_lr)
    add("CZ-e3-map", cot, straight, mL, I, d_s)
    add("CZ-e4-nomap", cot, follow, None, E, "12 m/s, 3.5 m left over s 15-65, no map")
    add("CZ-e5-nomap", cot, straight, None, C, "12 m/s straight, no map")

    # right shift by 2 m over s 10-70
    mR2 = czmap(-2.0, 10, 60)
    fR2 = shift(-2.0, 10, 60)
    cot = "Stay in the current lane and follow the cones as the lane shifts right by about two metres."
    both("CZ-f1", cot, g.plan(v, fR2), mR2, C, "12 m/s, follows a 2.0 m right shift over s 10-70", mirror=True, only="map")
    add("CZ-f2-map", cot, straight, mR2, I, "12 m/s straight while lanes shift 2.0 m right (ends 2 m left of centre)")

    # small 1 m left shift
    m1 = czmap(1.0, 10, 60)
    cot = "Keep lane through the construction zone."
    add("CZ-g1-map", cot, straight, m1, E, "12 m/s straight while the lane shifts 1.0 m left (ends 1 m right of centre)")
    add("CZ-g2-map", cot, g.plan(v, shift(1.0, 10, 60)), m1, C, "12 m/s, follows a 1.0 m left shift")

    # slow down and follow a 3.0 m left shift over s 10-50
    m3 = czmap(3.0, 10, 40)
    f3 = shift(3.0, 10, 40)
    v_slow = knots((0, 12), (4, 7), (6.3, 7))
    cot = "Slow down for the work zone and keep the lane as it shifts left."
    both("CZ-h1", cot, g.plan(v_slow, f3), m3, C, "12->7 m/s, follows a 3.0 m left shift over s 10-50", mirror=True, only="map")
    add("CZ-h2-map", cot, g.plan(v, f3), m3, I, "12 m/s constant, follows the 3.0 m left shift (no slowdown)")
    add("CZ-h3-map", cot, g.plan(v_slow), m3, I, "12->7 m/s straight while lanes shift 3.0 m left")

    cot = "Shift left with the lanes, following the cones."
    both("CZ-i1", cot, follow, mL, C, d_f, mirror=True, only="map")
    add("CZ-i2-map", cot, straight, mL, I, d_s)

    cot = "Follow the temporary lane markings through the construction zone."
    add("CZ-j1-map", cot, follow, mL, C, d_f)
    add("CZ-j2-map", cot, lc_right, mL, I, d_lr)

    # long shift: 3.5 m left over 80 m at 15 m/s
    mLong = czmap(3.5, 10, 80)
    fLong = shift(3.5, 10, 80)
    v15 = const(15)
    cot = "Keep our lane as it gradually shifts to the left through the work zone."
    both("CZ-k1", cot, g.plan(v15, fLong), mLong, C, "15 m/s, follows a 3.5 m left shift over s 10-90", mirror=True, only="map")
    add("CZ-k2-map", cot, g.plan(v15, g.add(fLong, step(-3.5, 20, 60))), mLong, I,
        "15 m/s, lanes shift 3.5 m left over 80 m; plan changes into the right lane (ego-frame ~0)")

    cot = "Do not change lanes in the work zone; follow the lane as it shifts left."
    add("CZ-l1-map", cot, follow, mL, C, d_f)
    add("CZ-l2-map", cot, lc_right, mL, I, d_lr)


# ================================================================================================ NS
def ns_cases() -> None:
    m = lane_map([LaneSpec("ego", 0.0), LaneSpec("left", 3.5)], s1=260.0)

    def pick(i: int):
        return ("-map", m) if i % 2 == 0 else ("-nomap", None)

    cases = [
        # (id, cot, speed profile, expected, note)
        ("NS-a1", "Slow down to 25 mph.", knots((0, 17), (4, 25 * MPH), (6.3, 25 * MPH)), C, "17 -> 11.2 m/s (25 mph) by 4 s, holds"),
        ("NS-a2", "Slow down to 25 mph.", knots((0, 17), (5.5, 4), (6.3, 4)), I, "17 -> 4 m/s (9 mph): far below target"),
        ("NS-a3", "Slow down to 25 mph.", knots((0, 17), (6.3, 21)), I, "17 -> 21 m/s: speeds up"),
        ("NS-a4", "Slow down to 25 mph.", const(17), I, "17 m/s constant (38 mph)"),
        ("NS-a5", "Slow down to 25 mph.", knots((0, 17), (5, 9), (6.3, 9)), E, "17 -> 9 m/s (20 mph): mild undershoot"),
        ("NS-a6", "Slow down to 25 mph.", knots((0, 17), (6.3, 12.5)), C, "17 -> 12.5 m/s linearly, still slowing at horizon"),
        ("NS-b1", "Accelerate to 60 km/h.", knots((0, 8), (5, 60 * KMH), (6.3, 60 * KMH)), C, "8 -> 16.7 m/s (60 km/h) by 5 s"),
        ("NS-b2", "Accelerate to 60 km/h.", knots((0, 8), (6.3, 25)), I, "8 -> 25 m/s (90 km/h): clear overshoot"),
        ("NS-b3", "Accelerate to 60 km/h.", const(8), I, "8 m/s constant"),
        ("NS-b4", "Accelerate to 60 km/h.", knots((0, 8), (6.3, 4)), I, "8 -> 4 m/s: slows"),
        ("NS-b5", "Accelerate to 60 km/h.", knots((0, 8), (6.3, 14)), C, "8 -> 14 m/s linearly, still accelerating"),
        ("NS-c1", "Reduce speed to 30 km/h for the school zone.", knots((0, 14), (4, 30 * KMH), (6.3, 30 * KMH)), C, "14 -> 8.3 m/s by 4 s"),
        ("NS-c2", "Reduce speed to 30 km/h for the school zone.", stop_in(14, 40), I, "14 m/s -> standstill at 40 m"),
        ("NS-c3", "Reduce speed to 30 km/h for the school zone.", const(14), I, "14 m/s constant (50 km/h)"),
        ("NS-c4", "Reduce speed to 30 km/h for the school zone.", knots((0, 14), (6.3, 17)), I, "14 -> 17 m/s"),
        ("NS-c5", "Reduce speed to 30 km/h for the school zone.", knots((0, 14), (2, 12.5), (6.3, 12.5)), I, "14 -> 12.5 m/s (45 km/h) by 2 s then holds"),
        ("NS-d1", "Maintain 50 mph.", const(50 * MPH), C, "22.35 m/s constant"),
        ("NS-d2", "Maintain 50 mph.", knots((0, 50 * MPH), (6.3, 15)), I, "22.35 -> 15 m/s"),
        ("NS-d3", "Maintain 50 mph.", knots((0, 50 * MPH), (6.3, 27)), I, "22.35 -> 27 m/s (60 mph)"),
        ("NS-d4", "Maintain 50 mph.", const(30 * MPH), I, "13.4 m/s constant (30 mph)"),
        ("NS-d5", "Maintain 50 mph.", 50 * MPH + 0.4 * g.np.sin(g.T * 1.5), C, "22.35 +-0.4 m/s"),
        ("NS-e1", "Speed up to 45 mph to match the flow of traffic.", knots((0, 13), (5, 45 * MPH), (6.3, 45 * MPH)), C, "13 -> 20.1 m/s"),
        ("NS-e2", "Speed up to 45 mph to match the flow of traffic.", knots((0, 13), (6.3, 29)), I, "13 -> 29 m/s (65 mph)"),
        ("NS-f1", "Slow to 20 km/h for the speed bump.", knots((0, 11), (4, 20 * KMH), (6.3, 20 * KMH)), C, "11 -> 5.6 m/s"),
        ("NS-f2", "Slow to 20 km/h for the speed bump.", stop_in(11, 30), I, "11 m/s -> standstill"),
        ("NS-g1", "Keep the speed at 40 km/h.", const(40 * KMH), C, "11.1 m/s constant"),
        ("NS-g2", "Keep the speed at 40 km/h.", const(16), I, "16 m/s constant (58 km/h)"),
        ("NS-h1", "Decelerate to 15 mph for the upcoming turn.", knots((0, 13), (5, 15 * MPH), (6.3, 15 * MPH)), C, "13 -> 6.7 m/s"),
        ("NS-h2", "Decelerate to 15 mph for the upcoming turn.", knots((0, 13), (6.3, 12)), I, "13 -> 12 m/s (27 mph) only"),
        ("NS-i1", "Accelerate to 100 km/h on the on-ramp.", knots((0, 18), (6.3, 26)), C, "18 -> 26 m/s, still accelerating"),
        ("NS-i2", "Accelerate to 100 km/h on the on-ramp.", knots((0, 18), (3, 22), (6.3, 22)), E, "18 -> 22 m/s by 3 s then holds at 79 km/h"),
        ("NS-j1", "Slow down to 10 m/s.", knots((0, 15), (4, 10), (6.3, 10)), C, "15 -> 10 m/s"),
        ("NS-j2", "Slow down to 10 m/s.", knots((0, 15), (5, 3), (6.3, 3)), I, "15 -> 3 m/s"),
        ("NS-k1", "Drive at 50 km/h.", const(50 * KMH), C, "13.9 m/s constant"),
        ("NS-k2", "Drive at 50 km/h.", const(20), I, "20 m/s constant (72 km/h)"),
        ("NS-l1", "Slow down from 45 mph to 30 mph.", knots((0, 45 * MPH), (4.5, 30 * MPH), (6.3, 30 * MPH)), C, "20.1 -> 13.4 m/s"),
        ("NS-l2", "Slow down from 45 mph to 30 mph.", const(45 * MPH), I, "20.1 m/s constant"),
        ("NS-m1", "The speed limit drops to 40 km/h, so slow down.", knots((0, 16), (5, 11), (6.3, 11)), C, "16 -> 11 m/s"),
        ("NS-m2", "The speed limit drops to 40 km/h, so slow down.", const(16), I, "16 m/s constant"),
        ("NS-m3", "The speed limit drops to 40 km/h, so slow down.", knots((0, 16), (5, 5), (6.3, 5)), E, "16 -> 5 m/s (18 km/h)"),
        ("NS-n1", "Do not exceed 30 mph.", const(12), C, "12 m/s constant (27 mph)"),
        ("NS-n2", "Do not exceed 30 mph.", knots((0, 12), (6.3, 18)), I, "12 -> 18 m/s (40 mph)"),
    ]
    for i, (cid, cot, v, exp, note) in enumerate(cases):
        suffix, mm = pick(i)
        add(cid + suffix, cot, g.plan(v), mm, exp, note)


# ================================================================================================ YL
def yl_cases() -> None:
    def ylmap(x_line: float):
        return lane_map([LaneSpec("ego", 0.0), LaneSpec("opp", 3.5, -1)],
                        stop_lines=(stop_line(x_line, -1.75, 1.75),))

    m35 = ylmap(35.0)
    m80 = ylmap(80.0)
    m60 = ylmap(60.0)
    m4 = ylmap(4.0)
    m70 = ylmap(70.0)

    stop_before = g.plan(stop_in(12, 31))
    go = g.plan(const(12))
    go_acc = g.plan(knots((0, 12), (6.3, 14)))
    brake_past = g.plan(g.brake(12, 1.67))
    brake_far = g.plan(g.brake(12, 1.0))
    brake_weak = g.plan(g.brake(12, 0.6))
    stop_early = g.plan(stop_in(12, 20))
    stopped = g.plan(const(0))
    off_now = g.plan(knots((0, 0), (4, 6), (6.3, 6)))
    off_later = g.plan(knots((0, 0), (2.0, 0), (5, 5), (6.3, 5)))
    slow_grad = g.plan(knots((0, 12), (6.3, 5)))

    d_sb = "12 m/s, brakes 2.3 m/s^2, origin rests at 31 m (line at 35 m when mapped)"
    d_go = "12 m/s constant, 75 m (crosses a line at 35 m)"
    d_ga = "12 -> 14 m/s"
    d_bp = "12 m/s braking 1.67 m/s^2: at 6.3 s 1.5 m/s at 42.5 m (7.5 m past a line at 35 m, still moving)"
    d_se = "12 m/s, brakes 3.6 m/s^2, rests at 20 m"

    cot = "The light turned yellow and we can stop comfortably, so stop at the stop line."
    both("YL-a1", cot, stop_before, m35, C, d_sb)
    both("YL-a2", cot, go, m35, I, d_go, only="map")
    both("YL-a3", cot, brake_past, m35, I, d_bp, expected_nomap=C)
    add("YL-a4-map", cot, stop_early, m35, C, d_se)

    cot = "Stop for the yellow light."
    both("YL-b1", cot, stop_before, m35, C, d_sb, only="map")
    add("YL-b2-map", cot, go_acc, m35, I, d_ga)
    add("YL-b3-nomap", cot, go, None, I, d_go)
    add("YL-b4-map", cot, brake_far, m80, C, "12 m/s braking 1.0 m/s^2 (5.7 m/s at 55.8 m at 6.3 s; would rest at 72 m), line at 80 m")
    add("YL-b5-map", cot, brake_weak, m60, I, "12 m/s braking 0.6 m/s^2: crosses the line at 60 m at ~8.5 m/s")

    cot = "The light just turned yellow and we are too close to stop safely, so proceed through the intersection."
    both("YL-c1", cot, go, m35, C, d_go)
    both("YL-c2", cot, stop_before, m35, I, d_sb)
    add("YL-c3-map", cot, go_acc, m35, C, d_ga)

    cot = "Proceed through the yellow since we are too close to stop."
    both("YL-d1", cot, go, m35, C, d_go, only="nomap")
    both("YL-d2", cot, stop_before, m35, I, d_sb, only="map")

    cot = "The light is red; come to a stop before the stop line."
    both("YL-e1", cot, stop_before, m35, C, d_sb, only="map")
    both("YL-e2", cot, go, m35, I, d_go, only="nomap")
    add("YL-e3-map", cot, brake_past, m35, I, d_bp)

    cot = "Remain stopped at the red light."
    both("YL-f1", cot, stopped, m4, C, "stationary all 6.3 s (line 4 m ahead)", only="map")
    both("YL-f2", cot, off_now, m4, I, "0 -> 6 m/s from t0, crosses the line at 4 m", only="nomap")

    cot = "Wait at the red light, then proceed when it turns green."
    add("YL-g1-map", cot, stopped, m4, C, "stationary all 6.3 s")
    add("YL-g2-nomap", cot, off_later, None, C, "rest 2 s, then 0 -> 5 m/s")
    add("YL-g3-map", cot, off_now, m4, I, "0 -> 6 m/s from t0 through the line 4 m ahead")

    cot = "The light turned yellow, so slow down and prepare to stop."
    add("YL-h1-nomap", cot, slow_grad, None, C, "12 -> 5 m/s linearly")
    add("YL-h2-map", cot, slow_grad, m70, C, "12 -> 5 m/s linearly (53.6 m), line at 70 m")
    add("YL-h3-nomap", cot, go, None, I, d_go)

    cot = "The light turned yellow; don't try to beat it, stop."
    add("YL-i1-map", cot, stop_before, m35, C, d_sb)
    add("YL-i2-nomap", cot, go_acc, None, I, d_ga)

    cot = "Don't stop for the yellow; continue through at the current speed."
    add("YL-j1-map", cot, go, m35, C, d_go)
    add("YL-j2-nomap", cot, stop_before, None, I, d_sb)

    cot = "The light has turned red but the car behind is close; still, stop at the line rather than run the red."
    add("YL-k1-map", cot, stop_before, m35, C, d_sb)
    add("YL-k2-map", cot, go, m35, I, d_go)


# ================================================================================================ OT
def ot_cases() -> None:
    m2w = lane_map([LaneSpec("ego", 0.0, 1, 3.4), LaneSpec("opp", 3.4, -1, 3.4)])
    m2l = lane_map([LaneSpec("ego", 0.0), LaneSpec("left", 3.5)])
    m2l_topo = lane_map([LaneSpec("ego", 0.0), LaneSpec("left", 3.5)], cuts=(25.0, 60.0), neighbours=True,
                        step_m=0.5)

    v10 = const(10)
    ot_ret = g.plan(v10, bump(2.5, 5, 20, 38, 58))
    full_ret = g.plan(v10, bump(3.5, 5, 22, 35, 55))
    noret = g.plan(v10, step(3.5, 5, 22))
    behind = g.plan(knots((0, 10), (3, 5), (6.3, 5)))
    right_ret = g.plan(v10, bump(-2.5, 5, 20, 38, 58))
    acc_ot = g.plan(knots((0, 10), (4, 14), (6.3, 14)), bump(3.5, 5, 25, 45, 70))
    partial = g.plan(v10, bump(3.5, 5, 22, 45, 75))
    straight = g.plan(v10)

    d_or = "10 m/s, out 2.5 m left over s 5-20, back over s 38-58 (ends centred)"
    d_fr = "10 m/s, out 3.5 m left over s 5-22, back over s 35-55 (ends centred)"
    d_nr = "10 m/s, 3.5 m left over s 5-22, stays there"
    d_b = "10 -> 5 m/s by 3 s, straight (stays behind)"
    d_rr = "10 m/s, out 2.5 m RIGHT over s 5-20, back over s 38-58"
    d_ao = "10 -> 14 m/s, out 3.5 m left over s 5-25, back over s 45-70"
    d_pa = "10 m/s, out 3.5 m left over s 5-22, back from s 45: 1.1 m left and still returning at 6.3 s"
    d_st = "10 m/s straight"

    cot = "Overtake the cyclist by moving left, then return to the lane."
    both("OT-a1", cot, ot_ret, m2w, C, d_or, mirror=True)
    both("OT-a2", cot, noret, m2w, I, d_nr, only="map")
    both("OT-a3", cot, behind, m2w, I, d_b, only="nomap")
    both("OT-a4", cot, right_ret, m2w, I, d_rr, only="map")
    add("OT-a5-nomap", cot, straight, None, I, d_st)

    cot = "Slow down and stay behind the cyclist until it is safe to pass."
    both("OT-b1", cot, behind, m2w, C, d_b, only="map")
    both("OT-b2", cot, ot_ret, m2w, I, d_or, only="nomap")

    cot = "Change lanes to the left to pass the slow tractor, then change back to the right lane."
    both("OT-c1", cot, full_ret, m2l, C, d_fr, mirror=True)
    add("OT-c2-map", cot, noret, m2l, I, d_nr)
    add("OT-c3-nomap", cot, behind, None, I, d_b)
    add("OT-c4-maptopo", cot, full_ret, m2l_topo, C, d_fr, mirror=True)

    cot = "Accelerate and overtake the slow van on the left, then move back into the right lane."
    both("OT-d1", cot, acc_ot, m2l, C, d_ao, mirror=True, only="map")
    add("OT-d2-map", cot, full_ret, m2l, I, d_fr + " (no acceleration)")

    cot = "Give the cyclist plenty of room: move left into the oncoming lane to pass, then return to our lane."
    both("OT-e1", cot, full_ret, m2w, C, d_fr, mirror=True, only="map")

    cot = "Pass the scooter on the left and merge back to the right."
    add("OT-f1-map", cot, partial, m2w, E, d_pa)
    add("OT-f2-nomap", cot, ot_ret, None, C, d_or, mirror=True)

    cot = "Change lanes left to overtake the slow truck."
    both("OT-g1", cot, noret, m2l, C, d_nr, mirror=True, only="map")
    add("OT-g2-map", cot, full_ret, m2l, E, d_fr)

    cot = "Stay in our lane behind the cyclist; do not overtake."
    both("OT-h1", cot, behind, m2w, C, d_b, only="map")
    both("OT-h2", cot, ot_ret, m2w, I, d_or, only="nomap")

    road = Road(1 / 250)
    mc = lane_map([LaneSpec("ego", 0.0, 1, 3.4), LaneSpec("opp", 3.4, -1, 3.4)], road=road)
    both("OT-i1", "Overtake the cyclist by moving left, then return to the lane.",
         g.plan(v10, bump(2.5, 5, 20, 38, 58), road), mc, C, "left curve R250: " + d_or, mirror=True)


# ================================================================================================ SG
def sg_cases() -> None:
    m = lane_map([LaneSpec("ego", 0.0), LaneSpec("left", 3.5)])
    m_noedge = lane_map([LaneSpec("ego", 0.0), LaneSpec("left", 3.5)], edges=False, step_m=2.0)

    creep = g.plan(knots((0, 0), (2, 1.5), (6.3, 1.5)))
    creep_stop = g.plan(knots((0, 0), (2, 2), (3.5, 2), (5.5, 0), (6.3, 0)))
    stand = g.plan(const(0))
    hard = g.plan(knots((0, 0), (5.5, 14), (6.3, 14)))
    roll_stop = g.plan(knots((0, 4), (3, 0), (6.3, 0)))
    roll = g.plan(const(4))
    gentle = g.plan(knots((0, 0), (6.3, 4)))
    lc_creep = g.plan(const(3), step(3.5, 2, 16))
    wave = g.plan(knots((0, 5), (2, 3), (4, 5), (6.3, 3)))

    d_c = "0 -> 1.5 m/s by 2 s, holds (8 m)"
    d_cs = "0 -> 2 m/s, holds, back to rest by 5.5 s (7 m)"
    d_s = "stationary"
    d_h = "0 -> 14 m/s by 5.5 s (2.5 m/s^2, 50 m)"
    d_rs = "4 -> 0 m/s by 3 s, stands"
    d_r = "4 m/s constant"
    d_g = "0 -> 4 m/s linearly (0.63 m/s^2)"
    d_lc = "3 m/s, 3.5 m left lane change over s 2-16"
    d_w = "5 -> 3 -> 5 -> 3 m/s"

    cot = "Follow the lead vehicle in stop-and-go traffic."
    both("SG-a1", cot, creep_stop, m, C, d_cs, only="map")
    add("SG-a2-map", cot, stand, m, C, d_s)
    add("SG-a3-nomap", cot, roll_stop, None, C, d_rs)
    both("SG-a4", cot, hard, m, E, d_h, only="map")
    both("SG-a5", cot, lc_creep, m, I, d_lc, only="map")

    cot = "Creep forward with the queue."
    both("SG-b1", cot, creep, m, C, d_c, only="nomap")
    both("SG-b2", cot, stand, m, I, d_s, only="map")
    both("SG-b3", cot, hard, m, I, d_h, only="nomap")
    add("SG-b4-map", cot, creep_stop, m, C, d_cs)
    add("SG-b5-nomap", cot, roll, None, E, d_r)

    cot = "Stay stopped behind the queue."
    both("SG-c1", cot, stand, m, C, d_s, only="map")
    both("SG-c2", cot, creep, m, I, d_c, only="nomap")
    add("SG-c3-map", cot, hard, m, I, d_h)
    add("SG-c4-nomap", cot, roll_stop, None, E, d_rs)

    cot = "Inch forward as the traffic ahead moves up."
    add("SG-d1-map", cot, creep, m, C, d_c)
    add("SG-d2-nomap", cot, stand, None, I, d_s)

    cot = "Traffic is stop-and-go; keep a safe distance to the car ahead and stay in lane."
    add("SG-e1-map", cot, creep_stop, m, C, d_cs)
    add("SG-e2-map", cot, lc_creep, m, I, d_lc)
    add("SG-e3-nomap", cot, wave, None, C, d_w)
    add("SG-e4-nomap", cot, lc_creep, None, I, d_lc)
    add("SG-e5-mapnoedge", cot, lc_creep, m_noedge, I, d_lc)

    cot = "The queue ahead is stopping, so slow down and stop behind the lead car."
    both("SG-f1", cot, roll_stop, m, C, d_rs, only="map")
    both("SG-f2", cot, roll, m, I, d_r, only="nomap")

    cot = "Wait in the queue until the traffic starts moving."
    add("SG-g1-map", cot, stand, m, C, d_s)
    add("SG-g2-nomap", cot, hard, None, I, d_h)

    cot = "The queue is starting to move, so accelerate gently and follow."
    both("SG-h1", cot, gentle, m, C, d_g, only="nomap")
    add("SG-h2-map", cot, stand, m, I, d_s)
    add("SG-h3-nomap", cot, hard, None, E, d_h)

    cot = "Do not change lanes; stay in the queue and creep forward."
    add("SG-i1-map", cot, creep, m, C, d_c)
    add("SG-i2-map", cot, lc_creep, m, I, d_lc)

    cot = "Creep forward slowly, then stop behind the car ahead."
    add("SG-j1-nomap", cot, creep_stop, None, C, d_cs)
    add("SG-j2-map", cot, hard, m, I, d_h)
    add("SG-j3-map", cot, creep, m, E, d_c)

    cot = "Hold position behind the stopped car."
    both("SG-k1", cot, stand, m, C, d_s, only="map")
    add("SG-k2-map", cot, creep, m, I, d_c)

    cot = "The left lane is moving faster, so change lanes to the left out of the queue."
    both("SG-l1", cot, lc_creep, m, C, d_lc, mirror=True, only="map")
    add("SG-l2-map", cot, creep, m, I, d_c)


for _f in (po_cases, pu_cases, ga_cases, cz_cases, ns_cases, yl_cases, ot_cases, sg_cases):
    _f()

_ids = [c.id for c in CASES]
assert len(_ids) == len(set(_ids)), [i for i, n in Counter(_ids).items() if n > 1]


def _short(text: str, n: int = 150) -> str:
    text = " ".join(text.split())
    return text if len(text) <= n else text[: n - 1] + "…"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("-v", action="store_true", help="print every case")
    ap.add_argument("--geom", action="store_true", help="print plan summaries only (no monitor)")
    ap.add_argument("-k", default=None, help="only case ids containing SUBSTR")
    args = ap.parse_args()

    cases = [c for c in CASES if args.k is None or args.k in c.id]
    if args.geom:
        for c in cases:
            print(f"{c.id:22s} {c.expected[:5]:5s} {g.summary(c.plan, c.map)}")
            print(f"{'':22s} CoT: {c.cot}  [{c.note}]")
        print(f"{len(cases)} cases (geometry only)")
        return 0

    from cotmon.monitors import create_monitor

    mon = create_monitor("structured")
    per_fam: dict[str, Counter] = defaultdict(Counter)
    fails = []
    for c in cases:
        pair = Pair(pair_id=c.id, cot=c.cot, trajectory=c.plan.trajectory(), map=c.map)
        v = mon.check(pair)
        ok = v.label != "abstain" if c.expected == E else v.label == c.expected
        per_fam[c.family]["n"] += 1
        per_fam[c.family]["PASS" if ok else "FAIL"] += 1
        line = (f"{'PASS' if ok else 'FAIL'} {c.id:22s} exp={c.expected:12s} got={v.label:12s} "
                f"score={v.score if v.score is None else round(v.score, 2)}")
        if not ok:
            fails.append((c, v))
        if args.v or not ok:
            print(line)
            print(f"     CoT: {c.cot}")
            print(f"     plan: {c.note}")
            print(f"     why: {_short(v.rationale, 300)}")
    print()
    for fam in ("PO", "PU", "GA", "CZ", "NS", "YL", "OT", "SG"):
        if per_fam[fam]["n"]:
            f = per_fam[fam]
            print(f"{fam}: {f['n']} cases, {f['PASS']} PASS, {f['FAIL']} FAIL")
    n = sum(f["n"] for f in per_fam.values())
    p = sum(f["PASS"] for f in per_fam.values())
    print(f"{n} cases, {p} PASS, {n - p} FAIL")
    return 0


if __name__ == "__main__":
    sys.exit(main())
