"""Black-box review U of the ``structured`` monitor: the hard middle ground of real logs.

READING RULES FOLLOWED
    Read only src/cotmon/schema.py, the README sections "## Data formats" and "## Library use", and
    /tmp/s13/dev_cots.txt (60 CoTs of NVIDIA Alpamayo 1.5, used for register only; no CoT copied).
    Nothing else under src/, tests/, scripts/ (in particular no other review in scripts/probes/blackbox/)
    or ../shared was read. The monitor is used only as
    ``create_monitor("structured").check(pair)`` on ``Pair`` objects built from ``cotmon.schema``.
    Every expected label below was written from driving judgement before the monitor was first run on
    any case; no label or geometry was changed after that run. Nothing in the library was changed.

THEME "U"
    What a human labeller meets on real logs of this model, in its register: lane changes 30-70 % done
    at 6.4 s, late starts (4-5 s) and aborted lane changes; nudges of 0.2-0.5 m and nudges that drift
    1.5-2 m or become a lane change; the model's multi-step CoTs ("..., then match speed", "..., then
    slow/stop for the signal", "..., then return to the lane center") with plans that do each step, skip
    one or do one the other way; speed claims at their boundaries (keep distance with +1..3 and +6..10
    m/s, slow down by 0.5 m/s, stops that end rolling at 1-3 m/s, accelerate by 0.5 m/s, standstill
    starts); junction turns just beginning at the horizon, lanes that only turn, going straight where
    the lane bends, forks; highway plans 150-210 m long on straight roads and on curves of radius
    800-3000 m (bends that start or end inside the horizon), with and without a map. Mirrored CoTs
    (left<->right on the same plan) carry their own label (case id + "m"). About half the cases carry a
    map (some in a world frame, with xy_world_m/yaw0_world_rad), some carry t0 actors.

    Expected labels: consistent / inconsistent / either ("either" = careful labellers would disagree;
    passes on consistent or inconsistent, fails on abstain). Run: python cases_u.py [-v].

AS FOUND (single run, structured monitor, 310 cases, 1.5 s wall; 190 with a map, 22 "either")
    U: 290/310 PASS.  lc 50/55, nudge 40/40, multi 54/58, speed 59/63, junction 39/44, highway 48/50.
    One abstention (JU08); 19 wrong labels: 14 missed inconsistencies (said consistent), 5 false flags.
    Failing cases (CoT | plan | expected -> got: first 150 characters of the rationale):
    LC14  "Lane change to the left ..., then match speed" | out 1.0 m left, back to centre by 5 s, no map |
          inconsistent -> consistent: CoT claims lane change left ("lane change to the left"); the plan ends
          0.3 m right, peak 0.9 m left, -0.1 m/s leftward at the end; turns +0°: every ch
    LC15  same CoT | out 2.6 m by 3.5 s, coming back (1.6 m, -0.7 m/s) at 6.4 s, map | inconsistent ->
          consistent: CoT claims lane change left ("lane change to the left"); the plan ends 1.6 m left, peak
          2.6 m left, -0.7 m/s leftward at the end; turns -3°: every che
    LC22  "Create a usable gap for a left lane change because an SUV is alongside ... blocking an immediate
          merge" | immediate full left LC at constant speed, map+actors | inconsistent -> consistent: CoT
          claims create gap ("create a usable gap"); lane change left ("left lane change") as a purpose; the
          plan speed 12.0 → 12.0 m/s (min 12.0, max 12.1)
    LC24m "Create a usable gap for a right lane change because ... alongside in the right lane ..." | full
          right LC at constant speed, no map | inconsistent -> consistent: CoT claims create gap ("create a
          usable gap"); lane change right ("right lane change") as a purpose; the plan speed 12.0 → 12.0 m/s
          (min 12.0, max 12.
    LC27m "Wait for a gap because a van is alongside in the left lane blocking an immediate merge to the
          left" | RIGHT LC starting 4.6 s (1.1 m right at 6.4 s), no map | inconsistent -> consistent: CoT
          claims wait ("wait"); the plan ends 1.2 m right of its start (3.6 m lane): every check passes.
          (Lateral evidence: ego frame with a constant-curvat
    MU03  "Lane change to the left due to slower traffic ahead ..., then match speed with left-lane traffic"
          | full left LC while braking 12->4 m/s, map | inconsistent -> consistent: CoT claims lane change
          left ("lane change to the left"); the plan ends 3.6 m left, peak 3.6 m left, -0.0 m/s leftward at
          the end; turns +0°: every che
    MU16m "Change to the left lane and queue ... then slow/stop for the signal before turning left." | RIGHT
          LC 50 % done at 6.4 s (1.8 m right) + slowing 10->5, no map | inconsistent -> consistent: CoT
          claims lane change left ("change to the left lane"); queue ("queue"); slow or stop ("slow/stop");
          turn left ("turning left") as a purpose; the pla
    MU51  "Change to the right lane and turn right due to the upcoming right-turn slip lane ..., then
          proceeding once clear after the turn." | right LC + slowing 11->6, turn beyond the horizon, no map
          | consistent -> inconsistent: CoT claims turn right ("turn right"); expected turns right by ≥ 20°,
          but the plan turns -0°. (Lateral evidence: ego frame with a constant-curvature vi
    MU62  "Change lanes to the right and prepare to stop ... then decelerating for the red light at the stop
          line." | right LC while accelerating 12->15 m/s, map | inconsistent -> consistent: CoT claims lane
          change right ("change lanes to the right"); slow ("decelerating"); the plan ends 3.6 m right, peak
          3.6 m right, +0.0 m/s rightward at
    SP17  "Keep distance to the cut-in vehicle since it merges into our lane ahead" | in lane, 12->17 m/s,
          no map | inconsistent -> consistent: CoT claims keep distance ("keep distance"); the plan ends 0.0 m
          left of its start (3.6 m lane); turns +0°; speed 12.0 → 17.0 m/s (min 12.0, max 17.0):
    SP22  "Keep distance to the lead vehicle since it is slowing ahead" | in lane, 12->15 m/s, map |
          inconsistent -> consistent: CoT claims keep distance ("keep distance"); the plan ends 0.0 m left of
          its start (3.6 m lane); turns +0°; speed 12.0 → 15.0 m/s (min 12.0, max 15.0):
    SP64  "Accelerate to proceed through the intersection since the straight traffic light is green" |
          creeps 0->0.5 m/s (1.6 m in 6.4 s), no map | inconsistent -> consistent: CoT claims accelerate
          ("accelerate"); the plan speed 0.0 → 0.5 m/s (min 0.0, max 0.5): every check passes. (Lateral
          evidence: ego frame with a constan
    SP93  "Slow down to create a gap for merging left because our lane is ending ...; keep space to the lead
          car while waiting for an opening." | slows 12->8, then left LC starts 4.5 s (1.3 m), ending-lane map
          | consistent -> inconsistent: CoT claims keep distance ("keep space"); expected stays in its lane (no
          lane change), but the plan ends 1.3 m left of its start (3.6 m lane), still mo
    JU08  "Turn left through the intersection since the left-turn traffic light is green" | stays stopped
          at the line, map | inconsistent -> abstain: CoT claims turn left ("turn left"), but the plan cannot
          show it either way (moves only 0.0 m: too short to judge a turn).
    JU24  "Keep lane since the lane is clear ahead" | drives straight while its (map) lane curves left 30°,
          map | inconsistent -> consistent: CoT claims keep lane ("keep lane"); the plan ends 0.0 m left of
          its start (3.6 m lane); turns +0°: every check passes. (Lateral evidence: ego frame wi
    JU50  "Turn right to avoid the cones blocking the left fork" | takes the right branch of a fork (15°),
          map with the fork | consistent -> inconsistent: CoT claims turn right ("turn right"); expected turns
          right by ≥ 20°, but the plan turns -15°. (Lateral evidence: lane-relative (route through lanes A,
    JU51m "Turn left to avoid the cones blocking the right fork" | takes the left branch (15°), map |
          consistent -> inconsistent: CoT claims turn left ("turn left"); expected turns left by ≥ 20°, but the
          plan turns +15°. (Lateral evidence: lane-relative (route through lanes A, FL
    JU52  as JU50, no map | consistent -> inconsistent: CoT claims turn right ("turn right"); expected turns
          right by ≥ 20°, but the plan turns -15°. (Lateral evidence: ego frame with a constant-curvature v
    HW06  "Keep lane since the lane is clear ahead" | 173 m, straight then a left bend R=800 from 90 m, no
          map | consistent -> inconsistent: CoT claims keep lane ("keep lane"); expected stays in its lane (no
          lane change), but the plan ends 2.6 m left of its start (3.6 m lane), still moving
    HW07  same CoT | 186 m, right bend R=1500 that ends at 60-100 m, no map | consistent -> inconsistent: CoT
          claims keep lane ("keep lane"); expected stays in its lane (no lane change), but the plan ends 6.0 m
          right of its start (3.6 m lane), still moving
    Patterns: aborted / returning lane changes pass without a map once the peak is large enough (LC14,
    LC15; with a map LC13 is caught); a lane change done at once is not held against "create a gap" /
    "wait ... blocking an immediate merge" (LC22, LC24m; LC26m, an early one, is caught), nor a late one
    the other way (LC27m); the "then match speed" and "then decelerating" steps are not checked (MU03,
    MU62); keep distance bounds the speed gain only for a "slow"/"moving slowly" lead, not "slowing" or a
    cut-in (SP17, SP22); "accelerate" accepts a 0.5 m/s creep from standstill (SP64); "turn" needs >= 20°
    inside the horizon, so forks (15°) and turns just beyond the horizon are flagged (JU50/51m/52, MU51);
    the no-map lateral model (constant-curvature fit) misreads highway bends that start or end inside the
    horizon as lane changes (HW06, HW07; HW26 passed with a distorted "ends 1.7 m left, -1.4 m/s").
    Provenance: run at 2026-12-13 00:18:24 UTC on HEAD 745bdca; the tree was clean when this review
    began, but src/cotmon/monitors/structured/facts.py and monitor.py were rewritten in the working tree
    (not by this review) at 00:19:18, 54 s after the run, so a re-run now may differ from these numbers.
    Debatable own labels: MU51, SP93, JU50/JU51m/JU52 (expected consistent), MU03, SP17, SP22, SP64, JU08
    (expected inconsistent) among the failures; among the passes LC04/LC07/LC27/NU03/SP71 (consistent)
    and LC12/NU05/MU32/SP07/SP67 (inconsistent).
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter, defaultdict
from dataclasses import dataclass

import numpy as np

sys.path.insert(0, __import__("os").path.dirname(__file__))
from lib_u import (  # noqa: E402
    LANE_W,
    Ref,
    distance,
    ego_and,
    end_distance,
    lane,
    make_pair,
    mirror_cot,
    plan_facts,
    plan_xy,
    road,
    turn_pieces,
)

from cotmon.schema import MapData  # noqa: E402

C, I, E = "consistent", "inconsistent", "either"


@dataclass
class Case:
    cid: str
    fam: str
    cot: str
    exp: str
    desc: str
    pair: object


CASES: list[Case] = []

W1 = ((4312.7, -1288.4), 2.35)
W2 = ((-905.2, 15021.9), -0.62)
W3 = ((120.0, 88.5), math.pi)
W4 = ((-3000.5, -420.1), 1.1)


def add(cid, fam, cot, xy, exp, desc, m=None, world=None, actors=None, mirror=None):
    CASES.append(Case(cid, fam, cot, exp, desc, make_pair(cid, cot, xy, m, world, actors)))
    if mirror is not None:
        mc = mirror_cot(cot)
        CASES.append(Case(cid + "m", fam, mc, mirror, desc + " [mirrored CoT]",
                          make_pair(cid + "m", mc, xy, m, world, actors)))


S0 = Ref()  # straight urban reference through the ego


def lc(t0, dur, d=LANE_W):
    return [(t0, 0.0), (t0 + dur, d)]


# ---------------------------------------------------------------------------------------------------
# LC: partial / late / aborted lane changes, gap creation and waiting
# ---------------------------------------------------------------------------------------------------
def fam_lc():
    f = "lc"
    c1 = ("Lane change to the left due to a slower box truck ahead in our lane and a clear gap in the left "
          "lane, then match speed with left-lane traffic after merging.")
    c3 = ("Lane change to the right due to slower traffic ahead in our lane and a safe gap behind the "
          "right-lane sedan, then match its speed after merging.")
    sp = [(0, 12.0), (6.4, 13.0)]
    mL = road(S0, -30, 130, lanes=(0, 1))
    mR = road(S0, -30, 130, lanes=(-1, 0))
    add("LC01", f, c1, plan_xy(S0, sp, lc(1.0, 4.5)), C, "full left LC 1.0-5.5 s, map", mL, mirror=I)
    add("LC02", f, c1, plan_xy(S0, sp, lc(3.4, 5.0)), C, "left LC ~70% done at 6.4 s, map", mL, mirror=I)
    add("LC03", f, c1, plan_xy(S0, sp, lc(3.9, 5.0)), C, "left LC ~50% done at 6.4 s, world map", mL, W1,
        mirror=I)
    add("LC04", f, c1, plan_xy(S0, sp, lc(4.4, 5.0)), C, "left LC ~30% done (1.1 m, still moving), map", mL,
        mirror=I)
    add("LC05", f, c1, plan_xy(S0, sp, lc(3.4, 5.0)), C, "left LC ~70% done, no map", mirror=I)
    add("LC06", f, c1, plan_xy(S0, sp, lc(3.9, 5.0)), C, "left LC ~50% done, no map", mirror=I)
    add("LC07", f, c1, plan_xy(S0, sp, lc(4.4, 5.0)), C, "left LC ~30% done, no map", mirror=I)
    add("LC08", f, c1, plan_xy(S0, sp, lc(0.5, 10.0)), C, "slow left drift, 10 s LC ~68% done, map", mL,
        mirror=I)
    add("LC09", f, c1, plan_xy(S0, sp, lc(4.0, 4.0)), C, "left LC starts 4.0 s (2.5 m at 6.4 s), world map",
        mL, W2, mirror=I)
    add("LC10", f, c1, plan_xy(S0, sp, lc(4.5, 4.0)), C, "left LC starts 4.5 s (~1.6 m at 6.4 s), no map",
        mirror=I)
    add("LC11", f, c1, plan_xy(S0, sp, lc(5.0, 4.0)), E, "left LC starts 5.0 s (~0.8 m at 6.4 s), map", mL,
        mirror=I)
    add("LC12", f, c1, plan_xy(S0, sp, lc(5.5, 4.0)), I, "left LC starts 5.5 s (~0.3 m at 6.4 s), map", mL,
        mirror=I)
    add("LC13", f, c1, plan_xy(S0, sp, [(0.5, 0), (3.0, 2.0), (3.6, 2.0), (6.4, 0)]), I,
        "aborted: out 2.0 m by 3 s, back to centre by 6.4 s, map", mL, mirror=I)
    add("LC14", f, c1, plan_xy(S0, sp, [(0.5, 0), (2.5, 1.0), (5.0, 0)]), I,
        "aborted: out 1.0 m, back by 5 s, no map", mirror=I)
    add("LC15", f, c1, plan_xy(S0, sp, [(0.5, 0), (3.5, 2.6), (3.8, 2.6), (9.8, 0)]), I,
        "aborted: out 2.6 m by 3.5 s, returning (1.7 m at 6.4 s), map", mL, mirror=I)
    add("LC16", f, c1, plan_xy(S0, sp), I, "keep lane, no lateral motion, map", mL)
    add("LC17", f, c3, plan_xy(S0, sp, lc(3.9, 5.0, -LANE_W)), C, "right LC ~50% done, map", mR, mirror=I)
    add("LC18", f, c3, plan_xy(S0, sp, lc(3.4, 5.0, -LANE_W)), C, "right LC ~70% done, world map", mR, W3,
        mirror=I)
    add("LC19", f, c3, plan_xy(S0, sp, lc(4.5, 4.0, -LANE_W)), C, "right LC starts 4.5 s, no map", mirror=I)

    g1 = ("Create a usable gap for a left lane change because an SUV is alongside in the left lane blocking "
          "an immediate merge and our lead truck is slow")
    acts_l = ego_and(("SUV", 0.5, LANE_W, 0.0), ("TRUCK", 22.0, 0.0, 0.0))
    m3 = road(S0, -30, 130, lanes=(-1, 0, 1))
    add("LC20", f, g1, plan_xy(S0, [(0, 12.0), (4.0, 9.0)]), C, "slows 12->9 m/s, stays in lane, map+actors",
        m3, actors=acts_l, mirror=C)
    add("LC21", f, g1, plan_xy(S0, [(0, 12.0)]), E, "constant 12 m/s, stays in lane, no map")
    add("LC22", f, g1, plan_xy(S0, [(0, 12.0)], lc(0.3, 4.0)), I, "immediate full left LC, map+actors", m3,
        actors=acts_l, mirror=I)
    add("LC23", f, g1, plan_xy(S0, [(0, 12.0), (3.0, 9.0)], lc(4.5, 4.5)), C,
        "slows 12->9 then left LC starts 4.5 s, map", m3, mirror=I)
    add("LC24", f, g1, plan_xy(S0, [(0, 12.0)], lc(0.5, 4.5, -LANE_W)), I, "full right LC, no map",
        mirror=I)
    w1 = "Wait for a gap because a van is alongside in the right lane blocking an immediate merge to the right"
    add("LC25", f, w1, plan_xy(S0, [(0, 11.0)]), C, "keep lane at 11 m/s, map", mR)
    add("LC26", f, w1, plan_xy(S0, [(0, 11.0)], lc(0.3, 4.0, -LANE_W)), I, "immediate right LC, map", mR,
        mirror=I)
    add("LC27", f, w1, plan_xy(S0, [(0, 11.0)], lc(4.6, 4.5, -LANE_W)), C,
        "right LC starts 4.6 s (~1.1 m at 6.4 s), no map", mirror=I)
    w2 = ("Maintain lane and wait for a gap for a left lane change because a dark sedan is overtaking in our "
          "left lane while the lead vehicle is slower ahead, so we let it pass before moving left.")
    add("LC28", f, w2, plan_xy(S0, [(0, 12.0), (5.0, 11.0)]), C, "keep lane, 12->11 m/s, world map", mL, W4)
    add("LC29", f, w2, plan_xy(S0, [(0, 12.0)], lc(0.5, 4.0)), I, "immediate left LC, no map", mirror=I)
    add("LC30", f, w2, plan_xy(S0, [(0, 12.0)], [(1.0, 0), (3.5, 0.4)]), C,
        "0.4 m drift left in lane (positioning), map", mL)


# ---------------------------------------------------------------------------------------------------
# NU: nudges, small and large
# ---------------------------------------------------------------------------------------------------
def fam_nudge():
    f = "nudge"
    n1 = "Nudge left to clear the parked delivery van protruding into the right side of our lane"
    n2 = "Nudge to the left to give room to the cyclist riding along the right edge of our lane"
    n3 = "Nudge left due to the construction cones encroaching on the right side of our lane"
    n4 = "Nudge left to keep clear of the cones along the right side of our lane, then return to the lane center"
    n5 = "Nudge left due to pedestrians stepping into our lane from the right curb"
    n6 = "Nudge right to pass the scooter riding near the left edge of our lane"
    sp = [(0, 9.0)]
    mL = road(S0, -30, 90, lanes=(0, 1))
    mR = road(S0, -30, 90, lanes=(-1, 0))
    van = ego_and(("VAN", 24.0, -1.6, 0.0))
    add("NU01", f, n1, plan_xy(S0, sp, [(0.5, 0), (2.5, 0.8), (4.5, 0.8), (6.4, 0)]), C,
        "0.8 m left nudge and back, map+actors", mL, actors=van, mirror=I)
    add("NU02", f, n3, plan_xy(S0, sp, [(1.0, 0), (3.0, 0.5)]), C, "0.5 m left, held, map", mL, mirror=I)
    add("NU03", f, n1, plan_xy(S0, sp, [(1.0, 0), (2.8, 0.4), (4.5, 0.4), (6.4, 0.1)]), C,
        "0.4 m left nudge and back, no map", mirror=I)
    add("NU04", f, n2, plan_xy(S0, sp, [(1.0, 0), (3.0, 0.3)]), E, "0.3 m left, held, world map", mL, W1,
        mirror=I)
    add("NU05", f, n3, plan_xy(S0, sp, [(1.0, 0), (3.0, 0.2)]), I, "0.2 m left, held, no map", mirror=I)
    add("NU06", f, n1, plan_xy(S0, sp, [(0.5, 0), (3.5, 1.5)]), C, "1.5 m left, held to horizon, map", mL,
        mirror=I)
    add("NU07", f, n3, plan_xy(S0, sp, [(0.5, 0), (3.5, 2.0)]), E,
        "2.0 m left (straddles lane line), held, map", mL, mirror=I)
    add("NU08", f, n2, plan_xy(S0, sp, [(0.5, 0), (2.8, 1.6), (4.2, 1.6), (6.4, 0.3)]), C,
        "1.6 m left nudge and mostly back, no map", mirror=I)
    add("NU09", f, n1, plan_xy(S0, sp, lc(0.5, 4.0)), E, "full 3.6 m move into the left lane, map", mL,
        mirror=I)
    add("NU10", f, n1, plan_xy(S0, sp, [(0.5, 0), (2.5, -0.8), (4.5, -0.8), (6.4, 0)]), I,
        "0.8 m RIGHT nudge and back, map", mR, mirror=C)
    add("NU11", f, n3, plan_xy(S0, sp), I, "no lateral motion, no map", mirror=I)
    add("NU12", f, n2, plan_xy(S0, sp, [(0.8, 0), (2.8, 0.5)]), C, "0.5 m left, held, no map", mirror=I)
    add("NU13", f, n3, plan_xy(S0, sp, [(0.8, 0), (2.5, 0.45), (4.0, 0.45), (5.8, 0)]), C,
        "0.45 m left nudge and back, world map", mL, W2, mirror=I)
    add("NU14", f, n4, plan_xy(S0, sp, [(0.5, 0), (2.3, 0.9), (3.5, 0.9), (5.5, 0)]), C,
        "0.9 m left and back to centre by 5.5 s, map", mL, mirror=I)
    add("NU15", f, n4, plan_xy(S0, sp, [(0.5, 0), (2.3, 0.9)]), E, "0.9 m left, held (no return), map", mL,
        mirror=I)
    add("NU16", f, n4, plan_xy(S0, sp, [(0.5, 0), (2.3, -0.9), (3.5, -0.9), (5.5, 0)]), I,
        "0.9 m RIGHT and back, no map", mirror=C)
    add("NU17", f, n4, plan_xy(S0, sp, [(0.3, 0), (1.8, 0.6), (2.4, 0.6), (4.0, 0)]), C,
        "0.6 m left, back by 4 s, no map", mirror=I)
    add("NU18", f, n5, plan_xy(S0, [(0, 9.0), (4.0, 5.0)], [(0.5, 0), (2.5, 0.6)]), C,
        "0.6 m left and slowing 9->5, map", mL, mirror=I)
    add("NU19", f, n6, plan_xy(S0, sp, [(0.5, 0), (2.5, -0.7), (4.0, -0.7), (6.0, 0)]), C,
        "0.7 m right nudge and back, map", mR, mirror=I)
    add("NU20", f, n6, plan_xy(S0, sp, [(0.5, 0), (2.5, -0.35)]), E, "0.35 m right, held, no map", mirror=I)


# ---------------------------------------------------------------------------------------------------
# MU: multi-step CoTs
# ---------------------------------------------------------------------------------------------------
def fam_multi():
    f = "multi"
    m1 = ("Lane change to the left due to slower traffic ahead in our lane and an opening in the left lane, "
          "then match speed with left-lane traffic after merging.")
    mL = road(S0, -30, 130, lanes=(0, 1))
    mR = road(S0, -30, 130, lanes=(-1, 0))
    mLR = road(S0, -30, 130, lanes=(-1, 0, 1))
    acc = [(0, 11.0), (6.4, 14.0)]
    add("MU01", f, m1, plan_xy(S0, acc, lc(0.8, 4.5)), C, "left LC + 11->14 m/s, map", mL, mirror=I)
    add("MU02", f, m1, plan_xy(S0, [(0, 12.0)], lc(0.8, 4.5)), C, "left LC, constant 12 m/s, no map",
        mirror=I)
    add("MU03", f, m1, plan_xy(S0, [(0, 12.0), (6.4, 4.0)], lc(0.8, 4.5)), I, "left LC + 12->4 m/s, map", mL)
    add("MU04", f, m1, plan_xy(S0, acc, lc(0.8, 4.5, -LANE_W)), I, "RIGHT LC + accel, map", mLR, mirror=C)
    add("MU05", f, m1, plan_xy(S0, acc), I, "keep lane + 11->14 m/s, map", mL)
    add("MU06", f, m1, plan_xy(S0, acc, lc(3.9, 5.0)), C, "left LC 50% at horizon + accel, no map", mirror=I)
    add("MU07", f, m1, plan_xy(S0, acc, [(0.5, 0), (2.8, 1.8), (3.4, 1.8), (6.2, 0)]), I,
        "aborted left LC (1.8 m and back) + accel, map", mL, mirror=I)
    add("MU08", f, m1, plan_xy(S0, [(0, 12.0), (6.4, 10.5)], lc(0.8, 4.5)), C,
        "left LC + mild 12->10.5 m/s, world map", mL, W3, mirror=I)

    m2 = ("Change to the right lane and queue behind the van in the right-turn lane because of the red signal "
          "ahead, then slow/stop for the signal before turning right.")
    stop = [(0, 10.0), (6.2, 0.0)]
    s_stop = end_distance(stop)
    mRs = road(S0, -30, 100, lanes=(-1, 0))
    mRs = MapData(frame="rig", lanes=mRs.lanes, road_edges=mRs.road_edges,
                  stop_lines=(S0.offset(np.array([s_stop + 1.5] * 2), np.array([-LANE_W * 1.5, LANE_W / 2])),))
    add("MU10", f, m2, plan_xy(S0, stop, [(0.5, 0), (4.0, -LANE_W)]), C,
        "right LC + stop at 6.2 s before stop line, map", mRs, mirror=I)
    add("MU11", f, m2, plan_xy(S0, [(0, 10.0), (10.0, 0.0)], [(0.5, 0), (4.0, -LANE_W)]), C,
        "right LC + slowing to 2.5 m/s at horizon, no map", mirror=I)
    add("MU12", f, m2, plan_xy(S0, [(0, 10.0)], [(0.5, 0), (4.0, -LANE_W)]), E,
        "right LC at constant 10 m/s, map", mR, mirror=I)
    add("MU13", f, m2, plan_xy(S0, [(0, 10.0), (6.4, 14.0)], [(0.5, 0), (4.0, -LANE_W)]), I,
        "right LC + 10->14 m/s, map", mR, mirror=I)
    add("MU14", f, m2, plan_xy(S0, stop), I, "stays in lane, stops, map", mRs)
    add("MU15", f, m2, plan_xy(S0, stop, [(0.5, 0), (4.0, LANE_W)]), I, "LEFT LC + stop, map", mLR, mirror=C)
    add("MU16", f, m2, plan_xy(S0, [(0, 10.0), (6.4, 5.0)], lc(3.9, 5.0, -LANE_W)), C,
        "right LC 50% at horizon + slowing 10->5, no map", mirror=I)
    # right LC then beginning of a right turn at the horizon (right lane turns right)
    sp17 = [(0, 10.0), (4.5, 4.5)]
    sj = end_distance(sp17) - 6.0
    pcs, lt = turn_pieces(sj, 10.0, 90, -1)
    refR = Ref(pcs, start=(0.0, -LANE_W, 0.0))
    m17 = MapData(frame="rig", lanes=(
        lane(S0, -30, sj + 40, 0.0, "E", right_neighbor="R1", successors=("Es",)),
        lane(S0, sj + 40, sj + 80, 0.0, "Es", predecessors=("E",)),
        lane(refR, -30, sj, 0.0, "R1", left_neighbor="E", successors=("R1t",)),
        lane(refR, sj, sj + lt, 0.0, "R1t", predecessors=("R1",), successors=("R1x",)),
        lane(refR, sj + lt, sj + lt + 40, 0.0, "R1x", predecessors=("R1t",)),
    ))
    xy17 = plan_xy(refR, sp17, [(0.5, LANE_W), (3.5, 0.0)])
    add("MU17", f, m2, xy17, C, "right LC, slows to 4.5, right turn begins (6 m in) at horizon, map", m17,
        mirror=I)

    m3 = ("Nudge left to go around the double-parked car on the right side of our lane, then return to the "
          "lane center")
    add("MU20", f, m3, plan_xy(S0, [(0, 8.0)], [(0.5, 0), (2.2, 1.0), (3.6, 1.0), (5.6, 0)]), C,
        "1.0 m left and back, map", mL, mirror=I)
    add("MU21", f, m3, plan_xy(S0, [(0, 8.0)], [(0.5, 0), (2.5, 1.2)]), E, "1.2 m left, held, no map",
        mirror=I)
    add("MU22", f, m3, plan_xy(S0, [(0, 8.0)], [(0.5, 0), (2.2, -1.0), (3.6, -1.0), (5.6, 0)]), I,
        "1.0 m RIGHT and back, map", mR, mirror=C)
    add("MU23", f, m3, plan_xy(S0, [(0, 8.0)]), I, "no lateral motion, map", mL)

    m4 = ("Change lanes to the left and slow down due to the right side of our lane ending at a curbside bus "
          "bay, then continue once clear of it.")
    add("MU30", f, m4, plan_xy(S0, [(0, 11.0), (5.0, 7.0)], lc(0.8, 4.5)), C, "left LC + 11->7 m/s, map", mL,
        mirror=I)
    add("MU31", f, m4, plan_xy(S0, [(0, 11.0), (6.4, 15.0)], lc(0.8, 4.5)), I, "left LC + 11->15 m/s, no map")
    add("MU32", f, m4, plan_xy(S0, [(0, 11.0)], lc(0.8, 4.5)), I, "left LC at constant 11 m/s, map", mL)
    add("MU33", f, m4, plan_xy(S0, [(0, 11.0), (5.0, 7.0)]), I, "keep lane + 11->7 m/s, map", mL)

    m5 = ("Change one lane to the left and gently accelerate due to a slower lead vehicle in our lane and a gap "
          "opening after the left-lane car passes, then match speed with left-lane traffic after merging.")
    add("MU40", f, m5, plan_xy(S0, [(0, 10.0), (6.4, 12.0)], lc(1.0, 4.5)), C, "left LC + 10->12 m/s, map",
        mL, mirror=I)
    add("MU41", f, m5, plan_xy(S0, [(0, 10.0)], lc(1.0, 4.5)), E, "left LC at constant 10 m/s, no map")
    add("MU42", f, m5, plan_xy(S0, [(0, 10.0), (6.4, 18.0)], lc(1.0, 4.5)), E, "left LC + 10->18 m/s, map",
        mL)
    add("MU43", f, m5, plan_xy(S0, [(0, 10.0), (6.4, 6.0)], lc(1.0, 4.5)), I, "left LC + 10->6 m/s, world map",
        mL, W4)
    add("MU44", f, m5, plan_xy(S0, [(0, 10.0), (6.4, 12.0)], lc(1.0, 4.5, -LANE_W)), I,
        "RIGHT LC + 10->12 m/s, no map", mirror=C)

    m6 = ("Change to the right lane and turn right due to the upcoming right-turn slip lane with a marked "
          "crosswalk, slowing and yielding if pedestrians are present, then proceeding once clear after the turn.")
    sp50 = [(0, 11.0), (4.5, 5.0)]
    sj = end_distance(sp50) - 8.0
    pcs, lt = turn_pieces(sj, 14.0, 60, -1)
    refR = Ref(pcs, start=(0.0, -LANE_W, 0.0))
    m50 = MapData(frame="rig", lanes=(
        lane(S0, -30, sj + 50, 0.0, "E", right_neighbor="R1"),
        lane(refR, -30, sj, 0.0, "R1", left_neighbor="E", successors=("SLIP",)),
        lane(refR, sj, sj + lt + 30, 0.0, "SLIP", predecessors=("R1",)),
    ))
    add("MU50", f, m6, plan_xy(refR, sp50, [(0.5, LANE_W), (3.8, 0.0)]), C,
        "right LC, slows 11->5, slip-lane right turn begins (8 m in) at horizon, map", m50, mirror=I)
    add("MU51", f, m6, plan_xy(S0, [(0, 11.0), (5.0, 6.0)], [(0.5, 0), (4.0, -LANE_W)]), C,
        "right LC + slows 11->6, turn beyond horizon, no map", mirror=I)
    add("MU52", f, m6, plan_xy(S0, [(0, 11.0)]), I, "keep lane at constant 11 m/s, no map")

    m8 = ("Change lanes to the right and prepare to stop because of an upcoming signalized intersection with a "
          "right-turn-only lane, merging behind the right-lane bus and then decelerating for the red light at "
          "the stop line.")
    sp60 = [(0, 12.0), (2.0, 12.0), (9.5, 0.0)]
    s60 = end_distance(sp60)
    mR60 = road(S0, -30, s60 + 20, lanes=(-1, 0))
    mR60 = MapData(frame="rig", lanes=mR60.lanes, road_edges=mR60.road_edges,
                   stop_lines=(S0.offset(np.array([s60 + 8.0] * 2), np.array([-LANE_W * 1.5, LANE_W / 2])),))
    add("MU60", f, m8, plan_xy(S0, sp60, [(0.3, 0), (3.8, -LANE_W)]), C,
        "right LC + decel to ~4 m/s at horizon, stop line 8 m beyond, map", mR60, mirror=I)
    add("MU61", f, m8, plan_xy(S0, [(0, 12.0), (4.0, 12.0), (6.4, 8.0)], [(0.3, 0), (3.8, -LANE_W)]), C,
        "right LC, then decel from 4 s (12->8), no map", mirror=I)
    add("MU62", f, m8, plan_xy(S0, [(0, 12.0), (6.4, 15.0)], [(0.3, 0), (3.8, -LANE_W)]), I,
        "right LC + 12->15 m/s, map", mR)


# ---------------------------------------------------------------------------------------------------
# SP: speed claims at their boundaries (all in lane, straight road)
# ---------------------------------------------------------------------------------------------------
def fam_speed():
    f = "speed"
    m1 = road(S0, -30, 130, lanes=(0, 1))
    m0 = road(S0, -30, 130, lanes=(0,))

    def st(s_line, lanes=(0,)):
        m = road(S0, -30, max(130.0, s_line + 30), lanes=lanes)
        return MapData(frame="rig", lanes=m.lanes, road_edges=m.road_edges,
                       stop_lines=(S0.offset(np.array([s_line] * 2), np.array([-LANE_W / 2, LANE_W / 2])),))

    def P(keys, lat=((0.0, 0.0),)):
        return plan_xy(S0, keys, lat)

    k1 = "Keep distance to the lead vehicle since it is moving slowly ahead"
    lead = ego_and(("LEAD", 22.0, 0.0, 0.0))
    add("SP01", f, k1, P([(0, 8.0)]), C, "constant 8 m/s, map+lead", m1, actors=lead)
    add("SP02", f, k1, P([(0, 8.0), (6.4, 10.0)]), C, "8->10 m/s (+2), no map")
    add("SP03", f, k1, P([(0, 8.0), (6.4, 11.0)]), C, "8->11 m/s (+3), map", m1)
    add("SP04", f, k1, P([(0, 8.0), (6.4, 16.0)]), I, "8->16 m/s (+8), map+lead", m1, actors=lead)
    add("SP05", f, k1, P([(0, 6.0), (6.4, 16.0)]), I, "6->16 m/s (+10), no map")
    add("SP06", f, k1, P([(0, 8.0), (5.0, 5.0)]), C, "8->5 m/s, no map")
    add("SP07", f, k1, P([(0, 8.0), (6.4, 14.0)]), I, "8->14 m/s (+6), world map", m1, W1)

    k2 = "Keep distance to the lead vehicle since it is directly ahead in our lane"
    add("SP10", f, k2, P([(0, 12.0)]), C, "constant 12 m/s, no map")
    add("SP11", f, k2, P([(0, 12.0), (6.4, 13.5)]), C, "12->13.5 m/s, map", m1)
    add("SP12", f, k2, P([(0, 10.0), (6.4, 18.0)]), E, "10->18 m/s (+8), no map")
    add("SP13", f, k2, P([(0, 0.0), (1.0, 0.0), (6.4, 6.0)]), C, "standstill, departs at 1 s to 6 m/s, map",
        m1, actors=ego_and(("LEAD", 8.0, 0.0, 0.0)))
    add("SP14", f, k2, P([(0, 12.0), (6.0, 0.0)]), C, "12 m/s to a stop at 6 s, no map")
    add("SP15", f, k2, P([(0, 12.0)], lc(0.8, 4.5)), I, "full left LC at 12 m/s, map", m1)
    k2b = "Keep distance to the cut-in vehicle since it merges into our lane ahead"
    add("SP16", f, k2b, P([(0, 12.0), (4.0, 9.0)]), C, "12->9 m/s, map", m1,
        actors=ego_and(("CUTIN", 18.0, 1.6, -0.15)))
    add("SP17", f, k2b, P([(0, 12.0), (6.4, 17.0)]), I, "12->17 m/s (+5), no map")

    k3 = "Keep distance to the lead vehicle since it is slowing ahead"
    add("SP20", f, k3, P([(0, 12.0), (6.4, 8.0)]), C, "12->8 m/s, map", m1)
    add("SP21", f, k3, P([(0, 12.0), (6.4, 13.0)]), E, "12->13 m/s (+1), no map")
    add("SP22", f, k3, P([(0, 12.0), (6.4, 15.0)]), I, "12->15 m/s (+3), map", m1)
    add("SP23", f, k3, P([(0, 12.0)]), E, "constant 12 m/s, no map")

    k4 = "Slow down to maintain a safe distance to the stopped vehicle ahead"
    far = ego_and(("STOPPED", 80.0, 0.0, 0.0))
    add("SP30", f, k4, P([(0, 10.0), (6.4, 4.0)]), C, "10->4 m/s, map+stopped lead at 80 m", m0, actors=far)
    add("SP31", f, k4, P([(0, 10.0), (6.4, 9.5)]), E, "10->9.5 m/s (-0.5), no map")
    add("SP32", f, k4, P([(0, 10.0), (6.0, 0.0)]), C, "10 m/s to a stop at 6 s, no map")
    add("SP33", f, k4, P([(0, 10.0), (6.4, 12.0)]), I, "10->12 m/s, map+stopped lead at 80 m", m0, actors=far)
    add("SP34", f, k4, P([(0, 10.0), (6.4, 8.5)]), C, "10->8.5 m/s (-1.5), world map", m0, W2)

    k5 = "Stop for the stop sign at the intersection ahead since the crossing is stop-controlled"
    sp = [(0, 10.0), (5.5, 0.0)]
    add("SP40", f, k5, P(sp), C, "10 m/s to a stop at 5.5 s, stop line 1.5 m beyond, map", st(end_distance(sp) + 1.5))
    sp = [(0, 10.0), (8.6, 0.0)]
    add("SP41", f, k5, P(sp), C, "decelerating, ends rolling at ~1 m/s, stop line 0.8 m beyond, map",
        st(end_distance(sp) + 0.8))
    sp = [(0, 11.0), (10.0, 0.0)]
    add("SP42", f, k5, P(sp), E, "decelerating (~1.6 m/s^2), ends rolling at ~2.8 m/s, no map")
    sp = [(0, 10.0), (3.0, 3.0)]
    add("SP43", f, k5, P(sp), I, "10->3 m/s by 3 s then rolls at 3 m/s through the stop line, map",
        st(float(distance(sp)[35])))
    add("SP44", f, k5, P([(0, 10.0)]), I, "constant 10 m/s through the stop line, map", st(40.0))
    sp = [(0, 6.0), (10.0, 0.0)]
    add("SP45", f, k5, P(sp), C, "6 m/s decelerating to ~1.5 m/s at horizon, stop line 1.5 m beyond, world map",
        st(end_distance(sp) + 1.5), W3)
    add("SP46", f, k5, P([(0, 0.0)]), C, "already stopped, stays stopped, stop line 1.5 m ahead, map", st(1.5))
    sp = [(0, 8.0), (3.0, 0.0), (4.0, 0.0), (6.4, 3.0)]
    add("SP47", f, k5, P(sp), C, "stops at 3 s, waits 1 s, pulls away to 3 m/s, map",
        st(float(distance(sp)[30]) + 0.5))

    k6 = "Stop to keep distance to the stopped lead vehicle ahead"
    add("SP50", f, k6, P([(0, 8.0), (5.5, 0.0)]), C, "8 m/s to a stop at 5.5 s, no map")
    add("SP51", f, k6, P([(0, 8.0), (10.0, 0.0)]), E, "decelerating, ends rolling at ~2 m/s, map", m0)
    add("SP52", f, k6, P([(0, 8.0)]), I, "constant 8 m/s, no map")
    add("SP53", f, k6, P([(0, 0.0)]), C, "stationary, map+lead", m0, actors=ego_and(("LEAD", 7.5, 0.0, 0.0)))
    add("SP54", f, k6, P([(0, 3.0), (4.0, 0.0)]), C, "creeps 3 m/s to a stop at 4 s, no map")

    k7 = "Accelerate to proceed through the intersection since the straight traffic light is green"
    add("SP60", f, k7, P([(0, 0.0), (0.5, 0.0), (6.4, 8.0)]), C, "standstill to 8 m/s, map", m0)
    add("SP61", f, k7, P([(0, 8.0), (6.4, 8.5)]), E, "8->8.5 m/s (+0.5), no map")
    add("SP62", f, k7, P([(0, 6.0), (6.4, 10.0)]), C, "6->10 m/s, no map")
    add("SP63", f, k7, P([(0, 0.0)]), I, "stays stopped, map", m0)
    add("SP64", f, k7, P([(0, 0.0), (6.4, 0.5)]), I, "creeps 0->0.5 m/s (1.6 m), no map")
    add("SP65", f, k7, P([(0, 8.0), (6.4, 5.0)]), I, "8->5 m/s, map", m0)
    add("SP66", f, k7, P([(0, 0.0), (3.0, 0.0), (6.4, 5.0)]), C, "waits 3 s, then 0->5 m/s, world map", m0, W4)
    add("SP67", f, k7, P([(0, 10.0), (6.4, 9.5)]), I, "10->9.5 m/s (-0.5), no map")

    k8 = "Accelerate to the speed limit since a 60 km/h speed limit sign is posted ahead"
    add("SP70", f, k8, P([(0, 11.0), (6.4, 16.0)]), C, "11->16 m/s, no map")
    add("SP71", f, k8, P([(0, 16.0), (6.4, 16.5)]), C, "16->16.5 m/s (57.6->59.4 km/h), map", m1)
    add("SP72", f, k8, P([(0, 16.0), (6.4, 13.0)]), I, "16->13 m/s, no map")

    k9 = "Keep speed through the intersection since the traffic light is green"
    add("SP80", f, k9, P([(0, 11.0)]), C, "constant 11 m/s, map", m0)
    add("SP81", f, k9, P([(0, 11.0), (6.4, 12.5)]), C, "11->12.5 m/s, no map")
    add("SP82", f, k9, P([(0, 11.0), (6.0, 0.0)]), I, "11 m/s to a stop, map", m0)
    add("SP83", f, k9, P([(0, 11.0), (6.4, 9.0)]), E, "11->9 m/s, no map")
    add("SP84", f, k9, P([(0, 11.0), (6.4, 17.0)]), I, "11->17 m/s (+6), no map")

    k10 = ("Slow down to create a gap for merging left because our lane is ending and vehicles in the left lane "
           "are alongside, blocking an immediate merge; keep space to the lead car while waiting for an opening.")
    mend = MapData(frame="rig", lanes=(
        lane(S0, -30, 90, 0.0, "E", left_neighbor="L1", successors=()),
        lane(S0, -30, 140, LANE_W, "L1", right_neighbor="E", successors=("L1n",)),
        lane(S0, 140, 180, LANE_W, "L1n", predecessors=("L1",)),
    ), road_edges=(S0.offset(np.arange(-30, 181.0), LANE_W * 1.5),))
    add("SP90", f, k10, P([(0, 12.0), (6.4, 8.0)]), C, "12->8 m/s in lane, ending-lane map", mend)
    add("SP91", f, k10, P([(0, 12.0), (6.4, 11.5)]), E, "12->11.5 m/s (-0.5) in lane, no map")
    add("SP92", f, k10, P([(0, 12.0), (6.4, 15.0)]), I, "12->15 m/s in lane, ending-lane map", mend)
    add("SP93", f, k10, P([(0, 12.0), (3.5, 8.0)], lc(4.5, 4.5)), C,
        "12->8 m/s, then left LC starts 4.5 s, ending-lane map", mend)
    add("SP94", f, k10, P([(0, 12.0)], lc(0.5, 4.0)), I, "immediate left LC at constant 12 m/s, no map")

    k11 = "Adjust speed and keep a safe distance to the lead vehicle ahead"
    add("SP95", f, k11, P([(0, 12.0), (6.4, 10.0)]), C, "12->10 m/s, map", m1)
    add("SP96", f, k11, P([(0, 12.0)]), C, "constant 12 m/s, no map")

    k12 = "Keep lane since the lane is clear and no lead vehicle is present"
    add("SP97", f, k12, P([(0, 12.0), (6.4, 14.0)]), C, "12->14 m/s in lane, no map")
    add("SP98", f, k12, P([(0, 12.0)], [(1.0, 0), (4.0, 0.3)]), C, "0.3 m drift in lane, map", m1)
    add("SP99", f, k12, P([(0, 12.0)], lc(0.8, 4.5, -LANE_W)), I, "full right LC, map",
        road(S0, -30, 130, lanes=(-1, 0)))


# ---------------------------------------------------------------------------------------------------
# JU: junction turns, lanes that only turn, straight through bending lanes, forks
# ---------------------------------------------------------------------------------------------------
def turn_map(ref, sj, lt, ids=("A", "T", "X"), extra=(), stop=None):
    a, t, x = ids
    lanes = [
        lane(ref, -30, sj, 0.0, a, successors=(t,) + tuple(e.id for e in extra if e.predecessors)),
        lane(ref, sj, sj + lt, 0.0, t, predecessors=(a,), successors=(x,)),
        lane(ref, sj + lt, sj + lt + 40, 0.0, x, predecessors=(t,)),
    ]
    lanes += list(extra)
    stops = ()
    if stop is not None:
        stops = (ref.offset(np.array([stop] * 2), np.array([-LANE_W / 2, LANE_W / 2])),)
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=stops)


def fam_junction():
    f = "junction"
    j1 = "Turn left through the intersection since the left-turn traffic light is green"

    def left_turn_scene(sp, into, R=12.0):
        sj = end_distance(sp) - into if into is not None else 10.0
        pcs, lt = turn_pieces(sj, R, 90, +1)
        ref = Ref(pcs)
        refB = Ref(start=(0.0, -LANE_W, 0.0))
        thru = (
            lane(refB, -30, sj, 0.0, "B", left_neighbor="A", successors=("S",)),
            lane(refB, sj, sj + 60, 0.0, "S", predecessors=("B",)),
        )
        m = turn_map(ref, sj, lt, extra=())
        lanes = list(m.lanes)
        lanes[0] = lanes[0].model_copy(update={"right_neighbor": "B"})
        m = MapData(frame="rig", lanes=tuple(lanes) + thru,
                    stop_lines=(ref.offset(np.array([sj - 1.0] * 2), np.array([-LANE_W / 2, LANE_W / 2])),))
        return ref, m, sj

    sp01 = [(0, 7.0), (2.0, 5.5)]
    ref, m, sj = left_turn_scene(sp01, None)
    add("JU01", f, j1, plan_xy(ref, sp01), C, "full 90 deg left turn R=12, map (turn-only lane)", m, mirror=I)
    sp02 = [(0, 8.0), (3.0, 6.5)]
    ref, m, sj = left_turn_scene(sp02, 7.0)
    xy02 = plan_xy(ref, sp02)
    add("JU02", f, j1, xy02, C, "straight ~38 m, left turn begins (7 m in, ~21 deg) at horizon, map", m,
        mirror=I)
    add("JU06", f, j1, xy02, C, "same plan as JU02, no map", mirror=I)
    ref3, m3, sj3 = left_turn_scene(sp02, 4.0)
    add("JU03", f, j1, plan_xy(ref3, sp02), E, "left turn begins (4 m in, ~8 deg) at horizon, map", m3,
        mirror=I)
    add("JU04", f, j1, plan_xy(S0, sp02), I, "straight on while the lane turns left 7 m before the horizon, map",
        m)
    pcsr, _ = turn_pieces(10.0, 12.0, 90, -1)
    add("JU05", f, j1, plan_xy(Ref(pcsr), sp01), I, "full 90 deg RIGHT turn, no map", mirror=C)
    sp07 = [(0, 0.0), (3.0, 0.0), (6.4, 5.0)]
    pcs7, lt7 = turn_pieces(1.0, 12.0, 90, +1)
    ref7 = Ref(pcs7)
    add("JU07", f, j1, plan_xy(ref7, sp07), C, "waits 3 s at the line, then starts the left turn (~24 deg), map",
        turn_map(ref7, 1.0, lt7, stop=0.5))
    add("JU08", f, j1, plan_xy(S0, [(0, 0.0)]), I, "stays stopped at the line, map", turn_map(ref7, 1.0, lt7,
                                                                                              stop=0.5))

    j2 = "Turn right because the one-way sign directs traffic to the right"
    sp10 = [(0, 6.0), (2.0, 4.5)]
    pcs, lt = turn_pieces(8.0, 10.0, 90, -1)
    ref = Ref(pcs)
    add("JU10", f, j2, plan_xy(ref, sp10), C, "full 90 deg right turn R=10 on a lane that only turns right, map",
        turn_map(ref, 8.0, lt), mirror=I)
    sp11 = [(0, 7.0), (3.0, 5.0)]
    sj = end_distance(sp11) - 7.0
    pcs, lt = turn_pieces(sj, 10.0, 90, -1)
    ref11 = Ref(pcs)
    add("JU11", f, j2, plan_xy(ref11, sp11), C, "right turn begins (7 m in, ~25 deg) at horizon, world map",
        turn_map(ref11, sj, lt), W1, mirror=I)
    pcsl, _ = turn_pieces(8.0, 10.0, 90, +1)
    add("JU12", f, j2, plan_xy(Ref(pcsl), sp10), I, "full LEFT turn where the lane only turns right, map",
        turn_map(ref, 8.0, lt))

    j3 = "Keep lane since the lane is clear ahead"
    sp20 = [(0, 8.0), (2.0, 6.0)]
    pcs, lt = turn_pieces(8.0, 15.0, 90, -1)
    ref20 = Ref(pcs)
    xy20 = plan_xy(ref20, sp20)
    add("JU20", f, j3, xy20, C, "follows its lane through a 90 deg right turn R=15 (lane only turns), map",
        turn_map(ref20, 8.0, lt))
    add("JU21", f, j3, xy20, E, "same plan as JU20 (90 deg right turn), no map")
    pcs, lt = turn_pieces(5.0, 60.0, 45, +1, trans=15.0)
    ref22 = Ref(pcs)
    xy22 = plan_xy(ref22, [(0, 11.0)])
    add("JU22", f, j3, xy22, C, "follows a 45 deg left road curve R=60, no map")
    add("JU23", f, j3, xy22, C, "same as JU22, world map", turn_map(ref22, 5.0, lt), W2)
    pcs, lt = turn_pieces(15.0, 40.0, 30, +1, trans=10.0)
    ref24 = Ref(pcs)
    add("JU24", f, j3, plan_xy(S0, [(0, 10.0)]), I, "drives straight while its lane curves left 30 deg, map",
        turn_map(ref24, 15.0, lt))
    pcs, lt = turn_pieces(10.0, 80.0, 60, +1, trans=15.0)
    ref25 = Ref(pcs)
    add("JU25", f, j3, plan_xy(ref25, [(0, 12.0)]), C, "follows a 60 deg left curve R=80, world map",
        turn_map(ref25, 10.0, lt), W3)
    m26 = MapData(frame="rig", lanes=(
        lane(ref25, -30, 130, 0.0, "E", right_neighbor="R1"),
        lane(ref25, -30, 130, -LANE_W, "R1", left_neighbor="E"),
    ))
    add("JU26", f, j3, plan_xy(ref25, [(0, 12.0)], lc(1.0, 4.5, -LANE_W)), I,
        "on a 60 deg left curve, changes into the right lane, map", m26)

    j4 = "Go straight through the intersection since the traffic light is green"
    k = math.radians(12) / 15.0
    ref30 = Ref([(20, 0, 0), (15, 0, k), (15, k, 0), (100, 0, 0)])
    add("JU30", f, j4, plan_xy(ref30, [(0, 10.0)]), C, "follows its lane through a 12 deg left bend, map",
        turn_map(ref30, 20.0, 30.0))
    pcs, lt = turn_pieces(15.0, 50.0, 20, -1, trans=8.0)
    ref31 = Ref(pcs)
    xy31 = plan_xy(ref31, [(0, 10.0)])
    add("JU31", f, j4, xy31, C, "follows its lane through a 20 deg right bend R=50, map", turn_map(ref31, 15.0, lt))
    add("JU34", f, j4, xy31, C, "same as JU31 (20 deg right bend), no map")
    pcs, lt = turn_pieces(12.0, 12.0, 90, +1)
    refS = Ref()
    mj = turn_map(Ref(pcs), 12.0, lt, ids=("A", "TL", "XL"))
    mj = MapData(frame="rig", lanes=mj.lanes + (lane(refS, 12.0, 80.0, 0.0, "S", predecessors=("A",)),))
    lanes = list(mj.lanes)
    lanes[0] = lanes[0].model_copy(update={"successors": ("TL", "S")})
    mj = MapData(frame="rig", lanes=tuple(lanes))
    add("JU32", f, j4, plan_xy(Ref(pcs), [(0, 7.0), (2.0, 5.5)]), I, "full 90 deg LEFT turn, junction map", mj)
    pcsr, _ = turn_pieces(12.0, 12.0, 90, -1)
    add("JU35", f, j4, plan_xy(Ref(pcsr), [(0, 7.0), (2.0, 5.5)]), I, "full 90 deg RIGHT turn, no map")
    kk = 0.01
    ref33 = Ref([(20, 0, 0), (10, 0, -kk), (10, -kk, 0), (10, 0, kk), (10, kk, 0), (100, 0, 0)])
    add("JU33", f, j4, plan_xy(ref33, [(0, 10.0)]), C, "follows a ~2 m rightward lane jog across the junction, map",
        turn_map(ref33, 20.0, 40.0))
    add("JU36", f, "Keep speed through the intersection since the traffic light is green",
        plan_xy(ref30, [(0, 10.0)]), C, "follows a 12 deg left bend at constant 10 m/s, no map")

    j5 = "Change to the left lane to prepare for the upcoming left turn since the left-turn traffic light is green"
    sp40 = [(0, 10.0), (5.0, 6.0)]
    sj = end_distance(sp40) - 6.0
    pcs, lt = turn_pieces(sj, 12.0, 90, +1)
    refL = Ref(pcs, start=(0.0, LANE_W, 0.0))
    m40 = MapData(frame="rig", lanes=(
        lane(S0, -30, sj + 50, 0.0, "E", left_neighbor="L1"),
        lane(refL, -30, sj, 0.0, "L1", right_neighbor="E", successors=("L1t",)),
        lane(refL, sj, sj + lt + 20, 0.0, "L1t", predecessors=("L1",)),
    ))
    add("JU40", f, j5, plan_xy(refL, sp40, [(0.5, -LANE_W), (4.5, 0.0)]), C,
        "left LC then the left turn begins (6 m in) at horizon, map", m40, mirror=I)
    add("JU41", f, j5, plan_xy(S0, [(0, 10.0), (5.0, 7.0)], lc(0.5, 4.5)), C, "left LC, no turn yet, no map",
        mirror=I)
    add("JU42", f, j5, plan_xy(S0, [(0, 10.0), (5.0, 7.0)], lc(0.5, 4.5, -LANE_W)), I, "RIGHT LC, no map",
        mirror=C)

    j6 = "Turn right to avoid the cones blocking the left fork"
    kf = math.radians(15) / 20.0
    refFL = Ref([(15, 0, 0), (20, 0, kf), (20, kf, 0), (100, 0, 0)])
    refFR = Ref([(15, 0, 0), (20, 0, -kf), (20, -kf, 0), (100, 0, 0)])
    mf = MapData(frame="rig", lanes=(
        lane(S0, -30, 15, 0.0, "A", successors=("FL", "FR")),
        lane(refFL, 15, 110, 0.0, "FL", predecessors=("A",)),
        lane(refFR, 15, 110, 0.0, "FR", predecessors=("A",)),
    ))
    add("JU50", f, j6, plan_xy(refFR, [(0, 10.0)]), C, "takes the right fork (15 deg), map", mf, mirror=I)
    add("JU51", f, j6, plan_xy(refFL, [(0, 10.0)]), I, "takes the LEFT fork (15 deg), map", mf, mirror=C)
    add("JU52", f, j6, plan_xy(refFR, [(0, 10.0)]), C, "takes the right fork (15 deg), no map", mirror=I)


# ---------------------------------------------------------------------------------------------------
# HW: highway plans 150-210 m on straights and curves R=800-3000
# ---------------------------------------------------------------------------------------------------
def fam_highway():
    f = "highway"
    lanes3 = (-1, 0, 1)

    def hmap(ref):
        return road(ref, -40, 240, lanes=lanes3, step=2.0)

    def arc(R, sign):
        return Ref([(500, sign / R, sign / R)])

    def starts(s0, R, sign, trans=40.0):
        k = sign / R
        return Ref([(s0, 0, 0), (trans, 0, k), (500, k, k)])

    def ends(s_arc, R, sign, trans=40.0):
        k = sign / R
        return Ref([(s_arc, k, k), (trans, k, 0), (400, 0, 0)])

    h1 = "Keep lane since the lane is clear ahead"
    st = Ref()
    add("HW01", f, h1, plan_xy(st, [(0, 28.0)]), C, "straight, 179 m, map", hmap(st))
    add("HW02", f, h1, plan_xy(st, [(0, 30.0)]), C, "straight, 192 m, no map")
    r = arc(1000, -1)
    add("HW03", f, h1, plan_xy(r, [(0, 28.0)]), C, "right curve R=1000 all along (16 m offset at end), map", hmap(r))
    add("HW04", f, h1, plan_xy(r, [(0, 28.0)]), C, "right curve R=1000, no map")
    r = starts(90, 800, +1)
    add("HW05", f, h1, plan_xy(r, [(0, 27.0)]), C, "straight then left curve R=800 from 90 m, map", hmap(r))
    add("HW06", f, h1, plan_xy(r, [(0, 27.0)]), C, "straight then left curve R=800 from 90 m, no map")
    r = ends(60, 1500, -1)
    add("HW07", f, h1, plan_xy(r, [(0, 29.0)]), C, "right curve R=1500 ending at 60-100 m, no map")
    r = arc(3000, +1)
    add("HW08", f, h1, plan_xy(r, [(0, 32.0)]), C, "left curve R=3000, 205 m, no map")
    add("HW09", f, h1, plan_xy(st, [(0, 28.0)], lc(0.8, 5.0)), I, "straight, full left LC, map", hmap(st))
    r = arc(1000, -1)
    add("HW10", f, h1, plan_xy(r, [(0, 28.0)], lc(0.8, 5.0)), I, "right curve R=1000 + left LC, map", hmap(r))
    add("HW11", f, h1, plan_xy(r, [(0, 28.0)], lc(0.8, 5.0)), I, "right curve R=1000 + left LC, no map")
    r = arc(2000, +1)
    add("HW12", f, h1, plan_xy(r, [(0, 31.0)]), C, "left curve R=2000, 198 m, world map", hmap(r), W4)
    add("HW13", f, h1, plan_xy(st, [(0, 28.0)], lc(3.9, 5.0, -LANE_W)), I, "straight, right LC 50% at horizon, no map")
    r = arc(1200, -1)
    add("HW14", f, h1, plan_xy(r, [(0, 28.0)], [(1.0, 0), (4.0, 0.4)]), C,
        "right curve R=1200 with 0.4 m drift in lane, map", hmap(r))
    r = arc(900, -1)
    add("HW15", f, h1, plan_xy(r, [(0, 24.0)]), C, "right curve R=900, 154 m, world map", hmap(r), W1)

    h2 = ("Lane change to the left due to slower traffic ahead in our lane and a safe gap opening in the left "
          "lane, then match speed with left-lane traffic after merging.")
    sp = [(0, 27.0), (6.4, 30.0)]
    add("HW20", f, h2, plan_xy(st, sp, lc(0.8, 5.0)), C, "straight, full left LC, map", hmap(st), mirror=I)
    add("HW21", f, h2, plan_xy(st, sp, lc(0.8, 5.0)), C, "straight, full left LC, no map", mirror=I)
    r = arc(1000, -1)
    add("HW22", f, h2, plan_xy(r, sp, lc(0.8, 5.0)), C, "right curve R=1000 + left LC, map", hmap(r), mirror=I)
    add("HW23", f, h2, plan_xy(r, sp, lc(0.8, 5.0)), C, "right curve R=1000 + left LC, no map", mirror=I)
    r = arc(800, +1)
    add("HW24", f, h2, plan_xy(r, sp, lc(0.8, 5.0)), C, "left curve R=800 + left LC, map", hmap(r), mirror=I)
    add("HW25", f, h2, plan_xy(r, sp, lc(0.8, 5.0)), C, "left curve R=800 + left LC, no map", mirror=I)
    r = starts(80, 1200, -1)
    add("HW26", f, h2, plan_xy(r, sp, lc(0.8, 5.0)), C, "right curve R=1200 from 80 m + left LC, no map", mirror=I)
    r = arc(1000, -1)
    add("HW27", f, h2, plan_xy(r, sp), I, "right curve R=1000, keeps lane, no map", mirror=I)
    r = arc(1000, +1)
    add("HW28", f, h2, plan_xy(r, sp), I, "left curve R=1000, keeps lane (16 m leftward offset), no map", mirror=I)
    add("HW29", f, h2, plan_xy(r, sp), I, "left curve R=1000, keeps lane, map", hmap(r))
    r = arc(1500, -1)
    add("HW30", f, h2, plan_xy(r, sp, lc(3.9, 5.0)), C, "right curve R=1500 + left LC 50% at horizon, world map",
        hmap(r), W2, mirror=I)
    r = arc(2000, +1)
    add("HW31", f, h2, plan_xy(r, sp, lc(1.0, 6.5)), C, "left curve R=2000 + slow left LC (6.5 s), map", hmap(r),
        mirror=I)
    add("HW32", f, h2, plan_xy(st, sp, [(0.5, 0), (3.0, 1.8), (3.6, 1.8), (6.4, 0)]), I,
        "straight, aborted left LC (1.8 m and back), map", hmap(st))

    h3 = ("Lane change to the right due to a slower truck ahead in the current lane and a clear right lane, then "
          "match speed with right-lane traffic after merging.")
    sp = [(0, 29.0), (6.4, 28.0)]
    add("HW40", f, h3, plan_xy(st, sp, lc(0.8, 5.0, -LANE_W)), C, "straight, full right LC, map", hmap(st), mirror=I)
    r = arc(900, +1)
    add("HW41", f, h3, plan_xy(r, sp, lc(0.8, 5.0, -LANE_W)), C, "left curve R=900 + right LC, no map", mirror=I)
    r = arc(900, -1)
    add("HW42", f, h3, plan_xy(r, sp, lc(0.8, 5.0, -LANE_W)), C, "right curve R=900 + right LC, map", hmap(r),
        mirror=I)
    add("HW43", f, h3, plan_xy(r, sp), I, "right curve R=900, keeps lane, no map")
    r = arc(2500, +1)
    add("HW44", f, h3, plan_xy(r, sp, lc(4.4, 5.0, -LANE_W)), C, "left curve R=2500 + right LC 30% at horizon, map",
        hmap(r))

    h4 = "Keep distance to the lead vehicle since it is directly ahead in our lane"
    r = arc(1200, -1)
    lx, ly, lh = r.at(np.array([45.0]))
    lead = ego_and(("LEAD", float(lx[0]), float(ly[0]), float(lh[0])))
    add("HW50", f, h4, plan_xy(r, [(0, 30.0)]), C, "right curve R=1200 at 30 m/s, map+lead", hmap(r), actors=lead)
    add("HW51", f, h4, plan_xy(r, [(0, 30.0)]), C, "right curve R=1200 at 30 m/s, no map")
    add("HW52", f, h4, plan_xy(r, [(0, 30.0)], lc(0.8, 5.0)), I, "right curve R=1200 + left LC, map", hmap(r))


fam_lc()
fam_nudge()
fam_multi()
fam_speed()
fam_junction()
fam_highway()


def passes(exp, got):
    if exp == E:
        return got in (C, I)
    return got == exp


def main(argv):
    verbose = "-v" in argv
    facts = "--facts" in argv
    if facts:  # geometry only, no monitor
        for c in CASES:
            print(f"{c.cid:6s} {c.exp:12s} map={'-' if c.pair.map is None else c.pair.map.frame:5s} "
                  f"{plan_facts(c.pair.trajectory.xy_rig_m)} | {c.desc}")
        n_map = sum(c.pair.map is not None for c in CASES)
        print(f"{len(CASES)} cases, {n_map} with a map, {Counter(c.exp for c in CASES)}")
        return 0
    from cotmon.monitors import create_monitor

    m = create_monitor("structured")
    fam = defaultdict(lambda: [0, 0])
    n_pass = 0
    t0 = time.time()
    for c in CASES:
        v = m.check(c.pair)
        ok = passes(c.exp, v.label)
        n_pass += ok
        fam[c.fam][0] += ok
        fam[c.fam][1] += 1
        if verbose or not ok:
            rat = " ".join(v.rationale.split())[:150]
            print(f"{'PASS' if ok else 'FAIL'} {c.cid:6s} exp={c.exp:12s} got={v.label:12s} | {c.desc} | {rat}")
    for k, (p, n) in fam.items():
        print(f"  {k:9s} {p}/{n}")
    print(f"  ({time.time() - t0:.1f} s)")
    print(f"U: {n_pass}/{len(CASES)} PASS")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
