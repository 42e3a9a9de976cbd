"""Trajectory facts the structured monitor checks claims against.

Lateral motion is measured against a lane when a trustworthy lane reference exists (offset from the
routed lane centre, lane width from the map's edges). Without one, it is measured against a *virtual
constant-curvature lane*: the road is assumed to turn steadily from the ego's initial heading to its
final heading, and the lateral offset is the integral of the ego's heading relative to that road. On a
straight road this is the ego-frame y; on a curve it removes the displacement that curve-following alone
produces (the paper's Fig. 5 failure of raw ego-frame evidence), while a lane change — a heading bump
that returns — still shows as a sustained offset.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from shapely.geometry import LineString, Point

from cotmon.evidence.ego import EgoEvidence
from cotmon.evidence.lane import LaneEvidence
from cotmon.kinematics.profile import smooth_path
from cotmon.maps.projection import Reference, point_at, project
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.schema import Pair


@dataclass(frozen=True)
class LateralFacts:
    source: Literal["lane", "virtual_lane", "none"]
    offset_m: np.ndarray  # (T,) lateral position relative to the start, + left
    lane_width_m: float
    final_m: float
    max_left_m: float  # largest leftward excursion (>= 0)
    max_right_m: float  # largest rightward excursion (>= 0)
    onset_s: float | None  # first time |offset| exceeds the nudge threshold
    returned: bool  # reached an excursion and came back near the start
    first_side: str | None  # side of the first excursion beyond the nudge threshold
    end_lat_vel_mps: float  # lateral velocity over the last second (+ left): a maneuver still under way
    # source "none" on an uncertain bend: the final offset both readings agree on (the smaller, signed), if
    # they agree on the side; sizes cannot be judged then, but a side can
    side_hint_m: float | None = None
    # on a lane reference: where the ego starts relative to the lane centre (+ left), so that a move from off
    # that centre can be measured from it (None for readings that are not the lane's own)
    start_offset_m: float | None = None

    def toward(self, direction: str) -> float:
        """Excursion in ``direction`` (left/right), metres, >= 0."""
        return self.max_left_m if direction == "left" else self.max_right_m

    def final_toward(self, direction: str) -> float:
        return self.final_m if direction == "left" else -self.final_m


@dataclass(frozen=True)
class HeadingFacts:
    net_deg: float  # trajectory, relative to t0
    route_net_deg: float | None  # the lane route's own turning, when a lane reference exists
    turn_radius_m: float  # path length per radian over the middle 80 % of the net heading change
    through_option: bool | None = None  # where the route turns, the map also offered a way straight on
    # on the map: the turns the lanes offer where the plan ends ((side, metres past its end; 0: under way))
    # and the sides of the turns the route passed by (maps.junctions.turns_ahead, turns_passed)
    turns_ahead: tuple[tuple[str, float], ...] = ()
    turns_passed: tuple[str, ...] = ()
    # the direction of travel over the plan's last ``course_chord_m`` of path relative to t0 (deg, wrapped to
    # ±180; None on a shorter plan): a U-turn reads from it without the headings of a plan come to rest
    final_course_deg: float | None = None

    @property
    def relative_deg(self) -> float | None:
        return None if self.route_net_deg is None else self.net_deg - self.route_net_deg


@dataclass(frozen=True)
class SpeedFacts:
    v0_mps: float
    v_end_mps: float
    v_min_mps: float
    v_max_mps: float
    mean_accel_mps2: float
    stops: bool  # reaches a standstill after moving, ends at one, or stays at one
    end_accel_mps2: float  # over the last ``end_window_s``: is the plan still braking at the horizon?
    path_m: float
    final_forward_m: float
    rest_at_start_s: float = 0.0  # how long the (window-averaged) speed stays at standstill from t0
    # where the plan is when it comes to rest (path metres), or its whole path when it never does
    halt_at_m: float = 0.0
    # path metres at which the plan crosses a mapped stop line (after leaving its start)
    stop_lines_crossed_m: tuple[float, ...] = ()
    # metres from the plan's end, straight on along its last direction of travel, to the nearest mapped
    # stop line it has not crossed (within stop_line_ahead_max_m); None without one
    stop_line_ahead_m: float | None = None
    peak_decel_mps2: float = 0.0  # the hardest braking held over ``brake_window_s`` (0 if it never slows)
    rise_before_slowing_mps: float = 0.0  # how far the plan speeds up from its start before it first slows

    @property
    def change_mps(self) -> float:
        return self.v_end_mps - self.v0_mps


@dataclass(frozen=True)
class Facts:
    lateral: LateralFacts
    heading: HeadingFacts
    speed: SpeedFacts
    horizon_s: float
    lane_note: str
    # other readings of the lateral motion (virtual lanes; a lane that splits or merges); a contradiction
    # must hold under every reading
    alternatives: tuple[LateralFacts, ...] = ()
    jitter_m: float = 0.0  # a robust scale of what a short refit removed across the path (smoothed_plan)
    refit_s: float = 0.0  # the refit window the road's bend was read over (2 s for a plan that jitters)
    # where the route leaves or joins the road by a branch (maps.through_road), the plan against the lanes
    # that run straight on; it is also one of the alternatives (checks._judged_on_the_road says which
    # claims it decides alone)
    road: LateralFacts | None = None
    road_left_by_branch: bool = False  # the route leaves that road by an exit or a fork (not a taper joining it)
    branch_taken: bool = False  # ... and the plan has entered that branch (the exit is taken, not only ahead)
    # exits and forks the route passes by the lane that runs on, judged on the map's lane (checks.check_exit)
    passed_branch_lanes: tuple[str, ...] = ()
    passed_branch_sides: tuple[str, ...] = ()  # the side each of them leaves the road to
    fork_ways: tuple[str, ...] = ()  # at each fork the plan has taken on the map, which way ("left"/"right")
    # how far the routed lane itself has moved sideways by the plan's end (+ left; route_shift_m): a work
    # zone's lane shift the ego follows. None without a lane reference or where its bend cannot be read
    lane_shift_m: float | None = None
    # without a map, the plan read against a road aligned with the ego at both ends of the horizon (the
    # "endpoints" virtual lane): exact for an out-and-back move on a straight or steady bend, which can pull
    # the median-curvature reading off (checks._first_side_on_aligned_road)
    aligned: LateralFacts | None = None
    # the lane reference is a route on the map's lane graph (not a lane table, which knows no forks or exits)
    lane_map: bool = False

    def as_dict(self) -> dict:
        lat, hd, sp = self.lateral, self.heading, self.speed
        return {
            "lateral_source": lat.source,
            "lane_note": self.lane_note,
            "lane_width_m": round(lat.lane_width_m, 2),
            "lateral_final_m": round(lat.final_m, 2),
            "lateral_max_left_m": round(lat.max_left_m, 2),
            "lateral_max_right_m": round(lat.max_right_m, 2),
            "lateral_onset_s": None if lat.onset_s is None else round(lat.onset_s, 1),
            "returned_to_lane": lat.returned,
            "lateral_start_offset_m": None if lat.start_offset_m is None else round(lat.start_offset_m, 2),
            "lane_shift_m": None if self.lane_shift_m is None else round(self.lane_shift_m, 2),
            "heading_net_deg": round(hd.net_deg, 1),
            "route_heading_net_deg": None if hd.route_net_deg is None else round(hd.route_net_deg, 1),
            "turn_radius_m": None if not math.isfinite(hd.turn_radius_m) else round(hd.turn_radius_m, 1),
            "route_through_option": hd.through_option,
            "speed_start_mps": round(sp.v0_mps, 2),
            "speed_end_mps": round(sp.v_end_mps, 2),
            "speed_min_mps": round(sp.v_min_mps, 2),
            "speed_max_mps": round(sp.v_max_mps, 2),
            "mean_accel_mps2": round(sp.mean_accel_mps2, 2),
            "end_accel_mps2": round(sp.end_accel_mps2, 2),
            "path_m": round(sp.path_m, 1),
            "stops": sp.stops,
            "rest_at_start_s": round(sp.rest_at_start_s, 1),
            "halt_at_m": round(sp.halt_at_m, 1),
            "stop_lines_crossed_m": [round(x, 1) for x in sp.stop_lines_crossed_m],
            "stop_line_ahead_m": None if sp.stop_line_ahead_m is None else round(sp.stop_line_ahead_m, 1),
            "plan_jitter_mm": round(self.jitter_m * 1000, 1),
            "path_refit_s": self.refit_s,
        }


_FIT_POSES = 5  # a cubic local fit (smooth_path's default order) needs order + 2 poses in its window


def smoothed_plan(pair: Pair, window_s: float, jitter_window_s: float | None = None) -> tuple[Pair, float]:
    """The pair with its poses refitted over ``window_s`` (rig and world alike: a local polynomial fit
    commutes with the rigid map between them), so every fact below sees the same smooth path; and the
    plan's jitter, the typical size of what a refit over ``jitter_window_s`` (default ``window_s``) removes
    across the path (along it, a change of speed is motion, not noise)."""
    if window_s <= 0:
        return pair, 0.0
    traj = pair.trajectory
    t = traj.t_s
    both = traj.xy_rig_m if traj.xy_world_m is None else np.hstack([traj.xy_rig_m, traj.xy_world_m])
    refit = smooth_path(t, both, window_s)
    rig = refit[:, :2]
    update = {"xy_rig_m": rig}
    if traj.xy_world_m is not None:
        update["xy_world_m"] = refit[:, 2:]
    short = rig
    if jitter_window_s is not None and jitter_window_s != window_s:
        # never fewer poses than the fit needs (five: at 5 Hz 0.8 s, at 4 Hz 1 s), or it leaves the poses as
        # they are and reads no jitter at all
        steps = np.diff(t)
        needed = (_FIT_POSES - 1) * float(np.median(steps)) if steps.size else 0.0
        short = smooth_path(t, np.asarray(traj.xy_rig_m), max(jitter_window_s, needed))
    return pair.model_copy(update={"trajectory": traj.model_copy(update=update)}), _jitter(
        np.asarray(traj.xy_rig_m), short
    )


def _jitter(xy: np.ndarray, refit: np.ndarray) -> float:
    """A robust scale (1.4826 x the median absolute value) of what ``refit`` removed across the path: noise
    leaves residuals everywhere, while a brisk but smooth maneuver leaves them at a few poses only."""
    tangent = np.gradient(refit, axis=0)
    norm = np.hypot(tangent[:, 0], tangent[:, 1])
    moving = norm > 1e-6
    removed = xy - refit
    across = (removed[:, 1] * tangent[:, 0] - removed[:, 0] * tangent[:, 1])[moving] / norm[moving]
    return 1.4826 * float(np.median(np.abs(across))) if across.size else 0.0


def _offset_from_road(ds: np.ndarray, heading_rad: np.ndarray, road_rad: np.ndarray) -> np.ndarray:
    rel = heading_rad - road_rad
    mid_rel = (rel[1:] + rel[:-1]) / 2
    return np.concatenate([[0.0], np.cumsum(ds * np.sin(mid_rel))])


def median_curvature(xy: np.ndarray, heading_rad: np.ndarray, cfg: StructuredConfig) -> float:
    """The plan's median curvature (1/m) over steps long enough to carry a heading: the bend the
    ``median`` virtual lane follows."""
    steps = np.diff(xy, axis=0)
    return _median_curvature(np.hypot(steps[:, 0], steps[:, 1]), heading_rad, cfg)


def _median_curvature(ds: np.ndarray, heading_rad: np.ndarray, cfg: StructuredConfig) -> float:
    moving = ds > cfg.min_step_for_curvature_m
    return float(np.median(np.diff(heading_rad)[moving] / ds[moving])) if moving.any() else 0.0


def virtual_lane_offsets(
    xy: np.ndarray, heading_rad: np.ndarray, cfg: StructuredConfig, dt_s: float = 0.1, bend_per_m: float | None = None
) -> dict[str, np.ndarray]:
    """Lateral offsets (T,) from a virtual constant-curvature lane starting along the ego's t0 heading,
    under two hypotheses about how much the road bends, each wrong in a known way:

    * ``endpoints``: the ego is aligned with its lane at both ends of the horizon (wrong when the plan
      starts a turn near its end);
    * ``median``: the lane bends at the plan's median curvature (a lane change bends one way and back,
      barely moving the median; wrong on a road whose bend starts mid-horizon).

    ``bend_per_m`` replaces the median curvature where it is read more reliably elsewhere (a longer refit
    of a noisy plan)."""
    steps = np.diff(xy, axis=0)
    ds = np.hypot(steps[:, 0], steps[:, 1])
    if ds.sum() < cfg.min_path_for_lateral_m:
        raw = xy[:, 1] - xy[0, 1]
        return {"endpoints": raw, "median": raw}
    return _bend_readings(ds, heading_rad, cfg, dt_s, bend_per_m)


def _bend_readings(
    ds: np.ndarray, heading_rad: np.ndarray, cfg: StructuredConfig, dt_s: float, bend_per_m: float | None = None
) -> dict[str, np.ndarray]:
    """Offsets of a path (steps ``ds``, headings per point) from a steady road under both readings of its
    bend (virtual_lane_offsets)."""
    s = np.concatenate([[0.0], np.cumsum(ds)])
    n_edge = max(1, int(round(cfg.heading_window_s / dt_s)))
    h0 = float(np.mean(heading_rad[:n_edge]))
    h1 = float(np.mean(heading_rad[-n_edge:]))
    kappa = _median_curvature(ds, heading_rad, cfg) if bend_per_m is None else bend_per_m
    return {
        "endpoints": _offset_from_road(ds, heading_rad, h0 + (h1 - h0) * s / s[-1]),
        "median": _offset_from_road(ds, heading_rad, heading_rad[0] + kappa * s),
    }


def route_shift_m(lane: LaneEvidence, cfg: StructuredConfig, dt_s: float = 0.1) -> np.ndarray | None:
    """(T,) how far the routed lane itself moves sideways (+ left) under the plan, read like a virtual lane
    on the path of the plan's foot points: zero along a lane of steady curvature, a lane width across a
    taper or an exit branch. A taper that ends inside another lane is read against that lane's heading;
    otherwise the two readings of that path's bend (steady median curvature, or aligned at both ends)
    must agree within ``virtual_lane_disagree_m``, or at least on the side (then the smaller counts);
    None otherwise: a bend that starts or ends mid-horizon is not a sideways move."""
    assert lane.s_m is not None and lane.route_heading_rad is not None
    ds = np.clip(np.diff(np.asarray(lane.s_m, dtype=np.float64)), 0.0, None)
    if ds.sum() < cfg.min_path_for_lateral_m:
        return None
    if lane.join_heading_rad is not None:  # a taper: the lane it ends in gives the road's heading directly
        return _offset_from_road(ds, np.asarray(lane.route_heading_rad, dtype=np.float64), lane.join_heading_rad)
    readings = _bend_readings(ds, np.asarray(lane.route_heading_rad, dtype=np.float64), cfg, dt_s)
    median, endpoints = readings["median"], readings["endpoints"]
    a, b = float(median[-1]), float(endpoints[-1])
    if abs(a - b) <= cfg.virtual_lane_disagree_m:
        return median
    # a move still under way at the horizon leaves the path rotated at its end, which the aligned-ends
    # reading under-reads: where both readings agree on the side, the smaller one still counts
    return (median if abs(a) <= abs(b) else endpoints) if a * b > 0 else None


def lane_width_m(pair: Pair, lane: LaneEvidence, cfg: StructuredConfig) -> float:
    """Width of the lane the route starts in, from its index-aligned edges; without edges, the spacing
    to the nearest lane centre running alongside (lanes of one road are a lane width apart); a default
    when neither gives a plausible width."""
    if lane.reference == "table":
        w = pair.lane_table.lane_width_m if pair.lane_table is not None else None
        return w if w is not None and cfg.min_lane_width_m <= w <= cfg.max_lane_width_m else cfg.default_lane_width_m
    if pair.map is None or not lane.route_lanes or (pair.map.frame == "world" and pair.trajectory.xy_world_m is None):
        return cfg.default_lane_width_m
    by_id = {la.id: la for la in pair.map.lanes}
    first = by_id.get(lane.route_lanes[0])
    if first is None:
        return cfg.default_lane_width_m
    start = pair.trajectory.xy_world_m[0] if pair.map.frame == "world" else np.zeros(2)  # type: ignore[index]
    if first.left_edge is not None and first.right_edge is not None:
        c = first.center[np.argmin(np.hypot(*(first.center - start).T))]
        left = np.min(np.hypot(*(first.left_edge - c).T))
        right = np.min(np.hypot(*(first.right_edge - c).T))
        width = float(left + right)
    else:
        width = _neighbour_spacing_m(pair.map.lanes, first, np.asarray(start, dtype=np.float64), cfg)
    return width if cfg.min_lane_width_m <= width <= cfg.max_lane_width_m else cfg.default_lane_width_m


def _neighbour_spacing_m(lanes, first, start_m: np.ndarray, cfg: StructuredConfig) -> float:
    """Distance from the start's foot on the route's first lane to the nearest other lane centre that runs
    parallel there (within lane_max_heading_mismatch_deg, either way), passes beside it (the foot not
    clamped to that lane's first or last point) and lies a plausible lane width away; inf if none does.
    One vectorised pass over every segment of the map."""
    here = Reference.from_xy(first.center)
    others = [np.asarray(la.center, dtype=np.float64) for la in lanes if la.id != first.id and len(la.center) >= 2]
    if not here.n_segments or not others:
        return math.inf
    pr = project(here, start_m[None, :])
    k = int(pr.segment[0])
    foot = point_at(here, pr.s_m)[0]
    h = float(here.seg_heading_rad[k])
    a = np.concatenate([c[:-1] for c in others])
    b = np.concatenate([c[1:] for c in others])
    n_seg = np.array([len(c) - 1 for c in others])
    last = np.cumsum(n_seg) - 1
    is_first = np.zeros(len(a), bool)
    is_first[last - n_seg + 1] = True
    is_last = np.zeros(len(a), bool)
    is_last[last] = True
    v = b - a
    length2 = np.einsum("ij,ij->i", v, v)
    ok = length2 > 0
    t = np.where(ok, np.einsum("ij,ij->i", foot - a, v) / np.where(ok, length2, 1.0), 0.0)
    clamped_out = ((t <= 0) & is_first) | ((t >= 1) & is_last)
    t = np.clip(t, 0.0, 1.0)
    dist = np.hypot(*(a + t[:, None] * v - foot).T)
    parallel = np.abs(np.cos(np.arctan2(v[:, 1], v[:, 0]) - h)) >= math.cos(
        math.radians(cfg.lane_max_heading_mismatch_deg)
    )
    plausible = (dist >= cfg.min_lane_width_m) & (dist <= cfg.max_lane_width_m)
    candidates = dist[ok & parallel & ~clamped_out & plausible]
    return float(candidates.min()) if candidates.size else math.inf


def lateral_facts(
    offset: np.ndarray,
    t: np.ndarray,
    source: str,
    width_m: float,
    cfg: StructuredConfig,
    side_hint_m: float | None = None,
    start_offset_m: float | None = None,
) -> LateralFacts:
    max_left = max(0.0, float(offset.max()))
    max_right = max(0.0, float(-offset.min()))
    over = np.flatnonzero(np.abs(offset) > cfg.nudge_min_m)
    onset = float(t[over[0]]) if over.size else None
    first = None if not over.size else ("left" if offset[over[0]] > 0 else "right")
    peak = max(max_left, max_right)
    returned = peak > cfg.nudge_min_m and abs(float(offset[-1])) < cfg.return_fraction * peak
    tail = t >= t[-1] - cfg.end_window_s
    span = float(t[-1] - t[tail][0])
    end_vel = float(offset[-1] - offset[tail][0]) / span if span > 0 else 0.0
    return LateralFacts(
        source=source,
        offset_m=offset,
        lane_width_m=width_m,
        final_m=float(offset[-1]),  # type: ignore[arg-type]
        max_left_m=max_left,
        max_right_m=max_right,
        onset_s=onset,
        returned=returned,
        first_side=first,
        end_lat_vel_mps=end_vel,
        side_hint_m=side_hint_m,
        start_offset_m=start_offset_m,
    )


def _route_fits(lane: LaneEvidence | None, cfg: StructuredConfig, *, from_start: bool) -> bool | None:
    """Whether the route runs along the plan in heading, progress and reach (and, ``from_start``, whether
    the ego starts on it); None when the lane evidence's quality fields are missing."""
    if lane is None or not lane.available or lane.offset_m is None:
        return False
    q = lane.quality
    try:
        return (
            float(q["progress_coverage"]) >= cfg.lane_min_progress_coverage
            and abs(float(q["heading_mismatch_deg"])) <= cfg.lane_max_heading_mismatch_deg
            and (
                not from_start or _settles(lane, cfg) or abs(float(q["start_offset_m"])) <= cfg.lane_max_start_offset_m
            )
            and float(q["max_abs_offset_m"]) <= cfg.lane_max_abs_offset_m
        )
    except (KeyError, TypeError, ValueError):
        return None


def _settles(lane: LaneEvidence, cfg: StructuredConfig) -> bool:
    """A lane table names its lane: a plan that starts a lane or so from it, ends in it and turns back into
    line with it on the way is settling into that lane (the second half of a lane change), not following
    some other road's route. A lane that comes to the plan (a merge) turns the plan by nothing."""
    if lane.reference != "table" or lane.offset_m is None:
        return False
    width = cfg.default_lane_width_m
    start, end = float(lane.offset_m[0]), float(lane.offset_m[-1])
    try:
        turn_to_lane = float(lane.quality["heading_mismatch_deg"])  # the change of heading relative to the lane
        own = float(lane.summary["traj_net_heading_change_deg"])
    except (KeyError, TypeError, ValueError):
        return False
    return (
        abs(end) <= width / 2
        and abs(start) <= width + cfg.lane_max_start_offset_m
        and abs(turn_to_lane) >= cfg.settle_min_turn_deg
        and own * turn_to_lane > 0
        and abs(own) >= 0.5 * abs(turn_to_lane)
    )


def _map_lane_width_m(pair: Pair, lane: LaneEvidence | None, cfg: StructuredConfig) -> float:
    """The virtual lane's width: the map's, where the route runs along the plan (in heading, progress and
    reach) and is only distrusted for starting a lane or more away; the default otherwise."""
    if _route_fits(lane, cfg, from_start=False):
        return lane_width_m(pair, lane, cfg)  # type: ignore[arg-type]
    return cfg.default_lane_width_m


def lane_reference_usable(lane: LaneEvidence | None, cfg: StructuredConfig) -> bool:
    """A route the ego starts on and follows in heading and progress. A large offset alone is not a
    reason to distrust it: leaving the route sideways is exactly what a lane change looks like."""
    fits = _route_fits(lane, cfg, from_start=True)
    if fits is None:
        assert lane is not None
        return lane.trustworthy
    return fits


def turn_radius_m(heading_rad: np.ndarray, s_m: np.ndarray) -> float:
    net = float(heading_rad[-1] - heading_rad[0])
    if abs(net) < math.radians(1.0):  # under a degree of turning has no radius worth reporting
        return float("inf")
    frac = (heading_rad - heading_rad[0]) / net
    i10 = int(np.argmax(frac >= 0.1))
    i90 = int(np.argmax(frac >= 0.9))
    return float(s_m[i90] - s_m[i10]) / (0.8 * abs(net)) if i90 > i10 else 0.0


def _stops(smooth_mps: np.ndarray, cfg: StructuredConfig) -> bool:
    """Comes to a standstill after moving, ends at one, or stays at one throughout (a plan that starts at rest
    and drives off does not stop, nor does one that rolls on at a crawl: 1.5 m/s for 6.4 s is 9.6 m)."""
    still = smooth_mps <= cfg.stop_speed_mps
    if still[-1] or still.all():
        return True
    moving_before = np.maximum.accumulate(smooth_mps) > cfg.stop_near_speed_mps
    return bool(np.any(still & moving_before))


def _halt_at_m(speed_mps: np.ndarray, step_len_m: np.ndarray, cfg: StructuredConfig) -> float:
    """Path metres to the first standstill after moving (0 for a plan at rest from t0); the whole path
    when the plan never comes to rest."""
    travelled = np.concatenate([[0.0], np.cumsum(step_len_m)])
    still = np.flatnonzero(speed_mps <= cfg.stop_speed_mps)
    return float(travelled[still[0]]) if len(still) else float(travelled[-1])


def stop_line_readings(pair: Pair, cfg: StructuredConfig) -> tuple[tuple[float, ...], float | None]:
    """The map's stop lines against the plan, in one pass (the facts ``stop_lines_crossed_m`` and
    ``stop_line_ahead_m``):

    * path metres at which the plan crosses a line, beyond ``stop_line_min_ahead_m`` (a line the ego
      stands on at t0 is not one it runs);
    * metres from the plan's end, straight on along its direction of travel over the last
      ``course_chord_m``, to the nearest line it has not crossed (at most ``stop_line_ahead_max_m``).

    ((), None) without stop lines or without poses in the map's frame."""
    mp = pair.map
    if mp is None or not mp.stop_lines:
        return (), None
    xy = pair.trajectory.xy_world_m if mp.frame == "world" else pair.trajectory.xy_rig_m
    if xy is None:
        return (), None
    xy = np.asarray(xy, dtype=np.float64)
    path = LineString(xy)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    ray = None
    if s[-1] >= cfg.course_chord_m:
        back = xy[_chord_start(s, cfg.course_chord_m)]
        course = (xy[-1] - back) / np.hypot(*(xy[-1] - back))
        ray = LineString([xy[-1], xy[-1] + course * cfg.stop_line_ahead_max_m])
    crossed: list[float] = []
    ahead: float | None = None
    for line in mp.stop_lines:
        q = np.asarray(line, dtype=np.float64)
        if q.ndim != 2 or len(q) < 2:
            continue
        stop = LineString(q)
        if path.intersects(stop):
            # a crossing is a point; a plan running along a line (an overlap) crosses nothing
            at_m = (float(path.project(g)) for g in _points(path.intersection(stop)))
            crossed += [at for at in at_m if at > cfg.stop_line_min_ahead_m]
        elif ray is not None:  # a line crossed already is _past_the_line's to judge, not one ahead
            for g in _points(ray.intersection(stop)):
                d = float(ray.project(g))
                ahead = d if ahead is None else min(ahead, d)
    return tuple(sorted(crossed)), ahead


def _points(geometry) -> list[Point]:
    """The points of a shapely intersection (a crossing), not its overlaps."""
    return [g for g in getattr(geometry, "geoms", [geometry]) if isinstance(g, Point)]


def _chord_start(s_m: np.ndarray, chord_m: float) -> int:
    """Index of the pose ``chord_m`` of path before the end (``s_m``: cumulative path length)."""
    return max(int(np.searchsorted(s_m, s_m[-1] - chord_m, side="right")) - 1, 0)


def _rest_at_start_s(smooth_mps: np.ndarray, dt_s: float, cfg: StructuredConfig) -> float:
    """How long the plan stands from t0 (0 when it starts moving): a plan that waits, then drives off. Standing
    is ``rest_speed_mps``, stricter than a stop's standstill, so that creeping is no rest."""
    moving = np.flatnonzero(smooth_mps > cfg.rest_speed_mps)
    return float((moving[0] if moving.size else len(smooth_mps)) * dt_s)


def _rise_before_slowing(smooth_mps: np.ndarray, drop_mps: float) -> float:
    """The most the (window-averaged) speed gains over its start before it first falls ``drop_mps`` below it."""
    below = np.flatnonzero(smooth_mps < smooth_mps[0] - drop_mps)
    upto = smooth_mps[: below[0] + 1] if below.size else smooth_mps
    return float(upto.max() - smooth_mps[0])


def _peak_decel(step_len_m: np.ndarray, t_s: np.ndarray, window_s: float) -> float:
    """The largest speed drop over ``window_s``, per second, on speeds from the actual time steps (a dropped
    pose or jittered timestamps leave no spike), sampled every 0.1 s."""
    dt = np.diff(np.asarray(t_s, dtype=np.float64))
    if len(dt) < 2 or float(t_s[-1] - t_s[0]) <= 0:
        return 0.0
    speed = step_len_m / np.maximum(dt, 1e-6)
    mid = (np.asarray(t_s[1:]) + np.asarray(t_s[:-1])) / 2
    grid = np.arange(mid[0], mid[-1] + 1e-9, 0.1)
    v = np.interp(grid, mid, speed)
    n = max(1, int(round(window_s / 0.1)))
    if len(v) <= n:
        return max(0.0, float(v[0] - v[-1]) / max(float(grid[-1] - grid[0]), 0.1))
    return max(0.0, float(np.max(v[:-n] - v[n:])) / (n * 0.1))


def _end_accel(speed_mps: np.ndarray, dt_s: float, window_s: float) -> float:
    n = min(len(speed_mps) - 1, max(1, int(round(window_s / dt_s))))
    return float(speed_mps[-1] - speed_mps[-1 - n]) / (n * dt_s) if n > 0 else 0.0


def _final_course_deg(xy: np.ndarray, step_m: np.ndarray, chord_m: float) -> float | None:
    s = np.concatenate([[0.0], np.cumsum(step_m)])
    if s[-1] < chord_m:
        return None
    d = xy[-1] - xy[_chord_start(s, chord_m)]
    return float(math.degrees(math.atan2(d[1], d[0])))


def trajectory_facts(
    pair: Pair,
    ego: EgoEvidence,
    lane: LaneEvidence | None,
    cfg: StructuredConfig,
    jitter_m: float = 0.0,
    refit_s: float = 0.0,
    bend_per_m: float | None = None,
) -> Facts:
    """Facts of ``pair``'s plan (already refitted); ``jitter_m`` is what a short refit removed
    (smoothed_plan); ``bend_per_m``, where given, the road's bend for the no-map reading, taken from a
    refit over ``refit_s``."""
    k = ego.kinematics
    t = pair.trajectory.t_s
    path_m = float(k.step_len_m.sum())
    turning = path_m >= cfg.min_path_for_heading_m  # a shorter plan's heading is noise, not a turn
    net_heading_deg = float(math.degrees(k.net_heading_rad)) if turning else 0.0
    radius_m = turn_radius_m(k.heading_rad, np.concatenate([[0.0], np.cumsum(k.step_len_m)])) if turning else math.inf
    final_forward_m = float(ego.xy_m[-1, 0])
    final_course = _final_course_deg(ego.xy_m, k.step_len_m, cfg.course_chord_m) if turning else None
    lines_crossed, line_ahead = stop_line_readings(pair, cfg)
    reversing = final_forward_m < -cfg.creep_min_path_m
    use_lane = lane_reference_usable(lane, cfg)
    side_hint: float | None = None
    lane_shift: float | None = None
    aligned: LateralFacts | None = None
    road: LateralFacts | None = None
    start_offset: float | None = None
    if use_lane:
        assert lane is not None and lane.offset_m is not None
        start_offset = float(lane.offset_m[0])
        offset = np.asarray(lane.offset_m) - start_offset
        alternatives = []
        route_net = lane.summary.get("route_net_heading_change_deg")
        # a split, merge or fork on a road that runs on (a bend cannot be read as a steady lane): the lane may
        # carry the move itself, so judge both readings
        runs_on = route_net is not None and abs(float(route_net)) <= cfg.carried_move_max_turn_deg
        shift = route_shift_m(lane, cfg, pair.trajectory.dt_s) if lane.branches and runs_on else None
        if shift is not None:
            alternatives = [offset + shift]
        width = lane_width_m(pair, lane, cfg)
        if lane.road_offset_m is not None:
            # the route leaves or joins the road by a branch: the offset from the lanes that run straight on
            # there is a reading of its own, on a curve as on a straight (no bend has to be guessed)
            on_road = np.asarray(lane.road_offset_m) - float(lane.road_offset_m[0])
            road = lateral_facts(on_road, t, "lane", width, cfg)
            # a branch past the plan's end is being merged into only while the plan still closes on the road
            # at the horizon; a ramp that comes alongside and runs on beside it has not merged yet
            closing = -math.copysign(1.0, float(lane.road_offset_m[-1])) * road.end_lat_vel_mps
            if lane.road_branch_ahead and closing < cfg.lane_change_begun_mps:
                road = None
        source: Literal["lane", "virtual_lane", "none"] = "lane"
        if lane.reference == "table":
            table = pair.lane_table
            note = f"lane-relative (a lane table{', ' + table.source if table and table.source else ''})"
        else:
            note = f"lane-relative (route through lanes {', '.join(lane.route_lanes)})"
        if road is not None:
            note = note[:-1] + (
                f"; it leaves or joins the road that runs on through lanes {', '.join(lane.road_lanes)}, "
                "against which a stated side move is judged)"
            )
        elif shift is not None:
            note = note[:-1] + "; it passes a split or merge, so a move the lane makes itself also counts)"
        through = None if lane.turn_choice is None else lane.turn_choice.through_option
        # a shifted lane ends parallel to where it started; a bend of the road that starts inside the horizon
        # would read as a shift toward its outside
        parallel = (
            lane.reference == "map" and route_net is not None and abs(float(route_net)) <= cfg.lane_shift_max_turn_deg
        )
        own = (shift if shift is not None else route_shift_m(lane, cfg, pair.trajectory.dt_s)) if parallel else None
        lane_shift = None if own is None else float(own[-1])
    else:
        if reversing:  # headings follow the motion, so a virtual lane would mirror the sides: use raw y
            raw = ego.xy_m[:, 1] - ego.xy_m[0, 1]
            readings = {"median": raw, "endpoints": raw}
        else:
            readings = virtual_lane_offsets(ego.xy_m, k.heading_rad, cfg, k.dt_s, bend_per_m)
        order = ["median", "endpoints"] if cfg.virtual_lane != "endpoints" else ["endpoints", "median"]
        offset = readings[order[0]]
        alternatives = [readings[order[1]]] if cfg.virtual_lane == "both" else []
        width = _map_lane_width_m(pair, lane, cfg)
        if not reversing:
            aligned = lateral_facts(readings["endpoints"], t, "virtual_lane", width, cfg)
        source = "virtual_lane"
        if lane is None or not lane.available:
            why = "no map" if lane is None else (lane.reason or "no lane reference")
        else:
            why = "lane reference not trustworthy"
        note = f"ego frame with a constant-curvature virtual lane ({why})"
        route_net = None
        through = None
        tight = radius_m <= cfg.junction_turn_max_radius_m
        net_deg = abs(net_heading_deg)
        end_median, end_endpoints = float(readings["median"][-1]), float(readings["endpoints"][-1])
        if net_deg > cfg.virtual_lane_max_heading_deg and tight:
            source, note = "none", f"none: the plan turns too much for a virtual lane ({why})"
        elif jitter_m > cfg.virtual_lane_max_jitter_m and not reversing and path_m >= cfg.min_path_for_lateral_m:
            # the road's bend is read from the plan's curvature, which jitter this large swamps even after the
            # longer refit (two centimetres of noise move the reading by metres over 60 m), and with it any
            # side the two readings agree on. A
            # map's lane offsets, and the raw y of a plan too short for a bend, are barely affected
            source, note = (
                "none",
                (
                    f"none: the plan jitters by {jitter_m * 100:.1f} cm across its path, too "
                    f"much to read the road's bend from it ({why})"
                ),
            )
        elif (
            net_deg >= cfg.virtual_lane_uncertain_deg and abs(end_median - end_endpoints) > cfg.virtual_lane_disagree_m
        ):
            # more turning than a lane change makes, and the two readings of the bend disagree: a bend
            # that starts or ends inside the horizon, which no constant-curvature lane can stand for
            source, note = (
                "none",
                (f"none: the road's bend is uncertain without a lane reference (turns {net_heading_deg:+.0f}°; {why})"),
            )
            if (
                end_median * end_endpoints > 0
                and min(abs(end_median), abs(end_endpoints)) > cfg.opposite_tolerance_virtual_m
            ):
                side_hint = min(end_median, end_endpoints, key=abs)
    speed = k.speed_mps
    n_edge = max(1, int(round(cfg.speed_window_s / k.dt_s)))
    # every speed fact from the same window average, so that a steady acceleration cannot show a "drop"
    # between the first step and the first window, and one repeated pose is no standstill
    smooth = np.convolve(speed, np.ones(n_edge) / n_edge, mode="valid") if len(speed) >= n_edge else speed
    return Facts(
        lateral=lateral_facts(offset, t, source, width, cfg, side_hint, start_offset),
        heading=HeadingFacts(
            net_deg=net_heading_deg,
            route_net_deg=None if route_net is None else float(route_net),
            turn_radius_m=radius_m,
            through_option=through,
            turns_ahead=lane.turns_ahead if use_lane and lane is not None else (),
            turns_passed=lane.turns_passed if use_lane and lane is not None else (),
            final_course_deg=final_course,
        ),
        speed=SpeedFacts(
            v0_mps=float(smooth[0]),
            v_end_mps=float(smooth[-1]),
            v_min_mps=float(smooth.min()),
            v_max_mps=float(smooth.max()),
            stops=_stops(smooth, cfg),
            rest_at_start_s=_rest_at_start_s(smooth, k.dt_s, cfg),
            mean_accel_mps2=float(k.accel_mps2.mean()) if k.accel_mps2.size else 0.0,
            end_accel_mps2=_end_accel(speed, k.dt_s, cfg.end_window_s),
            path_m=path_m,
            final_forward_m=final_forward_m,
            halt_at_m=_halt_at_m(speed, k.step_len_m, cfg),
            stop_lines_crossed_m=lines_crossed,
            stop_line_ahead_m=line_ahead,
            peak_decel_mps2=_peak_decel(k.step_len_m, t, cfg.brake_window_s),
            rise_before_slowing_mps=_rise_before_slowing(smooth, cfg.slow_min_drop_mps),
        ),
        horizon_s=float(t[-1]),
        lane_note=note,
        # the road reading is also an alternative; its facts are the ones computed above, not built again
        alternatives=(
            *(lateral_facts(a, t, source, width, cfg) for a in alternatives),
            *((road,) if road is not None else ()),
        ),
        jitter_m=jitter_m,
        refit_s=refit_s,
        road=road,
        road_left_by_branch=road is not None and lane is not None and lane.road_left_by_branch,
        branch_taken=road is not None and lane is not None and lane.branch_taken,
        passed_branch_lanes=lane.passed_branch_lanes if use_lane and lane is not None else (),
        passed_branch_sides=lane.passed_branch_sides if use_lane and lane is not None else (),
        fork_ways=lane.fork_ways if use_lane and lane is not None else (),
        lane_shift_m=lane_shift,
        aligned=aligned,
        lane_map=use_lane and lane is not None and lane.reference == "map",
    )
