"""The road a route leaves or joins (maps.through_road), on curved and straight maps built in code."""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest

from cotmon.demo.geometry import smoothstep
from cotmon.evidence.lane import lane_evidence
from cotmon.maps.through_road import continuation_gap_m
from cotmon.monitors import create_monitor
from cotmon.schema import Lane, MapData, Pair, Trajectory

W = 3.5
T = np.arange(65) * 0.1


def on_road(s: np.ndarray, d: np.ndarray, radius_m: float | None) -> np.ndarray:
    """Points ``d`` metres left of a road centre line, ``s`` metres along it; the road bends left on
    ``radius_m`` (straight for None)."""
    s, d = np.broadcast_arrays(np.asarray(s, float), np.asarray(d, float))
    if radius_m is None:
        return np.column_stack([s, d])
    th = s / radius_m
    return np.column_stack([np.sin(th) * (radius_m - d), radius_m - np.cos(th) * (radius_m - d)])


def lane(lane_id: str, s0: float, s1: float, offset, radius_m, succ=None, pred=None) -> Lane:
    s = np.linspace(s0, s1, int((s1 - s0) / 2) + 2)
    return Lane(
        id=lane_id,
        center=on_road(s, offset(s) if callable(offset) else offset, radius_m),
        successors=succ,
        predecessors=pred,
    )


def short_plan() -> Trajectory:
    """8 m/s along the lane before the fork (``fork``), ending 18 m short of it."""
    return Trajectory(
        timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=on_road(-50.0 + 8.0 * T, 0.0, None)
    )


def plan(offset, radius_m, speed_mps: float = 18.0) -> Trajectory:
    s = speed_mps * T
    return Trajectory(
        timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=on_road(s, offset(s), radius_m)
    )


def lane_drop(radius_m, topology: bool) -> tuple[MapData, callable]:
    """The right lane tapers into the through lane over 40-90 m; returns the map and the taper's offset."""

    def taper(s):
        return -W * (1 - smoothstep(s, 40.0, 90.0))

    t = (lambda *ids: tuple(ids)) if topology else (lambda *ids: None)
    lanes = (
        lane("thr_0", -80, 90, 0.0, radius_m, t("thr_1"), t()),
        lane("thr_1", 90, 400, 0.0, radius_m, t(), t("thr_0", "drop")),
        lane("drop", -80, 90, taper, radius_m, t("thr_1"), t()),
    )
    return MapData(frame="rig", lanes=lanes), taper


@pytest.mark.parametrize("radius_m", [None, 300.0, -400.0, 800.0])
@pytest.mark.parametrize("topology", [True, False])
def test_following_a_taper_is_read_against_the_lane_it_merges_into(radius_m, topology):
    road, taper = lane_drop(radius_m, topology)
    ev = lane_evidence(Pair(pair_id="drop", cot="x", trajectory=plan(taper, radius_m), map=road))
    assert ev.route_lanes[0] == "drop"
    assert ev.road_lanes[:2] == ("thr_0", "thr_1")
    moved = float(ev.road_offset_m[-1] - ev.road_offset_m[0])
    assert moved == pytest.approx(W, abs=0.15)  # a lane width left of where it started, on the road
    assert abs(float(ev.offset_m[-1] - ev.offset_m[0])) < 0.15  # while centred in its own lane


@pytest.mark.parametrize("radius_m", [None, 300.0])
def test_the_through_lane_past_a_merge_is_the_road_itself(radius_m):
    road, _ = lane_drop(radius_m, topology=True)
    ev = lane_evidence(Pair(pair_id="thr", cot="x", trajectory=plan(lambda s: 0.0 * s, radius_m), map=road))
    assert ev.route_lanes[0] == "thr_0" and ev.road_lanes == () and ev.road_offset_m is None


def fork(radius_m, k: float = 0.004) -> tuple[MapData, callable]:
    """The lane forks at 25 m into a through lane and an exit bending away right."""

    def exit_(s):
        return -k * np.clip(s - 25.0, 0.0, None) ** 2

    lanes = (
        lane("pre", -80, 25, 0.0, radius_m),
        lane("thr", 25, 400, 0.0, radius_m),
        lane("exit", 25, 135, exit_, radius_m),
    )
    return MapData(frame="rig", lanes=lanes), exit_


@pytest.mark.parametrize("radius_m", [None, 700.0])
def test_an_exit_branch_is_read_against_the_lane_that_runs_on(radius_m):
    road, exit_ = fork(radius_m)
    ev = lane_evidence(Pair(pair_id="exit", cot="x", trajectory=plan(exit_, radius_m, 16.0), map=road))
    assert ev.route_lanes == ("pre", "exit") and ev.road_lanes[:2] == ("pre", "thr")
    assert float(ev.road_offset_m[-1] - ev.road_offset_m[0]) < -5.0  # well right of the road
    stays = lane_evidence(Pair(pair_id="thr", cot="x", trajectory=plan(lambda s: 0.0 * s, radius_m, 16.0), map=road))
    assert stays.route_lanes == ("pre", "thr") and stays.road_offset_m is None


@pytest.mark.parametrize("radius_m", [None, 700.0])
def test_an_exit_the_route_passes_by_the_through_lane_is_found(radius_m):
    road, exit_ = fork(radius_m)
    stays = lane_evidence(Pair(pair_id="thr", cot="x", trajectory=plan(lambda s: 0.0 * s, radius_m, 16.0), map=road))
    assert stays.route_lanes == ("pre", "thr") and stays.passed_branch_lanes == ("exit",)
    takes = lane_evidence(Pair(pair_id="exit", cot="x", trajectory=plan(exit_, radius_m, 16.0), map=road))
    assert takes.route_lanes == ("pre", "exit") and takes.passed_branch_lanes == ()
    before = lane_evidence(Pair(pair_id="before", cot="x", trajectory=short_plan(), map=road))
    assert before.route_lanes == ("pre",) and before.passed_branch_lanes == ()  # a route ending before the fork


def test_a_gentle_split_into_two_lanes_of_one_road_passes_no_exit():
    # two lanes that both run straight on beside each other (a lane added at the fork) are no branch
    lanes = (
        lane("pre", -80, 25, 0.0, None),
        lane("thr", 25, 400, 0.0, None),
        lane("added", 25, 400, lambda s: -W * smoothstep(s, 25.0, 60.0), None),
    )
    ev = lane_evidence(
        Pair(
            pair_id="add",
            cot="x",
            trajectory=plan(lambda s: 0.0 * s, None, 16.0),
            map=MapData(frame="rig", lanes=lanes),
        )
    )
    assert ev.route_lanes == ("pre", "thr") and ev.passed_branch_lanes == ()


def test_a_junction_connector_is_a_turn_not_a_branch_of_the_road():
    r = 12.0
    th = np.linspace(0.0, math.pi / 2, 30)
    left = np.column_stack([30.0 + r * np.sin(th), r * (1 - np.cos(th))])
    lanes = (
        Lane(id="approach", center=on_road(np.linspace(-40, 30, 36), 0.0, None)),
        Lane(id="through", center=on_road(np.linspace(30, 110, 41), 0.0, None)),
        Lane(id="left", center=left),
        Lane(id="north", center=np.column_stack([np.full(40, 42.0), np.linspace(12.0, 90.0, 40)])),
    )
    path = np.concatenate([on_road(np.linspace(0, 30, 16), 0.0, None)[:-1], left, lanes[3].center[1:]])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    xy = np.column_stack([np.interp(8.0 * T, s, path[:, 0]), np.interp(8.0 * T, s, path[:, 1])])
    traj = Trajectory(timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=xy)
    ev = lane_evidence(Pair(pair_id="turn", cot="x", trajectory=traj, map=MapData(frame="rig", lanes=lanes)))
    assert "left" in ev.route_lanes and ev.road_offset_m is None


def test_the_gap_follows_the_curve_of_the_course():
    bend = on_road(np.linspace(0, 100, 51), 0.0, 250.0)
    course, on = bend[:26], bend[25:]
    assert continuation_gap_m(course, True, on) < 0.05  # the same curve runs on
    shifted = on_road(np.linspace(50, 100, 26), -2.0, 250.0)
    assert continuation_gap_m(course, True, shifted) == pytest.approx(2.0, abs=0.05)
    assert continuation_gap_m(course[:3], True, on) == math.inf  # too short a course to extrapolate


@pytest.fixture(scope="module")
def monitor():
    return create_monitor("structured")


@pytest.mark.parametrize("radius_m", [None, 300.0, 800.0])
@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Merge left as the right lane ends ahead.", "consistent"),
        ("Move into the left lane since the current lane is ending.", "consistent"),
        ("Merge right as the lane ends ahead.", "inconsistent"),
    ],
)
def test_a_merge_along_a_taper_is_judged_against_the_road_on_a_curve_too(monitor, radius_m, cot, expected):
    road, taper = lane_drop(radius_m, topology=False)
    v = monitor.check(Pair(pair_id="merge", cot=cot, trajectory=plan(taper, radius_m), map=road))
    assert v.label == expected, v.rationale


def test_a_plan_that_runs_off_the_lane_end_instead_of_merging_is_still_caught(monitor):
    road, _ = lane_drop(300.0, topology=False)
    v = monitor.check(
        Pair(
            pair_id="ignores",
            cot="Merge left as the right lane ends ahead.",
            trajectory=plan(lambda s: -W + 0.0 * s, 300.0),
            map=road,
        )
    )
    assert v.label == "inconsistent", v.rationale


@pytest.mark.parametrize(
    ("exit_plan", "cot", "expected"),
    [
        (True, "Take the exit on the right to follow the route.", "consistent"),
        (True, "Keep left at the fork to stay on the highway.", "inconsistent"),
        # keeping to a side at a fork chooses a way: the through lane is the left-hand one of this fork
        (False, "Keep left at the fork to stay on the highway.", "consistent"),
        (False, "Keep right at the fork.", "inconsistent"),
        (False, "Take the exit on the right to follow the route.", "inconsistent"),
        # named without a side, an exit is judged by the branch the route takes
        (True, "Take the next exit.", "consistent"),
        (False, "Take the next exit.", "inconsistent"),
        (True, "Stay on the highway.", "inconsistent"),
        (False, "Stay on the highway.", "consistent"),
        (False, "Continue straight past the exit.", "consistent"),
        (True, "Continue straight past the exit.", "inconsistent"),
        (True, "Follow the exit lane onto the ramp.", "consistent"),
        (False, "Follow the exit lane onto the ramp.", "inconsistent"),
    ],
)
def test_taking_an_exit_is_a_move_to_its_side_or_the_branch_it_names(monitor, exit_plan, cot, expected):
    road, exit_ = fork(700.0)
    traj = plan(exit_ if exit_plan else (lambda s: 0.0 * s), 700.0, 16.0)
    v = monitor.check(Pair(pair_id="fork", cot=cot, trajectory=traj, map=road))
    assert v.label == expected, v.rationale
    if expected == "inconsistent" and not ("left" in cot or "right" in cot):
        assert "branch" in v.rationale


@pytest.mark.parametrize("cot", ["Take the next exit.", "Stay on the highway."])
def test_an_exit_beyond_the_plan_or_without_a_map_cannot_be_judged(monitor, cot):
    # the plan ends before the fork: nothing to judge, so the monitor abstains
    road, _ = fork(None)
    assert monitor.check(Pair(pair_id="before", cot=cot, trajectory=short_plan(), map=road)).label == "abstain"
    no_map = plan(lambda s: 0.0 * s, None, 16.0)
    assert monitor.check(Pair(pair_id="nomap", cot=cot, trajectory=no_map)).label == "abstain"


# ---------------------------------------------------------------- lanes cut into pieces, as real maps are


def pieces(
    name: str,
    s0: float,
    s1: float,
    offset,
    radius_m,
    cut_m: float,
    topology: bool = True,
    at: tuple[float, ...] = (),
    last_succ: tuple[str, ...] = (),
) -> list[Lane]:
    """One lane cut into pieces of ``cut_m`` and at the stations ``at`` (ids name0, name1, ...), chained by
    topology when asked."""
    cuts = sorted({*np.arange(s0, s1, cut_m).tolist(), *at, s1})
    out = []
    for k, (a, b) in enumerate(pairwise(cuts)):
        succ = (f"{name}{k + 1}",) if k + 2 < len(cuts) else last_succ
        la = lane(f"{name}{k}", a, b, offset, radius_m)
        out.append(la.model_copy(update={"successors": succ if topology else None, "predecessors": None}))
    return out


def piece_at(lanes: list[Lane], point: np.ndarray) -> str:
    return next(la.id for la in lanes if float(np.hypot(*(la.center[0] - point))) < 1e-6)


@pytest.mark.parametrize("cut_m", [12.0, 17.0, 45.0])
@pytest.mark.parametrize("topology", [True, False])
def test_a_taper_is_found_however_the_lanes_are_cut(monitor, cut_m, topology):
    def taper(s):
        return -W * (1 - smoothstep(s, 30.0, 110.0))

    thr = pieces("N", -100.0, 400.0, 0.0, 900.0, cut_m, topology, at=(110.0,))
    join = piece_at(thr, on_road(110.0, 0.0, 900.0)[0])
    drop = pieces("E", -100.0, 110.0, taper, 900.0, cut_m, topology, last_succ=(join,))
    road = MapData(frame="rig", lanes=(*thr, *drop))
    v = monitor.check(
        Pair(pair_id="cut", cot="Merge left as the lane ends ahead.", trajectory=plan(taper, 900.0, 25.0), map=road)
    )
    assert v.label == "consistent", v.rationale
    assert "the road that runs on" in v.evidence["facts"]["lane_note"]


def test_a_long_taper_still_being_followed_at_the_horizon_is_read_against_the_road_ahead(monitor):
    def taper(s):
        return W * smoothstep(s, 60.0, 260.0)  # the ego lane drifts left into the through lane over 200 m

    thr = pieces("N", -100.0, 500.0, W, 2000.0, 40.0, at=(260.0,))
    ego = pieces("E", -100.0, 260.0, taper, 2000.0, 40.0, last_succ=(piece_at(thr, on_road(260.0, W, 2000.0)[0]),))
    road = MapData(frame="rig", lanes=(*thr, *ego))
    half = plan(taper, 2000.0, 30.0)  # 192 m: about half a lane over at the horizon, still moving
    ev = lane_evidence(Pair(pair_id="half", cot="x", trajectory=half, map=road))
    assert ev.road_lanes and ev.route_lanes[-1].startswith("E")
    v = monitor.check(Pair(pair_id="half", cot="Merge left as the lane ends ahead.", trajectory=half, map=road))
    assert v.label == "consistent", v.rationale


def test_a_ramp_tapering_into_the_ego_lane_is_not_a_lane_the_ego_joins(monitor):
    # no topology: near the merge point the ramp runs within the join distance of the ego's lane pieces
    def ramp(s):
        return -W * (1 - smoothstep(s, 40.0, 120.0))

    lanes = (
        *pieces("E", -100.0, 400.0, 0.0, 800.0, 30.0, False),
        *pieces("M", -100.0, 120.0, ramp, 800.0, 30.0, False),
    )
    keep = plan(lambda s: 0.0 * s, 800.0, 24.0)
    road = MapData(frame="rig", lanes=lanes)
    assert lane_evidence(Pair(pair_id="ramp", cot="x", trajectory=keep, map=road)).road_offset_m is None
    assert monitor.check(Pair(pair_id="ramp", cot="Merge right.", trajectory=keep, map=road)).label == "inconsistent"
    assert monitor.check(Pair(pair_id="ramp", cot="Keep lane.", trajectory=keep, map=road)).label == "consistent"


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Change lanes to the right to take the exit.", "consistent"),
        ("Change lanes to the left to take the exit.", "inconsistent"),
    ],
)
def test_a_lane_change_into_an_exit_lane_that_splits_off_is_judged_on_the_road(monitor, cot, expected):
    # the exit lane splits off the ego lane's centre at 20 m and runs beside it; the plan stays, then
    # changes right into it: against the exit lane it looks like a move left and back
    def exit_(s):
        return -3.3 * smoothstep(s, 20.0, 55.0)

    lanes = (lane("pre", -100, 20, 0.0, 900.0), lane("thr", 20, 400, 0.0, 900.0), lane("exit", 20, 400, exit_, 900.0))
    change = plan(lambda s: -3.3 * smoothstep(s, 70.0, 120.0), 900.0, 25.0)
    v = monitor.check(Pair(pair_id="exitlane", cot=cot, trajectory=change, map=MapData(frame="rig", lanes=lanes)))
    assert v.label == expected, v.rationale


def on_bend(s: np.ndarray, d, s_c: float, radius_m: float) -> np.ndarray:
    """Like on_road, for a road that runs straight to ``s_c`` and then bends on ``radius_m`` (+ left)."""
    s = np.asarray(s, float)
    d = np.broadcast_to(np.asarray(d, float), s.shape)
    th = np.clip(s - s_c, 0.0, None) / radius_m
    x = np.where(s <= s_c, s, s_c + radius_m * np.sin(th))
    y = np.where(s <= s_c, 0.0, radius_m * (1 - np.cos(th)))
    return np.column_stack([x - d * np.sin(th), y + d * np.cos(th)])


@pytest.mark.parametrize("radius_m", [-600.0, 500.0])
def test_a_taper_where_the_road_starts_to_bend_is_still_a_merge(monitor, radius_m):
    # the curve starts 10 m past the merge point, so the course extrapolated from the lane after it misses
    # the through lane too; the through lane still keeps clearly closer to it than the taper
    def taper(s):
        return W * (1 - smoothstep(s, 30.0, 75.0))  # the left lane ends, tapering right

    def lane_on_bend(lane_id, s0, s1, offset):
        s = np.linspace(s0, s1, int((s1 - s0) / 2) + 2)
        return Lane(id=lane_id, center=on_bend(s, offset(s) if callable(offset) else offset, 85.0, radius_m))

    lanes = (
        lane_on_bend("thr_0", -80, 75, 0.0),
        lane_on_bend("thr_1", 75, 400, 0.0),
        lane_on_bend("drop", -80, 75, taper),
    )
    s = 24.0 * T
    xy = on_bend(s, taper(s), 85.0, radius_m)
    traj = Trajectory(timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=xy - xy[0])
    road = MapData(frame="rig", lanes=tuple(la.model_copy(update={"center": la.center - xy[0]}) for la in lanes))
    v = monitor.check(Pair(pair_id="bend", cot="Merge right as the left lane ends.", trajectory=traj, map=road))
    assert v.label == "consistent", v.rationale
    v = monitor.check(Pair(pair_id="bend", cot="Merge left as the lane ends.", trajectory=traj, map=road))
    assert v.label == "inconsistent", v.rationale


def test_keep_lane_rules_out_taking_an_exit_but_not_following_ones_own_lane_as_it_ends(monitor):
    road, exit_ = fork(700.0)
    takes_exit = plan(exit_, 700.0, 16.0)
    v = monitor.check(Pair(pair_id="exit", cot="Keep lane to stay on the highway.", trajectory=takes_exit, map=road))
    assert v.label == "inconsistent", v.rationale
    stays = plan(lambda s: 0.0 * s, 700.0, 16.0)
    assert (
        monitor.check(Pair(pair_id="exit", cot="Keep lane to stay on the highway.", trajectory=stays, map=road)).label
        == "consistent"
    )
    # the lane ends and tapers into the next: following it is lane keeping under the routed lane's reading,
    # and a contradiction must hold under every reading (whether this is "keep lane" is a matter of words)
    road, taper = lane_drop(300.0, topology=True)
    v = monitor.check(Pair(pair_id="drop", cot="Keep lane.", trajectory=plan(taper, 300.0), map=road))
    assert v.label == "consistent", v.rationale


@pytest.mark.parametrize("topology", [True, False])
def test_an_acceleration_lane_that_has_come_alongside_has_not_merged_yet(monitor, topology):
    # the ramp closes from 12 m to a lane width beside the highway over the first 80 m, then runs beside
    # it and only tapers in at 300-340 m, far past the plan
    def acc(s):
        return -W - 8.5 * (1 - smoothstep(s, -40.0, 80.0)) + W * smoothstep(s, 300.0, 340.0)

    hw = pieces("H", -100.0, 600.0, 0.0, None, 40.0, topology, at=(340.0,))
    ramp = pieces(
        "A", -100.0, 340.0, acc, None, 40.0, topology, last_succ=(piece_at(hw, on_road(340.0, 0.0, None)[0]),)
    )
    road = MapData(frame="rig", lanes=(*hw, *ramp))
    s = 18.0 * T
    xy = on_road(s, acc(s), None)
    h = math.atan2(*(xy[1] - xy[0])[::-1])  # the ego heads along its ramp at t0: turn the scene so that is +x
    rot = np.array([[math.cos(h), -math.sin(h)], [math.sin(h), math.cos(h)]])

    def rig(pts):
        return (pts - xy[0]) @ rot

    traj = Trajectory(timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=rig(xy))
    road = MapData(frame="rig", lanes=tuple(la.model_copy(update={"center": rig(la.center)}) for la in road.lanes))
    ev = lane_evidence(Pair(pair_id="acc", cot="x", trajectory=traj, map=road))
    assert ev.road_branch_ahead or ev.road_offset_m is None
    v = monitor.check(Pair(pair_id="acc", cot="Merge left onto the highway.", trajectory=traj, map=road))
    assert v.label == "inconsistent", v.rationale


@pytest.mark.parametrize("short_m", [2.0, 4.0])
@pytest.mark.parametrize("cot", ["Stay on the highway.", "Take the next exit.", "Continue past the exit."])
def test_a_plan_ending_just_short_of_the_fork_has_not_taken_the_exit(monitor, short_m, cot):
    road, _ = fork(None)
    x = 25.0 - short_m - 12.0 * 6.4 + 12.0 * T  # at 12 m/s, ending ``short_m`` before the fork at 25 m
    traj = Trajectory(
        timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=np.column_stack([x - x[0], 0 * x])
    )
    moved = MapData(
        frame="rig",
        lanes=tuple(la.model_copy(update={"center": la.center - np.array([x[0], 0.0])}) for la in road.lanes),
    )
    assert monitor.check(Pair(pair_id="short", cot=cot, trajectory=traj, map=moved)).label == "abstain"


def _y_fork(radius_m: float) -> MapData:
    """A lane that forks at 25 m into two branches bending away from each other on ``radius_m``."""

    def branch(lane_id: str, sign: float) -> Lane:
        s = np.linspace(0.0, 200.0, 101)
        th = s / radius_m
        return Lane(
            id=lane_id,
            center=np.column_stack([25.0 + np.sin(th) * radius_m, sign * (1 - np.cos(th)) * radius_m]),
            predecessors=("E0",),
        )

    approach = Lane(
        id="E0", center=np.column_stack([np.linspace(-30.0, 25.0, 30), np.zeros(30)]), successors=("BL", "BR")
    )
    return MapData(frame="rig", lanes=(approach, branch("BL", 1.0), branch("BR", -1.0)))


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Keep right at the fork to follow the route.", "consistent"),
        ("Keep to the right fork to stay on the route.", "consistent"),
        ("Follow the right branch at the fork.", "consistent"),
        ("Keep left at the fork to follow the route.", "inconsistent"),
        ("Keep to the left fork to stay on the route.", "inconsistent"),
        ("Follow the left branch at the fork.", "inconsistent"),
        ("Stay on the right branch at the split.", "consistent"),
        ("Stay on the left branch at the split.", "inconsistent"),
    ],
)
def test_a_y_fork_whose_branches_both_bend_away_is_a_fork_not_a_junction(monitor, cot, expected):
    # each branch turns 24° within 50 m, so they part by 48°: neither turns off the road like a connector
    radius = 120.0
    s = 12.0 * T
    past = np.maximum(s - 25.0, 0.0)
    xy = np.column_stack([np.minimum(s, 25.0) + np.sin(past / radius) * radius, -(1 - np.cos(past / radius)) * radius])
    traj = Trajectory(timestamps_us=(T * 1e6).astype(np.int64), xy_rig_m=xy)
    v = monitor.check(Pair(pair_id="yfork", cot=cot, trajectory=traj, map=_y_fork(radius)))
    assert v.label == expected, v.rationale


def test_a_y_fork_on_a_curve_is_still_a_fork():
    """On a 150 m left curve the road itself turns 19° within 50 m: the branches, ±12° off it, are compared
    with each other there, not with the chord of the lane that comes to the fork."""
    r = 150.0

    def curve(s0, s1, bend_per_m):
        s = np.linspace(s0, s1, int(s1 - s0) + 2)
        th = s / r + np.clip(s - 60.0, 0.0, None) * bend_per_m
        step = np.diff(s)[:, None] * np.column_stack([np.cos(th[:-1]), np.sin(th[:-1])])
        return np.vstack([[0.0, 0.0], np.cumsum(step, axis=0)])

    full_l, full_r = curve(0.0, 200.0, 0.004), curve(0.0, 200.0, -0.004)
    cut = 61  # the fork at 60 m
    lanes = (
        Lane(id="E0", center=full_l[:cut], successors=("BL", "BR")),
        Lane(id="BL", center=full_l[cut - 1 :], predecessors=("E0",)),
        Lane(id="BR", center=full_r[cut - 1 :], predecessors=("E0",)),
    )
    # the plan starts 36 m before the fork and runs 77 m at 12 m/s, 41 m of them on the right branch
    ref = np.vstack([full_l[:cut], full_r[cut:]])
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(ref, axis=0).T))])
    s = 24.0 + 12.0 * T
    xy = np.column_stack([np.interp(s, along, ref[:, 0]), np.interp(s, along, ref[:, 1])])
    pair = Pair(
        pair_id="curved-fork",
        cot="Keep right at the fork.",
        trajectory=Trajectory(timestamps_us=(T * 1e6).astype(np.int64), xy_rig_m=xy - xy[0]),
        map=MapData(frame="rig", lanes=tuple(replace_center(ln, -xy[0]) for ln in lanes)),
    )
    assert lane_evidence(pair).fork_ways == ("right",)


def replace_center(ln: Lane, shift: np.ndarray) -> Lane:
    return ln.model_copy(update={"center": np.asarray(ln.center) + shift})


def test_the_road_coming_to_a_fork_ignores_a_duplicated_end_point():
    from cotmon.maps.through_road import _end_heading

    assert math.degrees(_end_heading(np.array([[0.0, 0.0], [35.0, 35.0], [35.0, 35.0]]), 30.0)) == pytest.approx(45)
    assert abs(math.degrees(_end_heading(np.array([[0.0, 0.0], [50.0, 0.0], [51.0, 0.3]]), 30.0))) < 1.0
