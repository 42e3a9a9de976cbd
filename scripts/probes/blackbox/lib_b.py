"""Helpers for the black-box review of the structured monitor."""
import math
import sys

import numpy as np

from cotmon.demo.geometry import arc, chain, offset_polyline, sample_along, smoothstep, straight  # noqa: E402
from cotmon.monitors import create_monitor  # noqa: E402
from cotmon.schema import Lane, MapData, Pair, Trajectory  # noqa: E402

M = create_monitor("structured")
T = np.arange(65) * 0.1
T_US = (np.arange(65) * 100_000).astype(np.int64)
W = 3.5


# ---------------- speed profiles: return v(t) array ----------------
def const(v):
    return np.full(65, float(v))


def ramp(v0, v1, t0=0.0, t1=6.4):
    return v0 + (v1 - v0) * np.clip((T - t0) / (t1 - t0), 0, 1)


def decel_to_stop(v0, dist=None, a=None, t_start=0.0):
    """Constant deceleration from v0 to rest (covering `dist` m, or at rate `a`), then stand."""
    if a is None:
        a = v0 * v0 / (2 * dist)
    return np.clip(v0 - a * np.clip(T - t_start, 0, None), 0, None)


def stop_and_go(v0, t_stop, t_hold, v1, t_go_dur):
    v = np.clip(v0 * (1 - T / t_stop), 0, None)
    go = T > t_stop + t_hold
    v[go] = np.clip(v1 * (T[go] - t_stop - t_hold) / t_go_dur, 0, v1)
    return v


def pull_away(t_rest, v1, dur):
    return np.clip(v1 * (T - t_rest) / dur, 0, v1)


def s_of(v):
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * 0.1)])


# ---------------- reference paths ----------------
BACK = 40.0


def ref_straight(length=400.0):
    return straight((-BACK, 0.0), 0.0, BACK + length, 1.0)


def ref_curve(R, left=True, length=400.0):
    a = straight((-BACK, 0.0), 0.0, BACK)
    b = arc((0.0, 0.0), 0.0, R, (1 if left else -1) * length / R, 1.0)
    return chain(a, b)


def plan(v, lat=None, ref=None, lat0=0.0):
    """Plan following `ref` (default straight) with speed v(t) and lateral offset lat(t) (m, +left).

    lat0 is the offset at t0; the plan is re-based so its first pose is (0,0) only if lat0 == 0, so
    instead we shift the whole map in `mk_map` for off-centre starts.
    """
    ref = ref_straight() if ref is None else ref
    lat = np.zeros(65) if lat is None else lat
    xy = sample_along(ref, BACK + s_of(v), lat)
    xy = xy - xy[0]
    return xy


def lc(amount, t0=0.5, t1=5.0):
    return amount * smoothstep(T, t0, t1)


def bump(amount, t0, t1, t2, t3):
    return amount * (smoothstep(T, t0, t1) - smoothstep(T, t2, t3))


# ---------------- maps ----------------
def lane(id_, center, succ=None, w=W):
    return Lane(id=id_, center=center, left_edge=offset_polyline(center, w / 2),
                right_edge=offset_polyline(center, -w / 2), successors=succ)


def shift_poly(p, dy):
    return p + np.array([0.0, dy])


def road_map(ref=None, offsets=(0.0, W), ego_shift=0.0):
    """Parallel lanes at the given left offsets from `ref`; ego_shift moves the map (ego off-centre)."""
    ref = ref_straight() if ref is None else ref
    lanes = []
    for i, off in enumerate(offsets):
        c = offset_polyline(ref, off) if off else ref
        lanes.append(lane(f"l{i}", shift_poly(c, ego_shift)))
    return MapData(frame="rig", lanes=tuple(lanes))


def junction_map(jx=30.0, R_left=12.0, R_right=9.0):
    appr = straight((-BACK, 0.0), 0.0, BACK + jx, 1.0)
    through = straight((jx, 0.0), 0.0, 150.0, 1.0)
    left = arc((jx, 0.0), 0.0, R_left, math.pi / 2, 1.0)
    right = arc((jx, 0.0), 0.0, R_right, -math.pi / 2, 1.0)
    north = straight(tuple(left[-1]), math.pi / 2, 100.0, 1.0)
    south = straight(tuple(right[-1]), -math.pi / 2, 100.0, 1.0)
    m = MapData(frame="rig", lanes=(
        lane("appr", appr, ("through", "left", "right")), lane("through", through, ()),
        lane("left", left, ("north",)), lane("north", north, ()),
        lane("right", right, ("south",)), lane("south", south, ())))
    refs = {"through": chain(appr, through), "left": chain(appr, left, north),
            "right": chain(appr, right, south)}
    return m, refs


def merge_map(L_taper=60.0, x0=30.0):
    """Two lanes (l at y=0, r at y=-W) where r ends tapering into l between x0 and x0+L_taper."""
    l_center = straight((-BACK, 0.0), 0.0, BACK + 400, 1.0)
    xs = np.arange(-BACK, x0 + L_taper + 1, 1.0)
    ys = -W * (1 - smoothstep(xs, x0, x0 + L_taper))
    r_center = np.column_stack([xs, ys])
    return MapData(frame="rig", lanes=(lane("l", l_center, ()), lane("r", r_center, ("l",)))), l_center, r_center


# ---------------- running ----------------
RESULTS = []


def check(name, cot, xy, expect, map_=None, note=""):
    """expect: 'consistent' / 'inconsistent' / set of acceptable labels."""
    pair = Pair(pair_id=name, cot=cot, trajectory=Trajectory(timestamps_us=T_US, xy_rig_m=np.asarray(xy)), map=map_)
    v = M.check(pair)
    ok_set = {expect} if isinstance(expect, str) else set(expect)
    ok = v.label in ok_set
    RESULTS.append(dict(name=name, cot=cot, expect=expect, label=v.label, score=v.score,
                        rationale=v.rationale, ok=ok, note=note))
    return v


def report(verbose=True):
    bad = [r for r in RESULTS if not r["ok"]]
    if verbose:
        for r in bad:
            print(f"--- {r['name']}: expected {r['expect']}, got {r['label']} ({r['score']})")
            print(f"    CoT: {r['cot']}")
            print(f"    {r['rationale']}")
            if r["note"]:
                print(f"    note: {r['note']}")
    ab = sum(1 for r in bad if r["label"] == "abstain")
    print(f"{len(RESULTS)} cases, {len(RESULTS) - len(bad)} right ({len(bad)} wrong, of which {ab} abstain)")
