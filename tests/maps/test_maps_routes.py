"""Lane graph, routes and lane evidence on maps built in code."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cotmon.errors import MapError
from cotmon.evidence.lane import lane_evidence
from cotmon.kinematics.frames import world_from_rig
from cotmon.maps import LaneGraph, LaneGraphCache, map_geometry
from cotmon.schema import Lane, MapData, Pair, Trajectory


def _line(a, b, step=0.5):
    a, b = np.asarray(a, float), np.asarray(b, float)
    n = max(2, int(np.hypot(*(b - a)) / step) + 1)
    return np.linspace(a, b, n)


def _arc(center, radius, a0, a1, step=0.5):
    n = max(2, int(abs(a1 - a0) * radius / step) + 1)
    a = np.linspace(a0, a1, n)
    return np.c_[center[0] + radius * np.cos(a), center[1] + radius * np.sin(a)]


def _sample(poly, dist_m):
    seg = np.hypot(*np.diff(poly, axis=0).T)
    s = np.r_[0, np.cumsum(seg)]
    return np.c_[np.interp(dist_m, s, poly[:, 0]), np.interp(dist_m, s, poly[:, 1])]


def turn_pocket_intersection():
    """A long through lane; a left-turn pocket forks off it mid-lane, then an arc into a northbound lane."""
    through = _line((-50, 0), (100, 0))
    pocket = _line((20, 0.5), (45, 3.5))
    arc = _arc((45, 15.5), 12.0, -math.pi / 2, 0.0)
    north = _line((57, 15.5), (57, 100))
    lanes = [through, pocket, arc, north]
    ego_path = np.vstack([_line((0, 0), (20, 0.5)), pocket[1:], arc[1:], north[1:]])
    return lanes, ego_path


def _pair(xy_rig, lanes, frame="rig", yaw=0.0, origin=(0.0, 0.0), topology=None, pair_id="synthetic"):
    n = len(xy_rig)
    ts = (np.arange(n) * 100_000).astype(np.int64)
    kw = {}
    if frame == "world":
        world = world_from_rig(xy_rig, np.asarray(origin), yaw)
        kw = {"xy_world_m": world, "yaw0_world_rad": yaw}
        lanes = [world_from_rig(c, np.asarray(origin), yaw) for c in lanes]
    lane_objs = []
    for i, c in enumerate(lanes):
        t = (topology or {}).get(str(i))
        lane_objs.append(
            Lane(id=str(i), center=c, successors=tuple(t) if t is not None else (() if topology is not None else None))
        )
    traj = Trajectory(timestamps_us=ts, xy_rig_m=xy_rig, **kw)
    return Pair(
        pair_id=pair_id,
        cot="Turn left at the intersection",
        trajectory=traj,
        map=MapData(frame=frame, lanes=tuple(lane_objs)),
    )


def left_turn_pair(frame="rig", yaw=0.0):
    lanes, path = turn_pocket_intersection()
    xy = _sample(path, np.linspace(0, 72.0, 65))  # 11.25 m/s for 6.4 s: into the northbound lane
    return _pair(xy, lanes, frame=frame, yaw=yaw, origin=(310.0, -42.0))


def test_default_follows_a_turn_through_a_mid_lane_pocket_where_paper_goes_straight():
    pair = left_turn_pair()
    paper = lane_evidence(pair, "paper", cache=LaneGraphCache(maxsize=0))
    default = lane_evidence(pair, "default", cache=LaneGraphCache(maxsize=0))
    traj_net = paper.summary["traj_net_heading_change_deg"]
    assert traj_net > 80
    assert abs(paper.summary["route_net_heading_change_deg"]) < 5  # the straight through lane
    assert abs(paper.summary["heading_minus_route_net_deg"]) > 80
    assert paper.quality["max_abs_offset_m"] > 10 and not paper.trustworthy
    assert abs(default.summary["heading_minus_route_net_deg"]) < 5
    assert default.quality["max_abs_offset_m"] < 0.5
    assert default.trustworthy
    assert default.route_lanes == ("0", "1", "2", "3")


def test_world_frame_map_gives_the_same_offsets_and_rig_headings():
    rig = lane_evidence(left_turn_pair(), "default", cache=LaneGraphCache(maxsize=0))
    world = lane_evidence(left_turn_pair("world", yaw=2.1), "default", cache=LaneGraphCache(maxsize=0))
    np.testing.assert_allclose(world.offset_m, rig.offset_m, atol=1e-6)
    np.testing.assert_allclose(world.s_m, rig.s_m, atol=1e-6)
    np.testing.assert_allclose(world.route_heading_rad, rig.route_heading_rad, atol=1e-6)
    np.testing.assert_allclose(world.route_xy_rig_m, rig.route_xy_rig_m, atol=1e-6)
    assert world.rows == rig.rows


def test_lane_change_shows_as_a_one_lane_offset_against_the_start_lane():
    left = _line((-20, 3.5), (150, 3.5))
    right = _line((-20, 0), (150, 0))
    x = np.linspace(0, 64, 65)
    y = 3.5 / (1 + np.exp(-(x - 32) / 5))
    ev = lane_evidence(_pair(np.c_[x, y], [right, left]), "default", cache=LaneGraphCache(maxsize=0))
    assert ev.available and ev.route_lanes == ("0",)
    assert ev.delta_offset_m[-1] == pytest.approx(y[-1] - y[0], abs=1e-6)
    assert ev.rows[0]["s_lane"] == 0.0 and ev.rows[-1]["t"] == 6.4
    assert ev.trustworthy


def test_given_topology_connects_lanes_the_geometric_test_would_not():
    a = _line((-10, 0), (30, 0))
    b = _line((40, 0), (150, 0))  # a 10 m gap: geometrically unconnected
    xy = np.c_[np.linspace(0, 64, 65), np.zeros(65)]
    topo = lane_evidence(_pair(xy, [a, b], topology={"0": ["1"]}), "default", cache=LaneGraphCache(maxsize=0))
    geo = lane_evidence(_pair(xy, [a, b]), "default", cache=LaneGraphCache(maxsize=0))
    assert topo.route_lanes == ("0", "1")
    assert geo.route_lanes == ("0",) and geo.quality["route_end"] == "dead_end"
    assert topo.quality["progress_coverage"] > geo.quality["progress_coverage"]


def test_geometric_graph_connects_both_orientations_with_forward_connectors():
    a = _line((0, 0), (20, 0))
    b = _line((21, 0), (40, 0))  # continues a (1 m gap, straight ahead)
    c = _line((21, 2.5), (40, 2.5))  # 2.7 m away but sideways: not a continuation
    g = LaneGraph(map_geometry(MapData(frame="rig", lanes=tuple(Lane(center=x) for x in (a, b, c)))))
    assert g.n_nodes == 6
    fwd = {(g.lane_id(n), bool(g.reversed[n])) for n in g.successors(0)}
    assert fwd == {("1", False)}
    back = {(g.lane_id(n), bool(g.reversed[n])) for n in g.successors(3)}  # b reversed -> a reversed
    assert back == {("0", True)}


def test_no_map_and_far_map_are_explicit_no_reference():
    pair = left_turn_pair()
    bare = pair.model_copy(update={"map": None})
    ev = lane_evidence(bare)
    assert not ev.available and ev.reason == "no map" and not ev.trustworthy
    far = _pair(np.asarray(pair.trajectory.xy_rig_m), [_line((0, 500), (100, 500))])
    ev = lane_evidence(far, "default", cache=LaneGraphCache(maxsize=0))
    assert not ev.available and "from the ego" in ev.reason
    assert ev.as_dict()["reason"] == ev.reason


def test_malformed_lane_geometry_raises_map_error_naming_the_element():
    bad = np.array([[0.0, 0.0], [np.nan, 1.0]])
    m = MapData.model_construct(
        frame="rig",
        lanes=(
            Lane.model_construct(
                id="7",
                center=bad,
                left_edge=None,
                right_edge=None,
                successors=None,
                predecessors=None,
                left_neighbor=None,
                right_neighbor=None,
            ),
        ),
        road_edges=(),
        stop_lines=(),
        other_lines=(),
    )
    pair = left_turn_pair().model_copy(update={"map": m, "scene_file": "scene.json"})
    with pytest.raises(MapError) as exc:
        lane_evidence(pair, cache=LaneGraphCache(maxsize=0))
    assert "scene.json" in str(exc.value) and "lanes[0].center" in str(exc.value)


def test_graph_is_built_once_per_scene_and_cold_gives_the_same_answer():
    pair = left_turn_pair()
    cache = LaneGraphCache()
    first = lane_evidence(pair, "default", cache=cache)
    second = lane_evidence(pair, "default", cache=cache)
    assert (cache.misses, cache.hits) == (1, 1)
    cold = lane_evidence(pair, "default", cache=LaneGraphCache(maxsize=0))
    assert first.rows == second.rows == cold.rows


def test_graph_cache_does_not_hand_an_inline_map_the_graph_of_its_scene_file():
    from cotmon.demo import demo_pairs
    from cotmon.maps.cache import LaneGraphCache
    from cotmon.maps.graph import GraphConfig

    a, b = demo_pairs()[0].map, next(p for p in demo_pairs() if "turn" in p.pair_id).map
    cache = LaneGraphCache()
    g1 = cache.get(a, GraphConfig(), scene_file="/scene.json")[1]
    assert cache.get(a, GraphConfig(), scene_file="/scene.json")[1] is g1  # same map: cached
    assert cache.get(b, GraphConfig(), scene_file="/scene.json")[1] is not g1  # different map, same name
    assert (cache.hits, cache.misses) == (1, 2)


def test_a_repeated_end_point_does_not_drop_the_lane_and_short_segments_still_cover_a_highway_plan():
    """Map exports repeat points at segment joints, and cut highways into 12 m pieces: neither may cost the
    plan its lane reference (a 180 m plan over 12 m pieces needs 16 lanes)."""
    from cotmon.demo.geometry import straight
    from cotmon.evidence.lane import lane_evidence
    from cotmon.maps import LaneGraphCache
    from cotmon.schema import Lane, MapData, Pair, Trajectory

    road = straight((-20.0, 0.0), 0.0, 240.0, step_m=2.0)
    pieces = [road[k : k + 7] for k in range(0, len(road) - 1, 6)]  # 12 m segments sharing their ends
    pieces[1] = np.vstack([pieces[1][:1], pieces[1], pieces[1][-1:]])  # the ego's segment repeats both ends
    lanes = tuple(Lane(id=str(k), center=c) for k, c in enumerate(pieces))
    ts = (np.arange(65) * 100_000).astype(np.int64)
    xy = np.column_stack([np.linspace(0.0, 28.0 * 6.4, 65), np.zeros(65)])
    pair = Pair(
        pair_id="highway",
        cot="Keep lane",
        trajectory=Trajectory(timestamps_us=ts, xy_rig_m=xy),
        map=MapData(frame="rig", lanes=lanes),
    )
    ev = lane_evidence(pair, "default", cache=LaneGraphCache(maxsize=0))
    assert ev.trustworthy and ev.quality["route_end"] == "covered"
    assert len(ev.route_lanes) >= 16 and abs(float(np.max(np.abs(ev.offset_m)))) < 0.05


def test_a_lane_sampled_finer_than_the_minimum_segment_is_thinned_not_lost():
    from cotmon.maps.projection import Reference

    xy = np.column_stack([np.arange(0, 150, 0.05), np.zeros(3000)])
    ref = Reference.from_xy(xy, min_segment_m=0.1)
    assert ref.n_segments > 1000 and abs(ref.length_m - xy[-1, 0]) < 0.1


@pytest.mark.parametrize("spacing", ["mixed", "uneven"])
def test_a_lane_sampled_about_as_finely_as_the_minimum_segment_keeps_its_length_and_indices(spacing):
    from cotmon.maps.projection import Reference

    rng = np.random.default_rng(0)
    if spacing == "mixed":  # 0.05 m with one 0.2 m gap
        x = np.concatenate([np.arange(0, 75, 0.05), 75.15 + np.arange(0, 75, 0.05)])
    else:  # uniform in 0.07–0.13 m
        x = np.cumsum(np.concatenate([[0.0], rng.uniform(0.07, 0.13, 1500)]))
    xy = np.column_stack([x, np.zeros_like(x)])
    ref = Reference.from_xy(xy, min_segment_m=0.1)
    assert abs(ref.length_m - (x[-1] - x[0])) < 1e-9  # straight: nothing lost, the tail included
    assert ref.xy_m is xy or np.array_equal(ref.xy_m, xy)  # the polyline as given
    assert np.allclose(xy[ref.seg_index], ref.seg_start_m)  # segments index it
