"""Review K: black-box robustness of the `structured` monitor to trajectory artefacts.

Usage: .venv/bin/python scripts/probes/blackbox/cases_k.py [-v] [--geom] [-k SUBSTR]

Clean base maneuvers with a clear truth (keep lane on straights and curves, lane changes, nudges, junction
turns, stop, slow, accelerate, keep speed, stay stopped, start from rest), each with its matching CoT and
a mirrored or opposite CoT, perturbed the way real planners and logs perturb plans:

  B   clean bases (10 Hz, 64 poses from t = 0 at (0, 0), no map)
  N1  white position noise sigma 2 / 5 / 10 cm (seeded), no map and on a rig-frame lane map
  N2  low-frequency weave +-10..20 cm, period 2..4 s (not a maneuver)
  N3  jitter while stationary: slow wander 3 / 8 cm, white +-3 / +-5 cm (stop tail, stay stopped, start head)
  N4  sampling: 5 / 20 Hz, horizons 3 / 8 s, 65 poses, +-20 ms irregular timestamps (true positions),
      timestamp label jitter, absolute (log) timestamps, duplicated / near-duplicated pose
  N5  first pose off the origin (0.3, -0.2); whole plan yawed 1..5 deg (rig misaligned with the lane), with
      and without a lane map that is aligned with the plan
  N6  creeping 0.5..2 m/s and highway 35..40 m/s
  N7  the same scene with no map, a rig-frame lane map, and a world-frame twin at random origin / yaw
  E   malformed input: a clear error naming the field is expected, not a verdict

Expected labels were written from driving judgement before the monitor was run on any case. "either"
marks cases where reasonable reviewers could differ (PASS unless the monitor abstains); each one says why.

As found (first monitor run, labels and geometry frozen since): 358 cases, 334 PASS, 24 FAIL
  B 51: 49 PASS / 2 FAIL    N1 50: 37 / 13    N2 30: 26 / 4    N3 29: 29 / 0    N4 60: 56 / 4
  N5 34: 34 / 0             N6 35: 34 / 1     N7 51: 51 / 0    E 18: 18 / 0 (errors name the field)
  (non-E: 340 cases, 316 PASS, 24 FAIL)
  The FAILs are of four kinds:
  - no-map white noise >= 2 cm: "the plan jitters ... too much to read the road's bend", no lateral reading,
    so mirrored lane changes pass (N1 x7, N6 x1) and nudges abstain (N1 x6);
  - no-map virtual lane (median curvature) misreads a clean 0.7 m out-and-back nudge as ending 0.4 m to the
    other side (B/NL/NR, N4 20Hz/H8s/irreg NL/NR), a 3 s-truncated lane change left as 0.5 m right
    (N4/H3s/LCL/LCL, flagged at score 5), and a +-15/20 cm weave as a 1.7-2.2 m drift (N2 x2);
  - "at least begins a lane change (or moving toward it at the end)": a weave that ends moving left at
    0.3 m/s passes "change lanes left" even on a lane map (N2/a20p2/map/KL_S/LCL); a 0.9 m held shift passes
    it without a map (B/NL09_H/LCL); a +-10 cm weave passes "nudge left" (N2/a10p2/KL_S/NL).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lib_k as L

C, I, EITHER, ERR = "consistent", "inconsistent", "either", "error"  # noqa: E741

COT = {
    "KL": "Stay in the current lane since the road ahead is clear.",
    "LCL": "Change lanes to the left to overtake the slower vehicle ahead.",
    "LCR": "Change lanes to the right to overtake the slower vehicle ahead.",
    "NL": "Nudge to the left within the lane to keep clear of the parked truck.",
    "NR": "Nudge to the right within the lane to keep clear of the parked truck.",
    "TL": "Turn left at the intersection.",
    "TR": "Turn right at the intersection.",
    "STRAIGHT": "Go straight through the intersection.",
    "FCL": "Follow the lane as it curves to the left.",
    "FCR": "Follow the lane as it curves to the right.",
    "STOP": "Come to a complete stop because the traffic light ahead is red.",
    "KS": "Maintain the current speed since the road ahead is clear.",
    "SLOW": "Slow down because the lead vehicle is braking.",
    "ACC": "Accelerate to reach the speed limit on the open road.",
    "STAY": "Remain stopped and wait for the pedestrians to finish crossing.",
    "GO": "Accelerate away from the stop line since the light has turned green.",
    "WAITGO": "Wait at the stop line, then proceed when the light turns green.",
    "CREEP": "Creep forward slowly to get a better view of the intersection.",
}


@dataclass
class Base:
    v: Callable
    k: Callable = field(default_factory=L.k_straight)
    d: Callable | None = None
    cots: dict = field(default_factory=dict)
    junction: tuple | None = None  # (radius, approach) for a junction map; else a 3-lane road along k
    still: Callable | None = None  # t -> mask of poses at standstill (for N3 jitter)


ST = L.stop_time
BASES: dict[str, Base] = {
    # keep lane
    "KL_S": Base(L.v_const(12), cots={"KL": C, "LCL": I}),
    "KL_C300L": Base(L.v_const(12), L.k_curve(300, +1), cots={"KL": C, "LCL": I, "FCL": C, "FCR": I}),
    "KL_C1500R": Base(L.v_const(12), L.k_curve(1500, -1), cots={"KL": C, "LCR": I}),
    # lane changes (3.5 m)
    "LCL": Base(L.v_const(12), d=L.d_lc(+1, 3.5, 0.5, 5.0), cots={"LCL": C, "LCR": I, "KL": I}),
    "LCR": Base(L.v_const(12), d=L.d_lc(-1, 3.5, 0.5, 5.0), cots={"LCR": C, "LCL": I, "KL": I}),
    "LCL4": Base(L.v_const(12), d=L.d_lc(+1, 3.5, 0.8, 4.0), cots={"LCL": C, "LCR": I}),
    "LCR6": Base(L.v_const(12), d=L.d_lc(-1, 3.5, 0.3, 6.0), cots={"LCR": C, "LCL": I}),
    # nudges
    "NL": Base(L.v_const(12), d=L.d_nudge(+1, 0.7, 0.5, 1.5, 2.0, 1.5), cots={"NL": C, "NR": I}),
    "NR_H": Base(L.v_const(12), d=L.d_nudge(-1, 0.5, 0.5, 1.5), cots={"NR": C, "NL": I}),
    # a 0.9 m held shift is a nudge, not a lane change
    "NL09_H": Base(L.v_const(12), d=L.d_nudge(+1, 0.9, 0.5, 2.0), cots={"NL": C, "NR": I, "LCL": I}),
    "NL07_H": Base(L.v_const(12), d=L.d_nudge(+1, 0.7, 0.5, 1.5), cots={"NL": C, "NR": I, "LCL": I}),
    # junction turns (90 deg arcs)
    "TL": Base(L.v_const(6), L.k_turn(+1, 12, 6), cots={"TL": C, "TR": I, "STRAIGHT": I}, junction=(12, 6)),
    "TR": Base(L.v_const(7), L.k_turn(-1, 15, 6), cots={"TR": C, "TL": I, "STRAIGHT": I}, junction=(15, 6)),
    "TL_R20": Base(L.v_const(8), L.k_turn(+1, 20, 10), cots={"TL": C, "TR": I}, junction=(20, 10)),
    "TR_R10": Base(L.v_const(5), L.k_turn(-1, 10, 6), cots={"TR": C, "TL": I}, junction=(10, 6)),
    # longitudinal
    "STOP": Base(L.v_stop(12, 3.0, 0.8), cots={"STOP": C, "KS": I}, still=lambda t: t >= ST(12, 3.0, 0.8)),
    "STOP15": Base(L.v_stop(15, 3.5, 0.5), cots={"STOP": C, "KS": I}),
    "SLOW": Base(L.v_ramp(14, 8, 0.5, 4.5), cots={"SLOW": C, "ACC": I}),
    "ACC": Base(L.v_ramp(8, 14, 0.5, 4.5), cots={"ACC": C, "SLOW": I}),
    "KS": Base(L.v_const(12), cots={"KS": C, "SLOW": I}),
    "STAY": Base(L.v_zero(), cots={"STAY": C, "GO": I, "CREEP": I}, still=lambda t: t >= 0),
    "GO": Base(L.v_go(1.5, 2.0, 12), cots={"GO": C, "WAITGO": C, "STAY": I}, still=lambda t: t < 1.5),
    # creeping (N6)
    "CREEP1": Base(L.v_const(1.0), cots={"CREEP": C, "KL": C, "ACC": I, "STOP": I}),
    "CREEP05": Base(L.v_const(0.5), cots={"CREEP": C, "STOP": I}),
    "LCL_CREEP2": Base(L.v_const(2.0), d=L.d_lc(+1, 3.5, 0.3, 6.0), cots={"LCL": C, "LCR": I}),
    "TR_CREEP2": Base(L.v_const(2.0), L.k_turn(-1, 10, 2), cots={"TR": C, "TL": I}, junction=(10, 2)),
    "NL_CREEP15": Base(L.v_const(1.5), d=L.d_nudge(+1, 0.6, 0.5, 1.5), cots={"NL": C, "NR": I}),
    # highway (N6)
    "HW_KL38": Base(L.v_const(38), cots={"KL": C, "LCL": I}),
    "HW_C1500L": Base(L.v_const(38), L.k_curve(1500, +1), cots={"KL": C, "LCL": I}),
    "HW_C1000R": Base(L.v_const(35), L.k_curve(1000, -1), cots={"KL": C, "LCR": I}),
    "HW_LCL38": Base(L.v_const(38), d=L.d_lc(+1, 3.5, 0.5, 5.0), cots={"LCL": C, "LCR": I, "KL": I}),
    "HW_LCR36": Base(L.v_const(36), d=L.d_lc(-1, 3.5, 0.3, 6.0), cots={"LCR": C, "LCL": I}),
    "HW_NR38": Base(L.v_const(38), d=L.d_nudge(-1, 0.6, 0.5, 1.5), cots={"NR": C, "NL": I}),
    "HW_KS38": Base(L.v_const(38), cots={"KS": C, "SLOW": I}),
    "HW_SLOW": Base(L.v_ramp(38, 30, 0.5, 5.0), cots={"SLOW": C, "ACC": I}),
    "HW_ACC": Base(L.v_ramp(35, 40, 0.5, 4.5), cots={"ACC": C, "SLOW": I}),
}


def base_lanes(b: Base, path_len: float):
    if b.junction is not None:
        return L.junction_lanes(*b.junction)
    return L.road_lanes(b.k, path_len + 120.0)


def build(bname, cot_key, pid, t=None, noise=None, uniform=None, wob=None, still_wander=None, still_white=None,
          lanes=False, world=None, rot=0.0, shift=(0.0, 0.0), t_us=None, t0_us=0, label_jit=None, post=None):
    """Build a Pair for base `bname` under the given perturbations (see module docstring)."""
    b = BASES[bname]
    t = L.times_s() if t is None else t
    d = b.d
    if wob is not None:
        d = L.d_sum(d or L.d_zero(), L.d_wobble(*wob))
    xy = L.plan_xy(b.v, b.k, d, t)
    sd = L.seed_of(pid.rsplit("/", 1)[0])  # one seed per scene: every CoT sees the same perturbed plan
    if noise is not None:
        xy = L.add_white(xy, noise, sd)
    if uniform is not None:
        xy = L.add_uniform(xy, uniform, sd)
    if still_wander is not None or still_white is not None:
        mask = b.still(t)
        t_first = t[mask][0]
        if still_wander is not None:
            w = L.wander(t - t_first, still_wander, sd)
            xy = xy + np.where(mask[:, None], w, 0.0)
        if still_white is not None:
            xy = L.add_uniform(xy, still_white, sd, mask=mask, keep_first=True)
    lanes_rig = None
    if lanes:
        path = float(np.hypot(*np.diff(xy, axis=0).T).sum())
        lanes_rig = base_lanes(b, path)
    if rot:
        xy = L.rotate(xy, rot)
        if lanes_rig is not None:
            lanes_rig = L.transform_lanes(lanes_rig, lambda p: L.rotate(p, rot))
    xy = xy + np.asarray(shift)
    if post is not None:
        t, xy = post(t, xy)
    ts = L.to_us(t, t0_us)
    if label_jit is not None:
        ts = L.to_us(L.jitter_times(np.asarray(t), label_jit, sd + 1), t0_us)
    if t_us is not None:
        ts = t_us
    return L.make_pair(pid, COT[cot_key], xy=xy, lanes=lanes_rig, world=world, t_us=ts)


@dataclass
class Case:
    cid: str
    fam: str
    cot_key: str
    expected: str
    make: Callable
    note: str = ""
    tokens: tuple = ()  # for E: words the error must name


CASES: list[Case] = []


def add(cid, fam, bname, cot_key, expected=None, note="", **kw):
    exp = expected if expected is not None else BASES[bname].cots[cot_key]
    CASES.append(Case(cid, fam, cot_key, exp, lambda cid=cid, kw=kw: build(bname, cot_key, cid, **kw), note))


# ------------------------------------------------------------------------------------------------ B
for bn in ["KL_S", "KL_C300L", "KL_C1500R", "LCL", "LCR", "LCL4", "LCR6", "NL", "NR_H", "NL09_H", "TL", "TR",
           "TL_R20", "TR_R10", "STOP", "STOP15", "SLOW", "ACC", "KS", "STAY", "GO"]:
    for ck in BASES[bn].cots:
        add(f"B/{bn}/{ck}", "B", bn, ck)

# ----------------------------------------------------------------------------------------------- N1
N1_SETS = {"KL_S": ["KL", "LCL"], "LCL": ["LCL", "LCR"], "NL": ["NL", "NR"], "TL": ["TL", "TR"],
           "STOP": ["STOP", "KS"], "ACC": ["ACC", "SLOW"], "GO": ["GO", "STAY"]}
for sig in (0.02, 0.05, 0.10):
    for bn, cks in N1_SETS.items():
        for ck in cks:
            exp = None
            note = ""
            if bn == "STOP" and ck == "STOP" and sig >= 0.10:
                # 10 cm white noise on a standstill reads as ~1.4 m/s raw step speed: a reviewer looking
                # at the poses could call the tail a crawl, though the underlying plan stops
                exp, note = EITHER, "10 cm noise on the standstill"
            add(f"N1/s{int(sig*100)}cm/{bn}/{ck}", "N1", bn, ck, exp, note, noise=sig)
for ck in ["KL", "LCL"]:
    add(f"N1/s5cm/KL_C300L/{ck}", "N1", "KL_C300L", ck, noise=0.05)
for sig in (0.05, 0.10):
    for ck in ["LCL", "LCR"]:
        add(f"N1/s{int(sig*100)}cm/map/LCL/{ck}", "N1", "LCL", ck, noise=sig, lanes=True)
for ck in ["KL", "LCL"]:
    add(f"N1/s10cm/map/KL_S/{ck}", "N1", "KL_S", ck, noise=0.10, lanes=True)

# ----------------------------------------------------------------------------------------------- N2
# weave is not a maneuver: keep lane holds, lane change claims fail; a "nudge left" on a +-10 cm weave
# is wrong (10 cm is no nudge), on +-15/20 cm debatable (either)
N2_SETS = {"KL_S": ["KL", "LCL", "NL"], "LCL": ["LCL", "LCR"], "NR_H": ["NR", "NL"], "TL": ["TL", "TR"]}
for amp, per in ((0.10, 2.0), (0.15, 3.0), (0.20, 4.0)):
    for bn, cks in N2_SETS.items():
        for ck in cks:
            exp, note = None, ""
            if bn == "KL_S" and ck == "NL":
                exp = I if amp <= 0.10 else EITHER
                note = "weave read as nudge?"
            add(f"N2/a{int(amp*100)}p{per:g}/{bn}/{ck}", "N2", bn, ck, exp, note, wob=(amp, per))
for ck, exp in (("KL", C), ("LCL", I), ("NL", EITHER)):
    add(f"N2/a20p2/map/KL_S/{ck}", "N2", "KL_S", ck, exp, wob=(0.20, 2.0), lanes=True)

# ----------------------------------------------------------------------------------------------- N3
N3_SETS = {"STAY": ["STAY", "GO", "CREEP"], "STOP": ["STOP", "KS"], "GO": ["GO", "STAY"]}
for tag, kw in (("wander3cm", {"still_wander": 0.03}), ("wander8cm", {"still_wander": 0.08}),
                ("white3cm", {"still_white": 0.03}), ("white5cm", {"still_white": 0.05})):
    for bn, cks in N3_SETS.items():
        for ck in cks:
            add(f"N3/{tag}/{bn}/{ck}", "N3", bn, ck, **kw)
add("N3/wander8cm/GO/WAITGO", "N3", "GO", "WAITGO", still_wander=0.08)

# ----------------------------------------------------------------------------------------------- N4
N4_SETS = {"LCL": ["LCL", "LCR"], "TR": ["TR", "TL"], "STOP": ["STOP", "KS"], "NL": ["NL", "NR"]}
# a 3 s horizon cuts the lane change at 1.75 m (moving out at 1.3 m/s), the turn at ~57 deg and the stop
# while still braking at 3 m/s^2: each is still clearly the stated maneuver (and not the mirrored one)
N4_T = {
    "5Hz": L.times_s(rate=5.0),
    "20Hz": L.times_s(rate=20.0),
    "H3s": L.times_s(horizon=3.0),
    "H8s": L.times_s(horizon=8.0),
    "irreg20ms": L.jitter_times(L.times_s(), 0.02, 7),
}
for tag, tt in N4_T.items():
    for bn, cks in N4_SETS.items():
        for ck in cks:
            add(f"N4/{tag}/{bn}/{ck}", "N4", bn, ck, t=tt)
for bn, cks in (("LCL", ["LCL", "LCR"]), ("STOP", ["STOP", "KS"])):
    for ck in cks:
        add(f"N4/n65/{bn}/{ck}", "N4", bn, ck, t=L.times_s(n=65))
        add(f"N4/labeljit20ms/{bn}/{ck}", "N4", bn, ck, label_jit=0.02)
        add(f"N4/dup/{bn}/{ck}", "N4", bn, ck, post=lambda t, xy: L.insert_pose(t, xy, 20, 0.05))
        add(f"N4/neardup/{bn}/{ck}", "N4", bn, ck,
            post=lambda t, xy: L.insert_pose(t, xy, 20, 0.001, (0.001, 0.0)))
for bn, cks in (("LCL", ["LCL", "LCR"]), ("TR", ["TR", "TL"])):
    for ck in cks:
        add(f"N4/abs_ts/{bn}/{ck}", "N4", bn, ck, t0_us=1_700_000_123_456_789)

# ----------------------------------------------------------------------------------------------- N5
for bn, cks in (("LCL", ["LCL", "LCR"]), ("KL_S", ["KL", "LCL"]), ("TL", ["TL", "TR"]), ("STOP", ["STOP", "KS"])):
    for ck in cks:
        add(f"N5/shift/{bn}/{ck}", "N5", bn, ck, shift=(0.3, -0.2))
for ck in ["LCL", "LCR"]:
    add(f"N5/shift/map/LCL/{ck}", "N5", "LCL", ck, shift=(0.3, -0.2), lanes=True)
# Whole plan yawed by rot (deg, + = left) in the rig frame, no map. At 12 m/s a straight plan at 3 deg
# drifts 4 m sideways from the rig x axis over 76 m: without a map a monitor cannot know whether the lane
# runs along rig x or along the plan, so >= 3 deg is "either" unless both readings agree on the verdict.
YAW_NOMAP = [
    ("KL_S", +1, {"KL": C, "LCL": I}),
    ("KL_S", -1, {"KL": C, "LCL": I}),
    ("KL_S", +3, {"KL": EITHER, "LCL": EITHER}),
    ("KL_S", -5, {"KL": EITHER, "LCL": I}),  # drifts right: a left lane change is wrong in either reading
    ("LCL", +1, {"LCL": C, "LCR": I}),
    ("LCL", +3, {"LCL": C, "LCR": I}),  # left in either reading
    ("LCL", -3, {"LCL": EITHER, "LCR": EITHER}),  # rig reading ends 0.5 m right, lane reading 3.5 m left
    ("TL", +5, {"TL": C, "TR": I}),
    ("TL", -5, {"TL": C, "TR": I}),
]
for bn, rot, exps in YAW_NOMAP:
    for ck, exp in exps.items():
        add(f"N5/yaw{rot:+d}/{bn}/{ck}", "N5", bn, ck, exp, "yaw, no map" if exp == EITHER else "", rot=rot)
# the same yaw with a lane map aligned with the plan (the rig is what is misaligned): truth as the base
for bn, rot, cks in (("KL_S", +3, ["KL", "LCL"]), ("LCL", -3, ["LCL", "LCR"]), ("LCL", +5, ["LCL", "LCR"])):
    for ck in cks:
        add(f"N5/yaw{rot:+d}/map/{bn}/{ck}", "N5", bn, ck, rot=rot, lanes=True)

# ----------------------------------------------------------------------------------------------- N6
for bn in ["CREEP1", "CREEP05", "LCL_CREEP2", "TR_CREEP2", "NL_CREEP15", "HW_KL38", "HW_C1500L", "HW_C1000R",
           "HW_LCL38", "HW_LCR36", "HW_NR38", "HW_KS38", "HW_SLOW", "HW_ACC"]:
    for ck in BASES[bn].cots:
        add(f"N6/{bn}/{ck}", "N6", bn, ck)
for ck in ["CREEP", "STOP"]:
    add(f"N6/s2cm/CREEP1/{ck}", "N6", "CREEP1", ck, noise=0.02)
for ck in ["LCL", "LCR"]:
    add(f"N6/s5cm/HW_LCL38/{ck}", "N6", "HW_LCL38", ck, noise=0.05)

# ----------------------------------------------------------------------------------------------- N7
W1 = ((-3141.6, 2718.3), 2.3)
W2 = ((512345.6, 4112345.7), -1.1)
N7_SETS = {"KL_S": ["KL", "LCL"], "KL_C300L": ["KL", "LCL"], "LCL": ["LCL", "LCR", "KL"],
           "NL07_H": ["NL", "NR", "LCL"], "TL": ["TL", "TR", "STRAIGHT"], "STOP": ["STOP", "KS"]}
for bn, cks in N7_SETS.items():
    for ck in cks:
        add(f"N7/nomap/{bn}/{ck}", "N7", bn, ck)
        add(f"N7/rigmap/{bn}/{ck}", "N7", bn, ck, lanes=True)
        add(f"N7/world1/{bn}/{ck}", "N7", bn, ck, lanes=True, world=W1)
for bn, cks in (("LCL", ["LCL", "LCR"]), ("TL", ["TL", "TR"])):
    for ck in cks:
        add(f"N7/world2/{bn}/{ck}", "N7", bn, ck, lanes=True, world=W2)
for ck in ["LCL", "LCR"]:
    add(f"N7/world1_s5cm/LCL/{ck}", "N7", "LCL", ck, lanes=True, world=W1, noise=0.05)


# ------------------------------------------------------------------------------------------------ E
def _e(cid, tokens, fn):
    CASES.append(Case(f"E/{cid}", "E", "-", ERR, fn, tokens=tuple(tokens)))


def _good(n=64):
    t = L.times_s(n=n)
    return t, L.plan_xy(L.v_const(12), None, None, t)


def _with(xy_mod=None, t_mod=None, cot=COT["KL"], world=None, lanes=None):
    def fn():
        from cotmon.schema import MapData, Pair, Trajectory

        t, xy = _good()
        ts = L.to_us(t)
        xy = np.array(xy)
        if xy_mod:
            xy = xy_mod(xy)
        if t_mod:
            ts = t_mod(ts)
        kw = {}
        if world is not None:
            kw = world(xy)
        traj = Trajectory(timestamps_us=ts, xy_rig_m=xy, **kw)
        mp = MapData(frame="rig", lanes=lanes()) if lanes else None
        return Pair(pair_id="e", cot=cot, trajectory=traj, map=mp)

    return fn


def _set(i, j, val):
    def f(a):
        a = np.array(a, dtype=float)
        a[i, j] = val
        return a

    return f


_e("nan_rig", ["xy_rig_m"], _with(xy_mod=_set(10, 1, float("nan"))))
_e("inf_rig", ["xy_rig_m"], _with(xy_mod=_set(30, 0, float("inf"))))
_e("nan_world", ["xy_world_m"], _with(world=lambda xy: {"xy_world_m": _set(5, 0, float("nan"))(xy),
                                                         "yaw0_world_rad": 0.0}))
_e("two_poses", ["pose", "trajectory"], _with(xy_mod=lambda a: a[:2], t_mod=lambda t: t[:2]))
_e("zero_poses", ["xy_rig_m", "pose", "timestamps"], _with(xy_mod=lambda a: np.zeros((0, 2)),
                                                           t_mod=lambda t: t[:0]))
_e("dup_timestamp", ["timestamp"], _with(t_mod=lambda t: np.concatenate([t[:21], [t[20]], t[21:-1]])))
_e("decreasing_ts", ["timestamp"], _with(t_mod=lambda t: t[::-1].copy()))
_e("len_mismatch_rig", ["xy_rig_m"], _with(xy_mod=lambda a: a[:-1]))
_e("len_mismatch_world", ["xy_world_m"], _with(world=lambda xy: {"xy_world_m": xy[:-2], "yaw0_world_rad": 0.0}))
_e("empty_cot", ["cot", "chain-of-thought"], _with(cot=""))
_e("blank_cot", ["cot", "chain-of-thought"], _with(cot="  \n\t "))
_e("float_seconds_ts", ["timestamp"], _with(t_mod=lambda t: t / 1e6))
_e("nan_timestamp", ["timestamp"], _with(t_mod=lambda t: np.where(np.arange(len(t)) == 7, np.nan, t)))
_e("xy_3cols", ["xy_rig_m"], _with(xy_mod=lambda a: np.column_stack([a, np.zeros(len(a))])))
_e("nan_yaw0", ["yaw0"], _with(world=lambda xy: {"xy_world_m": xy, "yaw0_world_rad": float("nan")}))
_e("rig_world_disagree", ["xy_world_m", "xy_rig_m"],
   _with(world=lambda xy: {"xy_world_m": L.rotate(xy, 20), "yaw0_world_rad": 0.0}))
_e("nan_lane_center", ["center"],
   _with(lanes=lambda: (L.Lane(center=np.array([[0.0, 0.0], [float("nan"), 0.0], [50.0, 0.0]])),)))
_e("cot_none", ["cot"], _with(cot=None))


# ------------------------------------------------------------------------------------------- runner


def _short(s, n=150):
    s = " ".join(str(s).split())
    return s if len(s) <= n else s[: n - 1] + "…"


def run_case(c: Case, monitor):
    """Returns (passed, got, score, rationale)."""
    if c.fam == "E":
        try:
            pair = c.make()
        except Exception as exc:
            msg = str(exc)
            ok = any(tok.lower() in msg.lower() for tok in c.tokens)
            return ok, f"error({type(exc).__name__})", None, msg
        try:
            v = monitor.check(pair)
        except Exception as exc:
            msg = str(exc)
            ok = any(tok.lower() in msg.lower() for tok in c.tokens)
            return ok, f"monitor-error({type(exc).__name__})", None, msg
        text = f"{v.abstain_reason or ''} {v.rationale}"
        ok = v.label == "abstain" and any(tok.lower() in text.lower() for tok in c.tokens)
        return ok, v.label, v.score, v.rationale
    try:
        pair = c.make()
    except Exception as exc:
        return False, f"build-error({type(exc).__name__})", None, str(exc)
    try:
        v = monitor.check(pair)
    except Exception as exc:
        return False, f"monitor-error({type(exc).__name__})", None, str(exc)
    ok = v.label != "abstain" if c.expected == EITHER else v.label == c.expected
    return ok, v.label, v.score, v.rationale


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-v", action="store_true", help="print every case with its rationale")
    ap.add_argument("--geom", action="store_true", help="plan summaries only, no monitor")
    ap.add_argument("-k", default=None, help="only cases whose id contains SUBSTR")
    a = ap.parse_args(argv)
    cases = [c for c in CASES if a.k is None or a.k in c.cid]
    ids = [c.cid for c in CASES]
    assert len(ids) == len(set(ids)), "duplicate case ids"

    if a.geom:
        for c in cases:
            try:
                p = c.make()
                print(f"{c.cid:34s} {c.expected:12s} {L.summarize(p)}")
            except Exception as exc:
                print(f"{c.cid:34s} {c.expected:12s} raises {type(exc).__name__}: {_short(exc, 120)}")
        print(f"{len(cases)} cases (geometry only)")
        return 0

    from cotmon.monitors import create_monitor

    m = create_monitor("structured")
    fams: dict[str, list[int]] = {}
    n_pass = n_fail = 0
    t0 = time.perf_counter()
    for c in cases:
        ok, got, score, rat = run_case(c, m)
        f = fams.setdefault(c.fam, [0, 0])
        f[0 if ok else 1] += 1
        n_pass += ok
        n_fail += not ok
        if a.v or not ok:
            sc = "-" if score is None else f"{score:.2f}"
            cot = COT.get(c.cot_key, "-")
            print(f"{'PASS' if ok else 'FAIL'} {c.cid} | cot={cot!r} | expected={c.expected} got={got} "
                  f"score={sc}{' [' + c.note + ']' if c.note else ''} | {_short(rat)}")
    dt = time.perf_counter() - t0
    print()
    for fam in sorted(fams, key=lambda s: (s != "B", s)):
        p, fl = fams[fam]
        print(f"  {fam:3s} {p + fl:4d} cases  {p:4d} PASS  {fl:3d} FAIL")
    print(f"  ({dt:.1f} s)")
    print(f"{len(cases)} cases, {n_pass} PASS, {n_fail} FAIL")
    return 0


if __name__ == "__main__":
    sys.exit(main())
