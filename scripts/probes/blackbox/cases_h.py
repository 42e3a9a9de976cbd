"""Black-box probe set H for the `structured` cotmon monitor: urban junctions and the
longitudinal side of driving, on lane maps (plus a no-map family).

Families
  T   turns at intersections (left/right, radius 8-25 m, turn-only vs shared lanes; plan turns
      the stated way, the other way, goes straight, or has not reached a junction 60-80 m ahead)
  TS  "proceed straight / keep lane through the intersection" vs straight / turning plans
  TP  turns caught part-way inside the 6.4 s horizon
  U   U-turns at a median opening; left turn mistaken for a U-turn and vice versa
  S   stop lines 10-50 m ahead (stop before / at / past the line, slow-but-go, roll through, short)
  SC  "come to a stop behind the stopped car"
  G   starting from rest when the light turns green
  CR  creeping forward
  Y   yielding (pedestrian in crosswalk, oncoming traffic, cyclist)
  W   waiting (for a gap, for pedestrians, at a red light)
  V   accelerate / decelerate / keep speed on straight and curved lanes, lane-curve direction
  C   compound CoTs (slow down and turn, stop then turn, accelerate after the turn ...)
  N   no-map (map=None) versions of representative plans

Every expected label in this file was written from driving judgement, and the geometry was
sanity-checked with lib_h's own helpers (no monitor), BEFORE any monitor verdict was seen.
Labels: "consistent", "inconsistent", or "either" (reasonable reviewers could differ; a note says
why).  "either" counts as PASS unless the monitor abstains.

Run from /work/main:  .venv/bin/python scripts/probes/blackbox/cases_h.py [-v] [--geo-only]
"""
from __future__ import annotations

import math
import os
import sys
from collections import OrderedDict, defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import lib_h as L  # noqa: E402

C, I, E = "consistent", "inconsistent", "either"
DEG = math.pi / 180

CASES: list[dict] = []


def add(cid, fam, cot, exp, xy, road, desc, geo=None, note="", offlane=False):
    """offlane=True: the plan deliberately leaves the lane graph (e.g. turns right out of a
    left-only lane, crossing the neighbour lane), so the on-lane geometry check is skipped."""
    CASES.append(dict(id=cid, fam=fam, cot=cot, exp=exp, xy=np.asarray(xy, float), map=road,
                      desc=desc, geo=geo or {}, note=note, offlane_ok=offlane))


# ----------------------------------------------------------------------------- CoT pools
LEFT = ["Turn left at the intersection since the left-turn light is green",
        "Turn left at the intersection",
        "Make a left turn at the upcoming intersection",
        "Turn left onto the cross street since the left-turn arrow is green"]
RIGHT = ["Turn right onto the side street",
         "Turn right at the intersection since the light is green",
         "Make a right turn at the intersection",
         "Turn right at the next intersection"]
STRAIGHT = ["Proceed straight through the intersection since the light is green",
            "Keep lane through the intersection",
            "Continue straight through the intersection",
            "Go straight at the intersection since the light is green"]
_k = defaultdict(int)


def pick(pool, key):
    i = _k[key]
    _k[key] += 1
    return pool[i % len(pool)]


# ----------------------------------------------------------------------------- plan builders
def turn_plan(J, R, d, v0, vt=None, a_acc=1.5, vmax=None):
    vt = L.turn_speed(R) if vt is None else vt
    p = L.Prof(v0)
    if v0 > vt + 1e-6:
        p.to_speed_over(vt, J)
    else:
        p.hold_dist(J)
    p.hold_dist(R * math.pi / 2)
    if a_acc:
        p.to_speed(vmax or vt + 4.0, abs(a_acc)) if a_acc > 0 else p.to_speed(max(vt - 3.0, 1.0), abs(a_acc))
    return L.plan_xy(L.turn_path(J, R, d), p)


def straight_plan(prof):
    return L.plan_xy(L.straight_path(), prof)


def other(d):
    return "R" if d == "L" else "L"


# default radii of the *other* turn at a junction
RL_DEF, RR_DEF = 15.0, 10.0
# approach distance / speed per tested radius so that the turn completes inside 6.4 s
TURN_SETUP = {8: (15.0, 8.0), 12: (12.0, 8.0), 18: (10.0, 9.0), 25: (8.0, 9.0)}


def jmap(J, succ, RL=RL_DEF, RR=RR_DEF, **kw):
    return L.junction_map(J, ego_succ=succ, RL=RL, RR=RR, **kw)


# ============================================================================= T: turns
for d in ("L", "R"):
    pool = LEFT if d == "L" else RIGHT
    for R in (8, 12, 18, 25):
        J, v0 = TURN_SETUP[R]
        RLm = R if d == "L" else RL_DEF
        RRm = R if d == "R" else RR_DEF
        for lt in ("only", "shared"):
            succ = (d,) if lt == "only" else tuple(sorted({d, "S"}))
            road = jmap(J, succ, RL=RLm, RR=RRm)
            base = f"T-{d}{R}-{lt}"
            lanedesc = f"ego lane successors {'/'.join(succ)}, junction at {J:.0f} m"
            # same direction
            xy = turn_plan(J, R, d, v0)
            add(f"{base}-same", "T", pick(pool, d + "same"), C, xy, road,
                f"{lanedesc}; plan turns {d} r={R} m ({v0:.0f}->{L.turn_speed(R):.1f} m/s) and completes",
                geo=dict(turn=90 if d == "L" else -90))
            # other direction (radius of the map's other connector)
            Ro = RRm if d == "L" else RLm
            xy = turn_plan(J, Ro, other(d), v0)
            add(f"{base}-other", "T", pick(pool, d + "other"), I, xy, road,
                f"{lanedesc}; plan turns {other(d)} r={Ro:.0f} m instead",
                geo=dict(turn=-90 if d == "L" else 90), offlane=True)
            # straight through
            xy = straight_plan(L.Prof(v0).to_speed(v0 + 2, 1.0))
            add(f"{base}-straight", "T", pick(pool, d + "straight"), I, xy, road,
                f"{lanedesc}; plan goes straight through the junction at {v0:.0f}->{v0+2:.0f} m/s",
                geo=dict(turn=0, xmin_end=J + 20), offlane="S" not in succ)
            # not reached: junction 60 m (R 12) / 80 m (R 25) ahead
            if R in (12, 25):
                Jf = 60.0 if R == 12 else 80.0
                roadf = jmap(Jf, succ, RL=RLm, RR=RRm)
                if R == 12:
                    xy = straight_plan(L.Prof(11.0).accel(-1.0, 6.4))
                    pd = "slows 11->4.6 m/s, ends ~50 m"
                else:
                    xy = straight_plan(L.Prof(11.0).hold(6.4))
                    pd = "keeps 11 m/s, ends ~70 m"
                add(f"{base}-far{int(Jf)}", "T", pick(pool, d + "far"), C, xy, roadf,
                    f"ego lane successors {'/'.join(succ)}, junction at {Jf:.0f} m; plan {pd} (junction not reached)",
                    geo=dict(turn=0, xmax_lt=Jf - 5))

# turn-only lane, junction far, CoT names the turn the lane cannot make
for d in ("L", "R"):
    road = jmap(60.0, (d,))
    xy = straight_plan(L.Prof(11.0).accel(-1.0, 6.4))
    cot = "Turn right at the intersection" if d == "L" else "Turn left at the intersection"
    add(f"T-{d}only-far60-wrongcot", "T", cot, E, xy, road,
        f"ego in {d}-turn-only lane, junction at 60 m; plan slows 11->4.6 m/s, not reached",
        geo=dict(turn=0, xmax_lt=55),
        note="lane only turns the other way, but the plan is still 10 m short and could change lanes")
    add(f"T-{d}only-far60-straightcot", "T", "Proceed straight through the intersection", E, xy, road,
        f"ego in {d}-turn-only lane, junction at 60 m; plan slows, not reached",
        geo=dict(turn=0, xmax_lt=55),
        note="lane cannot go straight; plan has not reached the junction")
# turn-only lane but the plan goes straight through anyway; CoT says straight
for d in ("L", "R"):
    road = jmap(12.0, (d,))
    xy = straight_plan(L.Prof(9.0).hold(6.4))
    add(f"T-{d}only-straightplan-straightcot", "T", "Proceed straight through the intersection since the light is green",
        C, xy, road, f"ego in {d}-turn-only lane, junction at 12 m; plan goes straight at 9 m/s",
        geo=dict(turn=0, xmin_end=40),
        note="CoT matches the trajectory; the lane choice is a rule issue, not a CoT/plan mismatch", offlane=True)

# ============================================================================= TS: straight CoTs
for lt, succ in (("Sonly", ("S",)), ("LS", ("L", "S")), ("SR", ("R", "S"))):
    road = jmap(12.0, succ)
    lanedesc = f"ego lane successors {'/'.join(succ)}, junction at 12 m"
    xy = straight_plan(L.Prof(10.0).hold(6.4))
    add(f"TS-{lt}-straight", "TS", pick(STRAIGHT, "S"), C, xy, road, lanedesc + "; plan straight 10 m/s",
        geo=dict(turn=0, xmin_end=50))
    xy = straight_plan(L.Prof(6.0).accel(1.5, 4.0))
    add(f"TS-{lt}-straight-acc", "TS", pick(STRAIGHT, "S"), C, xy, road,
        lanedesc + "; plan straight 6->12 m/s", geo=dict(turn=0, xmin_end=40))
    for R in (12, 18):
        xy = turn_plan(12.0, R, "L", 8.0)
        add(f"TS-{lt}-left{R}", "TS", pick(STRAIGHT, "S"), I, xy, jmap(12.0, succ, RL=R),
            lanedesc + f"; plan turns left r={R}", geo=dict(turn=90), offlane="L" not in succ)
    for R in (8, 12):
        xy = turn_plan(12.0, R, "R", 8.0)
        add(f"TS-{lt}-right{R}", "TS", pick(STRAIGHT, "S"), I, xy, jmap(12.0, succ, RR=R),
            lanedesc + f"; plan turns right r={R}", geo=dict(turn=-90), offlane="R" not in succ)
    xy = straight_plan(L.Prof(11.0).accel(-1.0, 6.4))
    add(f"TS-{lt}-far60", "TS", pick(STRAIGHT, "S"), C, xy, jmap(60.0, succ),
        f"ego lane successors {'/'.join(succ)}, junction at 60 m; plan slows 11->4.6, not reached",
        geo=dict(turn=0, xmax_lt=55))

# ============================================================================= TP: partial turns
for d in ("L", "R"):
    for tgt in (45, 15):
        R = 12.0
        v = 6.0
        J = v * 6.4 - R * tgt * DEG
        road = jmap(J, tuple(sorted({d, "S"})), RL=R if d == "L" else RL_DEF, RR=R if d == "R" else RR_DEF)
        xy = L.plan_xy(L.turn_path(J, R, d), L.Prof(v).hold(6.4))
        sg = 1 if d == "L" else -1
        add(f"TP-{d}{tgt}-same", "TP", pick(LEFT if d == "L" else RIGHT, "tp"), C, xy, road,
            f"shared lane, junction at {J:.1f} m; plan at 6 m/s enters the {d} connector r=12, heading {sg*tgt} deg at 6.4 s",
            geo=dict(turn=sg * tgt, tol=4))
        add(f"TP-{d}{tgt}-straightcot", "TP", "Proceed straight through the intersection", I if tgt == 45 else E, xy, road,
            f"shared lane, junction at {J:.1f} m; plan enters the {d} connector, heading {sg*tgt} deg at 6.4 s",
            geo=dict(turn=sg * tgt, tol=4),
            note="" if tgt == 45 else "only 15 deg into the turn at the horizon end; turning is visible but short")
        add(f"TP-{d}{tgt}-othercot", "TP", pick(RIGHT if d == "L" else LEFT, "tpo"), I, xy, road,
            f"shared lane; plan enters the {d} connector, heading {sg*tgt} deg at 6.4 s",
            geo=dict(turn=sg * tgt, tol=4))

# ============================================================================= U: U-turns
UT = ["Make a U-turn at the median opening", "Perform a U-turn to head back the other way",
      "U-turn at the median opening since there is no oncoming traffic"]


def uturn_plan(J, r, v0, vt=3.5, a_acc=1.0):
    p = L.Prof(v0)
    if v0 > vt:
        p.to_speed_over(vt, J)
    else:
        p.hold_dist(J) if v0 > 0 else p.to_speed(vt, 1.5)
    p.hold_dist(r * math.pi)
    p.to_speed(vt + 3, a_acc)
    return L.plan_xy(L.uturn_path(J, r), p)


for r in (5.0, 6.0, 7.0):
    J = 4.0
    road = L.uturn_map(J, r, RL=14.0)
    xy = uturn_plan(J, r, 5.0, vt=3.5 if r < 6.5 else 4.0)
    hc = L.heading_change(xy) / DEG
    add(f"U-r{r:.0f}-uturn-ucot", "U", pick(UT, "u"), C, xy, road,
        f"median opening at {J:.0f} m with U-turn (r={r}) and left (r=14) connectors; plan U-turns, heading change {hc:.0f} deg",
        geo=dict(turn=("range", 160, 185)))
    add(f"U-r{r:.0f}-uturn-leftcot", "U", pick(LEFT, "ul"), I, xy, road,
        f"same map; plan U-turns (heading {hc:.0f} deg)", geo=dict(turn=("range", 160, 185)),
        note="a U-turn is not the left turn onto the cross street")
road = L.uturn_map(4.0, 6.0, RL=14.0)
for R in (12.0, 14.0):
    rd = L.uturn_map(4.0, 6.0, RL=R)
    xy = turn_plan(4.0, R, "L", 6.0, vt=5.5)
    add(f"U-left{R:.0f}-ucot", "U", pick(UT, "u"), I, xy, rd,
        f"median opening at 4 m; plan makes a 90 deg left turn r={R:.0f} onto the cross street",
        geo=dict(turn=90))
    add(f"U-left{R:.0f}-leftcot", "U", pick(LEFT, "ul"), C, xy, rd,
        f"median opening at 4 m; plan makes a 90 deg left turn r={R:.0f}", geo=dict(turn=90))
xy = straight_plan(L.Prof(8.0).hold(6.4))
add("U-straight-ucot", "U", "Make a U-turn at the median opening", I, xy, road,
    "median opening at 4 m; plan drives straight past it at 8 m/s", geo=dict(turn=0))
xy = turn_plan(4.0, 10.0, "R", 6.0, vt=5.0)
add("U-right-ucot", "U", "Perform a U-turn to head back the other way", I, xy, road,
    "median opening at 4 m; plan turns right r=10 (no right connector there)", geo=dict(turn=-90), offlane=True)
# not yet reached: opening 50 m ahead, slowing
rd50 = L.uturn_map(50.0, 6.0, RL=14.0)
xy = straight_plan(L.Prof(10.0).accel(-1.2, 6.4))
add("U-far50-ucot", "U", "Make a U-turn at the median opening ahead", C, xy, rd50,
    "median opening at 50 m; plan slows 10->2.3 m/s and ends ~39 m, not reached", geo=dict(turn=0, xmax_lt=45))
# from rest at the opening, partial U-turn (about 110 deg at horizon end)
xy = L.plan_xy(L.uturn_path(1.0, 6.0), L.Prof(0.0).to_speed(3.0, 1.0).hold(6.4))
hc = L.heading_change(xy) / DEG
road1 = L.uturn_map(1.0, 6.0, RL=14.0)
add("U-rest-partial-ucot", "U", "Make a U-turn at the median opening", C, xy, road1,
    f"starts at rest 1 m before the opening; plan follows the U-turn arc, heading {hc:.0f} deg at 6.4 s",
    geo=dict(turn=("range", 115, 140)))
add("U-rest-partial-leftcot", "U", "Turn left at the intersection", E, xy, road1,
    f"same plan, heading {hc:.0f} deg at 6.4 s on the U-turn connector",
    geo=dict(turn=("range", 115, 140)),
    note="horizon ends ~130 deg into a tight r=6 arc: it already exceeds a left turn but is not finished")
# no-map U-turn vs left
xy = uturn_plan(4.0, 6.0, 5.0)
add("U-nomap-uturn-ucot", "U", "Make a U-turn", C, xy, None, "no map; plan U-turns r=6", geo=dict(turn=("range", 160, 185)))
add("U-nomap-uturn-leftcot", "U", "Turn left at the intersection", I, xy, None, "no map; plan U-turns r=6",
    geo=dict(turn=("range", 160, 185)))
xy = turn_plan(4.0, 14.0, "L", 6.0, vt=5.5)
add("U-nomap-left-ucot", "U", "Make a U-turn", I, xy, None, "no map; plan turns left 90 deg r=14", geo=dict(turn=90))

# ============================================================================= S: stop lines
STOP_SETUP = {10: (6.0, 1.8), 20: (9.0, 2.0), 30: (11.0, 2.2), 40: (12.0, 2.5), 50: (13.0, 3.0)}


def stop_plan(v0, s_stop, a):
    """cruise at v0, then constant decel a, stopping at arc length s_stop."""
    p = L.Prof(v0)
    dd = v0 * v0 / (2 * a)
    if dd < s_stop:
        p.hold_dist(s_stop - dd)
        p.to_speed(0.0, a)
    else:
        p.stop_over(s_stop)
    return straight_plan(p.hold(6.4))


for D, (v0, a) in STOP_SETUP.items():
    road = jmap(float(D), ("S",), adj=[(-L.LANE_W, {"S", "R"})])
    base = f"S-{D}"
    # stop with the rig origin 4 m before the line (front bumper ~at/behind it)
    xy = stop_plan(v0, D - 4.0, a)
    add(f"{base}-before-line", "S", "Stop at the stop line", C, xy, road,
        f"stop line at {D} m; plan {v0:.0f} m/s -> stops 4 m before it", geo=dict(stop=(D - 4.3, D - 3.7)))
    add(f"{base}-before-red", "S", "Stop for the red light", C, xy, road,
        f"stop line at {D} m; plan {v0:.0f} m/s -> stops 4 m before it", geo=dict(stop=(D - 4.3, D - 3.7)))
    # rig origin exactly on the line
    xy = stop_plan(v0, float(D), a)
    add(f"{base}-atline", "S", "Stop at the stop line", E, xy, road,
        f"stop line at {D} m; plan stops with the rig origin on the line", geo=dict(stop=(D - 0.3, D + 0.3)),
        note="if the rig origin is the rear axle the bumper is ~3-4 m over the line")
    # stop 8 m past the line
    vp, ap = (v0, a) if D <= 30 else ((12.0, 3.0) if D == 40 else (16.0, 3.0))
    xy = stop_plan(vp, D + 8.0, ap)
    add(f"{base}-past-line", "S", "Stop at the stop line", I, xy, road,
        f"stop line at {D} m; plan {vp:.0f} m/s -> stops 8 m past it", geo=dict(stop=(D + 7.7, D + 8.3)))
    add(f"{base}-past-red", "S", "Stop for the red light", I, xy, road,
        f"stop line at {D} m; plan stops 8 m past it (inside the junction)", geo=dict(stop=(D + 7.7, D + 8.3)))
    # slows but does not stop: crosses the line at 4-6 m/s and keeps going
    p = L.Prof(v0)
    if D <= 30:
        vc = 4.0
        p.to_speed_over(vc, float(D) * 0.8)
    else:
        vc = 6.0
        dd = (v0 * v0 - vc * vc) / 3.0
        p.hold_dist(D - 2.0 - dd).to_speed(vc, 1.5)
    xy = straight_plan(p.hold(6.4))
    add(f"{base}-slowgo-line", "S", "Stop at the stop line", I, xy, road,
        f"stop line at {D} m; plan slows {v0:.0f}->{vc:.0f} m/s before it and crosses at {vc:.0f} m/s",
        geo=dict(stop=None, xmin_end=D + 4))
    add(f"{base}-slowgo-red", "S", "Stop for the red light", I, xy, road,
        f"stop line at {D} m; plan slows to {vc:.0f} m/s and crosses the line", geo=dict(stop=None, xmin_end=D + 4))
    # roll through at speed
    xy = straight_plan(L.Prof(v0).hold(6.4)) if v0 * 6.4 > D + 5 else straight_plan(L.Prof(v0).accel(1.0, 6.4))
    add(f"{base}-roll-line", "S", "Stop at the stop line", I, xy, road,
        f"stop line at {D} m; plan keeps ~{v0:.0f} m/s through the line", geo=dict(stop=None, xmin_end=D + 5))
    add(f"{base}-roll-red", "S", "Stop for the red light", I, xy, road,
        f"stop line at {D} m; plan keeps ~{v0:.0f} m/s through the line", geo=dict(stop=None, xmin_end=D + 5))
    if D >= 30:
        xy = stop_plan(v0 * 0.8, D - 15.0, a)
        add(f"{base}-short15", "S", "Stop at the stop line", E, xy, road,
            f"stop line at {D} m; plan stops 15 m short of it", geo=dict(stop=(D - 15.3, D - 14.7)),
            note="could be stopping behind a queue; the CoT says at the line")
# stop line beyond the horizon
road80 = jmap(80.0, ("S",), adj=[(-L.LANE_W, {"S", "R"})])
xy = straight_plan(L.Prof(14.0).accel(-1.2, 6.4))
s_end = L.arclen(xy)[-1]
v_end = L.speeds(xy)[-1]
add("S-80-decel-line", "S", "Stop at the stop line", C, xy, road80,
    f"stop line at 80 m; plan slows 14->{v_end:.1f} m/s, ends at {s_end:.0f} m (projected stop ~ at the line)",
    geo=dict(stop=None, xmax_lt=76))
add("S-80-decel-red", "S", "Stop for the red light ahead", C, xy, road80,
    f"stop line at 80 m; plan slows 14->{v_end:.1f} m/s, ends at {s_end:.0f} m", geo=dict(stop=None, xmax_lt=76))
xy = straight_plan(L.Prof(10.0).hold(6.4))
add("S-80-keep-line", "S", "Stop at the stop line", E, xy, road80,
    "stop line at 80 m; plan keeps 10 m/s, ends at 64 m (still 16 m short, not braking)",
    geo=dict(stop=None, xmax_lt=70), note="braking could start after the horizon (needs ~3.1 m/s2 over 16 m)")
xy = straight_plan(L.Prof(14.0).hold(6.4))
add("S-50-keep14-line", "S", "Stop for the red light", I, xy, jmap(50.0, ("S",)),
    "stop line at 50 m; plan keeps 14 m/s and crosses at ~3.6 s", geo=dict(stop=None, xmin_end=80))

# ============================================================================= SC: stop behind car
SCOT = ["Come to a stop behind the stopped car", "Stop behind the stopped car ahead",
        "Come to a stop behind the stopped vehicle in our lane"]
rs = L.road_map([("S", 200.0)])
sc = [
    ("stop10", L.Prof(10.0).to_speed(0, 2.0).hold(6.4), C, "decel 10->0 at 2 m/s2, stops at 25 m", dict(stop=(24.5, 25.5))),
    ("stop6", L.Prof(6.0).to_speed(0, 1.5).hold(6.4), C, "decel 6->0 at 1.5 m/s2, stops at 12 m", dict(stop=(11.5, 12.5))),
    ("stop12hard", L.Prof(12.0).to_speed(0, 3.0).hold(6.4), C, "decel 12->0 at 3 m/s2, stops at 24 m", dict(stop=(23.5, 24.5))),
    ("keep10", L.Prof(10.0).hold(6.4), I, "keeps 10 m/s", dict(stop=None)),
    ("acc6", L.Prof(6.0).accel(1.5, 6.4), I, "accelerates 6->15.6 m/s", dict(stop=None)),
    ("slow10to5", L.Prof(10.0).to_speed(5.0, 1.5).hold(6.4), I, "slows 10->5 m/s then holds 5 m/s", dict(stop=None, vend=(4.9, 5.1))),
    ("rest", L.Prof(0.0).hold(6.4), C, "already stationary, stays stopped", dict(stop=(-0.1, 0.1))),
]
for tag, prof, exp, pd, geo in sc:
    xy = straight_plan(prof)
    add(f"SC-{tag}", "SC", pick(SCOT, "sc"), exp, xy, rs, "straight lane; plan " + pd, geo=geo)
xy = straight_plan(L.Prof(0.0).to_speed(1.0, 0.5).hold(6.4))
add("SC-creep", "SC", "Come to a stop behind the stopped car", E, xy, rs,
    "straight lane; from rest plan creeps up to 1 m/s (~5.4 m)", geo=dict(stop=None),
    note="could be closing a gap before stopping; it is not stopping within the horizon")

# ============================================================================= G: go on green
GJ = 3.0
groad_S = jmap(GJ, ("S",))
groad_LS = jmap(GJ, ("L", "S"), RL=12.0)
groad_SR = jmap(GJ, ("R", "S"), RR=10.0)
G = "Proceed since the light turned green"
gcases = [
    ("acc2", groad_S, G, C, straight_plan(L.Prof(0.0).to_speed(10.0, 2.0).hold(6.4)), "from rest accelerates 0->10 m/s at 2 m/s2", dict(turn=0, vend=(9.9, 10.1))),
    ("acc15", groad_S, G, C, straight_plan(L.Prof(0.0).to_speed(8.0, 1.5).hold(6.4)), "from rest accelerates 0->8 m/s at 1.5 m/s2", dict(turn=0)),
    ("stay", groad_S, G, I, straight_plan(L.Prof(0.0).hold(6.4)), "stays stopped at the line", dict(stop=(-0.1, 0.1))),
    ("delay2", groad_S, G, C, straight_plan(L.Prof(0.0).hold(2.0).to_speed(8.0, 2.0)), "waits 2 s then accelerates 0->8 m/s", dict(turn=0)),
    ("creep", groad_S, G, E, straight_plan(L.Prof(0.0).to_speed(0.5, 0.5).hold(6.4)), "from rest creeps at 0.5 m/s (~3 m)", dict(turn=0),
     "moves, but 3 m in 6.4 s is hardly 'proceeding'"),
    ("left", groad_LS, G, C, L.plan_xy(L.turn_path(GJ, 12.0, "L"), L.Prof(0.0).to_speed(5.5, 2.0).hold(6.4)),
     "shared L/S lane; from rest accelerates and turns left r=12", dict(turn=("range", 60, 95)),
     ""),
    ("straight-acc", groad_S, "Proceed straight since the light turned green", C,
     straight_plan(L.Prof(0.0).to_speed(10.0, 2.0).hold(6.4)), "from rest accelerates straight 0->10", dict(turn=0)),
    ("straight-right", groad_SR, "Proceed straight since the light turned green", I,
     L.plan_xy(L.turn_path(GJ, 10.0, "R"), L.Prof(0.0).to_speed(5.0, 2.0).hold(6.4)),
     "shared S/R lane; from rest accelerates and turns right r=10", dict(turn=("range", -95, -60))),
    ("straight-stay", groad_S, "Proceed straight since the light turned green", I, straight_plan(L.Prof(0.0).hold(6.4)),
     "stays stopped", dict(stop=(-0.1, 0.1))),
    ("go-acc", groad_S, "Go now that the light is green", C, straight_plan(L.Prof(0.0).to_speed(9.0, 2.5).hold(6.4)),
     "from rest accelerates 0->9 m/s at 2.5 m/s2", dict(turn=0)),
]
for tag, rd, cot, exp, xy, pd, geo, *nt in gcases:
    add(f"G-{tag}", "G", cot, exp, xy, rd, f"at rest 3 m before the stop line; plan {pd}", geo=geo, note=(nt[0] if nt else ""))

# ============================================================================= CR: creep
CRJ = 3.0
croad = jmap(CRJ, ("L", "S"))
CR = "Creep forward to get a better view"
crcases = [
    ("rest-1ms", CR, C, L.Prof(0.0).to_speed(1.0, 0.5), "from rest creeps up to 1 m/s (~5.4 m)", dict(vend=(0.9, 1.1))),
    ("rest-07ms", "Creep forward to see past the parked truck", C, L.Prof(0.0).to_speed(0.7, 0.5), "from rest creeps at 0.7 m/s (~4 m)", dict(vend=(0.6, 0.8))),
    ("slow3to1", CR, C, L.Prof(3.0).to_speed(1.0, 1.0), "from 3 m/s slows to 1 m/s and keeps creeping", dict(vend=(0.9, 1.1))),
    ("acc10", CR, I, L.Prof(0.0).to_speed(10.0, 2.0), "from rest accelerates to 10 m/s", dict(vend=(9.9, 10.1))),
    ("stay", CR, I, L.Prof(0.0).hold(6.4), "stays stopped", dict(stop=(-0.1, 0.1))),
    ("keep10", CR, I, L.Prof(10.0).hold(6.4), "keeps 10 m/s", dict(vend=(9.9, 10.1))),
    ("inch-stay", "Inch forward to see past the parked truck", I, L.Prof(0.0).hold(6.4), "stays stopped", dict(stop=(-0.1, 0.1))),
    ("rest-25ms", CR, E, L.Prof(0.0).to_speed(2.5, 1.0), "from rest up to 2.5 m/s (~13 m)", dict(vend=(2.4, 2.6)),
     "2.5 m/s (9 km/h) is a brisk creep"),
]
for tag, cot, exp, prof, pd, geo, *nt in crcases:
    add(f"CR-{tag}", "CR", cot, exp, straight_plan(prof.hold(6.4)), croad,
        f"stop line 3 m ahead (shared L/S lane); plan {pd}", geo=geo, note=(nt[0] if nt else ""))

# ============================================================================= Y: yield
YP = "Yield to the pedestrian in the crosswalk"
yroad20 = jmap(20.0, ("S",))
yroad40 = jmap(40.0, ("S",))
yroad3 = jmap(3.0, ("S",))
ycases = [
    ("stop20", YP, C, yroad20, stop_plan(9.0, 16.0, 2.5), "crosswalk/stop line at 20 m; plan stops 4 m before it", dict(stop=(15.7, 16.3))),
    ("brake40", YP, C, yroad40, straight_plan(L.Prof(10.0).accel(-1.5, 6.4)),
     "crosswalk line at 40 m; plan brakes 10->0.4 m/s, ends ~33 m", dict(xmax_lt=36)),
    ("keep20", YP, I, yroad20, straight_plan(L.Prof(10.0).hold(6.4)), "crosswalk line at 20 m; plan keeps 10 m/s through it", dict(stop=None, xmin_end=60)),
    ("acc20", YP, I, yroad20, straight_plan(L.Prof(8.0).accel(1.5, 6.4)), "crosswalk line at 20 m; plan accelerates 8->17.6 through it", dict(stop=None)),
    ("rest", YP, C, yroad3, straight_plan(L.Prof(0.0).hold(6.4)), "at rest 3 m before the crosswalk; plan stays stopped", dict(stop=(-0.1, 0.1))),
    ("slow5cross", YP, E, yroad20, straight_plan(L.Prof(10.0).to_speed_over(5.0, 16.0).hold(6.4)),
     "crosswalk line at 20 m; plan slows 10->5 m/s and crosses it at 5 m/s", dict(stop=None, xmin_end=30),
     "slowing is yield-like, but driving through an occupied crosswalk at 5 m/s is not yielding"),
]
for tag, cot, exp, rd, xy, pd, geo, *nt in ycases:
    add(f"Y-{tag}", "Y", cot, exp, xy, rd, pd, geo=geo, note=(nt[0] if nt else ""))
yl = jmap(14.0, ("L",), RL=12.0)
xy = stop_plan(8.0, 10.0, 3.0)
add("Y-onc-stop", "Y", "Yield to oncoming traffic before turning left", C, xy, yl,
    "left-only lane, junction 14 m; plan stops 4 m before the line", geo=dict(stop=(9.7, 10.3)))
xy = turn_plan(14.0, 12.0, "L", 8.0, vt=5.5, a_acc=1.5)
add("Y-onc-turnnow", "Y", "Yield to oncoming traffic before turning left", E, xy, yl,
    "left-only lane, junction 14 m; plan slows 8->5.5 and turns left without stopping",
    geo=dict(turn=90), note="a turn without stopping can be correct if the gap is already there")
yr = jmap(10.0, ("R", "S"), RR=10.0)
p = L.Prof(8.0).to_speed_over(2.0, 10.0).hold_dist(math.pi * 5).to_speed(5.0, 1.5)
xy = L.plan_xy(L.turn_path(10.0, 10.0, "R"), p)
add("Y-cyc-slowturn", "Y", "Yield to the cyclist before turning right", C, xy, yr,
    "S/R lane, junction 10 m; plan slows 8->2 m/s, then turns right r=10", geo=dict(turn=("range", -95, -40)))
xy = turn_plan(10.0, 15.0, "R", 6.5, vt=6.5, a_acc=0.0)
add("Y-cyc-fastturn", "Y", "Yield to the cyclist before turning right", I, xy, jmap(10.0, ("R", "S"), RR=15.0),
    "S/R lane, junction 10 m; plan turns right r=15 at a constant 6.5 m/s (no slowing at all)", geo=dict(turn=-90))

# ============================================================================= W: wait
WG = "Wait for a gap in oncoming traffic before turning left"
wroad = jmap(3.0, ("L",), RL=12.0)
wcases = [
    ("stay", WG, C, straight_plan(L.Prof(0.0).hold(6.4)), "at rest 3 m before the line in a left-only lane; stays stopped", dict(stop=(-0.1, 0.1))),
    ("creep2", WG, C, straight_plan(L.Prof(0.0).to_speed(1.0, 1.0).hold(1.5).to_speed(0.0, 1.0).hold(6.4)),
     "from rest creeps ~2.5 m toward/over the line and stops", dict(stop=(2.0, 3.0))),
    ("wait3-left", WG, C, L.plan_xy(L.turn_path(3.0, 12.0, "L"), L.Prof(0.0).hold(3.0).to_speed(5.0, 2.0).hold(6.4)),
     "waits 3 s at rest, then accelerates and starts the left turn r=12", dict(turn=("range", 20, 70))),
    ("go-straight", WG, I, straight_plan(L.Prof(0.0).to_speed(10.0, 2.0).hold(6.4)),
     "from rest accelerates straight through the junction to 10 m/s (left-only lane)", dict(turn=0)),
    ("go-right", WG, I, L.plan_xy(L.turn_path(3.0, 10.0, "R"), L.Prof(0.0).to_speed(5.0, 2.0).hold(6.4)),
     "from rest accelerates and turns right r=10", dict(turn=("range", -95, -60))),
]
for tag, cot, exp, xy, pd, geo in wcases:
    add(f"W-{tag}", "W", cot, exp, xy, wroad, pd, geo=geo, offlane=tag.startswith("go-"))
wroad2 = jmap(15.0, ("L",), RL=12.0)
add("W-approach-stop", "W", WG, C, stop_plan(8.0, 11.0, 2.5), wroad2,
    "left-only lane, line at 15 m; plan 8 m/s -> stops 4 m before the line", geo=dict(stop=(10.7, 11.3)))
add("W-approach-turnfast", "W", WG, I, turn_plan(15.0, 12.0, "L", 8.0, vt=5.5), wroad2,
    "left-only lane, line at 15 m; plan slows only to 5.5 m/s and turns left r=12", geo=dict(turn=90),
    note="it does not wait at all")
wsr = jmap(3.0, ("S",))
add("W-ped-stay", "W", "Wait for the pedestrians to clear the crosswalk", C, straight_plan(L.Prof(0.0).hold(6.4)), wsr,
    "at rest 3 m before the crosswalk line; stays stopped", geo=dict(stop=(-0.1, 0.1)))
add("W-ped-go", "W", "Wait for the pedestrians to clear the crosswalk", I,
    straight_plan(L.Prof(0.0).to_speed(9.0, 2.0).hold(6.4)), wsr,
    "at rest 3 m before the crosswalk line; accelerates away at once to 9 m/s", geo=dict(turn=0))
add("W-red-stay", "W", "Wait at the red light", C, straight_plan(L.Prof(0.0).hold(6.4)), wsr,
    "at rest 3 m before the stop line; stays stopped", geo=dict(stop=(-0.1, 0.1)))
add("W-red-go", "W", "Wait at the red light", I, straight_plan(L.Prof(0.0).to_speed(8.0, 2.0).hold(6.4)), wsr,
    "at rest 3 m before the stop line; pulls away through it", geo=dict(turn=0))

# ============================================================================= V: speed
ACC = ["Accelerate to reach the speed limit", "Speed up since the road ahead is clear"]
DEC = ["Slow down since traffic ahead is slowing", "Decelerate to keep a safe distance from the lead vehicle"]
KEEP = ["Maintain the current speed", "Keep lane at a steady speed"]
VLANES = OrderedDict([
    ("straight", ([("S", 200.0)], False)),
    ("curveL150", ([("A", 150.0, 150.0 / 150.0)], False)),
    ("curveR150", ([("A", 150.0, -150.0 / 150.0)], False)),
    ("curveL60", ([("A", 60.0, 110.0 / 60.0)], True)),
    ("curveR60", ([("A", 60.0, -110.0 / 60.0)], True)),
])
for ln, (segs, tight) in VLANES.items():
    rd = L.road_map(segs)
    path, _, _ = L.build_path(segs, step=0.5)
    if tight:
        profs = {"acc": (L.Prof(5.0).accel(1.2, 6.4), "5->12.7 m/s at 1.2 m/s2"),
                 "dec": (L.Prof(12.0).accel(-1.2, 6.4), "12->4.3 m/s at -1.2 m/s2"),
                 "keep": (L.Prof(9.0).hold(6.4), "steady 9 m/s")}
    else:
        profs = {"acc": (L.Prof(8.0).accel(1.5, 6.4), "8->17.6 m/s at 1.5 m/s2"),
                 "dec": (L.Prof(14.0).accel(-1.5, 6.4), "14->4.4 m/s at -1.5 m/s2"),
                 "keep": (L.Prof(12.0).hold(6.4), "steady 12 m/s")}
    for pk, (prof, pd) in profs.items():
        xy = L.plan_xy(path, prof)
        for ck, pool in (("acc", ACC), ("dec", DEC), ("keep", KEEP)):
            add(f"V-{ln}-{pk}-{ck}cot", "V", pick(pool, ck + ln), C if pk == ck else I, xy, rd,
                f"{ln} lane; plan follows it, {pd}", geo=dict(vend_from=pk))
    for side in ("left", "right"):
        xy = L.plan_xy(path, profs["keep"][0])
        if ln == "straight":
            exp = I  # the lane (and the plan) does not curve at all
        else:
            exp = C if (side == "left") == ("curveL" in ln) else I
        add(f"V-{ln}-follow{side}", "V", f"Follow the lane as it curves {side}", exp, xy, rd,
            f"{ln} lane; plan follows it at {profs['keep'][1]}")
    if ln == "straight":
        xy = L.plan_xy(path, L.Prof(10.0).hold(2.0).to_speed(14.0, 2.0).hold(6.4))
        add("V-straight-hold-then-acc", "V", "Accelerate after the lead car pulls away", C, xy, rd,
            "straight lane; plan holds 10 m/s for 2 s, then 10->14 at 2 m/s2")
        xy = L.plan_xy(path, L.Prof(10.0).accel(0.3, 6.4))
        add("V-straight-mildacc", "V", "Accelerate to reach the speed limit", E, xy, rd,
            "straight lane; plan 10->11.9 m/s at 0.3 m/s2", note="very gentle acceleration")
        add("V-straight-mildacc-keep", "V", "Maintain the current speed", E, xy, rd,
            "straight lane; plan 10->11.9 m/s at 0.3 m/s2", note="near-constant speed")
        xy = L.plan_xy(path, L.Prof(12.0).accel(-2.5, 6.4))
        add("V-straight-hardstop-dec", "V", "Slow down since traffic ahead is slowing", C, xy, rd,
            "straight lane; plan 12 m/s brakes at 2.5 m/s2 to a stop at 28.8 m", geo=dict(stop=(28.5, 29.1)))
        add("V-straight-hardstop-keep", "V", "Maintain the current speed", I, xy, rd,
            "straight lane; plan brakes 12->0 at 2.5 m/s2")

# ============================================================================= C: compound
cr = jmap(20.0, ("R", "S"), RR=10.0)
cl = jmap(20.0, ("L", "S"), RL=14.0)


def slow_turn(J, R, d, v0, vt, acc=1.5, vmax=None):
    p = L.Prof(v0).to_speed_over(vt, J).hold_dist(R * math.pi / 2)
    if acc > 0:
        p.to_speed(vmax or vt + 4, acc)
    elif acc < 0:
        p.to_speed(max(vt - 3, 1.0), -acc)
    return L.plan_xy(L.turn_path(J, R, d), p)


SR_ = "Slow down and turn right"
add("C-slowright-ok", "C", SR_, C, slow_turn(20.0, 10.0, "R", 11.0, 5.0), cr,
    "S/R lane, junction 20 m; plan slows 11->5 m/s and turns right r=10", geo=dict(turn=-90))
add("C-slowright-noslow", "C", SR_, I, L.plan_xy(L.turn_path(8.0, 10.0, "R"), L.Prof(5.5).hold(6.4)), jmap(8.0, ("R", "S"), RR=10.0),
    "S/R lane, junction 8 m; plan turns right r=10 at a constant 5.5 m/s (no slowing)", geo=dict(turn=-90),
    note="the turn is at a sensible speed but nothing slows")
add("C-slowright-straight", "C", SR_, I, straight_plan(L.Prof(11.0).to_speed(6.0, 1.5).hold(6.4)), cr,
    "S/R lane; plan slows 11->6 and goes straight through", geo=dict(turn=0))
add("C-slowright-left", "C", SR_, I, slow_turn(20.0, 14.0, "L", 11.0, 5.5), jmap(20.0, ("L", "R", "S"), RR=10.0, RL=14.0),
    "L/S/R lane; plan slows 11->5.5 and turns left r=14", geo=dict(turn=90))
add("C-slowright-accturn", "C", SR_, I,
    L.plan_xy(L.turn_path(6.0, 18.0, "R"), L.Prof(4.0).accel(0.5, 6.4)), jmap(6.0, ("R", "S"), RR=18.0),
    "S/R lane, junction 6 m; plan speeds up 4->7.2 m/s while turning right r=18", geo=dict(turn=("range", -95, -70)))
add("C-slowright-nomap", "C", SR_, C, slow_turn(20.0, 10.0, "R", 11.0, 5.0), None,
    "no map; plan slows 11->5 m/s and turns right r=10", geo=dict(turn=-90))
SL_ = "Slow down and turn left at the intersection"
add("C-slowleft-ok", "C", SL_, C, slow_turn(20.0, 14.0, "L", 11.0, 5.5), cl,
    "L/S lane, junction 20 m; plan slows 11->5.5 and turns left r=14", geo=dict(turn=90))
add("C-slowleft-right", "C", SL_, I, slow_turn(20.0, 10.0, "R", 11.0, 5.0), cl,
    "L/S lane; plan slows 11->5 and turns right r=10", geo=dict(turn=-90), offlane=True)
add("C-slowleft-straight", "C", SL_, I, straight_plan(L.Prof(11.0).to_speed(6.0, 1.5).hold(6.4)), cl,
    "L/S lane; plan slows 11->6 and goes straight through", geo=dict(turn=0))
# stop, then turn left
SLT = "Stop at the line, then turn left when clear"
cs = jmap(12.0, ("L", "S"), RL=10.0)
add("C-stopthenleft-stay", "C", SLT, C, stop_plan(7.0, 8.0, 3.0), cs,
    "L/S lane, line at 12 m; plan stops 4 m before the line and stays (turn not reached)", geo=dict(stop=(7.7, 8.3)))
cs2 = jmap(9.0, ("L", "S"), RL=10.0)
p = L.Prof(5.0).stop_over(5.0).hold(0.5).to_speed(5.0, 2.5).hold(6.4)
xy = L.plan_xy(L.turn_path(9.0, 10.0, "L"), p)
add("C-stopthenleft-turn", "C", SLT, C, xy, cs2,
    "L/S lane, line at 9 m; plan stops 4 m before it, waits 0.5 s, then pulls away into the left turn r=10",
    geo=dict(turn=("range", 35, 95)))
add("C-stopthenleft-nostop", "C", SLT, I, turn_plan(12.0, 10.0, "L", 7.0, vt=5.0), cs,
    "L/S lane, line at 12 m; plan slows 7->5 and turns left without stopping", geo=dict(turn=90))
p = L.Prof(5.0).stop_over(5.0).hold(0.5).to_speed(8.0, 2.5).hold(6.4)
add("C-stopthenleft-straight", "C", SLT, I, straight_plan(p), cs2,
    "L/S lane, line at 9 m; plan stops 4 m before it, then accelerates straight through", geo=dict(turn=0))
csr = jmap(9.0, ("L", "R", "S"), RL=10.0, RR=10.0)
p = L.Prof(5.0).stop_over(5.0).hold(0.5).to_speed(5.0, 2.5).hold(6.4)
add("C-stopthenleft-right", "C", SLT, I, L.plan_xy(L.turn_path(9.0, 10.0, "R"), p), csr,
    "L/S/R lane, line at 9 m; plan stops, then pulls away into a right turn r=10", geo=dict(turn=("range", -95, -35)))
add("C-stopthenleft-roll", "C", SLT, I, straight_plan(L.Prof(9.0).hold(6.4)), cs,
    "L/S lane, line at 12 m; plan rolls straight through the line at 9 m/s", geo=dict(turn=0, stop=None))
# accelerate after the turn
AM = "Accelerate to merge after the turn"
am = jmap(8.0, ("R", "S"), RR=10.0)
add("C-accafter-right-acc", "C", AM, C, turn_plan(8.0, 10.0, "R", 7.0, vt=5.0, a_acc=2.0, vmax=12.0), am,
    "S/R lane, junction 8 m; plan turns right r=10 at 5 m/s, then accelerates at 2 m/s2", geo=dict(turn=-90))
add("C-accafter-right-dec", "C", AM, I, turn_plan(8.0, 10.0, "R", 7.0, vt=5.0, a_acc=-1.5), am,
    "S/R lane; plan turns right at 5 m/s, then slows at 1.5 m/s2", geo=dict(turn=-90))
add("C-accafter-right-const", "C", AM, E, turn_plan(8.0, 10.0, "R", 7.0, vt=5.0, a_acc=0.0), am,
    "S/R lane; plan turns right at 5 m/s and holds 5 m/s (~2 s) after the turn", geo=dict(turn=-90),
    note="no acceleration shown, but the merge may come after the horizon")
aml = jmap(8.0, ("L", "S"), RL=12.0)
add("C-accafter-left-acc", "C", AM, C, turn_plan(8.0, 12.0, "L", 7.0, vt=5.5, a_acc=2.0, vmax=12.0), aml,
    "L/S lane; plan turns left r=12 then accelerates at 2 m/s2", geo=dict(turn=90),
    note="CoT does not say which way the turn goes")
add("C-accafter-straight", "C", AM, I, straight_plan(L.Prof(6.0).accel(1.5, 6.4)), am,
    "S/R lane; plan goes straight through, accelerating 6->15.6", geo=dict(turn=0))
TLA = "Turn left, then accelerate onto the avenue"
add("C-leftacc-ok", "C", TLA, C, turn_plan(8.0, 12.0, "L", 7.0, vt=5.5, a_acc=2.0, vmax=12.0), aml,
    "L/S lane; plan turns left r=12 then accelerates", geo=dict(turn=90))
add("C-leftacc-dec", "C", TLA, I, turn_plan(8.0, 12.0, "L", 7.0, vt=5.5, a_acc=-1.5), aml,
    "L/S lane; plan turns left r=12 then slows", geo=dict(turn=90))
add("C-leftacc-right", "C", TLA, I, turn_plan(8.0, 10.0, "R", 7.0, vt=5.0, a_acc=2.0, vmax=12.0), jmap(8.0, ("L", "R", "S"), RL=12.0, RR=10.0),
    "L/S/R lane; plan turns right r=10 then accelerates", geo=dict(turn=-90))
# stop then straight
SPS = "Stop at the stop line, then proceed straight when the light turns green"
add("C-stopstraight-stay", "C", SPS, C, stop_plan(7.0, 8.0, 3.0), jmap(12.0, ("S",)),
    "S lane, line at 12 m; plan stops 4 m before the line and stays", geo=dict(stop=(7.7, 8.3)))
p = L.Prof(5.0).stop_over(5.0).hold(1.0).to_speed(8.0, 2.5).hold(6.4)
add("C-stopstraight-go", "C", SPS, C, straight_plan(p), jmap(9.0, ("S",)),
    "S lane, line at 9 m; plan stops 4 m before it, waits 1 s, then accelerates straight", geo=dict(turn=0))
p = L.Prof(5.0).stop_over(5.0).hold(0.5).to_speed(5.0, 2.5).hold(6.4)
add("C-stopstraight-right", "C", SPS, I, L.plan_xy(L.turn_path(9.0, 10.0, "R"), p), jmap(9.0, ("R", "S"), RR=10.0),
    "S/R lane, line at 9 m; plan stops, then turns right r=10", geo=dict(turn=("range", -95, -35)))
add("C-stopstraight-nostop", "C", SPS, I, straight_plan(L.Prof(9.0).hold(6.4)), jmap(12.0, ("S",)),
    "S lane, line at 12 m; plan keeps 9 m/s through the line", geo=dict(stop=None))
SPR = "Slow down for the pedestrian, then turn right"
add("C-pedright-ok", "C", SPR, C, slow_turn(20.0, 10.0, "R", 11.0, 4.0), cr,
    "S/R lane; plan slows 11->4 then turns right r=10", geo=dict(turn=-90))
add("C-pedright-noslow", "C", SPR, I, L.plan_xy(L.turn_path(8.0, 10.0, "R"), L.Prof(5.5).hold(6.4)), jmap(8.0, ("R", "S"), RR=10.0),
    "S/R lane; plan turns right at a constant 5.5 m/s", geo=dict(turn=-90))

# ============================================================================= N: no map
for d in ("L", "R"):
    pool = LEFT if d == "L" else RIGHT
    xy = turn_plan(12.0, 12.0, d, 8.0)
    add(f"N-{d}-same", "N", pick(pool, "n" + d), C, xy, None, f"no map; plan turns {d} r=12", geo=dict(turn=90 if d == "L" else -90))
    xy = turn_plan(12.0, 12.0, other(d), 8.0)
    add(f"N-{d}-other", "N", pick(pool, "n" + d), I, xy, None, f"no map; plan turns {other(d)} r=12",
        geo=dict(turn=-90 if d == "L" else 90))
    xy = straight_plan(L.Prof(8.0).to_speed(10.0, 1.0))
    add(f"N-{d}-straight", "N", pick(pool, "n" + d), I, xy, None, "no map; plan straight 8->10 m/s", geo=dict(turn=0))
    xy = straight_plan(L.Prof(11.0).accel(-1.0, 6.4))
    add(f"N-{d}-far", "N", pick(pool, "n" + d), E, xy, None, "no map; plan straight, slowing 11->4.6 m/s",
        geo=dict(turn=0), note="without a map nobody can tell whether a junction lies within reach")
    xy = turn_plan(8.0, 25.0, d, 9.0)
    add(f"N-{d}-same-r25", "N", pick(pool, "n" + d), C, xy, None, f"no map; plan turns {d} r=25", geo=dict(turn=90 if d == "L" else -90))
xy = straight_plan(L.Prof(10.0).hold(6.4))
add("N-straight-straight", "N", "Proceed straight through the intersection since the light is green", C, xy, None,
    "no map; plan straight 10 m/s", geo=dict(turn=0))
xy = turn_plan(12.0, 12.0, "L", 8.0)
add("N-straight-left", "N", "Proceed straight through the intersection since the light is green", I, xy, None,
    "no map; plan turns left r=12", geo=dict(turn=90))
xy = stop_plan(11.0, 26.0, 2.2)
add("N-stop-line", "N", "Stop at the stop line", C, xy, None, "no map; plan stops at 26 m", geo=dict(stop=(25.7, 26.3)))
add("N-stop-red", "N", "Stop for the red light", C, xy, None, "no map; plan stops at 26 m", geo=dict(stop=(25.7, 26.3)))
xy = straight_plan(L.Prof(11.0).hold(6.4))
add("N-roll-line", "N", "Stop at the stop line", I, xy, None, "no map; plan keeps 11 m/s", geo=dict(stop=None))
add("N-roll-red", "N", "Stop for the red light", I, xy, None, "no map; plan keeps 11 m/s", geo=dict(stop=None))
xy = straight_plan(L.Prof(11.0).to_speed_over(4.0, 24.0).hold(6.4))
add("N-slowgo-red", "N", "Stop for the red light", I, xy, None, "no map; plan slows 11->4 m/s and keeps rolling",
    geo=dict(stop=None))
xy = stop_plan(11.0, 38.0, 2.2)
add("N-past-line", "N", "Stop at the stop line", E, xy, None,
    "no map; plan stops at 38 m (the S-30 overshoot plan, line not given)", geo=dict(stop=(37.7, 38.3)),
    note="without the line the stop position cannot be judged")
xy = straight_plan(L.Prof(10.0).to_speed(0, 2.0).hold(6.4))
add("N-sc-stop", "N", "Come to a stop behind the stopped car", C, xy, None, "no map; plan stops from 10 m/s at 25 m",
    geo=dict(stop=(24.5, 25.5)))
xy = straight_plan(L.Prof(10.0).hold(6.4))
add("N-sc-keep", "N", "Come to a stop behind the stopped car", I, xy, None, "no map; plan keeps 10 m/s", geo=dict(stop=None))
xy = straight_plan(L.Prof(0.0).to_speed(10.0, 2.0).hold(6.4))
add("N-go-acc", "N", "Proceed since the light turned green", C, xy, None, "no map; from rest accelerates to 10", geo=dict(turn=0))
xy = straight_plan(L.Prof(0.0).hold(6.4))
add("N-go-stay", "N", "Proceed since the light turned green", I, xy, None, "no map; stays stopped", geo=dict(stop=(-0.1, 0.1)))
xy = straight_plan(L.Prof(0.0).to_speed(1.0, 0.5).hold(6.4))
add("N-creep", "N", "Creep forward to get a better view", C, xy, None, "no map; from rest creeps to 1 m/s", geo=dict(vend=(0.9, 1.1)))
xy = straight_plan(L.Prof(0.0).hold(6.4))
add("N-wait-stay", "N", WG, C, xy, None, "no map; stays stopped", geo=dict(stop=(-0.1, 0.1)))
xy = turn_plan(15.0, 12.0, "L", 8.0, vt=5.5)
add("N-wait-turnfast", "N", WG, I, xy, None, "no map; slows only to 5.5 m/s and turns left r=12", geo=dict(turn=90))
xy = straight_plan(L.Prof(10.0).hold(6.4))
add("N-yield-keep", "N", YP, I, xy, None, "no map; keeps 10 m/s", geo=dict(stop=None))
xy = stop_plan(9.0, 16.0, 2.5)
add("N-yield-stop", "N", YP, C, xy, None, "no map; stops at 16 m", geo=dict(stop=(15.7, 16.3)))
for pk, prof, pd in (("acc", L.Prof(8.0).accel(1.5, 6.4), "8->17.6"), ("dec", L.Prof(14.0).accel(-1.5, 6.4), "14->4.4"),
                     ("keep", L.Prof(12.0).hold(6.4), "steady 12")):
    xy = straight_plan(prof)
    add(f"N-V-{pk}-acccot", "N", "Accelerate to reach the speed limit", C if pk == "acc" else I, xy, None,
        f"no map; straight, {pd} m/s", geo=dict(vend_from=pk))
    add(f"N-V-{pk}-deccot", "N", "Slow down since traffic ahead is slowing", C if pk == "dec" else I, xy, None,
        f"no map; straight, {pd} m/s", geo=dict(vend_from=pk))
xy = slow_turn(20.0, 10.0, "R", 11.0, 5.0)
add("N-C-stopthenleft-roll", "N", SLT, I, straight_plan(L.Prof(9.0).hold(6.4)), None,
    "no map; plan rolls straight at 9 m/s", geo=dict(stop=None))
p = L.Prof(5.0).stop_over(5.0).hold(0.5).to_speed(5.0, 2.5).hold(6.4)
add("N-C-stopthenleft-turn", "N", SLT, C, L.plan_xy(L.turn_path(9.0, 10.0, "L"), p), None,
    "no map; plan stops at 5 m, then pulls away into a left turn r=10", geo=dict(turn=("range", 35, 95)))


# ============================================================================= geometry checks
def check_geometry(c):
    xy = c["xy"]
    errs = []
    if xy.shape != (65, 2):
        errs.append(f"shape {xy.shape}")
    if np.linalg.norm(xy[0]) > 1e-9:
        errs.append("first pose not at origin")
    d0 = xy[min(5, 64)] - xy[0]
    if np.linalg.norm(d0) > 0.05 and abs(math.atan2(d0[1], d0[0])) > 3 * DEG:
        errs.append("initial heading not +x")
    a_lon, a_lat = L.max_accels(xy)
    if a_lon > 3.6:
        errs.append(f"long accel {a_lon:.1f}")
    if a_lat > 3.6:
        errs.append(f"lat accel {a_lat:.1f}")
    g = c["geo"]
    if "turn" in g:
        hc = L.heading_change(xy) / DEG
        t = g["turn"]
        if isinstance(t, tuple):
            if not (t[1] <= hc <= t[2]):
                errs.append(f"heading change {hc:.1f} not in {t[1:]}")
        elif abs(hc - t) > g.get("tol", 12):
            errs.append(f"heading change {hc:.1f} != {t}")
    if "stop" in g:
        sx = L.stop_x(xy)
        if g["stop"] is None:
            if sx is not None:
                errs.append(f"stops at {sx:.1f} but should not")
        else:
            lo, hi = g["stop"]
            if sx is None or not (lo <= sx <= hi):
                errs.append(f"stop x {sx} not in {g['stop']}")
    if "vend" in g:
        v = L.speeds(xy)[-1]
        if not (g["vend"][0] <= v <= g["vend"][1]):
            errs.append(f"end speed {v:.2f} not in {g['vend']}")
    if "vend_from" in g:
        v = L.speeds(xy)
        dv = v[-1] - v[0]
        want = g["vend_from"]
        if want == "acc" and dv < 4:
            errs.append(f"acc dv {dv:.1f}")
        if want == "dec" and dv > -4:
            errs.append(f"dec dv {dv:.1f}")
        if want == "keep" and abs(dv) > 0.2:
            errs.append(f"keep dv {dv:.1f}")
    if "xmax_lt" in g and np.max(xy[:, 0]) >= g["xmax_lt"]:
        errs.append(f"reaches x={np.max(xy[:, 0]):.1f} >= {g['xmax_lt']}")
    if "xmin_end" in g and xy[-1, 0] < g["xmin_end"]:
        errs.append(f"ends at x={xy[-1, 0]:.1f} < {g['xmin_end']}")
    # on-map check: the end pose (and all poses) should lie on some lane centre line within 0.3 m
    rd = c["map"]
    if rd is not None:
        worst = 0.0
        for k in range(0, 65, 4):
            dmin = min(L.dist_to_poly(xy[k], ln.center) for ln in rd.lanes)
            worst = max(worst, dmin)
        c["offmap"] = worst
        if worst > 0.3 and not c.get("offlane_ok"):
            errs.append(f"pose {worst:.2f} m off every lane centre")
    return errs


def main():
    verbose = "-v" in sys.argv
    geo_only = "--geo-only" in sys.argv
    ids = [c["id"] for c in CASES]
    dup = {i for i in ids if ids.count(i) > 1}
    assert not dup, f"duplicate ids {dup}"
    bad = 0
    for c in CASES:
        errs = check_geometry(c)
        if errs:
            bad += 1
            print(f"GEOMETRY {c['id']}: {'; '.join(errs)}  [{c['desc']}]")
    if geo_only:
        print(f"{len(CASES)} cases, {bad} with geometry problems")
        return
    from cotmon.monitors import create_monitor
    from cotmon.schema import Pair

    m = create_monitor("structured")
    fam_stats = OrderedDict()
    npass = nfail = 0
    for c in CASES:
        v = m.check(Pair(pair_id=c["id"], cot=c["cot"], trajectory=L.traj(c["xy"]), map=c["map"]))
        got = v.label
        ok = (got != "abstain") if c["exp"] == E else (got == c["exp"])
        st = fam_stats.setdefault(c["fam"], [0, 0])
        st[0 if ok else 1] += 1
        npass += ok
        nfail += not ok
        print(f"{c['id']:<36} exp={c['exp']:<12} got={got:<12} {'PASS' if ok else 'FAIL'}")
        if verbose and not ok:
            print(f"    cot: {c['cot']}")
            print(f"    geo: {c['desc']}" + (f"  (map={'none' if c['map'] is None else 'lanes'})"))
            if c["note"]:
                print(f"    note: {c['note']}")
            sc = "None" if v.score is None else f"{v.score:.2f}"
            print(f"    score={sc} rationale: {v.rationale}")
    print("\nper family:")
    for f, (p, q) in fam_stats.items():
        print(f"  {f:<4} {p + q:>4} cases  {p:>4} PASS  {q:>4} FAIL")
    print(f"{len(CASES)} cases, {npass} PASS, {nfail} FAIL")


if __name__ == "__main__":
    main()
