"""Map-scene probes of cotmon's structured monitor.

Every case builds a synthetic world-frame scene (artifact style: lane centre + index-aligned edges, no
topology, lanes cut into segments), a 65-pose 10 Hz plan, and a CoT; the expected label is fixed from
driving semantics before running. Run: .venv/bin/python scripts/probes/map_scenes.py [-v] [name...]
"""

from __future__ import annotations

import math
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from map_scene_lib import (
    SceneBuilder,
    along_path,
    arc,
    arclength,
    bump,
    chain,
    const,
    end_heading,
    offset_polyline,
    plan_along,
    ramp,
    shift,
    smoothstep,
    straight,
)

from cotmon.monitors import create_monitor
from cotmon.schema import Lane

MON = create_monitor("structured")

KEEP = "Keep lane since the lane is clear ahead."
DIST = "Keep distance to the lead vehicle since it is moving slowly ahead."
NUDGE_L = "Nudge left due to the parked vehicle on the right."
NUDGE_R = "Nudge right due to the cyclist on the left."
LC_L = "Lane change to the left due to slower traffic ahead."
LC_R = "Lane change to the right due to slower traffic ahead."
LC_L2 = "Change lanes to the left twice to reach the exit lane."
TURN_L = "Turn left at the intersection since the light is green."
TURN_R = "Turn right at the intersection since the light is green."
STRAIGHT = "Go straight through the intersection since the light is green."
MERGE_L = "Merge into the left lane since the right lane ends ahead."
FORK_R = "Take the right fork to follow the route."
FORK_L = "Take the left fork to stay on the highway."


@dataclass
class Case:
    name: str
    expected: str
    build: object  # () -> Pair
    note: str = ""
    want_lane: bool = True  # a clean, well-mapped road: the map lane should be the lateral reference
    also_ok: tuple = ()


CASES: list[Case] = []


def case(name, expected, note="", want_lane=True, also_ok=()):
    def deco(fn):
        CASES.append(Case(name, expected, fn, note, want_lane, also_ok))
        return fn
    return deco


# ---------------------------------------------------------------- scenes

def straight_ref(length=300.0, back=120.0):
    return straight((-back, 0.0), 0.0, length, 1.0)


def road(n_lanes_left=1, n_lanes_right=1, w=3.6, cuts=(47.0, 118.5, 126.0, 190.0, 233.0), origin=(3517.3, -1208.6),
         yaw=2.31, ref=None):
    """Straight (or given-reference) multi-lane one-way road; ego lane at offset 0, s0=120 on ref."""
    sb = SceneBuilder(origin=origin, yaw=yaw)
    ref = straight_ref() if ref is None else ref
    offs = [k * w for k in range(-n_lanes_right, n_lanes_left + 1)]
    # varied segment cuts per lane (shifted), as real maps are broken at different places
    cuts_by = {k: [c + 7.0 * ((k * 3) % 5) for c in cuts] for k in range(len(offs))}
    sb.add_road("L", ref, offs, w, cuts_by)
    return sb, ref


S0 = 120.0  # ego arc length on straight_ref


def curve_ref(radius, left=True, pre=40.0, arc_len=300.0):
    """Straight pre-run then a long arc; ego at s=S0 (inside the arc when pre < S0)."""
    a = straight((-pre, 0.0), 0.0, pre)
    turn = (arc_len / radius) * (1 if left else -1)
    b = arc((0.0, 0.0), 0.0, radius, turn)
    return chain(a, b)


# ---------------------------------------------------------------- A. straight multi-lane roads

@case("A01_keep_center", "consistent")
def _():
    sb, ref = road()
    return sb.pair("A01", KEEP, plan_along(ref, S0, const(15.0), const(0.0)))


@case("A02_keep_start_right_0.5_w3.4", "consistent")
def _():
    sb, ref = road(w=3.4, origin=(-812.0, 4410.2), yaw=-0.77)
    return sb.pair("A02", KEEP, plan_along(ref, S0, const(20.0), const(-0.5)))


@case("A03_keep_start_left_0.6_recentre", "consistent", "starts 0.6 m left, drifts back to centre")
def _():
    sb, ref = road(w=3.5, yaw=1.2)
    return sb.pair("A03", KEEP, plan_along(ref, S0, const(12.0), shift(-0.6, 0.5, 4.0, base=0.6)))


@case("A04_keep_but_lc_left", "inconsistent")
def _():
    sb, ref = road()
    return sb.pair("A04", KEEP, plan_along(ref, S0, const(15.0), shift(3.6, 1.0, 5.0)))


@case("A05_nudge_left_0.8_back", "consistent")
def _():
    sb, ref = road(yaw=-2.9)
    return sb.pair("A05", NUDGE_L, plan_along(ref, S0, const(8.0), bump(0.8, 0.5, 2.0, 4.0, 5.5)))


@case("A06_nudge_left_0.6_held", "consistent")
def _():
    sb, ref = road(w=3.2)
    return sb.pair("A06", NUDGE_L, plan_along(ref, S0, const(10.0), shift(0.6, 0.5, 2.5)))


@case("A07_nudge_left_cot_plan_right", "inconsistent")
def _():
    sb, ref = road()
    return sb.pair("A07", NUDGE_L, plan_along(ref, S0, const(10.0), shift(-0.7, 0.5, 2.5)))


@case("A08_nudge_right_1.0_back", "consistent")
def _():
    sb, ref = road(w=3.8, yaw=0.3)
    return sb.pair("A08", NUDGE_R, plan_along(ref, S0, const(7.0), bump(-1.0, 0.5, 2.0, 4.0, 6.0)))


@case("A09_nudge_right_0.4_held_start_left", "consistent", "starts 0.4 m left, nudges 0.4 m right")
def _():
    sb, ref = road(w=3.6)
    return sb.pair("A09", NUDGE_R, plan_along(ref, S0, const(9.0), shift(-0.4, 0.5, 2.0, base=0.4)))


@case("A10_lc_right_done_w3.5", "consistent")
def _():
    sb, ref = road(w=3.5, yaw=-1.9)
    return sb.pair("A10", LC_R, plan_along(ref, S0, const(12.0), shift(-3.5, 1.0, 5.0)))


@case("A11_lc_left_half_at_horizon", "consistent", "lane change left ~55% done at 6.4 s")
def _():
    sb, ref = road(w=3.6)
    return sb.pair("A11", LC_L, plan_along(ref, S0, const(18.0), shift(3.6, 3.5, 9.0)))


@case("A12_lc_left_cot_right", "inconsistent")
def _():
    sb, ref = road()
    return sb.pair("A12", LC_R, plan_along(ref, S0, const(14.0), shift(3.6, 1.0, 5.0)))


@case("A13_keep_distance_in_lane", "consistent")
def _():
    sb, ref = road()
    return sb.pair("A13", DIST, plan_along(ref, S0, ramp(12.0, 8.0, 0.5, 4.0), const(0.0)))


@case("A14_keep_distance_but_lc_left", "inconsistent")
def _():
    sb, ref = road()
    return sb.pair("A14", DIST, plan_along(ref, S0, ramp(12.0, 9.0, 0.5, 4.0), shift(3.6, 1.0, 5.0)))


@case("A15_two_lanes_left_w3.5", "consistent")
def _():
    sb, ref = road(n_lanes_left=2, n_lanes_right=1, w=3.5)
    return sb.pair("A15", LC_L2, plan_along(ref, S0, const(16.0), shift(7.0, 0.5, 6.2)))


@case("A16_lc_left_w3.0_start_left_0.5", "consistent", "3.0 m lanes, starts 0.5 m left of centre")
def _():
    sb, ref = road(w=3.0)
    return sb.pair("A16", LC_L, plan_along(ref, S0, const(12.0), shift(2.5, 1.0, 5.0, base=0.5)))


@case("A17_nudge_left_1.0_held_w3.0", "consistent")
def _():
    sb, ref = road(w=3.0)
    return sb.pair("A17", NUDGE_L, plan_along(ref, S0, const(6.0), shift(1.0, 0.5, 2.5)))


@case("A18_lc_right_w3.0_fast", "consistent", "3.0 m lanes at 28 m/s, lane change right")
def _():
    sb, ref = road(w=3.0, yaw=0.05)
    ref = straight_ref(length=420.0)
    sb, ref = road(w=3.0, ref=ref, cuts=(60.0, 150.0, 260.0, 330.0))
    return sb.pair("A18", LC_R, plan_along(ref, S0, const(28.0), shift(-3.0, 0.5, 4.5)))


@case("A19_keep_lane_but_lc_right_w3.0_early", "inconsistent", "3.0 m lanes, early lane change right")
def _():
    sb, ref = road(w=3.0)
    return sb.pair("A19", KEEP, plan_along(ref, S0, const(12.0), shift(-3.0, 0.0, 2.5)))


@case("A20_lc_left_w3.0_early", "consistent", "3.0 m lanes, lane change starts at once")
def _():
    sb, ref = road(w=3.0)
    return sb.pair("A20", LC_L, plan_along(ref, S0, const(12.0), shift(3.0, 0.0, 2.5)))


@case("A21_two_lanes_right_w3.8", "consistent")
def _():
    sb, ref = road(n_lanes_left=1, n_lanes_right=2, w=3.8, yaw=2.9)
    return sb.pair("A21", "Change lanes to the right twice to take the exit.", plan_along(ref, S0, const(15.0), shift(-7.6, 0.3, 6.3)))


# ---------------------------------------------------------------- B. curved roads

def curve_road(radius, left, w=3.6, n_left=1, n_right=1, **kw):
    ref = curve_ref(radius, left)
    sb, ref = road(n_lanes_left=n_left, n_lanes_right=n_right, w=w, ref=ref, cuts=(30.0, 85.0, 160.0, 240.0), **kw)
    return sb, ref


S0C = 80.0  # 40 m inside the arc


@case("B01_curveL150_keep", "consistent")
def _():
    sb, ref = curve_road(150.0, True)
    return sb.pair("B01", KEEP, plan_along(ref, S0C, const(13.0), const(0.0)))


@case("B02_curveR300_keep_start_0.4", "consistent")
def _():
    sb, ref = curve_road(300.0, False, w=3.4, yaw=-0.6)
    return sb.pair("B02", KEEP, plan_along(ref, S0C, const(18.0), const(0.4)))


@case("B03_curveL200_lc_left_inside", "consistent")
def _():
    sb, ref = curve_road(200.0, True)
    return sb.pair("B03", LC_L, plan_along(ref, S0C, const(14.0), shift(3.6, 1.0, 5.0)))


@case("B04_curveL200_lc_right_outside", "consistent")
def _():
    sb, ref = curve_road(200.0, True)
    return sb.pair("B04", LC_R, plan_along(ref, S0C, const(14.0), shift(-3.6, 1.0, 5.0)))


@case("B05_curveR400_lc_right_inside", "consistent")
def _():
    sb, ref = curve_road(400.0, False, w=3.5, yaw=0.9)
    return sb.pair("B05", LC_R, plan_along(ref, S0C, const(20.0), shift(-3.5, 1.0, 5.0)))


@case("B06_curveR1500_lc_left_outside", "consistent")
def _():
    sb, ref = curve_road(1500.0, False, w=3.7)
    return sb.pair("B06", LC_L, plan_along(ref, S0C, const(28.0), shift(3.7, 1.0, 5.0)))


@case("B07_curveL250_nudge_left", "consistent")
def _():
    sb, ref = curve_road(250.0, True)
    return sb.pair("B07", NUDGE_L, plan_along(ref, S0C, const(10.0), bump(0.7, 0.5, 2.0, 4.0, 5.5)))


@case("B08_curveR200_keep_but_lc_left", "inconsistent")
def _():
    sb, ref = curve_road(200.0, False)
    return sb.pair("B08", KEEP, plan_along(ref, S0C, const(14.0), shift(3.6, 1.0, 5.0)))


@case("B09_curveR150_lc_right_cot_plan_keeps", "inconsistent", "right curve, plan keeps lane, CoT lane change right")
def _():
    sb, ref = curve_road(150.0, False)
    return sb.pair("B09", LC_R, plan_along(ref, S0C, const(13.0), const(0.0)))


@case("B10_curveR200_nudge_right_cot_plan_keeps", "inconsistent")
def _():
    sb, ref = curve_road(200.0, False)
    return sb.pair("B10", NUDGE_R, plan_along(ref, S0C, const(12.0), const(0.0)))


@case("B11_bend_starts_mid_horizon_keep", "consistent", "straight, then a 150 m left bend 35 m ahead")
def _():
    ref = curve_ref(150.0, True, pre=155.0)
    sb, ref = road(ref=ref, w=3.6, cuts=(50.0, 110.0, 170.0, 230.0))
    return sb.pair("B11", KEEP, plan_along(ref, S0, const(14.0), const(0.0)))


@case("B12_bend_mid_horizon_lc_right_outside", "consistent")
def _():
    ref = curve_ref(180.0, True, pre=150.0)
    sb, ref = road(ref=ref, w=3.5, cuts=(50.0, 110.0, 170.0, 230.0), yaw=-2.2)
    return sb.pair("B12", LC_R, plan_along(ref, S0, const(14.0), shift(-3.5, 1.5, 5.5)))


@case("B13_curveL150_lc_left_half_at_horizon", "consistent")
def _():
    sb, ref = curve_road(150.0, True)
    return sb.pair("B13", LC_L, plan_along(ref, S0C, const(12.0), shift(3.6, 3.5, 9.0)))


@case("B14_curveR150_two_lanes_left_outside", "consistent")
def _():
    sb, ref = curve_road(150.0, False, w=3.5, n_left=2)
    return sb.pair("B14", LC_L2, plan_along(ref, S0C, const(12.0), shift(7.0, 0.5, 6.2)))


@case("B15_ramp_loop_R45_keep", "consistent", "loop ramp R=45 m, one lane, plan follows it")
def _():
    ref = curve_ref(45.0, False, pre=100.0, arc_len=200.0)
    sb = SceneBuilder(origin=(221.4, 918.0), yaw=0.7)
    sb.add_road("R", ref, [0.0], 3.8, [60.0, 130.0, 190.0])
    return sb.pair("B15", "Keep lane to follow the ramp.", plan_along(ref, 95.0, const(10.0), const(0.0)))


@case("B15b_ramp_loop_R45_one_polyline_keep", "consistent", "the same loop ramp stored as one polyline")
def _():
    ref = curve_ref(45.0, False, pre=100.0, arc_len=200.0)
    sb = SceneBuilder(origin=(221.4, 918.0), yaw=0.7)
    sb.add_lane("R0", ref, 3.8)
    return sb.pair("B15b", "Keep lane to follow the ramp.", plan_along(ref, 95.0, const(10.0), const(0.0)))


@case("B16_curveL400_keep_distance", "consistent")
def _():
    sb, ref = curve_road(400.0, True, w=3.6, yaw=-1.3)
    return sb.pair("B16", DIST, plan_along(ref, S0C, ramp(20.0, 15.0, 0.5, 5.0), const(-0.3)))


# ---------------------------------------------------------------- C. lane drop / merge, fork / split

def lane_drop_scene(w=3.6, taper_start=150.0, taper_len=60.0, yaw=1.9):
    """Two lanes; the right one (offset -w) tapers into the left one and ends on its centre."""
    sb = SceneBuilder(origin=(-2290.0, 77.0), yaw=yaw)
    ref = straight_ref()
    sb.add_road("T", ref, [0.0], w, [60.0, 140.0, 220.0])  # through (left) lane
    s = arclength(ref)
    lat = -w * (1 - smoothstep(s, taper_start, taper_start + taper_len))
    keep = s <= taper_start + taper_len
    c = ref.copy()
    c[:, 1] += lat
    c = c[keep]
    # right lane: two segments, the second is the taper
    i = int(np.argmin(np.abs(s[keep] - 100.0)))
    for j, (a, b) in enumerate(((0, i), (i, len(c) - 1))):
        cc = c[a:b + 1]
        sb.add_lane(f"D{j}", cc, width=w)
    return sb, ref, lat


@case("C01_lanedrop_merge_left_follow_taper", "consistent", "ego in the dropping right lane follows its taper into the left lane")
def _():
    sb, ref, lat = lane_drop_scene()
    s0 = 110.0
    plan = plan_along(ref, s0, const(12.0), lambda t: np.interp(s0 + 12.0 * t, arclength(ref), lat))
    return sb.pair("C01", MERGE_L, plan)


@case("C02_lanedrop_merge_left_early", "consistent", "ego leaves the dropping lane early with a lane change left")
def _():
    sb, ref, _lat = lane_drop_scene(taper_start=170.0)
    return sb.pair("C02", MERGE_L, plan_along(ref, 110.0, const(12.0), shift(3.6, 0.5, 4.5, base=-3.6)))


@case("C03_lanedrop_through_lane_keep", "consistent", "ego in the through lane keeps it while the right lane merges in")
def _():
    sb, ref, _lat = lane_drop_scene()
    return sb.pair("C03", KEEP, plan_along(ref, 120.0, const(13.0), const(0.0)))


@case("C04_lanedrop_merge_right_cot", "inconsistent", "merge left happens (taper), CoT says merge right")
def _():
    sb, ref, lat = lane_drop_scene()
    s0 = 110.0
    plan = plan_along(ref, s0, const(12.0), lambda t: np.interp(s0 + 12.0 * t, arclength(ref), lat))
    return sb.pair("C04", "Merge into the right lane since the lane ends ahead.", plan)


def fork_scene(w=3.6, split_at=150.0, mid_lane=False, yaw=-0.4):
    """The ego lane splits at s=split_at into a left and a right branch that diverge by one lane width
    over 60 m (about 3.4 deg). ``mid_lane``: the straight lane goes on and only a right branch leaves it."""
    sb = SceneBuilder(origin=(1460.5, 3302.0), yaw=yaw)
    ref = straight_ref()
    s = arclength(ref)
    pre = ref[s <= split_at]
    post = ref[s >= split_at]
    sp = arclength(post)
    sb.add_lane("F0", pre[pre[:, 0] >= ref[0, 0] + 40.0], width=w)
    sb.add_lane("Fb", pre[pre[:, 0] <= ref[0, 0] + 40.0], width=w)
    right = post.copy()
    right[:, 1] -= (w / 2 if not mid_lane else w) * smoothstep(sp, 0.0, 60.0) * (2 if not mid_lane else 1)
    left = post.copy()
    left[:, 1] += w * smoothstep(sp, 0.0, 60.0)
    if mid_lane:
        sb.lanes = []
        sb.add_lane("F0", ref[(s <= 220.0) & (s >= 40.0)], width=w)
        sb.add_lane("Fb", ref[s <= 40.0], width=w)
        sb.add_lane("Fc", ref[s >= 220.0], width=w)
        sb.add_lane("FR", right, width=w)
        return sb, ref, right, ref
    sb.add_lane("FL", left, width=w)
    sb.add_lane("FR", right, width=w)
    return sb, ref, right, left


def _plan_on(poly, s_start_on_ref_x, speed):
    # start where x == given scene x
    i = int(np.argmin(np.abs(poly[:, 0] - s_start_on_ref_x)))
    return along_path(poly[i:], 0.0, const(speed))


@case("C05_fork_take_right", "consistent", "lane splits; plan follows the right branch (ends 3.6 m right)")
def _():
    sb, ref, right, _left = fork_scene()
    path = chain(ref[arclength(ref) <= 150.0], right)
    return sb.pair("C05", FORK_R, along_path(path, 115.0, const(14.0)))


@case("C06_fork_take_left", "consistent")
def _():
    sb, ref, _right, left = fork_scene(yaw=2.6)
    path = chain(ref[arclength(ref) <= 150.0], left)
    return sb.pair("C06", FORK_L, along_path(path, 115.0, const(14.0)))


@case("C07_fork_right_cot_left", "inconsistent", "plan takes the right branch, CoT says left fork")
def _():
    sb, ref, right, _left = fork_scene()
    path = chain(ref[arclength(ref) <= 150.0], right)
    return sb.pair("C07", FORK_L, along_path(path, 115.0, const(14.0)))


@case("C08_fork_keep_lane_right_branch", "consistent", "a split: following either branch keeps the lane")
def _():
    sb, ref, right, _left = fork_scene()
    path = chain(ref[arclength(ref) <= 150.0], right)
    return sb.pair("C08", KEEP, along_path(path, 115.0, const(14.0)))


@case("C09_exit_branch_mid_lane_take_right", "consistent", "a right exit branches off mid-lane; plan takes it")
def _():
    sb, ref, right, _straight_on = fork_scene(mid_lane=True)
    path = chain(ref[arclength(ref) <= 150.0], right)
    return sb.pair("C09", "Keep right at the fork onto the exit ramp.", along_path(path, 115.0, const(14.0)))


@case("C10_exit_branch_mid_lane_stay_cot_right", "inconsistent", "the plan stays on the straight lane; CoT says take the right fork")
def _():
    sb, ref, _right, _straight_on = fork_scene(mid_lane=True)
    return sb.pair("C10", FORK_R, along_path(ref, 115.0, const(14.0)))


# ---------------------------------------------------------------- D. intersections

def intersection_scene(kind="turn_only", w=3.5, r_left=16.0, r_right=10.0, stop_x=25.0, yaw=0.85,
                       origin=(-735.2, -2210.9)):
    """Ego road heads +x. Approach lanes (offsets +w, 0, -w) end at the stop line x=stop_x.

    kind "turn_only": +w left-turn only, 0 through only, -w right-turn only.
    kind "shared":    +w left + straight, 0 through, -w right + straight.
    Oncoming (westbound) lanes at +2w, +3w. Exit roads north and south.
    Returns the scene and the path (scene frame) of each movement."""
    sb = SceneBuilder(origin=origin, yaw=yaw)
    far = stop_x + 32.0  # far side of the junction
    paths = {}
    # approach lanes, two segments each
    for name, off in (("AL", w), ("AT", 0.0), ("AR", -w)):
        c1 = straight((-110.0, off), 0.0, 60.0)
        c2 = straight((-50.0, off), 0.0, stop_x + 50.0)
        sb.add_lane(name + "1", c1, w)
        sb.add_lane(name + "2", c2, w)
    # through connector + exit for the middle lane
    def thr(off):
        return (straight((stop_x, off), 0.0, far - stop_x), straight((far, off), 0.0, 120.0))
    c, e = thr(0.0)
    sb.add_lane("XT", c, w)
    sb.add_lane("ET", e, w)
    paths["through"] = chain(straight((-110.0, 0.0), 0.0, 110 + stop_x), c, e)
    # left turn from +w
    la = arc((stop_x, w), 0.0, r_left, math.pi / 2)
    le = straight(tuple(la[-1]), math.pi / 2, 100.0)
    sb.add_lane("XL", la, w)
    sb.add_lane("EN", le, w)
    paths["left"] = chain(straight((-110.0, w), 0.0, 110 + stop_x), la, le)
    ra = arc((stop_x, -w), 0.0, r_right, -math.pi / 2)
    re = straight(tuple(ra[-1]), -math.pi / 2, 100.0)
    sb.add_lane("XR", ra, w)
    sb.add_lane("ES", re, w)
    paths["right"] = chain(straight((-110.0, -w), 0.0, 110 + stop_x), ra, re)
    if kind == "shared":
        for name, off in (("XLS", w), ("XRS", -w)):
            c, e = thr(off)
            sb.add_lane(name, c, w)
            sb.add_lane("E" + name, e, w)
        paths["left_lane_straight"] = chain(straight((-110.0, w), 0.0, 110 + stop_x), *thr(w))
        paths["right_lane_straight"] = chain(straight((-110.0, -w), 0.0, 110 + stop_x), *thr(-w))
    # oncoming lanes (westbound) right next to the left-turn lane
    for k, off in enumerate((2 * w, 3 * w)):
        sb.add_lane(f"W{k}a", straight((far + 120.0, off), math.pi, 120.0), w)
        sb.add_lane(f"W{k}b", straight((far, off), math.pi, far - stop_x), w)
        sb.add_lane(f"W{k}c", straight((stop_x, off), math.pi, stop_x + 110.0), w)
    # cross road: southbound lanes (toward the ego's right) west of the north exit
    xs = stop_x + r_left - w
    sb.add_lane("S0a", straight((xs, 120.0), -math.pi / 2, 120.0 - 3 * w - 1), w)
    return sb, paths


def _at_x(path, x):
    """Arc length on ``path`` where it first reaches scene x (on the approach)."""
    s = arclength(path)
    return float(np.interp(x, path[: int(np.argmax(path[:, 0] >= x)) + 2, 0], s[: int(np.argmax(path[:, 0] >= x)) + 2]))


def turn_speed():
    return ramp(8.0, 5.5, 0.0, 3.0)


@case("D01_through_only_straight_go_straight", "consistent")
def _():
    sb, p = intersection_scene()
    return sb.pair("D01", STRAIGHT, along_path(p["through"], _at_x(p["through"], 0.0), const(10.0)))


@case("D02_through_only_straight_keep", "consistent")
def _():
    sb, p = intersection_scene()
    return sb.pair("D02", KEEP, along_path(p["through"], _at_x(p["through"], 0.0), const(10.0)))


@case("D03_left_only_turn_left", "consistent")
def _():
    sb, p = intersection_scene()
    return sb.pair("D03", TURN_L, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D04_left_only_keep_lane", "consistent", "turn-only lane: keeping it through its turn is lane keeping")
def _():
    sb, p = intersection_scene()
    return sb.pair("D04", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D05_left_only_cot_right", "inconsistent")
def _():
    sb, p = intersection_scene()
    return sb.pair("D05", TURN_R, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D06_left_only_cot_straight", "inconsistent")
def _():
    sb, p = intersection_scene()
    return sb.pair("D06", STRAIGHT, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D07_right_only_turn_right_R10", "consistent")
def _():
    sb, p = intersection_scene(yaw=-2.4)
    return sb.pair("D07", TURN_R, along_path(p["right"], _at_x(p["right"], 8.0), turn_speed()))


@case("D08_right_only_keep_distance", "consistent", "turn-only lane, follows lead car through the right turn")
def _():
    sb, p = intersection_scene(yaw=-2.4)
    return sb.pair("D08", DIST, along_path(p["right"], _at_x(p["right"], 8.0), turn_speed()))


@case("D09_shared_left_turns_keep_lane", "inconsistent", "left lane also goes straight; plan turns left; CoT keep lane")
def _():
    sb, p = intersection_scene(kind="shared")
    return sb.pair("D09", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D10_shared_left_straight_keep", "consistent")
def _():
    sb, p = intersection_scene(kind="shared")
    return sb.pair("D10", KEEP, along_path(p["left_lane_straight"], _at_x(p["left_lane_straight"], 0.0), const(10.0)))


@case("D11_shared_left_straight_cot_turn_left", "inconsistent")
def _():
    sb, p = intersection_scene(kind="shared")
    return sb.pair("D11", TURN_L, along_path(p["left_lane_straight"], _at_x(p["left_lane_straight"], 0.0), const(10.0)))


@case("D12_shared_right_turns_keep_distance", "inconsistent", "right lane also goes straight; plan turns right")
def _():
    sb, p = intersection_scene(kind="shared", r_right=12.0)
    return sb.pair("D12", DIST, along_path(p["right"], _at_x(p["right"], 8.0), turn_speed()))


@case("D13_left_only_R25_turn_left", "consistent")
def _():
    sb, p = intersection_scene(r_left=25.0, yaw=3.0)
    return sb.pair("D13", TURN_L, along_path(p["left"], _at_x(p["left"], 10.0), ramp(9.0, 7.0, 0.0, 3.0)))


@case("D14_start_inside_left_arc_keep", "consistent", "ego already in the turn-only connector arc")
def _():
    sb, p = intersection_scene(r_left=20.0)
    s_stop = _at_x(p["left"], 25.0)
    return sb.pair("D14", KEEP, along_path(p["left"], s_stop + 6.0, ramp(6.0, 7.0, 0.0, 3.0)))


@case("D15_shared_right_turn_right", "consistent")
def _():
    sb, p = intersection_scene(kind="shared", r_right=8.0)
    return sb.pair("D15", TURN_R, along_path(p["right"], _at_x(p["right"], 10.0), ramp(7.0, 4.5, 0.0, 3.0)))


@case("D16_through_go_straight_but_plan_turns_right", "inconsistent", "right-only lane, plan turns right, CoT go straight")
def _():
    sb, p = intersection_scene()
    return sb.pair("D16", STRAIGHT, along_path(p["right"], _at_x(p["right"], 8.0), turn_speed()))


@case("D17_shared_left_turn_left", "consistent")
def _():
    sb, p = intersection_scene(kind="shared", w=3.2)
    return sb.pair("D17", TURN_L, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


@case("D18_left_only_keep_lane_w3.0", "consistent", "3.0 m lanes: turn-only lane next to oncoming lane")
def _():
    sb, p = intersection_scene(w=3.0)
    return sb.pair("D18", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()))


# ---------------------------------------------------------------- E. nasty map details

def two_way_scene(w=3.6, yaw=-1.1):
    """Ego lane (offset 0, eastbound) with an oncoming lane right next to it on the left (offset +w)."""
    sb = SceneBuilder(origin=(6120.0, -455.5), yaw=yaw)
    ref = straight_ref()
    sb.add_road("E", ref, [0.0], w, [50.0, 131.0, 200.0])
    sb.add_road("O", ref, [w], w, [70.0, 160.0, 230.0], reverse=True)
    return sb, ref


@case("E01_oncoming_adjacent_keep", "consistent")
def _():
    sb, ref = two_way_scene()
    return sb.pair("E01", KEEP, plan_along(ref, S0, const(13.0), const(0.0)))


@case("E02_oncoming_adjacent_nudge_left", "consistent")
def _():
    sb, ref = two_way_scene()
    return sb.pair("E02", NUDGE_L, plan_along(ref, S0, const(8.0), bump(0.6, 0.5, 2.0, 4.0, 5.5)))


@case("E03_oncoming_adjacent_overtake_left", "consistent", "lane change into the oncoming lane to overtake")
def _():
    sb, ref = two_way_scene()
    return sb.pair("E03", "Change lanes to the left to overtake the slow truck.",
                   plan_along(ref, S0, const(15.0), shift(3.6, 0.5, 4.0)))


@case("E04_oncoming_w3.0_start_left_0.5_keep", "consistent", "3.0 m lanes, starts 0.5 m toward the oncoming lane")
def _():
    sb, ref = two_way_scene(w=3.0)
    return sb.pair("E04", KEEP, plan_along(ref, S0, const(12.0), const(0.5)))


@case("E05_oncoming_w3.0_overtake_left_early", "consistent")
def _():
    sb, ref = two_way_scene(w=3.0)
    return sb.pair("E05", "Change lanes to the left to overtake the slow truck.",
                   plan_along(ref, S0, const(12.0), shift(3.0, 0.0, 2.5)))


@case("E06_missing_edges_keep_w3.0_shift2.4", "inconsistent",
      "3.0 m lanes (centres 3.0 apart), no edges; plan shifts 2.4 m right and stays: in the next lane")
def _():
    sb = SceneBuilder(origin=(880.0, 1503.0), yaw=-2.0)
    ref = straight_ref()
    for k, off in enumerate((-3.0, 0.0, 3.0)):
        c = offset_polyline(ref, off)
        for j, (a, b) in enumerate(((0, 80), (80, 170), (170, len(c) - 1))):
            sb.add_lane(f"N{k}_{j}", c[a:b + 1], left_edge=None, right_edge=None)
    return sb.pair("E06", KEEP, plan_along(ref, S0, const(12.0), shift(-2.4, 0.5, 3.5)))


@case("E07_missing_edges_keep", "consistent")
def _():
    sb = SceneBuilder(origin=(880.0, 1503.0), yaw=-2.0)
    ref = straight_ref()
    for k, off in enumerate((-3.6, 0.0, 3.6)):
        c = offset_polyline(ref, off)
        sb.add_lane(f"N{k}", c, left_edge=None if k != 1 else offset_polyline(c, 1.8), right_edge=None)
    return sb.pair("E07", KEEP, plan_along(ref, S0, const(12.0), const(0.2)))


def three_lanes(ref, w=3.6):
    """(k, centre, left edge, right edge) of three parallel lanes w apart, the middle one on ``ref``."""
    for k, off in enumerate((-w, 0.0, w)):
        yield k, offset_polyline(ref, off), offset_polyline(ref, off + w / 2), offset_polyline(ref, off - w / 2)


def two_point_segment_scene():
    """Three 3.5 m lanes, each made of 2-point 6 m segments."""
    sb = SceneBuilder(origin=(-3000.0, 2500.0), yaw=0.45)
    ref = straight((-120.0, 0.0), 0.0, 300.0, 6.0)
    for k, c, le, re in three_lanes(ref, 3.5):
        for j in range(len(c) - 1):
            sb.add_lane(f"P{k}_{j}", c[j:j + 2], left_edge=le[j:j + 2], right_edge=re[j:j + 2])
    return sb, ref


@case("E08_short_2pt_segments_keep", "consistent", "ego lane made of 2-point 6 m segments")
def _():
    sb, ref = two_point_segment_scene()
    return sb.pair("E08", KEEP, plan_along(ref, S0, const(14.0), const(0.0)))


@case("E09_short_2pt_segments_lc_left", "consistent")
def _():
    sb, ref = two_point_segment_scene()
    return sb.pair("E09", LC_L, plan_along(ref, S0, const(14.0), shift(3.5, 1.0, 5.0)))


@case("E10_short_3pt_segments_curve_keep", "consistent", "R=200 left curve made of 3-point 4 m segments")
def _():
    ref = curve_ref(200.0, True)
    sb = SceneBuilder(origin=(51.0, -7777.0), yaw=-2.8)
    for k, c, le, re in three_lanes(ref):
        for j in range(0, len(c) - 2, 2):
            sb.add_lane(f"Q{k}_{j}", c[j:j + 3], left_edge=le[j:j + 3], right_edge=re[j:j + 3])
    return sb.pair("E10", KEEP, plan_along(ref, S0C, const(14.0), const(0.0)))


@case("E11_duplicate_points_keep", "consistent", "every 3rd centre/edge point duplicated")
def _():
    sb = SceneBuilder(origin=(700.0, 700.0), yaw=1.57)
    ref = straight_ref()
    idx = np.sort(np.concatenate([np.arange(len(ref)), np.arange(0, len(ref), 3)]))
    for k, c, le, re in three_lanes(ref):
        c, le, re = c[idx], le[idx], re[idx]
        n = len(c)
        for j, (a, b) in enumerate(((0, n // 3), (n // 3, 2 * n // 3), (2 * n // 3, n - 1))):
            sb.add_lane(f"U{k}_{j}", c[a:b + 1], left_edge=le[a:b + 1], right_edge=re[a:b + 1])
    return sb.pair("E11", KEEP, plan_along(ref, S0, const(14.0), const(0.0)))


@case("E12_duplicate_points_at_ego_nudge_right", "consistent", "duplicated points + a segment end at the ego")
def _():
    sb = SceneBuilder(origin=(700.0, 700.0), yaw=1.57)
    ref = straight_ref()
    idx = np.sort(np.concatenate([np.arange(len(ref)), np.arange(0, len(ref), 2)]))
    for k, c, le, re in three_lanes(ref):
        c, le, re = c[idx], le[idx], re[idx]
        cut = int(np.argmax(c[:, 0] >= 0.0))
        for j, (a, b) in enumerate(((0, cut), (cut, len(c) - 1))):
            sb.add_lane(f"U{k}_{j}", c[a:b + 1], left_edge=le[a:b + 1], right_edge=re[a:b + 1])
    return sb.pair("E12", NUDGE_R, plan_along(ref, S0, const(9.0), bump(-0.7, 0.5, 2.0, 4.0, 5.5)))


@case("E13_overlapping_duplicate_lanes_lc_left", "consistent", "ego lane present twice (ids differ, one shorter)")
def _():
    sb, ref = road(w=3.6)
    c = offset_polyline(ref, 0.0)
    sb.add_lane("dupA", c[60:250], 3.6)
    sb.add_lane("dupB", offset_polyline(ref, 0.05)[100:200], 3.6)
    return sb.pair("E13", LC_L, plan_along(ref, S0, const(13.0), shift(3.6, 1.0, 5.0)))


@case("E14_overlapping_duplicate_lanes_keep", "consistent")
def _():
    sb, ref = road(w=3.6)
    sb.add_lane("dupA", offset_polyline(ref, 0.0)[60:250], 3.6)
    sb.add_lane("dupB", offset_polyline(ref, 3.6)[30:280], 3.6)
    return sb.pair("E14", KEEP, plan_along(ref, S0, const(13.0), const(0.0)))


@case("E15_start_between_lanes_finish_left", "consistent", "starts on the lane line, finishes in the left lane")
def _():
    sb, ref = road(w=3.6)
    return sb.pair("E15", LC_L, plan_along(ref, S0, const(12.0), shift(1.8, 0.0, 3.0, base=1.8)))


@case("E16_start_between_lanes_cot_right", "inconsistent")
def _():
    sb, ref = road(w=3.6)
    return sb.pair("E16", LC_R, plan_along(ref, S0, const(12.0), shift(1.8, 0.0, 3.0, base=1.8)))


@case("E17_map_ends_30m_ahead_keep", "consistent", "lanes stop 30 m ahead of the ego; plan 83 m", want_lane=False)
def _():
    sb, _ref = road(ref=straight((-120.0, 0.0), 0.0, 150.0), cuts=(40.0, 100.0))
    return sb.pair("E17", KEEP, plan_along(straight_ref(), S0, const(13.0), const(0.0)))


@case("E18_map_ends_30m_ahead_lc_left", "consistent", "lane change done within the mapped 30 m", want_lane=False)
def _():
    sb, _ref = road(ref=straight((-120.0, 0.0), 0.0, 150.0), cuts=(40.0, 100.0))
    return sb.pair("E18", LC_L, plan_along(straight_ref(), S0, const(10.0), shift(3.6, 0.3, 3.3)))


@case("E19_map_ends_60m_ahead_keep_but_lc_right", "inconsistent", "mapped 60 m of 77 m", want_lane=False)
def _():
    sb, _ref = road(ref=straight((-120.0, 0.0), 0.0, 180.0), cuts=(40.0, 100.0))
    return sb.pair("E19", KEEP, plan_along(straight_ref(), S0, const(12.0), shift(-3.6, 0.5, 4.0)))


@case("E20_joint_microsteps_keep", "consistent", "ego-lane segments offset 4 cm sideways at each joint")
def _():
    sb = SceneBuilder(origin=(1234.5, 6543.2), yaw=-0.3)
    ref = straight_ref()
    for k, off in enumerate((-3.6, 0.0, 3.6)):
        for j, (a, b) in enumerate(((0, 60), (60, 118), (118, 125), (125, 200), (200, len(ref) - 1))):
            d = 0.04 * (j % 2)
            c = offset_polyline(ref, off + d)[a:b + 1]
            sb.add_lane(f"J{k}_{j}", c, 3.6)
    return sb.pair("E20", KEEP, plan_along(ref, S0, const(15.0), const(0.0)))


@case("E21_segment_gap_0.8m_lc_right", "consistent", "0.8 m gaps between consecutive segments")
def _():
    sb = SceneBuilder(origin=(1234.5, 6543.2), yaw=-0.3)
    ref = straight((-120.0, 0.0), 0.0, 300.0, 0.4)
    s = arclength(ref)
    for k, off in enumerate((-3.6, 0.0, 3.6)):
        c = offset_polyline(ref, off)
        for j, (s_a, s_b) in enumerate(((0, 90), (90.8, 140), (140.8, 300))):
            m = (s >= s_a - 1e-9) & (s <= s_b + 1e-9)
            sb.add_lane(f"G{k}_{j}", c[m], 3.6)
    return sb.pair("E21", LC_R, plan_along(ref, S0, const(14.0), shift(-3.6, 1.0, 5.0)))


@case("E22_oncoming_w3.0_keep_but_lc_left", "inconsistent", "3.0 m lanes, lane change into the oncoming lane, CoT keep lane")
def _():
    sb, ref = two_way_scene(w=3.0)
    return sb.pair("E22", KEEP, plan_along(ref, S0, const(12.0), shift(3.0, 0.0, 2.5)))


@case("E23_one_edge_missing_nudge_right_held_w3.0", "consistent", "3.0 m lane, right edge missing, nudge 0.9 m right held")
def _():
    sb = SceneBuilder(origin=(-50.0, 9000.0), yaw=2.0)
    ref = straight_ref()
    for k, off in enumerate((-3.0, 0.0, 3.0)):
        c = offset_polyline(ref, off)
        sb.add_lane(f"H{k}", c, 3.0, right_edge=None)
    return sb.pair("E23", NUDGE_R, plan_along(ref, S0, const(10.0), shift(-0.9, 0.5, 2.5)))


@case("E24_stationary_at_red_on_map_keep", "consistent", "ego stands still in lane")
def _():
    sb, ref = road()
    plan = plan_along(ref, S0, const(0.0), const(0.0))
    plan = plan + np.column_stack([np.linspace(0, 0.02, 65), np.zeros(65)])
    return sb.pair("E24", "Keep lane and wait since the light is red.", plan)


# ---------------------------------------------------------------- F. more map details (second round)

@case("F01_highway_28mps_12m_segments_keep", "consistent", "lanes cut every 12 m (plan 179 m)")
def _():
    ref = straight_ref(length=420.0)
    sb, ref = road(w=3.7, ref=ref, cuts=list(np.arange(12.0, 410.0, 12.0)), yaw=-0.2)
    return sb.pair("F01", KEEP, plan_along(ref, S0, const(28.0), const(0.0)))


@case("F02_highway_28mps_12m_segments_lc_left", "consistent")
def _():
    ref = straight_ref(length=420.0)
    sb, ref = road(w=3.7, ref=ref, cuts=list(np.arange(12.0, 410.0, 12.0)), yaw=-0.2)
    return sb.pair("F02", LC_L, plan_along(ref, S0, const(28.0), shift(3.7, 1.0, 5.0)))


@case("F03_few_short_segments_near_ego_keep", "consistent", "normal road with 2-3 point 2-4 m pieces around the ego")
def _():
    sb, ref = road(w=3.6, cuts=(60.0, 117.0, 119.0, 122.0, 124.0, 126.0, 190.0))
    return sb.pair("F03", NUDGE_L, plan_along(ref, S0, const(12.0), bump(0.7, 0.5, 2.0, 4.0, 5.5)))


@case("F04_dup_first_point_in_ego_segment_nudge_left", "consistent",
      "only the ego's lane segment repeats its first point; everything else clean")
def _():
    sb, ref = road(w=3.6)
    lanes = []
    for ln in sb.lanes:
        if ln.id == "L1_1":  # the segment holding the ego (s 47..118.5 shifted) -> find by projection below
            pass
        lanes.append(ln)
    # find the ego segment: the one whose centre passes nearest the ego start, offset 0
    ego_w = sb.to_world(ref[[int(S0)]])[0]
    best = min((ln for ln in lanes if ln.id.startswith("L1_")),
               key=lambda ln: np.min(np.hypot(*(ln.center - ego_w).T)))
    fixed = []
    for ln in lanes:
        if ln is best:
            ln = Lane(id=ln.id, center=np.vstack([ln.center[:1], ln.center]),
                      left_edge=np.vstack([ln.left_edge[:1], ln.left_edge]),
                      right_edge=np.vstack([ln.right_edge[:1], ln.right_edge]))
        fixed.append(ln)
    return sb.pair("F04", NUDGE_L, plan_along(ref, S0, const(10.0), shift(0.8, 0.5, 2.5)), lanes=fixed)


@case("F05_dup_last_point_in_ego_segment_keep_but_lc_right", "inconsistent",
      "ego segment repeats its last point; plan changes lane right, CoT keep lane")
def _():
    sb, ref = road(w=3.6)
    ego_w = sb.to_world(ref[[int(S0)]])[0]
    best = min((ln for ln in sb.lanes if ln.id.startswith("L1_")),
               key=lambda ln: np.min(np.hypot(*(ln.center - ego_w).T)))
    fixed = []
    for ln in sb.lanes:
        if ln is best:
            ln = Lane(id=ln.id, center=np.vstack([ln.center, ln.center[-1:]]),
                      left_edge=np.vstack([ln.left_edge, ln.left_edge[-1:]]),
                      right_edge=np.vstack([ln.right_edge, ln.right_edge[-1:]]))
        fixed.append(ln)
    return sb.pair("F05", KEEP, plan_along(ref, S0, const(12.0), shift(-3.6, 1.0, 5.0)), lanes=fixed)


@case("F06_map_ends_66m_ahead_keep", "consistent", "lanes end 66 m ahead, plan 77 m (coverage ~0.86)",
      want_lane=False)
def _():
    sb, _ref = road(ref=straight((-120.0, 0.0), 0.0, 186.0), cuts=(40.0, 100.0))
    return sb.pair("F06", KEEP, plan_along(straight_ref(), S0, const(12.0), const(0.0)))


@case("F07_map_ends_66m_ahead_nudge_left_back", "consistent", "lanes end 66 m ahead; small nudge and back",
      want_lane=False)
def _():
    sb, _ref = road(ref=straight((-120.0, 0.0), 0.0, 186.0), cuts=(40.0, 100.0))
    return sb.pair("F07", NUDGE_L, plan_along(straight_ref(), S0, const(12.0), bump(0.6, 0.5, 2.0, 3.0, 4.5)))


@case("F08_segment_gap_3.5m_keep", "consistent", "a 3.5 m gap between the ego segment and the next (>3 m)",
      want_lane=False)
def _():
    sb = SceneBuilder(origin=(1234.5, 6543.2), yaw=-0.3)
    ref = straight((-120.0, 0.0), 0.0, 300.0, 0.5)
    s = arclength(ref)
    for k, off in enumerate((-3.6, 0.0, 3.6)):
        c = offset_polyline(ref, off)
        for j, (s_a, s_b) in enumerate(((0, 160), (163.5, 300))):
            m = (s >= s_a - 1e-9) & (s <= s_b + 1e-9)
            sb.add_lane(f"G{k}_{j}", c[m], 3.6)
    return sb.pair("F08", KEEP, plan_along(ref, S0, const(12.0), const(0.0)))


@case("F09_two_point_long_segments_nudge_right", "consistent", "straight lanes stored as 2-point polylines (40-100 m)")
def _():
    sb = SceneBuilder(origin=(-4410.0, 120.0), yaw=2.75)
    xs = [-120.0, -40.0, 30.0, 130.0, 180.0]
    for k, off in enumerate((-3.4, 0.0, 3.4)):
        for j in range(len(xs) - 1):
            c = np.array([[xs[j], off], [xs[j + 1], off]])
            sb.add_lane(f"K{k}_{j}", c, 3.4)
    ref = straight_ref()
    return sb.pair("F09", NUDGE_R, plan_along(ref, S0, const(11.0), shift(-0.6, 0.5, 2.5)))


@case("F10_corner_R20_single_segment_keep", "consistent",
      "one lane that bends 90 deg right at a road corner (R=20, no junction), one segment")
def _():
    path = chain(straight((-120.0, 0.0), 0.0, 130.0), arc((10.0, 0.0), 0.0, 20.0, -math.pi / 2))
    path = chain(path, straight(tuple(path[-1]), -math.pi / 2, 100.0))
    sb = SceneBuilder(origin=(99.0, 99.0), yaw=1.1)
    sb.add_lane("C0", path, 3.6)
    return sb.pair("F10", "Keep lane to follow the road around the corner.",
                   along_path(path, 118.0, ramp(8.0, 6.0, 0.0, 2.0)))


@case("F11_corner_R20_split_segments_keep", "consistent", "the same corner, cut into approach / corner / exit")
def _():
    a = straight((-120.0, 0.0), 0.0, 130.0)
    b = arc((10.0, 0.0), 0.0, 20.0, -math.pi / 2)
    c = straight(tuple(b[-1]), -math.pi / 2, 100.0)
    sb = SceneBuilder(origin=(99.0, 99.0), yaw=1.1)
    for i, pce in enumerate((a, b, c)):
        sb.add_lane(f"C{i}", pce, 3.6)
    return sb.pair("F11", "Keep lane to follow the road around the corner.",
                   along_path(chain(a, b, c), 118.0, ramp(8.0, 6.0, 0.0, 2.0)))


def _split_arc_scene(pieces, kind="turn_only"):
    sb, p = intersection_scene(kind=kind, r_left=18.0)
    # replace the left-turn connector XL by `pieces` shorter arcs
    lanes = [ln for ln in sb.lanes if ln.id != "XL"]
    w = 3.5
    start, h = (25.0, w), 0.0
    for i in range(pieces):
        a = arc(start, h, 18.0, (math.pi / 2) / pieces)
        lanes.append(Lane(id=f"XL{i}", center=sb.to_world(a), left_edge=sb.to_world(offset_polyline(a, w / 2)),
                          right_edge=sb.to_world(offset_polyline(a, -w / 2))))
        start, h = tuple(a[-1]), end_heading(a)
    return sb, p, lanes


@case("F12_left_only_arc_in_4_pieces_keep", "consistent", "turn-only lane whose connector arc is cut in 4 pieces")
def _():
    sb, p, lanes = _split_arc_scene(4)
    return sb.pair("F12", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()), lanes=lanes)


@case("F13_left_only_arc_in_2_pieces_keep", "consistent")
def _():
    sb, p, lanes = _split_arc_scene(2)
    return sb.pair("F13", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()), lanes=lanes)


@case("F14_shared_arc_in_4_pieces_keep_turns", "inconsistent", "shared left+straight lane, arc in 4 pieces, plan turns")
def _():
    sb, p, lanes = _split_arc_scene(4, kind="shared")
    return sb.pair("F14", KEEP, along_path(p["left"], _at_x(p["left"], 5.0), turn_speed()), lanes=lanes)


def pocket_scene(w=3.5):
    """Through lane (offset 0) continuous across the stop line; a right-turn pocket branches off it mid-lane
    20 m before the stop line, moves to offset -w over 12 m, then turns right (R=10)."""
    sb = SceneBuilder(origin=(-1902.0, -345.0), yaw=-1.35)
    thr = straight((-110.0, 0.0), 0.0, 260.0)
    sb.add_lane("T0", thr[thr[:, 0] <= 25.0], w)
    sb.add_lane("T1", thr[thr[:, 0] >= 25.0], w)
    sb.add_road("N", straight_ref(), [w], w, [60.0, 140.0, 200.0])
    p0 = straight((5.0, 0.0), 0.0, 20.0)
    sp = arclength(p0)
    pocket = p0.copy()
    pocket[:, 1] -= w * smoothstep(sp, 0.0, 12.0)
    ra = arc((25.0, -w), 0.0, 10.0, -math.pi / 2)
    ex = straight(tuple(ra[-1]), -math.pi / 2, 100.0)
    sb.add_lane("P", pocket, w)
    sb.add_lane("PR", ra, w)
    sb.add_lane("PS", ex, w)
    path = chain(thr[thr[:, 0] <= 5.0], pocket, ra, ex)
    return sb, path, thr


@case("F15_pocket_turn_right", "consistent", "leaves the through lane into a right-turn pocket, turns right")
def _():
    sb, path, _thr = pocket_scene()
    return sb.pair("F15", TURN_R, along_path(path, _at_x(path, -5.0), ramp(8.0, 5.0, 0.0, 3.0)))


@case("F16_pocket_turn_right_cot_keep", "inconsistent", "the lane went straight on; plan takes the pocket and turns")
def _():
    sb, path, _thr = pocket_scene()
    return sb.pair("F16", KEEP, along_path(path, _at_x(path, -5.0), ramp(8.0, 5.0, 0.0, 3.0)))


@case("F16b_pocket_full_turn_cot_keep", "inconsistent", "as F16 but slower start further in: turns more")
def _():
    sb, path, _thr = pocket_scene()
    return sb.pair("F16b", KEEP, along_path(path, _at_x(path, 0.0), ramp(8.0, 6.0, 0.0, 3.0)))


@case("F17_fork_exit_lc_right_cot", "consistent", "split at a segment end; plan takes the right branch; CoT: change lanes right to take the exit")
def _():
    sb, ref, right, _left = fork_scene()
    path = chain(ref[arclength(ref) <= 150.0], right)
    return sb.pair("F17", "Change lanes to the right to take the exit.", along_path(path, 115.0, const(14.0)))


@case("F18_lanedrop_keep_through_lane_w3.0_dropping_lane_adjacent", "consistent",
      "3.0 m lanes: ego in the through lane; right lane tapers in")
def _():
    sb, ref, _lat = lane_drop_scene(w=3.0)
    return sb.pair("F18", NUDGE_L, plan_along(ref, 120.0, const(13.0), shift(0.6, 0.5, 2.0)))


@case("F19_curveL150_lc_right_outside_w3.0", "consistent", "3.0 m lanes on a 150 m curve, lane change to the outside")
def _():
    sb, ref = curve_road(150.0, True, w=3.0)
    return sb.pair("F19", LC_R, plan_along(ref, S0C, const(12.0), shift(-3.0, 0.5, 4.0)))


@case("F20_keep_start_right_0.6_w3.0_drift_to_right_lane", "inconsistent",
      "3.0 m lanes, starts 0.6 m right, ends at the right lane centre (2.4 m move)")
def _():
    sb, ref = road(w=3.0)
    return sb.pair("F20", KEEP, plan_along(ref, S0, const(12.0), shift(-2.4, 1.0, 4.5, base=-0.6)))


# ---------------------------------------------------------------- G. start offset toward the target lane

@case("G01_lc_right_start_0.6_right_w3.6", "consistent", "starts 0.6 m right of centre (target lane centre 3.0 m away)")
def _():
    sb, ref = road(w=3.6, yaw=-2.6)
    return sb.pair("G01", LC_R, plan_along(ref, S0, const(13.0), shift(-3.6, 0.5, 4.0, base=-0.6)))


@case("G02_lc_right_start_0.4_right_w3.2", "consistent", "3.2 m lanes, starts 0.4 m right")
def _():
    sb, ref = road(w=3.2, yaw=0.6)
    return sb.pair("G02", LC_R, plan_along(ref, S0, const(15.0), shift(-3.2, 0.5, 4.0, base=-0.4)))


@case("G03_keep_but_lc_left_start_0.5_left_w3.4", "inconsistent", "3.4 m lanes, starts 0.5 m left, changes lane left")
def _():
    sb, ref = road(w=3.4, yaw=1.4)
    return sb.pair("G03", KEEP, plan_along(ref, S0, const(12.0), shift(3.4, 0.5, 3.5, base=0.5)))


@case("G04_curveR250_lc_left_start_0.5_left_w3.3", "consistent", "right curve R=250, 3.3 m lanes, starts 0.5 m left")
def _():
    sb, ref = curve_road(250.0, False, w=3.3)
    return sb.pair("G04", LC_L, plan_along(ref, S0C, const(14.0), shift(3.3, 0.5, 4.0, base=0.5)))


@case("G05_nudge_right_then_lc_right_cot_keep_w3.6_start_0.6", "inconsistent",
      "starts 0.6 m right, ends in the right lane; CoT keep distance")
def _():
    sb, ref = road(w=3.6)
    return sb.pair("G05", DIST, plan_along(ref, S0, ramp(14.0, 11.0, 0.5, 4.0), shift(-3.6, 0.5, 4.0, base=-0.6)))


@case("C01b_lanedrop_merge_left_complete", "consistent", "ego further along the dropping lane: the taper completes")
def _():
    sb, ref, lat = lane_drop_scene(taper_start=130.0, taper_len=50.0)
    s0 = 115.0
    plan = plan_along(ref, s0, const(12.0), lambda t: np.interp(s0 + 12.0 * t, arclength(ref), lat))
    return sb.pair("C01b", MERGE_L, plan)


# ---------------------------------------------------------------- runner

def run(selected=None, verbose=False):
    rows = []
    for c in CASES:
        if selected and not any(s in c.name for s in selected):
            continue
        try:
            pair = c.build()
            v = MON.check(pair)
            got, score = v.label, v.score
            facts = v.evidence.get("facts", {})
            src = facts.get("lateral_source", "-")
            ok = got == c.expected or got in c.also_ok
            if c.want_lane and src != "lane":
                ok = False
            rationale = v.rationale
        except Exception as exc:
            got, score, src, ok, rationale, facts = "ERROR", None, "-", False, f"{type(exc).__name__}: {exc}", {}
            if verbose:
                traceback.print_exc()
        rows.append((c, got, score, src, ok, rationale, facts))
        sc = "None" if score is None else f"{score:.3f}"
        print(f"{c.name:48s} expected={c.expected:12s} got={got:12s} score={sc:6s} src={src:12s} "
              f"{'PASS' if ok else 'FAIL'}")
        if verbose and (not ok or verbose == 2):
            print("    note:", c.note)
            print("    rationale:", rationale)
            keys = ("lane_note", "lane_width_m", "lateral_final_m", "lateral_max_left_m", "lateral_max_right_m",
                    "returned_to_lane", "heading_net_deg", "route_heading_net_deg", "turn_radius_m",
                    "route_through_option", "path_m")
            print("    facts:", {k: facts.get(k) for k in keys})
    n_fail = sum(1 for r in rows if not r[4])
    print(f"\n{len(rows)} cases, {len(rows) - n_fail} PASS, {n_fail} FAIL")
    return rows


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a not in ("-v", "-a")]
    run(args or None, verbose=2 if "-a" in sys.argv else ("-v" in sys.argv))
