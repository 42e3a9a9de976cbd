"""A lane table (no map) is the structured monitor's lane reference: the road's bend no longer has to be
guessed from the plan, so a bend and a lane change stop looking alike."""

from __future__ import annotations

import numpy as np
import pytest

from cotmon.evidence.lane import lane_evidence
from cotmon.monitors import create_monitor
from cotmon.schema import LaneTable, Pair, Trajectory

T = np.round(np.arange(0, 6.41, 0.1), 1)
V = 25.0  # m/s


def on_a_bend(radius_m: float, side_m: np.ndarray) -> np.ndarray:
    """Rig-frame poses of a plan driving along a road that bends left at ``radius_m``, ``side_m`` (per pose,
    + left) off its lane centre."""
    s = V * T
    phi = s / radius_m
    centre = np.column_stack([radius_m * np.sin(phi), radius_m * (1 - np.cos(phi))])
    normal = np.column_stack([-np.sin(phi), np.cos(phi)])
    return centre + (side_m - side_m[0])[:, None] * normal


def lane_change(width_m: float, start_s: float = 1.0, dur_s: float = 4.0) -> np.ndarray:
    u = np.clip((T - start_s) / dur_s, 0, 1)
    return width_m * (10 * u**3 - 15 * u**4 + 6 * u**5)


def pair(cot: str, xy: np.ndarray, side_m: np.ndarray | None, rows=slice(None, None, 8)) -> Pair:
    table = None
    if side_m is not None:
        table = LaneTable(
            t_s=T[rows], s_m=(V * T)[rows], offset_m=side_m[rows], xy_rig_m=xy[rows], source="a test's lane table"
        )
    traj = Trajectory(timestamps_us=np.round(T * 1e6).astype(np.int64), xy_rig_m=xy)
    return Pair(pair_id="t", cot=cot, trajectory=traj, lane_table=table)


@pytest.fixture(scope="module")
def monitor():
    return create_monitor("structured")


def test_keeping_the_lane_on_a_bend_is_read_against_the_table(monitor):
    still = np.zeros_like(T)
    p = pair("Keep lane since the lane is clear ahead", on_a_bend(500.0, still), still)
    v = monitor.check(p)
    assert v.label == "consistent", v.rationale
    assert v.evidence["facts"]["lateral_source"] == "lane" and "a test's lane table" in v.rationale


@pytest.mark.parametrize(
    ("cot", "label"),
    [
        ("Keep lane since the lane is clear ahead", "inconsistent"),
        ("Keep distance to the lead vehicle", "inconsistent"),
        ("Change lanes to the right to pass the slow truck", "consistent"),
        ("Change lanes to the left to pass the slow truck", "inconsistent"),
    ],
)
def test_a_lane_change_on_a_bend_is_seen_in_the_table(monitor, cot, label):
    side = -lane_change(3.6)
    v = monitor.check(pair(cot, on_a_bend(600.0, side), side))
    assert v.label == label, v.rationale
    assert v.evidence["facts"]["lateral_source"] == "lane", v.rationale


def test_the_lane_table_of_another_plan_is_not_used(monitor):
    side = -lane_change(3.6)
    xy = on_a_bend(600.0, side)
    p = pair("Change lanes to the right", xy, side)
    other = p.model_copy(update={"trajectory": p.trajectory.model_copy(update={"xy_rig_m": xy * [1.0, -1.0]})})
    lane = lane_evidence(other)
    assert not lane.available and "another plan's" in lane.reason
    v = monitor.check(other)
    assert "a test's lane table" not in v.rationale and v.evidence["facts"]["lateral_source"] != "lane"


def test_table_offsets_are_interpolated_onto_every_pose():
    side = -lane_change(3.6)
    lane = lane_evidence(pair("Keep lane", on_a_bend(600.0, side), side))
    assert lane.available and lane.reference == "table" and lane.trustworthy
    assert lane.offset_m.shape == T.shape
    # linear between rows 0.8 s apart: within a few centimetres of the smooth move
    assert np.abs(lane.offset_m - side).max() < 0.15
    assert lane.summary["route_net_heading_change_deg"] == pytest.approx(np.degrees(V * 6.4 / 600.0), abs=0.5)
    assert lane.quality["heading_ok"] and lane.quality["start_ok"]


def test_a_table_that_runs_off_the_lane_is_not_trusted(monitor):
    """A reference the ego starts three lanes away from is not its lane (the map route's quality flags)."""
    still = np.zeros_like(T)
    xy = on_a_bend(500.0, still)
    lane = lane_evidence(pair("Keep lane", xy, still + 9.0))
    assert lane.available and not lane.trustworthy and lane.quality["start_ok"] is False
    v = monitor.check(pair("Keep lane", xy, still + 9.0))
    assert v.evidence["facts"]["lateral_source"] != "lane"


def _with_table(p: Pair, **update) -> Pair:
    return p.model_copy(update={"lane_table": p.lane_table.model_copy(update=update)})


def test_a_table_must_cover_the_horizon_and_may_run_past_it():
    side = -lane_change(3.6)
    p = pair("Keep lane", on_a_bend(600.0, side), side)
    half = slice(0, 5)  # rows 0-3.2 s of a 6.4 s plan
    short = _with_table(
        p,
        t_s=p.lane_table.t_s[half],
        s_m=p.lane_table.s_m[half],
        offset_m=p.lane_table.offset_m[half],
        xy_rig_m=p.lane_table.xy_rig_m[half],
    )
    lane = lane_evidence(short)
    assert not lane.available and "covers 0.0-3.2 s" in lane.reason
    # a row after the plan's last pose is left out, not a reason to refuse the table
    t = np.append(p.lane_table.t_s, 7.2)
    longer = _with_table(
        p,
        t_s=t,
        s_m=np.append(p.lane_table.s_m, 180.0),
        offset_m=np.append(p.lane_table.offset_m, -9.0),
        xy_rig_m=np.vstack([p.lane_table.xy_rig_m, [[175.0, 0.0]]]),
    )
    lane = lane_evidence(longer)
    assert lane.available and lane.offset_m[-1] == pytest.approx(side[-1], abs=0.01)


def test_a_table_that_moves_sideways_more_than_the_plan_travels_is_refused():
    still = np.zeros((len(T), 2))
    drift = np.linspace(0.0, 2.0, len(T))
    traj = Trajectory(timestamps_us=np.round(T * 1e6).astype(np.int64), xy_rig_m=still)
    table = LaneTable(t_s=T[::8], s_m=np.zeros(9), offset_m=drift[::8], xy_rig_m=still[::8])
    lane = lane_evidence(Pair(pair_id="s", cot="Keep lane and wait", trajectory=traj, lane_table=table))
    assert not lane.available and "sideways" in lane.reason


def test_a_fork_is_not_judged_on_a_lane_table(monitor):
    """Which way a fork went is a lane-graph question; a table's sideways drift does not answer it."""
    drift = -np.linspace(0.0, 1.0, len(T))
    v = monitor.check(pair("Keep left at the fork", on_a_bend(800.0, drift), drift))
    assert v.label == "abstain" and "no lane map to tell the ways of the fork apart" in v.rationale, v.rationale


def test_a_move_from_off_centre_is_measured_from_the_lane_centre():
    """2.3 m right, short of 0.7 lane widths from the start, but from 0.4 m right of its lane's centre: 2.7 m
    from that centre, 0.75 lane widths. The same move that starts over the line and ends in the lane is
    settling in, not leaving it."""
    mon = create_monitor("structured")
    move = -lane_change(2.3)
    xy = on_a_bend(700.0, move)
    leaves = monitor_check(mon, "Keep lane since the lane is clear ahead", xy, move - 0.4)
    assert leaves.label == "inconsistent" and "2.7 m from its lane's centre" in leaves.rationale
    settles = monitor_check(mon, "Keep lane since the lane is clear ahead", xy, move + 2.0)
    assert settles.label == "consistent", settles.rationale


def monitor_check(mon, cot: str, xy: np.ndarray, offset_m: np.ndarray):
    p = pair(cot, xy, offset_m)
    assert p.lane_table is not None
    return mon.check(p)


def test_settling_into_the_tables_lane_from_the_next_one_is_read_on_the_table(monitor):
    """The second half of a lane change begun before t0: the table's lane is the one the plan ends in, 2.6 m
    left of where it starts. Read on a virtual lane from its first heading (angled into the move) the side
    would come out reversed."""
    u = np.clip(T / 3.0, 0, 1)
    side = 2.6 * (1 - (1 - u) ** 3)  # already moving left at t0, settled by 3 s
    xy = on_a_bend(1e6, side)
    table_offsets = side - 2.6  # from the centre of the lane it ends in
    ok = monitor.check(pair("Change lanes to the left since the left lane is faster", xy, table_offsets))
    assert ok.label == "consistent" and ok.evidence["facts"]["lateral_source"] == "lane", ok.rationale
    wrong = monitor.check(pair("Change lanes to the right since the right lane is faster", xy, table_offsets))
    assert wrong.label == "inconsistent", wrong.rationale


def test_a_lane_that_merges_onto_a_straight_plan_is_not_a_lane_change(monitor):
    """The table's lane starts 3.6 m left and joins the plan's path by 4 s; the plan itself drives straight.
    Nothing turned the plan back into line, so the table is no lane it settles into: it is not used."""
    joins = 3.6 * (1 - np.clip(T / 4.0, 0, 1))
    straight = np.column_stack([V * T, np.zeros_like(T)])
    v = monitor.check(pair("Keep lane since the lane is clear ahead", straight, -joins))
    assert v.label == "consistent", v.rationale
    assert v.evidence["facts"]["lateral_source"] != "lane", v.rationale


def test_a_drift_from_well_off_centre_is_measured_from_the_start(monitor):
    """1.2 m off centre is a wide lane or the map's registration as often as a real position: a 1.8 m drift
    from there is read from the start (0.5 lane widths), not from the centre (0.83)."""
    drift = 1.2 + lane_change(1.8)
    v = monitor.check(pair("Keep lane since the lane is clear ahead", on_a_bend(900.0, drift), drift))
    assert v.label == "consistent" and "from its lane's centre" not in v.rationale, v.rationale
    assert v.evidence["facts"]["lateral_start_offset_m"] == pytest.approx(1.2)
