"""Scene / plan builders for the black-box probe set ``cases_i.py``.

Everything here is independent geometry written for this probe set: paths are
built from curvature profiles or as lateral offsets of a reference centre line,
speed profiles are piecewise constant-acceleration, and maps are cut into
30 m lane pieces chained by successors the way real HD maps are.

Rig frame at t0: +x forward, +y left, ego at (0, 0) heading +x, 10 Hz, 6.4 s.
"""
from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N = 65
DT = 0.1
TS = np.arange(N) * DT
W = 3.5  # lane width
PIECE = 30.0  # map lane piece length


# --------------------------------------------------------------------------
# paths
# --------------------------------------------------------------------------
class Path:
    """Polyline parametrised by arc length; ``s`` is 0 at the chosen origin."""

    def __init__(self, pts, s_origin: float = 0.0):
        pts = np.asarray(pts, float)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        keep = np.r_[True, seg > 1e-9]
        pts = pts[keep]
        self.pts = pts
        self.cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))]
        self.s = self.cum - s_origin

    @property
    def s_min(self):
        return float(self.s[0])

    @property
    def s_max(self):
        return float(self.s[-1])

    def _tan_end(self, end):
        if end == 0:
            d = self.pts[min(4, len(self.pts) - 1)] - self.pts[0]
        else:
            d = self.pts[-1] - self.pts[max(-5, -len(self.pts))]
        return d / np.linalg.norm(d)

    def at(self, s):
        s = np.atleast_1d(np.asarray(s, float))
        x = np.interp(s, self.s, self.pts[:, 0])
        y = np.interp(s, self.s, self.pts[:, 1])
        out = np.c_[x, y]
        hi = s > self.s_max
        if hi.any():
            out[hi] = self.pts[-1] + (s[hi] - self.s_max)[:, None] * self._tan_end(1)
        lo = s < self.s_min
        if lo.any():
            out[lo] = self.pts[0] + (s[lo] - self.s_min)[:, None] * self._tan_end(0)
        return out

    def heading(self, s, h=0.3):
        s = np.atleast_1d(np.asarray(s, float))
        d = self.at(s + h) - self.at(s - h)
        return np.arctan2(d[:, 1], d[:, 0])

    def normal(self, s):
        hd = self.heading(s)
        return np.c_[-np.sin(hd), np.cos(hd)]

    def sample(self, s0, s1, step=1.0):
        n = max(2, int(math.ceil((s1 - s0) / step)) + 1)
        return self.at(np.linspace(s0, s1, n))

    def offset(self, dfun, s0, s1, step=0.25, origin=0.0):
        """New path = self + d(s) * left normal, re-parametrised by its own arc
        length with s=0 at the point generated from reference s=``origin``."""
        ss = np.arange(s0, s1 + 1e-9, step)
        if not np.any(np.isclose(ss, origin)):
            ss = np.sort(np.r_[ss, origin])
        d = np.asarray(dfun(ss), float) * np.ones_like(ss)
        p = self.at(ss) + d[:, None] * self.normal(ss)
        cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(p, axis=0).T))]
        i0 = int(np.argmin(np.abs(ss - origin)))
        return Path(p, s_origin=cum[i0])


def curv_path(segs, x0=0.0, y0=0.0, h0=0.0, ds=0.1, s_origin=0.0):
    """Path from a curvature profile. segs: (length, k0[, k1]) with curvature
    varying linearly from k0 to k1 (clothoid) along the segment."""
    ks, dd = [], []
    for seg in segs:
        L, k0 = float(seg[0]), float(seg[1])
        k1 = float(seg[2]) if len(seg) > 2 else k0
        if L <= 0:
            continue
        n = max(1, int(round(L / ds)))
        u = (np.arange(n) + 0.5) / n
        ks.append(k0 + (k1 - k0) * u)
        dd.append(np.full(n, L / n))
    k = np.concatenate(ks)
    d = np.concatenate(dd)
    h = h0 + np.r_[0.0, np.cumsum(k * d)]
    hm = 0.5 * (h[:-1] + h[1:])
    x = x0 + np.r_[0.0, np.cumsum(d * np.cos(hm))]
    y = y0 + np.r_[0.0, np.cumsum(d * np.sin(hm))]
    return Path(np.c_[x, y], s_origin=s_origin)


def join(*paths_pts, s_origin=0.0):
    """Concatenate point arrays (dropping duplicate joints) into a Path."""
    out = [np.asarray(paths_pts[0], float)]
    for p in paths_pts[1:]:
        p = np.asarray(p, float)
        if np.linalg.norm(p[0] - out[-1][-1]) < 1e-6:
            p = p[1:]
        out.append(p)
    return Path(np.vstack(out), s_origin=s_origin)


def circle_ref(kappa, back=40.0, length=340.0):
    """Reference centre line of constant curvature through the origin,
    tangent to +x there, starting ``back`` metres behind the ego."""
    if abs(kappa) < 1e-12:
        x0, y0, h0 = -back, 0.0, 0.0
    else:
        x0 = math.sin(-kappa * back) / kappa
        y0 = (1 - math.cos(kappa * back)) / kappa
        h0 = -kappa * back
    return curv_path([(back + length, kappa)], x0, y0, h0, ds=0.25, s_origin=back)


# lateral profiles ---------------------------------------------------------
def smooth5(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u ** 2)


def lat_keep(dy=0.0):
    return lambda s: np.zeros_like(s) + dy * smooth5(np.asarray(s) / 40.0)


def lat_change(D, s0, L):
    """Lane change of lateral size D (+ left) between s0 and s0+L."""
    return lambda s: D * smooth5((np.asarray(s) - s0) / L)


def lat_nudge(A, s0, Lr, Lh):
    """Bump of amplitude A: rise over Lr, hold Lh, return over Lr."""
    def f(s):
        s = np.asarray(s)
        up = smooth5((s - s0) / Lr)
        dn = smooth5((s - (s0 + Lr + Lh)) / Lr)
        return A * (up - dn)
    return f


# --------------------------------------------------------------------------
# speed profiles
# --------------------------------------------------------------------------
def motion(v0, steps=()):
    """Arc length s(t) at the 65 sample times.

    steps: ('d', ds, v1)  constant acceleration over distance ds ending at v1
           ('t', T, a)    constant acceleration a for T seconds (stops at v=0)
           ('v', v1, a)   accelerate/decelerate with |a| until speed v1
           ('wait', T)    stand still T seconds (speed must be 0)
    After the last step the final speed is held."""
    segs = []  # (t0, s0, v0, a, T)
    t, s, v = 0.0, 0.0, float(v0)
    for st in steps:
        kind = st[0]
        if kind == "d":
            _, ds, v1 = st
            if ds <= 0:
                continue
            T = 2 * ds / (v + v1)
            a = (v1 - v) / T
            segs.append((t, s, v, a, T))
            t += T; s += ds; v = float(v1)
        elif kind == "t":
            _, T, a = st
            if v + a * T < 0:
                Ts = v / -a
                segs.append((t, s, v, a, Ts))
                s += v * Ts / 2; t += Ts; v = 0.0
                segs.append((t, s, 0.0, 0.0, T - Ts)); t += T - Ts
            else:
                segs.append((t, s, v, a, T))
                s += v * T + 0.5 * a * T * T; t += T; v += a * T
        elif kind == "v":
            _, v1, a = st
            a = abs(a) * (1 if v1 >= v else -1)
            T = (v1 - v) / a if a else 0.0
            segs.append((t, s, v, a, T))
            s += v * T + 0.5 * a * T * T; t += T; v = float(v1)
        elif kind == "wait":
            assert v < 1e-9, "wait needs v=0"
            segs.append((t, s, 0.0, 0.0, st[1])); t += st[1]
        else:
            raise ValueError(kind)
    out = np.empty(N)
    for i, tt in enumerate(TS):
        for (t0, s0, v0_, a, T) in segs:
            if t0 <= tt <= t0 + T + 1e-12:
                u = tt - t0
                out[i] = s0 + v0_ * u + 0.5 * a * u * u
                break
        else:
            out[i] = s + v * (tt - t)
    return out


# --------------------------------------------------------------------------
# maps
# --------------------------------------------------------------------------
class Scene:
    def __init__(self):
        self.specs = {}  # id -> dict(pts, succ, pred)
        self.stop_lines = []

    def add(self, lid, pts):
        assert lid not in self.specs, lid
        self.specs[lid] = dict(pts=np.asarray(pts, float), succ=[], pred=[])
        return lid

    def link(self, a, b):
        if b not in self.specs[a]["succ"]:
            self.specs[a]["succ"].append(b)
        if a not in self.specs[b]["pred"]:
            self.specs[b]["pred"].append(a)

    def chain(self, prefix, path, s0, s1, breaks=(), piece=PIECE, step=1.0):
        """Cut path[s0, s1] into pieces (also at ``breaks``); returns ids and
        the boundary list."""
        b = list(np.arange(s0, s1, piece)) + [s1]
        for x in breaks:
            if s0 < x < s1:
                b = [y for y in b if abs(y - x) > 6.0 or y in (s0, s1)]
                b.append(x)
        b = sorted(set(float(y) for y in b))
        ids = []
        for k in range(len(b) - 1):
            lid = self.add(f"{prefix}{k}", path.sample(b[k], b[k + 1], step))
            if ids:
                self.link(ids[-1], lid)
            ids.append(lid)
        return ids, b

    def add_stop_line(self, p, n, half=W / 2):
        p = np.asarray(p, float); n = np.asarray(n, float)
        self.stop_lines.append(np.vstack([p - half * n, p + half * n]))

    def to_map(self):
        lanes = []
        for lid, sp in self.specs.items():
            lanes.append(Lane(id=lid, center=sp["pts"],
                              successors=tuple(sp["succ"]) or None,
                              predecessors=tuple(sp["pred"]) or None,
                              left_edge=None, right_edge=None))
        return MapData(frame="rig", lanes=tuple(lanes), stop_lines=tuple(self.stop_lines))


def piece_ending_at(ids, bounds, s):
    for k in range(len(ids)):
        if abs(bounds[k + 1] - s) < 1e-6:
            return ids[k]
    raise KeyError(s)


def piece_starting_at(ids, bounds, s):
    for k in range(len(ids)):
        if abs(bounds[k] - s) < 1e-6:
            return ids[k]
    raise KeyError(s)


# --------------------------------------------------------------------------
# trajectories
# --------------------------------------------------------------------------
def make_traj(path: Path, s_t):
    xy = path.at(s_t)
    assert np.allclose(xy[0], 0, atol=1e-3), xy[0]
    xy = xy - xy[0]
    return Trajectory(timestamps_us=(np.arange(N) * 100_000).astype(np.int64), xy_rig_m=xy)


def make_pair(pid, cot, traj, mp):
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp)


# --------------------------------------------------------------------------
# scene builders
# --------------------------------------------------------------------------
class Road:
    """n same-direction lanes (index 0 = rightmost) on a constant-curvature
    road; ego in lane ``ego``. Optional oncoming lane(s) left of the road."""

    def __init__(self, n, ego, kappa=0.0, back=40.0, length=330.0, oncoming=0,
                 breaks=()):
        self.n, self.ego, self.kappa = n, ego, kappa
        self.ref = circle_ref(kappa, back, length + 10)
        self.back, self.length = back, length
        self.scene = Scene()
        self.lane_ids, self.bounds, self.lane_path = {}, {}, {}
        for i in range(n):
            d = (i - ego) * W
            ids, b = self.scene.chain(f"L{i}_", self.ref_offset_path(d), -back, length,
                                      breaks=breaks)
            self.lane_ids[i], self.bounds[i] = ids, b
        for j in range(oncoming):
            d = (n - ego + j) * W
            rp = self.ref.offset(lambda s, d=d: d, -back, length, step=0.5)
            rev = Path(rp.pts[::-1])
            self.scene.chain(f"O{j}_", rev, 0.0, rev.s_max)

    def ref_offset_path(self, d):
        # path whose arc length coordinate matches the reference's (for cutting)
        class _P:
            def __init__(s_, ref, d):
                s_.ref, s_.d = ref, d

            def sample(s_, a, b, step=1.0):
                n = max(2, int(math.ceil((b - a) / step)) + 1)
                ss = np.linspace(a, b, n)
                return s_.ref.at(ss) + s_.d * s_.ref.normal(ss)
        return _P(self.ref, d)

    def plan_path(self, lat=None, s_end=None):
        lat = lat or (lambda s: np.zeros_like(s))
        return self.ref.offset(lat, 0.0, s_end or self.length, step=0.25)

    def pose(self, s, d=0.0):
        p = self.ref.at(s)[0] + d * self.ref.normal(s)[0]
        return p, float(self.ref.heading(s)[0])

    def add_stop_line(self, s, lanes=None):
        lanes = range(self.n) if lanes is None else lanes
        for i in lanes:
            d = (i - self.ego) * W
            self.scene.add_stop_line(self.ref.at(s)[0] + d * self.ref.normal(s)[0],
                                     self.ref.normal(s)[0])


class Junction:
    """Four-way junction on a straight road. Approach lanes at lateral offsets
    ``approach`` = [(y, movements)], ego at y=0 heading +x, junction entry
    (stop line) at x=J, box width Wb. Oncoming lanes left of the approach
    lanes at y=y_on. Each approach lane's last piece has one connector per
    movement (left / straight / right / uturn), each followed by exit lanes."""

    def __init__(self, J, Wb=20.0, approach=((0.0, ("left", "straight", "right")),),
                 y_on=None, stop_line=True, back=40.0):
        self.J, self.Wb = J, Wb
        sc = self.scene = Scene()
        ymax = max(y for y, _ in approach)
        y_on = ymax + W if y_on is None else y_on
        self.y_on = y_on
        self.RL = Wb / 2 + 1.75
        self.RR = Wb / 2 - 1.75
        self.Ru = (y_on - 0.0) / 2
        Cx = J + Wb / 2
        self.paths = {}
        for ai, (y, mvs) in enumerate(approach):
            lp = Path(np.array([[-back, y], [J, y]]), s_origin=back)
            ids, _ = sc.chain(f"A{ai}_", lp, -back, J)
            for m in mvs:
                if m == "straight":
                    segs = [(Wb, 0.0)]
                elif m == "left":
                    segs = [(self.RL * math.pi / 2, 1 / self.RL)]
                elif m == "right":
                    segs = [(self.RR * math.pi / 2, -1 / self.RR)]
                elif m == "uturn":
                    Ru = (y_on - y) / 2
                    segs = [(Ru * math.pi, 1 / Ru)]
                L = segs[0][0]
                p = curv_path(segs + [(150, 0.0)], J, y, 0.0)
                cid = sc.add(f"C{ai}_{m}", p.sample(0.0, L, 1.0 if m != "uturn" else 0.5))
                sc.link(ids[-1], cid)
                if m != "uturn":
                    eids, _ = sc.chain(f"X{ai}_{m}_", p, L, L + 120)
                    sc.link(cid, eids[0])
                else:
                    self._uturn_conn = cid
                if y == 0.0:
                    self.paths[m] = join(np.c_[np.linspace(0, J, 200), np.zeros(200)], p.pts)
            if stop_line:
                sc.add_stop_line([J, y], [0.0, 1.0])
        # oncoming lanes: far side (before box) and near side (after box)
        on_far = Path(np.array([[J + Wb + 120, y_on], [J + Wb, y_on]]))
        fids, _ = sc.chain("O_far_", on_far, 0.0, on_far.s_max)
        on_near = Path(np.array([[J, y_on], [-back - 60, y_on]]))
        nids, _ = sc.chain("O_near_", on_near, 0.0, on_near.s_max)
        oc = sc.add("C_on_straight", np.c_[np.linspace(J + Wb, J, 21), np.full(21, y_on)])
        sc.link(fids[-1], oc); sc.link(oc, nids[0])
        if hasattr(self, "_uturn_conn"):
            sc.link(self._uturn_conn, nids[0])
        # cross street through lanes
        nb = Path(np.array([[Cx + 1.75, -130.0], [Cx + 1.75, 130.0]]))
        sb = Path(np.array([[Cx - 1.75, 130.0], [Cx - 1.75, -130.0]]))
        sc.chain("NB_", nb, 0.0, nb.s_max)
        sc.chain("SB_", sb, 0.0, sb.s_max)


def pocket_lc_path(J, RL, d, s0, L, turn=True):
    """ego lane change from y=0 into an adjacent lane at y=d, then (if turn)
    a left (d>0) or right (d<0) turn at x=J with radius RL."""
    straight = Path(np.array([[-1.0, 0.0], [J, 0.0]]), s_origin=1.0)
    lc = straight.offset(lat_change(d, s0, L), 0.0, J, step=0.25)
    if not turn:
        return join(lc.pts, np.c_[np.linspace(J, J + 200, 200), np.full(200, d)])
    k = 1 / RL if d > 0 else -1 / RL
    tp = curv_path([(RL * math.pi / 2, k), (150, 0.0)], J, d, 0.0)
    return join(lc.pts, tp.pts)


def _rigid(pts, p0, h0):
    """world -> frame with origin p0 and heading h0 along +x."""
    c, s = math.cos(-h0), math.sin(-h0)
    q = np.asarray(pts, float) - p0
    return np.c_[c * q[:, 0] - s * q[:, 1], s * q[:, 0] + c * q[:, 1]]


class Roundabout:
    """Single-lane roundabout built in a local frame where the entry arc
    starts at (0,0) heading +x: entry arc (right, radius re, angle alpha),
    CCW ring of radius R, exit arc (right, re, alpha). Exit k (1..4) leaves
    after ring angle beta_k = 2*alpha + (k-2)*90 deg, so the net heading
    change is -90/0/+90/180 deg (right / straight / left / U-turn).
    The ego starts at local arc length ``start`` (negative: on the approach,
    positive: already on the entry arc); everything is then expressed in the
    rig frame of that pose."""

    def __init__(self, start, R=14.0, re=12.0, alpha_deg=48.0, back=40.0):
        al = math.radians(alpha_deg)
        ent = re * al
        self.ent, self.R = ent, R
        self.betas = [2 * al + (k - 2) * math.pi / 2 for k in range(1, 5)]
        assert start <= ent + R * self.betas[0]
        B = back + max(0.0, -start) + 5.0
        self.B = B
        sc = self.scene = Scene()
        loc = {}
        for k, be in enumerate(self.betas, start=1):
            loc[k] = curv_path([(B, 0.0), (ent, -1 / re), (R * be, 1 / R), (ent, -1 / re), (150, 0.0)],
                               x0=-B, s_origin=B)
        p_e = loc[1].at(start)[0]
        h_e = float(loc[1].heading(start)[0]) if start > 0.3 else 0.0
        self.pose = (p_e, h_e)
        app = Path(np.array([[-B, 0.0], [0.0, 0.0]]), s_origin=B)
        aids, _ = sc.chain("RA_", app, -B + 5.0, 0.0)
        eid = sc.add("R_entry", loc[1].sample(0.0, ent, 1.0))
        sc.link(aids[-1], eid)
        ring = curv_path([(ent, -1 / re), (R * 2 * math.pi + 1, 1 / R)])
        cuts = [0.0] + [R * be for be in self.betas] + [R * 2 * math.pi]
        ring_ids = []
        for k in range(len(cuts) - 1):
            rid = sc.add(f"R_ring{k}", ring.sample(ent + cuts[k], ent + cuts[k + 1], 1.0))
            if ring_ids:
                sc.link(ring_ids[-1][1], rid)
            ring_ids.append((cuts[k + 1], rid))
        sc.link(ring_ids[-1][1], ring_ids[0][1])
        sc.link(eid, ring_ids[0][1])
        for k, be in enumerate(self.betas, start=1):
            p = loc[k]
            s_ex = ent + R * be
            xid = sc.add(f"R_exit{k}", p.sample(s_ex, s_ex + ent, 1.0))
            src = [rid for (c, rid) in ring_ids if abs(c - R * be) < 1e-6][0]
            sc.link(src, xid)
            oids, _ = sc.chain(f"R_out{k}_", p, s_ex + ent, s_ex + ent + 100)
            sc.link(xid, oids[0])
        for sp in sc.specs.values():
            sp["pts"] = _rigid(sp["pts"], p_e, h_e)
        self.paths = {}
        for k, p in loc.items():
            self.paths[k] = Path(_rigid(p.pts, p_e, h_e), s_origin=B + start)
        # distances (from the ego) of the diverge points and exit ends
        self.diverge = {k: ent + R * be - start for k, be in enumerate(self.betas, start=1)}
        self.exit_end = {k: 2 * ent + R * be - start for k, be in enumerate(self.betas, start=1)}


class Highway:
    """Straight or gently curved highway, lanes 0..n-1 (0 = rightmost), ego in
    lane ``ego``. Exits:
      kind='branch': at s=E a successor of the side lane bends away (clothoid
                      to radius Rx then arc).
      kind='decel':  deceleration lane beside the side lane from D0 to D1
                      (taper linked as successor when linked=True), then bends
                      away.
    side: 'right' (exit from lane 0) or 'left' (exit from lane n-1)."""

    def __init__(self, n, ego, kind="branch", E=60.0, D1=None, side="right",
                 kappa=0.0, Rx=250.0, linked=True, length=330.0, back=40.0):
        self.kind, self.E, self.D1, self.side = kind, E, D1, side
        self.Rx = Rx
        brk = [E] + ([D1] if D1 else []) + ([E - 40.0] if kind == "decel" and linked else [])
        self.road = Road(n, ego, kappa, back=back, length=length, breaks=brk)
        rd = self.road
        sc = self.scene = rd.scene
        sgn = -1 if side == "right" else 1
        src_lane = 0 if side == "right" else n - 1
        self.src_lane = src_lane
        d_src = (src_lane - ego) * W
        self.paths = {}
        if kind == "branch":
            p0, h0 = rd.pose(E, d_src)
            br = curv_path([(60, kappa, kappa + sgn / Rx), (250, kappa + sgn / Rx)], p0[0], p0[1], h0)
            ids, _ = sc.chain("XB_", br, 0.0, 200.0)
            sc.link(piece_ending_at(rd.lane_ids[src_lane], rd.bounds[src_lane], E), ids[0])
            self.branch = br
        elif kind == "decel":
            D0 = E
            d_dec = d_src + sgn * W
            dec = rd.ref.offset(lambda s: d_dec, D0, D1, step=0.5)
            ids, _ = sc.chain("XD_", dec, 0.0, dec.s_max)
            if linked:
                Lt = 40.0
                taper = rd.ref.offset(lambda s: d_src + sgn * W * smooth5((s - (D0 - Lt)) / Lt),
                                      D0 - Lt, D0, step=0.5)
                tid = sc.add("XT_", taper.pts)
                # link from the src piece that ends at or just before the taper start
                sc.link(piece_ending_at(rd.lane_ids[src_lane], rd.bounds[src_lane], D0 - Lt), tid)
                sc.link(tid, ids[0])
            p0, h0 = rd.pose(D1, d_dec)
            br = curv_path([(60, kappa, kappa + sgn / Rx), (250, kappa + sgn / Rx)], p0[0], p0[1], h0)
            bids, _ = sc.chain("XB_", br, 0.0, 200.0)
            sc.link(ids[-1], bids[0])
            self.branch = br
            self.d_dec = d_dec
        self.ego_d = 0.0

    def stay_path(self, lat=None):
        return self.road.plan_path(lat)

    def exit_path(self, lat=None, lc=None):
        """Ego path taking the exit. lat: lateral profile on the road before
        the exit point (must end at the source / decel lane offset)."""
        rd = self.road
        s_join = self.E if self.kind == "branch" else self.D1
        lat = lat or (lambda s: np.zeros_like(s))
        pre = rd.ref.offset(lat, 0.0, s_join, step=0.25)
        return join(pre.pts, self.branch.pts)


class Fork:
    """A road of n lanes (0 = rightmost, ego in lane ``ego``) that ends at
    s=F where lanes in ``left`` continue into a left branch and lanes in
    ``right`` into a right branch (a lane in both splits). Branch shape:
    clothoid over 40 m to radius Rb, then arc."""

    def __init__(self, n, ego, F, left=(0,), right=(0,), Rb=300.0, back=40.0):
        self.F = F
        sc = self.scene = Scene()
        self.paths = {}
        self.ego = ego
        for i in range(n):
            d = (i - ego) * W
            lp = Path(np.array([[-back, d], [F, d]]), s_origin=back)
            ids, _ = sc.chain(f"F{i}_", lp, -back, F)
            for side, lanes, sgn in (("L", left, 1), ("R", right, -1)):
                if i in lanes:
                    br = curv_path([(40, 0.0, sgn / Rb), (260, sgn / Rb)], F, d, 0.0)
                    bids, _ = sc.chain(f"B{side}{i}_", br, 0.0, 220.0)
                    sc.link(ids[-1], bids[0])
                    self.paths[(i, side)] = br

    def plan(self, key, lat=None):
        lat = lat or (lambda s: np.zeros_like(s))
        straight = Path(np.array([[-1.0, 0.0], [self.F, 0.0]]), s_origin=1.0)
        pre = straight.offset(lat, 0.0, self.F, step=0.25)
        return join(pre.pts, self.paths[key].pts)


class MedianUturn:
    """Divided road: ego lane y=0 (+x), oncoming lane at y=y_on (-x). A U-turn
    connector (semicircle radius y_on/2) leaves the ego lane at s=U."""

    def __init__(self, U, y_on=10.0, back=40.0):
        self.U, self.Ru = U, y_on / 2
        sc = self.scene = Scene()
        ego = Path(np.array([[-back, 0.0], [300.0, 0.0]]), s_origin=back)
        ids, b = sc.chain("E_", ego, -back, 300.0, breaks=(U,))
        on = Path(np.array([[300.0, y_on], [-back - 100, y_on]]))
        oid, ob = sc.chain("O_", on, 0.0, on.s_max, breaks=(300.0 - U,))
        uturn = curv_path([(U, 0.0), (self.Ru * math.pi, 1 / self.Ru), (200, 0.0)])
        self.path = uturn
        cid = sc.add("U_conn", uturn.sample(U, U + self.Ru * math.pi, 0.5))
        sc.link(piece_ending_at(ids, b, U), cid)
        sc.link(cid, piece_starting_at(oid, ob, 300.0 - U))


# --------------------------------------------------------------------------
# geometry summary (sanity checks, no monitor)
# --------------------------------------------------------------------------
def describe(traj, mp=None):
    xy = np.asarray(traj.xy_rig_m, float)
    d = np.diff(xy, axis=0)
    sp = np.hypot(*d.T) / DT
    moving = sp > 0.05
    if moving.any():
        last = np.nonzero(moving)[0][-1]
        dd = d[last]
        hd = math.degrees(math.atan2(dd[1], dd[0]))
    else:
        hd = 0.0
    dist = float(np.sum(np.hypot(*d.T)))
    acc = np.diff(sp) / DT
    out = (f"end=({xy[-1, 0]:.1f},{xy[-1, 1]:.1f}) hdg={hd:.0f}deg dist={dist:.1f}m "
           f"v0={sp[0]:.1f} vmin={sp.min():.1f} vend={sp[-1]:.1f} amax={np.abs(acc).max():.1f}")
    if mp is not None and mp.lanes:
        out += f" endlane={nearest_lane(mp, xy[-1], math.radians(hd))}"
    return out


def nearest_lane(mp, p, hd):
    best, bid = 1e9, None
    for ln in mp.lanes:
        c = np.asarray(ln.center, float)
        dd = np.hypot(*(c - p).T)
        i = int(np.argmin(dd))
        j = min(i + 1, len(c) - 1); k = max(i - 1, 0)
        t = c[j] - c[k]
        lh = math.atan2(t[1], t[0])
        dh = abs((lh - hd + math.pi) % (2 * math.pi) - math.pi)
        cost = dd[i] + (5.0 if dh > math.radians(45) else 0.0)
        if cost < best:
            best, bid = cost, ln.id
    return f"{bid}@{best:.1f}m"
