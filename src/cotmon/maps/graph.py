"""Directed lane graph over lane-centre polylines.

Without topology every centre enters in both orientations (the artifact's geometry dump stores no
direction) and A→B is guessed geometrically: B starts within ``max_gap_m`` of A's end, the tangents
continue, and beyond ``straight_gap_m`` the connector must point forward. With topology (successor ids
in the input) lanes enter only as stored and the given successors are used instead.

The graph is built in the map's own frame, so one graph serves every pair of a scene. Construction is
O(lanes) vectorised (endpoints, tangents, bounding boxes); successor lists and per-lane references are
computed on first use and memoised, so a query only pays for the lanes near its trajectory.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cotmon.maps.model import MapGeometry
from cotmon.maps.projection import Reference, point_at, project

__all__ = ["GraphConfig", "LaneGraph"]


@dataclass(frozen=True)
class GraphConfig:
    """Geometric connectivity thresholds (artifact-facts §2b)."""

    max_gap_m: float = 3.0
    min_tangent_dot: float = 0.0
    straight_gap_m: float = 0.5
    min_connector_dot: float = 0.5
    min_segment_m: float = 1e-6
    use_topology: bool = True
    # forks (default preset): B starts inside A (a turn pocket, a split), not at A's end
    fork_gap_m: float = 0.0  # 0 disables; max distance of B's start from A's centre line
    fork_min_dot: float = 0.87  # cos of the largest angle between B's start and A's tangent there
    fork_end_margin_m: float = 3.0  # forks this close to A's end are ordinary successors


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.hypot(v[:, 0], v[:, 1])
    return v / np.where(n > 0, n, 1.0)[:, None]


class LaneGraph:
    """Nodes are (lane, orientation); node ids are ints, ``lane_of[node]`` the lane index."""

    def __init__(self, geometry: MapGeometry, cfg: GraphConfig = GraphConfig()) -> None:
        self.geometry = geometry
        self.cfg = cfg
        self.uses_topology = bool(cfg.use_topology and geometry.has_topology)
        centers = geometry.centers
        usable = [i for i, c in enumerate(centers) if len(c) >= 2]
        if usable:
            lens = np.array([len(centers[i]) for i in usable])
            cat = np.concatenate([centers[i] for i in usable])
            first = np.concatenate(([0], np.cumsum(lens)[:-1]))
            last = first + lens - 1
            seg0 = cat[first + 1] - cat[first]
            seg1 = cat[last] - cat[last - 1]
            ok = (np.hypot(seg0[:, 0], seg0[:, 1]) >= cfg.min_segment_m) & (
                np.hypot(seg1[:, 0], seg1[:, 1]) >= cfg.min_segment_m
            )
            # a repeated first or last point leaves no end tangent: take it from the nearest distinct point
            # (rare, so one lane at a time)
            for k in np.flatnonzero(~ok):
                c = centers[usable[k]]
                distinct = c[np.concatenate(([True], np.hypot(*np.diff(c, axis=0).T) >= cfg.min_segment_m))]
                if len(distinct) >= 2:
                    seg0[k], seg1[k], ok[k] = distinct[1] - distinct[0], distinct[-1] - distinct[-2], True
            lo = np.minimum.reduceat(cat, first)
            hi = np.maximum.reduceat(cat, first)
        else:
            lens = np.zeros(0, int)
            cat = np.zeros((0, 2))
            first = last = np.zeros(0, int)
            seg0 = seg1 = lo = hi = np.zeros((0, 2))
            ok = np.zeros(0, bool)
        orients = (False,) if self.uses_topology else (False, True)
        lane_of, rev, start, end, t_start, t_end, box = [], [], [], [], [], [], []
        # node order: lane order, stored orientation before reversed (the order successor scans see)
        sel = np.flatnonzero(ok)
        for r in orients:
            lane_of.append(np.asarray(usable, dtype=np.int64)[sel])
            rev.append(np.full(len(sel), r))
            if r:
                start.append(cat[last][sel])
                end.append(cat[first][sel])
                t_start.append(_unit(-seg1[sel]))
                t_end.append(_unit(-seg0[sel]))
            else:
                start.append(cat[first][sel])
                end.append(cat[last][sel])
                t_start.append(_unit(seg0[sel]))
                t_end.append(_unit(seg1[sel]))
            box.append(np.hstack([lo[sel], hi[sel]]))

        # interleave so that node 2k is lane k as stored and 2k+1 lane k reversed
        def inter(parts: list[np.ndarray]) -> np.ndarray:
            if len(parts) == 1:
                return parts[0]
            out = np.empty((len(parts[0]) * 2, *parts[0].shape[1:]), dtype=parts[0].dtype)
            out[0::2], out[1::2] = parts[0], parts[1]
            return out

        self.lane_of = inter(lane_of)
        self.reversed = inter(rev)
        self.start_m = inter(start)
        self.end_m = inter(end)
        self.start_tan = inter(t_start)
        self.end_tan = inter(t_end)
        self.bbox_m = inter(box)  # (K, 4) xmin, ymin, xmax, ymax of the lane
        self._succ: dict[int, tuple[int, ...]] = {}
        self._pred: dict[int, tuple[int, ...]] = {}
        self._ref: dict[int, Reference] = {}
        self._fork: dict[int, tuple[tuple[int, int, np.ndarray], ...]] = {}
        self._join: dict[int, tuple[int, ...]] = {}
        self._xy: dict[int, np.ndarray] = {}
        # derived per-scene results other modules compute from the graph (maps.through_road), kept with it
        # so that the scene cache keeps them too
        self.memo: dict[tuple, object] = {}
        if self.uses_topology:
            self._node_of_id = {geometry.lane_ids[int(lane)]: k for k, lane in enumerate(self.lane_of)}

    @property
    def n_nodes(self) -> int:
        return len(self.lane_of)

    def lane_id(self, node: int) -> str:
        return self.geometry.lane_ids[int(self.lane_of[node])]

    def xy(self, node: int) -> np.ndarray:
        """Centre polyline of the node in its orientation, (N, 2)."""
        a = self._xy.get(node)
        if a is None:
            c = self.geometry.centers[int(self.lane_of[node])]
            a = np.ascontiguousarray(c[::-1]) if self.reversed[node] else np.asarray(c)
            self._xy[node] = a
        return a

    def reference(self, node: int) -> Reference:
        r = self._ref.get(node)
        if r is None:
            r = Reference.from_xy(self.xy(node), self.cfg.min_segment_m)
            self._ref[node] = r
        return r

    def bbox_distance_m(self, point_m: np.ndarray) -> np.ndarray:
        """Lower bound of the distance from ``point_m`` to every node's polyline (its bounding box)."""
        dx = np.maximum(np.maximum(self.bbox_m[:, 0] - point_m[0], point_m[0] - self.bbox_m[:, 2]), 0.0)
        dy = np.maximum(np.maximum(self.bbox_m[:, 1] - point_m[1], point_m[1] - self.bbox_m[:, 3]), 0.0)
        return np.hypot(dx, dy)

    def _continues(self, end_m: np.ndarray, end_tan: np.ndarray, starts: np.ndarray, tans: np.ndarray) -> np.ndarray:
        c = self.cfg
        conn = starts - end_m
        gap = np.hypot(conn[:, 0], conn[:, 1])
        ok = (gap <= c.max_gap_m) & (tans @ end_tan > c.min_tangent_dot)
        far = gap > c.straight_gap_m
        with np.errstate(invalid="ignore", divide="ignore"):
            fwd = (conn @ end_tan) / gap
        return ok & (~far | (fwd > c.min_connector_dot))

    def successors(self, node: int) -> tuple[int, ...]:
        """Nodes that continue ``node`` (never the same lane), in node order."""
        out = self._succ.get(node)
        if out is None:
            if self.uses_topology:
                sid = self.geometry.successors[int(self.lane_of[node])]  # type: ignore[index]
                out = tuple(self._node_of_id[i] for i in sid if i in self._node_of_id)
            else:
                m = self._continues(self.end_m[node], self.end_tan[node], self.start_m, self.start_tan)
                m &= self.lane_of != self.lane_of[node]
                out = tuple(np.flatnonzero(m).tolist())
            self._succ[node] = out
        return out

    def predecessors(self, node: int) -> tuple[int, ...]:
        """Nodes that ``node`` continues, in node order."""
        out = self._pred.get(node)
        if out is None:
            if self.uses_topology:
                lane = int(self.lane_of[node])
                given = self.geometry.predecessors[lane]  # type: ignore[index]
                if given is None:
                    me = self.geometry.lane_ids[lane]
                    sl = self.geometry.successors  # type: ignore[assignment]
                    given = tuple(self.geometry.lane_ids[j] for j, s in enumerate(sl) if me in s)  # type: ignore[arg-type]
                out = tuple(sorted(self._node_of_id[i] for i in given if i in self._node_of_id))
            else:
                st, tn = self.start_m[node], self.start_tan[node]
                conn = st - self.end_m
                gap = np.hypot(conn[:, 0], conn[:, 1])
                c = self.cfg
                dots = np.einsum("ij,ij->i", self.end_tan, np.broadcast_to(tn, self.end_tan.shape))
                with np.errstate(invalid="ignore", divide="ignore"):
                    fwd = np.einsum("ij,ij->i", conn, self.end_tan) / gap
                m = (gap <= c.max_gap_m) & (dots > c.min_tangent_dot)
                m &= (gap <= c.straight_gap_m) | (fwd > c.min_connector_dot)
                m &= self.lane_of != self.lane_of[node]
                out = tuple(np.flatnonzero(m).tolist())
            self._pred[node] = out
        return out

    def forks(self, node: int) -> tuple[tuple[int, int, np.ndarray], ...]:
        """Lanes that branch off inside ``node``: (other node, kept segment of ``node``, foot point)."""
        out = self._fork.get(node)
        if out is None:
            out = ()
            c = self.cfg
            if c.fork_gap_m > 0 and not self.uses_topology:
                ref = self.reference(node)
                box = self.bbox_m[node]
                st = self.start_m
                near = (
                    (st[:, 0] >= box[0] - c.fork_gap_m)
                    & (st[:, 0] <= box[2] + c.fork_gap_m)
                    & (st[:, 1] >= box[1] - c.fork_gap_m)
                    & (st[:, 1] <= box[3] + c.fork_gap_m)
                    & (self.lane_of != self.lane_of[node])
                )
                cand = np.flatnonzero(near)
                if len(cand) and ref.n_segments:
                    pr = project(ref, st[cand])
                    tan = ref.seg_unit[pr.segment]
                    dots = np.einsum("ij,ij->i", tan, self.start_tan[cand])
                    ok = (pr.dist_m <= c.fork_gap_m) & (dots >= c.fork_min_dot)
                    ok &= pr.s_m <= ref.length_m - c.fork_end_margin_m
                    # B must leave A (a pocket or a split), not run on top of it (a duplicate centre line)
                    ok &= project(ref, self.end_m[cand]).dist_m > c.fork_gap_m
                    feet = point_at(ref, pr.s_m)
                    out = tuple((int(cand[i]), int(pr.segment[i]), feet[i]) for i in np.flatnonzero(ok))
            self._fork[node] = out
        return out

    def joins(self, node: int) -> tuple[int, ...]:
        """Lanes that ``node`` ends inside, arriving along them: a taper that drops into the next lane, the
        mirror of a fork (a merge that the map draws without a lane starting at the merge point)."""
        out = self._join.get(node)
        if out is None:
            out = ()
            c = self.cfg
            if c.fork_gap_m > 0 and not self.uses_topology:
                end, g = self.end_m[node], c.fork_gap_m
                near = (self.bbox_distance_m(end) <= g) & (self.lane_of != self.lane_of[node])
                hits = []
                for other in np.flatnonzero(near):
                    ref = self.reference(int(other))
                    if not ref.n_segments:
                        continue
                    pr = project(ref, np.stack([end, self.start_m[node]]))
                    seg = int(pr.segment[0])
                    inside = c.fork_end_margin_m <= pr.s_m[0] <= ref.length_m - c.fork_end_margin_m
                    along = float(ref.seg_unit[seg] @ self.end_tan[node]) >= c.fork_min_dot
                    # it must arrive from beside the lane, not run on top of it (a duplicate centre line),
                    # and the other lane must not start on this one (a successor the lane runs on into)
                    beside = pr.dist_m[1] > g
                    starts_on_me = project(self.reference(node), self.start_m[other][None, :]).dist_m[0] <= g
                    if pr.dist_m[0] <= g and inside and along and beside and not starts_on_me:
                        hits.append(int(other))
                out = tuple(hits)
            self._join[node] = out
        return out
