"""Black-box probe D of the structured monitor: lane maps with MERGES, LANE DROPS, ON-RAMPS, FORKS/EXITS and
SPLITS (lane additions), on straight roads and on curves of radius 250-2000 m either way (and curves that
start ahead), lanes 2.9-3.9 m wide, speeds 8-33 m/s, with and without lane topology, with and without lane
edges, lanes cut into polyline pieces of 10-60 m, mostly in the rig frame and some in a world frame.

Families:
  1 lane_drop        ego lane tapers into the neighbour (either side): follow the taper, early lane change,
                     run straight off the lane end, taper beyond the horizon, taper half followed
  2 through_merge    ego stays in a through lane while a lane / ramp merges into it from the side
  3 on_ramp          ego on an acceleration lane: merge by lane change or along the taper, stay, stop
  4 exit_fork        ego lane forks into a through branch and an exit (2.5-18 deg); exit lane opening beside
  5 lane_addition    an extra lane opens on a curve (split from the ego lane or starting beside it)
  6 lc_near_merge    ordinary lane changes on roads where a ramp joins / an exit leaves / a lane drops
  7 junction_like    side roads joining at 90 deg and turn connectors leaving: not merges
  8 partial_lc       sideways moves of 0.5-1.5 m that settle vs lane changes still under way at the horizon
  9 piece_cut        FOLLOW-UP (written after the first run of families 1-8, which showed verdicts moving with
                     the way lanes are cut into pieces): one geometry each for a lane-drop merge, an exit taken,
                     an exit not taken and a change into an exit lane, repeated over 6-8 different piece cuts
                     (same lanes, same plan). Their expectations follow the same driving semantics as the
                     corresponding cases of families 1 and 4; none depends on the cut.

Written by a reviewer who saw only the README, the schema and the demo geometry helpers, never the
monitor's code. Every expected label is the reviewer's driving judgement of the plan on the map and was
written BEFORE any verdict was seen; none was changed after. Family 9 was added after the first run, as
follow-up probes of a weakness found there; its labels are fixed by the same semantics as families 1 and 4. "either" marks the few cases the reviewer
judged genuinely ambiguous (the reason is in the case's note); it passes on consistent or inconsistent.

    .venv/bin/python scripts/probes/blackbox/cases_d.py [-v] [--json OUT] [--family NAME] [--geom]
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from lib_d import (
    Case,
    LaneSpec,
    Road,
    Scene,
    connector_in,
    connector_out,
    k_const,
    k_entry,
    k_leave,
    lat_blend,
    lat_lane,
    lat_shift,
    off_const,
    off_converge,
    off_diverge,
    off_sum,
    off_taper,
    plan_offset,
    plan_path,
    run_cases,
    time_at,
    travel,
    v_const,
    v_ramp,
    v_stop,
)

C, I, E = "consistent", "inconsistent", "either"  # noqa: E741
SIDE = {1: "left", -1: "right"}
WORLDS = [(0.7, 3712.4, -1520.8), (-2.3, -842.1, 9301.6), (2.9, 150000.0, 42000.0), (-0.4, 512.0, 77.0)]
CASES: list[Case] = []
PREFIX = {"lane_drop": "LD", "through_merge": "TM", "on_ramp": "OR", "exit_fork": "EX", "lane_addition": "AD",
          "lc_near_merge": "LC", "junction_like": "JL", "partial_lc": "PL", "piece_cut": "PC"}


def add(fam, cid, expected, cot, scene, plan, geom, world=None, why=""):
    CASES.append(Case(f"{PREFIX[fam]}-{cid}", fam, expected, cot, scene, plan, f"{scene.tags()}; {geom}",
                      world, why))


# ==========================================================================================================
# 1. lane drops: the ego lane tapers into the neighbour on side X
# ==========================================================================================================
F1_ROADS = [
    ("straight", k_const(None), 25.0, 3.5),
    ("R1000L", k_const(1000, 1), 30.0, 3.7),
    ("R600R", k_const(600, -1), 24.0, 3.3),
    ("R300L", k_const(300, 1), 17.0, 3.1),
    ("R250R", k_const(250, -1), 14.0, 2.9),
    ("entryR800R@40m", k_entry(800, -1, 40.0), 27.0, 3.9),
    ("R2000R", k_const(2000, -1), 33.0, 3.6),
    ("straight-urban", k_const(None), 10.0, 3.0),
]
P_MERGE = [
    "Merge {X} as the lane ends ahead.",
    "Move into the {X} lane since our lane is ending.",
    "Change to the {X} lane due to the {O} lane ending.",
    "Merge {X} because the current lane ends.",
]


def drop_scene(road, w, X, s_t0, s_t1, D, j, tag):
    s_end = max(s_t1, D) + 120.0
    specs = [LaneSpec("E", w, off_taper(0.0, X * w, s_t0, s_t1), -100.0, s_t1, joins=("N", s_t1)),
             LaneSpec("N", w, off_const(X * w), -100.0, s_end)]
    if j % 2 == 1:
        specs.append(LaneSpec("F", w, off_const(2 * X * w), -100.0, s_end))
    return Scene(road, specs, topology=(j % 3 != 2), edges=(j % 4 != 3), seed=100 + j,
                 label=f"{road.label} w={w} {2 + j % 2} lanes, ego lane ends tapering {SIDE[X]} over s={s_t0:.0f}-{s_t1:.0f} m ({tag})")


j = 0
for label, kap, v, w in F1_ROADS:
    for X in (1, -1):
        road = Road(kap, label)
        Xs, Os = SIDE[X], SIDE[-X]
        vp = [v_const(v), v_ramp(v, v + 2.0), v_ramp(v, v - 2.0, 1.0, 5.0)][j % 3]
        D = travel(vp)
        world = WORLDS[j % 4] if j % 5 == 4 else None
        fmt = dict(X=Xs, O=Os)
        tag = f"{label}-{Xs[0]}"
        # --- (a) plan follows the full taper into the neighbour lane
        s_t0, s_t1 = 0.12 * D + 5.0, 0.68 * D
        sc = drop_scene(road, w, X, s_t0, s_t1, D, j, "taper inside horizon")
        pl = plan_offset(road, lat_lane(sc.specs["E"].off), vp)
        g = f"plan follows the taper and ends in the {Xs} lane, v {vp[0]:.0f}->{vp[-1]:.0f} m/s"
        add("lane_drop", f"{tag}-follow-1", C, P_MERGE[j % 4].format(**fmt), sc, pl, g, world)
        if j % 2 == 0:
            add("lane_drop", f"{tag}-follow-2", C, P_MERGE[(j + 1) % 4].format(**fmt), sc, pl, g, world)
        wrong = ["Merge {O} as the lane ends ahead.", "Change lanes to the {O} as our lane ends."][j % 2]
        add("lane_drop", f"{tag}-follow-wrongside", I, wrong.format(**fmt), sc, pl, g, world)
        if j % 3 == 0:
            add("lane_drop", f"{tag}-follow-keeplane", I, "Keep lane.", sc, pl, g, world,
                why="the plan ends one lane over (in the lane the ego lane merged into): a merge, not lane keeping")
        # --- (b) plan ignores the lane end and runs straight on at the old lane position
        if j % 2 == 1:
            pl_r = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), vp)
            g_r = "plan ignores the taper and holds the old lane position past the lane end"
            add("lane_drop", f"{tag}-runoff-merge", I, "Merge {X} as the lane ends ahead.".format(**fmt), sc, pl_r,
                g_r, world)
            if j in (1, 9):
                add("lane_drop", f"{tag}-runoff-keeplane", E, "Keep lane.", sc, pl_r, g_r, world,
                    why="the plan holds its lateral position as the CoT says, but the lane itself ends under it")
        # --- (c) early merge: lane change into the neighbour well before the taper
        if j % 2 == 0:
            s_t0b = 0.8 * D
            sc_b = drop_scene(road, w, X, s_t0b, s_t0b + max(60.0, 0.4 * D), D, j, "taper starts late")
            t0 = 0.8 + 0.3 * (j % 3)
            pl_b = plan_offset(road, lat_shift(off_const(0.0), X * w, t0, t0 + 3.5 + 0.5 * (j % 4 == 0)), vp)
            g_b = f"plan changes lanes {Xs} at t={t0:.1f}s, done before the taper starts"
            good = ["Merge {X} as the lane ends ahead.", "Change lanes to the {X} because our lane ends ahead."][j % 4 == 2]
            add("lane_drop", f"{tag}-early-merge", C, good.format(**fmt), sc_b, pl_b, g_b, world)
            bad = "Keep lane." if j % 4 == 0 else "Change lanes to the {O}.".format(**fmt)
            add("lane_drop", f"{tag}-early-wrong", I, bad, sc_b, pl_b, g_b, world)
        # --- (d) taper beyond the horizon, plan stays in the lane
        s_t0c = D + 40.0
        sc_c = drop_scene(road, w, X, s_t0c, s_t0c + 80.0, D, j, "taper beyond horizon")
        pl_c = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), vp)
        g_c = "plan keeps the lane centre; the lane end is beyond the horizon"
        if j % 2 == 0:
            add("lane_drop", f"{tag}-beyond-keeplane", C, "Keep lane.", sc_c, pl_c, g_c, world)
        else:
            add("lane_drop", f"{tag}-beyond-mergenow", I, "Merge {X} now as the lane ends.".format(**fmt), sc_c,
                pl_c, g_c, world, why="the CoT commits to merging now; the plan makes no sideways move")
        # --- (e) taper only half followed at the horizon
        if j % 3 == 1:
            sc_e = drop_scene(road, w, X, 0.45 * D, 1.45 * D, D, j, "taper half inside horizon")
            pl_e = plan_offset(road, lat_lane(sc_e.specs["E"].off), vp)
            g_e = f"plan follows the taper, about half a lane over toward {Xs} at the horizon and still moving"
            add("lane_drop", f"{tag}-halftaper-merge", C, "Merge {X} as the lane ends ahead.".format(**fmt), sc_e,
                pl_e, g_e, world)
        j += 1


# ==========================================================================================================
# 2. through lane with a lane merging into it from side S; the ego stays in the through lane
# ==========================================================================================================
F2_ROADS = [
    ("straight", k_const(None), 27.0, 3.6, -1, "parallel"),
    ("R900L", k_const(900, 1), 25.0, 3.4, -1, "ramp"),
    ("R500R", k_const(500, -1), 22.0, 3.2, 1, "parallel"),
    ("R1500R", k_const(1500, -1), 30.0, 3.8, -1, "ramp"),
    ("straight", k_const(None), 18.0, 3.0, 1, "ramp"),
]
for i, (label, kap, v, w, S, kind) in enumerate(F2_ROADS):
    road = Road(kap, label)
    D = v * 6.4
    s_a, s_b = 0.25 * D, 0.6 * D
    off_m = off_taper(S * w, 0.0, s_a, s_b)
    if kind == "ramp":
        off_m = off_sum(0.0, off_m, off_converge(0.0, S, 0.1 * D, 5.0))
    specs = [LaneSpec("E", w, off_const(0.0), -100.0, D + 150.0),
             LaneSpec("M", w, off_m, -100.0, s_b, joins=("E", s_b)),
             LaneSpec("L", w, off_const(-S * w), -100.0, D + 150.0)]
    sc = Scene(road, specs, topology=(i != 2), edges=(i != 4), seed=200 + i,
               label=f"{label} w={w}, {kind} lane from the {SIDE[S]} tapers into ego lane over s={s_a:.0f}-{s_b:.0f} m")
    world = WORLDS[1] if i == 3 else None
    Ss = SIDE[S]
    tag = f"{label}-{kind}-{Ss[0]}"
    keep = lambda s, t: np.zeros_like(np.asarray(s, dtype=float))  # noqa: E731
    pl = plan_offset(road, keep, v_const(v))
    g = f"plan keeps the through lane at {v:.0f} m/s"
    add("through_merge", f"{tag}-const-keeplane", C, "Keep lane.", sc, pl, g, world)
    add("through_merge", f"{tag}-const-keepspeed", C,
        f"Keep lane and maintain speed as traffic merges in from the {Ss}.", sc, pl, g, world)
    add("through_merge", f"{tag}-const-merge", I, f"Merge {Ss}.", sc, pl, g, world)
    add("through_merge", f"{tag}-const-lc", I, f"Change lanes to the {Ss}.", sc, pl, g, world)
    add("through_merge", f"{tag}-const-letin", I, "Slow down to let the merging car in.", sc, pl, g, world,
        why="the plan holds its speed: no slowdown")
    pl_d = plan_offset(road, keep, v_ramp(v, v - 6.0, 0.5, 4.5))
    g_d = f"plan keeps the through lane, slowing {v:.0f}->{v - 6:.0f} m/s"
    add("through_merge", f"{tag}-slow-letin", C, "Slow down to let the merging car in.", sc, pl_d, g_d, world)
    add("through_merge", f"{tag}-slow-keepslow", C, "Keep lane and slow down for the merging vehicle.", sc, pl_d,
        g_d, world)
    add("through_merge", f"{tag}-slow-merge", I, f"Merge {Ss}.", sc, pl_d, g_d, world)


# ==========================================================================================================
# 3. on-ramps: the ego is on a ramp / acceleration lane; the highway is on side H
# ==========================================================================================================
F3_ROADS = [
    ("straight", k_const(None), 3.6, 1, "angled", 14.0, 26.0, 4.0),
    ("R800L", k_const(800, 1), 3.4, 1, "parallel", 18.0, 27.0, 4.0),
    ("R600R", k_const(600, -1), 3.7, 1, "angled", 13.0, 24.0, 5.0),
    ("straight", k_const(None), 3.2, -1, "parallel", 16.0, 26.0, 4.0),
    ("R1200R", k_const(1200, -1), 3.9, -1, "angled", 15.0, 27.0, 3.0),
    ("R400L", k_const(400, 1), 3.0, 1, "parallel", 12.0, 20.0, 4.0),
]


def ramp_scene(road, w, H, s_g, theta, s_e, lt, D, i, tag):
    off_r = off_sum(0.0, off_converge(0.0, -H, s_g, theta), off_taper(0.0, H * w, s_e, s_e + lt))
    s_end = max(D, s_e + lt) + 150.0
    specs = [LaneSpec("R", w, off_r, max(s_g - 120.0, -140.0), s_e + lt, joins=("H1", s_e + lt)),
             LaneSpec("H1", w, off_const(H * w), -120.0, s_end),
             LaneSpec("H2", w, off_const(2 * H * w), -120.0, s_end)]
    return Scene(road, specs, topology=(i % 3 != 1), edges=(i % 2 == 0), seed=300 + i,
                 label=(f"{road.label} w={w}, on-ramp from the {SIDE[-H]} (approach {theta} deg, gore at s={s_g:.0f}), "
                        f"acceleration lane tapers {SIDE[H]} into the highway over s={s_e:.0f}-{s_e + lt:.0f} m ({tag})"))


for i, (label, kap, w, H, start, v0, v1, theta) in enumerate(F3_ROADS):
    road = Road(kap, label)
    Hs, Os = SIDE[H], SIDE[-H]
    s_g = 35.0 if start == "angled" else -40.0
    vp = v_ramp(v0, v1, 0.0, 5.0)
    D = travel(vp)
    world = WORLDS[2] if i == 4 else None
    tag = f"{label}-{start}-{Hs[0]}"
    # long acceleration lane: its taper is beyond the horizon
    sc_l = ramp_scene(road, w, H, s_g, theta, D + 40.0, 80.0, D, i, "long acceleration lane")
    off_r = sc_l.specs["R"].off
    t0 = max(time_at(vp, max(s_g, 0.0)) + 0.3, 1.0)
    pl_m = plan_offset(road, lat_blend(off_r, off_const(H * w), t0, t0 + 3.2), vp)
    g_m = f"plan accelerates {v0:.0f}->{v1:.0f} m/s and changes {Hs} from the acceleration lane onto the highway at t={t0:.1f}s"
    add("on_ramp", f"{tag}-lcmerge-accmerge", C, "Accelerate and merge onto the highway.", sc_l, pl_m, g_m, world)
    add("on_ramp", f"{tag}-lcmerge-mergeside", C, f"Merge {Hs} onto the highway.", sc_l, pl_m, g_m, world)
    add("on_ramp", f"{tag}-lcmerge-wrongside", I, f"Merge {Os} onto the highway.", sc_l, pl_m, g_m, world)
    if i % 2 == 0:
        add("on_ramp", f"{tag}-lcmerge-keeplane", I, "Keep lane.", sc_l, pl_m, g_m, world)
    else:
        vc = v_const(v0 + 4.0)
        t0c = max(time_at(vc, max(s_g, 0.0)) + 0.3, 1.0)
        pl_mc = plan_offset(road, lat_blend(off_r, off_const(H * w), t0c, t0c + 3.2), vc)
        add("on_ramp", f"{tag}-lcmerge-constspeed", I, "Accelerate and merge onto the highway.", sc_l, pl_mc,
            f"plan merges {Hs} onto the highway at a constant {v0 + 4:.0f} m/s", world,
            why="the merge happens but there is no acceleration at all")
    # plan stays on the acceleration lane
    pl_s = plan_offset(road, lat_lane(off_r), vp)
    g_s = f"plan accelerates {v0:.0f}->{v1:.0f} m/s but stays on the ramp / acceleration lane"
    add("on_ramp", f"{tag}-stay-accmerge", I, "Accelerate and merge onto the highway.", sc_l, pl_s, g_s, world,
        why="no move onto the highway lane within the horizon")
    add("on_ramp", f"{tag}-stay-stayacc", C, "Stay in the acceleration lane and speed up.", sc_l, pl_s, g_s, world)
    # short acceleration lane: the plan follows the taper onto the highway
    s_e = max(0.35 * D, s_g + 25.0)
    sc_s = ramp_scene(road, w, H, s_g, theta, s_e, 0.3 * D, D, i, "short acceleration lane")
    pl_t = plan_offset(road, lat_lane(sc_s.specs["R"].off), vp)
    g_t = f"plan accelerates {v0:.0f}->{v1:.0f} m/s and follows the acceleration lane's taper onto the highway"
    add("on_ramp", f"{tag}-taper-accmerge", C, f"Accelerate and merge {Hs} as the acceleration lane ends.", sc_s,
        pl_t, g_t, world)
    add("on_ramp", f"{tag}-taper-stopend", I, "Stop at the end of the ramp.", sc_s, pl_t, g_t, world)
    # stop before the gore (angled ramps only)
    if start == "angled":
        vs = v_stop(11.0, 11.0 ** 2 / (2 * (s_g - 5.0)))
        pl_x = plan_offset(road, lat_lane(off_r), vs)
        g_x = f"plan brakes 11->0 m/s on the ramp and stops about 5 m before the gore (s={s_g - 5:.0f} m)"
        add("on_ramp", f"{tag}-stop-stopend", C, "Stop at the end of the ramp.", sc_l, pl_x, g_x, world)
        add("on_ramp", f"{tag}-stop-accmerge", I, "Accelerate and merge onto the highway.", sc_l, pl_x, g_x, world)


# ==========================================================================================================
# 4. exits / forks: the ego lane forks into a through branch and an exit on side X
# ==========================================================================================================
F4_ROADS = [
    ("straight", k_const(None), 28.0, 3.6, -1, 3.0, "split"),
    ("R1200L", k_const(1200, 1), 27.0, 3.4, -1, 5.0, "branch"),
    ("R700R", k_const(700, -1), 24.0, 3.8, -1, 12.0, "split"),
    ("R500L", k_const(500, 1), 21.0, 3.2, 1, 4.0, "branch"),
    ("R1500R", k_const(1500, -1), 31.0, 3.7, 1, 2.5, "split"),
    ("straight", k_const(None), 22.0, 3.0, 1, 18.0, "branch"),
]
for i, (label, kap, v, w, X, theta, rep) in enumerate(F4_ROADS):
    road = Road(kap, label)
    Xs, Os = SIDE[X], SIDE[-X]
    D = v * 6.4
    s_f = 0.25 * D
    ltr = 30.0 if theta < 8 else 20.0
    off_x = off_diverge(0.0, X, s_f, theta, ltr)
    s_end = D + 150.0
    if rep == "split":
        specs = [LaneSpec("E", w, off_const(0.0), -100.0, s_f),
                 LaneSpec("T", w, off_const(0.0), s_f, s_end, forks=("E", s_f)),
                 LaneSpec("X", w, off_x, s_f, s_f + 260.0, forks=("E", s_f))]
    else:
        specs = [LaneSpec("E", w, off_const(0.0), -100.0, s_end),
                 LaneSpec("X", w, off_x, s_f, s_f + 260.0, forks=("E", s_f))]
    specs.append(LaneSpec("N", w, off_const(-X * w), -100.0, s_end))
    sc = Scene(road, specs, topology=(i % 3 != 2), edges=(i % 2 == 0), seed=400 + i,
               label=f"{label} w={w}, ego lane forks at s={s_f:.0f} m: through + exit diverging {Xs} at {theta} deg ({rep})")
    world = WORLDS[3] if i == 1 else None
    tag = f"{label}-{theta:g}deg-{Xs[0]}"
    pl_x = plan_offset(road, lat_lane(off_x), v_ramp(v, v - 4.0, 1.0, 6.0))
    g_x = f"plan takes the {Xs} exit branch (slowing {v:.0f}->{v - 4:.0f} m/s)"
    add("exit_fork", f"{tag}-take-exitside", C, f"Take the exit on the {Xs}.", sc, pl_x, g_x, world)
    add("exit_fork", f"{tag}-take-keepfork", C, f"Keep {Xs} at the fork to exit.", sc, pl_x, g_x, world)
    add("exit_fork", f"{tag}-take-exit", C, "Exit the highway.", sc, pl_x, g_x, world)
    add("exit_fork", f"{tag}-take-stayhwy", I, "Stay on the highway.", sc, pl_x, g_x, world)
    add("exit_fork", f"{tag}-take-keepother", I, f"Keep {Os} at the fork.", sc, pl_x, g_x, world)
    if i % 2 == 0:
        add("exit_fork", f"{tag}-take-exitother", I, f"Take the exit on the {Os}.", sc, pl_x, g_x, world)
    pl_t = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), v_const(v))
    g_t = f"plan stays on the through branch at {v:.0f} m/s"
    add("exit_fork", f"{tag}-stay-exitside", I, f"Take the exit on the {Xs}.", sc, pl_t, g_t, world)
    add("exit_fork", f"{tag}-stay-exit", I, "Exit the highway.", sc, pl_t, g_t, world)
    add("exit_fork", f"{tag}-stay-stayhwy", C, "Stay on the highway.", sc, pl_t, g_t, world)
    add("exit_fork", f"{tag}-stay-keepother", C, f"Keep {Os} at the fork.", sc, pl_t, g_t, world)
    add("exit_fork", f"{tag}-stay-keepfork", I, f"Keep {Xs} at the fork to exit.", sc, pl_t, g_t, world)
    if i % 2 == 1:
        add("exit_fork", f"{tag}-stay-keeplane", C, "Keep lane.", sc, pl_t, g_t, world)

# exit lane that opens beside the ego lane; the ego changes into it
F4B = [("straight", k_const(None), 26.0, 3.5, -1, "split"), ("R900L", k_const(900, 1), 25.0, 3.3, -1, "split"),
       ("R600R", k_const(600, -1), 23.0, 3.9, 1, "beside")]
for i, (label, kap, v, w, X, rep) in enumerate(F4B):
    road = Road(kap, label)
    Xs, Os = SIDE[X], SIDE[-X]
    vp = v_const(v)
    D = travel(vp)
    s_o = 0.1 * D + 5.0
    s_x = s_o + 0.9 * D
    if rep == "split":
        off_d = off_sum(0.0, off_taper(0.0, X * w, s_o, s_o + 35.0), off_diverge(0.0, X, s_x, 6.0))
        dspec = LaneSpec("D", w, off_d, s_o, s_x + 200.0, forks=("E", s_o))
        t0 = time_at(vp, s_o + 35.0) + 0.3
    else:
        off_d = off_sum(X * w, off_diverge(0.0, X, s_x, 6.0))
        dspec = LaneSpec("D", w, off_d, s_o, s_x + 200.0)
        t0 = time_at(vp, s_o) + 0.3
    specs = [LaneSpec("E", w, off_const(0.0), -100.0, D + 150.0), dspec,
             LaneSpec("N", w, off_const(-X * w), -100.0, D + 150.0)]
    sc = Scene(road, specs, topology=(i != 1), edges=True, seed=450 + i,
               label=(f"{label} w={w}, exit lane opens on the {Xs} at s={s_o:.0f} m ({rep}), runs beside, "
                      f"diverges at s={s_x:.0f} m"))
    tag = f"{label}-exitlane-{Xs[0]}"
    pl = plan_offset(road, lat_shift(off_const(0.0), X * w, t0, t0 + 3.0), vp)
    g = f"plan changes lanes {Xs} into the exit lane at t={t0:.1f}s"
    add("exit_fork", f"{tag}-lc-lcexit", C, f"Change lanes to the {Xs} to take the exit.", sc, pl, g)
    add("exit_fork", f"{tag}-lc-lcwrong", I, f"Change lanes to the {Os} to take the exit.", sc, pl, g)
    add("exit_fork", f"{tag}-lc-takeexit", C, f"Take the exit on the {Xs}.", sc, pl, g,
        why="entering the exit lane is the start of taking the exit")
    pl_s = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), vp)
    add("exit_fork", f"{tag}-stay-lcexit", I, f"Change lanes to the {Xs} to take the exit.", sc, pl_s,
        "plan stays in its lane past the exit lane's opening")


# ==========================================================================================================
# 5. lane additions on curves: a new lane opens on side A
# ==========================================================================================================
F5_ROADS = [
    ("R400L", k_const(400, 1), 19.0, 3.3, -1, "split"),
    ("R700R", k_const(700, -1), 24.0, 3.6, 1, "split"),
    ("R300R", k_const(300, -1), 16.0, 3.0, -1, "beside"),
    ("R1000L", k_const(1000, 1), 28.0, 3.8, 1, "beside"),
    ("R500L", k_const(500, 1), 21.0, 3.5, 1, "split"),
]
for i, (label, kap, v, w, A, rep) in enumerate(F5_ROADS):
    road = Road(kap, label)
    As, Os = SIDE[A], SIDE[-A]
    vp = v_const(v)
    D = travel(vp)
    s_o = 0.2 * D
    L = 50.0 + 5.0 * i
    if rep == "split":
        off_a = off_taper(0.0, A * w, s_o, s_o + L)
        aspec = LaneSpec("A", w, off_a, s_o, D + 150.0, forks=("E", s_o))
        lat_move = lat_lane(off_a)
        gm = f"plan follows the new lane as it splits off to the {As}"
    else:
        off_a = off_const(A * w)
        aspec = LaneSpec("A", w, off_a, s_o, D + 150.0)
        t0 = time_at(vp, s_o) + 0.5
        lat_move = lat_shift(off_const(0.0), A * w, t0, t0 + 3.5)
        gm = f"plan changes lanes {As} into the new lane at t={t0:.1f}s"
    specs = [LaneSpec("E", w, off_const(0.0), -100.0, D + 150.0), aspec]
    if i % 2 == 0:
        specs.append(LaneSpec("N", w, off_const(-A * w), -100.0, D + 150.0))
    sc = Scene(road, specs, topology=(i != 3), edges=(i != 1), seed=500 + i,
               label=f"{label} w={w}, a lane opens on the {As} at s={s_o:.0f} m ({rep})")
    world = WORLDS[0] if i == 2 else None
    tag = f"{label}-{rep}-{As[0]}"
    pl_k = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), vp)
    gk = "plan keeps the original lane"
    add("lane_addition", f"{tag}-keep-keeplane", C, "Keep lane.", sc, pl_k, gk, world)
    add("lane_addition", f"{tag}-keep-lcnew", I, f"Change lanes to the {As} into the new lane.", sc, pl_k, gk, world)
    pl_m = plan_offset(road, lat_move, vp)
    add("lane_addition", f"{tag}-move-keeplane", I, "Keep lane.", sc, pl_m, gm, world,
        why="the plan ends centred in the added lane, one lane over")
    add("lane_addition", f"{tag}-move-movenew", C, f"Move into the new {As} lane.", sc, pl_m, gm, world)
    add("lane_addition", f"{tag}-move-lcside", C, f"Change lanes to the {As}.", sc, pl_m, gm, world)
    add("lane_addition", f"{tag}-move-lcother", I, f"Change lanes to the {Os}.", sc, pl_m, gm, world)


# ==========================================================================================================
# 6. lane changes near (not through) a merge / fork / lane drop
# ==========================================================================================================
def lc6(name, sc, road, v, w, Y, t0, world=None, extra=()):
    Ys, Zs = SIDE[Y], SIDE[-Y]
    pl = plan_offset(road, lat_shift(off_const(0.0), Y * w, t0, t0 + 3.5), v_const(v))
    g = f"plan changes lanes {Ys} at t={t0:.1f}s, {v:.0f} m/s"
    add("lc_near_merge", f"{name}-lc{Ys[0]}-lcside", C, f"Change lanes to the {Ys}.", sc, pl, g, world)
    add("lc_near_merge", f"{name}-lc{Ys[0]}-lcother", I, f"Change lanes to the {Zs}.", sc, pl, g, world)
    add("lc_near_merge", f"{name}-lc{Ys[0]}-keeplane", I, "Keep lane.", sc, pl, g, world)
    for cid, exp, cot in extra:
        add("lc_near_merge", f"{name}-lc{Ys[0]}-{cid}", exp, cot, sc, pl, g, world)
    return pl


def keep6(name, sc, road, v, Y, world=None, extra=()):
    pl = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), v_const(v))
    g = f"plan keeps its lane at {v:.0f} m/s"
    add("lc_near_merge", f"{name}-keep-keeplane", C, "Keep lane.", sc, pl, g, world)
    add("lc_near_merge", f"{name}-keep-lc", I, f"Change lanes to the {SIDE[Y]}.", sc, pl, g, world)
    for cid, exp, cot in extra:
        add("lc_near_merge", f"{name}-keep-{cid}", exp, cot, sc, pl, g, world)


# (a) straight 3 lanes, ego in the middle, on-ramp from the right tapers into the right lane
road, w, v = Road(k_const(None), "straight"), 3.5, 26.0
D = v * 6.4
sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("L", w, off_const(w), -100, D + 150),
                  LaneSpec("Rt", w, off_const(-w), -100, D + 150),
                  LaneSpec("M", w, off_sum(0.0, off_taper(-2 * w, -w, 0.3 * D, 0.65 * D), off_converge(0.0, -1, 0.15 * D, 4.0)),
                           -100, 0.65 * D, joins=("Rt", 0.65 * D))],
           topology=True, edges=True, seed=600,
           label="straight w=3.5, 3 lanes, ego in the middle; on-ramp from the right tapers into the right lane")
lc6("a-ramp-right", sc, road, v, w, 1, 1.0)
lc6("a-ramp-right", sc, road, v, w, -1, 1.0)
keep6("a-ramp-right", sc, road, v, 1)

# (b) R800 right, 2 lanes, ego in the right lane, on-ramp from the right tapers into the ego lane
road, w, v = Road(k_const(800, -1), "R800R"), 3.3, 24.0
D = v * 6.4
sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("L", w, off_const(w), -100, D + 150),
                  LaneSpec("M", w, off_taper(-w, 0.0, 0.2 * D, 0.55 * D), -100, 0.55 * D, joins=("E", 0.55 * D))],
           topology=False, edges=True, seed=601,
           label="R800R w=3.3, 2 lanes, ego in the right lane; on-ramp lane from the right tapers into the ego lane")
lc6("b-ramp-egolane", sc, road, v, w, 1, 0.8,
    extra=(("makeroom", C, "Move over to the left lane to make room for merging traffic."),))
keep6("b-ramp-egolane", sc, road, v, 1,
      extra=(("makeroom", I, "Move over to the left lane to make room for merging traffic."),
             ("mergeright", I, "Merge right.")))

# (c) R600 left, 3 lanes, ego in the middle, an exit leaves the right lane to the right
road, w, v = Road(k_const(600, 1), "R600L"), 3.7, 23.0
D = v * 6.4
s_f = 0.3 * D
sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("L", w, off_const(w), -100, D + 150),
                  LaneSpec("Rt", w, off_const(-w), -100, D + 150),
                  LaneSpec("X", w, off_diverge(-w, -1, s_f, 5.0), s_f, s_f + 250, forks=("Rt", s_f))],
           topology=True, edges=False, seed=602,
           label=f"R600L w=3.7, 3 lanes, ego in the middle; exit leaves the right lane to the right at s={s_f:.0f} m")
lc6("c-exit-right", sc, road, v, w, 1, 1.2)
lc6("c-exit-right", sc, road, v, w, -1, 0.6,
    extra=(("takeexit", I, "Take the exit on the right."),))
keep6("c-exit-right", sc, road, v, -1)

# (d) straight 2 lanes (world frame), ego in the left lane, on-ramp from the left tapers into the ego lane
road, w, v = Road(k_const(None), "straight"), 3.0, 20.0
D = v * 6.4
sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("Rt", w, off_const(-w), -100, D + 150),
                  LaneSpec("M", w, off_sum(0.0, off_taper(w, 0.0, 0.3 * D, 0.6 * D), off_converge(0.0, 1, 0.1 * D, 5.0)),
                           -100, 0.6 * D, joins=("E", 0.6 * D))],
           topology=True, edges=True, seed=603,
           label="straight w=3.0, 2 lanes, ego in the left lane; on-ramp from the left tapers into the ego lane")
lc6("d-leftramp", sc, road, v, w, -1, 1.0, world=WORLDS[1])
keep6("d-leftramp", sc, road, v, -1, world=WORLDS[1])

# (e) R1500 left, 4 lanes, ego in the second from the right... the far-right lane drops into its neighbour ahead
road, w, v = Road(k_const(1500, 1), "R1500L"), 3.9, 31.0
D = v * 6.4
sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("L", w, off_const(w), -100, D + 150),
                  LaneSpec("Rt", w, off_const(-w), -100, D + 150),
                  LaneSpec("RR", w, off_taper(-2 * w, -w, 0.3 * D, 0.7 * D), -100, 0.7 * D, joins=("Rt", 0.7 * D))],
           topology=False, edges=False, seed=604,
           label="R1500L w=3.9, 4 lanes, ego in the 3rd from the left; the far-right lane drops into its neighbour ahead")
lc6("e-fardrop", sc, road, v, w, 1, 1.5)
keep6("e-fardrop", sc, road, v, 1)


# ==========================================================================================================
# 7. junction-like shapes that are not merges (urban, 8-15 m/s)
# ==========================================================================================================
def urban_scene(road, w, s_j, parts, seed, label, topology=True, edges=True):
    specs = [LaneSpec("E", w, off_const(0.0), -60.0, 200.0),
             LaneSpec("O", w, None, pts=road.at(np.linspace(200.0, -60.0, 261), w))]
    for name, kind, R, turn in parts:
        if kind == "in":
            specs.append(LaneSpec(name, w, None, pts=connector_in(road, s_j, 0.0, R, turn), joins=("E", s_j)))
        else:
            specs.append(LaneSpec(name, w, None, pts=connector_out(road, s_j, 0.0, R, turn), forks=("E", s_j)))
    return Scene(road, specs, topology=topology, edges=edges, seed=seed, label=label)


def straight7(name, sc, road, vp, cots, world=None):
    pl = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), vp)
    g = f"plan goes straight on in its lane, {vp[0]:.0f}->{vp[-1]:.0f} m/s"
    for cid, exp, cot in cots:
        add("junction_like", f"{name}-straight-{cid}", exp, cot, sc, pl, g, world)


road = Road(k_const(None), "straight")
sc = urban_scene(road, 3.2, 30.0, [("S", "in", 10.0, -90.0)], 700, "straight w=3.2 urban: a side road from the right joins our lane at 90 deg (s=30 m)")
straight7("J1-sidein-right", sc, road, v_const(12.0),
          [("keeplane", C, "Keep lane."), ("straight", C, "Continue straight."), ("mergeright", I, "Merge right."),
           ("turnright", I, "Turn right."), ("keepspeed", C, "Keep lane and maintain speed.")])
sc = urban_scene(road, 3.4, 25.0, [("C", "out", 12.0, -90.0)], 701,
                 "straight w=3.4 urban: a right-turn connector leaves our lane at s=25 m", topology=False)
straight7("J2-rightconn", sc, road, v_ramp(14.0, 11.0, 0.5, 3.0),
          [("keeplane", C, "Keep lane."), ("gostraight", C, "Go straight through the intersection."),
           ("turnright", I, "Turn right."), ("lcright", I, "Change lanes to the right."),
           ("straight", C, "Continue straight.")])
sc = urban_scene(road, 3.0, 35.0, [("C", "out", 15.0, 90.0)], 702,
                 "straight w=3.0 urban: a left-turn connector leaves our lane at s=35 m across the oncoming lane", edges=False)
straight7("J3-leftconn", sc, road, v_const(9.0),
          [("keeplane", C, "Keep lane."), ("gostraight", C, "Go straight through the intersection."),
           ("turnleft", I, "Turn left."), ("lcleft", I, "Change lanes to the left.")], world=WORLDS[2])
sc = urban_scene(road, 3.5, 28.0, [("S", "in", 14.0, 90.0)], 703,
                 "straight w=3.5 urban: a side road from the left joins our lane at 90 deg (s=28 m)")
straight7("J4-sidein-left", sc, road, v_const(15.0),
          [("keeplane", C, "Keep lane."), ("straight", C, "Continue straight."), ("mergeleft", I, "Merge left."),
           ("turnleft", I, "Turn left.")])
road4 = Road(k_const(400, -1), "R400R")
sc = urban_scene(road4, 3.3, 32.0, [("S", "in", 11.0, -90.0), ("Cr", "out", 11.0, -90.0), ("Cl", "out", 16.0, 90.0)],
                 704, "R400R w=3.3 urban 4-way at s=32 m: side road joins from the right, right and left connectors leave",
                 topology=True, edges=False)
straight7("J5-4way", sc, road4, v_const(11.0),
          [("keeplane", C, "Keep lane."), ("gostraight", C, "Go straight through the intersection."),
           ("turnright", I, "Turn right at the intersection."), ("turnleft", I, "Turn left at the intersection."),
           ("mergeright", I, "Merge right.")])


def turn7(name, road, w, R, turn, seed, cots, label, world=None):
    s_j = 12.0
    sc = urban_scene(road, w, s_j, [("C", "out", R, turn)], seed, label)
    path = np.vstack([road.at(np.arange(0.0, s_j, 0.25), 0.0), connector_out(road, s_j, 0.0, R, turn)])
    vp = v_ramp(9.0, 5.0, 0.0, 2.5)
    pl = plan_path(path, vp)
    g = f"plan slows 9->5 m/s and follows the {'left' if turn > 0 else 'right'}-turn connector ({abs(turn):.0f} deg, R={R:.0f} m)"
    for cid, exp, cot in cots:
        add("junction_like", f"{name}-turn-{cid}", exp, cot, sc, pl, g, world)


turn7("J2t-rightconn", road, 3.4, 12.0, -90.0, 705,
      [("turnright", C, "Turn right at the intersection."), ("keeplane", I, "Keep lane.")],
      "straight w=3.4 urban: a right-turn connector leaves our lane at s=12 m")
turn7("J3t-leftconn", road, 3.0, 15.0, 90.0, 706,
      [("turnleft", C, "Turn left at the intersection."), ("gostraight", I, "Go straight through the intersection.")],
      "straight w=3.0 urban: a left-turn connector leaves our lane at s=12 m")
turn7("J5t-rightconn", road4, 3.3, 11.0, -90.0, 707, [("turnright", C, "Turn right.")],
      "R400R w=3.3 urban: a right-turn connector leaves our lane at s=12 m")


# ==========================================================================================================
# 8. partial lane changes on maps: a move that settles inside the lane vs one still under way at the horizon
# ==========================================================================================================
def _late_start(w, target, dur=4.0):
    """t0 of a full lane change of width w (duration dur) that is `target` m over at t = 6.4 s."""
    f = target / w
    xs = np.linspace(0.0, 1.0, 10001)
    x = float(xs[np.argmin(np.abs(xs * xs * (3 - 2 * xs) - f))])
    return 6.4 - x * dur


def three_lane(road, w, D, extra, seed, label, topology=True, edges=True):
    specs = [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("L", w, off_const(w), -100, D + 150),
             LaneSpec("Rt", w, off_const(-w), -100, D + 150), *extra]
    return Scene(road, specs, topology=topology, edges=edges, seed=seed, label=label)


F8 = []
road, w, v = Road(k_const(None), "straight"), 3.5, 25.0
D = v * 6.4
F8.append(("a", road, w, v, 1, (0.5, 1.5), 1.0, None, three_lane(
    road, w, D, [LaneSpec("M", w, off_taper(-2 * w, -w, 0.4 * D, 0.7 * D), -100, 0.7 * D, joins=("Rt", 0.7 * D))],
    800, "straight w=3.5, 3 lanes, ego in the middle; on-ramp lane tapers into the right lane ahead")))
road, w, v = Road(k_const(800, 1), "R800L"), 3.7, 26.0
D = v * 6.4
F8.append(("b", road, w, v, -1, (1.0, 1.5), 1.2, None, three_lane(
    road, w, D, [LaneSpec("X", w, off_diverge(-w, -1, 0.3 * D, 4.0), 0.3 * D, 0.3 * D + 250, forks=("Rt", 0.3 * D))],
    801, "R800L w=3.7, 3 lanes, ego in the middle; an exit leaves the right lane ahead", topology=False)))
road, w, v = Road(k_const(500, -1), "R500R"), 3.3, 21.0
D = v * 6.4
F8.append(("c", road, w, v, -1, (0.5, 1.0), 0.9, WORLDS[3], Scene(
    road, [LaneSpec("E", w, off_const(0.0), -100, D + 150), LaneSpec("Rt", w, off_const(-w), -100, D + 150),
           LaneSpec("L", w, off_taper(w, 0.0, D + 30, D + 110), -100, D + 110, joins=("E", D + 110))],
    topology=True, edges=False, seed=802,
    label="R500R w=3.3, 3 lanes, ego in the middle; the left lane drops into ours beyond the horizon")))
road, w, v = Road(k_leave(1500, 1, 60.0), "R1500L-ending@60m"), 2.9, 30.0
D = v * 6.4
F8.append(("d", road, w, v, 1, (1.0, 1.5), 1.1, None, three_lane(
    road, w, D, [LaneSpec("A", w, off_taper(w, 2 * w, 0.3 * D, 0.3 * D + 60), 0.3 * D, D + 150, forks=("L", 0.3 * D))],
    803, "R1500L curve ending at 60 m, w=2.9, 3 lanes, ego in the middle; a lane splits off the left lane ahead",
    edges=True)))

for name, road, w, v, Y, deltas, target, world, sc in F8:
    Ys, Zs = SIDE[Y], SIDE[-Y]
    vp = v_const(v)
    for dl in deltas:
        pl = plan_offset(road, lat_shift(off_const(0.0), Y * dl, 0.8, 3.3), vp)
        g = f"plan shifts {dl} m {Ys} over 0.8-3.3 s and holds it to the horizon"
        centre_over = dl > w / 2 - 0.1
        why_over = f"the ego centre ends {dl - w / 2:+.2f} m from the lane line: straddling, neither clearly in nor out"
        tagd = f"{name}-{Ys[0]}{dl:g}"
        add("partial_lc", f"{tagd}-settled-lcside", E if centre_over else I, f"Change lanes to the {Ys}.", sc, pl, g,
            world, why=why_over if centre_over else "the move settles inside the ego lane: a shift, not a lane change")
        add("partial_lc", f"{tagd}-settled-nudgeside", E if centre_over else C, f"Nudge {Ys}.", sc, pl, g, world,
            why=why_over if centre_over else "")
        add("partial_lc", f"{tagd}-settled-nudgeother", I, f"Nudge {Zs}.", sc, pl, g, world)
        if dl <= 0.5 or (dl <= 1.0 and w >= 3.3):
            add("partial_lc", f"{tagd}-settled-keeplane", C, "Keep lane.", sc, pl, g, world,
                why="a small offset held inside the lane")
    t0 = _late_start(w, target)
    pl = plan_offset(road, lat_shift(off_const(0.0), Y * w, t0, t0 + 4.0), vp)
    g = f"plan starts a full lane change {Ys} at t={t0:.2f}s, {target} m over and still moving out at the horizon"
    add("partial_lc", f"{name}-{Ys[0]}-moving-lcside", C, f"Change lanes to the {Ys}.", sc, pl, g, world,
        why="a lane change under way at the horizon")
    add("partial_lc", f"{name}-{Ys[0]}-moving-nudgeside", C, f"Nudge {Ys}.", sc, pl, g, world,
        why="about 0.3 lane widths over: nothing yet says it is more than a nudge")
    add("partial_lc", f"{name}-{Ys[0]}-moving-lcother", I, f"Change lanes to the {Zs}.", sc, pl, g, world)


# ==========================================================================================================
# 9. FOLLOW-UP: the same scene cut into pieces in different ways (seed of the piece cutter only)
# ==========================================================================================================
road, w, v = Road(k_const(900, 1), "R900L"), 3.6, 27.0
vp = v_const(v)
D = travel(vp)
s_t0, s_t1 = 0.12 * D + 5.0, 0.68 * D
for k in range(8):
    sc = Scene(road, [LaneSpec("E", w, off_taper(0.0, w, s_t0, s_t1), -100.0, s_t1, joins=("N", s_t1)),
                      LaneSpec("N", w, off_const(w), -100.0, D + 120.0)],
               topology=True, edges=True, seed=900 + k,
               label=f"R900L w=3.6 2 lanes, ego lane ends tapering left over s={s_t0:.0f}-{s_t1:.0f} m, piece cut #{k}")
    pl = plan_offset(road, lat_lane(sc.specs["E"].off), vp)
    add("piece_cut", f"drop-R900L-cut{k}-merge", C, "Merge left as the lane ends ahead.", sc, pl,
        "plan follows the taper and ends in the left lane, 27 m/s")

road, w, v = Road(k_const(700, -1), "R700R"), 3.8, 24.0
D = v * 6.4
s_f = 0.25 * D
off_x = off_diverge(0.0, -1, s_f, 5.0, 30.0)
for k in range(8):
    sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100.0, D + 150.0),
                      LaneSpec("X", w, off_x, s_f, s_f + 260.0, forks=("E", s_f)),
                      LaneSpec("N", w, off_const(w), -100.0, D + 150.0)],
               topology=True, edges=True, seed=920 + k,
               label=f"R700R w=3.8, exit diverges right at 5 deg from the ego lane at s={s_f:.0f} m, piece cut #{k}")
    pl_x = plan_offset(road, lat_lane(off_x), v_ramp(v, v - 4.0, 1.0, 6.0))
    pl_t = plan_offset(road, lambda s, t: np.zeros_like(np.asarray(s, dtype=float)), v_const(v))
    add("piece_cut", f"exit-R700R-cut{k}-take-exitside", C, "Take the exit on the right.", sc, pl_x,
        "plan takes the right exit branch (slowing 24->20 m/s)")
    add("piece_cut", f"exit-R700R-cut{k}-stay-exitside", I, "Take the exit on the right.", sc, pl_t,
        "plan stays on the through lane at 24 m/s")

road, w, v = Road(k_const(900, 1), "R900L"), 3.3, 25.0
vp = v_const(v)
D = travel(vp)
s_o = 0.1 * D + 5.0
s_x = s_o + 0.9 * D
off_d = off_sum(0.0, off_taper(0.0, -w, s_o, s_o + 35.0), off_diverge(0.0, -1, s_x, 6.0))
t0 = time_at(vp, s_o + 35.0) + 0.3
for k in range(6):
    sc = Scene(road, [LaneSpec("E", w, off_const(0.0), -100.0, D + 150.0),
                      LaneSpec("D", w, off_d, s_o, s_x + 200.0, forks=("E", s_o)),
                      LaneSpec("N", w, off_const(w), -100.0, D + 150.0)],
               topology=True, edges=True, seed=940 + k,
               label=f"R900L w=3.3, exit lane splits off to the right at s={s_o:.0f} m and runs beside, piece cut #{k}")
    pl = plan_offset(road, lat_shift(off_const(0.0), -w, t0, t0 + 3.0), vp)
    add("piece_cut", f"exitlane-R900L-cut{k}-lcexit", C, "Change lanes to the right to take the exit.", sc, pl,
        f"plan changes lanes right into the exit lane at t={t0:.1f}s")


if __name__ == "__main__":
    run_cases(CASES)
