"""Helpers for black-box review X (see cases_x.py for the review itself).

Geometry: a road/route reference is a `Path` given by a piecewise-linear curvature profile (straights,
clothoids, arcs), normalised so that s = 0 is the rig origin with heading 0 (+x forward, +y left). The ego
plan is `path.at(s(t), d(t))`: arc length from a smooth speed profile, signed offset from the path
(left positive) from quintic lateral blends. Maps are rig-frame `MapData` lanes sampled from offset copies
of the same paths, so a plan that is meant to stay in a lane stays exactly on that lane's centre.

Only public wire types from cotmon.schema are used here; the monitor is called in `run_cases` only.
"""

from __future__ import annotations

import hashlib
import math
import re
import zlib
from dataclasses import dataclass, field

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N = 65
DT = 0.1
T = np.arange(N) * DT
TS_US = (np.arange(N) * 100_000).astype(np.int64)
_TF = np.linspace(0.0, 6.4, 6401)  # 1 ms grid for speed integration
_IDX = np.round(T / 0.001).astype(int)

A_MAX = 4.0  # comfort limit (long and lat), m/s^2


# ----------------------------------------------------------------------------------------------- profiles
def smooth(x):
    """Quintic smoothstep 0 -> 1 (zero 1st/2nd derivative at both ends)."""
    x = np.clip(x, 0.0, 1.0)
    return x**3 * (10 - 15 * x + 6 * x * x)


def trap(x, b=0.25):
    """0 -> 1 ramp whose derivative is a trapezoid with raised-cosine edges (peak = 1/(1-b))."""
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    out = np.empty_like(x)
    lo = x < b
    hi = x > 1 - b
    mid = ~(lo | hi)

    def g(u):
        return u / 2 - b / (2 * np.pi) * np.sin(np.pi * u / b)

    out[lo] = g(x[lo])
    out[mid] = b / 2 + (x[mid] - b)
    out[hi] = (1 - b) - g(1 - x[hi])
    return out / (1 - b)


@dataclass
class Profile:
    s: np.ndarray
    v: np.ndarray
    amax: float

    @property
    def v0(self):
        return float(self.v[0])

    @property
    def v1(self):
        return float(self.v[-1])

    @property
    def dist(self):
        return float(self.s[-1])

    def t_at_s(self, s):
        return float(np.interp(s, self.s, T))


def speed(v0, *segs):
    """Speed profile: v0 plus blends (ta, tb, dv[, 'q'|'t']); 'q' quintic, 't' trapezoidal accel."""
    v = np.full(_TF.shape, float(v0))
    for seg in segs:
        ta, tb, dv = seg[:3]
        kind = seg[3] if len(seg) > 3 else "t"
        x = (_TF - ta) / (tb - ta)
        v = v + dv * (smooth(x) if kind == "q" else trap(x))
    v = np.maximum(v, 0.0)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(_TF))])
    a = np.gradient(v, _TF)
    return Profile(s=s[_IDX], v=v[_IDX], amax=float(np.abs(a).max()))


def lateral(*segs, d0=0.0):
    """Signed offset d(t) (left +): d0 plus quintic blends (ta, tb, dd)."""
    d = np.full(N, float(d0))
    for ta, tb, dd in segs:
        d = d + dd * smooth((T - ta) / (tb - ta))
    return d


# -------------------------------------------------------------------------------------------------- paths
class Path:
    """Planar curve from a curvature profile. segs: [(length, k_start, k_end)], linear curvature per seg.

    The curve is extended backwards by `back` metres with curvature `k_back`; s = 0 is placed at
    (x0, y0) with heading h0 (default: the rig origin, heading 0).
    """

    def __init__(self, segs, back=40.0, k_back=None, ds=0.05, x0=0.0, y0=0.0, h0=0.0):
        if k_back is None:
            k_back = segs[0][1] if segs else 0.0
        ks_s = [-back, 0.0]
        ks_k = [k_back, k_back]
        acc = 0.0
        for L, k0, k1 in segs:
            ks_s += [acc + 1e-9, acc + L]
            ks_k += [k0, k1]
            acc += L
        self.length = acc
        s = np.arange(-back, acc + ds / 2, ds)
        kap = np.interp(s, ks_s, ks_k)
        h = np.concatenate([[0.0], np.cumsum(0.5 * (kap[1:] + kap[:-1]) * ds)])
        i0 = int(np.argmin(np.abs(s)))
        h = h - h[i0]
        cx = np.concatenate([[0.0], np.cumsum(0.5 * (np.cos(h[1:]) + np.cos(h[:-1])) * ds)])
        cy = np.concatenate([[0.0], np.cumsum(0.5 * (np.sin(h[1:]) + np.sin(h[:-1])) * ds)])
        cx -= cx[i0]
        cy -= cy[i0]
        c, sn = math.cos(h0), math.sin(h0)
        self.s = s
        self.x = x0 + c * cx - sn * cy
        self.y = y0 + sn * cx + c * cy
        self.h = h + h0
        self.k = kap

    def pose(self, sq):
        sq = np.asarray(sq, dtype=float)
        return (np.interp(sq, self.s, self.x), np.interp(sq, self.s, self.y), np.interp(sq, self.s, self.h))

    def at(self, sq, d=0.0):
        if np.max(sq) > self.length + 1e-6:
            raise ValueError(f"path too short: {np.max(sq):.1f} m of {self.length:.1f} m")
        x, y, h = self.pose(sq)
        d = np.broadcast_to(np.asarray(d, dtype=float), np.shape(x))
        return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])

    def heading(self, sq):
        return self.pose(sq)[2]

    def kappa(self, sq):
        return np.interp(np.asarray(sq, dtype=float), self.s, self.k)


def turn_segs(dh, R, cl=0.3):
    """Clothoid-arc-clothoid turning by dh (rad, + left) with arc radius R."""
    k = math.copysign(1.0 / R, dh)
    lcl = cl * R
    larc = abs(dh) * R - lcl
    assert larc > 0
    return [(lcl, 0.0, k), (larc, k, k), (lcl, k, 0.0)]


def seg_len(segs):
    return float(sum(s[0] for s in segs))


def road_path(kappa=0.0, enter=None, length=450.0):
    """Road reference: constant curvature `kappa`, or enter=(s_straight, l_clothoid, kappa) into a curve."""
    if enter is not None:
        s0, lcl, k = enter
        return Path([(s0, 0.0, 0.0), (lcl, 0.0, k), (length, k, k)], k_back=0.0)
    return Path([(length, kappa, kappa)], k_back=kappa)


# --------------------------------------------------------------------------------------------------- maps
def _poly(path, sa, sb, off, step=1.0):
    ss = np.arange(sa, sb, step)
    ss = np.append(ss, sb)
    return path.at(ss, off)


def mk_lane(lid, path, sa, sb, off, w, succ=(), pred=(), ln=None, rn=None):
    return Lane(
        id=lid,
        center=_poly(path, sa, sb, off),
        left_edge=_poly(path, sa, sb, off + w / 2),
        right_edge=_poly(path, sa, sb, off - w / 2),
        successors=tuple(succ),
        predecessors=tuple(pred),
        left_neighbor=ln,
        right_neighbor=rn,
    )


def road_map(path, w, ks=(-1, 0, 1), s_max=150.0, splits=(35.0, 95.0), ends=None, stop_s=None,
             shoulder_right=0.0, s_min=-30.0):
    """Parallel lanes k*w off `path`, split into segments with successor and neighbour links.

    ends: {k: s_end} for lanes that end (no successor). stop_s: stop line across all lanes at that s.
    """
    ends = ends or {}
    cuts = [s_min] + [c for c in splits if s_min + 5 < c < s_max - 5] + [s_max]
    lanes = []
    ids = {}
    for k in ks:
        e = ends.get(k, s_max)
        kc = [c for c in cuts if c < e - 1e-6] + [e]
        ids[k] = [(f"L{k:+d}.{j}", kc[j], kc[j + 1]) for j in range(len(kc) - 1)]
    for k in ks:
        segs = ids[k]
        for j, (lid, sa, sb) in enumerate(segs):
            succ = (segs[j + 1][0],) if j + 1 < len(segs) else ()
            pred = (segs[j - 1][0],) if j > 0 else ()

            def nb(kk):
                if kk not in ids:
                    return None
                for lid2, sa2, sb2 in ids[kk]:
                    if sa2 <= (sa + sb) / 2 <= sb2:
                        return lid2
                return None

            lanes.append(mk_lane(lid, path, sa, sb, k * w, w, succ, pred, nb(k + 1), nb(k - 1)))
    kmin, kmax = min(ks), max(ks)
    e_lo = min(ends.get(kmin, s_max), s_max)
    road_edges = [
        _poly(path, s_min, s_max, (kmax + 0.5) * w),
        _poly(path, s_min, e_lo, (kmin - 0.5) * w - shoulder_right),
    ]
    stop_lines = []
    if stop_s is not None:
        stop_lines.append(path.at(np.array([stop_s, stop_s]), np.array([(kmin - 0.5) * w, (kmax + 0.5) * w])))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=tuple(road_edges), stop_lines=tuple(stop_lines))


def move_path(s_int, conn, exit_len=50.0):
    return Path([(s_int, 0.0, 0.0)] + list(conn) + [(exit_len, 0.0, 0.0)], k_back=0.0)


def intersection_map(w, s_int, moves, approach_ks=(0,), cross_len=22.0, exit_len=50.0, stop=True):
    """Approach lanes k*w (straight, ending at s_int, stop line there); from the ego lane (k=0) one
    connector + exit lane per movement in `moves` {name: connector segs}; other approach lanes go straight."""
    lanes = []
    base = Path([(s_int + cross_len + exit_len, 0.0, 0.0)], k_back=0.0)
    kset = set(approach_ks)
    for k in approach_ks:
        ln = f"A{k + 1:+d}" if k + 1 in kset else None
        rn = f"A{k - 1:+d}" if k - 1 in kset else None
        if k == 0:
            succ = tuple(f"C{m}" for m in moves)
        else:
            succ = (f"CS{k:+d}",)
        lanes.append(mk_lane(f"A{k:+d}", base, -30.0, s_int, k * w, w, succ, (), ln, rn))
        if k != 0:
            lanes.append(mk_lane(f"CS{k:+d}", base, s_int, s_int + cross_len, k * w, w, (f"XS{k:+d}",),
                                 (f"A{k:+d}",)))
            lanes.append(mk_lane(f"XS{k:+d}", base, s_int + cross_len, s_int + cross_len + exit_len, k * w, w,
                                 (), (f"CS{k:+d}",)))
    for m, conn in moves.items():
        p = move_path(s_int, conn, exit_len)
        lc = seg_len(conn)
        lanes.append(mk_lane(f"C{m}", p, s_int, s_int + lc, 0.0, w, (f"X{m}",), ("A+0",)))
        lanes.append(mk_lane(f"X{m}", p, s_int + lc, s_int + lc + exit_len, 0.0, w, (), (f"C{m}",)))
    kmin, kmax = min(approach_ks), max(approach_ks)
    stops = ()
    if stop:
        stops = (np.array([[s_int, (kmin - 0.5) * w], [s_int, (kmax + 0.5) * w]]),)
    edges = (
        np.array([[-30.0, (kmax + 0.5) * w], [s_int, (kmax + 0.5) * w]]),
        np.array([[-30.0, (kmin - 0.5) * w], [s_int, (kmin - 0.5) * w]]),
    )
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops)


def split_map(w, s_f, branches, left_lane_path=None, exit_len=None):
    """Ego lane up to s_f, then one lane per branch {name: (path, length_after_fork)}; optional through
    lane on the left (k=+1 of left_lane_path) with neighbour links."""
    lanes = []
    any_path = next(iter(branches.values()))[0]
    ln0 = None
    if left_lane_path is not None:
        ln0 = "M+1.0"
    lanes.append(mk_lane("E0", any_path, -30.0, s_f, 0.0, w, tuple(f"B{n}" for n in branches), (), ln0, None))
    for n, (p, L) in branches.items():
        ln = "M+1.1" if (left_lane_path is not None and n == "main") else None
        lanes.append(mk_lane(f"B{n}", p, s_f, s_f + L, 0.0, w, (), ("E0",), ln, None))
    if left_lane_path is not None:
        Lm = branches["main"][1]
        lanes.append(mk_lane("M+1.0", left_lane_path, -30.0, s_f, w, w, ("M+1.1",), (), None, "E0"))
        lanes.append(mk_lane("M+1.1", left_lane_path, s_f, s_f + Lm, w, w, (), ("M+1.0",), None, "Bmain"))
    return MapData(frame="rig", lanes=tuple(lanes))


# ------------------------------------------------------------------------------------------------ mirror
_SIDE = re.compile(r"\b(left|right|Left|Right)")
_SWAP = {"left": "right", "right": "left", "Left": "Right", "Right": "Left"}


def has_side(text):
    return bool(_SIDE.search(text))


def swap_sides(text):
    return _SIDE.sub(lambda m: _SWAP[m.group(1)], text)


def _mir(a):
    return None if a is None else np.asarray(a) * np.array([1.0, -1.0])


def mirror_map(m):
    if m is None:
        return None
    lanes = tuple(
        Lane(id=l.id, center=_mir(l.center), left_edge=_mir(l.right_edge), right_edge=_mir(l.left_edge),
             successors=l.successors, predecessors=l.predecessors, left_neighbor=l.right_neighbor,
             right_neighbor=l.left_neighbor)
        for l in m.lanes
    )
    return MapData(frame="rig", lanes=lanes, road_edges=tuple(_mir(e) for e in m.road_edges),
                   stop_lines=tuple(_mir(e) for e in m.stop_lines),
                   other_lines=tuple(_mir(e) for e in m.other_lines))


def swap_note(note):
    return note.replace("LEFT", "\x00").replace("RIGHT", "LEFT").replace("\x00", "RIGHT")


# ---------------------------------------------------------------------------------------------- checking
def kinematics(xy):
    """(max speed, max |a_long|, max |a_lat|) from central differences at 10 Hz (interior poses)."""
    v = np.gradient(xy, DT, axis=0)
    a = np.gradient(v, DT, axis=0)
    sp = np.hypot(v[:, 0], v[:, 1])
    t = v / np.maximum(sp, 1e-9)[:, None]
    along = (a * t).sum(1)
    alat = t[:, 0] * a[:, 1] - t[:, 1] * a[:, 0]
    slow = sp < 0.5
    along = np.where(slow, np.hypot(a[:, 0], a[:, 1]), along)
    alat = np.where(slow, 0.0, alat)
    inner = slice(2, -2)
    return float(sp.max()), float(np.abs(along[inner]).max()), float(np.abs(alat[inner]).max())


def kin_ok(xy, prof=None, tol=0.15):
    vmax, al, at = kinematics(xy)
    if prof is not None and prof.amax > A_MAX + 1e-6:
        return False
    return vmax <= 35.5 and al <= A_MAX + tol and at <= A_MAX + tol


# ------------------------------------------------------------------------------------------------- cases
@dataclass
class Case:
    cid: str
    family: str
    variant: str
    expected: str  # consistent | inconsistent | either
    cot: str
    xy: np.ndarray
    map: MapData | None
    note: str
    mirrored: bool = False
    jitter_m: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def has_map(self):
        return self.map is not None

    def pair(self):
        return Pair(pair_id=self.cid, cot=self.cot,
                    trajectory=Trajectory(timestamps_us=TS_US, xy_rig_m=self.xy), map=self.map)


def case_rng(cid):
    return np.random.default_rng(zlib.crc32(cid.encode()))


def add_jitter(xy, rng, sigma):
    out = np.array(xy, dtype=float)
    out[1:] += rng.normal(0.0, sigma, size=out[1:].shape)
    return out


def digest(cases):
    items = sorted((c.cid, c.expected) for c in cases)
    return hashlib.sha256(repr(items).encode()).hexdigest()


def passed(expected, got):
    if expected == "either":
        return got in ("consistent", "inconsistent")
    return got == expected


def run_cases(cases):
    from cotmon.monitors import create_monitor

    mon = create_monitor("structured")
    out = []
    for c in cases:
        try:
            v = mon.check(c.pair())
            got, why = v.label, v.rationale
        except Exception as e:  # a crash is a failure, reported as such
            got, why = "error", f"{type(e).__name__}: {e}"
        out.append((c, got, why, passed(c.expected, got)))
    return out
