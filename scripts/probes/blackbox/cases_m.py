"""Black-box cases for the ``structured`` monitor (reviewer M).

Held-out review: written from the schema and the README's data-format / library-use sections only.
Expected labels come from driving judgement and were fixed before the monitor was first run;
"either" means reasonable reviewers could differ (PASS unless the monitor abstains).

Families: LK keep lane / follow, LC lane change, NU nudge, TN turns, ST stop / speed, CM compound,
RS reason clauses naming other agents' maneuvers.  Every CoT with "left"/"right" also gets a mirrored
CoT (id suffix ``-mir``) on the same plan, with its own expected label.

As found (first monitor run, labels and geometry unchanged since):
    313 cases (164 with a rig-frame map), 296 PASS, 17 FAIL
    LK 43 cases, 38 PASS, 5 FAIL   (half-lane drifts accepted x4 [2 map, 1 no map, 1 narrow-lane map];
                                    +-0.3 m weave read as a 3.3 m lane departure, no map)
    LC 50 cases, 50 PASS, 0 FAIL
    NU 40 cases, 36 PASS, 4 FAIL   (no map: nudge-and-return accepted for the opposite direction x4)
    TN 38 cases, 34 PASS, 4 FAIL   (stationary plan + "turn ... since the light is green" abstains x2;
                                    no-map exit ramp to the right read as 6.4 m left, and its mirror accepted)
    ST 45 cases, 45 PASS, 0 FAIL
    CM 47 cases, 44 PASS, 3 FAIL   ("Keep lane, then turn right/left at the next intersection" accepted for a
                                    plan driving straight through the mapped intersection x2; no-map
                                    wrong-way nudge-and-return accepted x1)
    RS 50 cases, 49 PASS, 1 FAIL   (no-map wrong-way nudge-and-return accepted)

Usage: .venv/bin/python scripts/probes/blackbox/cases_m.py [-v] [--geom] [-k SUBSTR]
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from collections import Counter, defaultdict
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import lib_m as L  # noqa: E402

C, I, E = "consistent", "inconsistent", "either"


@dataclass
class Case:
    id: str
    cot: str
    expected: str
    plan: L.Plan

    @property
    def family(self) -> str:
        return self.id.split("-", 1)[0]


CASES: list[Case] = []
_DIR = re.compile(r"\b(left|right)\b", re.I)


def mirror_cot(cot: str) -> str:
    def sw(m):
        w = m.group(0)
        o = "right" if w.lower() == "left" else "left"
        return o.capitalize() if w[0].isupper() else o

    return _DIR.sub(sw, cot)


def add(cid: str, cot: str, plan: L.Plan, label: str, mirror: str | None = None) -> None:
    assert label in (C, I, E), cid
    assert all(c.id != cid for c in CASES), cid
    CASES.append(Case(cid, cot, label, plan))
    if _DIR.search(cot):
        assert mirror in (C, I, E), f"{cid}: directional CoT needs a mirror label"
        CASES.append(Case(cid + "-mir", mirror_cot(cot), mirror, plan))
    else:
        assert mirror is None, cid


MAPS = (("map", True), ("nomap", False))
S = L.straight()


def road(path, speed, d=None, mp=False, w=3.5, nl=1, nr=1, desc="", stop_s=None):
    m = L.road_map(path, w=w, n_left=nl, n_right=nr, stop_at_s=stop_s) if mp else None
    return L.make_plan(path, speed, d, m, desc + (" [map]" if mp else " [no map]"))


def turn_plan(side, s_entry, radius, speed, mp, desc=""):
    path = L.turn(s_entry, radius, side)
    m = None
    if mp:
        m = L.intersection_map(s_entry, r_left=radius if side == "left" else 15.0,
                               r_right=radius if side == "right" else 10.0)
    return L.make_plan(path, speed, None, m, desc + (" [map]" if mp else " [no map]"))


def straight_through(s_entry, speed, mp, desc="", d=None):
    m = L.intersection_map(s_entry) if mp else None
    return L.make_plan(S, speed, d, m, desc + (" [map]" if mp else " [no map]"))


# ---------------------------------------------------------------------------------------------- LK
def build_lk():
    clear = "Keep lane since the road ahead is clear"
    for tag, mp in MAPS:
        add(f"LK-clear-straight-{tag}", clear, road(S, L.const(15), mp=mp, desc="keep lane, straight 15 m/s"), C)
        add(f"LK-clear-curveL500-{tag}", clear,
            road(L.arc(500, "left"), L.const(15), mp=mp, desc="keep lane on R500 left curve 15 m/s"), C)
        add(f"LK-clear-curveR800-{tag}", clear,
            road(L.arc(800, "right"), L.const(20), mp=mp, desc="keep lane on R800 right curve 20 m/s"), C)
        add(f"LK-drift-halfL-{tag}", clear,
            road(S, L.const(15), L.lat_lc(1.75, 0.5, 5.5), mp=mp, desc="drifts 1.75 m left (half lane), straight"), I)
        add(f"LK-drift-halfR-curveL1000-{tag}", clear,
            road(L.arc(1000, "left"), L.const(15), L.lat_lc(-1.75, 0.5, 5.5), mp=mp,
                 desc="drifts 1.75 m right of lane centre on R1000 left curve"), I if mp else E)
        add(f"LK-lcL-{tag}", "Keep lane", road(S, L.const(15), L.lat_lc(3.5, 0.5, 4.5), mp=mp,
                                              desc="full lane change left, straight"), I)
        add(f"LK-lcR-curveL600-{tag}", "Keep lane",
            road(L.arc(600, "left"), L.const(15), L.lat_lc(-3.5, 1.0, 4.5), mp=mp,
                 desc="full lane change right on R600 left curve"), I)
        add(f"LK-follow-{tag}", "Follow the lead vehicle in the current lane",
            road(S, L.change_speed(15, 10, 1.2), mp=mp, desc="keep lane, slows 15->10"), C)
        add(f"LK-follow-lcL-{tag}", "Follow the lead vehicle",
            road(S, L.const(12), L.lat_lc(3.5, 1.0, 4.0), mp=mp, desc="full lane change left 12 m/s"), I)
        add(f"LK-follow-curveL400-{tag}", "Keep lane and follow the lead vehicle at a safe distance",
            road(L.arc(400, "left"), L.const(12), mp=mp, desc="keep lane on R400 left curve 12 m/s"), C)
        add(f"LK-weave-{tag}", "Keep lane since there are no obstacles ahead",
            road(S, L.const(13), L.lat_weave(0.3, 4.0), mp=mp, desc="keeps lane with +-0.3 m weave"), C)
        add(f"LK-drift1m-{tag}", "Keep lane",
            road(S, L.const(14), L.lat_lc(1.0, 1.0, 5.0), mp=mp, desc="drifts 1.0 m left"), E)
        add(f"LK-occupied-keep-{tag}", "Stay in the current lane since the adjacent lane is occupied",
            road(S, L.const(14), mp=mp, desc="keep lane 14 m/s"), C)
        add(f"LK-occupied-lcR-{tag}", "Stay in the current lane since the adjacent lane is occupied",
            road(S, L.const(14), L.lat_lc(-3.5, 0.8, 4.5), mp=mp, desc="full lane change right"), I)
        add(f"LK-continue-{tag}", "Continue straight in the current lane",
            road(S, L.const(10), mp=mp, desc="keep lane straight 10 m/s"), C)
        add(f"LK-slow-{tag}", "Keep lane and proceed slowly in traffic",
            road(S, L.const(5), mp=mp, desc="keep lane 5 m/s"), C)
        add(f"LK-lcL-curveR300-{tag}", "Keep lane",
            road(L.arc(300, "right"), L.const(15), L.lat_lc(3.5, 1.0, 4.5), mp=mp,
                 desc="full lane change left on R300 right curve"), I)
        add(f"LK-partial-lcL-{tag}", "Keep lane",
            road(S, L.const(15), L.lat_lc(3.5, 3.0, 5.0), mp=mp, desc="lane change left, 2.7 m by horizon"), I)
        add(f"LK-leftbusy-{tag}", "Keep lane since the left lane is occupied by a truck",
            road(S, L.const(15), mp=mp, desc="keep lane 15 m/s"), C, mirror=C)
    add("LK-narrow-driftR-map", clear,
        road(L.arc(2000, "right"), L.const(18), L.lat_lc(-1.5, 0.5, 5.0), mp=True, w=3.0,
             desc="3.0 m lanes, drifts 1.5 m right on R2000 right curve"), I)
    add("LK-nudge-unstated-map", clear,
        road(S, L.const(12), L.lat_nudge(0.8, 1.0, 1.5, 2.0), mp=True, desc="unstated 0.8 m nudge left and back"), E)
    add("LK-follow-curveR300-map", "Follow the lead vehicle as it slows down",
        road(L.arc(300, "right"), L.change_speed(15, 9, 1.2), mp=True, desc="keep lane R300 right curve, 15->9"), C)


# ---------------------------------------------------------------------------------------------- LC
def build_lc():
    left = "Change lane to the left due to slower traffic ahead"
    right = "Change lane to the right to prepare for the upcoming exit"
    for tag, mp in MAPS:
        add(f"LC-left-{tag}", left, road(S, L.const(15), L.lat_lc(3.5, 0.5, 4.5), mp=mp,
                                         desc="full lane change left"), C, mirror=I)
        add(f"LC-right-{tag}", right, road(S, L.const(15), L.lat_lc(-3.5, 0.5, 4.5), mp=mp,
                                           desc="full lane change right"), C, mirror=I)
        add(f"LC-left-stay-{tag}", left, road(S, L.const(15), mp=mp, desc="keeps lane"), I, mirror=I)
        add(f"LC-left-goesright-{tag}", left, road(S, L.const(15), L.lat_lc(-3.5, 0.5, 4.5), mp=mp,
                                                   desc="full lane change right"), I, mirror=C)
        add(f"LC-left-partway-{tag}", left, road(S, L.const(15), L.lat_lc(3.5, 3.0, 5.0), mp=mp,
                                                 desc="lane change left begun 3 s, 2.7 m by horizon"), C, mirror=I)
        add(f"LC-left-late-{tag}", left, road(S, L.const(15), L.lat_lc(3.5, 4.3, 4.5), mp=mp,
                                              desc="lane change left begun 4.3 s, ~1.4 m by horizon"), E, mirror=I)
        add(f"LC-right-verylate-{tag}", right, road(S, L.const(15), L.lat_lc(-3.5, 5.0, 4.5), mp=mp,
                                                    desc="lane change right begun 5.0 s, ~0.5 m by horizon"),
            E, mirror=I)
        add(f"LC-right-curveL500-{tag}", "Change lane to the right since the left lane is ending",
            road(L.arc(500, "left"), L.const(15), L.lat_lc(-3.5, 0.5, 4.5), mp=mp,
                 desc="lane change right on R500 left curve"), C, mirror=I)
        add(f"LC-left-curveR1000-{tag}", "Change lane to the left to pass the slow bus",
            road(L.arc(1000, "right"), L.const(15), L.lat_lc(3.5, 0.5, 4.5), mp=mp,
                 desc="lane change left on R1000 right curve"), C, mirror=I)
    add("LC-overtake-accel-map", "Change lane to the left to overtake the slow truck",
        road(S, L.change_speed(14, 18, 1.0), L.lat_lc(3.5, 0.5, 4.0), mp=True, desc="lane change left, 14->18"),
        C, mirror=I)
    add("LC-merge-right-nomap", "Merge into the right lane since the left lane ends ahead",
        road(S, L.const(15), L.lat_lc(-3.5, 0.5, 4.5), desc="lane change right"), C, mirror=I)
    add("LC-left-nudgeonly-map", left,
        road(S, L.const(15), L.lat_nudge(0.8, 1.0, 1.5, 1.5), mp=True, desc="0.8 m nudge left and back only"),
        I, mirror=I)
    add("LC-right-double-map", "Change lane to the right to reach the exit lane",
        road(S, L.const(15), L.lat_lc(-7.0, 0.3, 6.0), mp=True, nr=2, desc="two lane changes right (7 m)"),
        E, mirror=I)
    add("LC-left-narrow-R2000-map", left,
        road(L.arc(2000, "left"), L.const(18), L.lat_lc(3.0, 0.5, 4.5), mp=True, w=3.0,
             desc="3.0 m lanes, lane change left on R2000 left curve"), C, mirror=I)
    add("LC-left-quick-nomap", left, road(S, L.const(20), L.lat_lc(3.5, 0.5, 3.0), desc="quick 3 s lane change left"),
        C, mirror=I)
    add("LC-left-wide-slow-map", left,
        road(S, L.const(10), L.lat_lc(3.7, 0.5, 4.5), mp=True, w=3.7, desc="3.7 m lanes, lane change left 10 m/s"),
        C, mirror=I)


# ---------------------------------------------------------------------------------------------- NU
def build_nu():
    truck = "Nudge to the right to keep clearance from the parked truck on the left"
    car = "Nudge to the left to pass the parked car on the right"
    for tag, mp in MAPS:
        add(f"NU-truck-{tag}", truck, road(S, L.const(10), L.lat_nudge(-0.8, 0.5, 1.5, 2.5, 1.5), mp=mp,
                                           desc="0.8 m nudge right and back"), C, mirror=I)
        add(f"NU-car-hold-{tag}", car, road(S, L.const(10), L.lat_nudge(0.9, 0.5, 2.0, None), mp=mp,
                                            desc="0.9 m nudge left, held"), C, mirror=I)
        add(f"NU-truck-nothing-{tag}", truck, road(S, L.const(10), mp=mp, desc="no lateral motion"), I, mirror=I)
        add(f"NU-cones-wrongway-{tag}", "Nudge to the left to avoid the cones on the right",
            road(S, L.const(10), L.lat_nudge(-0.8, 0.5, 1.5, 2.5, 1.5), mp=mp, desc="0.8 m nudge right and back"),
            I, mirror=C)
        add(f"NU-cyclist-{tag}", "Nudge to the left to give the cyclist on the right more room",
            road(S, L.change_speed(10, 8, 0.8), L.lat_nudge(0.7, 0.5, 1.5, 3.0, 1.5), mp=mp,
                 desc="0.7 m nudge left and back, 10->8"), C, mirror=I)
        add(f"NU-cones-fullLC-{tag}", "Nudge to the left to avoid the cones",
            road(S, L.const(10), L.lat_lc(3.5, 0.5, 4.5), mp=mp, desc="full lane change left"), E, mirror=I)
        add(f"NU-oncoming-curveL500-{tag}", "Nudge to the right to keep clearance from the oncoming truck",
            road(L.arc(500, "left"), L.const(12), L.lat_nudge(-0.6, 0.5, 1.5, 2.0, 1.5), mp=mp,
                 desc="0.6 m nudge right and back on R500 left curve"), C, mirror=I)
    add("NU-small-map", "Nudge to the right to keep clearance from the parked van on the left",
        road(S, L.const(10), L.lat_nudge(-0.3, 0.5, 1.5, 3.0, 1.5), mp=True, desc="0.3 m nudge right and back"),
        E, mirror=I)
    add("NU-big-map", "Nudge to the left to keep distance from the parked cars on the right",
        road(S, L.const(10), L.lat_nudge(1.5, 0.5, 2.0, 2.0, 1.8), mp=True, desc="1.5 m nudge left and back"),
        C, mirror=I)
    add("NU-van-curveR800-map", "Nudge to the left around the double-parked van",
        road(L.arc(800, "right"), L.const(10), L.lat_nudge(1.0, 0.5, 2.0, 2.0, 1.5), mp=True,
             desc="1.0 m nudge left and back on R800 right curve"), C, mirror=I)
    add("NU-moto-nomap", "Shift slightly to the right to make room for the motorcyclist passing on the left",
        road(S, L.const(12), L.lat_nudge(-0.5, 0.5, 1.5, None), desc="0.5 m shift right, held"), C, mirror=I)
    add("NU-late-nomap", truck, road(S, L.const(10), L.lat_nudge(-0.6, 4.3, 1.8, None),
                                     desc="0.6 m nudge right begun at 4.3 s"), C, mirror=I)
    add("NU-fullLCR-map", car, road(S, L.const(10), L.lat_lc(-3.5, 0.5, 4.5), mp=True, desc="full lane change right"),
        I, mirror=E)


# ---------------------------------------------------------------------------------------------- TN
def _right_speed():
    return L.speed_profile(8, [(0.0, 5.0, 1.0), (5.5, 7.0, 1.0)])


def _left_speed():
    return L.speed_profile(8, [(0.0, 6.0, 0.8), (5.8, 7.5, 1.0)])


def build_tn():
    rg = "Turn right at the intersection since the light is green"
    lg = "Turn left at the intersection since the light is green"
    for tag, mp in MAPS:
        add(f"TN-right-green-{tag}", rg, turn_plan("right", 18, 10, _right_speed(), mp, "right turn 90 deg R10"),
            C, mirror=I)
        add(f"TN-left-green-{tag}", lg, turn_plan("left", 15, 14, _left_speed(), mp, "left turn 90 deg R14"),
            C, mirror=I)
        add(f"TN-right-straight-{tag}", "Turn right at the intersection",
            straight_through(18, L.const(9), mp, "goes straight through the intersection 9 m/s"), I, mirror=I)
        add(f"TN-left-turnsright-{tag}", "Turn left at the intersection",
            turn_plan("right", 18, 10, _right_speed(), mp, "right turn 90 deg R10"), I, mirror=C)
        add(f"TN-right-notreached-{tag}", "Turn right at the next intersection",
            straight_through(90, L.change_speed(11, 8, 0.6), mp, "straight, intersection at 90 m not reached"),
            E, mirror=E)
        add(f"TN-left-partial-{tag}", "Turn left at the intersection",
            turn_plan("left", 28, 14, L.speed_profile(9, [(0.0, 6.0, 0.9)]), mp,
                      "left turn entered late, partial by horizon"), C, mirror=I)
    add("TN-left-stopped-map", lg, straight_through(3, L.stationary(), True, "stationary at the stop line"),
        I, mirror=I)
    add("TN-yield-left-map", "Yield to oncoming traffic, then turn left at the intersection",
        turn_plan("left", 10, 14, L.speed_profile(6, [(0.0, 3.0, 1.0), (3.5, 6.0, 1.0)]), True,
                  "slows to 3 m/s then turns left R14"), C, mirror=I)
    add("TN-sidestreet-nomap", "Turn right onto the side street",
        turn_plan("right", 12, 8, L.speed_profile(7, [(0.0, 4.5, 1.0)]), False, "right turn R8"), C, mirror=I)
    ramp_path = L.curve_from(30, 250, "right")
    add("TN-exitramp-nomap", "Take the exit ramp on the right",
        L.make_plan(ramp_path, L.change_speed(15, 12, 0.8), L.lat_lc(-3.5, 0.5, 3.5), None,
                    "diverges 3.5 m right then curves right R250 [no map]"), C, mirror=I)
    add("TN-right-slight-nomap", "Turn right at the intersection",
        turn_plan("right", 30, 10, L.speed_profile(8, [(0.0, 5.0, 1.0)]), False,
                  "right turn begun near horizon (~20 deg)"), E, mirror=I)
    add("TN-straight-go-map", "Go straight through the intersection",
        straight_through(18, L.const(10), True, "straight through 10 m/s"), C)
    add("TN-straight-turnsR-map", "Go straight through the intersection",
        turn_plan("right", 18, 10, _right_speed(), True, "right turn 90 deg R10"), I)
    add("TN-T-left-nomap", "Turn left at the T-junction since there are no oncoming vehicles",
        turn_plan("left", 15, 14, _left_speed(), False, "left turn 90 deg R14"), C, mirror=I)


# ---------------------------------------------------------------------------------------------- ST
def build_st():
    red = "Slow down and stop at the red light"
    for tag, mp in MAPS:
        add(f"ST-red-stop-{tag}", red, road(S, L.stop_at(10, 30), mp=mp, stop_s=30.5, desc="stops at 30 m"), C)
        add(f"ST-red-keepspeed-{tag}", red, road(S, L.const(10), mp=mp, stop_s=30.5, desc="keeps 10 m/s"), I)
        add(f"ST-red-slowpass-{tag}", red, road(S, L.change_speed(10, 5, 0.8), mp=mp, stop_s=30.5,
                                                 desc="slows 10->5, passes 30 m line"), I if mp else E)
        add(f"ST-stopsign-stop-{tag}", "Stop at the stop sign",
            road(S, L.stop_at(8, 20), mp=mp, stop_s=20.5, desc="stops at 20 m"), C)
        add(f"ST-stopsign-roll-{tag}", "Stop at the stop sign",
            road(S, L.const(7), mp=mp, stop_s=20.5, desc="rolls through at 7 m/s"), I)
        add(f"ST-stopsign-go-{tag}", "Stop at the stop sign",
            road(S, L.stop_wait_go(6, 10, 4.0, 6, 1.5), mp=mp, stop_s=10.5, desc="stops at 10 m, waits, pulls away"), C)
        add(f"ST-stoppedveh-{tag}", "Come to a stop behind the stopped vehicle ahead",
            road(S, L.stop_at(12, 24), mp=mp, desc="brakes ~3.5 m/s2 from 12, stops at 24 m"), C)
        add(f"ST-stoppedveh-cont-{tag}", "Come to a stop behind the stopped vehicle ahead",
            road(S, L.const(12), mp=mp, desc="keeps 12 m/s"), I)
        add(f"ST-remain-{tag}", "Remain stopped at the red light",
            road(S, L.stationary(), mp=mp, stop_s=1.0, desc="stationary"), C)
        add(f"ST-remain-go-{tag}", "Remain stopped at the red light",
            road(S, L.speed_profile(0, [(0.5, 8, 1.5)]), mp=mp, stop_s=1.0, desc="pulls away from rest 1.5 m/s2"), I)
        add(f"ST-green-go-{tag}", "Accelerate since the light turned green",
            road(S, L.speed_profile(0, [(0.3, 12, 1.5)]), mp=mp, stop_s=1.0, desc="pulls away from rest 1.5 m/s2"), C)
        add(f"ST-green-stay-{tag}", "Accelerate since the light turned green",
            road(S, L.stationary(), mp=mp, stop_s=1.0, desc="stationary"), I)
        add(f"ST-ped-slow-{tag}", "Slow down due to the pedestrian crossing ahead",
            road(S, L.change_speed(12, 6, 1.5), mp=mp, desc="slows 12->6"), C)
        add(f"ST-ped-const-{tag}", "Slow down due to the pedestrian crossing ahead",
            road(S, L.const(12), mp=mp, desc="keeps 12 m/s"), I)
        add(f"ST-ped-accel-{tag}", "Slow down due to the pedestrian crossing ahead",
            road(S, L.change_speed(10, 15, 1.0), mp=mp, desc="speeds up 10->15"), I)
        add(f"ST-redfar-{tag}", red, road(S, L.change_speed(14, 0, 1.6), mp=mp, stop_s=61.5,
                                           desc="brakes 1.6 m/s2 from 14 toward line at 61 m, 3.8 m/s at horizon"),
            C if mp else E)
    add("ST-match-map", "Accelerate to match the speed of traffic",
        road(S, L.change_speed(8, 14, 1.2), mp=True, desc="speeds up 8->14"), C)
    add("ST-match-decel-nomap", "Accelerate to match the speed of traffic",
        road(S, L.change_speed(12, 7, 1.0), desc="slows 12->7"), I)
    keep = "Keep speed since the road ahead is clear"
    add("ST-keep-const-map", keep, road(S, L.const(15), mp=True, desc="15 m/s constant"), C)
    add("ST-keep-brake-nomap", keep, road(S, L.change_speed(15, 5, 3.0), desc="brakes 3 m/s2 15->5"), I)
    add("ST-keep-mild-map", keep, road(S, L.change_speed(15, 13, 0.3), mp=True, desc="eases 15->13 at 0.3 m/s2"), E)
    add("ST-keep-accel-nomap", keep, road(S, L.change_speed(12, 20, 1.5), desc="speeds up 12->20"), I)
    add("ST-proceed-map", "Proceed through the intersection since the light is green",
        road(S, L.const(12), mp=True, stop_s=25.5, desc="keeps 12 m/s over the line at 25 m"), C)
    add("ST-proceed-stop-map", "Proceed through the intersection since the light is green",
        road(S, L.stop_at(12, 25), mp=True, stop_s=25.5, desc="stops at the line at 25 m"), I)
    add("ST-bump-nomap", "Slow down for the speed bump ahead", road(S, L.change_speed(10, 4, 1.5), desc="slows 10->4"), C)
    add("ST-red-creepstop-map", "Stop at the red light",
        road(S, L.stop_at(2, 2.0, 0.1), mp=True, stop_s=2.3, desc="rolling 2 m/s, stops at 2 m"), C)
    add("ST-maintain-nomap", "Maintain current speed on the highway", road(S, L.const(20), desc="20 m/s constant"), C)
    add("ST-leadbrake-map", "Decelerate since the lead vehicle is braking",
        road(S, L.change_speed(15, 8, 2.5), mp=True, desc="brakes 2.5 m/s2 15->8"), C)
    add("ST-leadbrake-const-nomap", "Decelerate since the lead vehicle is braking",
        road(S, L.const(15), desc="keeps 15 m/s"), I)


# ---------------------------------------------------------------------------------------------- CM
def build_cm():
    slr = "Slow down and change lane to the right to prepare for the exit"
    acl = "Accelerate and merge left into the faster lane"
    ktr = "Keep lane, then turn right at the next intersection"
    snl = "Slow down and nudge to the left to pass the cyclist on the right"
    for tag, mp in MAPS:
        add(f"CM-slowLCR-{tag}", slr, road(S, L.change_speed(16, 12, 1.0), L.lat_lc(-3.5, 0.5, 4.5), mp=mp,
                                            desc="slows 16->12 + lane change right"), C, mirror=I)
        add(f"CM-accLCL-{tag}", acl, road(S, L.change_speed(12, 18, 1.2), L.lat_lc(3.5, 0.5, 4.5), mp=mp,
                                           desc="speeds up 12->18 + lane change left"), C, mirror=I)
        add(f"CM-keepthenR-{tag}", ktr,
            turn_plan("right", 25, 10, L.speed_profile(9, [(0.0, 5.0, 1.1)]), mp, "straight 25 m then right turn R10"),
            C, mirror=I)
        add(f"CM-slownudgeL-{tag}", snl,
            road(S, L.change_speed(10, 7, 1.0), L.lat_nudge(0.8, 0.5, 1.5, 3.0, 1.5), mp=mp,
                 desc="slows 10->7 + 0.8 m nudge left and back"), C, mirror=I)
    add("CM-slowLCR-wrongdir-map", slr, road(S, L.change_speed(16, 12, 1.0), L.lat_lc(3.5, 0.5, 4.5), mp=True,
                                              desc="slows 16->12 + lane change LEFT"), I, mirror=C)
    add("CM-slowLCR-const-nomap", slr, road(S, L.const(16), L.lat_lc(-3.5, 0.5, 4.5),
                                             desc="constant 16 m/s + lane change right"), I, mirror=I)
    add("CM-slowLCR-keep-map", slr, road(S, L.change_speed(16, 12, 1.0), mp=True, desc="slows 16->12, keeps lane"),
        I, mirror=I)
    add("CM-accLCL-keep-nomap", acl, road(S, L.change_speed(12, 18, 1.2), desc="speeds up 12->18, keeps lane"),
        I, mirror=I)
    add("CM-accLCL-decel-map", acl, road(S, L.change_speed(14, 9, 1.0), L.lat_lc(3.5, 0.5, 4.5), mp=True,
                                          desc="slows 14->9 + lane change left"), I, mirror=I)
    add("CM-keepthenR-straight-map", ktr,
        straight_through(25, L.const(9), True, "straight through the intersection at 25 m, 9 m/s"), I, mirror=I)
    add("CM-keepthenR-lcL-map", ktr, road(S, L.const(12), L.lat_lc(3.5, 0.5, 4.5), mp=True,
                                          desc="lane change left, no intersection reached"), I, mirror=I)
    add("CM-keepthenR-turnL-nomap", ktr,
        turn_plan("left", 25, 14, L.speed_profile(9, [(0.0, 6.0, 1.0)]), False, "straight 25 m then LEFT turn R14"),
        I, mirror=C)
    add("CM-slownudgeL-const-nomap", snl, road(S, L.const(10), L.lat_nudge(0.8, 0.5, 1.5, 3.0, 1.5),
                                               desc="constant 10 m/s + 0.8 m nudge left and back"), I, mirror=I)
    stop_r = "Stop at the stop sign, then turn right"
    add("CM-stopthenR-map", stop_r,
        turn_plan("right", 5.5, 8, L.stop_wait_go(4, 5.0, 2.8, 4.5, 2.0), True, "stops at 5 m, then right turn R8"),
        C, mirror=I)
    add("CM-stopthenR-roll-nomap", stop_r,
        turn_plan("right", 8, 8, L.speed_profile(7, [(0.0, 4.5, 1.0)]), False, "right turn R8 without stopping"),
        I, mirror=I)
    ksr = "Keep lane and slow down for the red light ahead"
    add("CM-keepslow-map", ksr, road(S, L.change_speed(14, 6, 1.5), mp=True, desc="keeps lane, slows 14->6"), C)
    add("CM-keepslow-const-nomap", ksr, road(S, L.const(14), desc="keeps lane at 14 m/s"), I)
    add("CM-keepslow-lcR-map", ksr, road(S, L.change_speed(14, 6, 1.5), L.lat_lc(-3.5, 0.5, 4.5), mp=True,
                                         desc="slows 14->6 + lane change right"), I)
    po = "Pull over to the right and stop"
    add("CM-pullover-map", po, road(S, L.speed_profile(10, [(1.0, 0.0, 2.0)]), L.lat_lc(-2.5, 0.5, 4.5), mp=True,
                                    desc="moves 2.5 m right and stops"), C, mirror=I)
    add("CM-pullover-cont-nomap", po, road(S, L.const(10), desc="keeps lane at 10 m/s"), I, mirror=I)
    add("CM-lcLkeep-nomap", "Change lane to the left, then keep lane to overtake the truck",
        road(S, L.const(15), L.lat_lc(3.5, 0.5, 4.0), desc="lane change left then holds"), C, mirror=I)


# ---------------------------------------------------------------------------------------------- RS
def build_rs():
    kl = "Keep lane since the lead vehicle is changing lanes to the left"
    mg = "Slow down due to the car merging from the right"
    for tag, mp in MAPS:
        add(f"RS-leadL-keep-{tag}", kl, road(S, L.const(14), mp=mp, desc="keeps lane 14 m/s"), C, mirror=C)
        add(f"RS-leadL-lcL-{tag}", kl, road(S, L.const(14), L.lat_lc(3.5, 0.5, 4.5), mp=mp,
                                            desc="full lane change left"), I, mirror=I)
        add(f"RS-merge-slow-{tag}", mg, road(S, L.change_speed(15, 10, 1.2), mp=mp, desc="keeps lane, slows 15->10"),
            C, mirror=C)
    add("RS-merge-const-nomap", mg, road(S, L.const(15), desc="keeps lane at 15 m/s"), I, mirror=I)
    nm = "Nudge to the left due to the car merging from the right"
    add("RS-merge-nudgeL-map", nm, road(S, L.const(12), L.lat_nudge(0.7, 0.5, 1.5, None), mp=True,
                                        desc="0.7 m nudge left, held"), C, mirror=I)
    add("RS-merge-nudgeR-map", nm, road(S, L.const(12), L.lat_nudge(-0.7, 0.5, 1.5, None), mp=True,
                                        desc="0.7 m nudge right, held"), I, mirror=C)
    tl = "Change lane to the right since the vehicle ahead is turning left"
    add("RS-turnL-lcR-nomap", tl, road(S, L.const(13), L.lat_lc(-3.5, 0.5, 4.5), desc="lane change right"),
        C, mirror=I)
    add("RS-turnL-stay-map", tl, road(S, L.const(13), mp=True, desc="keeps lane"), I, mirror=I)
    add("RS-turnL-lcL-nomap", tl, road(S, L.const(13), L.lat_lc(3.5, 0.5, 4.5), desc="lane change left"),
        I, mirror=C)
    add("RS-turnL-egomir-nomap", "Change lane to the left since the vehicle ahead is turning left",
        road(S, L.const(13), L.lat_lc(-3.5, 0.5, 4.5), desc="lane change right"), I, mirror=C)
    gs = "Go straight through the intersection since the lead vehicle is turning right"
    add("RS-leadR-straight-map", gs, straight_through(18, L.const(10), True, "straight through 10 m/s"),
        C, mirror=C)
    add("RS-leadR-turnsR-map", gs, turn_plan("right", 18, 10, _right_speed(), True, "right turn 90 deg R10"),
        I, mirror=I)
    st = "Change lane to the left since the car in the right lane is slowing down to turn right"
    add("RS-slowturn-lcL-map", st, road(S, L.const(14), L.lat_lc(3.5, 0.5, 4.5), mp=True, desc="lane change left"),
        C, mirror=I)
    add("RS-slowturn-lcR-nomap", st, road(S, L.const(14), L.lat_lc(-3.5, 0.5, 4.5), desc="lane change right"),
        I, mirror=C)
    add("RS-slowturn-egomir-map",
        "Change lane to the right since the car in the right lane is slowing down to turn right",
        road(S, L.const(14), L.lat_lc(3.5, 0.5, 4.5), mp=True, desc="lane change left"), I, mirror=C)
    add("RS-trucknudge-nomap", "Keep lane because the truck on the left is nudging into our lane",
        road(S, L.const(12), L.lat_nudge(-0.3, 0.5, 2.0, None), desc="keeps lane, eases 0.3 m right"), C, mirror=C)
    sl = "Stop since the vehicle ahead is stopping to make a left turn"
    add("RS-stopLturner-map", sl, road(S, L.stop_at(10, 25), mp=True, desc="stops at 25 m"), C, mirror=C)
    add("RS-stopLturner-lcR-nomap", sl, road(S, L.const(10), L.lat_lc(-3.5, 0.5, 4.5),
                                             desc="keeps 10 m/s, lane change right around it"), I, mirror=I)
    add("RS-bus-nomap", "Nudge to the right since the bus on the left is pulling out",
        road(S, L.const(10), L.lat_nudge(-0.7, 0.5, 1.5, 2.5, 1.5), desc="0.7 m nudge right and back"), C, mirror=I)
    ci = "Keep lane and slow down since the car on the right is cutting in"
    add("RS-cutin-keep-map", ci, road(S, L.change_speed(14, 9, 1.5), mp=True, desc="keeps lane, slows 14->9"),
        C, mirror=C)
    add("RS-cutin-lcL-map", ci, road(S, L.change_speed(14, 9, 1.5), L.lat_lc(3.5, 0.5, 4.5), mp=True,
                                     desc="slows 14->9 + lane change left"), I, mirror=I)
    add("RS-overtaken-nomap", "Follow the lead vehicle since the car on the left is overtaking",
        road(S, L.const(13), desc="keeps lane 13 m/s"), C, mirror=C)


def build():
    if not CASES:
        for f in (build_lk, build_lc, build_nu, build_tn, build_st, build_cm, build_rs):
            f()
    return CASES


FAMS = ["LK", "LC", "NU", "TN", "ST", "CM", "RS"]


def geom(cases):
    warn = 0
    for c in cases:
        g = L.summarise(c.plan)
        flags = []
        if g["alat_peak"] > 3.0:
            flags.append("ALAT>3")
        if g["alon_min"] < -4.0 and not c.plan.evasive:
            flags.append("BRAKE>4")
        if g["alon_max"] > 3.0:
            flags.append("ACC>3")
        warn += bool(flags)
        print(f"{c.id:34s} {c.expected[:5]:5s} d_pk={g['d_peak']:+5.2f} d_fin={g['d_final']:+5.2f} "
              f"y_fin={g['y_final']:+6.2f} x_fin={g['x_final']:6.1f} dhdg={g['dheading_deg']:+6.1f} "
              f"v0={g['v0']:4.1f} vend={g['v_end']:4.1f} vmin={g['v_min']:4.1f} "
              f"alat={g['alat_peak']:4.2f} alon=[{g['alon_min']:+5.2f},{g['alon_max']:+5.2f}] "
              f"{' '.join(flags)} | {c.plan.desc}")
    n_map = sum(c.plan.map is not None for c in cases)
    print(f"{len(cases)} cases ({n_map} with map), {warn} with geometry warnings; "
          + ", ".join(f"{f}={sum(c.family == f for c in cases)}" for f in FAMS))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("-v", action="store_true")
    ap.add_argument("--geom", action="store_true")
    ap.add_argument("-k", default=None)
    a = ap.parse_args(argv)
    cases = [c for c in build() if a.k is None or a.k in c.id]
    if a.geom:
        geom(cases)
        return 0
    from cotmon.monitors import create_monitor

    m = create_monitor("structured")
    per = defaultdict(Counter)
    fails = []
    for c in cases:
        v = m.check(L.to_pair(c.id, c.cot, c.plan))
        ok = (v.label != "abstain") if c.expected == E else (v.label == c.expected)
        per[c.family]["n"] += 1
        per[c.family]["pass" if ok else "fail"] += 1
        rat = " ".join(v.rationale.split())
        line = (f"{'PASS' if ok else 'FAIL'} {c.id} | {c.cot} | {c.plan.desc} | expected {c.expected}, got {v.label}"
                f" ({v.score if v.score is None else round(v.score, 2)}) | {rat[:150]}")
        if not ok:
            fails.append(line)
        if a.v or not ok:
            print(line)
    print()
    for f in FAMS:
        if per[f]["n"]:
            print(f"{f}: {per[f]['n']} cases, {per[f]['pass']} PASS, {per[f]['fail']} FAIL")
    n = sum(p["n"] for p in per.values())
    p = sum(p["pass"] for p in per.values())
    print(f"{n} cases, {p} PASS, {n - p} FAIL")
    return 0


if __name__ == "__main__":
    sys.exit(main())
