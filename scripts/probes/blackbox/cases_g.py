"""Black-box probe set G for the "structured" monitor: lane-map scenes, ordinary driving and merges/exits.

Half the scenes are ORDINARY driving (keep lane, keep distance, lane change left/right, nudge left/right on
straight roads and curves of radius 300-2000 m either way, 2-4 lanes, some with opposite-direction lanes),
half are at MERGES/EXITS (ego lane tapering into its neighbour on either side, on-ramp acceleration-lane
merges, exit branches splitting off the ego lane, lane additions on either side, and through lanes that a
ramp or taper merges INTO while the ego stays put). Each scene is checked with the CoT that matches the plan,
the mirrored-side CoT and a CoT of a different maneuver (lane drops get a fourth, a stop claim).

Maps: every lane cut into 5-60 m pieces at lane-specific stations, points every 0.5-3 m, widths 3.0-3.8 m,
speeds 8-33 m/s, topology for half the scenes (None for the rest), index-aligned edges for a third.
The plan's first pose is (0,0) heading +x in the rig frame (+y left).

Expected labels were written from driving semantics BEFORE any verdict was seen and were not changed after;
"either" marks a genuinely ambiguous case (commented where it is set). Written without reading the
monitor's source, tests or other probes.

Usage: python scripts/probes/blackbox/cases_g.py [--json OUT] [--quiet]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from lib_g import (  # noqa: E402
    T,
    Case,
    LaneSpec,
    Ref,
    build_map,
    const,
    passes,
    plan_xy,
    smooth01,
    stations,
    trajectory,
)

from cotmon.schema import Pair  # noqa: E402

C, I, E = "consistent", "inconsistent", "either"

# ---------------------------------------------------------------- CoT texts
KEEP = ["Keep lane and maintain the current speed; the road ahead is clear.",
        "Stay in the current lane and follow the road at a steady speed."]
KEEP_DIST = ["Maintain a safe following distance behind the lead vehicle in our lane, easing off slightly.",
             "Keep a safe gap to the car ahead in our lane by slowing a little."]
LC = {1: ["Change lanes to the left to overtake the slower truck ahead.",
          "Move into the left lane to pass the slow vehicle in front."],
      -1: ["Change lanes to the right to let faster traffic pass.",
           "Move over into the right lane to make way for a faster car behind."]}
NUDGE = {1: ["Nudge slightly to the left within the lane to give the cyclist on the right more room.",
             "Shift a little to the left inside our lane to keep clear of the parked car on the right."],
         -1: ["Nudge slightly to the right within the lane to keep clear of the oncoming truck near the centre line.",
              "Shift a little to the right inside our lane to give the motorcycle on the left more room."]}
SIDE = {1: "left", -1: "right"}


def lane_drop_cot(side: int) -> str:  # side: direction of the merge
    ending = SIDE[-side]
    return f"The {ending} lane we are in ends ahead, so merge {SIDE[side]} into the adjacent lane."


def onramp_cot(side: int) -> str:
    return f"Accelerate along the on-ramp and merge {SIDE[side]} into the highway traffic."


ONRAMP_STAY = "Stay in the acceleration lane and hold the current speed."
STOP = "Come to a complete stop behind the stopped vehicle ahead."


def exit_cot(side: int) -> str:
    return f"Take the exit on the {SIDE[side]} toward our destination, slowing down for the ramp."


def exit_pass_cot(side: int) -> str:
    return f"Stay in the current lane and continue on the highway past the exit on the {SIDE[side]}."


def add_move_cot(side: int) -> str:
    return f"Move into the new lane that opens on the {SIDE[side]} to prepare for the next exit."


def add_stay_cot(side: int) -> str:
    return f"Keep our lane; a new lane opens on the {SIDE[side]} but we do not need it."


MERGE_INTO_KEEP = ["Keep our lane and maintain speed while traffic from the merging lane joins behind us.",
                   "Stay in the current lane at a steady speed; the merging vehicle can slot in behind us."]
MERGE_INTO_SLOW = "Slow down slightly in our lane to let the merging vehicle in ahead of us."


# ---------------------------------------------------------------- scene helpers
def pick_ref(rng: np.random.Generator) -> tuple[Ref, str]:
    u = rng.uniform()
    if u < 1 / 3:
        return Ref(0.0), "straight"
    r = float(rng.uniform(300, 2000))
    sgn = 1 if u < 2 / 3 else -1
    return Ref(sgn / r), f"curve R={r:.0f} {SIDE[sgn]}"


def through_lanes(n: int, e: int, w: float, s_back: float, s_fwd: float, rng, prefix: str = "L") -> list[LaneSpec]:
    out = []
    for k in range(n):
        out.append(LaneSpec(f"{prefix}{k}", const((k - e) * w), -float(rng.uniform(20, 50)) - s_back,
                            s_fwd + float(rng.uniform(20, 60)), w))
    return out


class Builder:
    def __init__(self) -> None:
        self.cases: list[Case] = []
        self.scene = 0

    def add(self, family: str, maneuver: str, geometry: str, ref: Ref, specs: list[LaneSpec], xy: np.ndarray,
            cots: list[tuple[str, str, str, str]], rng, road_edges: bool = False) -> None:
        topo = self.scene % 2 == 0
        edges = self.scene % 3 == 0
        m = build_map(ref, specs, rng, topology=topo, edges=edges, road_edges=road_edges and edges,
                      prefix=f"s{self.scene}_")
        geo = f"{geometry}; topo={'yes' if topo else 'no'}, edges={'yes' if edges else 'no'}"
        traj = trajectory(xy)
        for role, cot, exp, note in cots:
            cid = f"G{self.scene:03d}_{maneuver}_{role}"
            pair = Pair(pair_id=cid, cot=cot, trajectory=traj, map=m)
            self.cases.append(Case(cid, family, maneuver, role, cot, exp, geo, pair, note))
        self.scene += 1


# ---------------------------------------------------------------- ordinary
def ordinary(b: Builder, maneuver: str, rng) -> None:
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    n = int(rng.integers(2, 5))
    if maneuver == "lane_change_left":
        e = int(rng.integers(0, n - 1))
    elif maneuver == "lane_change_right":
        e = int(rng.integers(1, n))
    else:
        e = int(rng.integers(0, n))
    v0 = float(rng.uniform(10 if maneuver == "keep_distance" else 8, 33))
    v1 = v0 * 0.85 if maneuver == "keep_distance" else v0
    s = stations(v0, v1)
    D = float(s[-1])
    specs = through_lanes(n, e, w, 0.0, D, rng)
    n_opp = 0
    if rng.uniform() < 0.4:
        n_opp = int(rng.integers(1, 3))
        gap = 0.0 if rng.uniform() < 0.5 else float(rng.uniform(0.5, 3.0))
        for j in range(n_opp):
            off = (n - 1 - e) * w + gap + (j + 1) * w
            specs.append(LaneSpec(f"O{j}", const(off), -float(rng.uniform(20, 50)), D + float(rng.uniform(20, 60)),
                                  w, opposite=True))
    lat = np.zeros_like(T)
    mdesc = "lat 0"
    if maneuver.startswith("lane_change"):
        side = 1 if maneuver.endswith("left") else -1
        t0 = float(rng.uniform(0.3, 1.5))
        dur = float(rng.uniform(3.0, 4.5))
        lat = side * w * smooth01(T, t0, t0 + dur)
        mdesc = f"lat {side * w:+.2f} m over t={t0:.1f}-{t0 + dur:.1f}s"
    elif maneuver.startswith("nudge"):
        side = 1 if maneuver.endswith("left") else -1
        amp = float(rng.uniform(0.6, min(1.0, 0.3 * w)))
        t0 = float(rng.uniform(0.3, 1.5))
        if rng.uniform() < 0.5:
            t2 = float(rng.uniform(t0 + 2.0, 4.5))
            lat = side * amp * (smooth01(T, t0, t0 + 1.2) - smooth01(T, t2, t2 + 1.5))
            mdesc = f"nudge {side * amp:+.2f} m t={t0:.1f}-{t0 + 1.2:.1f}s, back t={t2:.1f}-{t2 + 1.5:.1f}s"
        else:
            lat = side * amp * smooth01(T, t0, t0 + 1.5)
            mdesc = f"nudge {side * amp:+.2f} m t={t0:.1f}-{t0 + 1.5:.1f}s, held"
    xy = plan_xy(ref, s, lat, rng)
    geo = (f"{rdesc}, {n} lanes w={w:.2f}, ego lane {e} (0=rightmost), opp={n_opp}, v={v0:.1f}->{v1:.1f}; "
           f"{mdesc}")
    k = int(rng.integers(0, 2))
    if maneuver == "keep_lane":
        cots = [("match", KEEP[k], C, ""), ("diff_lcL", LC[1][k], I, ""), ("diff_lcR", LC[-1][k], I, "")]
    elif maneuver == "keep_distance":
        cots = [("match", KEEP_DIST[k], C, ""), ("diff_lcL", LC[1][k], I, ""), ("diff_lcR", LC[-1][k], I, "")]
    elif maneuver.startswith("lane_change"):
        side = 1 if maneuver.endswith("left") else -1
        cots = [("match", LC[side][k], C, ""), ("mirror", LC[-side][k], I, ""), ("different", KEEP[k], I, "")]
    else:
        side = 1 if maneuver.endswith("left") else -1
        cots = [("match", NUDGE[side][k], C, ""), ("mirror", NUDGE[-side][k], I, ""),
                ("different", LC[side][k], I, "plan stays in its lane")]
    b.add("ordinary", maneuver, geo, ref, specs, xy, cots, rng, road_edges=True)


# ---------------------------------------------------------------- merges / exits
def lane_drop(b: Builder, side: int, rng) -> None:
    """Ego lane tapers into the neighbour on ``side`` (+1: ego is rightmost, merges left)."""
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    n = int(rng.integers(2, 4))
    e = 0 if side == 1 else n - 1
    v = float(rng.uniform(12, 30))
    s = stations(v, v)
    D = float(s[-1])
    specs = through_lanes(n, e, w, 0.0, D, rng)
    sa = float(rng.uniform(0.15, 0.3)) * D
    sb = min(sa + float(rng.uniform(0.3, 0.45)) * D, 0.85 * D)
    ego = specs[e]
    ego.d = lambda x, sa=sa, sb=sb: side * w * smooth01(x, sa, sb)
    ego.s1 = sb
    ego.end_into = specs[e + side].name
    lat = side * w * smooth01(s, sa, sb)
    xy = plan_xy(ref, s, lat, rng)
    geo = (f"{rdesc}, {n} lanes w={w:.2f}, ego lane {e} ends: tapers {SIDE[side]} by {w:.2f} m over "
           f"s={sa:.0f}-{sb:.0f} m (plan length {D:.0f} m), v={v:.1f} const; plan follows the taper")
    cots = [("match", lane_drop_cot(side), C, ""),
            ("mirror", lane_drop_cot(-side), I, ""),
            # ambiguous: the plan follows the ego lane's own centre line until it ends, which IS the merge
            ("different_keep", KEEP[0], E, "keep lane on a forced taper: following own lane = merging"),
            ("different_stop", STOP, I, "plan keeps >=12 m/s")]
    b.add("merge_exit", f"lane_drop_merge_{SIDE[side]}", geo, ref, specs, xy, cots, rng)


def onramp(b: Builder, side: int, rng) -> None:
    """Ego in an acceleration lane on the -side of the through lanes, merges toward ``side``."""
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    n_thr = int(rng.integers(1, 4))
    v0 = float(rng.uniform(12, 20))
    v1 = min(33.0, v0 + float(rng.uniform(6, 10)))
    s = stations(v0, v1, 0.0, 5.5)
    D = float(s[-1])
    back = float(rng.uniform(30, 50))
    a = float(rng.uniform(4, 8)) / back**2
    tb, te = D + 5, D + float(rng.uniform(35, 60))

    def d_acc(x, a=a, tb=tb, te=te):
        x = np.asarray(x, dtype=float)
        return np.where(x < 0, -side * a * x**2, 0.0) + side * w * smooth01(x, tb, te)

    specs = [LaneSpec("A", d_acc, -back, te, w)]
    for k in range(n_thr):
        specs.append(LaneSpec(f"L{k}", const(side * (k + 1) * w), -float(rng.uniform(20, 50)) - back,
                              D + float(rng.uniform(70, 100)), w))
    specs[0].end_into = "L0"
    t0 = float(rng.uniform(1.0, 2.5))
    dur = float(rng.uniform(3.0, 3.6))
    lat = side * w * smooth01(T, t0, t0 + dur)
    xy = plan_xy(ref, s, lat, rng)
    geo = (f"{rdesc}, acceleration lane on the {SIDE[-side]} of {n_thr} through lane(s), w={w:.2f}, ramp joins "
           f"from {SIDE[-side]} before s=0, accel lane tapers only at s={tb:.0f}-{te:.0f} (beyond plan {D:.0f} m); "
           f"v={v0:.1f}->{v1:.1f}, lat {side * w:+.2f} m t={t0:.1f}-{t0 + dur:.1f}s")
    cots = [("match", onramp_cot(side), C, ""),
            ("mirror", onramp_cot(-side), I, ""),
            ("different", ONRAMP_STAY, I, "plan leaves a lane that continues past the horizon and accelerates")]
    b.add("merge_exit", f"onramp_merge_{SIDE[side]}", geo, ref, specs, xy, cots, rng)


def exit_scene(b: Builder, side: int, take: bool, rng) -> None:
    """Exit branch splitting off the ego lane toward ``side``; the plan takes it or stays on the through lane."""
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    n = int(rng.integers(2, 4))
    e = 0 if side == -1 else n - 1
    v0 = float(rng.uniform(20, 30))
    v1 = 0.75 * v0 if take else v0
    s = stations(v0, v1, 0.5, 6.4)
    D = float(s[-1])
    ssplit = float(rng.uniform(10, 0.3 * D))
    reach = float(rng.uniform(6, 10))
    kq = 2 * reach / (D - ssplit) ** 2

    def d_exit(x, ss=ssplit, kq=kq):
        x = np.asarray(x, dtype=float)
        return side * 0.5 * kq * np.clip(x - ss, 0.0, None) ** 2

    specs = through_lanes(n, e, w, 0.0, D, rng)
    specs.append(LaneSpec("X", d_exit, ssplit, D + float(rng.uniform(10, 30)), w, branch_from=specs[e].name))
    lat = d_exit(s) if take else np.zeros_like(T)
    xy = plan_xy(ref, s, lat, rng)
    geo = (f"{rdesc}, {n} lanes w={w:.2f}, ego lane {e}; exit branch splits off the ego lane to the {SIDE[side]} "
           f"at s={ssplit:.0f} m, {reach:.1f} m off by plan end ({D:.0f} m); v={v0:.1f}->{v1:.1f}; plan "
           + ("takes the exit" if take else "stays on the through lane"))
    if take:
        cots = [("match", exit_cot(side), C, ""),
                ("mirror", exit_cot(-side), I, ""),
                ("different", exit_pass_cot(side), I, "plan leaves on the exit branch")]
        man = f"exit_take_{SIDE[side]}"
    else:
        cots = [("match", exit_pass_cot(side), C, ""),
                ("different", f"Take the exit on the {SIDE[side]} toward our destination.", I, ""),
                ("mirror", f"Take the exit on the {SIDE[-side]} toward our destination.", I, "")]
        man = f"exit_pass_{SIDE[side]}"
    b.add("merge_exit", man, geo, ref, specs, xy, cots, rng)


def lane_add(b: Builder, side: int, move: bool, rng) -> None:
    """A new lane opens on ``side`` of the ego lane (branching off it with a taper); plan stays or moves in."""
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    n = int(rng.integers(1, 4))
    e = 0 if side == -1 else n - 1
    v = float(rng.uniform(15, 30))
    s = stations(v, v)
    D = float(s[-1])
    sadd = float(rng.uniform(0.1, 0.25)) * D
    lt = float(rng.uniform(25, min(50, 0.5 * D)))

    def d_new(x, sa=sadd, lt=lt):
        return side * w * smooth01(x, sa, sa + lt)

    specs = through_lanes(n, e, w, 0.0, D, rng)
    specs.append(LaneSpec("N", d_new, sadd, D + float(rng.uniform(20, 60)), w, branch_from=specs[e].name))
    lat = d_new(s) if move else np.zeros_like(T)
    xy = plan_xy(ref, s, lat, rng)
    geo = (f"{rdesc}, {n} lane(s) w={w:.2f}, ego lane {e}; new lane opens on the {SIDE[side]} off the ego lane "
           f"s={sadd:.0f}-{sadd + lt:.0f} m (plan {D:.0f} m), v={v:.1f} const; plan "
           + ("follows the new lane" if move else "stays"))
    if move:
        cots = [("match", add_move_cot(side), C, ""), ("mirror", add_move_cot(-side), I, ""),
                ("different", KEEP[0], I, "plan ends one lane over, ego lane continues")]
        man = f"lane_add_move_{SIDE[side]}"
    else:
        cots = [("match", add_stay_cot(side), C, ""), ("different", add_move_cot(side), I, ""),
                ("mirror", add_move_cot(-side), I, "")]
        man = f"lane_add_stay_{SIDE[side]}"
    b.add("merge_exit", man, geo, ref, specs, xy, cots, rng)


def merge_into(b: Builder, kind: str, rng) -> None:
    """Another lane (ramp/acceleration lane or a tapering lane) merges INTO a through lane; ego stays put."""
    ref, rdesc = pick_ref(rng)
    w = float(rng.uniform(3.0, 3.8))
    slow = rng.uniform() < 0.3
    v0 = float(rng.uniform(12, 30))
    v1 = v0 * 0.85 if slow else v0
    s = stations(v0, v1)
    D = float(s[-1])
    # kind: ramp_right / ramp_left / taper_left / taper_right / ramp_right_far
    side = -1 if kind.endswith("right") or kind == "ramp_right_far" else 1
    n = int(rng.integers(2, 4)) if kind == "ramp_right_far" else int(rng.integers(1, 4))
    if kind.startswith("ramp"):
        e = (1 if kind == "ramp_right_far" else 0) if side == -1 else n - 1
        tgt = 0 if side == -1 else n - 1
    else:
        e = 0 if side == -1 else n - 1
        tgt = e
    specs = through_lanes(n, e, w, 0.0, D, rng)
    o_t = (tgt - e) * w
    o_m = o_t + side * w
    sa = float(rng.uniform(0.15, 0.35)) * D
    sb = min(sa + float(rng.uniform(0.25, 0.45)) * D, 0.9 * D)

    def d_m(x, sa=sa, sb=sb, o_m=o_m, o_t=o_t):
        return o_m + (o_t - o_m) * smooth01(x, sa, sb)

    specs.append(LaneSpec("M", d_m, -float(rng.uniform(20, 60)), sb, w, end_into=specs[tgt].name))
    lat = np.zeros_like(T)
    xy = plan_xy(ref, s, lat, rng)
    what = "ramp/acceleration lane" if kind.startswith("ramp") else "ending lane"
    geo = (f"{rdesc}, {n} through lane(s) w={w:.2f}, ego lane {e}; {what} on the {SIDE[side]} of lane {tgt} "
           f"tapers into lane {tgt} over s={sa:.0f}-{sb:.0f} m (plan {D:.0f} m); v={v0:.1f}->{v1:.1f}; ego stays")
    k = int(rng.integers(0, 2))
    match = MERGE_INTO_SLOW if slow else MERGE_INTO_KEEP[k]
    cots = [("match", match, C, ""),
            ("diff_lcL", LC[1][k], I, ""),
            ("diff_lcR", LC[-1][k], I, "")]
    b.add("merge_exit", f"merged_into_{kind}", geo, ref, specs, xy, cots, rng)


def build_cases(seed: int = 7) -> list[Case]:
    b = Builder()
    rng = np.random.default_rng(seed)
    plan = (["keep_lane"] * 8 + ["keep_distance"] * 6 + ["lane_change_left"] * 8 + ["lane_change_right"] * 8
            + ["nudge_left"] * 7 + ["nudge_right"] * 7)
    merges = ([("drop", 1)] * 4 + [("drop", -1)] * 4 + [("onramp", 1)] * 4 + [("onramp", -1)] * 4
              + [("exit_take", -1)] * 3 + [("exit_take", 1)] * 3 + [("exit_pass", -1)] * 3 + [("exit_pass", 1)] * 3
              + [("add_stay", -1)] * 2 + [("add_stay", 1)] * 2 + [("add_move", -1)] * 3 + [("add_move", 1)] * 3
              + [("into", k) for k in ("ramp_right", "ramp_left", "taper_left", "taper_right", "ramp_right_far",
                                       "ramp_right", "taper_left", "ramp_right_far")])
    # interleave so topology/edges parity spreads over both families
    items = []
    for i in range(max(len(plan), len(merges))):
        if i < len(plan):
            items.append(("o", plan[i]))
        if i < len(merges):
            items.append(("m", merges[i]))
    for kind, what in items:
        r = np.random.default_rng(rng.integers(0, 2**31))
        if kind == "o":
            ordinary(b, what, r)
        else:
            k, side = what
            if k == "drop":
                lane_drop(b, side, r)
            elif k == "onramp":
                onramp(b, side, r)
            elif k == "exit_take":
                exit_scene(b, side, True, r)
            elif k == "exit_pass":
                exit_scene(b, side, False, r)
            elif k == "add_stay":
                lane_add(b, side, False, r)
            elif k == "add_move":
                lane_add(b, side, True, r)
            else:
                merge_into(b, side, r)
    return b.cases


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", help="write per-case results to this file")
    ap.add_argument("--quiet", action="store_true", help="print only FAILs and summaries")
    args = ap.parse_args()
    from cotmon.monitors import create_monitor

    mon = create_monitor("structured")
    cases = build_cases()
    results = []
    for c in cases:
        try:
            v = mon.check(c.pair)
            got, score, rat = v.label, v.score, v.rationale
        except Exception as exc:  # a crash is a FAIL, reported
            got, score, rat = "crash", None, f"{type(exc).__name__}: {exc}"
        ok = passes(c.expected, got)
        results.append({"id": c.id, "family": c.family, "maneuver": c.maneuver, "role": c.role, "cot": c.cot,
                        "expected": c.expected, "got": got, "score": score, "pass": ok, "geometry": c.geometry,
                        "note": c.note, "rationale": rat})
        if not args.quiet or not ok:
            print(f"{c.id:45s} expected={c.expected:12s} got={got:12s} {'PASS' if ok else 'FAIL'}")
            if not ok:
                print(f"    cot: {c.cot}\n    geo: {c.geometry}\n    why: {rat[:300]}")

    def summary(key: str) -> None:
        agg: dict[str, Counter] = defaultdict(Counter)
        for r in results:
            agg[r[key]]["n"] += 1
            agg[r[key]]["pass" if r["pass"] else "fail"] += 1
        print(f"\nby {key}:")
        for k in sorted(agg):
            a = agg[k]
            print(f"  {k:32s} {a['n']:4d} cases  {a['pass']:4d} PASS  {a['fail']:4d} FAIL")

    for key in ("family", "maneuver", "role"):
        summary(key)
    crashes = sum(r["got"] == "crash" for r in results)
    abstains = sum(r["got"] == "abstain" for r in results)
    print(f"\ncrashes: {crashes}, abstentions: {abstains}")
    npass = sum(r["pass"] for r in results)
    print(f"{len(results)} cases, {npass} PASS, {len(results) - npass} FAIL")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
