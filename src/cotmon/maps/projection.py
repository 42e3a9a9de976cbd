"""Frenet projection of points onto a reference polyline: progress ``s`` and signed offset (+ left).

Vectorised over points × segments. The monotone variant follows the artifact: the first point takes the
globally nearest segment, each later one only segments whose own clamped projection lies within a
window [s_prev - back, s_prev + ahead]. When the global nearest already lies in that window it is the
windowed answer too, so the Python loop only does work where the window actually bites.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

__all__ = ["PointProjection", "Projection", "Reference", "point_at", "project", "project_monotone", "project_point"]


@dataclass(frozen=True)
class Reference:
    """A polyline with its degenerate segments removed (kept segments define ``s``)."""

    xy_m: np.ndarray  # (M, 2) the polyline as given
    seg_start_m: np.ndarray  # (S, 2)
    seg_vec_m: np.ndarray  # (S, 2)
    seg_len_m: np.ndarray  # (S,)
    seg_s0_m: np.ndarray  # (S,) cumulative length at each kept segment's start
    seg_unit: np.ndarray  # (S, 2)
    seg_index: np.ndarray  # (S,) index in ``xy_m`` of each kept segment's first vertex

    @classmethod
    def from_xy(cls, xy_m: np.ndarray, min_segment_m: float = 1e-6) -> Reference:
        xy = np.asarray(xy_m, dtype=np.float64)
        vec = np.diff(xy, axis=0)
        length = np.hypot(vec[:, 0], vec[:, 1])
        keep = length >= min_segment_m
        total = float(length.sum())
        if total >= min_segment_m and float(length[~keep].sum()) > 0.01 * total:
            # dropping the short segments would lose more than 1 % of the polyline (it is sampled about as
            # finely as min_segment_m, not just kinked by junction micro-steps): thin it instead, by distance
            # from the last point kept; segments still index the polyline as given
            kept = [0]
            for i in range(1, len(xy)):
                if np.hypot(*(xy[i] - xy[kept[-1]])) >= min_segment_m:
                    kept.append(i)
            if kept[-1] != len(xy) - 1 and len(kept) >= 2:
                kept[-1] = len(xy) - 1  # a short tail joins the last segment rather than being cut off
            if len(kept) >= 2:
                starts = np.asarray(kept[:-1])
                vec = xy[kept[1:]] - xy[starts]
                length = np.hypot(vec[:, 0], vec[:, 1])
                return cls(
                    xy_m=xy,
                    seg_start_m=xy[starts],
                    seg_vec_m=vec,
                    seg_len_m=length,
                    seg_s0_m=np.concatenate(([0.0], np.cumsum(length)[:-1])),
                    seg_unit=vec / length[:, None],
                    seg_index=starts,
                )
        vec, length = vec[keep], length[keep]
        s0 = np.concatenate(([0.0], np.cumsum(length)[:-1])) if len(length) else np.zeros(0)
        return cls(
            xy_m=xy,
            seg_start_m=xy[:-1][keep],
            seg_vec_m=vec,
            seg_len_m=length,
            seg_s0_m=s0,
            seg_unit=vec / length[:, None] if len(length) else vec,
            seg_index=np.flatnonzero(keep),
        )

    def crop(self, s_lo_m: float, s_hi_m: float) -> Reference:
        """The segments overlapping [s_lo, s_hi], keeping their ``s`` (for cheap candidate scoring)."""
        m = (self.seg_s0_m + self.seg_len_m >= s_lo_m) & (self.seg_s0_m <= s_hi_m)
        if m.all() or not m.any():
            return self
        return Reference(
            self.xy_m,
            self.seg_start_m[m],
            self.seg_vec_m[m],
            self.seg_len_m[m],
            self.seg_s0_m[m],
            self.seg_unit[m],
            self.seg_index[m],
        )

    @property
    def n_segments(self) -> int:
        return len(self.seg_len_m)

    @property
    def length_m(self) -> float:
        return float(self.seg_s0_m[-1] + self.seg_len_m[-1]) if self.n_segments else 0.0

    @property
    def seg_heading_rad(self) -> np.ndarray:
        return np.arctan2(self.seg_vec_m[:, 1], self.seg_vec_m[:, 0])

    @cached_property
    def _columns(self) -> tuple[np.ndarray, ...]:
        """Contiguous x/y columns and squared lengths: the (P, S) products run about twice as fast on them."""
        c = np.ascontiguousarray
        return (
            c(self.seg_start_m[:, 0]),
            c(self.seg_start_m[:, 1]),
            c(self.seg_vec_m[:, 0]),
            c(self.seg_vec_m[:, 1]),
            self.seg_len_m**2,
        )


def point_at(ref: Reference, s: np.ndarray) -> np.ndarray:
    """(P, 2) points at progress ``s`` along ``ref``, clamped to its ends (a projection's foot points)."""
    s = np.clip(s, 0.0, ref.length_m)
    k = np.clip(np.searchsorted(ref.seg_s0_m, s, side="right") - 1, 0, ref.n_segments - 1)
    t = (s - ref.seg_s0_m[k]) / ref.seg_len_m[k]
    return ref.seg_start_m[k] + t[:, None] * ref.seg_vec_m[k]


@dataclass(frozen=True)
class Projection:
    s_m: np.ndarray  # (P,) progress along the reference
    offset_m: np.ndarray  # (P,) signed, + left of the reference direction
    segment: np.ndarray  # (P,) index of the kept segment used
    dist_m: np.ndarray  # (P,) distance to the foot point


def _all_pairs(ref: Reference, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Squared distance, s and the foot-to-point vector (dx, dy) for every (point, segment): (P, S) each.

    In-place arithmetic on contiguous columns; the offset is left to ``_offset`` for the chosen pairs only.
    """
    sx, sy, vx, vy, len2 = ref._columns
    dx = pts[:, 0:1] - sx
    dy = pts[:, 1:2] - sy
    t = dx * vx
    t += dy * vy
    t /= len2
    np.minimum(np.maximum(t, 0.0, out=t), 1.0, out=t)  # np.clip, without its Python-level wrapper
    tmp = t * vx
    dx -= tmp
    np.multiply(t, vy, out=tmp)
    dy -= tmp
    d2 = dx * dx
    np.multiply(dy, dy, out=tmp)
    d2 += tmp
    s = t * ref.seg_len_m
    s += ref.seg_s0_m
    return d2, s, dx, dy


def _offset(ref: Reference, dx: np.ndarray, dy: np.ndarray, r: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Signed cross component (+ left) of the chosen (point, segment) pairs."""
    u = ref.seg_unit[k]
    return u[:, 0] * dy[r, k] - u[:, 1] * dx[r, k]


def project(ref: Reference, pts_m: np.ndarray) -> Projection:
    """Nearest-segment projection of each point (ties → the earlier segment)."""
    pts = np.atleast_2d(np.asarray(pts_m, dtype=np.float64))
    d2, s, dx, dy = _all_pairs(ref, pts)
    k = np.argmin(d2, axis=1)
    r = np.arange(len(pts))
    return Projection(s_m=s[r, k], offset_m=_offset(ref, dx, dy, r, k), segment=k, dist_m=np.sqrt(d2[r, k]))


class PointProjection(NamedTuple):
    s_m: float
    offset_m: float
    segment: int
    dist_m: float


def project_point(ref: Reference, p_m: np.ndarray) -> PointProjection:
    """``project`` for one (2,) point, in about a third of the time: the route search projects the ego's
    start onto every candidate lane and path, a dozen times per pair."""
    sx, sy, vx, vy, len2 = ref._columns
    dx = float(p_m[0]) - sx
    dy = float(p_m[1]) - sy
    t = dx * vx
    t += dy * vy
    t /= len2
    np.minimum(np.maximum(t, 0.0, out=t), 1.0, out=t)
    dx -= t * vx
    dy -= t * vy
    d2 = dx * dx
    d2 += dy * dy
    k = int(d2.argmin())
    u = ref.seg_unit[k]
    return PointProjection(
        float(t[k] * ref.seg_len_m[k] + ref.seg_s0_m[k]), float(u[0] * dy[k] - u[1] * dx[k]), k, float(np.sqrt(d2[k]))
    )


def project_monotone(
    ref: Reference, pts_m: np.ndarray, back_m: float, ahead_m: float, signed_distance: bool = False
) -> Projection:
    """Projection whose progress may only move back ``back_m`` or ahead ``ahead_m`` per point.

    ``signed_distance``: the offset is ± the distance to the foot (the artifact takes only the cross
    component, which shrinks where the foot is clamped at a segment end, e.g. at a polyline kink).
    """
    pts = np.atleast_2d(np.asarray(pts_m, dtype=np.float64))
    d2, s, dx, dy = _all_pairs(ref, pts)
    k = np.argmin(d2, axis=1)
    s_near = s[np.arange(len(pts)), k].tolist()
    chosen = k.tolist()
    prev = s_near[0]
    for i in range(1, len(pts)):
        si = s_near[i]
        if not (prev - back_m <= si <= prev + ahead_m):
            ok = (s[i] >= prev - back_m) & (s[i] <= prev + ahead_m)
            if ok.any():
                masked = np.where(ok, d2[i], np.inf)
                chosen[i] = int(np.argmin(masked))
                si = float(s[i, chosen[i]])
        prev = si
    c = np.asarray(chosen)
    r = np.arange(len(pts))
    dist = np.sqrt(d2[r, c])
    off = _offset(ref, dx, dy, r, c)
    offset = np.where(off >= 0, dist, -dist) if signed_distance else off
    return Projection(s_m=s[r, c], offset_m=offset, segment=c, dist_m=dist)
