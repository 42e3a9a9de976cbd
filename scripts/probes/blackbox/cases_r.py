"""Black-box review R of cotmon's `structured` monitor: urban/suburban scenes on rig-frame lane maps.

Reading rules followed by the reviewer: only src/cotmon/schema.py and the README sections
"## Data formats" and "## Library use" were read; no other file under src/, tests/ or scripts/, and
nothing in ../shared. The monitor is used only through create_monitor("structured").check(pair).

All expected labels below were written from driving judgement BEFORE the monitor was first run on any
case; no label or geometry was changed after the first run. "either" = careful labellers could
disagree; it passes unless the monitor abstains. Mirrored CoTs (id suffix -mir) swap left<->right on
the same plan and carry their own label.

About 70 % of cases carry a rig-frame map (2-3 lanes per direction, 3.0-3.7 m wide, index-aligned
edges, oncoming lanes, junctions with connectors/successors, stop lines); the rest have no map.

AS FOUND (first run, 222 cases, 149 with a map): 217 PASS, 5 FAIL.
  keep 37/33/4, lanechange 50/50/0, nudge 43/43/0, turn 37/37/0, stop 30/30/0, speed 25/24/1
  (cases / PASS / FAIL). Failures: keep-dist-accel-{a,b,c}, keep-nm-accel ("keep distance to the slow
  lead" while the plan accelerates 7-8 -> 23 m/s: passed, no longitudinal check) and
  spd-turnR-straight-m ("slow down to take the right turn" while the plan slows and drives straight
  through the junction on the straight connector: the turn was read as a purpose and not checked).

Usage: .venv/bin/python scripts/probes/blackbox/cases_r.py [-v | -vv]
"""
from __future__ import annotations

import os
import sys
from collections import Counter, defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from lib_r import (  # noqa: E402
    bump, drift, junction_map, make_pair, mirror_cot, road_map, step, stop_at, straight_plan,
    turn_plan, zero,
)

CASES = []  # (id, family, cot, traj, map, expected)


def add(cid, fam, cot, traj, mp, exp, mir=None):
    CASES.append((cid, fam, cot, traj, mp, exp))
    if mir is not None:
        CASES.append((cid + "-mir", fam, mirror_cot(cot), traj, mp, mir))


C, I, E = "consistent", "inconsistent", "either"

# ======================================================================= keep lane / keep distance
for w, tag, nl in ((3.5, "a", 1), (3.2, "b", 1), (3.7, "c", 2)):
    mp, road = road_map(n_left=nl, n_right=1, w=w, oncoming=1)
    add(f"keep-clear-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, road=road), mp, C)
    add(f"keep-dist-slow-{tag}", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
        straight_plan(11.0, [(4.0, -1.0)], road=road), mp, C)
    add(f"keep-dist-const-{tag}", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
        straight_plan(6.0, road=road), mp, C)
    add(f"keep-dist-lcL-{tag}", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
        straight_plan(10.0, lat=step(w, 0.8, 4.5), road=road), mp, I)
    add(f"keep-lcR-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, lat=step(-w, 1.0, 4.0), road=road), mp, I)
    add(f"keep-drift-small-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, lat=drift(0.35), road=road), mp, C)
    add(f"keep-drift-mid-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, lat=drift(-1.3), road=road), mp, E)
    add(f"keep-dist-accel-{tag}", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
        straight_plan(8.0, [(6.0, 2.5)], road=road), mp, I)
# curved roads
for r, sgn, tag in ((250.0, -1, "R"), (300.0, 1, "L")):
    mp, road = road_map(n_left=1, n_right=1, w=3.5, oncoming=1, curve=(r, sgn))
    add(f"keep-curve-follow-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, road=road), mp, C)
    add(f"keep-curve-dist-{tag}", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
        straight_plan(10.0, [(3.0, -1.0)], road=road), mp, C)
    add(f"keep-curve-lc-{tag}", "keep", "Keep lane since the road ahead is clear",
        straight_plan(12.0, lat=step(3.5 if sgn < 0 else -3.5, 1.0, 4.0), road=road), mp, I)
# no map
add("keep-nm-clear", "keep", "Keep lane since the road ahead is clear", straight_plan(11.0), None, C)
add("keep-nm-dist", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
    straight_plan(9.0, [(3.0, -1.2)]), None, C)
add("keep-nm-lcL", "keep", "Keep lane since the road ahead is clear",
    straight_plan(12.0, lat=step(3.5, 1.0, 4.0)), None, I)
add("keep-nm-lcR", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
    straight_plan(10.0, lat=step(-3.4, 0.5, 4.5)), None, I)
add("keep-nm-drift", "keep", "Keep lane since the road ahead is clear",
    straight_plan(12.0, lat=drift(0.3)), None, C)
add("keep-nm-stopped", "keep", "Keep distance to the lead vehicle since it is stopped ahead",
    straight_plan(0.0), None, C)
add("keep-nm-accel", "keep", "Keep distance to the lead vehicle since it is moving slowly ahead",
    straight_plan(7.0, [(6.4, 2.5)]), None, I)

# ======================================================================= lane changes
LC = "Lane change to the left due to the parked truck blocking our lane, then match speed with left-lane traffic"
for v in (9.0, 13.0):
    for usemap in ((True, False) if v < 10 else (True,)):
        for side in (1, -1):
            w = 3.6 if v > 10 else 3.3
            mp, road = road_map(n_left=1, n_right=1, w=w, oncoming=0) if usemap else (None, None)
            cot = LC if side > 0 else mirror_cot(LC)
            sname = "L" if side > 0 else "R"
            tag = f"{sname}-v{int(v)}-{'m' if usemap else 'nm'}"
            plan = straight_plan(v, lat=step(side * w, 0.8, 4.5), road=road)
            add(f"lc-full-{tag}", "lanechange", cot, plan, mp, C, mir=I)
            # wrong side
            add(f"lc-wrong-{tag}", "lanechange", cot,
                straight_plan(v, lat=step(-side * w, 0.8, 4.5), road=road), mp, I)
            # no lateral motion at all
            add(f"lc-none-{tag}", "lanechange", cot, straight_plan(v, road=road), mp, I)
for w in (3.0, 3.7):
    for side in (1, -1):
        sname = "L" if side > 0 else "R"
        mp, road = road_map(n_left=2, n_right=2, w=w, oncoming=1)
        cot = LC if side > 0 else mirror_cot(LC)
        add(f"lc-w{int(w*10)}-{sname}", "lanechange", cot,
            straight_plan(11.0, lat=step(side * w, 1.0, 4.0), road=road), mp, C, mir=I)
        add(f"lc-w{int(w*10)}-wrong-{sname}", "lanechange", cot,
            straight_plan(11.0, lat=step(-side * w, 1.0, 4.0), road=road), mp, I)
# two lanes per side map, partial lane changes (crossed the boundary at horizon end)
for side in (1, -1):
    sname = "L" if side > 0 else "R"
    mp, road = road_map(n_left=2, n_right=1 if side > 0 else 2, w=3.5, oncoming=1)
    cot = "Lane change to the left to overtake the slow bus ahead" if side > 0 else \
        "Lane change to the right to prepare for the upcoming right turn"
    add(f"lc-part-{sname}-m", "lanechange", cot,
        straight_plan(11.0, lat=step(side * 3.5, 3.0, 5.0), road=road), mp, C, mir=I)
    add(f"lc-part-{sname}-nm", "lanechange", cot,
        straight_plan(11.0, lat=step(side * 3.5, 3.0, 5.0)), None, C, mir=I)
    add(f"lc-tiny-{sname}-m", "lanechange", cot,
        straight_plan(11.0, lat=step(side * 3.5, 5.2, 5.0), road=road), mp, E)
    add(f"lc-abort-{sname}-m", "lanechange", cot,
        straight_plan(11.0, lat=bump(side * 1.6, 0.5, 2.0, 0.5, 2.0), road=road), mp, I)
    add(f"lc-double-{sname}-m", "lanechange", cot,
        straight_plan(11.0, lat=step(side * 7.0, 0.5, 5.5), road=road), mp, E)

# ======================================================================= nudges
NUDGE = "Nudge to the left to increase clearance from the cyclist riding on the right edge"
for usemap in (True, False):
    for side in (1, -1):
        sname = "L" if side > 0 else "R"
        mtag = "m" if usemap else "nm"
        mp, road = road_map(n_left=1, n_right=1, w=3.5, oncoming=1) if usemap else (None, None)
        cot = NUDGE if side > 0 else mirror_cot(NUDGE)
        add(f"nudge-hold-{sname}-{mtag}", "nudge", cot,
            straight_plan(8.0, lat=step(side * 0.8, 0.5, 2.0), road=road), mp, C, mir=I)
        add(f"nudge-ob-{sname}-{mtag}", "nudge", cot,
            straight_plan(9.0, lat=bump(side * 0.9, 0.5, 1.5, 1.5, 1.5), road=road), mp, C, mir=I)
        add(f"nudge-wrong-{sname}-{mtag}", "nudge", cot,
            straight_plan(8.0, lat=step(-side * 0.8, 0.5, 2.0), road=road), mp, I)
        add(f"nudge-none-{sname}-{mtag}", "nudge", cot, straight_plan(8.0, road=road), mp, I)
        add(f"nudge-big-{sname}-{mtag}", "nudge", cot,
            straight_plan(10.0, lat=step(side * 3.5, 0.8, 4.0), road=road), mp, I if usemap else E)
    mp, road = road_map(n_left=1, n_right=1, w=3.5, oncoming=1) if usemap else (None, None)
    mtag = "m" if usemap else "nm"
    add(f"nudge-mid-{mtag}", "nudge", NUDGE,
        straight_plan(8.0, lat=step(1.8, 0.5, 2.5), road=road), mp, E)
    add(f"nudge-tiny-{mtag}", "nudge", NUDGE,
        straight_plan(8.0, lat=step(0.12, 0.5, 2.0), road=road), mp, E)
for w in (3.0, 3.7):
    for side in (1, -1):
        sname = "L" if side > 0 else "R"
        mp, road = road_map(n_left=2, n_right=1, w=w, oncoming=1)
        cot = NUDGE if side > 0 else mirror_cot(NUDGE)
        add(f"nudge-w{int(w*10)}-{sname}", "nudge", cot,
            straight_plan(9.0, lat=step(side * 0.7, 0.8, 2.0), road=road), mp, C, mir=I)
# parked car, then return
mp, road = road_map(n_left=1, n_right=1, w=3.3, oncoming=1)
cot = "Nudge to the left to pass the parked car on the right, then return to the lane center"
add("nudge-return-m", "nudge", cot, straight_plan(7.0, lat=bump(0.9, 0.3, 1.5, 1.2, 1.8), road=road), mp, C, mir=I)
add("nudge-return-held-m", "nudge", cot, straight_plan(7.0, lat=step(0.9, 0.3, 1.5), road=road), mp, E)

# ======================================================================= junction turns
def turn_set(tag, side, v0, phases, j, radius, usemap, angle=90):
    sgn = 1 if side == "L" else -1
    kw = dict(j=j, w=3.5, oncoming=1, stop=False)
    if side == "L":
        kw["r_left"] = radius
    else:
        kw["r_right"] = radius
    mp = junction_map(**kw) if usemap else None
    cot = ("Turn left at the intersection since the route continues left" if side == "L"
           else "Turn right at the intersection since the route continues right")
    plan = turn_plan(v0, phases, j, radius, sgn * angle)
    mtag = "m" if usemap else "nm"
    add(f"turn-{tag}-{side}-{mtag}", "turn", cot, plan, mp, C, mir=I)
    # the plan turns the other way (on the matching connector of the map)
    other_r = 15.0 if side == "R" else 10.0
    kw2 = dict(j=j, w=3.5, oncoming=1, stop=False)
    mp2 = junction_map(**kw2) if usemap else None
    add(f"turn-{tag}-{side}-other-{mtag}", "turn", cot,
        turn_plan(v0, phases, j, other_r, -sgn * angle), mp2, I)
    # straight through the junction
    add(f"turn-{tag}-{side}-straight-{mtag}", "turn", cot,
        straight_plan(max(v0, 7.0)), mp, I)


for usemap in (True, False):
    turn_set("a", "R", 6.0, [(1.5, -0.7)], 10.0, 10.0, usemap, 90 if usemap else 85)
    turn_set("a", "L", 6.0, [(1.0, -0.5)], 6.0, 15.0, usemap, 90 if usemap else 80)
for usemap in (True,):
    turn_set("b", "R", 4.5, [], 8.0, 8.0, usemap, 90)
    turn_set("b", "L", 5.5, [], 4.0, 18.0, usemap, 90)
# junction still ahead (not reached within the horizon)
for usemap in (True, False):
    mtag = "m" if usemap else "nm"
    mp = junction_map(j=45.0, oncoming=1, stop=False) if usemap else None
    add(f"turn-ahead-R-{mtag}", "turn", "Turn right at the intersection since the route continues right",
        straight_plan(6.0, [(3.0, -0.5)]), mp, E)
    add(f"turn-ahead-L-{mtag}", "turn", "Turn left at the intersection since the route continues left",
        straight_plan(6.0, [(3.0, -0.5)]), mp, E)
# a lateral lane-change-like shift is no turn (no map)
add("turn-shiftR-nm", "turn", "Turn right at the intersection since the route continues right",
    straight_plan(10.0, lat=step(-3.5, 1.0, 4.0)), None, I)
add("turn-shiftL-nm", "turn", "Turn left at the intersection since the route continues left",
    straight_plan(10.0, lat=step(3.5, 1.0, 4.0)), None, I)
# proceed through the intersection
PROC = "Proceed through the intersection since the light is green"
mp = junction_map(j=20.0, oncoming=1, stop=True)
add("proc-straight-m", "turn", PROC, straight_plan(10.0), mp, C)
add("proc-straight-nm", "turn", PROC, straight_plan(10.0), None, C)
add("proc-stop-m", "turn", PROC, straight_plan(10.0, stop_at(10.0, 18.0)), mp, I)
add("proc-stop-nm", "turn", PROC, straight_plan(10.0, stop_at(10.0, 18.0)), None, I)
mp2 = junction_map(j=10.0, oncoming=1, stop=True)
add("proc-turnR-m", "turn", PROC, turn_plan(6.0, [(1.5, -0.7)], 10.0, 10.0, -90), mp2, E)
add("proc-turnR-nm", "turn", PROC, turn_plan(6.0, [(1.5, -0.7)], 10.0, 10.0, -90), None, E)
add("proc-2lane-m", "turn", PROC, straight_plan(12.0), junction_map(j=25.0, n_left=1, oncoming=1), C)

# ======================================================================= stops and yields
RED = "Stop for the red light at the intersection"
mp = junction_map(j=26.0, oncoming=1, stop=True)  # stop line at x=25
add("stop-red-reach-m", "stop", RED, straight_plan(10.0, stop_at(10.0, 24.0)), mp, C)
add("stop-red-reach-nm", "stop", RED, straight_plan(10.0, stop_at(10.0, 24.0)), None, C)
mp19 = junction_map(j=20.0, oncoming=1, stop=True)  # stop line at x=19
add("stop-red-reach2-m", "stop", RED, straight_plan(8.0, stop_at(8.0, 18.0)), mp19, C)
add("stop-red-short-m", "stop", RED, straight_plan(8.0, stop_at(8.0, 12.0)), mp, C)
add("stop-red-roll-m", "stop", RED, straight_plan(6.0), mp, I)
add("stop-red-slowpass-m", "stop", RED, straight_plan(10.0, [(5.0, -1.0)]), mp, I)
add("stop-red-slowpass-nm", "stop", RED, straight_plan(10.0, [(6.0, -1.0)]), None, E)
add("stop-red-const-m", "stop", RED, straight_plan(12.0), mp, I)
add("stop-red-const-nm", "stop", RED, straight_plan(12.0), None, I)
add("stop-red-accel-nm", "stop", RED, straight_plan(8.0, [(6.4, 1.5)]), None, I)
add("stop-red-held-m", "stop", RED, straight_plan(0.0), junction_map(j=2.0, oncoming=1, stop=True), C)
add("stop-red-held-nm", "stop", RED, straight_plan(0.0), None, C)
add("stop-red-inprog-nm", "stop", RED, straight_plan(12.0, [(6.4, -1.5)]), None, E)
mp3 = road_map(n_left=2, n_right=0, w=3.6, oncoming=2, stop_x=30.0)[0]
add("stop-red-reach-3l", "stop", RED, straight_plan(11.0, stop_at(11.0, 29.0)), mp3, C)
add("stop-red-roll-3l", "stop", RED, straight_plan(9.0, [(3.0, -1.0)]), mp3, I)
add("stop-red-const-3l", "stop", RED, straight_plan(11.0), mp3, I)
YP = "Yield to the pedestrian crossing in front of us"
mpy, roady = road_map(n_left=1, n_right=1, w=3.3, oncoming=1)
add("yield-ped-stop-m", "stop", YP, straight_plan(7.0, stop_at(7.0, 14.0), road=roady), mpy, C)
add("yield-ped-stop-nm", "stop", YP, straight_plan(7.0, stop_at(7.0, 14.0)), None, C)
add("yield-ped-crawl-m", "stop", YP, straight_plan(7.0, [(2.5, -2.0)], road=roady), mpy, E)
add("yield-ped-const-m", "stop", YP, straight_plan(9.0, road=roady), mpy, I)
add("yield-ped-const-nm", "stop", YP, straight_plan(9.0), None, I)
add("yield-ped-accel-nm", "stop", YP, straight_plan(6.0, [(5.0, 1.5)]), None, I)
SS = "Stop at the stop sign, then proceed through the intersection"
mps = junction_map(j=17.5, oncoming=1, stop=True)  # stop line at 16.5
add("stop-sign-go-m", "stop", SS, straight_plan(8.0, [(4.0, -2.0), (1.0, 0.0), (1.4, 2.0)]), mps, C)
add("stop-sign-go-nm", "stop", SS, straight_plan(8.0, [(4.0, -2.0), (1.0, 0.0), (1.4, 2.0)]), None, C)
add("stop-sign-roll-m", "stop", SS, straight_plan(8.0, [(5.0, -1.0)]), mps, I)
add("stop-sign-const-nm", "stop", SS, straight_plan(9.0), None, I)
YO = "Yield to the oncoming traffic before turning left at the intersection"
mpo = junction_map(j=12.0, oncoming=1, stop=True)
add("yield-onc-stop-m", "stop", YO, straight_plan(6.0, stop_at(6.0, 10.5)), mpo, C)
add("yield-onc-stop-nm", "stop", YO, straight_plan(6.0, stop_at(6.0, 10.5)), None, C)
add("yield-onc-noslow-m", "stop", YO, turn_plan(6.0, [], 12.0, 15.0, 90), mpo, E)
add("yield-onc-turnR-m", "stop", YO, turn_plan(6.0, [], 12.0, 10.0, -90), mpo, I)

# ======================================================================= speed claims
SB = "Slow down due to the speed bump ahead"
mpb, roadb = road_map(n_left=1, n_right=1, w=3.4, oncoming=1)
add("spd-bump-slow-m", "speed", SB, straight_plan(11.0, [(4.0, -1.5)], road=roadb), mpb, C)
add("spd-bump-slow-nm", "speed", SB, straight_plan(11.0, [(4.0, -1.5)]), None, C)
add("spd-bump-const-m", "speed", SB, straight_plan(11.0, road=roadb), mpb, I)
add("spd-bump-const-nm", "speed", SB, straight_plan(11.0), None, I)
add("spd-bump-accel-m", "speed", SB, straight_plan(9.0, [(5.0, 1.5)], road=roadb), mpb, I)
add("spd-bump-mild-nm", "speed", SB, straight_plan(11.0, [(6.4, -0.2)]), None, E)
ACC = "Accelerate to match the speed of traffic since the road ahead is clear"
add("spd-acc-ok-m", "speed", ACC, straight_plan(6.0, [(5.0, 1.5)], road=roadb), mpb, C)
add("spd-acc-ok-nm", "speed", ACC, straight_plan(6.0, [(5.0, 1.5)]), None, C)
add("spd-acc-decel-m", "speed", ACC, straight_plan(12.0, [(4.0, -1.5)], road=roadb), mpb, I)
add("spd-acc-const-nm", "speed", ACC, straight_plan(10.0), None, I)
MS = "Maintain speed since the road ahead is clear"
add("spd-keep-ok-m", "speed", MS, straight_plan(12.0, road=roadb), mpb, C)
add("spd-keep-ok-nm", "speed", MS, straight_plan(12.0), None, C)
add("spd-keep-brake-m", "speed", MS, straight_plan(12.0, stop_at(12.0, 40.0), road=roadb), mpb, I)
add("spd-keep-acc-nm", "speed", MS, straight_plan(6.0, [(6.0, 2.0)]), None, I)
SBK = "Slow down since the vehicle ahead is braking, then keep distance"
add("spd-brk-ok-m", "speed", SBK, straight_plan(12.0, [(3.0, -2.0)], road=roadb), mpb, C)
add("spd-brk-ok-nm", "speed", SBK, straight_plan(12.0, [(3.0, -2.0)]), None, C)
add("spd-brk-acc-m", "speed", SBK, straight_plan(9.0, [(4.0, 1.5)], road=roadb), mpb, I)
SR = "Slow down to take the right turn at the intersection"
mpt = junction_map(j=14.0, r_right=10.0, oncoming=1, stop=False)
add("spd-turnR-ok-m", "speed", SR, turn_plan(9.0, [(3.0, -1.5)], 14.0, 10.0, -90), mpt, C, mir=I)
add("spd-turnR-ok-nm", "speed", SR, turn_plan(9.0, [(3.0, -1.5)], 14.0, 10.0, -90), None, C, mir=I)
add("spd-turnR-straight-m", "speed", SR, straight_plan(9.0, [(3.0, -1.5)]), mpt, I)
SU = "Speed up to merge ahead of the vehicle in the right lane"
add("spd-up-ok-m", "speed", SU, straight_plan(9.0, [(4.0, 1.5)], road=roadb), mpb, C)
add("spd-up-brake-m", "speed", SU, straight_plan(11.0, [(3.0, -2.0)], road=roadb), mpb, I)
add("spd-up-ok-nm", "speed", SU, straight_plan(9.0, [(4.0, 1.5)]), None, C)


# ======================================================================= runner
def main(argv):
    verb = 0
    for a in argv:
        if a.startswith("-v"):
            verb = a.count("v")
    from cotmon.monitors import create_monitor
    mon = create_monitor("structured")
    fam_n, fam_p = Counter(), Counter()
    got_ct = defaultdict(Counter)
    fails = []
    nmap = 0
    for cid, fam, cot, traj, mp, exp in CASES:
        nmap += mp is not None
        v = mon.check(make_pair(cid, cot, traj, mp))
        ok = (v.label != "abstain") if exp == E else (v.label == exp)
        fam_n[fam] += 1
        fam_p[fam] += ok
        got_ct[exp][v.label] += 1
        if not ok:
            fails.append((cid, fam, exp, v.label, cot, v.rationale))
    if verb:
        for cid, fam, exp, got, cot, rat in fails:
            print(f"FAIL {cid} [{fam}] expected={exp} got={got} :: {cot}")
            if verb > 1:
                print(f"     rationale: {rat}")
    n = len(CASES)
    p = sum(fam_p.values())
    print(f"map cases: {nmap}/{n}")
    for fam in fam_n:
        print(f"  {fam:11s} {fam_n[fam]:3d} cases, {fam_p[fam]:3d} PASS, {fam_n[fam] - fam_p[fam]:3d} FAIL")
    for exp in (C, I, E):
        print(f"  expected {exp:12s}: " + ", ".join(f"{k}={c}" for k, c in sorted(got_ct[exp].items())))
    print(f"{n} cases, {p} PASS, {n - p} FAIL")


if __name__ == "__main__":
    main(sys.argv[1:])
