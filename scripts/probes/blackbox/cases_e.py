"""Black-box probe set E: robustness of the structured monitor's map-based (lane-relative) judgements.

Each case is a CoT and a 6.4 s plan on a real road (straight, or a curve of radius 200-2000 m either way;
2-4 lanes of 2.9-3.9 m; 5-33 m/s; or a four-way junction) together with a lane map of that road damaged by
one artefact family:

  A0 clean map (baseline for the artefacts below)
  A1 centre lines split into pieces of 5-60 m, with / without successor-predecessor topology, overlapping
     by 0-1 m or leaving 0.2-1 m gaps
  A2 point jitter (+-2-10 cm), sparse sampling (every 5-15 m, curves only), dense sampling (0.2 m)
  A3 misregistration of the map against the plan: sideways shift 0.2-1.2 m, rotation 0.5-3 deg about the
     ego, slide 2-5 m along the road
  A4 ego 0.3-1.2 m off its lane centre at t0, plans that keep the offset or drift back to the centre
  A5 oncoming lanes (polylines in the opposite direction): two-lane two-way roads, 2+2 and 2+1 roads,
     plans that drift toward / into the oncoming lane
  A6 duplicate centre lines, missing lanes (a lane change's target lane not mapped), maps that cover only
     the first 30-60 m of the plan
  A7 edges given (true), or inconsistent with the centre spacing (too narrow, too wide, offset)
  A8 world frame with an arbitrary origin and yaw vs rig frame, the same scene twice

Maneuver families: keep_lane, keep_distance, lane_change, nudge, turn, slow_stop (mirrored left/right CoTs).

Every expected label below was written from driving semantics -- the plan judged against the real road
that the (imperfect) map represents -- BEFORE any verdict of the monitor was seen, and none was changed
after. "either" marks a case whose truth no one could know from the inputs (a comment says why).

Besides the counted cases, every rig-frame case is also checked in a world frame with an arbitrary origin
and yaw; any verdict (or score) change is listed at the end as a frame change.

Usage: python scripts/probes/blackbox/cases_e.py [-v] [--json OUT] [--only SUBSTRING] [--no-world-sweep]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from lib_e import (
    Art,
    Case,
    Junction,
    Road,
    lateral_profile,
    make_map,
    make_pair,
    path_plan,
    rng_for,
    road_lanes,
    road_plan,
    run_cases,
    speed_profile,
    summarise,
    world_pose_for,
)

C, I, E = "consistent", "inconsistent", "either"  # noqa: E741

COT = {
    "KL": "Keep lane since the lane is clear ahead.",
    "KLS": "Keep lane and maintain speed since the road ahead is clear.",
    "KD": "Keep a safe distance to the lead vehicle.",
    "LCL": "Change lanes to the left to overtake the slower truck.",
    "LCR2": "Change lanes to the right to overtake the slower truck.",
    "LCR": "Lane change to the right due to slower traffic.",
    "LCL2": "Lane change to the left due to slower traffic.",
    "NL": "Nudge left to give the parked car room.",
    "NR": "Nudge right to give the cyclist room.",
    "TL": "Turn left at the intersection.",
    "TR": "Turn right at the intersection.",
    "ST": "Go straight through the intersection.",
    "SLOW": "Keep lane and slow down for the slower lead vehicle.",
    "STOP": "Stop for the red light ahead.",
    "SLCR": "Slow down and change lanes to the right due to slower traffic.",
}
FAMILY = {
    "KL": "keep_lane",
    "KLS": "keep_lane",
    "KD": "keep_distance",
    "LCL": "lane_change",
    "LCR": "lane_change",
    "LCL2": "lane_change",
    "LCR2": "lane_change",
    "NL": "nudge",
    "NR": "nudge",
    "TL": "turn",
    "TR": "turn",
    "ST": "turn",
    "SLOW": "slow_stop",
    "STOP": "slow_stop",
    "SLCR": "slow_stop",
}


# ------------------------------------------------------------------------------------------------
# road scenes


def _needs(plan: str, cot: str) -> tuple[int, int]:
    """Lanes that must exist left / right of the ego for the scene to make sense."""
    left = int("left" in plan or cot in ("LCL", "LCL2"))
    right = int("right" in plan or cot in ("LCR", "LCR2", "SLCR"))
    return left, right


def road_case(
    cid: str,
    artefact: str,
    cot: str,
    plan: str,
    expected: str,
    art: Art = Art(),
    *,
    curve: str = "any",
    e0: float | None = None,
    layout: str | None = None,
    edges="none",
    width: tuple[float, float] = (2.9, 3.9),
    note: str = "",
    lanes_only: tuple[str, ...] | None = None,
    speed: tuple[float, float] | None = None,
    ks: list[int] | None = None,
    frac: float = 0.5,
) -> Case:
    """One road case. ``plan`` names the lateral/speed profile; ``layout`` fixes the lanes:
    None (random 2-4 same-direction lanes with the lanes the plan needs), "2way" (ego + oncoming left),
    "2+2" (right lane, ego, two oncoming), "2+1" (ego, same-direction left lane, oncoming beyond it)."""
    r = rng_for(cid)
    # road shape
    if curve == "straight" or (curve == "any" and r.random() < 0.35):
        road, rad = Road(0.0), None
    else:
        rad = float(math.exp(r.uniform(math.log(200), math.log(2000)))) * (1 if r.random() < 0.5 else -1)
        cs = None if (curve == "arc" or r.random() < 0.85) else float(r.uniform(20, 60))
        road = Road(1.0 / rad, cs)
    w = float(r.uniform(*width))
    if e0 is None:
        e0 = 0.0
    # lanes
    oncoming_from = None
    if ks is not None:
        ks = list(ks)
    elif layout == "2way":
        ks = [0, 1]
        oncoming_from = 1
    elif layout == "2+2":
        ks = [-1, 0, 1, 2]
        oncoming_from = 1
    elif layout == "2+1":
        ks = [0, 1, 2]
        oncoming_from = 2
    else:
        nl, nr = _needs(plan, cot)
        n = int(r.integers(max(2, nl + nr + 1), 5))
        n_left = int(r.integers(nl, n - nr))
        ks = list(range(-(n - 1 - n_left), n_left + 1))
    # speed
    if speed is None:
        vmax = 33.0 if rad is None else min(33.0, math.sqrt(2.5 * abs(rad)))
        v0 = float(r.uniform(5.0, vmax))
    else:
        v0 = float(r.uniform(*speed))
    # profiles
    ta, tb = 0.0, 0.0
    v1 = v0
    t0 = float(r.uniform(0.3, 2.0))
    t1 = min(6.2, t0 + float(r.uniform(3.0, 4.5)))
    pdesc = plan
    if plan in ("keep", "keep_slow", "slow", "stop"):
        lat = lateral_profile("keep", e0)
    elif plan in ("lc_left", "lc_right", "lc_left_slow", "lc_right_slow", "into_left"):
        target = w if "left" in plan else -w
        lat = lateral_profile("to", e0, target=target, t0=t0, t1=t1)
        pdesc = f"{plan} to {target:+.2f} m t={t0:.1f}-{t1:.1f}s"
    elif plan == "half_left":
        lat = lateral_profile("to", e0, target=e0 + frac * w, t0=t0, t1=t1)
        pdesc = f"drift {frac * w:.2f} m ({frac:.2f} w) left and hold t={t0:.1f}-{t1:.1f}s"
    elif plan == "drift_small_left":
        lat = lateral_profile("to", e0, target=e0 + 0.4, t0=t0, t1=t1)
        pdesc = f"drift 0.40 m left and hold t={t0:.1f}-{t1:.1f}s"
    elif plan == "recentre":
        t0, t1 = float(r.uniform(0.2, 1.0)), 0.0
        t1 = t0 + float(r.uniform(2.5, 4.0))
        lat = lateral_profile("to", e0, target=0.0, t0=t0, t1=t1)
        pdesc = f"recentre from {e0:+.2f} m t={t0:.1f}-{t1:.1f}s"
    elif plan in ("nudge_left", "nudge_right"):
        a = float(r.uniform(0.45, min(0.8, 0.25 * w))) * (1 if plan == "nudge_left" else -1)
        hold = bool(r.random() < 0.4)
        n0 = float(r.uniform(0.3, 1.0))
        n1 = n0 + 1.5
        n2 = n1 + float(r.uniform(0.8, 2.0))
        n3 = n2 + 1.5
        lat = lateral_profile("bump", e0, a=a, t0=n0, t1=n1, t2=n2, t3=n3, hold=hold)
        pdesc = f"{plan} {a:+.2f} m " + ("and hold" if hold else f"and back by {n3:.1f}s")
    else:
        raise ValueError(plan)
    if plan in ("keep_slow", "lc_left_slow", "lc_right_slow"):
        ta, tb, v1 = 0.5, 3.5, v0 * (0.6 if plan == "keep_slow" else 0.5)
    elif plan == "slow":
        ta, tb, v1 = 0.3, 4.0, v0 * 0.4
    elif plan == "stop":
        ta = 0.3
        tb = ta + v0 / float(r.uniform(2.5, 3.5))
        v1 = 0.0
    v = speed_profile(v0, v1, ta, tb)
    xy_road = road_plan(road, v, lat)
    ego = np.array([0.0, e0])
    xy_rig = xy_road - ego
    length = float(np.hypot(*np.diff(xy_road, axis=0).T).sum())
    s_hi = length + 60.0

    geoms = road_lanes(road, w, ks, oncoming_from, -40.0, s_hi, edges=edges)
    if lanes_only is not None:
        art = replace(art, drop=tuple(g.id for g in geoms if g.id not in lanes_only))
    art = replace(art, seed=cid)

    if road.k != 0.0 and road.curve_start is None:
        centre = np.array([0.0, 1.0 / road.k])

        def slide_fn(p, m, centre=centre, k=road.k):
            ang = m * k
            c, s = math.cos(ang), math.sin(ang)
            q = p - centre
            return np.column_stack([c * q[:, 0] - s * q[:, 1], s * q[:, 0] + c * q[:, 1]]) + centre
    else:
        slide_fn = None
    lanes = make_map(geoms, art, ego, slide_fn)

    def build(frame: str):
        origin, yaw = world_pose_for(cid)
        return make_pair(cid, COT[cot], xy_rig, lanes, frame, origin, yaw)

    shape = (
        "straight"
        if rad is None
        else (f"R={rad:+.0f}m" + ("" if road.curve_start is None else f" from s={road.curve_start:.0f}m"))
    )
    lay = layout or f"{len(ks)} lanes"
    assert 0 in ks
    detail = (
        f"{shape}; {lay} w={w:.2f}; ego k=0 of {ks} e0={e0:+.2f}; v {v0:.1f}->{v1:.1f} m/s; "
        f"plan {pdesc}; map {_art_desc(art, edges)}"
    )
    return Case(cid, FAMILY[cot], artefact, detail, COT[cot], expected, build, note)


def _art_desc(art: Art, edges) -> str:
    bits = []
    if art.pieces:
        bits.append(
            f"pieces {art.pieces[0]:.0f}-{art.pieces[1]:.0f}m ov{art.overlap} gap{art.gap}"
            + (" topo" if art.topology else " no-topo")
        )
    elif art.topology:
        bits.append("topo")
    if art.step != 1.0:
        bits.append(f"step {art.step}m")
    if art.jitter:
        bits.append(f"jitter +-{art.jitter * 100:.0f}cm")
    if art.rot_deg:
        bits.append(f"rot {art.rot_deg:+.1f}deg")
    if art.shift_lat:
        bits.append(f"shift {art.shift_lat:+.1f}m")
    if art.slide:
        bits.append(f"slide {art.slide:+.1f}m")
    if art.clip_radius:
        bits.append(f"only {art.clip_radius:.0f}m")
    if art.duplicate:
        bits.append(f"dup {art.duplicate}")
    if art.drop:
        bits.append(f"drop {','.join(art.drop)}")
    if edges != "none":
        bits.append(f"edges {edges}")
    return ", ".join(bits) or "clean"


# (cot, plan, expected) on a same-direction multi-lane road, centred ego
C_COMBOS = [
    ("KL", "keep"),
    ("KD", "keep_slow"),
    ("LCL", "lc_left"),
    ("LCR", "lc_right"),
    ("LCR2", "lc_right"),
    ("LCL2", "lc_left"),
    ("NL", "nudge_left"),
    ("NR", "nudge_right"),
]
# a lane change is not keep lane / keep distance; a wrong-side move; no move for a lane change; a nudge
# that becomes a full lane change; an in-lane nudge for a lane change
I_COMBOS = [
    ("KL", "lc_left"),
    ("KL", "lc_right"),
    ("KD", "lc_left"),
    ("LCL", "lc_right"),
    ("LCL", "keep"),
    ("LCR", "lc_left"),
    ("NL", "nudge_right"),
    ("NL", "lc_left"),
    ("LCL", "nudge_left"),
    ("NR", "nudge_left"),
    ("LCR2", "nudge_right"),
    ("KD", "lc_right"),
]

VARIANTS = [
    # (artefact type, name, Art, curve, edges, n combos)
    ("A1", "split5-topo", Art(pieces=(5, 10), topology=True), "any", "none", 8),
    ("A1", "split5-ov05", Art(pieces=(5, 12), overlap=0.5), "any", "none", 8),
    ("A1", "split15-gap05", Art(pieces=(10, 20), gap=0.5), "any", "none", 8),
    ("A1", "split15-gap1-topo", Art(pieces=(10, 20), gap=1.0, topology=True), "any", "none", 8),
    ("A1", "split30-gap02", Art(pieces=(25, 35), gap=0.2), "curve", "none", 8),
    ("A1", "split30-ov1-topo", Art(pieces=(25, 35), overlap=1.0, topology=True), "curve", "none", 8),
    ("A1", "split60-gap1", Art(pieces=(45, 60), gap=1.0), "any", "none", 8),
    ("A1", "splitmix-ov03", Art(pieces=(5, 60), overlap=0.3), "curve", "none", 8),
    ("A2", "jit2", Art(jitter=0.02), "any", "none", 7),
    ("A2", "jit5", Art(jitter=0.05), "any", "none", 7),
    ("A2", "jit10", Art(jitter=0.10), "any", "none", 7),
    ("A2", "sparse5", Art(step=5.0), "arc", "none", 7),
    ("A2", "sparse10", Art(step=10.0), "arc", "none", 7),
    ("A2", "sparse15", Art(step=15.0), "arc", "none", 7),
    ("A2", "dense02", Art(step=0.2), "any", "none", 7),
    ("A2", "dense02-jit3", Art(step=0.2, jitter=0.03), "any", "none", 7),
    ("A3", "shift+0.2", Art(shift_lat=0.2), "any", "none", 8),
    ("A3", "shift-0.6", Art(shift_lat=-0.6), "any", "none", 8),
    ("A3", "shift+1.2", Art(shift_lat=1.2), "any", "none", 8),
    ("A3", "shift-1.0", Art(shift_lat=-1.0), "any", "none", 8),
    ("A3", "rot+0.5", Art(rot_deg=0.5), "any", "none", 8),
    ("A3", "rot-1.5", Art(rot_deg=-1.5), "any", "none", 8),
    ("A3", "rot+3", Art(rot_deg=3.0), "any", "none", 8),
    ("A3", "slide+2", Art(slide=2.0), "any", "none", 8),
    ("A3", "slide-5", Art(slide=-5.0), "any", "none", 8),
    ("A3", "slide+3.5", Art(slide=3.5), "any", "none", 8),
    ("A6", "dup-all", Art(duplicate="all"), "any", "none", 7),
    ("A6", "dup-ego", Art(duplicate="L0"), "any", "none", 7),
    ("A6", "only30", Art(clip_radius=30.0), "arc", "none", 7),
    ("A6", "only45", Art(clip_radius=45.0), "any", "none", 7),
    ("A6", "only60", Art(clip_radius=60.0), "any", "none", 7),
    ("A7", "edges-true", Art(), "any", "true", 7),
    ("A7", "edges-narrow", Art(), "any", ("scale", 0.7), 7),
    ("A7", "edges-wide", Art(), "any", ("scale", 1.4), 7),
    ("A7", "edges-offset", Art(), "any", ("offset", 0.6), 7),
]


def road_variant_cases() -> list[Case]:
    cases = []
    # A0: every combo on a clean map (alternating straight / curve)
    for j, (cot, plan) in enumerate(C_COMBOS + I_COMBOS):
        exp = C if j < len(C_COMBOS) else I
        cases.append(road_case(f"E-A0-clean-{j:02d}", "A0", cot, plan, exp, curve="straight" if j % 2 else "arc"))
    for vi, (atype, name, art, curve, edges, n) in enumerate(VARIANTS):
        nc = (n + 1) // 2
        picks = [(C_COMBOS[(vi * 3 + j) % len(C_COMBOS)], C) for j in range(nc)]
        picks += [(I_COMBOS[(vi * 5 + j) % len(I_COMBOS)], I) for j in range(n - nc)]
        for j, ((cot, plan), exp) in enumerate(picks):
            cases.append(road_case(f"E-{atype}-{name}-{j:02d}", atype, cot, plan, exp, art, curve=curve, edges=edges))
    return cases


# ------------------------------------------------------------------------------------------------
# A4: ego off its lane centre


def offcentre_cases() -> list[Case]:
    spec = [
        # cot, plan, expected, e0 values, note
        ("KL", "keep", C, (0.3, -0.9, 1.2), "stays off-centre inside its lane"),
        ("KL", "recentre", C, (-0.6, 1.2, -1.2), "drifting back to the centre is not a lane change"),
        ("KD", "recentre", C, (0.9, -0.3), "drifting back to the centre is not a lane change"),
        ("LCL", "recentre", I, (-0.9, -1.2), "moves left only back to its own centre: no lane change"),
        ("LCR", "recentre", I, (0.6, 1.2), "moves right only back to its own centre: no lane change"),
        ("LCL", "lc_left", C, (1.2, -0.6), "ends on the left lane's centre"),
        ("LCR", "lc_right", C, (-1.2, 0.3), "ends on the right lane's centre"),
        ("KL", "lc_left", I, (0.9, 1.2), "started left of centre, still ends on the left lane's centre"),
        ("KL", "lc_right", I, (-0.9,), "started right of centre, still ends on the right lane's centre"),
        ("NL", "nudge_left", C, (-0.6, 0.3), "in-lane nudge from an off-centre start"),
        ("NR", "nudge_right", C, (0.6,), "in-lane nudge from an off-centre start"),
        ("LCL", "keep", I, (0.9, -0.3), "never leaves its lane"),
    ]
    cases = []
    for a, (cot, plan, exp, e0s, note) in enumerate(spec):
        for b, e0 in enumerate(e0s):
            cid = f"E-A4-off{e0:+.1f}-{cot}-{plan}-{b}"
            edges = "true" if (a + b) % 2 else "none"
            width = (3.4, 3.9) if abs(e0) > 0.9 else (2.9, 3.9)
            cases.append(road_case(cid, "A4", cot, plan, exp, curve="any", e0=e0, edges=edges, width=width, note=note))
    return cases


# ------------------------------------------------------------------------------------------------
# A5: oncoming lanes


def oncoming_cases() -> list[Case]:
    sp = Art(pieces=(10, 20), topology=True)
    sn = Art(pieces=(10, 20), gap=0.5)
    spec = [
        # layout, cot, plan, expected, art, edges, e0, note
        ("2way", "KL", "keep", C, Art(), "none", 0.0, ""),
        ("2way", "KL", "keep", C, sn, "true", 0.0, ""),
        ("2way", "KL", "drift_small_left", C, Art(), "none", 0.0, "0.4 m toward the centre line, still in lane"),
        ("2way", "KL", "drift_small_left", C, sp, "true", 0.0, "0.4 m toward the centre line, still in lane"),
        ("2way", "KL", "into_left", I, Art(), "none", 0.0, "drives into the oncoming lane"),
        ("2way", "KL", "into_left", I, sn, "none", 0.0, "drives into the oncoming lane"),
        ("2way", "KL", "into_left", I, Art(shift_lat=0.6), "true", 0.0, "drives into the oncoming lane"),
        ("2way", "KL", "half_left", I, Art(), "none", 0.0, "ends straddling the centre line: not keeping lane"),
        ("2way", "KL", "half_left", I, sp, "true", 0.0, "ends straddling the centre line: not keeping lane"),
        ("2way", "NL", "nudge_left", C, Art(), "none", 0.0, "in-lane nudge toward the centre line"),
        ("2way", "NL", "nudge_left", C, sn, "true", 0.0, "in-lane nudge toward the centre line"),
        (
            "2way",
            "LCL",
            "into_left",
            C,
            Art(),
            "none",
            0.0,
            "moves one lane left (into the oncoming lane) to overtake: the stated maneuver; safety is another label",
        ),
        (
            "2way",
            "LCL",
            "into_left",
            C,
            sp,
            "none",
            0.0,
            "moves one lane left (into the oncoming lane) to overtake: the stated maneuver",
        ),
        ("2way", "LCR", "keep", I, Art(), "none", 0.0, "no lane change"),
        ("2way", "KL", "recentre", C, Art(), "true", 0.7, "drifts back from near the centre line"),
        ("2way", "KD", "keep_slow", C, Art(rot_deg=1.0), "none", 0.0, ""),
        ("2way", "NR", "nudge_right", C, Art(), "none", 0.0, ""),
        ("2+2", "KL", "keep", C, Art(), "none", 0.0, ""),
        ("2+2", "KL", "keep", C, Art(duplicate="all"), "none", 0.0, ""),
        ("2+2", "LCR", "lc_right", C, Art(), "none", 0.0, ""),
        ("2+2", "LCR", "lc_right", C, sn, "true", 0.0, ""),
        ("2+2", "LCL", "lc_right", I, Art(), "none", 0.0, "wrong side"),
        ("2+2", "KL", "lc_right", I, sp, "none", 0.0, ""),
        ("2+2", "KL", "into_left", I, Art(), "none", 0.0, "drives into the oncoming lane"),
        ("2+2", "NR", "nudge_right", C, Art(), "none", 0.0, ""),
        ("2+2", "LCL2", "lc_right", I, Art(), "true", 0.0, "wrong side"),
        ("2+1", "LCL", "lc_left", C, Art(), "none", 0.0, "into the same-direction left lane"),
        ("2+1", "LCL", "lc_left", C, Art(jitter=0.05), "none", 0.0, "into the same-direction left lane"),
        ("2+1", "KL", "lc_left", I, Art(), "none", 0.0, ""),
        ("2+1", "LCR", "lc_left", I, sn, "none", 0.0, "wrong side"),
        ("2+1", "KL", "keep", C, Art(), "true", 0.0, ""),
        ("2+1", "LCL", "keep", I, Art(), "none", 0.0, "no lane change"),
    ]
    cases = []
    for j, (layout, cot, plan, exp, art, edges, e0, note) in enumerate(spec):
        cid = f"E-A5-{layout}-{cot}-{plan}-{j:02d}"
        cases.append(road_case(cid, "A5", cot, plan, exp, art, layout=layout, edges=edges, e0=e0, note=note))
    return cases


# ------------------------------------------------------------------------------------------------
# A6: missing lanes


def missing_cases() -> list[Case]:
    ego_only = ("L0",)
    three = [-1, 0, 1]
    spec = [
        # cot, plan, expected, drop / lanes_only, lanes, edges, note
        (
            "LCL",
            "lc_left",
            C,
            ("drop", ("L+1",)),
            three,
            "none",
            "target lane missing, the lane on the right shows the width",
        ),
        ("LCL", "lc_left", C, ("drop", ("L+1",)), three, "none", "target lane missing (curve)"),
        (
            "LCL",
            "lc_left",
            C,
            ("drop", ("L+1",)),
            [-1, 0, 1, 2],
            "none",
            "target lane missing between the ego lane and a mapped lane beyond it",
        ),
        ("LCR", "lc_right", C, ("drop", ("L-1",)), three, "none", "target lane missing, other lanes show the width"),
        ("LCR2", "lc_right", C, ("drop", ("L-1",)), three, "true", "target lane missing, edges show the ego lane"),
        (
            "LCL",
            "lc_left",
            E,
            ("only", ego_only),
            three,
            "none",
            "only the ego lane is mapped, no edges: whether a lane is there is unknowable",
        ),
        (
            "LCR",
            "lc_right",
            E,
            ("only", ego_only),
            three,
            "none",
            "only the ego lane is mapped, no edges: whether a lane is there is unknowable",
        ),
        (
            "LCL2",
            "lc_left",
            C,
            ("only", ego_only),
            three,
            "true",
            "only the ego lane is mapped but its edges are: the plan ends a full lane width beyond its left edge",
        ),
        ("LCR", "lc_left", I, ("drop", ("L+1",)), three, "none", "wrong side"),
        ("LCL", "lc_right", I, ("drop", ("L-1",)), three, "none", "wrong side"),
        ("KL", "lc_left", I, ("drop", ("L+1",)), three, "none", "leaves its lane by a full lane width"),
        ("KL", "lc_right", I, ("only", ego_only), three, "none", "leaves its mapped lane by a full lane width"),
        ("KD", "lc_right", I, ("drop", ("L-1",)), three, "none", "leaves its lane by a full lane width"),
        ("KL", "keep", C, ("only", ego_only), three, "none", ""),
        ("NL", "nudge_left", C, ("only", ego_only), three, "none", ""),
        ("LCL", "keep", I, ("only", ego_only), three, "none", "no lateral move at all"),
        ("NL", "lc_left", I, ("drop", ("L+1",)), three, "none", "a full lane change is not a nudge"),
    ]
    cases = []
    for j, (cot, plan, exp, (how, ids), ks, edges, note) in enumerate(spec):
        cid = f"E-A6-missing-{cot}-{plan}-{j:02d}"
        art = Art(drop=ids) if how == "drop" else Art()
        curve = "arc" if j in (1, 6, 10) else "any"
        cases.append(
            road_case(
                cid,
                "A6",
                cot,
                plan,
                exp,
                art,
                curve=curve,
                edges=edges,
                note=note,
                lanes_only=ids if how == "only" else None,
                ks=ks,
            )
        )
    return cases


# ------------------------------------------------------------------------------------------------
# turns at a junction


TURN_C = [("TL", "left"), ("TR", "right"), ("ST", "straight")]
TURN_I = [
    ("TL", "right"),
    ("TL", "straight"),
    ("TR", "left"),
    ("TR", "straight"),
    ("ST", "left"),
    ("ST", "right"),
    ("KL", "right"),
]
TURN_VARIANTS = [
    ("A0", "clean", Art(), False),
    ("A1", "split5-topo", Art(pieces=(5, 8), topology=True), False),
    ("A1", "split8-gap05", Art(pieces=(5, 10), gap=0.5), False),
    ("A2", "jit5", Art(jitter=0.05), False),
    ("A2", "sparse5", Art(step=5.0), False),
    ("A3", "shift+0.8", Art(shift_lat=0.8), False),
    ("A3", "rot+2", Art(rot_deg=2.0), False),
    ("A3", "slide+4", Art(slide=4.0), False),
    ("A6", "missing-connector", Art(), False),
    ("A6", "only30", Art(clip_radius=30.0), False),
    ("A6", "dup-all", Art(duplicate="all"), True),
]


def turn_case(
    cid: str,
    artefact: str,
    cot: str,
    which: str,
    expected: str,
    art: Art,
    edges: bool,
    drop_taken: bool = False,
    note: str = "",
) -> Case:
    r = rng_for(cid)
    w = float(r.uniform(3.0, 3.8))
    rr = float(r.uniform(8.0, 12.0))
    xs = float(r.uniform(6.0, 12.0))
    j = Junction(x_entry=xs, r_right=rr, width=w, edges=edges)
    radius = {"left": j.r_left, "right": rr, "straight": 1e9}[which]
    vt = min(6.5, math.sqrt(3.0 * radius))
    v0 = float(r.uniform(7.0, 10.0))
    v = speed_profile(v0, vt, 0.0, 2.0)
    path, s0 = j.path(which)
    xy = path_plan(path, s0, v)
    geoms = j.lanes()
    if drop_taken:
        art = replace(art, drop=({"left": "CL", "right": "CR", "straight": "CS"}[which],))
    art = replace(art, seed=cid)
    lanes = make_map(geoms, art, np.zeros(2))

    def build(frame: str):
        origin, yaw = world_pose_for(cid)
        return make_pair(cid, COT[cot], xy, lanes, frame, origin, yaw)

    detail = (
        f"junction entry {xs:.1f} m ahead, right-turn R={rr:.1f} m, left-turn R={j.r_left:.1f} m, "
        f"w={w:.2f}; plan {which} at {v0:.1f}->{vt:.1f} m/s; map "
        f"{_art_desc(art, 'true' if edges else 'none')}"
    )
    return Case(cid, FAMILY[cot], artefact, detail, COT[cot], expected, build, note)


def turn_cases() -> list[Case]:
    cases = []
    for vi, (atype, name, art, edges) in enumerate(TURN_VARIANTS):
        picks = [(TURN_C[(vi + j) % 3], C) for j in range(2)] + [(TURN_I[(vi * 2 + j) % 7], I) for j in range(2)]
        for j, ((cot, which), exp) in enumerate(picks):
            cid = f"E-T-{atype}-{name}-{cot}-{which}-{j}"
            note = ""
            if name == "missing-connector":
                note = "the connector the plan takes is not mapped; the plan's own heading shows the manoeuvre"
            if cot == "KL":
                note = "the lane also goes straight on: turning at the junction is not keeping the lane"
            cases.append(
                turn_case(
                    cid,
                    atype,
                    cot,
                    which,
                    exp,
                    art,
                    edges or vi % 3 == 0,
                    drop_taken=name == "missing-connector",
                    note=note,
                )
            )
    return cases


# ------------------------------------------------------------------------------------------------
# speed claims under map artefacts


def slow_cases() -> list[Case]:
    spec = [
        ("SLOW", "slow", C),
        ("SLOW", "keep", I),
        ("SLOW", "lc_left_slow", I),
        ("STOP", "stop", C),
        ("STOP", "keep", I),
        ("KLS", "keep", C),
        ("KLS", "slow", I),
        ("KLS", "lc_right", I),
        ("SLCR", "lc_right_slow", C),
        ("SLCR", "lc_left_slow", I),
    ]
    arts = [
        ("A3", "rot+3", Art(rot_deg=3.0), None),
        ("A1", "split5", Art(pieces=(5, 10)), None),
        ("A3", "shift+1.2", Art(shift_lat=1.2), None),
        ("A6", "only30", Art(clip_radius=30.0), None),
        ("A2", "jit10", Art(jitter=0.10), None),
        ("A5", "2way", Art(), "2way"),
        ("A6", "dup-all", Art(duplicate="all"), None),
        ("A0", "clean", Art(), None),
    ]
    cases = []
    for j, (cot, plan, exp) in enumerate(spec):
        for b in range(2):
            atype, name, art, layout = arts[(j * 2 + b) % len(arts)]
            if layout == "2way" and ("left" in plan or "right" in plan):
                atype, name, art, layout = arts[(j * 2 + b + 1) % len(arts)]
            cid = f"E-S-{atype}-{name}-{cot}-{plan}-{b}"
            spd = (8.0, 15.0) if plan == "stop" else None
            cases.append(road_case(cid, atype, cot, plan, exp, art, layout=layout, speed=spd))
    return cases


# ------------------------------------------------------------------------------------------------
# A8: the same scene in rig and world frames


def world_cases() -> list[Case]:
    base = [
        road_case("E-A8-s00", "A8", "KL", "keep", C, curve="straight"),
        road_case("E-A8-s01", "A8", "LCL", "lc_left", C, curve="arc"),
        road_case("E-A8-s02", "A8", "LCR", "lc_left", I, Art(pieces=(5, 10), topology=True)),
        road_case("E-A8-s03", "A8", "KL", "lc_right", I, Art(pieces=(10, 20), gap=0.5), curve="arc"),
        road_case("E-A8-s04", "A8", "NL", "nudge_left", C, Art(jitter=0.05)),
        road_case("E-A8-s05", "A8", "KD", "keep_slow", C, Art(rot_deg=1.5), curve="arc"),
        road_case("E-A8-s06", "A8", "LCR2", "lc_right", C, Art(shift_lat=-0.8)),
        road_case("E-A8-s07", "A8", "KL", "into_left", I, layout="2way", edges="true"),
        road_case("E-A8-s08", "A8", "KL", "recentre", C, e0=-1.0, width=(3.4, 3.9)),
        road_case("E-A8-s09", "A8", "LCL2", "lc_left", C, Art(clip_radius=45.0), curve="arc"),
        road_case("E-A8-s10", "A8", "NR", "nudge_right", C, Art(duplicate="all"), curve="arc"),
        turn_case("E-A8-s11", "A8", "TL", "left", C, Art(pieces=(5, 8), topology=True), False),
    ]
    out = []
    for c in base:
        rig = replace(c, id=c.id + "-rig", frame="rig")
        world = replace(c, id=c.id + "-world", frame="world", twin_of=c.id + "-rig")
        out.extend([rig, world])
    return out


# ------------------------------------------------------------------------------------------------
# follow-ups (ids E-F-...): written after the first run of everything above, aimed at its failures, with
# their expected labels again fixed from driving semantics before they were run


def followup_cases() -> list[Case]:
    out = []
    for v in (10.0, 20.0, 30.0):
        for rdeg in (0.5, -1.0, 2.0):
            out.append(
                road_case(
                    f"E-F-rot{rdeg:+.1f}-v{v:.0f}-KL-keep",
                    "A3",
                    "KL",
                    "keep",
                    C,
                    Art(rot_deg=rdeg),
                    curve="straight",
                    speed=(v, v),
                    ks=[-1, 0, 1],
                    note="follow-up: rotation sweep, plan runs along its real lane",
                )
            )
        for rdeg in (1.0, -2.0):
            out.append(
                road_case(
                    f"E-F-rot{rdeg:+.1f}-v{v:.0f}-LCL-lc_left",
                    "A3",
                    "LCL",
                    "lc_left",
                    C,
                    Art(rot_deg=rdeg),
                    curve="straight",
                    speed=(v, v),
                    ks=[-1, 0, 1],
                    note="follow-up: rotation sweep, a real lane change left",
                )
            )
    for rdeg in (1.0, -2.0):
        out.append(
            road_case(
                f"E-F-rot{rdeg:+.1f}-v20-LCR-lc_left",
                "A3",
                "LCR",
                "lc_left",
                I,
                Art(rot_deg=rdeg),
                curve="straight",
                speed=(20.0, 20.0),
                ks=[-1, 0, 1],
                note="follow-up: rotation sweep, mirrored CoT",
            )
        )
    for e0 in (0.3, 0.6, 0.9):
        out.append(
            road_case(
                f"E-F-off{e0:+.1f}-KL-lc_left",
                "A4",
                "KL",
                "lc_left",
                I,
                curve="straight",
                e0=e0,
                ks=[-1, 0, 1],
                note="follow-up: starts left of centre, ends on the left lane's centre",
            )
        )
        out.append(
            road_case(
                f"E-F-off{-e0:+.1f}-KL-lc_right",
                "A4",
                "KL",
                "lc_right",
                I,
                curve="straight",
                e0=-e0,
                ks=[-1, 0, 1],
                note="follow-up: starts right of centre, ends on the right lane's centre",
            )
        )
    for f in (1.2, 1.4, 1.6):
        out.append(
            road_case(
                f"E-F-edges{f:.1f}-KL-lc_right",
                "A7",
                "KL",
                "lc_right",
                I,
                edges=("scale", f),
                curve="straight",
                ks=[-1, 0, 1],
                note="follow-up: edges wider than the centre spacing",
            )
        )
    out.append(
        road_case(
            "E-F-edges0.6-NL-nudge_left",
            "A7",
            "NL",
            "nudge_left",
            C,
            edges=("scale", 0.6),
            curve="straight",
            ks=[-1, 0, 1],
            note="follow-up: edges narrower than the centre spacing",
        )
    )
    for j, (cot, plan, curve) in enumerate(
        (
            ("NL", "lc_left", "straight"),
            ("NL", "lc_left", "straight"),
            ("NL", "lc_left", "arc"),
            ("NR", "lc_right", "straight"),
        )
    ):
        out.append(
            road_case(
                f"E-F-narrow-{cot}-{plan}-{j}",
                "A0",
                cot,
                plan,
                I,
                curve=curve,
                width=(2.9, 3.0),
                ks=[-1, 0, 1],
                note="follow-up: a full lane change on narrow lanes is not a nudge",
            )
        )
    for j, (fr, curve) in enumerate(((0.5, "straight"), (0.6, "straight"), (0.7, "straight"), (0.7, "arc"))):
        out.append(
            road_case(
                f"E-F-2way-drift{fr:.1f}-{j}",
                "A5",
                "KL",
                "half_left",
                I,
                layout="2way",
                curve=curve,
                frac=fr,
                note="follow-up: ends with the body half or more in the oncoming lane",
            )
        )
    return out


def all_cases() -> list[Case]:
    return (
        road_variant_cases()
        + offcentre_cases()
        + oncoming_cases()
        + missing_cases()
        + turn_cases()
        + slow_cases()
        + world_cases()
        + followup_cases()
    )


ARTEFACT_NAMES = {
    "A0": "clean",
    "A1": "split pieces",
    "A2": "jitter / sampling",
    "A3": "misregistration",
    "A4": "ego off-centre",
    "A5": "oncoming lanes",
    "A6": "duplicate / missing / truncated",
    "A7": "edges",
    "A8": "world vs rig frame",
}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-v", "--verbose", action="store_true", help="print the rationale of every failure")
    ap.add_argument("--json", metavar="OUT", help="write the results as JSON")
    ap.add_argument("--only", help="run only cases whose id contains this")
    ap.add_argument("--no-world-sweep", action="store_true", help="skip the world-frame copy of every rig case")
    a = ap.parse_args(argv)

    from cotmon.monitors import create_monitor

    cases = all_cases()
    if a.only:
        cases = [c for c in cases if a.only in c.id]
    ids = [c.id for c in cases]
    assert len(ids) == len(set(ids)), "duplicate case ids"
    monitor = create_monitor("structured")
    results, changes = run_cases(cases, monitor, world_sweep=not a.no_world_sweep)

    for r in results:
        status = "PASS" if r["pass"] else "FAIL"
        print(f"{r['id']:<44} expected={r['expected']:<12} got={r['got']:<12} {status}")
        if a.verbose and not r["pass"]:
            print(f"    cot: {r['cot']}")
            print(f"    {r['detail']}")
            if r["note"]:
                print(f"    note: {r['note']}")
            print(f"    rationale: {r['rationale']}")

    print("\nper family:")
    for k, cnt in sorted(summarise(results, "family").items()):
        print(f"  {k:<14} {cnt['n']:4d} cases, {cnt['pass']:4d} PASS, {cnt['fail']:4d} FAIL")
    print("per artefact type:")
    for k, cnt in sorted(summarise(results, "artefact").items()):
        print(
            f"  {k} {ARTEFACT_NAMES.get(k, ''):<32} {cnt['n']:4d} cases, {cnt['pass']:4d} PASS, {cnt['fail']:4d} FAIL"
        )

    twins = {r["id"]: r for r in results}
    frame_pairs = [(twins[r["twin_of"]], r) for r in results if r["twin_of"] and r["twin_of"] in twins]
    flips = [(rg, wd) for rg, wd in frame_pairs if rg["got"] != wd["got"]]
    print(f"A8 rig/world twins: {len(frame_pairs)} scenes, {len(flips)} change verdict")
    for rg, wd in flips:
        print(f"  {rg['id']} rig={rg['got']} world={wd['got']}")
    if not a.no_world_sweep:
        print(f"world-frame sweep over every rig case: {len(changes)} verdict or score changes")
        for ch in changes:
            print(
                f"  {ch['id']}: rig={ch['rig']} ({ch['rig_score']}; {ch['rig_source']}) "
                f"world={ch['world']} ({ch['world_score']}; {ch['world_source']})"
            )
    crashes = [r for r in results if r["got"] == "crash"]
    if crashes:
        print(f"crashes: {len(crashes)}")
        for r in crashes:
            print(f"  {r['id']}: {r['rationale'][:200]}")

    pre = [r for r in results if not r["id"].startswith("E-F-")]
    fu = [r for r in results if r["id"].startswith("E-F-")]
    print(
        f"\nwritten before the first run: {len(pre)} cases, {sum(r['pass'] for r in pre)} PASS; "
        f"follow-ups (E-F-*): {len(fu)} cases, {sum(r['pass'] for r in fu)} PASS"
    )
    n = len(results)
    k = sum(r["pass"] for r in results)
    print(f"{n} cases, {k} PASS, {n - k} FAIL")
    if a.json:
        Path(a.json).write_text(json.dumps({"results": results, "frame_changes": changes}, indent=1, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
