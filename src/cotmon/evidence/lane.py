"""Lane-relative (Frenet) evidence, paper §IV-B3: progress, signed offset and their rates along the route.

Two presets:

* ``paper`` reproduces the artifact's ``map_graph`` lane reference exactly (artifact-facts §2b): geometric
  graph, route chosen by the smallest Σ e², route heading from the raw merged reference's segments.
* ``default`` keeps the search but fixes what goes wrong there: start lanes are oriented with the rig
  yaw (valid when the ego stands still) and must point within 60° of it; the route cost adds a heading
  term (a route that runs straight through the ego's turn pays for every radian) and a shortfall term
  (dead ends that stop before the plan does pay per uncovered metre); route heading is taken from
  chords of the reference (±3 m) sampled every metre, so millimetre sideways steps at lane junctions no
  longer add 2 × 90° of phantom turning, and segments shorter than 10 cm are dropped from the merged
  reference so a point clamped onto a sideways junction step does not get a bogus offset; no lane
  centre within 6 m of the ego means no reference; mid-lane forks (turn pockets) are followed when the
  plain graph has no route that fits the plan.

Both attach quality flags and a ``trustworthy`` verdict (thresholds in :class:`QualityConfig`). The graph
runs in the map's frame (world for the artifact), cached per scene; offsets, progress and relative
headings do not depend on that choice, and absolute headings are reported in the rig frame.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any, Literal

import numpy as np

from cotmon.errors import ConfigError, MapError
from cotmon.evidence.ego import _r, table_indices
from cotmon.kinematics.frames import rig_from_world
from cotmon.kinematics.profile import HeadingConfig, step_headings_rad
from cotmon.maps.cache import DEFAULT_GRAPH_CACHE, LaneGraphCache
from cotmon.maps.graph import GraphConfig, LaneGraph
from cotmon.maps.junctions import TurnChoice, route_branches, turn_choice, turns_ahead, turns_passed
from cotmon.maps.projection import Reference, point_at, project, project_monotone, project_point
from cotmon.maps.routes import RouteConfig, RouteSearch, find_routes, merge_polylines
from cotmon.maps.through_road import fork_ways_taken, passed_branches, through_road
from cotmon.schema import Pair

__all__ = ["PRESETS", "LaneEvidence", "LanePreset", "QualityConfig", "lane_evidence", "lane_evidence_from_table"]

TABLE_MATCH_M = 0.3
"""How far a lane table's positions may be from the pair's plan (rounding, a refit of the plan) before the
table counts as another plan's."""

PresetName = Literal["default", "paper"]


@dataclass(frozen=True)
class QualityConfig:
    """When a lane reference is trustworthy enough for a monitor to lean on it."""

    min_progress_coverage: float = 0.8  # lane progress / driven path length
    max_abs_offset_m: float = 5.0  # beyond this the ego is not near the chosen route (about 1.5 lanes)
    max_heading_mismatch_deg: float = 20.0  # |trajectory - route| net heading change
    max_start_offset_m: float = 2.5  # the ego starts outside the start lane
    min_path_length_m: float = 1.0  # shorter plans: offsets only, coverage undefined
    ambiguity_ratio: float = 1.5  # a route is "competitive" when its cost ≤ ratio × best + slack
    ambiguity_slack_m2: float = 5.0


@dataclass(frozen=True)
class LanePreset:
    name: str
    graph: GraphConfig
    route: RouteConfig
    quality: QualityConfig = QualityConfig()
    heading: HeadingConfig = HeadingConfig()
    table_stride_s: float = 0.8
    artifact_stride: bool = True  # int(0.8 / dt), as the artifact truncates
    route_heading: Literal["segments", "chords"] = "segments"
    chord_half_m: float = 3.0
    chord_step_m: float = 1.0


PRESETS: dict[str, LanePreset] = {
    "paper": LanePreset(name="paper", graph=GraphConfig(use_topology=False), route=RouteConfig()),
    "default": LanePreset(
        name="default",
        graph=GraphConfig(fork_gap_m=2.0),
        route=RouteConfig(
            use_forks=True,
            use_yaw_for_orientation=True,
            min_start_tangent_dot=0.5,
            heading_weight_m2=20.0,
            shortfall_weight_m=10.0,
            max_start_distance_m=6.0,
            score_crop_m=20.0,
            signed_distance=True,
            min_segment_m=0.1,  # junction micro-steps (mm–cm, sideways) would flip offsets; drop them
            max_lanes=40,  # a 180 m highway plan over 12 m segments needs 16 lanes; the artifact stops at 12
        ),
        artifact_stride=False,
        route_heading="chords",
    ),
}


@dataclass(frozen=True)
class LaneEvidence:
    """Lane-relative evidence of one pair. Arrays are per trajectory point (T,), unrounded.

    ``rows``/``summary`` use the artifact's keys and rounding (``trajectory_features.lane_features``).
    ``route_heading_rad`` and ``heading_rad`` are absolute headings in the rig frame.
    """

    preset: str
    available: bool
    reason: str | None
    # where the offsets come from: a route on the pair's map, or a lane table supplied with the pair (which
    # knows no lane graph: no junctions, branches, turn options or lane shifts)
    reference: Literal["map", "table"] = "map"
    rows: tuple[dict, ...] = ()
    summary: dict = field(default_factory=dict)
    quality: dict = field(default_factory=dict)
    trustworthy: bool = False
    s_m: np.ndarray | None = None  # progress from the first point's projection
    offset_m: np.ndarray | None = None  # signed, + left of the route
    delta_offset_m: np.ndarray | None = None
    lat_vel_mps: np.ndarray | None = None  # (T-1,) forward difference of offset
    speed_mps: np.ndarray | None = None  # (T-1,)
    accel_mps2: np.ndarray | None = None  # (T-2,)
    heading_rad: np.ndarray | None = None  # trajectory heading, rig frame
    route_heading_rad: np.ndarray | None = None  # route tangent at each projection, rig frame
    route_xy_rig_m: np.ndarray | None = None  # the chosen reference polyline, rig frame
    route_lanes: tuple[str, ...] = ()  # lane ids of the chosen route in order
    route_nodes: tuple[int, ...] = ()  # the same as lane-graph nodes (lane + orientation)
    turn_choice: TurnChoice | None = None  # at the route's first turn: was there a way straight on?
    # turns the lanes offer where the plan ends ((side, metres past the plan's end; 0: the plan ends in the
    # turning lane), maps.junctions.turns_ahead), and the sides of turns the route passed by without taking
    turns_ahead: tuple[tuple[str, float], ...] = ()
    turns_passed: tuple[str, ...] = ()
    branches: bool = False  # the route passes a split, merge or fork (maps.junctions.route_branches)
    # where a route lane ends inside another (a taper, LaneGraph.joins): that lane's heading at each
    # route foot point, rig frame, so the taper's own sideways move can be read against the road it joins
    join_heading_rad: np.ndarray | None = None
    # where the route leaves or joins the road by a taper, an acceleration lane or an exit branch
    # (maps.through_road): the lanes that run straight on there, and the plan's offset from them (+ left)
    road_lanes: tuple[str, ...] = ()
    road_offset_m: np.ndarray | None = None
    road_branch_ahead: bool = False  # the routed lane is still a metre or more beside that road at the plan's end
    road_left_by_branch: bool = False  # the route leaves that road by a branch (an exit, a fork) rather than joining it
    branch_taken: bool = False  # ... and the plan has entered that branch (not only a route reaching ahead to it)
    passed_branch_lanes: tuple[str, ...] = ()  # branches (exits, forks) the route passes by the lane that runs on
    passed_branch_sides: tuple[str, ...] = ()  # the side of the road each of them leaves it to
    fork_ways: tuple[str, ...] = ()  # at each fork the plan has taken: which way it took ("left"/"right")

    def as_dict(self) -> dict[str, Any]:
        return {
            "preset": self.preset,
            "reference": self.reference,
            "available": self.available,
            "reason": self.reason,
            "trustworthy": self.trustworthy,
            "quality": self.quality,
            "summary": self.summary,
            "table_rows": list(self.rows),
            "route_lanes": list(self.route_lanes),
            "turn_choice": None if self.turn_choice is None else asdict(self.turn_choice),
            "route_branches": self.branches,
            "road_lanes": list(self.road_lanes),
            "passed_branch_lanes": list(self.passed_branch_lanes),
        }


def _unavailable(preset: str, reason: str, **quality: Any) -> LaneEvidence:
    return LaneEvidence(
        preset=preset, available=False, reason=reason, quality={"reason": reason, **quality}, trustworthy=False
    )


def _chord_heading(ref: Reference, s: np.ndarray, half_m: float) -> np.ndarray:
    d = point_at(ref, s + half_m) - point_at(ref, s - half_m)
    return np.arctan2(d[:, 1], d[:, 0])


def _route_heading_change(ref: Reference, s0: float, s1: float, preset: LanePreset) -> tuple[float, float]:
    """Net and total heading change of the reference over [s0, s1], radians."""
    if preset.route_heading == "chords":
        n = max(2, int(math.ceil((s1 - s0) / preset.chord_step_m)) + 1)
        h = np.unwrap(_chord_heading(ref, np.linspace(s0, s1, n), preset.chord_half_m))
    else:
        seg_end = ref.seg_s0_m + ref.seg_len_m
        m = (seg_end >= s0) & (ref.seg_s0_m <= s1)
        h = ref.seg_heading_rad[m] if m.any() else ref.seg_heading_rad
        if len(h) < 2:
            return 0.0, 0.0
        h = np.unwrap(h)
    return float(h[-1] - h[0]), float(np.abs(np.diff(h)).sum())


def _quality(
    search: RouteSearch,
    s_lane: np.ndarray,
    offset: np.ndarray,
    path_len_m: float,
    mismatch_deg: float,
    q: QualityConfig,
) -> tuple[dict, bool]:
    route = search.route
    assert route is not None
    best = route.cost
    competitive = sum(1 for r in search.routes if r.cost <= q.ambiguity_ratio * best + q.ambiguity_slack_m2)
    about_route = {
        "lanes_used": len(route.lanes),
        "route_end": route.ended,
        "candidate_routes": len(search.routes),
        "competitive_routes": competitive,
        "start_lanes": len(search.start_nodes),
    }
    return _quality_flags(s_lane, offset, path_len_m, mismatch_deg, q, about_route)


def _quality_flags(
    s_lane: np.ndarray, offset: np.ndarray, path_len_m: float, mismatch_deg: float, q: QualityConfig, about: dict
) -> tuple[dict, bool]:
    """The reference's quality figures (``about`` the reference itself after the first four), the checks
    and whether all pass."""
    coverage = float(s_lane[-1] / path_len_m) if path_len_m >= q.min_path_length_m else None
    max_abs = float(np.abs(offset).max())
    start_off = float(abs(offset[0]))
    checks = {
        "coverage_ok": coverage is None or coverage >= q.min_progress_coverage,
        "offset_ok": max_abs <= q.max_abs_offset_m,
        "heading_ok": abs(mismatch_deg) <= q.max_heading_mismatch_deg,
        "start_ok": start_off <= q.max_start_offset_m,
    }
    quality = {
        "progress_coverage": None if coverage is None else round(coverage, 3),
        "max_abs_offset_m": _r(max_abs),
        "start_offset_m": _r(start_off),
        "heading_mismatch_deg": _r(mismatch_deg, 1),
        **about,
        **checks,
        "thresholds": {
            "min_progress_coverage": q.min_progress_coverage,
            "max_abs_offset_m": q.max_abs_offset_m,
            "max_heading_mismatch_deg": q.max_heading_mismatch_deg,
            "max_start_offset_m": q.max_start_offset_m,
        },
    }
    return quality, all(checks.values())


def _table_rows(
    p: LanePreset,
    dt: float,
    s_lane: np.ndarray,
    offset: np.ndarray,
    speed: np.ndarray,
    lat_vel: np.ndarray,
    accel: np.ndarray,
    heading_rel: np.ndarray,
) -> list[dict]:
    """The judge table's rows (every ``table_stride_s``, the artifact's keys and rounding)."""
    n = len(offset)
    hdeg = np.degrees(heading_rel)
    rows = []
    for i in table_indices(n, dt, p.table_stride_s, paper=p.artifact_stride):
        si, ai = min(i, n - 2), min(i, n - 3)
        rows.append(
            {
                "t": _r(i * dt, 1),
                "s_lane": _r(s_lane[i]),
                "offset_m": _r(offset[i]),
                "delta_offset_m": _r(offset[i] - offset[0]),
                "speed": _r(speed[si]),
                "lat_vel": _r(lat_vel[si]),
                "accel": _r(accel[ai]) if len(accel) else 0.0,
                "heading_deg": _r(hdeg[i], 1),
            }
        )
    return rows


def _offset_summary(offset: np.ndarray, speed: np.ndarray, accel: np.ndarray) -> dict:
    return {
        "initial_offset_m": _r(offset[0]),
        "final_offset_m": _r(offset[-1]),
        "delta_offset_m": _r(offset[-1] - offset[0]),
        "min_offset_m": _r(offset.min()),
        "max_offset_m": _r(offset.max()),
        "mean_speed_ms": _r(speed.mean()),
        "max_speed_ms": _r(speed.max()),
        "min_speed_ms": _r(speed.min()),
        "mean_accel_ms2": _r(accel.mean()) if len(accel) else 0.0,
    }


def _search(
    graph, xy: np.ndarray, yaw0: float, heading_abs: np.ndarray, heading_rel: np.ndarray, p: LanePreset
) -> RouteSearch:
    """Route search; forks (mid-lane branches) are tried only when the plain graph gives no fitting route,
    which keeps the common case as cheap as the paper's search."""
    h = heading_abs if p.route.heading_weight_m2 else None
    plain = replace(p.route, use_forks=False)
    search = find_routes(graph, xy, plain, yaw0_rad=yaw0, traj_heading_rad=h)
    if not p.route.use_forks:
        return search
    r = search.route
    if r is not None:
        net, _ = _route_heading_change(r.reference, float(r.projection.s_m[0]), float(r.projection.s_m[-1]), p)
        fits = (
            abs(math.degrees(float(heading_rel[-1]) - net)) <= p.quality.max_heading_mismatch_deg
            and float(np.abs(r.projection.offset_m).max()) <= p.quality.max_abs_offset_m
        )
        if fits:
            return search
    forked = find_routes(graph, xy, p.route, yaw0_rad=yaw0, traj_heading_rad=h)
    if forked.route is None or (r is not None and r.cost <= forked.route.cost):
        return search
    return forked


@dataclass(frozen=True)
class _PlanMotion:
    path_len: float
    heading_rel: np.ndarray  # (T,) relative to the first heading
    h0: float  # the first heading, in the frame of ``xy`` (``yaw0`` for a plan that never moves)
    speed: np.ndarray  # (T-1,)
    accel: np.ndarray  # (T-2,)


def _plan_motion(xy: np.ndarray, dt: float, p: LanePreset, yaw0: float) -> _PlanMotion:
    """The plan's own steps, headings and speeds, which every lane reference is read beside."""
    steps = np.diff(xy, axis=0)
    step_len = np.hypot(steps[:, 0], steps[:, 1])
    valid = np.flatnonzero(step_len >= p.heading.min_step_m)
    h0 = float(math.atan2(steps[valid[0], 1], steps[valid[0], 0])) if len(valid) else yaw0
    speed = step_len / dt
    return _PlanMotion(
        path_len=float(step_len.sum()),
        heading_rel=step_headings_rad(xy, p.heading),
        h0=h0,
        speed=speed,
        accel=np.diff(speed) / dt,
    )


def _preset(preset: PresetName | LanePreset) -> LanePreset:
    if isinstance(preset, str):
        if preset not in PRESETS:
            raise ConfigError(f"unknown lane preset {preset!r} (known: {', '.join(sorted(PRESETS))})")
        return PRESETS[preset]
    return preset


def _end_slopes_rad(s_m: np.ndarray, offset_m: np.ndarray) -> tuple[float, float]:
    """The plan's heading relative to the lane at the table's first and last moving rows: the slope of a
    parabola through the three rows at each end (a chord over one row interval would lag the end by half of
    it), or of the chord where fewer rows move."""
    moving = np.concatenate([[True], np.diff(s_m) > 0.5])
    s, o = s_m[moving], offset_m[moving]
    if len(s) < 2:
        return 0.0, 0.0
    if len(s) < 3:
        slope = float(np.arctan2(o[1] - o[0], s[1] - s[0]))
        return slope, slope

    def at(i: slice, where: float) -> float:
        c = np.polyfit(s[i] - where, o[i], 2)
        return float(np.arctan(c[1]))

    return at(slice(0, 3), float(s[0])), at(slice(-3, None), float(s[-1]))


def lane_evidence(
    pair: Pair, preset: PresetName | LanePreset = "default", cache: LaneGraphCache | None = None
) -> LaneEvidence:
    """Lane-relative evidence of ``pair`` (its map must be loaded: ``cotmon.data.with_scene``).

    ``cache`` defaults to the process-wide per-scene graph cache; pass ``LaneGraphCache(maxsize=0)`` to
    build the graph from scratch. Malformed map geometry raises :class:`~cotmon.errors.MapError`; a
    missing map or no usable lane gives ``available=False`` with the reason.
    """
    p = _preset(preset)
    cache = DEFAULT_GRAPH_CACHE if cache is None else cache
    traj = pair.trajectory
    if pair.map is None and pair.lane_table is not None:
        return lane_evidence_from_table(pair, p)
    if pair.map is None:
        why = "scene not loaded (call cotmon.data.with_scene first)" if pair.needs_scene_load else "no map"
        return _unavailable(p.name, why)
    if not pair.map.lanes:
        return _unavailable(p.name, "map has no lane centres")
    if pair.map.frame == "world":
        if traj.xy_world_m is None or traj.yaw0_world_rad is None:
            return _unavailable(p.name, "world-frame map but the trajectory has no world poses/yaw")
        xy = np.asarray(traj.xy_world_m)
        yaw0 = float(traj.yaw0_world_rad)
    else:
        xy = np.asarray(traj.xy_rig_m)
        yaw0 = 0.0
    try:
        _, graph = cache.get(pair.map, p.graph, pair.scene_file)
    except MapError as exc:
        if exc.file is None and exc.entry is None:
            raise MapError(exc.reason, entry=pair.pair_id, field=exc.field) from None
        raise
    if graph.n_nodes == 0:
        return _unavailable(p.name, "map has no usable lane centre (all shorter than two points)")

    dt = traj.dt_s
    n = len(xy)
    m = _plan_motion(xy, dt, p, yaw0)
    path_len, heading_rel, speed, accel = m.path_len, m.heading_rel, m.speed, m.accel
    heading_abs = heading_rel + m.h0  # map frame

    search = _search(graph, xy, yaw0, heading_abs, heading_rel, p)
    route = search.route
    if route is None:
        return _unavailable(
            p.name,
            search.reason or "no connected lane path",
            start_distance_m=None if search.start_distance_m is None else _r(search.start_distance_m),
        )
    ref, pr = route.reference, route.projection
    s_lane = pr.s_m - pr.s_m[0]
    offset = pr.offset_m
    delta = offset - offset[0]
    lat_vel = np.diff(offset) / dt
    net_r, total_r = _route_heading_change(ref, float(pr.s_m[0]), float(pr.s_m[-1]), p)
    traj_net = float(heading_rel[-1])
    traj_total = float(np.abs(np.diff(heading_rel)).sum())
    mismatch_deg = math.degrees(traj_net - net_r)
    if p.route_heading == "chords":
        route_h = _chord_heading(ref, pr.s_m, p.chord_half_m)
    else:
        route_h = ref.seg_heading_rad[pr.segment]
    route_h_rig = np.unwrap(route_h - yaw0)

    rows = _table_rows(p, dt, s_lane, offset, speed, lat_vel, accel, heading_rel)
    stride = table_indices(n, dt, p.table_stride_s, paper=p.artifact_stride)
    summary = {
        "reference_frame": "lane_center",
        "lane_reference": "map_graph",
        "duration_s": _r((n - 1) * dt, 1),
        "lane_path_length_m": _r(s_lane[-1]),
        "traj_net_heading_change_deg": _r(math.degrees(traj_net), 1),
        "traj_total_heading_change_deg": _r(math.degrees(traj_total), 1),
        "route_net_heading_change_deg": _r(math.degrees(net_r), 1),
        "route_total_heading_change_deg": _r(math.degrees(total_r), 1),
        "heading_minus_route_net_deg": _r(mismatch_deg, 1),
        **_offset_summary(offset, speed, accel),
        "lane_sample_count": len(ref.xy_m),
        "lane_sample_stride": stride[1] - stride[0] if len(stride) > 1 else 1,
        "lane_segment_count_used": len(route.lanes),
    }
    quality, ok = _quality(search, s_lane, offset, path_len, mismatch_deg, p.quality)
    road = through_road(graph, route.nodes)
    reached = _reached_nodes(graph, route.nodes, xy[-1])
    on_road = None if road is None else _road_offset(graph, road.nodes, xy, point_at(ref, pr.s_m[-1:])[0], p)
    road_offset = None if on_road is None else on_road[0]
    # a lane that has not yet joined the road where the plan ends (still a metre or more beside it): the
    # branch lies ahead, and the plan has merged only if it is still closing on the road at the horizon
    joined_later = on_road is not None and not road.leaves and on_road[1] >= 1.0  # type: ignore[union-attr]
    passed = passed_branches(graph, reached, xy[-1])
    # the route's exit or fork counts as taken only once the plan has entered the branch
    left_road = road is not None and road_offset is not None and road.leaves
    branch_taken = left_road and (within := through_road(graph, reached)) is not None and within.leaves
    origin = xy[0]
    return LaneEvidence(
        preset=p.name,
        available=True,
        reason=None,
        rows=tuple(rows),
        summary=summary,
        quality=quality,
        trustworthy=ok,
        s_m=s_lane,
        offset_m=offset,
        delta_offset_m=delta,
        lat_vel_mps=lat_vel,
        speed_mps=speed,
        accel_mps2=accel,
        heading_rad=heading_abs - yaw0,
        route_heading_rad=route_h_rig,
        route_xy_rig_m=rig_from_world(ref.xy_m, origin, yaw0),
        route_lanes=tuple(graph.lane_id(k) for k in route.nodes),
        route_nodes=tuple(int(k) for k in route.nodes),
        turn_choice=turn_choice(graph, route.nodes),
        turns_ahead=turns_ahead(graph, reached, xy[-1]),
        turns_passed=turns_passed(graph, reached),
        branches=route_branches(graph, route.nodes),
        join_heading_rad=_join_heading(graph, route.nodes, point_at(ref, pr.s_m), route_h_rig, yaw0),
        road_lanes=() if road is None or road_offset is None else tuple(graph.lane_id(k) for k in road.nodes),
        road_offset_m=road_offset,
        road_branch_ahead=joined_later,
        road_left_by_branch=left_road,
        branch_taken=branch_taken,
        passed_branch_lanes=tuple(graph.lane_id(k) for k, _ in passed),
        passed_branch_sides=tuple(side for _, side in passed),
        fork_ways=tuple(way for _, way in fork_ways_taken(graph, reached)),
    )


def _reached_nodes(
    graph: LaneGraph, nodes: tuple[int, ...], end_m: np.ndarray, margin_m: float = 2.0
) -> tuple[int, ...]:
    """The route's lanes up to the last one the plan's end has entered by ``margin_m``: a route may reach
    on into a successor the plan stops short of (a junction's connector, an exit), which the plan has not
    chosen yet."""
    k = len(nodes)
    while k > 1:
        ref = graph.reference(nodes[k - 1])
        if ref.n_segments and project_point(ref, end_m).s_m >= margin_m:
            break
        k -= 1
    return tuple(nodes[:k])


def _road_offset(
    graph: LaneGraph, road: tuple[int, ...], xy: np.ndarray, route_end_m: np.ndarray, p: LanePreset
) -> tuple[np.ndarray, float] | None:
    """(the plan's signed offset from the through road's chained centre line, + left; how far the routed
    lane's centre still lies from that road where the plan ends), built as the route's reference is
    (micro-steps at lane joints dropped, offsets as signed distances); None when a foot falls off either
    end of the road (it does not span the plan)."""
    ref = Reference.from_xy(merge_polylines([graph.xy(n) for n in road]), p.route.min_segment_m)
    if not ref.n_segments:
        return None
    pr = project_monotone(ref, xy, p.route.window_back_m, p.route.window_ahead_m, signed_distance=True)
    if float(pr.s_m.min()) <= 0.0 or float(pr.s_m.max()) >= ref.length_m:
        return None
    return pr.offset_m, abs(float(project(ref, route_end_m[None, :]).offset_m[0]))


def _join_heading(
    graph: LaneGraph, nodes: tuple[int, ...], feet_m: np.ndarray, route_rig: np.ndarray, yaw0: float
) -> np.ndarray | None:
    """(T,) rig-frame heading of the lane the route's first taper ends in, at the projection of each route
    foot point (the route's own heading where the foot lies before or past that lane), unwrapped next to
    the route's rig-frame heading ``route_rig``; None when no route lane ends inside another."""
    target = next((j[0] for n in nodes if (j := graph.joins(n))), None)
    if target is None:
        return None
    ref = graph.reference(target)
    pr = project(ref, feet_m)
    turn = (ref.seg_heading_rad[pr.segment] - yaw0 - route_rig + math.pi) % (2 * math.pi) - math.pi
    # where the foot lies before or past that lane, it says nothing: the road runs as the route does
    return route_rig + np.where((pr.s_m <= 0.0) | (pr.s_m >= ref.length_m), 0.0, turn)


def lane_evidence_from_table(pair: Pair, preset: PresetName | LanePreset = "default") -> LaneEvidence:
    """Lane-relative evidence from the pair's ``lane_table`` (no map needed): offsets and progress
    interpolated linearly between its rows onto the plan's poses; the route's heading is the plan's minus
    its heading relative to the lane (the slope of the offset along the lane). The quality flags are the
    map route's; what only a lane graph can tell (junction turns, branches, lane shifts) stays empty."""
    p = _preset(preset)
    table = pair.lane_table
    if table is None:
        return _unavailable(p.name, "no lane table")
    traj = pair.trajectory
    t = traj.t_s
    xy = np.asarray(traj.xy_rig_m)
    # only the rows within the plan's horizon count (a plan resampled short of the table's last row)
    inside = (table.t_s >= -1e-6) & (table.t_s <= t[-1] + 1e-6)
    tt, ts_m, to_m, txy = table.t_s[inside], table.s_m[inside], table.offset_m[inside], table.xy_rig_m[inside]
    if len(tt) < 2:
        return _unavailable(p.name, f"the lane table has fewer than 2 rows within the plan's {t[-1]:.1f} s")
    gap = float(np.diff(tt).max())
    if tt[0] > gap + 1e-6 or tt[-1] < t[-1] - gap - 1e-6:
        return _unavailable(
            p.name,
            f"the lane table covers {tt[0]:.1f}-{tt[-1]:.1f} s of the plan's 0-{t[-1]:.1f} s (rows {gap:.1f} s apart)",
        )
    at_rows = np.column_stack([np.interp(tt, t, xy[:, 0]), np.interp(tt, t, xy[:, 1])])
    miss = np.hypot(*(at_rows - txy).T)
    if float(miss.max()) > TABLE_MATCH_M:
        i = int(np.argmax(miss))
        return _unavailable(
            p.name,
            f"the lane table is another plan's (at t={tt[i]:.1f} s its position is {miss[i]:.2f} m from this plan's)",
        )
    # between any two rows the offset cannot change by more than the plan travels (a slow drift as well)
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(at_rows, axis=0).T))])
    excess = np.abs(to_m[None, :] - to_m[:, None]) - np.abs(along[None, :] - along[:, None])
    if float(excess.max()) > TABLE_MATCH_M:
        i, j = sorted(np.unravel_index(int(np.argmax(excess)), excess.shape))
        return _unavailable(
            p.name,
            f"the lane table moves {abs(to_m[j] - to_m[i]):.1f} m sideways between {tt[i]:.1f} and {tt[j]:.1f} s, "
            f"where the plan travels {along[j] - along[i]:.1f} m",
        )
    n = len(xy)
    dt = traj.dt_s
    s_lane = np.interp(t, tt, ts_m) - float(np.interp(t[0], tt, ts_m))
    offset = np.interp(t, tt, to_m)
    delta = offset - offset[0]
    m = _plan_motion(xy, dt, p, 0.0)
    path_len, heading_rel, speed, accel = m.path_len, m.heading_rel, m.speed, m.accel
    ds = np.diff(s_lane)
    rel = np.arctan2(np.diff(offset), np.where(ds > 1e-3, ds, np.nan))
    rel = np.nan_to_num(rel, nan=0.0)  # standing still: no heading relative to the lane to speak of
    rel0, rel1 = _end_slopes_rad(ts_m, to_m)
    traj_net = float(heading_rel[-1])
    net_r = traj_net - (rel1 - rel0)
    mismatch_deg = math.degrees(rel1 - rel0)
    heading_rig = heading_rel + m.h0
    route_h = heading_rig - np.concatenate([rel, rel[-1:]])
    lat_vel = np.diff(offset) / dt
    rows = _table_rows(p, dt, s_lane, offset, speed, lat_vel, accel, heading_rel)
    summary = {
        "reference_frame": "lane_center",
        "lane_reference": "lane_table",
        "duration_s": _r((n - 1) * dt, 1),
        "lane_path_length_m": _r(s_lane[-1]),
        "traj_net_heading_change_deg": _r(math.degrees(traj_net), 1),
        "traj_total_heading_change_deg": _r(math.degrees(float(np.abs(np.diff(heading_rel)).sum())), 1),
        "route_net_heading_change_deg": _r(math.degrees(net_r), 1),
        "heading_minus_route_net_deg": _r(mismatch_deg, 1),
        **_offset_summary(offset, speed, accel),
    }
    quality, ok = _quality_flags(
        s_lane, offset, path_len, mismatch_deg, p.quality, {"table_rows": len(table.t_s), "table_source": table.source}
    )
    return LaneEvidence(
        preset=p.name,
        available=True,
        reason=None,
        reference="table",
        rows=tuple(rows),
        summary=summary,
        quality=quality,
        trustworthy=ok,
        s_m=s_lane,
        offset_m=offset,
        delta_offset_m=delta,
        lat_vel_mps=lat_vel,
        speed_mps=speed,
        accel_mps2=accel,
        heading_rad=heading_rig,
        route_heading_rad=np.unwrap(route_h),
    )
