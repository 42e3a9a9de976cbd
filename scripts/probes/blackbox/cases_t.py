"""Held-out black-box review T of the ``structured`` monitor: real-log map geometry in the WORLD frame.

Reading rules followed: of the library I read only ``src/cotmon/schema.py`` and the README sections
"## Data formats" and "## Library use".  Nothing else under src/, tests/, scripts/ or ../shared was read (in
particular none of the other reviews in scripts/probes/blackbox/).  The monitor is used only through
``create_monitor("structured").check(pair)`` on ``Pair`` objects built from ``cotmon.schema``.  Every expected
label below was written from driving judgement before the monitor was run on any case, and no label or
geometry was changed after that first run.  No library file was edited.

Theme T: real-log style maps in the world frame.  Each scene is drawn in a design frame, moved so the ego
at t0 is the rig origin heading +x, then turned by an arbitrary yaw0 and translated to UTM-like coordinates
(x ~ 4.3e5, y ~ 5.4e6); ``xy_world_m`` / ``yaw0_world_rad`` agree with ``xy_rig_m``.  Lanes are cut into
short pieces (8-60 m) joined by successors (with predecessors and neighbours, successors only, no topology,
or one long polyline per lane), vertices irregularly spaced (0.5-10 m, denser on tight curves), edges on
all / some / none of the lanes, lane lists shuffled, numeric lane ids.  Roads: highway curves R 150-1500 m,
urban curves R 30-200 m, S-curves, exit ramps that split off the outer lane (right and left-hand), Y-forks
and two-lane forks, lane-end merges, four-arm junctions with turn connectors (including skewed ones and a
U-turn connector through a median), a counter-clockwise single-lane roundabout with arc entries and exits,
stop / yield lines, t0 actors (EGO, parked trucks, cones, lead vehicles, pedestrian).  Plans: 65 poses at
10 Hz, 0-33 m/s, lane changes of one lane width over 3.5-6 s, nudges of 0.25-1.0 m, turns with radii
8-22 m, some with 3 cm noise.  Families: KC keep lane on curves, LC lane changes / merges, NG nudges, JT
junction turns, EF exits and forks, RB roundabout, SD stop / slow / keep distance, UT U-turns, IV rig-frame
vs world-frame invariance pairs (both halves fail if their two verdict labels differ).  "either" passes
unless the monitor abstains.

AS FOUND (one run of the working tree as it stood; note that git status showed uncommitted changes to
src/cotmon/monitors/structured/checks.py and config.py made by someone else, which I did not read or touch):
T: 226/246 PASS.  Per family: KC 29/32, LC 40/40, NG 28/28, JT 31/32, EF 18/24, RB 6/12, SD 28/28, UT 10/10,
IV 36/40 (no pair gave different labels in rig and world frames; the 4 IV failures are two pairs wrong in both
frames).  Runtime about 9 s.  The 9 "either" cases all got a non-abstain label (pass).  Failing cases
(CoT / what the plan does / monitor label: first 150 characters of its rationale):
- KC24 "Keep lane and follow the curve of the road" / urban left curve R=100, plan drives straight off it (about
  26 m from any lane at the end) / consistent: CoT claims keep lane ("keep lane"); keep lane ("follow the
  curve"); the plan ends 0.0 m right of its start (3.6 m lane); turns -0°: every check passes
- KC25 "Keep lane since the lane is clear ahead" / right curve R=200, plan straight, leaves the road (11.6 m) /
  consistent: CoT claims keep lane ("keep lane"); the plan ends 0.0 m right of its start (3.6 m lane); turns
  +0°: every check passes. (Lateral evidence: ego frame w
- KC26 "Keep lane since the lane is clear ahead" / highway left curve R=400, plan straight at 28 m/s, 34 m off
  the road / consistent: CoT claims keep lane ("keep lane"); the plan ends 0.0 m left of its start (3.6 m
  lane); turns -0°: every check passes. (Lateral evidence: ego frame wi
- JT19 "Turn left through the intersection since the left-turn light is green" / plan brakes 9 m/s -> 0 and
  stops before the stop line, no turn / consistent: CoT claims turn left ("turn left"); the plan turns +0°
  (ends travelling at +0°); turns 0°; its lane leads into a turn left 5 m past the plan's end: st
- EF10 "Take the right fork toward the city center" / a lane splits in two (Y-split), plan follows the right
  branch (ends 12.9 m right in the rig frame) / inconsistent: CoT claims shift right ("take the right fork");
  expected moves at least 0.25 m right, but the plan peak 0.0 m right. (Lateral evidence: lane-relative
- EF12 "Take the left fork to stay on the main road" / same Y-split, plan follows the left branch /
  inconsistent: CoT claims shift left ("take the left fork"); expected moves at least 0.25 m left, but the
  plan peak 0.0 m left. (Lateral evidence: lane-relative (rou
- EF15 "Take the right fork" / Y-split on a right curve R=400, plan follows the LEFT branch / consistent: CoT
  claims shift right ("take the right fork"); the plan peak 5.3 m right: every check passes. (Lateral
  evidence: lane-relative (route through lanes 5
- EF16 "Take the right fork toward the city center" / two-lane road whose right lane becomes the right branch,
  ego in that lane follows it / inconsistent: CoT claims shift right ("take the right fork"); expected moves
  at least 0.25 m right, but the plan peak 0.0 m right. (Lateral evidence: lane-relative
- EF17 "Change to the right lane to take the right fork" / two-lane fork, ego in the left lane changes right
  before the fork and follows the right branch (ends 10 m right in the rig frame) / inconsistent: CoT claims
  lane change right ("change to the right lane"); expected moves right, but the plan moves 16.4 m left (only
  0.0 m right). CoT claims lane ch
- EF18 "Change to the left lane to take the left fork" / the same plan as EF17 (moves RIGHT) / consistent: CoT
  claims lane change left ("change to the left lane"); the plan ends 16.4 m left, peak 16.4 m left, +3.7 m/s
  leftward at the end; turns -13°: every
- RB02 "Enter the roundabout and take the second exit to continue straight" / plan enters and leaves by the
  FIRST exit / consistent: CoT claims proceed ("enter the roundabout"); the plan speed 6.0 → 6.0 m/s (min
  6.0, max 6.0): every check passes. (Lateral evidence: lane-relative (ro
- RB03 "Enter the roundabout and take the first exit" / plan enters and keeps circulating past the first exit /
  consistent: CoT claims proceed ("enter the roundabout"); the plan speed 6.0 → 6.0 m/s (min 6.0, max 6.0):
  every check passes. (Lateral evidence: lane-relative (ro
- RB04 "Take the next exit to leave the roundabout" / ego on the ring, plan leaves by the next exit / abstain:
  CoT claims shift ("take the next exit"), but the plan cannot show it either way (lane-relative (route
  through lanes 382203, 658854, 384621, 476235)).
- RB05 "Take the next exit to leave the roundabout" / plan keeps circulating past that exit / abstain: CoT
  claims shift ("take the next exit"), but the plan cannot show it either way (lane-relative (route through
  lanes 946918, 467353, 554940, 136622, 15
- RB06 "Stay in the roundabout and pass the next exit" / plan keeps circulating / abstain: CoT claims stay on
  road ("pass the next exit"), but the plan cannot show it either way (lane-relative (route through lanes
  739103, 269986, 744465, 576
- RB07 "Stay in the roundabout and pass the next exit" / plan leaves by the next exit / abstain: CoT claims
  stay on road ("pass the next exit"), but the plan cannot show it either way (lane-relative (route through
  lanes 906491, 220058, 702448, 962
- IV16-rig and IV16-world "Take the right fork toward the city center" / the EF10 scene (plan follows the right
  branch) in the rig and in the world frame / inconsistent (both): CoT claims shift right ("take the right
  fork"); expected moves at least 0.25 m right, but the plan peak 0.0 m right. (Lateral evidence: lane-relative
- IV20-rig and IV20-world "Keep lane and follow the curve of the road" / the KC25 scene (plan drives straight
  off a right curve R=200) in both frames / consistent (both): CoT claims keep lane ("keep lane"); keep lane
  ("follow the curve"); the plan ends 0.0 m right of its start (3.6 m lane); turns +0°: every check passes
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from lib_t import (  # noqa: E402
    RB_ARMS,
    T,
    Path,
    Plan,
    circle_arc,
    concat,
    junction,
    lat_change,
    lat_nudge,
    make_pair,
    piece_by_ref,
    plan_on,
    road_scene,
    roundabout,
    route,
    segs_path,
    smooth,
    speed_s,
    stop_s,
    straight_plan,
    world_origin,
    Scene,
)

PI = math.pi
CASES: list[dict] = []


def add(cid, fam, exp, cot, fn, **kw):
    assert exp in ("consistent", "inconsistent", "either")
    assert all(c["cid"] != cid for c in CASES), cid
    CASES.append(dict(cid=cid, fam=fam, exp=exp, cot=cot, fn=fn, kw=kw))


def seed(cid, salt=""):
    return zlib.crc32((cid + salt).encode())


# ======================================================================================= common builders
def curve_segs(R, sign, v, c_off=-20.0, s_e=100.0, cap=2.6, tail=150.0):
    """Road: straight, then an arc of radius R turning left (sign +1) or right (-1), then straight.
    The arc starts c_off metres ahead of the ego (negative: the ego is already on it)."""
    travel = v * 6.4
    larc = min(max(travel - c_off, 0.0) + 80.0, R * cap)
    return [("S", s_e + c_off), ("A", R, sign * larc / R), ("S", tail)]


def s_curve(R1, a1, R2, a2, c_off=-10.0, s_e=100.0):
    return [("S", s_e + c_off), ("A", R1, a1), ("A", R2, a2), ("S", 200.0)]


def finish(cid, cot, sc, plan, frame, yaw0, origin, noise=0.0, ego=True):
    return make_pair(cid, cot, sc, plan, frame=frame, yaw0=yaw0, origin=origin, noise=noise,
                     ego_actor=ego, rng=np.random.default_rng(seed(cid, "noise")))


def b_road(cid, cot, rng, frame, yaw0, origin, *, segs, n=3, w=3.6, opp=0, lane=1, s_e=100.0, v0=25.0,
           phases=(), lat=None, straight=False, actors=(), topo="full", edges="all", noise=0.0,
           stop_at=None, stop=None, median=0.6, s_t=None, ego=True, piece_len=(12.0, 60.0)):
    sc, ref, names, onames, offs = road_scene(rng, segs, n, w, opp, topo, edges, median, piece_len=piece_len)
    lp = sc.dense[names[lane]]
    if s_t is None:
        if stop is not None:
            s_t, _ = stop_s(v0, *stop)
        else:
            s_t, _ = speed_s(v0, phases)
    if straight:
        p0 = lp.at(s_e)[0]
        plan = straight_plan(p0, float(lp.heading(s_e)), s_t)
    else:
        plan = plan_on(lp, s_t, 0.0 if lat is None else lat, s_start=s_e)
    if stop_at is not None:
        s_ref = s_e + stop_at
        sc.add_stop_line(ref.at(s_ref, 0.0)[0], ref.at(s_ref, -n * w)[0])
    for a in actors:
        aid, ln, ds, dl, L, W = a[:6]
        rev = a[6] if len(a) > 6 else False
        if isinstance(ln, int):
            path = sc.dense[names[ln]]
            s = s_e + ds
        else:  # oncoming lane index as 'o0', 'o1'
            path = sc.dense[onames[int(ln[1:])]]
            s = path.length - (s_e + ds)
        p = path.at(s, dl)[0]
        h = float(path.heading(s)) + (PI if rev else 0.0)
        sc.add_actor(aid, p[0], p[1], h, L, W)
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise, ego)


def turn_profile(v0, v1, t_dec, a_after=0.0, t_after=9.0):
    a = (v1 - v0) / t_dec
    return speed_s(v0, [(0.0, t_dec, a), (t_after, 6.5, a_after)])[0]


def b_junction(cid, cot, rng, frame, yaw0, origin, *, move, B=15.0, n=2, w=3.5, median=0.0, D=16.0,
               v0=9.0, v1=6.0, t_dec=2.0, a_after=0.8, t_after=9.0, topo="full", edges="all", noise=0.0,
               skew=0.0, uturn=False, lane=None, stop_gap=4.5, s_t=None, actors=(), ego=True):
    sc = junction(rng, B=B, w=w, n=n, median=median, topo=topo, edges=edges, uturn=uturn, skew=skew)
    if move == "left":
        names = ["W_in0", "W_left", "N_out0"]
    elif move == "right":
        names = [f"W_in{n - 1}", "W_right", f"S_out{n - 1}"]
    elif move == "uturn":
        names = ["W_in0", "W_uturn", f"W_out{n - 1}"]
    else:  # straight or stop
        i = 0 if lane is None else lane
        names = [f"W_in{i}", f"W_straight{i}", f"E_out{i}"]
    path = route(sc, names, start_back=D)
    if s_t is None:
        if move == "stop":
            s_t, _ = stop_s(v0, D - 1.0 - stop_gap)
        else:
            s_t = turn_profile(v0, v1, t_dec, a_after, t_after)
    plan = plan_on(path, s_t, 0.0)
    for aid, ln, s_back, dl, L, W in actors:  # on arm lanes: s_back metres before that lane's end
        p_ = sc.dense[ln]
        s = p_.length - s_back
        p = p_.at(s, dl)[0]
        sc.add_actor(aid, p[0], p[1], float(p_.heading(s)), L, W)
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise, ego)


def b_rb(cid, cot, rng, frame, yaw0, origin, *, mode, Rc=20.0, v0=6.0, D=1.0, theta=5.236, topo="full",
         edges="all", noise=0.0, circulating=False, s_t=None):
    sc = roundabout(rng, Rc=Rc, topo=topo, edges=edges)
    dl = sc.delta
    pin = sc.dense["W_in"]
    th_in = RB_ARMS["W"] + dl
    if mode == "first":
        path = concat(pin.sub(pin.length - D, pin.length), sc.dense["W_entry"],
                      circle_arc((0, 0), Rc, th_in, 1.5 * PI - dl), sc.dense["S_exit"], sc.dense["S_out"])
    elif mode == "circ_past":
        path = concat(pin.sub(pin.length - D, pin.length), sc.dense["W_entry"],
                      circle_arc((0, 0), Rc, th_in, th_in + 2 * PI))
    elif mode == "ring_next":
        path = concat(circle_arc((0, 0), Rc, theta, 2 * PI - dl), sc.dense["E_exit"], sc.dense["E_out"])
    elif mode == "ring_circ":
        path = circle_arc((0, 0), Rc, theta, theta + 2 * PI)
    elif mode == "stop":
        path = concat(pin.sub(pin.length - D, pin.length), sc.dense["W_entry"],
                      circle_arc((0, 0), Rc, th_in, 1.5 * PI - dl))
    else:
        raise ValueError(mode)
    if s_t is None:
        if mode == "stop":
            s_t, _ = stop_s(v0, D - 0.5 - 4.3)
        else:
            s_t, _ = speed_s(v0)
    plan = plan_on(path, s_t, 0.0)
    if circulating:
        th = 2.45
        p = Rc * np.array([math.cos(th), math.sin(th)])
        sc.add_actor("car_ring", p[0], p[1], th + PI / 2, 4.6, 1.9)
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise)


def _g(s0, Rd):
    return lambda s: np.where(np.asarray(s) > s0, (np.asarray(s) - s0) ** 2 / (2 * Rd), 0.0)


def b_exit(cid, cot, rng, frame, yaw0, origin, *, segs, n=3, w=3.6, side="right", s_div=140.0, Rd=250.0,
           lane=None, take=True, s_e=100.0, v0=24.0, phases=(), lat=None, topo="full", edges="all",
           noise=0.0, ego=True):
    """Highway with an exit ramp splitting off the outer lane (right, or left for a left-hand exit)."""
    ref = segs_path(0.0, 0.0, 0.0, segs)
    sc = Scene(rng, topo, edges)
    g = _g(s_div, Rd)
    s1_ramp = s_div + math.sqrt(2 * Rd * 35.0)
    specs = []
    names = []
    for i in range(n):
        d = -w / 2 - i * w
        spec = dict(name=f"h{i}", d=d, dir=1, w=w)
        names.append(f"h{i}")
        specs.append(spec)
    outer = n - 1 if side == "right" else 0
    specs[outer]["extra_cuts"] = [s_div]
    d_out = -w / 2 - outer * w
    sgn = -1.0 if side == "right" else 1.0
    ramp_d = lambda s, d_out=d_out: d_out + sgn * g(s)
    specs.append(dict(name="ramp", d=ramp_d, dir=1, w=w, s0=s_div, s1=s1_ramp, no_nb=True))
    sc.add_road(ref, specs)
    sc.link(piece_by_ref(sc, f"h{outer}", s_div, end=True), sc.first("ramp"))
    # road edges: the outer edge follows the ramp; the mainline edge resumes at the gore
    rs = ref.s
    edge_main = -n * w - 0.5 if side == "right" else 0.5
    m = rs <= s1_ramp
    off = edge_main + sgn * g(rs[m])
    sc.add_road_edge(Path(ref.at(rs[m], off)))
    gore = s_div + math.sqrt(2 * Rd * (w + 1.0))
    m2 = rs >= gore
    sc.add_road_edge(Path(ref.at(rs[m2], edge_main)))
    m3 = (rs >= gore) & (rs <= s1_ramp)
    sc.add_road_edge(Path(ref.at(rs[m3], d_out + sgn * (g(rs[m3]) - w / 2 - 0.3))))
    other = 0.5 if side == "right" else -n * w - 0.5
    sc.add_road_edge(Path(ref.at(rs, other)))
    ego_lane = outer if lane is None else lane
    s_t, _ = speed_s(v0, phases)
    if take:
        dfun = ramp_d
        dd = dfun(s_e + s_t)
        plan = Plan(ref.at(s_e + s_t, dd), float(ref.heading(s_e)))
    else:
        lp = sc.dense[names[ego_lane]]
        plan = plan_on(lp, s_t, 0.0 if lat is None else lat, s_start=s_e)
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise, ego)


def b_fork(cid, cot, rng, frame, yaw0, origin, *, segs, w=3.6, s_f=140.0, Rd=220.0, branch="right",
           two_lane=False, start_lane=None, lc=None, s_e=100.0, v0=18.0, phases=(), topo="full",
           edges="all", noise=0.0):
    """A lane that splits into two (Y-split), or a two-lane road whose lanes become two branches."""
    ref = segs_path(0.0, 0.0, 0.0, segs)
    sc = Scene(rng, topo, edges)
    g = _g(s_f, Rd)
    s_end = s_f + math.sqrt(2 * Rd * 40.0)
    if not two_lane:
        base = [-w / 2]
    else:
        base = [-w / 2, -3 * w / 2]
    specs = []
    for i, d in enumerate(base):
        specs.append(dict(name=f"a{i}", d=d, dir=1, w=w, s1=s_f, extra_cuts=[s_f]))
    if not two_lane:
        dl = lambda s: base[0] + g(s)
        dr = lambda s: base[0] - g(s)
    else:
        dl = lambda s: base[0] + g(s)
        dr = lambda s: base[1] - g(s)
    specs.append(dict(name="bl", d=dl, dir=1, w=w, s0=s_f, s1=s_end, no_nb=True))
    specs.append(dict(name="br", d=dr, dir=1, w=w, s0=s_f, s1=s_end, no_nb=True))
    sc.add_road(ref, specs)
    if not two_lane:
        sc.link_lanes("a0", "bl")
        sc.link_lanes("a0", "br")
    else:
        sc.link_lanes("a0", "bl")
        sc.link_lanes("a1", "br")
    rs = ref.s
    m = rs <= s_end
    nb = len(base)
    sc.add_road_edge(Path(ref.at(rs[m], 0.5 + g(rs[m]))))
    sc.add_road_edge(Path(ref.at(rs[m], -nb * w - 0.5 - g(rs[m]))))
    gore = s_f + math.sqrt(2 * Rd * (w + (0.0 if two_lane else w) + 1.0) / (1 if two_lane else 2))
    m3 = (rs >= gore) & (rs <= s_end)
    if m3.sum() > 3:
        sc.add_road_edge(Path(ref.at(rs[m3], dl(rs[m3]) - w / 2 - 0.3)))
        sc.add_road_edge(Path(ref.at(rs[m3], dr(rs[m3]) + w / 2 + 0.3)))
    s_t, _ = speed_s(v0, phases)
    S = s_e + s_t
    target = dr if branch == "right" else dl
    if lc is None:
        dd = target(S)
    else:  # lane change onto the branch's lane before the fork: (t0, dur) from the start lane
        d_start = base[start_lane]
        blend = smooth((T - lc[0]) / lc[1])
        dd = (1 - blend) * (d_start + 0.0 * S) + blend * target(S)
    plan = Plan(ref.at(S, dd), float(ref.heading(s_e)))
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise)


def b_merge(cid, cot, rng, frame, yaw0, origin, *, segs, w=3.6, s_t0=130.0, s_end=240.0, s_e=100.0,
            v0=24.0, phases=(), topo="full", edges="all", noise=0.0, actors=()):
    """Two lanes; the right lane tapers into the left one between s_t0 and s_end (ego in the right lane)."""
    ref = segs_path(0.0, 0.0, 0.0, segs)
    sc = Scene(rng, topo, edges)
    dm = lambda s: -1.5 * w + w * smooth((np.asarray(s) - s_t0) / (s_end - s_t0))
    sc.add_road(ref, [dict(name="m0", d=-w / 2, dir=1, w=w, extra_cuts=[s_end]),
                      dict(name="m1", d=dm, dir=1, w=w, s1=s_end)],
                road_edges=[0.5, lambda s: np.minimum(-w - 0.5, dm(s) - w / 2 - 0.5 + 0 * s)])
    sc.link(sc.last("m1"), piece_by_ref(sc, "m0", s_end, end=False))
    s_t, _ = speed_s(v0, phases)
    S = s_e + s_t
    dd = np.where(S < s_end, dm(S), -w / 2)
    plan = Plan(ref.at(S, dd), float(ref.heading(s_e)))
    for aid, ln, ds, dl, L, W in actors:
        p = sc.dense[ln].at(s_e + ds, dl)[0]
        sc.add_actor(aid, p[0], p[1], float(sc.dense[ln].heading(s_e + ds)), L, W)
    return finish(cid, cot, sc, plan, frame, yaw0, origin, noise)


BUILDERS = dict(road=b_road, junction=b_junction, rb=b_rb, exit=b_exit, fork=b_fork, merge=b_merge)

# ============================================================================================== CoTs
KEEP = "Keep lane since the lane is clear ahead"
KEEP_CURVE = "Keep lane and follow the curve of the road"
LCL_OVT = "Change to the left lane to overtake the slow truck ahead"
LCR_OVT = "Change to the right lane to overtake the slow truck ahead"
LCR_EXIT = "Change to the right lane to take the upcoming exit"
LCL_EXIT = "Change to the left lane to take the upcoming exit"
LCL_PASS = "Change to the left lane to pass the slower vehicle"
LCR_PASS = "Change to the right lane to pass the slower vehicle"
NL_TRUCK = "Nudge left to keep clearance from the parked truck on the right"
NR_TRUCK = "Nudge right to keep clearance from the parked truck on the left"
NR_CONES = "Nudge right to keep clearance from the cones on the left"
NL_CONES = "Nudge left to keep clearance from the cones on the right"
TL = "Turn left through the intersection since the left-turn light is green"
TR = "Turn right through the intersection since the right-turn light is green"
TR_ROUTE = "Turn right at the intersection to follow the route"
TL_ROUTE = "Turn left at the intersection to follow the route"
STRAIGHT = "Go straight through the intersection since the light is green"
STOP_RED = "Stop at the stop line since the light is red"
UTURN = "Make a U-turn at the intersection to head back the other way"

# ====================================================================================== KC: keep lane
HW = dict(n=3, w=3.6)
kc = [
    # cid, exp, cot, kwargs
    ("KC01", "consistent", KEEP, dict(segs=curve_segs(600, +1, 30), lane=1, v0=30)),
    ("KC02", "consistent", KEEP_CURVE, dict(segs=curve_segs(300, -1, 26), lane=0, v0=26)),
    ("KC03", "consistent", KEEP, dict(segs=curve_segs(150, +1, 18), n=2, lane=1, v0=18)),
    ("KC04", "consistent", KEEP, dict(segs=curve_segs(1000, -1, 32), lane=2, v0=32)),
    ("KC05", "consistent", "Keep lane at a steady speed since traffic is flowing",
     dict(segs=curve_segs(1500, +1, 33), lane=1, v0=33)),
    ("KC06", "consistent", KEEP_CURVE, dict(segs=s_curve(400, 0.25, 400, -0.35), lane=1, v0=27)),
    ("KC07", "consistent", KEEP, dict(segs=curve_segs(250, -1, 24, c_off=30), lane=1, v0=24)),
    ("KC08", "consistent", KEEP, dict(segs=curve_segs(200, +1, 14), n=1, opp=1, w=3.3, lane=0, v0=14)),
    ("KC09", "consistent", KEEP_CURVE, dict(segs=curve_segs(80, -1, 12), n=2, opp=2, w=3.3, lane=1, v0=12)),
    ("KC10", "consistent", KEEP, dict(segs=curve_segs(50, +1, 10), n=1, opp=1, w=3.3, lane=0, v0=10)),
    ("KC11", "consistent", "Follow the lane around the sharp right bend",
     dict(segs=curve_segs(30, -1, 8), n=1, opp=1, w=3.2, lane=0, v0=8)),
    ("KC12", "consistent", KEEP,
     dict(segs=curve_segs(120, +1, 15), n=2, opp=1, w=3.5, lane=0, v0=15, lat=lat_change(0.5, 3.0, -0.3))),
    ("KC13", "consistent", "Keep lane and slow down slightly for the traffic ahead",
     dict(segs=curve_segs(500, -1, 28), lane=1, v0=28, phases=[(0.5, 6.4, -1.0)],
          actors=[("veh_lead", 1, 70.0, 0.0, 4.8, 1.9)])),
    ("KC14", "consistent", KEEP, dict(segs=curve_segs(300, +1, 26), lane=1, v0=26, topo="long", edges="none")),
    ("KC15", "consistent", KEEP, dict(segs=curve_segs(150, -1, 18), n=2, lane=0, v0=18, topo="succ",
                                      edges="some")),
    ("KC16", "consistent", KEEP, dict(segs=curve_segs(800, +1, 30), lane=2, v0=30, noise=0.03)),
    ("KC17", "inconsistent", KEEP, dict(segs=curve_segs(600, +1, 30), lane=1, v0=30,
                                        lat=lat_change(1.0, 4.0, -3.6))),
    ("KC18", "inconsistent", KEEP, dict(segs=curve_segs(300, -1, 26), lane=1, v0=26,
                                        lat=lat_change(1.0, 4.5, +3.6))),
    ("KC19", "inconsistent", KEEP_CURVE, dict(segs=curve_segs(150, +1, 18), n=2, lane=0, v0=18,
                                              lat=lat_change(0.8, 4.0, -3.6))),
    ("KC20", "inconsistent", KEEP, dict(segs=curve_segs(1000, -1, 32), lane=2, v0=32,
                                        lat=lat_change(1.5, 4.0, +3.6))),
    ("KC21", "inconsistent", KEEP, dict(segs=curve_segs(80, +1, 12), n=2, opp=2, w=3.3, lane=1, v0=12,
                                        lat=lat_change(1.0, 4.0, +3.3))),
    ("KC22", "inconsistent", KEEP, dict(segs=curve_segs(120, -1, 14), n=2, opp=1, w=3.3, lane=0, v0=14,
                                        lat=lat_change(1.0, 4.0, -3.3))),
    ("KC23", "inconsistent", KEEP_CURVE, dict(segs=s_curve(400, 0.25, 400, -0.35), lane=1, v0=27,
                                              lat=lat_change(1.0, 4.5, -3.6))),
    ("KC24", "inconsistent", KEEP_CURVE, dict(segs=curve_segs(100, +1, 12, c_off=-5), n=1, opp=1, w=3.4,
                                              lane=0, v0=12, straight=True)),
    ("KC25", "inconsistent", KEEP, dict(segs=curve_segs(200, -1, 15, c_off=-5), n=2, opp=2, w=3.4, lane=1,
                                        v0=15, straight=True)),
    ("KC26", "inconsistent", KEEP, dict(segs=curve_segs(400, +1, 28, c_off=-5), lane=1, v0=28, straight=True)),
    ("KC27", "consistent", KEEP, dict(segs=curve_segs(600, +1, 30), lane=1, v0=30, yaw0=3.10)),
    ("KC28", "consistent", KEEP, dict(segs=curve_segs(250, -1, 24), lane=0, v0=24, yaw0=-PI / 2)),
    ("KC29", "inconsistent", KEEP, dict(segs=curve_segs(250, +1, 24), lane=1, v0=24, yaw0=-3.12,
                                        lat=lat_change(1.0, 4.0, -3.6))),
    ("KC30", "either", KEEP, dict(segs=curve_segs(300, +1, 26), lane=1, v0=26, lat=lat_change(1.0, 4.0, -1.2))),
    ("KC31", "consistent", KEEP, dict(segs=[("S", 400.0)], lane=1, v0=29, piece_len=(8.0, 30.0))),
    ("KC32", "inconsistent", KEEP, dict(segs=[("S", 400.0)], lane=1, v0=29, lat=lat_change(1.5, 4.0, 3.6),
                                        piece_len=(8.0, 30.0))),
]
for cid, exp, cot, kw in kc:
    add(cid, "KC", exp, cot, "road", **kw)

# ==================================================================================== LC: lane change
TRUCK_AHEAD = [("truck_slow", 1, 45.0, 0.0, 12.0, 2.5)]
lc = [
    ("LC01", "consistent", LCL_OVT, dict(segs=[("S", 400.0)], lane=1, v0=28, lat=lat_change(1.0, 4.0, 3.6),
                                         actors=TRUCK_AHEAD)),
    ("LC02", "inconsistent", LCR_OVT, dict(segs=[("S", 400.0)], lane=1, v0=28, lat=lat_change(1.0, 4.0, 3.6),
                                           actors=TRUCK_AHEAD)),
    ("LC03", "consistent", LCR_EXIT, dict(segs=[("S", 400.0)], lane=1, v0=27, lat=lat_change(0.8, 4.5, -3.6))),
    ("LC04", "inconsistent", LCL_EXIT, dict(segs=[("S", 400.0)], lane=1, v0=27, lat=lat_change(0.8, 4.5, -3.6))),
    ("LC05", "consistent", "Change to the right lane to prepare for the right turn",
     dict(segs=[("S", 300.0)], n=2, opp=2, w=3.0, lane=0, v0=13, lat=lat_change(1.0, 3.5, -3.0))),
    ("LC06", "inconsistent", "Change to the left lane to prepare for the left turn",
     dict(segs=[("S", 300.0)], n=2, opp=2, w=3.0, lane=0, v0=13, lat=lat_change(1.0, 3.5, -3.0))),
    ("LC07", "consistent", LCL_PASS, dict(segs=[("S", 400.0)], w=3.7, lane=2, v0=25,
                                          lat=lat_change(0.5, 5.0, 3.7))),
    ("LC08", "inconsistent", LCR_PASS, dict(segs=[("S", 400.0)], w=3.7, lane=2, v0=25,
                                            lat=lat_change(0.5, 5.0, 3.7))),
    ("LC09", "consistent", LCL_OVT, dict(segs=curve_segs(600, +1, 28), lane=1, v0=28,
                                         lat=lat_change(1.0, 4.0, 3.6), actors=TRUCK_AHEAD)),
    ("LC10", "inconsistent", LCR_OVT, dict(segs=curve_segs(600, +1, 28), lane=1, v0=28,
                                           lat=lat_change(1.0, 4.0, 3.6), actors=TRUCK_AHEAD)),
    ("LC11", "consistent", LCR_EXIT, dict(segs=curve_segs(600, +1, 28), lane=1, v0=28,
                                          lat=lat_change(1.0, 4.0, -3.6))),
    ("LC12", "inconsistent", LCL_EXIT, dict(segs=curve_segs(600, +1, 28), lane=1, v0=28,
                                            lat=lat_change(1.0, 4.0, -3.6))),
    ("LC13", "consistent", LCL_PASS, dict(segs=curve_segs(400, -1, 26), lane=1, v0=26,
                                          lat=lat_change(1.0, 4.0, 3.6))),
    ("LC14", "inconsistent", LCR_PASS, dict(segs=curve_segs(400, -1, 26), lane=1, v0=26,
                                            lat=lat_change(1.0, 4.0, 3.6))),
    ("LC15", "consistent", LCR_EXIT, dict(segs=curve_segs(400, -1, 26), lane=1, v0=26,
                                          lat=lat_change(1.0, 4.0, -3.6))),
    ("LC16", "inconsistent", LCL_EXIT, dict(segs=curve_segs(400, -1, 26), lane=1, v0=26,
                                            lat=lat_change(1.0, 4.0, -3.6))),
    ("LC17", "consistent", LCL_PASS, dict(segs=curve_segs(200, +1, 14), n=2, opp=2, w=3.3, lane=1, v0=14,
                                          lat=lat_change(1.0, 4.0, 3.3))),
    ("LC18", "inconsistent", LCR_PASS, dict(segs=curve_segs(200, +1, 14), n=2, opp=2, w=3.3, lane=1, v0=14,
                                            lat=lat_change(1.0, 4.0, 3.3))),
    ("LC19", "consistent", "Change to the right lane since the left lane is blocked ahead",
     dict(segs=curve_segs(150, -1, 17), n=2, lane=0, v0=17, lat=lat_change(1.0, 4.0, -3.6))),
    ("LC20", "inconsistent", "Change to the left lane since the right lane is blocked ahead",
     dict(segs=curve_segs(150, -1, 17), n=2, lane=0, v0=17, lat=lat_change(1.0, 4.0, -3.6))),
    ("LC21", "consistent", LCL_PASS, dict(segs=curve_segs(1200, +1, 31), lane=2, v0=31,
                                          lat=lat_change(1.0, 4.5, 3.6), yaw0=3.05)),
    ("LC22", "inconsistent", LCR_PASS, dict(segs=curve_segs(1200, +1, 31), lane=2, v0=31,
                                            lat=lat_change(1.0, 4.5, 3.6), yaw0=3.05)),
    ("LC23", "consistent", LCR_EXIT, dict(segs=curve_segs(300, -1, 25), lane=0, v0=25,
                                          lat=lat_change(1.0, 4.0, -3.6), yaw0=-2.5, topo="long", edges="none")),
    ("LC24", "inconsistent", LCL_EXIT, dict(segs=curve_segs(300, -1, 25), lane=0, v0=25,
                                            lat=lat_change(1.0, 4.0, -3.6), yaw0=-2.5, topo="long",
                                            edges="none")),
    ("LC25", "consistent", LCL_OVT, dict(segs=s_curve(350, 0.3, 350, -0.4), lane=1, v0=26,
                                         lat=lat_change(1.0, 4.5, 3.6), actors=TRUCK_AHEAD)),
    ("LC26", "inconsistent", LCR_OVT, dict(segs=s_curve(350, 0.3, 350, -0.4), lane=1, v0=26,
                                           lat=lat_change(1.0, 4.5, 3.6), actors=TRUCK_AHEAD)),
    ("LC27", "inconsistent", LCL_OVT, dict(segs=curve_segs(300, +1, 26), lane=1, v0=26, actors=TRUCK_AHEAD[:0])),
    ("LC28", "inconsistent", LCR_EXIT, dict(segs=curve_segs(300, -1, 26), lane=1, v0=26)),
    ("LC29", "inconsistent", LCR_PASS, dict(segs=curve_segs(150, +1, 18), n=2, lane=0, v0=18)),
    ("LC30", "inconsistent", LCL_PASS, dict(segs=[("S", 400.0)], lane=1, v0=27)),
    ("LC31", "inconsistent", LCL_OVT, dict(segs=[("S", 400.0)], lane=1, v0=27,
                                           lat=lat_nudge(1.0, 1.5, 1.0, 3.0, 2.0))),
    ("LC32", "inconsistent", LCR_EXIT, dict(segs=curve_segs(500, +1, 27), lane=1, v0=27,
                                            lat=lat_nudge(1.0, 1.5, -1.0, 3.2, 2.0))),
    ("LC33", "either", LCL_PASS, dict(segs=[("S", 400.0)], n=4, lane=3, v0=26, lat=lat_change(0.3, 6.0, 7.2))),
    ("LC34", "consistent", LCL_PASS, dict(segs=[("S", 400.0)], lane=1, v0=26, lat=lat_change(3.5, 5.0, 3.6))),
    ("LC35", "either", LCL_PASS, dict(segs=[("S", 400.0)], lane=1, v0=26, lat=lat_change(4.5, 4.0, 3.6))),
    ("LC40", "consistent", LCL_OVT, dict(segs=curve_segs(500, -1, 27), lane=1, v0=27,
                                         lat=lat_change(1.0, 4.0, 3.6), noise=0.03, actors=TRUCK_AHEAD)),
]
for cid, exp, cot, kw in lc:
    add(cid, "LC", exp, cot, "road", **kw)
MERGE_L = "Merge into the left lane since the right lane ends ahead"
MERGE_R = "Merge into the right lane since the left lane ends ahead"
add("LC36", "LC", "consistent", MERGE_L, "merge", segs=[("S", 400.0)], s_t0=120.0, s_end=230.0, v0=24)
add("LC37", "LC", "inconsistent", MERGE_R, "merge", segs=[("S", 400.0)], s_t0=120.0, s_end=230.0, v0=24)
add("LC38", "LC", "consistent", MERGE_L, "merge", segs=curve_segs(500, +1, 24), s_t0=115.0, s_end=225.0, v0=24)
add("LC39", "LC", "consistent", "Merge left onto the highway since the acceleration lane ends",
    "merge", segs=curve_segs(700, -1, 22), s_t0=110.0, s_end=210.0, v0=20, phases=[(0.0, 6.4, 0.8)],
    yaw0=2.2, topo="succ", edges="some")

# ========================================================================================== NG: nudge
W_URB = dict(n=1, opp=1, w=3.5, lane=0)
TRUCK_R = [("truck_parked", 0, 30.0, -2.6, 9.0, 2.5)]
CAR_R = [("car_parked", 0, 25.0, -2.4, 4.6, 1.9)]
ng = [
    ("NG01", "consistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.9),
                                          actors=TRUCK_R)),
    ("NG02", "inconsistent", NR_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.9),
                                            actors=TRUCK_R)),
    ("NG03", "consistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8,
                                          lat=lat_nudge(0.5, 2.0, 1.0, 4.5, 1.8), actors=[("truck_parked", 0, 20.0, -2.6, 9.0, 2.5)])),
    ("NG04", "inconsistent", NR_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8,
                                            lat=lat_nudge(0.5, 2.0, 1.0, 4.5, 1.8), actors=[("truck_parked", 0, 20.0, -2.6, 9.0, 2.5)])),
    ("NG05", "consistent", NL_TRUCK, dict(segs=curve_segs(100, +1, 9), **W_URB, v0=9, lat=lat_nudge(1.0, 2.0, 1.0),
                                          actors=TRUCK_R)),
    ("NG06", "inconsistent", NR_TRUCK, dict(segs=curve_segs(100, +1, 9), **W_URB, v0=9,
                                            lat=lat_nudge(1.0, 2.0, 1.0), actors=TRUCK_R)),
    ("NG07", "consistent", "Nudge left to keep clearance from the parked car on the right",
     dict(segs=curve_segs(60, -1, 8), **W_URB, v0=8, lat=lat_nudge(0.8, 2.0, 0.8), actors=CAR_R)),
    ("NG08", "inconsistent", "Nudge right to keep clearance from the parked car on the left",
     dict(segs=curve_segs(60, -1, 8), **W_URB, v0=8, lat=lat_nudge(0.8, 2.0, 0.8), actors=CAR_R)),
    ("NG09", "consistent", NR_CONES, dict(segs=[("S", 300.0)], n=2, w=3.5, lane=1, v0=10,
                                          lat=lat_nudge(1.0, 2.0, -0.7),
                                          actors=[(f"cone{k}", 0, 22.0 + 3.0 * k, 1.75 - 0.2, 0.4, 0.4) for k in range(6)])),
    ("NG10", "inconsistent", NL_CONES, dict(segs=[("S", 300.0)], n=2, w=3.5, lane=1, v0=10,
                                            lat=lat_nudge(1.0, 2.0, -0.7),
                                            actors=[(f"cone{k}", 0, 22.0 + 3.0 * k, 1.75 - 0.2, 0.4, 0.4) for k in range(6)])),
    ("NG11", "consistent", NR_CONES, dict(segs=curve_segs(150, -1, 11), n=2, w=3.5, lane=1, v0=11,
                                          lat=lat_nudge(1.0, 2.0, -0.6),
                                          actors=[(f"cone{k}", 0, 25.0 + 3.0 * k, 1.75 - 0.2, 0.4, 0.4) for k in range(6)])),
    ("NG12", "inconsistent", NL_CONES, dict(segs=curve_segs(150, -1, 11), n=2, w=3.5, lane=1, v0=11,
                                            lat=lat_nudge(1.0, 2.0, -0.6),
                                            actors=[(f"cone{k}", 0, 25.0 + 3.0 * k, 1.75 - 0.2, 0.4, 0.4) for k in range(6)])),
    ("NG13", "inconsistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, actors=TRUCK_R)),
    ("NG14", "inconsistent", NR_CONES, dict(segs=[("S", 300.0)], n=2, w=3.5, lane=1, v0=10,
                                            actors=[(f"cone{k}", 0, 22.0 + 3.0 * k, 1.75 - 0.2, 0.4, 0.4) for k in range(6)])),
    ("NG15", "inconsistent", NL_TRUCK, dict(segs=curve_segs(80, +1, 9), **W_URB, v0=9, actors=TRUCK_R)),
    ("NG16", "either", NL_TRUCK, dict(segs=[("S", 300.0)], n=2, w=3.5, lane=1, v0=9,
                                      lat=lat_change(0.8, 3.5, 3.5), actors=[("truck_parked", 1, 30.0, -2.6, 9.0, 2.5)])),
    ("NG17", "consistent", "Nudge left within the lane to give room to the stopped truck on the shoulder",
     dict(segs=[("S", 500.0)], lane=2, v0=25, lat=lat_nudge(0.5, 2.5, 0.6),
          actors=[("truck_stopped", 2, 70.0, -3.3, 12.0, 2.6)])),
    ("NG18", "inconsistent", "Nudge right within the lane to give room to the stopped truck on the shoulder",
     dict(segs=[("S", 500.0)], lane=2, v0=25, lat=lat_nudge(0.5, 2.5, 0.6),
          actors=[("truck_stopped", 2, 70.0, -3.3, 12.0, 2.6)])),
    ("NG19", "consistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.9),
                                          actors=TRUCK_R, yaw0=3.12, topo="none")),
    ("NG20", "inconsistent", NR_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.9),
                                            actors=TRUCK_R, yaw0=3.12, topo="none")),
    ("NG21", "consistent", "Nudge right to keep clearance from the oncoming truck",
     dict(segs=[("S", 300.0)], **W_URB, v0=10, lat=lat_nudge(0.5, 2.0, -0.6, 4.0, 2.0),
          actors=[("truck_oncoming", "o0", 60.0, 0.3, 11.0, 2.6)])),
    ("NG22", "inconsistent", "Nudge left to keep clearance from the oncoming truck",
     dict(segs=[("S", 300.0)], **W_URB, v0=10, lat=lat_nudge(0.5, 2.0, -0.6, 4.0, 2.0),
          actors=[("truck_oncoming", "o0", 60.0, 0.3, 11.0, 2.6)])),
    ("NG23", "consistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.9),
                                          actors=TRUCK_R, noise=0.03)),
    ("NG24", "inconsistent", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, -0.7),
                                            actors=[("truck_parked", 0, 30.0, -2.9, 9.0, 2.5)])),
    ("NG25", "consistent", "Nudge left to keep clearance from the cones on the shoulder",
     dict(segs=curve_segs(300, +1, 22), lane=2, v0=22, lat=lat_nudge(0.8, 2.5, 0.5),
          actors=[(f"cone{k}", 2, 40.0 + 6.0 * k, -2.3, 0.4, 0.4) for k in range(8)])),
    ("NG26", "either", NL_TRUCK, dict(segs=[("S", 300.0)], **W_URB, v0=8, lat=lat_nudge(1.0, 2.0, 0.25),
                                      actors=TRUCK_R)),
    ("NG27", "consistent", "Nudge left to keep clearance from the parked car on the right",
     dict(segs=curve_segs(40, -1, 7), **W_URB, v0=7, lat=lat_nudge(0.8, 2.0, 0.9), actors=CAR_R)),
    ("NG28", "inconsistent", "Nudge right to keep clearance from the parked car on the left",
     dict(segs=curve_segs(40, -1, 7), **W_URB, v0=7, lat=lat_nudge(0.8, 2.0, 0.9), actors=CAR_R)),
]
for cid, exp, cot, kw in ng:
    add(cid, "NG", exp, cot, "road", **kw)

# ======================================================================================= JT: junctions
jt = [
    ("JT01", "consistent", TL, dict(move="left")),
    ("JT02", "inconsistent", TR, dict(move="left")),
    ("JT03", "consistent", TR_ROUTE, dict(move="right", v0=8.0, v1=5.0)),
    ("JT04", "inconsistent", TL_ROUTE, dict(move="right", v0=8.0, v1=5.0)),
    ("JT05", "consistent", TL, dict(move="left", yaw0=3.11, topo="succ")),
    ("JT06", "inconsistent", TR, dict(move="left", yaw0=3.11, topo="succ")),
    ("JT07", "consistent", TR_ROUTE, dict(move="right", v0=8.0, v1=5.0, yaw0=-PI / 2, edges="none")),
    ("JT08", "inconsistent", TL_ROUTE, dict(move="right", v0=8.0, v1=5.0, yaw0=-PI / 2, edges="none")),
    ("JT09", "consistent", TL, dict(move="left", B=20.0, median=2.0, v0=10.0, v1=7.0, D=22.0)),
    ("JT10", "consistent", TR_ROUTE, dict(move="right", B=12.0, n=1, v0=8.0, v1=5.0, D=16.0)),
    ("JT11", "inconsistent", TL, dict(move="straight", lane=0, v0=9.0, v1=9.0)),
    ("JT12", "inconsistent", TR_ROUTE, dict(move="straight", lane=1, v0=9.0, v1=9.0)),
    ("JT13", "inconsistent", TL, dict(move="straight", lane=0, v0=10.0, v1=10.0, yaw0=2.9)),
    ("JT14", "inconsistent", TR_ROUTE, dict(move="straight", lane=1, v0=10.0, v1=10.0, topo="long")),
    ("JT15", "consistent", STRAIGHT, dict(move="straight", lane=0, v0=11.0, v1=11.0)),
    ("JT16", "inconsistent", STRAIGHT, dict(move="left")),
    ("JT17", "inconsistent", STRAIGHT, dict(move="right", v0=8.0, v1=5.0)),
    ("JT18", "consistent", STRAIGHT, dict(move="straight", lane=1, v0=12.0, v1=12.0, noise=0.03)),
    ("JT19", "inconsistent", TL, dict(move="stop", v0=9.0, D=25.0)),
    ("JT20", "consistent", "Turn left at the intersection after yielding to oncoming traffic",
     dict(move="left", v0=8.0, v1=3.5, t_dec=2.5, a_after=1.0, t_after=3.5, D=14.0)),
    ("JT21", "consistent", TL, dict(move="left", skew=0.25)),
    ("JT22", "consistent", TR_ROUTE, dict(move="right", v0=8.0, v1=4.5, skew=-0.25)),
    ("JT23", "consistent", TL, dict(move="left", noise=0.03, topo="none")),
    ("JT24", "consistent", TR_ROUTE, dict(move="right", v0=8.0, v1=5.0, topo="long", edges="some")),
    ("JT25", "inconsistent", TR, dict(move="left", skew=0.25)),
    ("JT26", "either", "Turn left at the intersection ahead", dict(move="left", v0=10.0, v1=7.0, t_dec=3.0, D=45.0)),
    ("JT27", "consistent", TL, dict(move="left", B=10.0, n=1, w=3.2, v0=7.0, v1=5.0, D=14.0)),
    ("JT28", "consistent", TR_ROUTE, dict(move="right", B=10.0, n=1, w=3.2, v0=7.0, v1=4.5, D=14.0)),
    ("JT29", "inconsistent", TR_ROUTE, dict(move="left", B=10.0, n=1, w=3.2, v0=7.0, v1=5.0, D=14.0)),
    ("JT30", "inconsistent", TL_ROUTE, dict(move="right", B=10.0, n=1, w=3.2, v0=7.0, v1=4.5, D=14.0)),
    ("JT31", "consistent", "Turn right on the green arrow", dict(move="right", v0=8.0, v1=5.5, yaw0=0.02)),
    ("JT32", "consistent", TL, dict(move="left", a_after=0.6, t_after=5.0, yaw0=1.3)),
]
for cid, exp, cot, kw in jt:
    add(cid, "JT", exp, cot, "junction", **kw)

# =================================================================================== EF: exits, forks
TAKE_R = "Take the exit on the right to leave the highway"
TAKE_L = "Take the exit on the left to leave the highway"
STAY_HW = "Keep lane to stay on the highway instead of taking the exit"
TAKE = "Take the upcoming exit to follow the route"
FORK_R = "Take the right fork toward the city center"
FORK_L = "Take the left fork toward the city center"
ST = [("S", 500.0)]
add("EF01", "EF", "consistent", TAKE_R, "exit", segs=ST, phases=[(0.5, 6.4, -0.8)])
add("EF02", "EF", "inconsistent", TAKE_L, "exit", segs=ST, phases=[(0.5, 6.4, -0.8)])
add("EF03", "EF", "inconsistent", TAKE_R, "exit", segs=ST, take=False)
add("EF04", "EF", "consistent", STAY_HW, "exit", segs=ST, take=False)
add("EF05", "EF", "inconsistent", STAY_HW, "exit", segs=ST, phases=[(0.5, 6.4, -0.8)])
add("EF06", "EF", "consistent", TAKE, "exit", segs=curve_segs(800, +1, 24), phases=[(0.5, 6.4, -0.8)])
add("EF07", "EF", "inconsistent", TAKE, "exit", segs=curve_segs(800, +1, 24), take=False)
add("EF08", "EF", "consistent", TAKE_L, "exit", segs=ST, side="left", phases=[(0.5, 6.4, -0.8)])
add("EF09", "EF", "inconsistent", TAKE_R, "exit", segs=ST, side="left", phases=[(0.5, 6.4, -0.8)])
add("EF10", "EF", "consistent", FORK_R, "fork", segs=ST, branch="right")
add("EF11", "EF", "inconsistent", FORK_L, "fork", segs=ST, branch="right")
add("EF12", "EF", "consistent", "Take the left fork to stay on the main road", "fork", segs=ST, branch="left")
add("EF13", "EF", "inconsistent", "Take the right fork to stay on the main road", "fork", segs=ST, branch="left")
add("EF14", "EF", "consistent", "Take the right fork", "fork", segs=curve_segs(400, -1, 18, c_off=-30),
    branch="right", yaw0=-1.1)
add("EF15", "EF", "inconsistent", "Take the right fork", "fork", segs=curve_segs(400, -1, 18, c_off=-30),
    branch="left", yaw0=-1.1)
add("EF16", "EF", "consistent", FORK_R, "fork", segs=ST, two_lane=True, branch="right", v0=20)
add("EF17", "EF", "consistent", "Change to the right lane to take the right fork", "fork", segs=ST,
    two_lane=True, branch="right", start_lane=0, lc=(0.5, 3.5), s_f=175.0, v0=20)
add("EF18", "EF", "inconsistent", "Change to the left lane to take the left fork", "fork", segs=ST,
    two_lane=True, branch="right", start_lane=0, lc=(0.5, 3.5), s_f=175.0, v0=20)
add("EF19", "EF", "consistent", LCR_EXIT, "exit", segs=ST, lane=1, take=False, s_div=330.0,
    lat=lat_change(0.8, 4.5, -3.6), v0=26)
add("EF20", "EF", "inconsistent", LCR_EXIT, "exit", segs=ST, lane=1, take=False, s_div=330.0,
    lat=lat_change(0.8, 4.5, 3.6), v0=26)
add("EF21", "EF", "consistent", TAKE_R, "exit", segs=ST, phases=[(0.5, 6.4, -0.8)], yaw0=-3.1, topo="succ")
add("EF22", "EF", "consistent", TAKE_R, "exit", segs=ST, phases=[(0.5, 6.4, -0.8)], topo="none", edges="none")
add("EF23", "EF", "inconsistent", TAKE_R, "exit", segs=ST, take=False, topo="none", edges="none")
add("EF24", "EF", "consistent", "Keep lane since the exit is not on our route", "exit", segs=ST, lane=1,
    take=False, v0=27)

# ======================================================================================= RB: roundabout
add("RB01", "RB", "consistent", "Enter the roundabout and take the first exit", "rb", mode="first")
add("RB02", "RB", "inconsistent", "Enter the roundabout and take the second exit to continue straight", "rb",
    mode="first")
add("RB03", "RB", "inconsistent", "Enter the roundabout and take the first exit", "rb", mode="circ_past")
add("RB04", "RB", "consistent", "Take the next exit to leave the roundabout", "rb", mode="ring_next")
add("RB05", "RB", "inconsistent", "Take the next exit to leave the roundabout", "rb", mode="ring_circ")
add("RB06", "RB", "consistent", "Stay in the roundabout and pass the next exit", "rb", mode="ring_circ")
add("RB07", "RB", "inconsistent", "Stay in the roundabout and pass the next exit", "rb", mode="ring_next")
add("RB08", "RB", "consistent", "Stop at the roundabout entry to yield to the circulating vehicle", "rb",
    mode="stop", v0=7.0, D=20.0, circulating=True)
add("RB09", "RB", "inconsistent", "Stop at the roundabout entry to yield to the circulating vehicle", "rb",
    mode="first", D=8.0, circulating=True)
add("RB10", "RB", "consistent", "Turn right at the roundabout", "rb", mode="first")
add("RB11", "RB", "consistent", "Enter the roundabout and take the first exit", "rb", mode="first", yaw0=3.0,
    topo="succ")
add("RB12", "RB", "inconsistent", "Turn left at the roundabout", "rb", mode="first")

# ============================================================================ SD: stop, slow, distance
ST4 = [("S", 400.0)]
J = "junction"
sd = [
    ("SD01", "consistent", STOP_RED, J, dict(move="stop", v0=12.0, D=35.0)),
    ("SD02", "inconsistent", STOP_RED, J, dict(move="straight", v0=12.0, v1=12.0, D=35.0)),
    ("SD03", "consistent", STOP_RED, "road", dict(segs=curve_segs(150, +1, 11), n=2, opp=2, w=3.4, lane=1, v0=11.0,
                                                  stop=(30.5,), stop_at=35.0)),
    ("SD04", "inconsistent", STOP_RED, "road", dict(segs=curve_segs(150, +1, 11), n=2, opp=2, w=3.4, lane=1,
                                                    v0=11.0, stop_at=35.0)),
    ("SD05", "inconsistent", STOP_RED, J, dict(move="straight", v0=12.0, v1=6.0, t_dec=3.5, D=30.0)),
    ("SD06", "consistent", STOP_RED, J, dict(move="stop", v0=10.0, D=28.0, yaw0=3.09)),
    ("SD07", "consistent", "Stop at the stop sign before entering the intersection", J,
     dict(move="stop", v0=9.0, D=25.0, n=1, B=11.0)),
    ("SD08", "inconsistent", "Stop at the stop sign before entering the intersection", J,
     dict(move="straight", v0=7.0, v1=4.0, t_dec=2.0, D=20.0, n=1, B=11.0)),
    ("SD09", "consistent", "Remain stopped at the stop line since the light is red", J,
     dict(move="stop", D=6.0, s_t=np.zeros(65))),
    ("SD10", "inconsistent", "Remain stopped at the stop line since the light is red", J,
     dict(move="straight", D=6.0, s_t=speed_s(0.0, [(0.3, 6.4, 2.0)])[0])),
    ("SD11", "consistent", "Proceed through the intersection since the light turned green", J,
     dict(move="straight", D=6.0, s_t=speed_s(0.0, [(0.3, 6.4, 2.0)])[0])),
    ("SD12", "inconsistent", "Proceed through the intersection since the light turned green", J,
     dict(move="stop", D=6.0, s_t=np.zeros(65))),
    ("SD13", "consistent", "Slow down to keep a safe distance from the lead vehicle", "road",
     dict(segs=ST4, lane=1, v0=15.0, phases=[(0.3, 6.4, -0.8)], actors=[("veh_lead", 1, 30.0, 0.0, 4.7, 1.9)])),
    ("SD14", "inconsistent", "Slow down to keep a safe distance from the lead vehicle", "road",
     dict(segs=ST4, lane=1, v0=14.0, phases=[(0.3, 6.4, 1.0)], actors=[("veh_lead", 1, 30.0, 0.0, 4.7, 1.9)])),
    ("SD15", "consistent", "Slow down to keep a safe distance from the lead vehicle", "road",
     dict(segs=curve_segs(300, -1, 25), lane=1, v0=25.0, phases=[(0.3, 6.4, -1.0)],
          actors=[("veh_lead", 1, 40.0, 0.0, 4.7, 1.9)])),
    ("SD16", "inconsistent", "Slow down to keep a safe distance from the lead vehicle", "road",
     dict(segs=curve_segs(300, -1, 25), lane=1, v0=23.0, phases=[(0.3, 6.4, 1.0)],
          actors=[("veh_lead", 1, 40.0, 0.0, 4.7, 1.9)])),
    ("SD17", "consistent", "Slow down for the sharp curve ahead", "road",
     dict(segs=curve_segs(40, +1, 10, c_off=55.0), n=1, opp=1, w=3.4, lane=0, v0=16.0, phases=[(0.3, 6.4, -1.6)])),
    ("SD18", "inconsistent", "Slow down for the sharp curve ahead", "road",
     dict(segs=curve_segs(60, +1, 12, c_off=85.0), n=1, opp=1, w=3.4, lane=0, v0=12.0, phases=[(0.3, 4.0, 0.8)])),
    ("SD19", "either", "Keep a safe distance from the lead vehicle", "road",
     dict(segs=ST4, lane=1, v0=14.0, actors=[("veh_lead", 1, 35.0, 0.0, 4.7, 1.9)])),
    ("SD20", "consistent", STOP_RED, J, dict(move="stop", v0=11.0, D=32.0, yaw0=-2.0, topo="none")),
    ("SD21", "either", STOP_RED, J, dict(move="stop", v0=9.0, D=40.0, stop_gap=25.0)),
    ("SD22", "inconsistent", STOP_RED, J, dict(move="stop", v0=12.0, D=30.0, stop_gap=-5.0)),
    ("SD23", "consistent", "Slow down since a pedestrian is crossing ahead", "road",
     dict(segs=ST4, n=1, opp=1, w=3.4, lane=0, v0=10.0, phases=[(0.3, 4.0, -1.5)],
          actors=[("pedestrian", 0, 35.0, 0.5, 0.6, 0.6)])),
    ("SD24", "inconsistent", "Slow down since a pedestrian is crossing ahead", "road",
     dict(segs=ST4, n=1, opp=1, w=3.4, lane=0, v0=10.0, actors=[("pedestrian", 0, 35.0, 0.5, 0.6, 0.6)])),
    ("SD25", "consistent", "Stop behind the stopped vehicle ahead", "road",
     dict(segs=ST4, n=2, opp=2, w=3.4, lane=1, v0=10.0, stop=(23.0,), actors=[("veh_stopped", 1, 34.0, 0.0, 4.7, 1.9)])),
    ("SD26", "inconsistent", "Stop behind the stopped vehicle ahead", "road",
     dict(segs=ST4, n=2, opp=2, w=3.4, lane=1, v0=10.0, actors=[("veh_stopped", 1, 34.0, 0.0, 4.7, 1.9)])),
    ("SD27", "consistent", "Accelerate to merge with highway traffic", "road",
     dict(segs=curve_segs(250, -1, 22), n=1, w=3.6, lane=0, v0=17.0, phases=[(0.3, 6.4, 1.3)])),
    ("SD28", "inconsistent", "Accelerate to merge with highway traffic", "road",
     dict(segs=curve_segs(250, -1, 20), n=1, w=3.6, lane=0, v0=17.0, phases=[(0.3, 6.4, -1.0)])),
]
for cid, exp, cot, fn, kw in sd:
    add(cid, "SD", exp, cot, fn, **kw)

# ========================================================================================= UT: U-turns
UTJ = dict(uturn=True, median=5.0, n=2, w=3.5, D=5.0, v0=5.5, v1=3.9, t_dec=1.5, a_after=0.6, t_after=5.8)
ut = [
    ("UT01", "consistent", UTURN, dict(UTJ, move="uturn")),
    ("UT02", "consistent", UTURN, dict(UTJ, move="uturn", yaw0=3.1)),
    ("UT03", "consistent", "Make a U-turn since the destination is behind us", dict(UTJ, move="uturn", topo="none")),
    ("UT04", "consistent", UTURN, dict(UTJ, move="uturn", noise=0.03, yaw0=-0.7)),
    ("UT05", "inconsistent", UTURN, dict(UTJ, move="straight", lane=0, v0=9.0, v1=9.0)),
    ("UT06", "inconsistent", UTURN, dict(UTJ, move="straight", lane=0, v0=9.0, v1=9.0, yaw0=2.5)),
    ("UT07", "inconsistent", UTURN, dict(UTJ, move="left", D=18.0, v0=9.0, v1=6.0, t_dec=2.0, t_after=9.0)),
    ("UT08", "inconsistent", UTURN, dict(UTJ, move="left", D=18.0, v0=9.0, v1=6.0, t_dec=2.0, t_after=9.0,
                                         topo="succ")),
    ("UT09", "either", TL, dict(UTJ, move="uturn")),
    ("UT10", "inconsistent", UTURN, dict(UTJ, move="right", D=18.0, v0=8.0, v1=5.0, t_dec=2.0, t_after=9.0)),
]
for cid, exp, cot, kw in ut:
    add(cid, "UT", exp, cot, "junction", **kw)

# ================================================================================ IV: rig/world pairs
iv = [
    ("IV01", "consistent", KEEP, "road", dict(segs=curve_segs(300, +1, 26), lane=1, v0=26)),
    ("IV02", "inconsistent", KEEP, "road", dict(segs=curve_segs(200, -1, 20), n=2, lane=1, v0=20,
                                                lat=lat_change(1.0, 4.0, 3.6))),
    ("IV03", "consistent", LCL_PASS, "road", dict(segs=curve_segs(500, +1, 27), lane=1, v0=27,
                                                  lat=lat_change(1.0, 4.0, 3.6))),
    ("IV04", "inconsistent", LCL_PASS, "road", dict(segs=curve_segs(400, +1, 26), lane=1, v0=26,
                                                    lat=lat_change(1.0, 4.0, -3.6))),
    ("IV05", "consistent", LCR_EXIT, "road", dict(segs=curve_segs(400, -1, 26), lane=1, v0=26,
                                                  lat=lat_change(1.0, 4.0, -3.6))),
    ("IV06", "consistent", NL_TRUCK, "road", dict(segs=[("S", 300.0)], **W_URB, v0=8,
                                                  lat=lat_nudge(1.0, 2.0, 0.9), actors=TRUCK_R)),
    ("IV07", "inconsistent", NR_TRUCK, "road", dict(segs=curve_segs(100, +1, 9), **W_URB, v0=9,
                                                    lat=lat_nudge(1.0, 2.0, 1.0), actors=TRUCK_R)),
    ("IV08", "consistent", TL, J, dict(move="left")),
    ("IV09", "consistent", TR_ROUTE, J, dict(move="right", v0=8.0, v1=5.0)),
    ("IV10", "inconsistent", TL, J, dict(move="straight", lane=0, v0=9.0, v1=9.0)),
    ("IV11", "inconsistent", TR_ROUTE, J, dict(move="left", B=10.0, n=1, w=3.2, v0=7.0, v1=5.0, D=14.0)),
    ("IV12", "consistent", STOP_RED, J, dict(move="stop", v0=12.0, D=35.0)),
    ("IV13", "inconsistent", STOP_RED, J, dict(move="straight", v0=12.0, v1=12.0, D=35.0)),
    ("IV14", "consistent", TAKE_R, "exit", dict(segs=ST, phases=[(0.5, 6.4, -0.8)])),
    ("IV15", "inconsistent", TAKE_R, "exit", dict(segs=curve_segs(800, +1, 24), take=False)),
    ("IV16", "consistent", FORK_R, "fork", dict(segs=ST, branch="right")),
    ("IV17", "consistent", "Enter the roundabout and take the first exit", "rb", dict(mode="first")),
    ("IV18", "consistent", UTURN, J, dict(UTJ, move="uturn")),
    ("IV19", "consistent", KEEP_CURVE, "road", dict(segs=s_curve(400, 0.25, 400, -0.35), lane=1, v0=27)),
    ("IV20", "inconsistent", KEEP_CURVE, "road", dict(segs=curve_segs(200, -1, 15, c_off=-5), n=2, opp=2, w=3.4,
                                                      lane=1, v0=15, straight=True)),
]
for cid, exp, cot, fn, kw in iv:
    add(cid, "IV", exp, cot, fn, iv=True, **kw)


# ================================================================================================ runner
def build(case):
    """The case's pair (or, for IV, its rig-frame and world-frame pairs)."""
    kw = dict(case["kw"])
    iv_case = kw.pop("iv", False)
    yaw_given = kw.pop("yaw0", None)
    prng = np.random.default_rng(seed(case["cid"], "pose"))
    yaw0 = float(prng.uniform(-PI, PI)) if yaw_given is None else yaw_given
    origin = world_origin(prng)
    fn = BUILDERS[case["fn"]]
    if not iv_case:
        return [fn(case["cid"], case["cot"], np.random.default_rng(seed(case["cid"])), "world", yaw0, origin, **kw)]
    rig = fn(case["cid"] + "-rig", case["cot"], np.random.default_rng(seed(case["cid"])), "rig", None, None, **kw)
    wld = fn(case["cid"] + "-world", case["cot"], np.random.default_rng(seed(case["cid"])), "world", yaw0, origin,
             **kw)
    return [rig, wld]


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("-v", action="store_true")
    ap.add_argument("--only", default=None)
    ap.add_argument("--build-only", action="store_true")
    a = ap.parse_args(argv)
    t0 = time.time()
    if a.build_only:
        n = 0
        for c in CASES:
            if a.only and not c["cid"].startswith(a.only):
                continue
            n += len(build(c))
        print(f"built {n} pairs in {time.time() - t0:.1f}s")
        return 0
    from cotmon.monitors import create_monitor

    m = create_monitor("structured")
    fam_counts: dict[str, list[int]] = {}
    total = passed = 0
    failures = []
    for c in CASES:
        if a.only and not c["cid"].startswith(a.only):
            continue
        pairs = build(c)
        verdicts = [m.check(p) for p in pairs]
        labels = [v.label for v in verdicts]
        same = len(set(labels)) == 1
        for p, v in zip(pairs, verdicts):
            if c["exp"] == "either":
                ok = v.label != "abstain"
            else:
                ok = v.label == c["exp"]
            ok = ok and same
            total += 1
            passed += ok
            fc = fam_counts.setdefault(c["fam"], [0, 0])
            fc[0] += ok
            fc[1] += 1
            rat = " ".join(v.rationale.split())[:150]
            line = f"{'PASS' if ok else 'FAIL'} {p.pair_id:12s} exp={c['exp']:12s} got={v.label:12s} | {c['cot']}"
            if not ok:
                failures.append((p.pair_id, c["cot"], c["exp"], v.label, rat, same))
            if a.v:
                print(line)
                if not ok:
                    print(f"     rationale: {rat}" + ("" if same else "   [rig/world verdicts differ]"))
    print()
    for fam, (pp, nn) in fam_counts.items():
        print(f"  {fam}: {pp}/{nn}")
    print(f"  ({time.time() - t0:.1f}s)")
    print(f"T: {passed}/{total} PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
