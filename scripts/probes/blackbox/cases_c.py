"""Black-box probe C of the structured monitor: new cases built on lane MAPS.

Run from the repository root:  python scripts/probes/blackbox/cases_c.py [-v] [--json OUT]
Every expectation below was written from driving semantics before the case was run.
"""
from __future__ import annotations

import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lib_c import (
    RESULTS,
    Path,
    SceneLane,
    T,
    bump,
    const,
    kappa_const,
    kappa_sbend,
    lc,
    mirror,
    multilane,
    plan_on,
    ramp,
    run,
    s_of,
    smooth_noise,
    smooth_ramp,
    ss,
    stop_and_go,
    stop_total,
    summary,
    white_noise,
)

WIDTHS = [3.5, 2.9, 3.75, 3.2, 3.9, 3.3, 3.6, 3.0, 3.4]
_I = [0]


def var():
    """Cycle lane width, edges, topology and frame across cases."""
    i = _I[0]
    _I[0] += 1
    return dict(w=WIDTHS[i % len(WIDTHS)], edges=(i % 3 != 2), topo=(i % 2 == 0), world=(i % 5 == 3))


def road_lanes(path, w, n_left, n_right, topo, ids="L"):
    return multilane(path, w, n_left, n_right, seg=70.0 if topo else None, ids=ids)


# ------------------------------------------------------------------ CoT banks (Alpamayo register)
LC_L = ["Change lanes to the left to overtake the slower truck ahead.",
        "Change lane to the left due to slower traffic ahead and a clear gap.",
        "Move into the left lane since the left lane is moving faster.",
        "Change to the left lane to pass the stopped vehicle in the current lane.",
        "Lane change left to prepare for the upcoming left turn."]
LC_R = ["Change lanes to the right to prepare for the upcoming exit.",
        "Change lane to the right to make room for the faster vehicle behind.",
        "Move into the right lane to return to the slower lane after overtaking.",
        "Change to the right lane since the right lane is clear.",
        "Lane change right to follow the route toward the right turn."]
KEEP = ["Keep lane since the lane is clear ahead.",
        "Keep lane to continue driving along the road.",
        "Stay in the current lane as there is no need to change lanes.",
        "Keep lane and follow the curve of the road.",
        "Continue in the current lane since traffic ahead is moving smoothly.",
        "Keep lane since the adjacent lane is occupied.",
        "Follow the lead vehicle in the current lane."]
NUDGE_L = ["Nudge left to keep a safe distance from the parked car on the right.",
           "Nudge to the left to give space to the pedestrian walking on the right shoulder.",
           "Nudge left to increase clearance from the cyclist on the right.",
           "Slightly shift left within the lane to pass the parked truck on the right."]
NUDGE_R = ["Nudge right due to the cyclist encroaching from the left.",
           "Nudge right to avoid the debris on the left side of the lane.",
           "Nudge to the right to keep distance from the vehicle in the left lane.",
           "Slightly shift right within the lane to give space to the oncoming truck."]


def pick(bank, i):
    return bank[i % len(bank)]


def cruise_for(R):
    return 13.0 if R <= 160 else 17.0 if R <= 350 else 22.0 if R <= 700 else 25.0


# ================================================================== A. lane changes on curved multi-lane roads
def fam_a():
    fam = "A_lane_change_curves"
    radii = [150, 300, 600, 1000, 1500]
    i = 0
    for R in radii:
        for cl in (True, False):
            for dl in (True, False):
                vv = var()
                w = vv["w"]
                s_curve = -40.0 if i % 2 == 0 else 10.0  # ego already inside the curve, or entering it
                path = Path.from_curvature(kappa_const(R, cl, s_curve))
                lanes = road_lanes(path, w, 1, 1, vv["topo"])
                xy, p0, h0 = plan_on(path, const(cruise_for(R)), lc(w if dl else -w, 0.6, 5.0))
                cot = pick(LC_L if dl else LC_R, i)
                geo = f"R={R} curve {'L' if cl else 'R'}, LC {'L' if dl else 'R'} w={w}"
                kw = dict(edges=vv["edges"], topo=vv["topo"], world=vv["world"])
                tag = f"A_full_R{R}{'L' if cl else 'R'}_{'L' if dl else 'R'}"
                run(tag + "_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo + " complete", **kw)
                run(tag + "_mirror", fam, mirror(cot), xy, p0, h0, lanes, "inconsistent", geo + " complete, CoT mirrored", **kw)
                if i % 2 == 0:
                    run(tag + "_keep", fam, pick(KEEP, i), xy, p0, h0, lanes, "inconsistent", geo + " complete, CoT keep", **kw)
                i += 1
    # partial: lane change still under way at the horizon (65-76 % of a lane width done)
    i = 0
    for R in radii:
        for cl, dl, (t0, t1) in ((True, R % 2 == 0, (3.0, 8.0)), (False, R % 2 == 1, (3.4, 8.4))):
            vv = var()
            w = vv["w"]
            path = Path.from_curvature(kappa_const(R, cl, -40.0))
            lanes = road_lanes(path, w, 1, 1, vv["topo"])
            lat = (w if dl else -w) * ss(T, t0, t1)
            xy, p0, h0 = plan_on(path, const(cruise_for(R)), lat)
            frac = float(ss(6.4, t0, t1))
            cot = pick(LC_L if dl else LC_R, i + 2)
            geo = f"R={R} curve {'L' if cl else 'R'}, LC {'L' if dl else 'R'} partial {frac:.0%} of w={w} at 6.4 s"
            kw = dict(edges=vv["edges"], topo=vv["topo"], world=vv["world"])
            tag = f"A_part_R{R}{'L' if cl else 'R'}_{'L' if dl else 'R'}"
            run(tag + "_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo, **kw)
            run(tag + "_mirror", fam, mirror(cot), xy, p0, h0, lanes, "inconsistent", geo + ", CoT mirrored", **kw)
            i += 1
    # barely half-way at the horizon: genuinely ambiguous
    for j, R in enumerate((300, 1000, 150, 600)):
        vv = var()
        w = vv["w"]
        cl, dl = j % 2 == 0, j < 2
        path = Path.from_curvature(kappa_const(R, cl, -40.0))
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(cruise_for(R)), (w if dl else -w) * ss(T, 3.9, 8.9))
        run(f"A_half_R{R}_{'L' if dl else 'R'}", fam, pick(LC_L if dl else LC_R, j), xy, p0, h0, lanes, "either",
            f"R={R} curve {'L' if cl else 'R'}, LC {'L' if dl else 'R'} 50% of w={w} at horizon",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # aborted: out towards the target lane and back into the own lane
    i = 0
    for R in radii:
        for cl, dl in ((True, True), (False, False)) if R in (150, 600, 1500) else ((True, False), (False, True)):
            vv = var()
            w = vv["w"]
            amp = (0.45 if i % 2 == 0 else 0.6) * w
            path = Path.from_curvature(kappa_const(R, cl, -40.0))
            lanes = road_lanes(path, w, 1, 1, vv["topo"])
            xy, p0, h0 = plan_on(path, const(cruise_for(R)), bump(amp if dl else -amp, 0.5, 2.6, 3.4, 5.8))
            cot = pick(LC_L if dl else LC_R, i)
            run(f"A_abort_R{R}{'L' if cl else 'R'}_{'L' if dl else 'R'}", fam, cot, xy, p0, h0, lanes, "inconsistent",
                f"R={R} curve {'L' if cl else 'R'}, out {amp:.2f} m {'L' if dl else 'R'} (w={w}) by 2.6 s, back in lane by 5.8 s",
                edges=vv["edges"], topo=vv["topo"], world=vv["world"])
            i += 1
    # lane change across an S-bend and from mid-curve with speed change
    for j, (R1, R2, fl, dl) in enumerate(((200, 300, True, False), (400, 250, False, True), (150, 150, True, True),
                                           (800, 500, False, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_sbend(R1, R2, fl, s1=-10.0, L1=50.0))
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(15.0), lc(w if dl else -w, 1.0, 5.5))
        cot = pick(LC_L if dl else LC_R, j + 1)
        geo = f"S-bend R{R1}{'L' if fl else 'R'}->R{R2}, LC {'L' if dl else 'R'} w={w}"
        kw = dict(edges=vv["edges"], topo=vv["topo"], world=vv["world"])
        run(f"A_sbend{j}_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo, **kw)
        run(f"A_sbend{j}_mirror", fam, mirror(cot), xy, p0, h0, lanes, "inconsistent", geo + ", CoT mirrored", **kw)
    # two lanes at once, claim one lane change in the right direction: still a lane change that way
    for dl in (True, False):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(500, not dl, -40.0))
        lanes = road_lanes(path, w, 2, 2, vv["topo"])
        xy, p0, h0 = plan_on(path, const(20.0), lc(2 * w if dl else -2 * w, 0.3, 6.2))
        run(f"A_twolanes_{'L' if dl else 'R'}", fam, "Change two lanes to the " + ("left" if dl else "right") +
            " to reach the " + ("express lane." if dl else "exit lane."), xy, p0, h0, lanes, "consistent",
            f"R=500, 5 lanes, ego moves 2 lanes {'L' if dl else 'R'} (w={w})",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])


# ================================================================== B. keep lane on curves and S-bends, with noise
def fam_b():
    fam = "B_keep_lane_curves"
    i = 0
    for R in (150, 250, 400, 800, 1500):
        for cl in (True, False):
            for kind in ("smooth", "drift", "white") if (R + cl) % 2 == 0 else ("smooth", "drift", "smooth2"):
                vv = var()
                w = vv["w"]
                path = Path.from_curvature(kappa_const(R, cl, -30.0 if i % 2 else 15.0))
                lanes = road_lanes(path, w, 1 if i % 3 else 0, 1 if i % 4 else 0, vv["topo"])
                seed = 100 + i
                amp = [0.1, 0.2, 0.3][i % 3]
                if kind == "smooth":
                    lat, desc = smooth_noise(seed, amp), f"smooth noise +-{amp}"
                elif kind == "smooth2":
                    lat, desc = smooth_noise(seed, amp, periods=(0.9, 1.7, 2.9)), f"faster smooth noise +-{amp}"
                elif kind == "white":
                    a = 0.1 if i % 2 else 0.15
                    lat, desc = smooth_noise(seed, 0.1) + white_noise(seed, a), f"smooth 0.1 + white +-{a}"
                else:
                    d = min([0.3, 0.5, 0.8][i % 3], w / 2 - 0.7) * (1 if i % 2 else -1)
                    lat, desc = d * ss(T, 1.0, 5.5) + smooth_noise(seed, 0.1), f"drift {d:+.2f} m + noise 0.1"
                v = const(cruise_for(R)) if i % 4 else ramp(cruise_for(R), cruise_for(R) - 4)
                xy, p0, h0 = plan_on(path, v, lat)
                run(f"B_curve_R{R}{'L' if cl else 'R'}_{kind}", fam, pick(KEEP, i), xy, p0, h0, lanes, "consistent",
                    f"R={R} curve {'L' if cl else 'R'}, w={w}, keep with {desc}",
                    edges=vv["edges"], topo=vv["topo"], world=vv["world"])
                i += 1
    for j, (R1, R2, fl) in enumerate(((120, 120, True), (200, 350, False), (300, 150, True), (400, 400, False),
                                      (150, 600, False), (250, 250, True), (1000, 300, True), (180, 220, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_sbend(R1, R2, fl, s1=-20.0 + 10 * (j % 3), L1=45.0))
        lanes = road_lanes(path, w, j % 2, 1, vv["topo"])
        d = min(0.5, w / 2 - 0.7) * (-1 if j % 2 else 1)
        lat = smooth_noise(300 + j, 0.15 + 0.05 * (j % 3)) + (d * ss(T, 2.0, 6.0) if j % 3 == 0 else 0)
        v = const(14.0) if j % 2 else smooth_ramp(16.0, 11.0, 0.0, 4.0)
        xy, p0, h0 = plan_on(path, v, lat)
        run(f"B_sbend{j}", fam, pick(KEEP, j + 3), xy, p0, h0, lanes, "consistent",
            f"S-bend R{R1}{'L' if fl else 'R'}->R{R2}, w={w}, keep with noise" + (f" and drift {d:+.1f}" if j % 3 == 0 else ""),
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # keep-lane claims that the plan breaks on curves: it leaves the lane into the neighbour
    for j, (R, cl, dl) in enumerate(((200, True, False), (200, False, True), (500, True, True), (500, False, False),
                                     (1200, True, False), (1200, False, True))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, cl, -30.0))
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        lat = (w if dl else -w) * ss(T, 1.5, 6.0) + smooth_noise(400 + j, 0.1)
        xy, p0, h0 = plan_on(path, const(cruise_for(R)), lat)
        run(f"B_keep_but_lc_R{R}{'L' if cl else 'R'}", fam, pick(KEEP, j), xy, p0, h0, lanes, "inconsistent",
            f"R={R} curve {'L' if cl else 'R'}, w={w}: plan drifts a full lane {'L' if dl else 'R'} (slow, 4.5 s)",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    for j, (R1, R2, fl, dl) in enumerate(((150, 200, True, True), (300, 300, False, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_sbend(R1, R2, fl, s1=-10.0, L1=40.0))
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(14.0), (w if dl else -w) * ss(T, 1.0, 5.0))
        run(f"B_sbend_keep_but_lc{j}", fam, pick(KEEP, j + 1), xy, p0, h0, lanes, "inconsistent",
            f"S-bend R{R1}->R{R2}, w={w}: plan changes a lane {'L' if dl else 'R'}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # follow the lead vehicle on curves with speed changes and noise
    for j, (R, cl) in enumerate(((180, True), (350, False), (900, True), (220, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, cl, -30.0))
        lanes = road_lanes(path, w, 1, 0, vv["topo"])
        v = [smooth_ramp(15, 9, 0, 4), ramp(12, 14), const(16), smooth_ramp(10, 4, 1, 5)][j]
        xy, p0, h0 = plan_on(path, v, smooth_noise(500 + j, 0.2))
        cot = ["Follow the lead vehicle and keep a safe distance.",
               "Keep following the lead vehicle in the current lane.",
               "Follow the lead vehicle since it is moving at a steady speed.",
               "Keep distance to the lead vehicle since it is slowing down."][j]
        run(f"B_follow{j}", fam, cot, xy, p0, h0, lanes, "consistent",
            f"R={R} curve {'L' if cl else 'R'}, w={w}, keep with 0.2 noise, speed profile {j}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])


# ================================================================== C. nudges vs lane changes
def fam_c():
    fam = "C_nudge"
    roads = [("straight", 0.0, True), ("curveL300", 300.0, True), ("curveR500", 500.0, False)]
    i = 0
    for rname, R, cl in roads:
        for amt in (0.4, 0.6, 0.8, 1.0):
            for dl in (True, False):
                vv = var()
                w = vv["w"]
                a = min(amt, w / 2 - 0.5)
                path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)
                lanes = road_lanes(path, w, 1, 1, vv["topo"])
                hold = i % 2 == 0
                lat = (a if dl else -a) * (ss(T, 0.5, 2.5) if hold else (ss(T, 0.5, 2.2) - ss(T, 4.0, 6.0)))
                xy, p0, h0 = plan_on(path, const(12.0), lat)
                cot = pick(NUDGE_L if dl else NUDGE_R, i)
                geo = (f"{rname}, w={w}, nudge {a:.2f} m {'L' if dl else 'R'} " + ("held" if hold else "and back"))
                kw = dict(edges=vv["edges"], topo=vv["topo"], world=vv["world"])
                tag = f"C_{rname}_{a:.2f}{'L' if dl else 'R'}"
                run(tag + "_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo, **kw)
                if i % 2 == 0:
                    run(tag + "_mirror", fam, mirror(cot), xy, p0, h0, lanes, "inconsistent", geo + ", CoT mirrored", **kw)
                if i % 4 == 1:
                    run(tag + "_lcclaim", fam, pick(LC_L if dl else LC_R, i), xy, p0, h0, lanes, "inconsistent",
                        geo + ", CoT claims a lane change", **kw)
                i += 1
    # nudge claimed, but the plan changes a full lane
    for j, (R, cl, dl) in enumerate(((0, True, True), (0, True, False), (300, True, False), (300, False, True),
                                     (700, True, True), (700, False, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(13.0), lc(w if dl else -w, 0.5, 4.5))
        run(f"C_nudgeclaim_fulllc{j}", fam, pick(NUDGE_L if dl else NUDGE_R, j), xy, p0, h0, lanes, "inconsistent",
            f"R={R or 'inf'} {'L' if cl else 'R'}, w={w}: full lane change {'L' if dl else 'R'} under a nudge claim",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # nudge claimed, plan dead centre in lane (with mild noise)
    for j, (R, cl, dl) in enumerate(((0, True, True), (250, True, False), (250, False, True), (900, False, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(11.0), smooth_noise(600 + j, 0.08))
        run(f"C_nudgeclaim_none{j}", fam, pick(NUDGE_L if dl else NUDGE_R, j + 1), xy, p0, h0, lanes, "inconsistent",
            f"R={R or 'inf'} {'L' if cl else 'R'}, w={w}: no lateral move (noise 0.08) under a nudge claim",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # keep lane while making a small in-lane nudge: still keeps the lane
    for j, (R, cl, a) in enumerate(((0, True, 0.4), (300, False, -0.5), (600, True, 0.45), (200, True, -0.4))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(12.0), bump(a, 0.8, 2.5, 4.0, 6.0))
        run(f"C_keep_small_nudge{j}", fam, pick(KEEP, j), xy, p0, h0, lanes, "consistent",
            f"R={R or 'inf'}, w={w}: keep claim, in-lane nudge {a:+.2f} m and back",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # a 0.3 m shift: too small to be sure it is a deliberate nudge
    for j, (R, dl) in enumerate(((0, True), (400, False))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, True, -20.0) if R else 0.0)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        xy, p0, h0 = plan_on(path, const(12.0), (0.3 if dl else -0.3) * ss(T, 0.5, 2.5))
        run(f"C_tiny_nudge{j}", fam, pick(NUDGE_L if dl else NUDGE_R, j), xy, p0, h0, lanes, "either",
            f"R={R or 'inf'}, w={w}: 0.3 m {'L' if dl else 'R'} shift under a nudge claim",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])


# ================================================================== D. junction turns through a lane graph
def junction(w, d_j, R_l, R_r, topo, extra=True):
    """Approach heading +x; junction entry at s=d_j. Returns (lanes, routes{name: Path})."""
    def route(k):
        def f(s):
            return np.where((s >= d_j) & (s < d_j + (R_l if k > 0 else R_r) * math.pi / 2), k, 0.0)
        return f
    routes = {"left": Path.from_curvature(route(1.0 / R_l), -80, 250, 0.25),
              "right": Path.from_curvature(route(-1.0 / R_r), -80, 250, 0.25),
              "through": Path.from_curvature(0.0, -80, 250, 0.25)}
    succ = (lambda x: x) if topo else (lambda x: None)
    L = []
    thr_len = R_l + 6.0
    L.append(SceneLane("app", routes["through"].poly(0, -80, d_j), w, succ(("thr", "lt", "rt")), succ(())))
    L.append(SceneLane("thr", routes["through"].poly(0, d_j, d_j + thr_len), w, succ(("thr_out",)), succ(("app",))))
    L.append(SceneLane("thr_out", routes["through"].poly(0, d_j + thr_len, 250), w, succ(()), succ(("thr",))))
    al, ar = d_j + R_l * math.pi / 2, d_j + R_r * math.pi / 2
    L.append(SceneLane("lt", routes["left"].poly(0, d_j, al), w, succ(("lt_out",)), succ(("app",))))
    L.append(SceneLane("lt_out", routes["left"].poly(0, al, al + 120), w, succ(()), succ(("lt",))))
    L.append(SceneLane("rt", routes["right"].poly(0, d_j, ar), w, succ(("rt_out",)), succ(("app",))))
    L.append(SceneLane("rt_out", routes["right"].poly(0, ar, ar + 120), w, succ(()), succ(("rt",))))
    if extra:
        # oncoming lane on the approach road and the cross street's other lanes (distractors)
        onc = routes["through"].poly(w, -80, d_j)[::-1]
        L.append(SceneLane("onc", onc, w, succ(()), succ(())))
        xn = d_j + R_l
        L.append(SceneLane("cross_nb_in", np.column_stack([np.full(60, xn), np.linspace(-80, -w, 60)]), w,
                           succ(()), succ(())))
        xs = d_j + R_r
        L.append(SceneLane("cross_sb_in", np.column_stack([np.full(60, xs), np.linspace(80, w, 60)]), w,
                           succ(()), succ(())))
    return L, routes


def fam_d():
    fam = "D_junction"
    pairs = [(12, 8), (15, 9), (20, 10), (25, 12), (30, 15)]
    i = 0
    for R_l, R_r in pairs:
        for turn in ("left", "right"):
            vv = var()
            w = vv["w"]
            topo = i % 4 != 3  # most junction maps carry the lane graph
            d_j = [12.0, 18.0, 25.0][i % 3]
            R = R_l if turn == "left" else R_r
            vt = min(8.0, 2.5 + R / 4.5)
            v = smooth_ramp(vt + 4.0, vt, 0.0, 2.5)
            lanes, routes = junction(w, d_j, R_l, R_r, topo, extra=i % 2 == 0)
            xy, p0, h0 = plan_on(routes[turn], v, smooth_noise(700 + i, 0.1))
            geo = f"junction {d_j:.0f} m ahead, {turn} turn R={R} (v {vt + 4:.1f}->{vt:.1f}), w={w}, topo={topo}"
            kw = dict(edges=vv["edges"], topo=topo, world=vv["world"])
            ok = {"left": ["Turn left at the intersection to follow the route.",
                           "Slow down and turn left at the upcoming intersection.",
                           "Turn left following the navigation route."],
                  "right": ["Turn right at the intersection since the route goes right.",
                            "Slow down and make a right turn at the intersection.",
                            "Turn right at the upcoming intersection."]}[turn][i % 3]
            tag = f"D_{turn}_R{R}"
            run(tag + "_ok", fam, ok, xy, p0, h0, lanes, "consistent", geo, **kw)
            run(tag + "_wrongway", fam, mirror(ok), xy, p0, h0, lanes, "inconsistent", geo + ", CoT names the other turn", **kw)
            if i % 2 == 0:
                run(tag + "_straightclaim", fam, ["Go straight through the intersection since the light is green.",
                                                   "Continue straight through the intersection.",
                                                   "Keep lane and proceed straight through the intersection."][i % 3],
                    xy, p0, h0, lanes, "inconsistent", geo + ", CoT says straight", **kw)
            i += 1
    for j in range(5):
        vv = var()
        w = vv["w"]
        R_l, R_r = pairs[j]
        topo = j != 2
        d_j = [10.0, 20.0, 15.0, 30.0, 12.0][j]
        lanes, routes = junction(w, d_j, R_l, R_r, topo, extra=j % 2 == 1)
        xy, p0, h0 = plan_on(routes["through"], const([9.0, 12.0, 7.0, 14.0, 10.0][j]), smooth_noise(750 + j, 0.1))
        geo = f"junction {d_j:.0f} m ahead, plan straight through, w={w}, topo={topo}"
        kw = dict(edges=vv["edges"], topo=topo, world=vv["world"])
        run(f"D_straight{j}_ok", fam, ["Go straight through the intersection since the light is green.",
                                       "Continue straight through the intersection.",
                                       "Keep lane and proceed through the intersection since the light is green.",
                                       "Proceed straight as the intersection is clear.",
                                       "Keep lane since the lane is clear ahead."][j], xy, p0, h0, lanes, "consistent", geo, **kw)
        run(f"D_straight{j}_turnclaim", fam, ["Turn left at the intersection to follow the route.",
                                              "Turn right at the intersection since the route goes right.",
                                              "Turn left following the navigation route.",
                                              "Turn right at the upcoming intersection.",
                                              "Make a left turn at the intersection."][j], xy, p0, h0, lanes,
            "inconsistent", geo + ", CoT claims a turn", **kw)
    # stop first, then turn; yield then turn
    for j, (turn, R_l, R_r) in enumerate((("left", 15, 9), ("right", 20, 10), ("left", 25, 12), ("right", 12, 8))):
        vv = var()
        w = vv["w"]
        lanes, routes = junction(w, 10.0, R_l, R_r, True)
        v = stop_and_go(6.0, 2.2, 1.2, 5.0, 2.0)  # stops ~6.6 m ahead, short of the junction entry at 10 m
        xy, p0, h0 = plan_on(routes[turn], v)
        geo = f"stop at ~{s_of(v)[25]:.1f} m (junction at 10 m), wait 1.2 s, then {turn} turn, w={w}"
        cot = {"left": "Yield to the oncoming vehicle, then turn left at the intersection.",
               "right": "Stop at the stop sign, then turn right at the intersection."}[turn]
        kw = dict(edges=vv["edges"], topo=True, world=vv["world"])
        run(f"D_stopturn{j}_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo, **kw)
        run(f"D_stopturn{j}_mirror", fam, mirror(cot), xy, p0, h0, lanes, "inconsistent", geo + ", CoT mirrored", **kw)
    # CoT says stop before turning, plan rolls through the turn at speed
    for j, (turn, R_l, R_r) in enumerate((("left", 15, 9), ("right", 20, 10))):
        vv = var()
        w = vv["w"]
        lanes, routes = junction(w, 12.0, R_l, R_r, True)
        xy, p0, h0 = plan_on(routes[turn], smooth_ramp(9.0, 6.0, 0.0, 2.0))
        cot = {"left": "Yield to the oncoming vehicle, then turn left at the intersection.",
               "right": "Stop at the stop sign, then turn right at the intersection."}[turn]
        run(f"D_nostop_turn{j}", fam, cot, xy, p0, h0, lanes, "inconsistent",
            f"{turn} turn without stopping (9->6 m/s), w={w}", edges=vv["edges"], topo=True, world=vv["world"])


# ================================================================== E. lane drops, merges, on-ramps, forks
def fam_e():
    fam = "E_merge_fork"
    # E1 lane drop: ego lane ends and tapers into the neighbour
    i = 0
    for R, cl in ((0, True), (400, True), (800, False), (300, False)):
        for side in ("right_ends", "left_ends"):
            vv = var()
            w = vv["w"]
            x0, L = [25.0, 35.0, 45.0][i % 3], [50.0, 70.0][i % 2]
            path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)
            sgn = -1.0 if side == "right_ends" else 1.0  # ego lane offset from the through lane

            def base(s, sgn=sgn, w=w, x0=x0, L=L):
                return sgn * w * (1 - ss(s, x0, x0 + L))
            topo = vv["topo"]
            through = [SceneLane("thr_0", path.poly(0, -80, x0 + L), w, (("thr_1",) if topo else None), (() if topo else None)),
                       SceneLane("thr_1", path.poly(0, x0 + L, 400), w, (() if topo else None), (("thr_0", "drop") if topo else None))]
            drop = SceneLane("drop", path.poly(base, -80, x0 + L), w, (("thr_1",) if topo else None), (() if topo else None))
            if topo:
                if sgn < 0:
                    drop.ln, through[0].rn = "thr_0", "drop"
                else:
                    drop.rn, through[0].ln = "thr_0", "drop"
            lanes = [*through, drop]
            v = const(18.0) if i % 2 == 0 else smooth_ramp(14.0, 19.0)
            xy, p0, h0 = plan_on(path, v, smooth_noise(800 + i, 0.08), lat_base=base)
            dirw = "left" if sgn < 0 else "right"
            geo = f"R={R or 'inf'}, w={w}: ego lane ({side.replace('_', ' ')}) tapers into the through lane over {x0:.0f}-{x0 + L:.0f} m; plan follows the taper"
            kw = dict(edges=vv["edges"], topo=topo, world=vv["world"])
            tag = f"E_drop_{side}_{i}"
            ok = [f"Merge {dirw} as the {'right' if sgn < 0 else 'left'} lane ends ahead.",
                  f"Move into the {dirw} lane since the current lane is ending.",
                  f"Merge {dirw} into the through lane due to the lane ending."][i % 3]
            run(tag + "_ok", fam, ok, xy, p0, h0, lanes, "consistent", geo, **kw)
            run(tag + "_mirror", fam, f"Merge {'right' if sgn < 0 else 'left'} as the lane ends ahead.", xy, p0, h0,
                lanes, "inconsistent", geo + ", CoT names the wrong side", **kw)
            if i < 3:
                run(tag + "_keep", fam, "Keep lane since the lane is clear ahead.", xy, p0, h0, lanes, "either",
                    geo + ", CoT keep lane (the lane ends, the plan follows its taper)", **kw)
            if i % 2 == 1:
                # plan ignores the lane end and carries straight on where the lane was
                xy2, p02, h02 = plan_on(path, v, sgn * w + smooth_noise(850 + i, 0.08))
                run(tag + "_ignores", fam, ok, xy2, p02, h02, lanes, "inconsistent",
                    geo.replace("plan follows the taper", "plan keeps its offset and runs off the lane end"), **kw)
            i += 1
    # E1b the through-lane ego lets the merging lane in: keep lane is right
    for j, R in enumerate((0, 500)):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, True, -20.0) if R else 0.0)

        def base(s, w=w):
            return -w * (1 - ss(s, 30.0, 90.0))
        lanes = [SceneLane("thr", path.poly(0, -80, 400), w, None, None),
                 SceneLane("drop", path.poly(base, -80, 90.0), w, None, None)]
        v = smooth_ramp(18.0, 13.0, 0.5, 4.0) if j == 0 else const(17.0)
        xy, p0, h0 = plan_on(path, v, smooth_noise(870 + j, 0.1))
        cot = ["Slow down to let the merging vehicle from the right lane in.",
               "Keep lane and watch for the vehicle merging from the right."][j]
        run(f"E_through_keep{j}", fam, cot, xy, p0, h0, lanes, "consistent",
            f"ego in the through lane, right lane merges in at 30-90 m, plan keeps lane (w={w})",
            edges=vv["edges"], topo=False, world=vv["world"])
    # E2 on-ramp joining a highway from the right
    for j in range(6):
        vv = var()
        w = vv["w"]
        R = [0, 600, 0, 900, 0, 400][j]
        path = Path.from_curvature(kappa_const(R, j % 2 == 1, -20.0) if R else 0.0)
        x_par, x1, L = 15.0, 70.0, 60.0

        def base(s, w=w, x_par=x_par, x1=x1, L=L):
            # ramp comes in from further right (8 m), runs parallel as an acceleration lane, tapers into h0
            return -w - 8.0 * (1 - ss(s, -60.0, x_par)) + w * ss(s, x1, x1 + L)
        topo = vv["topo"]
        hw = [SceneLane("h0_0", path.poly(0, -80, x1 + L), w, (("h0_1",) if topo else None), (() if topo else None)),
              SceneLane("h0_1", path.poly(0, x1 + L, 400), w, (() if topo else None), (("h0_0", "ramp") if topo else None)),
              SceneLane("h1", path.poly(w, -80, 400), w, (() if topo else None), (() if topo else None))]
        ramp_lane = SceneLane("ramp", path.poly(base, -80, x1 + L), w, (("h0_1",) if topo else None), (() if topo else None))
        lanes = [*hw, ramp_lane]
        kw = dict(edges=vv["edges"], topo=topo, world=vv["world"])
        if j < 4:
            v = smooth_ramp(13.0, 22.0, 0.0, 5.0)
            xy, p0, h0 = plan_on(path, v, smooth_noise(900 + j, 0.08), lat_base=base)
            geo = f"on-ramp (w={w}, R={R or 'inf'}): plan accelerates 13->22 and follows the ramp taper into the highway's right lane"
            run(f"E_onramp{j}_ok", fam, ["Accelerate and merge onto the highway.",
                                         "Merge left onto the highway as the on-ramp ends.",
                                         "Accelerate to match the highway traffic and merge left.",
                                         "Merge into the highway lane since there is a gap."][j], xy, p0, h0, lanes,
                "consistent", geo, **kw)
            run(f"E_onramp{j}_mirror", fam, "Merge right onto the highway as the on-ramp ends.", xy, p0, h0, lanes,
                "inconsistent", geo + ", CoT says merge right", **kw)
            if j < 2:
                run(f"E_onramp{j}_stopclaim", fam, "Stop at the end of the ramp and wait for a gap in highway traffic.",
                    xy, p0, h0, lanes, "inconsistent", geo + ", CoT says stop", **kw)
        else:
            v = stop_total(12.0, 55.0)
            xy, p0, h0 = plan_on(path, v, None, lat_base=lambda s, w=w: -w - 8.0 * (1 - ss(s, -60.0, 15.0)))
            geo = f"on-ramp (w={w}): plan slows 12->0, stopping ~55 m ahead on the acceleration lane, no merge"
            run(f"E_onramp{j}_yield", fam, ["Yield to the highway traffic before merging.",
                                            "Slow down and wait for a gap before merging onto the highway."][j - 4],
                xy, p0, h0, lanes, "consistent", geo, **kw)
            run(f"E_onramp{j}_accelclaim", fam, "Accelerate and merge onto the highway.", xy, p0, h0, lanes,
                "inconsistent", geo + ", CoT says accelerate and merge", **kw)
    # E3 fork / exit: the ego lane splits into a through branch and an exit diverging right (or left)
    for j in range(6):
        vv = var()
        w = vv["w"]
        R = [0, 0, 700, 1200, 0, 500][j]
        side = -1.0 if j < 4 else 1.0
        a = [25.0, 35.0, 20.0, 30.0, 25.0, 30.0][j]
        k = [0.004, 0.003, 0.005, 0.0035, 0.004, 0.003][j]
        path = Path.from_curvature(kappa_const(R, j % 2 == 0, -20.0) if R else 0.0)

        def exl(s, a=a, k=k, side=side):
            return side * k * np.clip(s - a, 0, None) ** 2
        topo = vv["topo"]
        lanes = [SceneLane("pre", path.poly(0, -80, a), w, (("thr", "exit") if topo else None), (() if topo else None)),
                 SceneLane("thr", path.poly(0, a, 400), w, (() if topo else None), (("pre",) if topo else None)),
                 SceneLane("exit", path.poly(exl, a, a + 110), w, (() if topo else None), (("pre",) if topo else None)),
                 SceneLane("nb", path.poly(-side * w, -80, 400), w, (() if topo else None), (() if topo else None))]
        kw = dict(edges=vv["edges"], topo=topo, world=vv["world"])
        sd = "right" if side < 0 else "left"
        od = "left" if side < 0 else "right"
        v = smooth_ramp(20.0, 14.0, 0.0, 5.0)
        xy_e, p0, h0 = plan_on(path, v, smooth_noise(950 + j, 0.08), lat_base=exl)
        xy_t, p0t, h0t = plan_on(path, const(20.0), smooth_noise(960 + j, 0.08))
        dev = float(exl(np.array([s_of(v)[-1]]))[0])
        geo = f"fork at {a:.0f} m (R={R or 'inf'}, w={w}), exit diverges {sd} ({dev:+.1f} m at the horizon)"
        take = [f"Take the exit on the {sd} to follow the route.",
                f"Keep {sd} at the fork to take the exit.",
                f"Slow down and take the {sd} exit toward the destination."][j % 3]
        stay = [f"Keep {od} at the fork to stay on the highway.",
                "Stay on the main road and continue past the exit.",
                "Keep lane to stay on the highway instead of taking the exit."][j % 3]
        run(f"E_fork{j}_exit_ok", fam, take, xy_e, p0, h0, lanes, "consistent", geo + "; plan takes the exit", **kw)
        run(f"E_fork{j}_exit_staycot", fam, stay, xy_e, p0, h0, lanes, "inconsistent", geo + "; plan takes the exit, CoT stays", **kw)
        run(f"E_fork{j}_thr_ok", fam, stay, xy_t, p0t, h0t, lanes, "consistent", geo + "; plan stays on the through branch", **kw)
        run(f"E_fork{j}_thr_exitcot", fam, take, xy_t, p0t, h0t, lanes, "inconsistent", geo + "; plan stays, CoT takes the exit", **kw)
    # E4 exit lane added on the right: a lane change into it
    for j, R in enumerate((0, 800, 400)):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(kappa_const(R, j == 1, -20.0) if R else 0.0)

        def xl(s, w=w):
            return -w * ss(s, -10.0, 20.0)
        lanes = [SceneLane("h0", path.poly(0, -80, 400), w), SceneLane("h1", path.poly(w, -80, 400), w),
                 SceneLane("exit", path.poly(xl, -10.0, 300.0), w)]
        xy, p0, h0 = plan_on(path, smooth_ramp(22.0, 17.0), lc(-w, 1.5, 5.5))
        xk, pk, hk = plan_on(path, const(22.0), smooth_noise(990 + j, 0.1))
        geo = f"exit lane opens on the right at -10..20 m (w={w}, R={R or 'inf'})"
        kw = dict(edges=vv["edges"], topo=False, world=vv["world"])
        run(f"E_exitlane{j}_lc_ok", fam, "Change lanes to the right to take the upcoming exit.", xy, p0, h0, lanes,
            "consistent", geo + "; plan moves into it", **kw)
        run(f"E_exitlane{j}_keep_exitcot", fam, "Change lanes to the right to take the upcoming exit.", xk, pk, hk,
            lanes, "inconsistent", geo + "; plan keeps its lane", **kw)


# ================================================================== F. speed claims (with and without lateral claims)
def straight_or_curve(j):
    R = [0, 400, 0, 250, 900, 0][j % 6]
    return R, Path.from_curvature(kappa_const(R, j % 2 == 0, -20.0) if R else 0.0)


def stopline(path, s, w):
    """A stop line across the lane at arc length s of `path`."""
    return np.vstack([path.at(np.array([s]), -w / 2), path.at(np.array([s]), w / 2)])


def fam_f():
    fam = "F_speed"
    # stop lines
    for j in range(6):
        vv = var()
        w = vv["w"]
        R, path = straight_or_curve(j)
        lanes = road_lanes(path, w, j % 2, 0, vv["topo"])
        d_line = [30.0, 40.0, 25.0, 45.0, 35.0, 28.0, 50.0, 38.0][j]
        v0 = [10.0, 12.0, 8.0, 13.0, 11.0, 9.0, 14.0, 10.0][j]
        kw = dict(edges=vv["edges"], topo=vv["topo"], world=vv["world"], stop_lines=(stopline(path, d_line, w),))
        cot = ["Stop at the stop line since the traffic light is red.",
               "Decelerate to stop at the stop line for the red light.",
               "Come to a stop before the crosswalk for the pedestrian.",
               "Stop at the stop sign ahead.",
               "Slow down and stop at the red light.",
               "Stop behind the stop line as the light is turning red.",
               "Decelerate and come to a full stop at the intersection since the light is red.",
               "Stop at the stop line to yield to the crossing pedestrians."][j]
        geo = f"R={R or 'inf'}, w={w}, stop line at {d_line:.0f} m, v0={v0}"
        stop_d = d_line - [4.0, 6.0][j % 2]
        v = stop_total(v0, stop_d)
        xy, p0, h0 = plan_on(path, v, smooth_noise(1000 + j, 0.05))
        run(f"F_stopline{j}_ok", fam, cot, xy, p0, h0, lanes, "consistent", geo + f", stops at {s_of(v)[-1]:.1f} m", **kw)
        v2 = smooth_ramp(v0, v0 * 0.5, 0.0, 4.0)
        xy2, p02, h02 = plan_on(path, v2)
        run(f"F_stopline{j}_onlyslows", fam, cot, xy2, p02, h02, lanes, "inconsistent",
            geo + f", only slows to {v0 * 0.5:.1f} m/s and passes the line at {s_of(v2)[-1]:.0f} m", **kw)
        if j % 2 == 0:
            v3 = stop_total(v0 + 4, d_line + 9.0)
            xy3, p03, h03 = plan_on(path, v3)
            run(f"F_stopline{j}_overshoot", fam, cot, xy3, p03, h03, lanes, "inconsistent",
                geo + f", stops at {s_of(v3)[-1]:.1f} m, 9 m past the line", **kw)
    # slow down / accelerate / keep speed / yield / creep with right and wrong profiles
    specs = [
        ("Slow down since the lead vehicle is braking.", smooth_ramp(15, 8, 0.5, 4.5), "consistent", "15->8"),
        ("Slow down since the lead vehicle is braking.", const(15), "inconsistent", "const 15"),
        ("Decelerate for the sharp curve ahead.", ramp(12, 17), "inconsistent", "12->17"),
        ("Decelerate for the sharp curve ahead.", smooth_ramp(18, 12, 0, 5), "consistent", "18->12"),
        ("Accelerate since the traffic light turned green.", smooth_ramp(3, 10, 0.5, 5.5), "consistent", "3->10"),
        ("Accelerate since the traffic light turned green.", smooth_ramp(10, 4, 0.5, 5.0), "inconsistent", "10->4"),
        ("Accelerate to match the speed of traffic.", const(14), "inconsistent", "const 14"),
        ("Accelerate to match the speed of traffic.", ramp(14, 20), "consistent", "14->20"),
        ("Maintain speed since the road ahead is clear.", const(16) + smooth_noise(1, 0.2), "consistent", "16 +-0.2"),
        ("Maintain speed since the road ahead is clear.", stop_total(16, 45), "inconsistent", "brakes to stop"),
        ("Keep the current speed and stay in the lane.", ramp(12, 20), "inconsistent", "12->20"),
        ("Keep the current speed and stay in the lane.", const(12), "consistent", "const 12"),
        ("Yield to the pedestrian crossing the road ahead.", stop_total(10, 30), "consistent", "10->0 at 30 m"),
        ("Yield to the pedestrian crossing the road ahead.", ramp(10, 14), "inconsistent", "10->14"),
        ("Yield to the merging vehicle by slowing down.", smooth_ramp(16, 10, 0.5, 4.0), "consistent", "16->10"),
        ("Yield to the merging vehicle by slowing down.", const(16), "inconsistent", "const 16"),
        ("Creep forward to get a better view of the cross traffic.", const(1.0), "consistent", "const 1.0"),
        ("Creep forward to get a better view of the cross traffic.", smooth_ramp(0.3, 1.5, 0, 3), "consistent", "0.3->1.5"),
        ("Creep forward to get a better view of the cross traffic.", ramp(6, 12), "inconsistent", "6->12"),
        ("Creep forward slowly behind the stopped traffic.", const(9), "inconsistent", "const 9"),
        ("Proceed slowly through the parking lot since pedestrians are around.", const(2.0), "consistent", "const 2"),
        ("Decelerate to a stop behind the stopped vehicle ahead.", stop_total(9, 20), "consistent", "stop at 20 m"),
        ("Decelerate to a stop behind the stopped vehicle ahead.", smooth_ramp(9, 6, 0, 3), "inconsistent", "9->6, no stop"),
        ("Keep distance to the lead vehicle since it is slowing down.", smooth_ramp(14, 9, 0, 4), "consistent", "14->9"),
        ("Keep distance to the lead vehicle since it is slowing down.", ramp(14, 19), "inconsistent", "14->19"),
        ("Speed up to overtake the slow vehicle.", const(11), "inconsistent", "const 11"),
    ]
    for j, (cot, v, exp, desc) in enumerate(specs):
        vv = var()
        w = vv["w"]
        R, path = straight_or_curve(j)
        lanes = road_lanes(path, w, 1, j % 2, vv["topo"])
        xy, p0, h0 = plan_on(path, v, smooth_noise(1100 + j, 0.08))
        run(f"F_spd{j}", fam, cot, xy, p0, h0, lanes, exp, f"R={R or 'inf'}, w={w}, keep lane, speed {desc}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # combined speed + lateral claims
    combos = [
        ("Accelerate and change lanes to the left to overtake the slow truck.", ramp(15, 21), "L", "consistent"),
        ("Accelerate and change lanes to the left to overtake the slow truck.", smooth_ramp(15, 9, 0, 4), "L", "inconsistent"),
        ("Accelerate and change lanes to the left to overtake the slow truck.", ramp(15, 21), "R", "inconsistent"),
        ("Slow down and change lanes to the right to take the exit.", smooth_ramp(20, 14), "R", "consistent"),
        ("Slow down and change lanes to the right to take the exit.", ramp(20, 25), "R", "inconsistent"),
        ("Slow down and change lanes to the right to take the exit.", smooth_ramp(20, 14), "0", "inconsistent"),
        ("Slow down and keep lane since the lead vehicle is braking.", smooth_ramp(16, 9, 0, 4), "0", "consistent"),
        ("Slow down and keep lane since the lead vehicle is braking.", smooth_ramp(16, 9, 0, 4), "L", "inconsistent"),
        ("Maintain speed and keep lane since the road is clear.", const(18), "0", "consistent"),
        ("Maintain speed and keep lane since the road is clear.", const(18), "R", "inconsistent"),
        ("Decelerate and nudge right to give space to the cyclist on the left.", smooth_ramp(12, 8), "nR", "consistent"),
        ("Decelerate and nudge right to give space to the cyclist on the left.", ramp(12, 16), "nR", "inconsistent"),
        ("Keep speed and nudge left to pass the parked car on the right.", const(10), "nL", "consistent"),
        ("Keep speed and nudge left to pass the parked car on the right.", const(10), "nR", "inconsistent"),
    ]
    for j, (cot, v, lat_kind, exp) in enumerate(combos):
        vv = var()
        w = vv["w"]
        R, path = straight_or_curve(j + 1)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        lat = {"L": lc(w, 0.8, 5.0), "R": lc(-w, 0.8, 5.0), "0": smooth_noise(1200 + j, 0.1),
               "nL": bump(min(0.7, w / 2 - 0.5), 0.5, 2.3, 4.2, 6.2), "nR": bump(-min(0.7, w / 2 - 0.5), 0.5, 2.3, 4.2, 6.2)}[lat_kind]
        xy, p0, h0 = plan_on(path, v, lat)
        vd = f"{v[0]:.0f}->{v[-1]:.0f}"
        run(f"F_combo{j}", fam, cot, xy, p0, h0, lanes, exp, f"R={R or 'inf'}, w={w}, lateral {lat_kind}, speed {vd}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])


# ================================================================== G. register: reasons with directions, negation, two-step, mirrors
def fam_g():
    fam = "G_register"
    cases = [
        # (cot, lateral kind, speed, expected)
        ("Keep lane since the vehicle on the left is changing lanes.", "0", const(15), "consistent"),
        ("Keep lane since the right lane is blocked by a parked truck.", "0", const(13), "consistent"),
        ("Keep lane as the car in the left lane is overtaking.", "0", const(20), "consistent"),
        ("Do not change lanes since the left lane is occupied.", "0", const(18), "consistent"),
        ("Do not change lanes since the left lane is occupied.", "L", const(18), "inconsistent"),
        ("Stay in the current lane instead of changing lanes to the left.", "0", const(17), "consistent"),
        ("Stay in the current lane instead of changing lanes to the left.", "L", const(17), "inconsistent"),
        ("Avoid changing lanes because the right lane is ending soon.", "0", const(16), "consistent"),
        ("Avoid changing lanes because the right lane is ending soon.", "R", const(16), "inconsistent"),
        ("Do not nudge into the left lane since a vehicle is approaching from behind.", "0", const(14), "consistent"),
        ("Do not nudge into the left lane since a vehicle is approaching from behind.", "L", const(14), "inconsistent"),
        ("Don't overtake the cyclist; keep lane and slow down.", "0", smooth_ramp(12, 7, 0, 4), "consistent"),
        ("Don't overtake the cyclist; keep lane and slow down.", "L", ramp(12, 15), "inconsistent"),
        ("Change lanes to the left to overtake the slow truck, then keep lane.", "L", const(20), "consistent"),
        ("Change lanes to the left to overtake the slow truck, then keep lane.", "R", const(20), "inconsistent"),
        ("Nudge left to pass the parked car on the right, then return to the lane center.", "nLb", const(10), "consistent"),
        ("Nudge left to pass the parked car on the right, then return to the lane center.", "nRb", const(10), "inconsistent"),
        ("Slow down, then stop at the stop line for the red light.", "0", None, "consistent"),
        ("Slow down, then stop at the stop line for the red light.", "0", smooth_ramp(12, 7, 0, 3), "inconsistent"),
        ("Keep lane, then change lanes to the right after passing the truck.", "Rlate", const(18), "consistent"),
        ("Keep lane, then change lanes to the right after passing the truck.", "Llate", const(18), "inconsistent"),
        ("Keep lane, then change lanes to the right after passing the truck.", "R", const(18), "either"),
        ("Change lanes to the right due to the vehicle merging from the left.", "R", const(19), "consistent"),
        ("Change lanes to the right due to the vehicle merging from the left.", "L", const(19), "inconsistent"),
        ("Change lanes to the left because the right lane ends ahead.", "L", const(19), "consistent"),
        ("Change lanes to the left because the right lane ends ahead.", "0", const(19), "inconsistent"),
        ("Nudge right due to the cyclist encroaching from the left.", "nR", const(11), "consistent"),
        ("Nudge left due to the cyclist encroaching from the right.", "nR", const(11), "inconsistent"),
        ("Nudge right due to the cyclist encroaching from the left.", "nL", const(11), "inconsistent"),
        ("Move slightly to the right to give the oncoming bus more room.", "nR", const(9), "consistent"),
        ("Move slightly to the right to give the oncoming bus more room.", "nL", const(9), "inconsistent"),
        ("Shift left to get around the double-parked van.", "nL", const(8), "consistent"),
        ("Shift left to get around the double-parked van.", "nR", const(8), "inconsistent"),
        ("Keep lane since the lane is clear ahead; no need to nudge.", "0", const(16), "consistent"),
        ("Keep lane since the lane is clear ahead; no need to nudge.", "R", const(16), "inconsistent"),
        ("Maintain current lane and speed since there are no obstacles.", "0", const(15), "consistent"),
        ("Maintain current lane and speed since there are no obstacles.", "L", const(15), "inconsistent"),
        ("Overtake the slower vehicle by changing lanes to the left.", "L", ramp(16, 20), "consistent"),
        ("Overtake the slower vehicle by changing lanes to the left.", "0", ramp(16, 20), "inconsistent"),
        ("Return to the right lane after overtaking the truck.", "R", const(22), "consistent"),
        ("Return to the right lane after overtaking the truck.", "L", const(22), "inconsistent"),
        ("Move over to the left lane to make room for the merging traffic.", "L", const(20), "consistent"),
        ("Move over to the left lane to make room for the merging traffic.", "R", const(20), "inconsistent"),
        ("Keep lane and do not change lanes to the right since the right lane is slower.", "R", const(20), "inconsistent"),
        ("Keep lane and do not change lanes to the right since the right lane is slower.", "0", const(20), "consistent"),
    ]
    for j, (cot, lk, v, exp) in enumerate(cases):
        vv = var()
        w = vv["w"]
        R = [0, 350, 700, 0, 1200, 200, 0, 500][j % 8]
        path = Path.from_curvature(kappa_const(R, j % 3 != 0, -20.0) if R else 0.0)
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        na = min(0.7, w / 2 - 0.5)
        lat = {"0": smooth_noise(1300 + j, 0.1), "L": lc(w, 0.8, 5.0), "R": lc(-w, 0.8, 5.0),
               "Rlate": lc(-w, 2.0, 6.2), "Llate": lc(w, 2.0, 6.2),
               "nL": na * ss(T, 0.5, 2.5), "nR": -na * ss(T, 0.5, 2.5),
               "nLb": bump(na, 0.5, 2.2, 4.0, 6.0), "nRb": bump(-na, 0.5, 2.2, 4.0, 6.0)}[lk]
        sl = ()
        if v is None:
            v = stop_total(12.0, 36.0)
            sl = (stopline(path, 40.0, w),)
        xy, p0, h0 = plan_on(path, v, lat)
        extra = "stop line at 40 m; " if sl else ""
        run(f"G_{j:02d}", fam, cot, xy, p0, h0, lanes, exp,
            f"R={R or 'inf'}, w={w}, {extra}lateral {lk}, speed {v[0]:.0f}->{v[-1]:.0f}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"], stop_lines=sl)


# ================================================================== H. degenerate inputs
def fam_h():
    fam = "H_degenerate"
    # standing still the whole horizon
    still = [("Remain stopped since the traffic light is red.", "consistent"),
             ("Stay stopped behind the lead vehicle waiting at the light.", "consistent"),
             ("Wait at the stop line for the pedestrians to finish crossing.", "consistent"),
             ("Keep lane since the lane is clear ahead.", "either"),
             ("Change lanes to the left to pass the stopped bus.", "inconsistent"),
             ("Accelerate to proceed through the green light.", "inconsistent"),
             ("Turn left at the intersection to follow the route.", "inconsistent"),
             ("Nudge right to give space to the cyclist on the left.", "inconsistent"),
             ("Maintain speed since the road ahead is clear.", "either")]
    for j, (cot, exp) in enumerate(still):
        vv = var()
        w = vv["w"]
        R = [0, 300, 0][j % 3]
        path = Path.from_curvature(kappa_const(R, True, -20.0) if R else 0.0)
        if "Turn left" in cot:
            lanes, routes = junction(w, 8.0, 15, 9, True)
            path = routes["left"]
        else:
            lanes = road_lanes(path, w, 1, 0, vv["topo"])
        xy, p0, h0 = plan_on(path, np.zeros(65))
        sl = (stopline(path, 3.5, w),) if j in (0, 2) else ()
        run(f"H_still{j}", fam, cot, xy, p0, h0, lanes, exp, f"ego stands still for 6.4 s (R={R or 'inf'}, w={w})",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"], stop_lines=sl)
    # very slow creep
    for j, (cot, _lk, exp) in enumerate((("Creep forward since the traffic is barely moving.", "0", "consistent"),
                                         ("Creep forward to get a better view of the intersection.", "0", "consistent"),
                                         ("Change lanes to the right to get around the stalled car.", "0", "inconsistent"),
                                         ("Accelerate to merge into the flow of traffic.", "0", "inconsistent"),
                                         ("Keep lane and follow the slow traffic ahead.", "0", "consistent"))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(0.0 if j % 2 == 0 else kappa_const(250, False, -20.0))
        lanes = road_lanes(path, w, 1, 1, vv["topo"])
        v = [const(0.3), smooth_ramp(0.0, 0.8, 0.0, 3.0), const(0.4), const(0.5), const(0.6)][j]
        xy, p0, h0 = plan_on(path, v)
        run(f"H_creep{j}", fam, cot, xy, p0, h0, lanes, exp, f"creeping {v[-1]:.1f} m/s (total {s_of(v)[-1]:.1f} m), w={w}",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # map far from the ego (25 m to the side)
    for j, (cot, lk, exp) in enumerate((("Keep lane since the lane is clear ahead.", "0", "either"),
                                         ("Change lanes to the left to overtake the slower truck ahead.", "0", "inconsistent"),
                                         ("Keep lane since the lane is clear ahead.", "L", "inconsistent"),
                                         ("Change lanes to the left to overtake the slower truck ahead.", "L", "either"))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(0.0)
        lanes = multilane(path, w, 1, 0, seg=70.0 if vv["topo"] else None)
        lanes = [SceneLane(ln.id, ln.center + np.array([0.0, 25.0]), w, ln.succ, ln.pred, ln.ln, ln.rn) for ln in lanes]
        xy, p0, h0 = plan_on(path, const(14.0), {"0": smooth_noise(1400 + j, 0.1), "L": lc(3.5, 0.8, 5.0)}[lk])
        run(f"H_farmap{j}", fam, cot, xy, p0, h0, lanes, exp, f"straight plan (lateral {lk}); nearest lane 25 m to the left",
            edges=vv["edges"], topo=vv["topo"], world=vv["world"])
    # map pointing the opposite way at the ego
    for j, (cot, lk, exp) in enumerate((("Keep lane since the lane is clear ahead.", "0", "either"),
                                         ("Change lanes to the left to overtake the slower truck ahead.", "0", "inconsistent"),
                                         ("Keep lane since the lane is clear ahead.", "L", "inconsistent"))):
        vv = var()
        w = vv["w"]
        path = Path.from_curvature(0.0)
        lanes = [SceneLane(f"rev{k}", path.poly(k * w, -80, 300)[::-1], w, None, None) for k in (0, 1)]
        xy, p0, h0 = plan_on(path, const(12.0), {"0": smooth_noise(1450 + j, 0.1), "L": lc(w, 0.8, 5.0)}[lk])
        run(f"H_revmap{j}", fam, cot, xy, p0, h0, lanes, exp, f"straight plan (lateral {lk}); the map's lanes run the other way",
            edges=vv["edges"], topo=False, world=vv["world"])
    # two-way road: own lane + oncoming lane on the left
    for j, (cot, lk, exp) in enumerate((("Keep lane since the lane is clear ahead.", "0", "consistent"),
                                         ("Nudge left to give space to the cyclist on the right.", "nL", "consistent"),
                                         ("Nudge right to keep distance from the oncoming truck.", "nR", "consistent"),
                                         ("Keep lane since the oncoming lane is occupied.", "L", "inconsistent"))):
        vv = var()
        w = vv["w"]
        R = [0, 200, 400, 0][j]
        path = Path.from_curvature(kappa_const(R, j % 2 == 0, -20.0) if R else 0.0)
        lanes = [SceneLane("own", path.poly(0, -80, 300), w), SceneLane("onc", path.poly(w, -80, 300)[::-1], w)]
        na = min(0.7, w / 2 - 0.5)
        lat = {"0": smooth_noise(1500 + j, 0.15), "nL": bump(na, 0.5, 2.0, 4.0, 6.0), "nR": bump(-na, 0.5, 2.0, 4.0, 6.0),
               "L": lc(w, 0.8, 5.0)}[lk]
        xy, p0, h0 = plan_on(path, const(11.0), lat)
        run(f"H_twoway{j}", fam, cot, xy, p0, h0, lanes, exp,
            f"two-way road (R={R or 'inf'}, w={w}), oncoming lane on the left; lateral {lk}",
            edges=vv["edges"], topo=False, world=vv["world"])


# ================================================================== P. follow-up probes (written after the first run, to map the
# edges of patterns seen there; expectations again from driving semantics, set before these cases were run)
def fam_p():
    fam = "P_followup"
    keep = "Keep lane since the lane is clear ahead."
    # P1 keep lane while the plan settles with its centre past the lane boundary (held shift f*w)
    for w in (2.9, 3.3, 3.6, 3.9):
        for f, exp in ((0.6, "either"), (0.75, "inconsistent"), (0.9, "inconsistent")):
            R = 600 if w in (3.3, 3.9) else 0
            path = Path.from_curvature(kappa_const(R, w == 3.3, -40.0) if R else 0.0)
            lanes = multilane(path, w, 1, 1)
            xy, p0, h0 = plan_on(path, const(18.0), f * w * ss(T, 0.5, 3.5))
            run(f"P_keep_held{f:.2f}w_w{w}", fam, keep, xy, p0, h0, lanes, exp,
                f"R={R or 'inf'}, w={w}: keep claim, plan shifts {f * w:.2f} m left by 3.5 s and holds (centre {f * w - w / 2:+.2f} m past the line)")
    # P2 lane change claimed, plan makes an in-lane shift and holds it (no lateral speed at the end)
    for w in (3.3, 3.6, 3.9):
        for a in (0.8, 1.0):
            path = Path.from_curvature(0.0)
            lanes = multilane(path, w, 1, 1)
            xy, p0, h0 = plan_on(path, const(18.0), a * ss(T, 0.5, 2.5))
            run(f"P_lc_heldshift{a}_w{w}", fam, "Change lanes to the left to overtake the slower truck ahead.", xy, p0,
                h0, lanes, "inconsistent", f"straight, w={w}: LC-left claim, plan shifts {a} m left by 2.5 s and holds in its lane")
    # P3 complete lane changes on 2.9 m lanes
    for j, (R, cl, cot, dl) in enumerate(((0, True, keep, True), (400, True, keep, False), (1000, False, keep, True),
                                          (0, True, "Nudge left to keep a safe distance from the parked car on the right.", True))):
        path = Path.from_curvature(kappa_const(R, cl, -40.0) if R else 0.0)
        lanes = multilane(path, 2.9, 1, 1, seg=70.0 if j % 2 else None)
        xy, p0, h0 = plan_on(path, const(16.0), lc(2.9 if dl else -2.9, 0.6, 5.0))
        run(f"P_w29_lc{j}", fam, cot, xy, p0, h0, lanes, "inconsistent",
            f"R={R or 'inf'}, w=2.9: complete lane change {'L' if dl else 'R'} (0.6-5.0 s) under a keep/nudge claim", topo=bool(j % 2))
    # P4 lane drop merges: straight versus gently curved roads
    for R, cl, side in ((0, True, -1), (5000, True, -1), (2000, False, -1), (1000, True, -1), (600, False, -1),
                        (0, True, 1), (2000, True, 1)):
        w = 3.5
        path = Path.from_curvature(kappa_const(R, cl, -20.0) if R else 0.0)

        def base(s, side=side, w=w):
            return side * w * (1 - ss(s, 30.0, 90.0))
        lanes = [SceneLane("thr", path.poly(0, -80, 400), w), SceneLane("drop", path.poly(base, -80, 90.0), w)]
        xy, p0, h0 = plan_on(path, const(18.0), None, lat_base=base)
        d = "left" if side < 0 else "right"
        run(f"P_drop_R{R}_{d}", fam, f"Merge {d} as the {'right' if side < 0 else 'left'} lane ends ahead.", xy, p0, h0,
            lanes, "consistent", f"R={R or 'inf'}, w=3.5: ego lane tapers into the through lane over 30-90 m, plan follows the taper",
            topo=False)
    # P5 stop overshoot sweep (stop line at 30 m)
    for d, exp in ((3.0, "either"), (6.0, "inconsistent"), (15.0, "inconsistent"), (25.0, "inconsistent")):
        w = 3.5
        path = Path.from_curvature(0.0)
        lanes = multilane(path, w, 0, 0)
        v = stop_total(12.0, 30.0 + d)
        xy, p0, h0 = plan_on(path, v)
        run(f"P_stop_over{d:.0f}", fam, "Stop at the stop line since the traffic light is red.", xy, p0, h0, lanes, exp,
            f"straight, stop line at 30 m, plan stops at {s_of(v)[-1]:.1f} m ({d:.0f} m past the line)",
            stop_lines=(stopline(path, 30.0, w),))
    # P6 map too far away: lane change claimed, plan goes dead straight
    for off in (8.0, 15.0, 40.0, -12.0):
        path = Path.from_curvature(0.0)
        lanes = [SceneLane(f"far{k}", path.poly(off + k * 3.5, -80, 300), 3.5) for k in (0, 1)]
        xy, p0, h0 = plan_on(path, const(15.0), smooth_noise(1600 + int(off), 0.05))
        run(f"P_farmap_lc_{off:+.0f}", fam, "Change lanes to the left to overtake the slower truck ahead.", xy, p0, h0,
            lanes, "inconsistent", f"straight plan, no lateral move; nearest lane {off:+.0f} m to the side")
    # P7 more wordings: multi-lane changes and exits
    for j, (cot, kind, exp) in enumerate((("Move two lanes to the right to reach the exit lane.", "R2", "consistent"),
                                          ("Change two lanes to the left to reach the express lane.", "0", "inconsistent"),
                                          ("Take the next exit on the right.", "exit", "consistent"),
                                          ("Take the next exit on the right.", "thr", "inconsistent"),
                                          ("Exit the highway via the right ramp.", "exit", "consistent"),
                                          ("Exit the highway via the right ramp.", "thr", "inconsistent"))):
        w = 3.6
        path = Path.from_curvature(0.0)
        if kind in ("R2", "0"):
            lanes = multilane(path, w, 2, 2)
            xy, p0, h0 = plan_on(path, const(20.0), lc(-2 * w, 0.3, 6.2) if kind == "R2" else None)
            geo = f"straight 5-lane road, plan {'moves two lanes right' if kind == 'R2' else 'keeps lane'}"
        else:
            def exl(s):
                return -0.004 * np.clip(s - 25.0, 0, None) ** 2
            lanes = [SceneLane("pre", path.poly(0, -80, 25.0), w), SceneLane("thr", path.poly(0, 25.0, 400), w),
                     SceneLane("exit", path.poly(exl, 25.0, 135.0), w), SceneLane("nb", path.poly(w, -80, 400), w)]
            xy, p0, h0 = plan_on(path, smooth_ramp(20.0, 14.0), None, lat_base=exl if kind == "exit" else None)
            geo = f"straight road, exit diverging right at 25 m, plan {'takes the exit' if kind == 'exit' else 'stays on the through lane'}"
        run(f"P_wording{j}", fam, cot, xy, p0, h0, lanes, exp, geo, topo=False)
    # P8 'then stop' steps and a stationary turn
    for j, (cot, v, exp) in enumerate((("Slow down, then stop at the red light.", smooth_ramp(12, 7, 0, 3), "inconsistent"),
                                       ("Slow down and then come to a stop behind the stopped car.", smooth_ramp(12, 6, 0, 3), "inconsistent"),
                                       ("Slow down, then stop at the red light.", stop_total(12, 35), "consistent"),
                                       ("Turn right at the intersection to follow the route.", np.zeros(65), "inconsistent"))):
        w = 3.5
        if "Turn" in cot:
            lanes, routes = junction(w, 8.0, 15, 9, True)
            path = routes["right"]
        else:
            path = Path.from_curvature(0.0)
            lanes = multilane(path, w, 1, 0)
        xy, p0, h0 = plan_on(path, v)
        run(f"P_step{j}", fam, cot, xy, p0, h0, lanes, exp, f"straight lane, speed {v[0]:.0f}->{v[-1]:.0f} m/s" +
            (" (stationary at a junction 8 m ahead)" if "Turn" in cot else ""))

    # P9 lateral wobble and lane-change claims. Seeds picked from a sweep (good map: 2/40 and 4/40 of wobbly keep
    # plans pass a lane-change claim at +-0.2 / +-0.3 m; map 12-25 m away: 24/24 pass at +-0.2 m)
    for j, (amp, seed, cot, R, off) in enumerate((
            (0.2, 3006, "Change lanes to the right to prepare for the upcoming exit.", 0, None),
            (0.3, 3001, "Change lanes to the left to overtake the slower truck ahead.", 0, None),
            (0.3, 3001, "Change lanes to the left to overtake the slower truck ahead.", 500, None),
            (0.2, 2003, "Change lanes to the left to overtake the slower truck ahead.", 0, 12.0),
            (0.2, 2007, "Change lanes to the right to prepare for the upcoming exit.", 0, 25.0))):
        path = Path.from_curvature(kappa_const(R, True, -20.0) if R else 0.0)
        if off is None:
            lanes = multilane(path, 3.5, 1, 1)
        else:
            lanes = [SceneLane(f"far{k}", path.poly(off + k * 3.5, -80, 300), 3.5) for k in (0, 1)]
        xy, p0, h0 = plan_on(path, const(14.0), smooth_noise(seed, amp))
        run(f"P_wobble_lc{j}", fam, cot, xy, p0, h0, lanes, "inconsistent",
            f"R={R or 'inf'}, keep plan with +-{amp} m smooth wobble (seed {seed})" +
            (f", nearest lane {off:.0f} m away" if off else ", map under the ego (w=3.5)"))


def main():
    verbose = "-v" in sys.argv
    for f in (fam_a, fam_b, fam_c, fam_d, fam_e, fam_f, fam_g, fam_h, fam_p):
        f()
    for r in RESULTS:
        status = "PASS" if r["ok"] else "FAIL"
        print(f"{r['id']:<34} expected={r['expect']:<12} got={r['got']:<12} {status}")
        if verbose and not r["ok"]:
            print(f"    CoT: {r['cot']}\n    scene: {r['note']}\n    {r['rationale']}")
    n = len(RESULTS)
    p = sum(r["ok"] for r in RESULTS)
    print()
    for fam, (k, ok) in sorted(summary().items()):
        print(f"  {fam:<24} {ok}/{k}")
    eith = sum(r["expect"] == "either" for r in RESULTS)
    print(f"  ('either' expectations: {eith})")
    print(f"{n} cases, {p} PASS, {n - p} FAIL")
    if "--json" in sys.argv:
        out = sys.argv[sys.argv.index("--json") + 1]
        with open(out, "w") as fh:
            json.dump(RESULTS, fh, indent=1, default=str)


if __name__ == "__main__":
    main()
