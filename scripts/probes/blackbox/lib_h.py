"""Scene / plan builders for the black-box probe set H (urban junctions, longitudinal).

Everything here is plain geometry written for these probes: straight segments, arcs,
lanes chained into pieces, junctions with connector lanes, and speed profiles that are
integrated analytically and then laid along a path.  Nothing here looks at the monitor.

Frame: ego rig frame at t0, +x forward, +y left; 65 poses at 10 Hz (0 .. 6.4 s).
"""
from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Lane, MapData, Trajectory

DT = 0.1
N = 65
T = np.arange(N) * DT
LANE_W = 3.5


# ----------------------------------------------------------------------------- paths
def _straight(p0, h, length, step):
    n = max(int(math.ceil(length / step)), 1)
    s = np.linspace(0.0, length, n + 1)
    d = np.array([math.cos(h), math.sin(h)])
    return np.asarray(p0, float)[None, :] + s[:, None] * d[None, :]


def _arc(p0, h, radius, angle, step):
    """Arc starting at p0 with heading h; angle > 0 turns left (CCW)."""
    length = abs(angle) * radius
    n = max(int(math.ceil(length / step)), 2)
    sg = 1.0 if angle > 0 else -1.0
    c = np.asarray(p0, float) + sg * radius * np.array([-math.sin(h), math.cos(h)])
    phi = h - sg * math.pi / 2 + np.linspace(0.0, angle, n + 1)
    return c[None, :] + radius * np.stack([np.cos(phi), np.sin(phi)], axis=1)


def build_path(segs, p0=(0.0, 0.0), h0=0.0, step=0.5):
    """segs: ('S', length) or ('A', radius, signed_angle_rad). Returns (pts, end_point, end_heading)."""
    pts = [np.asarray([p0], float)]
    p = np.asarray(p0, float)
    h = float(h0)
    for seg in segs:
        if seg[0] == "S":
            if seg[1] <= 0:
                continue
            q = _straight(p, h, seg[1], step)
        else:
            q = _arc(p, h, seg[1], seg[2], step)
            h += seg[2]
        pts.append(q[1:])
        p = q[-1]
    return np.vstack(pts), p, h


def arclen(poly):
    d = np.linalg.norm(np.diff(poly, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(d)])


def resample(poly, s_new):
    s = arclen(poly)
    return np.stack([np.interp(s_new, s, poly[:, 0]), np.interp(s_new, s, poly[:, 1])], axis=1)


def follow(poly, s_t):
    """Positions at arc lengths s_t along poly (extended straight past its end if needed)."""
    s = arclen(poly)
    smax = float(np.max(s_t))
    if smax > s[-1] - 1e-9:
        d = poly[-1] - poly[-2]
        d = d / np.linalg.norm(d)
        extra = smax - s[-1] + 5.0
        poly = np.vstack([poly, poly[-1] + extra * d])
        s = arclen(poly)
    return np.stack([np.interp(s_t, s, poly[:, 0]), np.interp(s_t, s, poly[:, 1])], axis=1)


# ----------------------------------------------------------------------------- speed
class Prof:
    """Piecewise constant-acceleration speed profile; s(t) is exact, v clamped at 0.
    The final phase is extended (at its end speed) to cover the horizon."""

    def __init__(self, v0: float):
        self.v0 = float(v0)
        self.v = float(v0)
        self.ph: list[tuple[float, float]] = []  # (accel, duration)
        self.s = 0.0

    def _push(self, a, dur):
        if dur <= 1e-9:
            return self
        self.ph.append((float(a), float(dur)))
        v1 = self.v + a * dur
        if v1 < 0:  # stop inside phase
            t0 = self.v / -a
            self.s += self.v * t0 + 0.5 * a * t0 * t0
            v1 = 0.0
        else:
            self.s += self.v * dur + 0.5 * a * dur * dur
        self.v = v1
        return self

    def hold(self, dur):
        return self._push(0.0, dur)

    def hold_dist(self, d):
        assert self.v > 0
        return self._push(0.0, d / self.v)

    def to_speed(self, vt, a):
        a = abs(a)
        if abs(vt - self.v) < 1e-9:
            return self
        return self._push(a if vt > self.v else -a, abs(vt - self.v) / a)

    def to_speed_over(self, vt, d):
        a = (vt * vt - self.v * self.v) / (2 * d)
        return self._push(a, 2 * d / (self.v + vt))

    def stop_over(self, d):
        return self.to_speed_over(0.0, d)

    def accel(self, a, dur):
        return self._push(a, dur)

    def duration(self):
        return sum(d for _, d in self.ph)

    def sample(self, t=T):
        s_out = np.zeros_like(t, dtype=float)
        v_out = np.zeros_like(t, dtype=float)
        for i, tt in enumerate(t):
            s = 0.0
            v = self.v0
            rem = tt
            for a, dur in self.ph:
                if rem <= 0:
                    break
                dt = min(dur, rem)
                if a < 0 and v + a * dt < 0:
                    tstop = v / -a
                    s += v * tstop + 0.5 * a * tstop * tstop
                    v = 0.0
                else:
                    s += v * dt + 0.5 * a * dt * dt
                    v = v + a * dt
                rem -= dt
            if rem > 0:
                s += v * rem
            s_out[i] = s
            v_out[i] = v
        return s_out, v_out


def plan_xy(path_pts, prof: Prof):
    s, _ = prof.sample()
    xy = follow(path_pts, s)
    xy[0] = (0.0, 0.0)
    return xy


def traj(xy):
    return Trajectory(timestamps_us=(np.arange(N) * 100_000).astype(np.int64), xy_rig_m=np.asarray(xy, float))


# ----------------------------------------------------------------------------- lanes
def _normals(poly):
    t = np.gradient(poly, axis=0)
    t = t / np.linalg.norm(t, axis=1, keepdims=True)
    return np.stack([-t[:, 1], t[:, 0]], axis=1)


def make_lane(lid, center, succ=None, pred=None, edges=True, lneigh=None, rneigh=None):
    center = np.asarray(center, float)
    le = re = None
    if edges:
        nrm = _normals(center)
        le = center + 0.5 * LANE_W * nrm
        re = center - 0.5 * LANE_W * nrm
    return Lane(id=lid, center=center, left_edge=le, right_edge=re,
                successors=tuple(succ) if succ else None,
                predecessors=tuple(pred) if pred else None,
                left_neighbor=lneigh, right_neighbor=rneigh)


def chain(prefix, poly, piece=30.0, step=1.0, succ_last=None, pred_first=None, edges=True):
    """Cut a polyline into lane pieces of <= piece metres chained by successors.
    Returns (lanes, first_id, last_id)."""
    s = arclen(poly)
    total = s[-1]
    npieces = max(1, int(math.ceil(total / piece - 1e-9)))
    bounds = np.linspace(0.0, total, npieces + 1)
    ids = [f"{prefix}{i}" for i in range(npieces)]
    lanes = []
    for i in range(npieces):
        a, b = bounds[i], bounds[i + 1]
        n = max(int(math.ceil((b - a) / step)), 2)
        c = resample(poly, np.linspace(a, b, n + 1))
        succ = (ids[i + 1],) if i + 1 < npieces else (tuple(succ_last) if succ_last else None)
        pred = (ids[i - 1],) if i > 0 else (tuple(pred_first) if pred_first else None)
        lanes.append(make_lane(ids[i], c, succ, pred, edges=edges))
    return lanes, ids[0], ids[-1]


def stop_line(x, y_center, half=0.5 * LANE_W):
    return np.array([[x, y_center - half], [x, y_center + half]], float)


# ----------------------------------------------------------------------------- junction
def junction_map(J, ego_succ=("S",), RL=15.0, RR=10.0, W=None, adj=None, oncoming=True,
                 stop=True, back=20.0, piece=30.0, exit_len=40.0):
    """Four-way style junction, ego approach lane on y=0 running +x, junction entry at x=J.

    ego_succ: which connectors the ego lane has: subset of 'L', 'S', 'R'.
    adj: list of (y_offset, succ_set) for adjacent same-direction approach lanes.
         Default: one neighbour on the side that makes sense.
    Left connector of a lane at offset o: radius RL - o; right connector: radius RR + o.
    """
    if W is None:
        W = max(RL, RR) + 8.0
    if adj is None:
        es = set(ego_succ)
        if es == {"L"}:
            adj = [(-LANE_W, {"S", "R"})]
        elif es == {"R"}:
            adj = [(LANE_W, {"L", "S"})]
        elif es == {"L", "S"}:
            adj = [(-LANE_W, {"S", "R"})]
        elif es == {"S", "R"}:
            adj = [(LANE_W, {"L", "S"})]
        elif es == {"S"}:
            adj = [(LANE_W, {"L"}), (-LANE_W, {"R"})]
        else:
            adj = []
    lanes = []
    stops = []
    approach = [(0.0, set(ego_succ), "e")] + [(o, set(ss), f"n{k}") for k, (o, ss) in enumerate(adj)]
    for off, ss, tag in approach:
        conn_ids = []
        for d in sorted(ss):
            cid = f"{tag}_c{d}"
            conn_ids.append(cid)
            if d == "S":
                cpts, pend, hend = build_path([("S", W)], p0=(J, off), h0=0.0, step=1.0)
            elif d == "L":
                r = RL - off
                cpts, pend, hend = build_path([("A", r, math.pi / 2)], p0=(J, off), h0=0.0, step=1.0)
            else:
                r = RR + off
                cpts, pend, hend = build_path([("A", r, -math.pi / 2)], p0=(J, off), h0=0.0, step=1.0)
            xpts, _, _ = build_path([("S", exit_len)], p0=pend, h0=hend, step=1.0)
            xl, xfirst, _ = chain(f"{tag}_x{d}_", xpts, piece=piece, pred_first=(cid,))
            lanes.append(make_lane(cid, cpts, succ=(xfirst,), pred=(f"{tag}_a_last",)))
            lanes.extend(xl)
        apts, _, _ = build_path([("S", J + back)], p0=(-back, off), h0=0.0, step=1.0)
        al, _, alast = chain(f"{tag}_a", apts, piece=piece, succ_last=conn_ids or None)
        # rename the last piece so connectors can reference it
        last = al[-1]
        al[-1] = Lane(id=f"{tag}_a_last", center=last.center, left_edge=last.left_edge,
                      right_edge=last.right_edge, successors=last.successors,
                      predecessors=last.predecessors)
        if len(al) > 1:
            prev = al[-2]
            al[-2] = Lane(id=prev.id, center=prev.center, left_edge=prev.left_edge,
                          right_edge=prev.right_edge, successors=(f"{tag}_a_last",),
                          predecessors=prev.predecessors)
        lanes.extend(al)
        if stop:
            stops.append(stop_line(J, off))
    if oncoming:
        ymax = max([0.0] + [o for o, _ in adj])
        yo = ymax + LANE_W + 1.0
        opts, _, _ = build_path([("S", J + W + 60.0 + back)], p0=(J + W + 60.0, yo), h0=math.pi, step=1.0)
        ol, _, _ = chain("onc", opts, piece=piece)
        lanes.extend(ol)
        if stop:
            stops.append(stop_line(J + W, yo))
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=tuple(stops))


def uturn_map(J, r, RL=None, back=20.0, piece=30.0, through=True):
    """Divided road: ego lane y=0 (+x) next to the median; opposite carriageway lane at y=2r (-x).
    Median opening at x=J with a U-turn connector (semicircle radius r); optional left connector
    of radius RL onto a cross street (then it is an intersection with a median opening)."""
    lanes = []
    succ = ["u_conn"]
    # opposite direction lane: approaches from far +x, continues to -x past the opening
    opp_in, _, _ = build_path([("S", 60.0)], p0=(J + 60.0, 2 * r), h0=math.pi, step=1.0)
    opp_out, _, _ = build_path([("S", J + back + 40.0)], p0=(J, 2 * r), h0=math.pi, step=1.0)
    ol_out, out_first, _ = chain("opp_out", opp_out, piece=piece, pred_first=("opp_in1", "u_conn"))
    ol_in, _, _ = chain("opp_in", opp_in, piece=piece, succ_last=(out_first,))
    lanes += ol_in + ol_out
    cpts, _, _ = build_path([("A", r, math.pi)], p0=(J, 0.0), h0=0.0, step=1.0)
    lanes.append(make_lane("u_conn", cpts, succ=(out_first,), pred=("e_last",)))
    if RL is not None:
        lpts, pend, hend = build_path([("A", RL, math.pi / 2)], p0=(J, 0.0), h0=0.0, step=1.0)
        xpts, _, _ = build_path([("S", 40.0)], p0=pend, h0=hend, step=1.0)
        xl, xf, _ = chain("l_x", xpts, piece=piece, pred_first=("l_conn",))
        lanes.append(make_lane("l_conn", lpts, succ=(xf,), pred=("e_last",)))
        lanes += xl
        succ.append("l_conn")
    if through:
        tpts, _, _ = build_path([("S", 60.0)], p0=(J, 0.0), h0=0.0, step=1.0)
        tl, tf, _ = chain("t_x", tpts, piece=piece, pred_first=("e_last",))
        lanes += tl
        succ.append(tf)
    # ego approach (+ a right neighbour lane that only goes straight)
    apts, _, _ = build_path([("S", J + back)], p0=(-back, 0.0), h0=0.0, step=1.0)
    al, _, _ = chain("e", apts, piece=piece, succ_last=tuple(succ))
    last = al[-1]
    al[-1] = Lane(id="e_last", center=last.center, left_edge=last.left_edge, right_edge=last.right_edge,
                  successors=last.successors, predecessors=last.predecessors)
    if len(al) > 1:
        p = al[-2]
        al[-2] = Lane(id=p.id, center=p.center, left_edge=p.left_edge, right_edge=p.right_edge,
                      successors=("e_last",), predecessors=p.predecessors)
    lanes += al
    npts, _, _ = build_path([("S", J + back + 60.0)], p0=(-back, -LANE_W), h0=0.0, step=1.0)
    nl, _, _ = chain("nb", npts, piece=piece)
    lanes += nl
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=(stop_line(J, 0.0), stop_line(J, -LANE_W)))


def road_map(segs, back=20.0, piece=30.0, neighbour=True, stop_xs=()):
    """Plain road whose ego lane passes through (0,0) heading +x and then follows segs.
    A right neighbour lane (offset -3.5 m) is added by sampling the ego centre's normal."""
    pts, _, _ = build_path([("S", back)] + list(segs), p0=(-back, 0.0), h0=0.0, step=0.5)
    lanes, _, _ = chain("r", pts, piece=piece)
    if neighbour:
        nb = pts - LANE_W * _normals(pts)
        nl, _, _ = chain("rn", nb, piece=piece)
        lanes += nl
    stops = tuple(stop_line(x, 0.0) for x in stop_xs)
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=stops)


# ----------------------------------------------------------------------------- plan shapes
def turn_path(J, R, d, exit_len=60.0):
    ang = math.pi / 2 if d == "L" else -math.pi / 2
    pts, _, _ = build_path([("S", J), ("A", R, ang), ("S", exit_len)])
    return pts


def straight_path(L=200.0):
    pts, _, _ = build_path([("S", L)])
    return pts


def uturn_path(J, r, exit_len=60.0):
    pts, _, _ = build_path([("S", J), ("A", r, math.pi), ("S", exit_len)])
    return pts


def turn_speed(R):
    return min(math.sqrt(2.5 * R), 9.0)


# ----------------------------------------------------------------------------- checks
def speeds(xy):
    return np.linalg.norm(np.diff(xy, axis=0), axis=1) / DT


def heading_end(xy, min_step=0.05):
    d = np.diff(xy, axis=0)
    n = np.linalg.norm(d, axis=1)
    idx = np.where(n > min_step * DT * 10)[0]
    if len(idx) == 0:
        return 0.0
    k = idx[-1]
    return math.atan2(d[k, 1], d[k, 0])


def heading_change(xy):
    """Unwrapped heading change from start to end (rad, + = left)."""
    d = np.diff(xy, axis=0)
    n = np.linalg.norm(d, axis=1)
    keep = n > 1e-3
    if keep.sum() < 2:
        return 0.0
    h = np.unwrap(np.arctan2(d[keep, 1], d[keep, 0]))
    return float(h[-1] - h[0])


def stop_x(xy, vthr=0.05):
    """x of the first pose from which the plan stays (almost) stationary to the end; None if it never stops."""
    v = speeds(xy)
    for i in range(len(v)):
        if np.all(v[i:] < vthr):
            return float(xy[i, 0])
    return None


def dist_to_poly(p, poly):
    a = poly[:-1]
    b = poly[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p[None, :] - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1)
    q = a + t[:, None] * ab
    return float(np.min(np.linalg.norm(q - p[None, :], axis=1)))


def max_accels(xy):
    v = speeds(xy)
    along = np.diff(v) / DT
    hc = np.diff(np.unwrap(np.arctan2(np.diff(xy, axis=0)[:, 1], np.diff(xy, axis=0)[:, 0])))
    moving = (v[1:] > 0.5) & (v[:-1] > 0.5)
    lat = np.where(moving, np.abs(hc) / DT * v[1:], 0.0)
    return float(np.max(np.abs(along))) if len(along) else 0.0, float(np.max(lat)) if len(lat) else 0.0
