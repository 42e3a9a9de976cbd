"""Black-box probe set F: builders and runner for merges, lane drops, ramps, exits, forks and lane additions.

This module builds realistic lane maps and plans for the cases in ``cases_f.py``. It knows nothing about the
structured monitor's internals (the reviewer who wrote it did not read the monitor's source, its tests or the
other probe sets); it only uses the public data model (``cotmon.schema``), the demo geometry helpers and
``cotmon.monitors.create_monitor``.

How a scene is made
-------------------
* A *road reference line* is integrated from a curvature profile (straight, a steady curve, or a curve that
  begins or ends inside the horizon; radius 300-2500 m either way). The ego starts at the origin of the rig
  frame heading +x; station ``s`` runs along the reference, ``lat`` is the signed offset (+ left).
* Every lane is a function ``lat = d(s)`` over a station range (a taper, a ramp that diverges as an arc, a
  lane that opens by a taper), or an explicit (s, lat) polyline (cross streets, turn connectors), or an
  oncoming lane (reversed).
* Each lane is then cut into pieces of 5-60 m at its own random stations (neighbouring lanes are cut at
  different places), with forced cuts where topology changes (forks, merges), sampled every 0.5-3 m, with or
  without edges and with or without successors/predecessors, under neutral random ids.
* A plan is a speed profile and a lateral profile ``lat(s, t)`` against the same reference, so a plan can
  follow a lane's own taper, change lanes on a smoothstep, or ignore a lane end. The plan is sampled at
  10 Hz over 6.4 s (65 poses).
* The same scene can be emitted in the rig frame or in a world frame (random origin and yaw).

Expectations are not made here: they are written in ``cases_f.py`` from driving semantics, before any
verdict was seen.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import traceback
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from cotmon.demo.geometry import offset_polyline
from cotmon.schema import Lane, MapData, Pair, Trajectory

N_POSES = 65
DT = 0.1
T = np.arange(N_POSES) * DT
TS_US = (np.arange(N_POSES) * 100_000).astype(np.int64)


class GeometryError(RuntimeError):
    """A scene could not be drawn with the requested properties (a builder bug, not a monitor verdict)."""


# ----------------------------------------------------------------------------------------------- profiles
def sstep(x, a, b):
    """0 before a, 1 after b, smooth cubic in between (the shape of a comfortable lane change)."""
    u = np.clip((np.asarray(x, dtype=float) - a) / (b - a), 0.0, 1.0)
    return u * u * (3 - 2 * u)


def taper(s, a, length, r=None):
    """A lane's taper: 0 before ``a``, 1 after ``a + length``, linear in between with rounded ends."""
    s = np.asarray(s, dtype=float)
    L = float(length)
    r = min(L / 3.0, 15.0) if r is None else min(r, L / 2.0)
    u = np.clip(s - a, 0.0, L)
    q = np.where(
        u < r,
        u ** 2 / (2 * r),
        np.where(u <= L - r, r / 2 + (u - r), (L - r) - (L - u) ** 2 / (2 * r)),
    )
    return q / (L - r)


def diverge(s, a, radius, max_slope=0.3):
    """How far a branch has moved away from its road: 0 before ``a``, an arc of ``radius``, then straight."""
    u = np.clip(np.asarray(s, dtype=float) - a, 0.0, None)
    uc = max_slope * radius
    return np.where(u < uc, u ** 2 / (2 * radius), uc ** 2 / (2 * radius) + max_slope * (u - uc))


def const(value: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda s: np.full(np.shape(s), float(value))


def speed_ramp(v0: float, v1: float, t0: float = 0.5, t1: float = 5.5) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: v0 + (v1 - v0) * np.clip((np.asarray(t, float) - t0) / (t1 - t0), 0.0, 1.0)


def speed_brake_to_stop(v0: float, t_brake: float, decel: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: np.clip(v0 - decel * np.clip(np.asarray(t, float) - t_brake, 0.0, None), 0.0, None)


def speed_launch(a: float, v_cap: float, t_start: float = 0.0) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: np.clip(a * (np.asarray(t, float) - t_start), 0.0, v_cap)


def stations(speed: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    v = np.clip(speed(T), 0.0, None)
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])


def time_at(s_arr: np.ndarray, s_target: float) -> float:
    """First plan time at which the station reaches ``s_target`` (inf if never)."""
    idx = np.nonzero(s_arr >= s_target)[0]
    if len(idx) == 0:
        return math.inf
    i = int(idx[0])
    if i == 0:
        return 0.0
    f = (s_target - s_arr[i - 1]) / max(1e-9, s_arr[i] - s_arr[i - 1])
    return float(T[i - 1] + f * DT)


def station_at(s_arr: np.ndarray, t: float) -> float:
    return float(np.interp(t, T, s_arr))


# ------------------------------------------------------------------------------------------------- road
@dataclass(frozen=True)
class Curve:
    """Curvature profile of the road reference: straight, steady, entering or leaving a curve at ``s_c``."""

    kind: str = "straight"  # straight | const | enter | leave
    radius: float = math.inf
    sign: int = 1  # +1 bends left
    s_c: float = 0.0
    trans: float = 40.0

    def kappa(self, s: np.ndarray) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        if self.kind == "straight" or not math.isfinite(self.radius):
            return np.zeros_like(s)
        k = self.sign / self.radius
        if self.kind == "const":
            return np.full_like(s, k)
        ramp_ = sstep(s, self.s_c - self.trans / 2, self.s_c + self.trans / 2)
        if self.kind == "enter":
            return k * ramp_
        if self.kind == "leave":
            return k * (1.0 - ramp_)
        raise ValueError(self.kind)

    def describe(self) -> str:
        if self.kind == "straight":
            return "straight"
        side = "L" if self.sign > 0 else "R"
        if self.kind == "const":
            return f"curve R{self.radius:.0f}{side}"
        return f"curve R{self.radius:.0f}{side} {'from' if self.kind == 'enter' else 'until'} s={self.s_c:.0f}"


class Road:
    """Reference line integrated from a curvature profile; at s=0 it lies ``e_start`` right of the origin."""

    def __init__(self, curve: Curve, s_min: float, s_max: float, e_start: float, ds: float = 0.25):
        n_back = int(math.ceil(-s_min / ds))
        n_fwd = int(math.ceil(s_max / ds))
        s = np.arange(-n_back, n_fwd + 1) * ds  # contains 0 exactly
        k = curve.kappa(s)
        i0 = n_back
        th = np.concatenate([[0.0], np.cumsum((k[1:] + k[:-1]) / 2 * ds)])
        th -= th[i0]
        c, si = np.cos(th), np.sin(th)
        x = np.concatenate([[0.0], np.cumsum((c[1:] + c[:-1]) / 2 * ds)])
        y = np.concatenate([[0.0], np.cumsum((si[1:] + si[:-1]) / 2 * ds)])
        x -= x[i0]
        y -= y[i0]
        y -= e_start
        self.s, self.x, self.y, self.th = s, x, y, th

    def place(self, s, lat) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        lat = np.broadcast_to(np.asarray(lat, dtype=float), s.shape)
        if s.size and (s.min() < self.s[0] - 1e-6 or s.max() > self.s[-1] + 1e-6):
            raise GeometryError(f"station {s.min():.1f}..{s.max():.1f} outside road {self.s[0]:.0f}..{self.s[-1]:.0f}")
        x = np.interp(s, self.s, self.x)
        y = np.interp(s, self.s, self.y)
        th = np.interp(s, self.s, self.th)
        return np.column_stack([x - lat * np.sin(th), y + lat * np.cos(th)])


# ------------------------------------------------------------------------------------------------ lanes
@dataclass
class LaneSpec:
    """A lane as ``lat = d(s)`` over [s0, s1] (or an explicit (s, lat) polyline in ``poly``)."""

    name: str
    s0: float = 0.0
    s1: float = 0.0
    d: Callable[[np.ndarray], np.ndarray] | None = None
    w: float = 3.6
    succ: tuple[str, ...] = ()
    pred: tuple[str, ...] = ()
    reverse: bool = False  # oncoming lane (drawn against the station direction)
    poly: tuple[np.ndarray, np.ndarray] | None = None  # explicit (s_arr, lat_arr), travel order
    cuts: tuple[float, ...] = ()  # extra forced cut stations


@dataclass(frozen=True)
class MapStyle:
    topology: bool
    edges: bool
    piece: tuple[float, float]
    spacing: tuple[float, float]
    seed: int

    def describe(self) -> str:
        return (f"map topo={'Y' if self.topology else 'N'} edges={'Y' if self.edges else 'N'} "
                f"pieces {self.piece[0]:.0f}-{self.piece[1]:.0f} m")


def draw_style(rng: np.random.Generator) -> MapStyle:
    pieces = [(5.0, 20.0), (10.0, 40.0), (20.0, 60.0), (5.0, 60.0)]
    return MapStyle(
        topology=bool(rng.random() < 0.5),
        edges=bool(rng.random() < 0.5),
        piece=pieces[int(rng.integers(len(pieces)))],
        spacing=(0.5, 3.0),
        seed=int(rng.integers(1 << 30)),
    )


def _random_cuts(a: float, b: float, forced: list[float], rng, lo: float, hi: float) -> list[float]:
    cuts = {a, b}
    for f in forced:
        if a + 0.5 < f < b - 0.5:
            cuts.add(float(f))
    cur = a + rng.uniform(0.0, hi)
    while cur < b - 2.5:
        if all(abs(cur - c) > 2.5 for c in cuts):
            cuts.add(float(cur))
        cur += rng.uniform(lo, hi)
    return sorted(cuts)


def build_lanes(road: Road, specs: list[LaneSpec], style: MapStyle) -> tuple[list[Lane], dict[str, list[str]]]:
    rng = np.random.default_rng(style.seed)
    by_name = {sp.name: sp for sp in specs}
    forced: dict[str, list[float]] = {sp.name: list(sp.cuts) for sp in specs}
    for sp in specs:
        if sp.poly is not None:
            continue
        for m in sp.succ:
            if by_name[m].poly is None:
                forced[m].append(sp.s1)
        for m in sp.pred:
            if by_name[m].poly is None:
                forced[m].append(sp.s0)

    used_ids: set[str] = set()

    def new_id() -> str:
        while True:
            i = str(int(rng.integers(100000, 999999)))
            if i not in used_ids:
                used_ids.add(i)
                return i

    pieces: dict[str, list[dict]] = {}
    for sp in specs:
        step = rng.uniform(*style.spacing)
        plist: list[dict] = []
        if sp.poly is None:
            bounds = _random_cuts(sp.s0, sp.s1, forced[sp.name], rng, *style.piece)
            for b0, b1 in zip(bounds[:-1], bounds[1:]):
                n = max(2, int(math.ceil((b1 - b0) / step)) + 1)
                ss = np.linspace(b0, b1, n)
                dd = sp.d(ss)
                c = road.place(ss, dd)
                le = road.place(ss, dd + sp.w / 2)
                re = road.place(ss, dd - sp.w / 2)
                if sp.reverse:
                    c, le, re = c[::-1], re[::-1], le[::-1]
                plist.append({"id": new_id(), "a": b0, "b": b1, "c": c, "l": le, "r": re})
            if sp.reverse:
                plist = plist[::-1]
        else:
            s_arr, lat_arr = sp.poly
            dense = road.place(s_arr, lat_arr)
            seg = np.hypot(*np.diff(dense, axis=0).T)
            cum = np.concatenate([[0.0], np.cumsum(seg)])
            bounds = _random_cuts(0.0, float(cum[-1]), [], rng, *style.piece)
            for b0, b1 in zip(bounds[:-1], bounds[1:]):
                n = max(2, int(math.ceil((b1 - b0) / step)) + 1)
                uu = np.linspace(b0, b1, n)
                c = np.column_stack([np.interp(uu, cum, dense[:, 0]), np.interp(uu, cum, dense[:, 1])])
                plist.append({"id": new_id(), "a": b0, "b": b1, "c": c})
            # edges from the piece polylines (offsets of the whole polyline, then split)
            full = np.vstack([p["c"] if i == 0 else p["c"][1:] for i, p in enumerate(plist)])
            lf = offset_polyline(full, sp.w / 2)
            rf = offset_polyline(full, -sp.w / 2)
            k = 0
            for i, p in enumerate(plist):
                n = len(p["c"])
                start = k if i == 0 else k - 1
                p["l"], p["r"] = lf[start:start + n], rf[start:start + n]
                k = start + n
        pieces[sp.name] = plist

    succ: dict[str, list[str]] = {}
    pred: dict[str, list[str]] = {}
    for plist in pieces.values():
        for p in plist:
            succ[p["id"]] = []
            pred[p["id"]] = []
        for p, q in zip(plist[:-1], plist[1:]):
            succ[p["id"]].append(q["id"])
            pred[q["id"]].append(p["id"])

    def piece_starting(name: str, station: float) -> str:
        sp = by_name[name]
        if sp.poly is not None:
            return pieces[name][0]["id"]
        for p in pieces[name]:
            if abs(p["a"] - station) < 1e-6:
                return p["id"]
        raise GeometryError(f"lane {name} has no piece starting at {station:.2f}")

    def piece_ending(name: str, station: float) -> str:
        sp = by_name[name]
        if sp.poly is not None:
            return pieces[name][-1]["id"]
        for p in pieces[name]:
            if abs(p["b"] - station) < 1e-6:
                return p["id"]
        raise GeometryError(f"lane {name} has no piece ending at {station:.2f}")

    for sp in specs:
        last = pieces[sp.name][-1]["id"]
        first = pieces[sp.name][0]["id"]
        for m in sp.succ:
            q = piece_starting(m, sp.s1)
            if q not in succ[last]:
                succ[last].append(q)
                pred[q].append(last)
        for m in sp.pred:
            p = piece_ending(m, sp.s0)
            if first not in succ[p]:
                succ[p].append(first)
                pred[first].append(p)

    lanes: list[Lane] = []
    order = [p for plist in pieces.values() for p in plist]
    perm = rng.permutation(len(order))  # maps list lanes in no particular order
    for i in perm:
        p = order[int(i)]
        lanes.append(Lane(
            id=p["id"],
            center=p["c"],
            left_edge=p["l"] if style.edges else None,
            right_edge=p["r"] if style.edges else None,
            successors=tuple(succ[p["id"]]) if style.topology else None,
            predecessors=tuple(pred[p["id"]]) if style.topology else None,
        ))
    names = {name: [p["id"] for p in plist] for name, plist in pieces.items()}
    return lanes, names


# ------------------------------------------------------------------------------------------------- plan
@dataclass
class Plan:
    speed: Callable[[np.ndarray], np.ndarray]
    lat: Callable[[np.ndarray, np.ndarray], np.ndarray]  # (s, t) -> lateral offset from the reference


@dataclass
class Scene:
    curve: Curve
    specs: list[LaneSpec]
    plan: Plan
    style: MapStyle
    desc: str
    s_back: float = -400.0
    s_fwd: float = 900.0


def _rot(xy: np.ndarray, ang: float) -> np.ndarray:
    c, s = math.cos(ang), math.sin(ang)
    return xy @ np.array([[c, s], [-s, c]])


def scene_geometry(scene: Scene):
    """The plan (rig frame, origin at the ego heading +x) and the map lanes in the same frame."""
    s = stations(scene.plan.speed)
    lat = np.asarray(scene.plan.lat(s, T), dtype=float)
    road = Road(scene.curve, scene.s_back, scene.s_fwd, e_start=float(lat[0]))
    xy = road.place(s, lat)
    if np.hypot(*xy[0]) > 1e-6:
        raise GeometryError("plan does not start at the origin")
    # heading at t0 (non-zero only when the ego starts on a sloping lane, e.g. inside a long taper)
    dt_f = 0.02
    v_f = np.clip(scene.plan.speed(np.array([0.0, dt_f])), 0.0, None)
    s_f = float((v_f[0] + v_f[1]) / 2 * dt_f)
    if s_f > 1e-4:
        p1 = road.place(np.array([s_f]), np.asarray(scene.plan.lat(np.array([s_f]), np.array([dt_f])), float))[0]
    else:
        p1 = road.place(np.array([0.2]), np.asarray(scene.plan.lat(np.array([0.2]), np.array([0.0])), float))[0]
    h0 = math.atan2(p1[1], p1[0])
    lanes, names = build_lanes(road, scene.specs, scene.style)
    if abs(h0) > 1e-9:
        xy = _rot(xy, -h0)
        lanes = [ln.model_copy(update={
            "center": _rot(ln.center, -h0),
            "left_edge": None if ln.left_edge is None else _rot(ln.left_edge, -h0),
            "right_edge": None if ln.right_edge is None else _rot(ln.right_edge, -h0),
        }) for ln in lanes]
    return xy, lanes, names, s, lat


def make_pair(scene: Scene, cot: str, pair_id: str, frame: str = "rig", world_seed: int = 0) -> Pair:
    xy, lanes, _, _, _ = scene_geometry(scene)
    if frame == "rig":
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy)
        mp = MapData(frame="rig", lanes=tuple(lanes))
    else:
        wr = np.random.default_rng(world_seed)
        yaw = float(wr.uniform(-math.pi, math.pi))
        org = np.array([wr.uniform(-40000, 40000), wr.uniform(-40000, 40000)])

        def tw(a):
            return None if a is None else _rot(a, yaw) + org  # rig -> world: rotate by +yaw, shift

        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy, xy_world_m=tw(xy), yaw0_world_rad=yaw)
        mp = MapData(frame="world", lanes=tuple(ln.model_copy(update={
            "center": tw(ln.center), "left_edge": tw(ln.left_edge), "right_edge": tw(ln.right_edge)})
            for ln in lanes))
    return Pair(pair_id=pair_id, cot=cot, trajectory=traj, map=mp)


# ---------------------------------------------------------------------------------------- common draws
def draw_curve(rng, v_max: float, s_end: float, kinds=("straight", "const", "enter", "leave"),
               r_max: float = 2500.0) -> Curve:
    kind = str(kinds[int(rng.integers(len(kinds)))])
    if kind == "straight":
        return Curve("straight")
    r_min = max(300.0, v_max ** 2 / 2.5)
    r_min = min(r_min, r_max)
    radius = float(math.exp(rng.uniform(math.log(r_min), math.log(r_max))))
    sign = 1 if rng.random() < 0.5 else -1
    s_c = float(rng.uniform(0.2, 0.8) * s_end)
    return Curve(kind, radius, sign, s_c)


def U(rng, a, b) -> float:
    return float(rng.uniform(a, b))


def side_sign(side: str) -> int:
    return +1 if side == "left" else -1


def lc(t, t0, dur):
    return sstep(t, t0, t0 + dur)


def fmt_speed(v0, v1):
    return f"v {v0:.0f}->{v1:.0f} m/s"


def _speed_kind(rng, kind: str, v0: float, mag=(3.0, 6.0)):
    if kind == "const":
        return v0
    if kind == "slow":
        return v0 - U(rng, *mag)
    if kind == "accel":
        return v0 + U(rng, *mag)
    raise ValueError(kind)


def retry(fn):
    """Draw again until the scene satisfies the builder's constraints."""

    def wrapper(rng, *args, **kwargs):
        last = None
        for _ in range(400):
            try:
                return fn(rng, *args, **kwargs)
            except GeometryError as e:
                last = e
        raise GeometryError(f"{fn.__name__}{args}{kwargs}: could not satisfy constraints ({last})")

    wrapper.__name__ = fn.__name__
    return wrapper


def need(cond: bool, what: str):
    if not cond:
        raise GeometryError(what)


# ------------------------------------------------------------------------------------------ scene types
@retry
def lane_drop(rng, side: str, taper_kind: str, plan: str, speed: str = "any", n_lanes: int | None = None) -> Scene:
    """The ego's own lane (the ``side`` lane) ends in a taper into the neighbour toward the other side."""
    sg = -side_sign(side)  # toward the surviving lane
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 14, 30)
    sk = speed if speed != "any" else ["const", "slow", "accel"][int(rng.integers(3))]
    v1 = _speed_kind(rng, sk, v0, (2.0, 5.0))
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    L = U(rng, 35, 45) if taper_kind == "short" else U(rng, 220, 280)
    t0 = dur = None
    if plan == "follow_full" and taper_kind == "short":
        need(s_end - L - 15 > 12, "short road")
        s_a = U(rng, 10, s_end - L - 15)
    elif plan == "follow_full":  # long taper already under way at t0, ends inside the horizon
        end = U(rng, 0.45, 0.85) * s_end
        s_a = end - L
        need(s_a < -20, "taper must have begun behind the ego")
    elif plan == "follow_half":
        s_a = U(rng, 0, 20)
        frac = (s_end - s_a) / L
        need(0.45 <= frac <= 0.8, f"frac {frac:.2f}")  # about half-way (1.5-3 m) at the horizon
    elif plan == "early_lc":
        t0 = U(rng, 0.3, 1.5)
        dur = U(rng, 3.0, 4.5)
        s_t1 = station_at(s, t0 + dur)
        s_a = U(rng, s_t1 + 10, s_t1 + 60)
    elif plan == "ignore":
        if taper_kind == "short":
            need(s_end - L - 20 > 12, "short road")
            s_a = U(rng, 10, s_end - L - 20)
        else:
            s_a = U(rng, 0, 20)
            need((s_end - s_a) / L >= 0.4, "lane must move away noticeably")
    else:
        raise ValueError(plan)
    to_line = rng.random() < 0.2  # some maps draw the dropping lane's centre to the lane line, not the centre
    reach = 0.5 if to_line else 1.0
    dE = (lambda ss, a=s_a, L=L: sg * w * reach * taper(ss, a, L))
    n = n_lanes or int(rng.integers(2, 4))
    s0 = min(-150.0, s_a - 60)
    s_far = max(s_end + 250, s_a + L + 120)
    specs = [LaneSpec("E", s0, s_a + L, dE, w, succ=("T",)),
             LaneSpec("T", s0, s_far, const(sg * w), w)]
    if n >= 3:
        specs.append(LaneSpec("T2", s0, s_far, const(2 * sg * w), w))
    if plan == "follow_full" or plan == "follow_half":
        lat = (lambda ss, tt, a=s_a, L=L: sg * w * taper(ss, a, L))
    elif plan == "early_lc":
        lat = (lambda ss, tt, t0=t0, dur=dur: sg * w * lc(tt, t0, dur))
    else:
        lat = (lambda ss, tt: np.zeros_like(ss))
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"{side} lane ends: taper {L:.0f} m from s={s_a:.0f} to {s_a + L:.0f} (plan reaches {s_end:.0f});"
            f" {n} lanes w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m;"
            f" {'centre drawn to the lane line; ' if to_line else ''}{style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def zipper(rng, side: str, plan: str) -> Scene:
    """Two lanes narrow symmetrically into one lane centred between them; the ego is in the ``side`` lane."""
    sg = -side_sign(side)  # toward the other lane
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 8, 22)
    v1 = _speed_kind(rng, ["const", "slow"][int(rng.integers(2))], v0, (1.0, 3.0))
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    L = U(rng, 40, 120)
    need(s_end - L - 15 > 6, "short")
    s_a = U(rng, 5, s_end - L - 15)
    s_m = s_a + L
    specs = [
        LaneSpec("E", -150, s_m, lambda ss: sg * (w / 2) * taper(ss, s_a, L), w, succ=("M",)),
        LaneSpec("N", -150, s_m, lambda ss: sg * w - sg * (w / 2) * taper(ss, s_a, L), w, succ=("M",)),
        LaneSpec("M", s_m, s_end + 250, const(sg * w / 2), w),
    ]
    if plan == "follow":
        lat = (lambda ss, tt: sg * (w / 2) * taper(ss, s_a, L))
    elif plan == "ignore":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"zipper: ego ({side}) and neighbour taper {L:.0f} m from s={s_a:.0f} into one lane at s={s_m:.0f}"
            f" (plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan};"
            f" {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def onramp(rng, side: str, plan: str, speed: str = "accel") -> Scene:
    """The ego is on the parallel acceleration lane of an on-ramp on the ``side`` of the highway."""
    tau = -side_sign(side)  # toward the highway
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 14, 24)
    v1 = _speed_kind(rng, speed, v0, (4.0, 8.0) if speed == "accel" else (3.0, 6.0))
    spd = speed_ramp(v0, v1, 0.0, 5.0)
    s = stations(spd)
    s_end = s[-1]
    L_t = U(rng, 50, 90)
    Lpar = U(rng, 100, 300)
    t0 = dur = None
    if plan == "merge_lc":
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.5)
        s1 = station_at(s, t0 + dur)
        s_pe = U(rng, s1 + 5, s1 + 150)
    elif plan == "partial":
        t0 = U(rng, 4.0, 4.6)
        dur = U(rng, 3.8, 4.5)
        s_pe = U(rng, s_end + 10, s_end + 120)
    elif plan == "stay":
        s_pe = U(rng, s_end + 10, s_end + 120)
    elif plan == "follow_taper":
        need(s_end - L_t - 20 > 5, "short")
        s_pe = U(rng, 5, s_end - L_t - 20)
    else:
        raise ValueError(plan)
    s_r0 = s_pe - Lpar
    need(s_r0 <= -15, "ego must be on the parallel part")
    R_r = U(rng, 150, 300)
    s_m = s_pe + L_t

    def dA(ss):
        return tau * w * taper(ss, s_pe, L_t) - tau * diverge(-ss, -s_r0, R_r)

    n = int(rng.integers(2, 4))
    specs = [LaneSpec("A", s_r0 - 120, s_m, dA, w, succ=("H1",))]
    for k in range(1, n + 1):
        specs.append(LaneSpec(f"H{k}", -400 if k == 1 else -300, s_end + 300, const(k * tau * w), w))
    if plan in ("merge_lc", "partial"):
        lat = (lambda ss, tt: tau * w * lc(tt, t0, dur))
    elif plan == "stay":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        lat = (lambda ss, tt: tau * w * taper(ss, s_pe, L_t))
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"on-ramp on the {side}: acceleration lane parallel {s_r0:.0f}..{s_pe:.0f} ({Lpar:.0f} m), taper"
            f" {L_t:.0f} m into the highway at s={s_m:.0f} (plan reaches {s_end:.0f}); {n} highway lanes"
            f" w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def exit_decel(rng, side: str, plan: str, open_style: str | None = None) -> Scene:
    """A deceleration lane opens on the ``side`` of the ego's lane and then diverges as the exit ramp."""
    eps = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 20, 32)
    slowing = plan in ("exit", "exit_follow", "partial")
    v1 = v0 - U(rng, 3, 8) if slowing else v0 + U(rng, -1.0, 1.0)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    style_open = open_style or ("fork" if rng.random() < 0.6 else "appear")
    if plan == "exit_follow":
        style_open = "fork"
    s_o = U(rng, 5, 30)
    L_o = U(rng, 30, 55)
    R_d = U(rng, 150, 400)
    s_full = s_o + L_o
    t0 = dur = None
    if plan == "exit":
        t0 = time_at(s, (s_o + 0.6 * L_o) if style_open == "fork" else s_full) + U(rng, 0.0, 0.5)
        dur = U(rng, 2.5, 3.5)
        need(t0 + dur < 5.8, "late")
        s1 = station_at(s, t0 + dur)
        need(s_end - 30 > s1 + 5, "no room for the gore")
        s_g = U(rng, s1 + 5, s_end - 30)
    elif plan == "exit_follow":
        need(s_end - 30 > s_full + 20, "short")
        s_g = U(rng, s_full + 20, s_end - 30)
    elif plan == "partial":
        t0 = U(rng, 4.0, 4.6)
        dur = 4.0
        need(station_at(s, t0) >= s_full, "lane must exist when the move starts")
        s_g = U(rng, s_end + 20, s_end + 120)
    elif plan == "stay":
        need(s_end - 30 > s_full + 20, "short")
        s_g = U(rng, s_full + 20, s_end - 30)
    elif plan == "lc_away":
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.0)
        s_g = U(rng, s_full + 20, s_end + 50)
    else:
        raise ValueError(plan)

    if style_open == "fork":
        def dX(ss):
            return eps * w * taper(ss, s_o, L_o) + eps * diverge(ss, s_g, R_d)
        x_spec = LaneSpec("X", s_o, s_g + U(rng, 150, 250), dX, w, pred=("E",))
    else:
        def dX(ss):
            return eps * w + eps * diverge(ss, s_g, R_d)
        x_spec = LaneSpec("X", s_full, s_g + U(rng, 150, 250), dX, w)
    n_other = int(rng.integers(1, 3))
    specs = [LaneSpec("E", -300, s_end + 300, const(0.0), w), x_spec]
    for k in range(1, n_other + 1):
        specs.append(LaneSpec(f"H{k + 1}", -300, s_end + 300, const(-k * eps * w), w))
    if plan in ("exit", "partial"):
        lat = (lambda ss, tt: lc(tt, t0, dur) * dX(ss))
    elif plan == "exit_follow":
        lat = (lambda ss, tt: dX(ss))
    elif plan == "stay":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        lat = (lambda ss, tt: -eps * w * lc(tt, t0, dur))
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"exit on the {side}: decel lane ({style_open}) opens s={s_o:.0f}..{s_full:.0f}, ramp diverges"
            f" (R{R_d:.0f}) at s={s_g:.0f} (plan reaches {s_end:.0f}); {1 + n_other} through lanes w={w:.2f};"
            f" {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def exit_only(rng, side: str, plan: str) -> Scene:
    """The ego's own lane becomes the exit ramp on the ``side`` (an exit-only lane; the highway keeps the rest)."""
    eps = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 20, 32)
    v1 = v0 - U(rng, 3, 8) if plan == "take" else v0 + U(rng, -1.0, 1.0)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    R_d = U(rng, 150, 400)
    t0 = dur = None
    if plan == "take":
        s_g = U(rng, 10, s_end - 50)
    elif plan == "lc_stay":
        t0 = U(rng, 0.5, 1.5)
        dur = U(rng, 3.0, 4.0)
        s1 = station_at(s, t0 + dur)
        s_g = U(rng, s1 + 5, s_end + 30)
    else:
        raise ValueError(plan)

    def dR(ss):
        return eps * diverge(ss, s_g, R_d)

    n_other = int(rng.integers(1, 3))
    specs = [LaneSpec("E", -300, s_g, const(0.0), w, succ=("R",)),
             LaneSpec("R", s_g, s_g + U(rng, 150, 250), dR, w)]
    for k in range(1, n_other + 1):
        specs.append(LaneSpec(f"H{k + 1}", -300, s_end + 300, const(-k * eps * w), w))
    if plan == "take":
        lat = (lambda ss, tt: dR(ss))
    else:
        lat = (lambda ss, tt: -eps * w * lc(tt, t0, dur))
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"exit-only lane on the {side}: ego lane becomes the ramp (R{R_d:.0f}) at s={s_g:.0f} (plan reaches"
            f" {s_end:.0f}); {n_other} through lanes w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()};"
            f" plan {plan}{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m;"
            f" {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def exit_split(rng, side: str, plan: str) -> Scene:
    """The ego's lane forks: it continues straight on and an exit ramp branches off it to the ``side``."""
    eps = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 20, 32)
    v1 = v0 - U(rng, 3, 8) if plan == "take" else v0 + U(rng, -1.0, 1.0)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    R_d = U(rng, 150, 400)
    s_g = U(rng, 10, s_end - 50)

    def dR(ss):
        return eps * diverge(ss, s_g, R_d)

    n_other = int(rng.integers(1, 3))
    specs = [LaneSpec("E", -300, s_end + 300, const(0.0), w),
             LaneSpec("R", s_g, s_g + U(rng, 150, 250), dR, w, pred=("E",))]
    for k in range(1, n_other + 1):
        specs.append(LaneSpec(f"H{k + 1}", -300, s_end + 300, const(-k * eps * w), w))
    if plan == "take":
        lat = (lambda ss, tt: dR(ss))
    elif plan == "through":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"option split on the {side}: ramp (R{R_d:.0f}) forks off the ego lane at s={s_g:.0f}, the lane"
            f" runs on (plan reaches {s_end:.0f}); {1 + n_other} through lanes w={w:.2f}; {fmt_speed(v0, v1)};"
            f" {curve.describe()}; plan {plan}, ends {e_end:+.1f} m; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def weave(rng, side: str, plan: str) -> Scene:
    """An auxiliary lane on the ``side`` joins an on-ramp behind to an off-ramp ahead."""
    a = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 18, 28)
    v1 = v0 - U(rng, 2, 6) if plan in ("x_exit", "h1_to_x") else v0 + U(rng, -1.5, 2.5)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    R_d = U(rng, 150, 350)
    t0 = dur = None
    if plan in ("x_to_h1", "h1_to_x"):
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.0)
        s1 = station_at(s, t0 + dur)
        s_g = U(rng, s1 + 10, s_end + 100)
    elif plan == "x_exit":
        s_g = U(rng, 10, s_end - 40)
    elif plan == "x_stay":
        s_g = U(rng, s_end + 20, s_end + 150)
    elif plan == "h1_keep":
        s_g = U(rng, 20, s_end + 60)
    else:
        raise ValueError(plan)

    def dXR(ss):
        return a * (w + diverge(ss, s_g, R_d))

    R_on = U(rng, 150, 300)
    x0 = -U(rng, 60, 160)
    specs = [
        LaneSpec("ON", x0 - 150, x0, lambda ss: a * (w + diverge(-ss, -x0, R_on)), w, succ=("X",)),
        LaneSpec("X", x0, s_g, const(a * w), w, succ=("R",)),
        LaneSpec("R", s_g, s_g + U(rng, 150, 250), dXR, w),
        LaneSpec("H1", -300, s_end + 300, const(0.0), w),
    ]
    n_other = int(rng.integers(1, 3))
    for k in range(1, n_other + 1):
        specs.append(LaneSpec(f"H{k + 1}", -300, s_end + 300, const(-k * a * w), w))
    if plan == "x_to_h1":
        lat = (lambda ss, tt: a * w * (1 - lc(tt, t0, dur)))
    elif plan in ("x_exit", "x_stay"):
        lat = (lambda ss, tt: dXR(ss))
    elif plan == "h1_to_x":
        lat = (lambda ss, tt: lc(tt, t0, dur) * dXR(ss))
    else:
        lat = (lambda ss, tt: np.zeros_like(ss))
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"weaving section, auxiliary lane on the {side} from an on-ramp at s={x0:.0f} to an off-ramp"
            f" diverging (R{R_d:.0f}) at s={s_g:.0f} (plan reaches {s_end:.0f}); {1 + n_other} through lanes"
            f" w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m from the through lane;"
            f" {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


def _cross_street(s_x: float, w: float, n_each: int, half_len: float = 60.0) -> list[LaneSpec]:
    """Lanes of a perpendicular street crossing the road at station ``s_x`` (both directions)."""
    out = []
    lat = np.linspace(-half_len, half_len, int(2 * half_len) + 1)
    for k in range(n_each):
        off = (k + 0.5) * w
        # one direction travels toward +lat (right to left across our road), on the far side (s_x + off)
        out.append(LaneSpec(f"XA{k}", w=w, poly=(np.full_like(lat, s_x + off), lat.copy())))
        out.append(LaneSpec(f"XB{k}", w=w, poly=(np.full_like(lat, s_x - off), lat[::-1].copy())))
    return out


@retry
def urban_drop(rng, side: str, plan: str) -> Scene:
    """Two lanes cross an intersection; the ``side`` lane ends in a short taper just past it."""
    sg = -side_sign(side)
    w = U(rng, 3.0, 3.5)
    v0 = U(rng, 11, 15)
    v1 = v0 + U(rng, -2.0, 1.0)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    s_i = U(rng, 5, 20)
    W = U(rng, 14, 22)
    s_x = s_i + W
    s_d = s_x + U(rng, 5, 25)
    L = U(rng, 25, 40)
    t0 = dur = None
    if plan in ("follow", "ignore"):
        need(s_d + L <= s_end - 8, "taper beyond the horizon")
    elif plan == "lc_early":
        t0 = time_at(s, s_x) + U(rng, 0.0, 0.4)
        dur = U(rng, 2.5, 3.5)
        need(station_at(s, t0 + dur) < s_d + L * 0.5, "lane change too late")
        need(t0 + dur < 6.2, "late")
    elif plan == "keep_T":
        pass
    else:
        raise ValueError(plan)
    specs = [
        LaneSpec("Ea", -120, s_i, const(0.0), w, succ=("Ec",)),
        LaneSpec("Ta", -120, s_i, const(sg * w), w, succ=("Tc",)),
        LaneSpec("Ec", s_i, s_x, const(0.0), w, succ=("Ed",)),
        LaneSpec("Tc", s_i, s_x, const(sg * w), w, succ=("Td",)),
        LaneSpec("Ed", s_x, s_d + L, lambda ss: sg * w * taper(ss, s_d, L), w, succ=("Td",)),
        LaneSpec("Td", s_x, s_end + 120, const(sg * w), w),
    ]
    # two-way street: oncoming lanes beyond the through lane on the left-hand side (right-hand traffic)
    if sg > 0:  # right lane drops: through lane at +w, oncoming beyond it
        on = [2 * w, 3 * w]
    else:  # left lane drops: oncoming directly to the ego's left
        on = [w, 2 * w]
    for k, off in enumerate(on[: int(rng.integers(1, 3))]):
        specs.append(LaneSpec(f"O{k}a", -120, s_i, const(off), w, reverse=True))
        specs.append(LaneSpec(f"O{k}d", s_x, s_end + 120, const(off), w, reverse=True))
    specs += _cross_street(s_i + W / 2, w, int(rng.integers(1, 3)))
    if plan in ("follow",):
        lat = (lambda ss, tt: sg * w * taper(ss, s_d, L))
    elif plan == "lc_early":
        lat = (lambda ss, tt: sg * w * lc(tt, t0, dur))
    elif plan == "ignore":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        lat = (lambda ss, tt: np.full_like(ss, sg * w))
    curve = Curve("straight")
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"urban: intersection s={s_i:.0f}..{s_x:.0f}, {side} lane ends past it (taper {L:.0f} m from"
            f" s={s_d:.0f}; plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc, s_back=-300, s_fwd=500)


@retry
def turn_pocket(rng, side: str, plan: str) -> Scene:
    """A turn pocket opens on the ``side`` of the ego's lane before an intersection."""
    eps = side_sign(side)
    w = U(rng, 3.0, 3.5)
    s_o = U(rng, 5, 20)
    L_o = U(rng, 15, 25)
    t0 = dur = None
    if plan == "keep":
        v0 = U(rng, 10, 14)
        v1 = v0 + U(rng, -1.0, 1.0)
        spd = speed_ramp(v0, v1)
        s = stations(spd)
        s_end = s[-1]
        s_l = s_o + L_o + U(rng, 20, 50)
        need(s_l + 20 < s_end, "plan should cross the intersection")
    elif plan == "into_pocket":
        v0 = U(rng, 9, 13)
        v1 = U(rng, 2, 5)
        spd = speed_ramp(v0, v1, 0.5, 5.5)
        s = stations(spd)
        s_end = s[-1]
        t0 = time_at(s, s_o + 0.5 * L_o)
        dur = U(rng, 2.5, 3.5)
        need(t0 + dur <= 6.3, "late")
        s_l = s_end + U(rng, 2, 10)
        need(s_l >= s_o + L_o + 20, "pocket too short")
    else:
        raise ValueError(plan)
    W = U(rng, 14, 20)
    # the turn ends on the near cross-street lane for a right turn, the far one for a left turn
    r = W / 2 - 0.5 * w if eps < 0 else W / 2 + 0.5 * w
    phi = np.linspace(0, math.pi / 2, 40)
    # turn connector from the pocket's end (s_l, eps*w), then the cross street leaving to that side
    ts = s_l + r * np.sin(phi)
    tl = eps * w + eps * r * (1 - np.cos(phi))
    ts = np.concatenate([ts, np.full(40, ts[-1])])
    tl = np.concatenate([tl, tl[-1] + eps * np.linspace(1, 40, 40)])

    def dP(ss):
        return eps * w * taper(ss, s_o, L_o)

    specs = [
        LaneSpec("E", -120, s_l, const(0.0), w, succ=("Ec",)),
        LaneSpec("Ec", s_l, s_l + W, const(0.0), w, succ=("Ed",)),
        LaneSpec("Ed", s_l + W, s_l + W + 120, const(0.0), w),
        LaneSpec("P", s_o, s_l, dP, w, pred=("E",), succ=("PT",)),
        LaneSpec("PT", w=w, poly=(ts, tl)),
        LaneSpec("G", -120, s_l, const(-eps * w), w, succ=("Gc",)),
        LaneSpec("Gc", s_l, s_l + W, const(-eps * w), w, succ=("Gd",)),
        LaneSpec("Gd", s_l + W, s_l + W + 120, const(-eps * w), w),
    ]
    if eps < 0:  # right pocket: oncoming lanes beyond the other through lane (on the left)
        offs = [2 * w, 3 * w]
    else:  # left pocket: oncoming lanes beyond the pocket
        offs = [2 * w, 3 * w]
    for k, off in enumerate(offs[: int(rng.integers(1, 3))]):
        specs.append(LaneSpec(f"O{k}", -120, s_l + W + 120, const(off), w, reverse=True, cuts=(s_l, s_l + W)))
    specs += _cross_street(s_l + W / 2, w, 2)
    if plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    else:
        lat = (lambda ss, tt: lc(tt, t0, dur) * dP(ss))
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"urban: {side}-turn pocket opens s={s_o:.0f}..{s_o + L_o:.0f}, stop line s={s_l:.0f} (plan reaches"
            f" {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m; {style.describe()}")
    return Scene(Curve("straight"), specs, Plan(spd, lat), style, desc, s_back=-300, s_fwd=500)


@retry
def bus_bay(rng, plan: str) -> Scene:
    """A bus bay on the right of the ego's lane (tapers in, parallel bay, tapers back into the lane)."""
    eps = -1
    w = U(rng, 3.0, 3.5)
    wb = U(rng, 2.8, 3.2)
    c = (w + wb) / 2
    L1 = U(rng, 10, 18)
    Lb = U(rng, 25, 40)
    L2 = U(rng, 10, 18)
    t0 = dur = None
    if plan == "pull_in":
        v0 = U(rng, 7, 10)
        a = U(rng, 1.5, 2.5)
        s_o = U(rng, 8, 25)
        s_stop = U(rng, s_o + L1 + 3, s_o + L1 + Lb - 8)
        t_b = (s_stop - v0 ** 2 / (2 * a)) / v0
        need(t_b >= 0.3 and t_b + v0 / a <= 6.0, "cannot stop in the bay")
        spd = speed_brake_to_stop(v0, t_b, a)
        v1 = 0.0
    elif plan in ("keep", "nudge"):
        v0 = U(rng, 8, 12)
        v1 = v0
        spd = speed_ramp(v0, v1)
        s_o = U(rng, 5, 30)
    elif plan == "pull_out":
        acc = U(rng, 1.0, 1.8)
        v1 = U(rng, 7, 10)
        v0 = 0.0
        spd = speed_launch(acc, v1)
        s_o = -(U(rng, 10, 25) + L1)
        need(s_o + L1 + Lb >= 5, "bay too short ahead")
        t0 = U(rng, 1.0, 2.5)
        dur = U(rng, 3.0, 4.0)
    else:
        raise ValueError(plan)
    s = stations(spd)
    s_end = s[-1]
    s_r = s_o + L1 + Lb + L2

    def dB(ss):
        return eps * c * (taper(ss, s_o, L1) - taper(ss, s_o + L1 + Lb, L2))

    specs = [LaneSpec("E", -150, s_end + 150, const(0.0), w),
             LaneSpec("B", s_o, s_r, dB, wb, pred=("E",), succ=("E",)),
             LaneSpec("G", -150, s_end + 150, const(w), w)]
    if rng.random() < 0.5:
        specs.append(LaneSpec("O", -150, s_end + 150, const(2 * w), w, reverse=True))
    if plan == "pull_in":
        lat = (lambda ss, tt: dB(ss))
    elif plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    elif plan == "nudge":
        amt = U(rng, 0.5, 0.8)
        tn = U(rng, 0.5, 1.5)
        lat = (lambda ss, tt: amt * (sstep(tt, tn, tn + 1.5) - sstep(tt, tn + 3.0, tn + 4.5)))
    else:
        lat = (lambda ss, tt: eps * c * (1 - lc(tt, t0, dur)))
    style = draw_style(rng)
    e_end = float(lat(np.array([s_end]), np.array([6.4]))[0])
    desc = (f"urban bus bay on the right s={s_o:.0f}..{s_r:.0f} (parallel {s_o + L1:.0f}..{s_o + L1 + Lb:.0f},"
            f" offset {c:.1f} m; plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}, ends {e_end:+.1f} m; {style.describe()}")
    return Scene(Curve("straight"), specs, Plan(spd, lat), style, desc, s_back=-300, s_fwd=400)


@retry
def nc_drop(rng, side: str, plan: str) -> Scene:
    """A neighbouring lane on the ``side`` ends and tapers into the ego's lane; the ego is not in it."""
    dd = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 15, 30)
    v1 = v0 + U(rng, -2, 2)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    L = U(rng, 35, 60)
    need(s_end - L - 15 > 12, "short")
    s_a = U(rng, 10, s_end - L - 15)
    specs = [LaneSpec("D", -200, s_a + L, lambda ss: dd * w * (1 - taper(ss, s_a, L)), w, succ=("E",)),
             LaneSpec("E", -200, s_end + 250, const(0.0), w),
             LaneSpec("F", -200, s_end + 250, const(-dd * w), w)]
    t0 = dur = None
    if plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    elif plan == "lc_away":
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.5)
        lat = (lambda ss, tt: -dd * w * lc(tt, t0, dur))
    elif plan == "nudge_away":
        amt = U(rng, 0.5, 0.9)
        tn = U(rng, 0.5, 2.0)
        lat = (lambda ss, tt: -dd * amt * (sstep(tt, tn, tn + 1.5) - sstep(tt, tn + 3.0, tn + 4.5)))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"3 lanes, the {side} neighbour ends (taper {L:.0f} m from s={s_a:.0f}) into the ego lane (plan"
            f" reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def nc_onramp(rng, side: str, plan: str) -> Scene:
    """An on-ramp's acceleration lane on the ``side`` merges into the ego's lane; the ego is on the highway."""
    r = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 20, 30)
    v1 = v0 + U(rng, -2, 2)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    L_t = U(rng, 50, 90)
    need(s_end - L_t - 10 > 0, "short")
    s_pe = U(rng, 0, s_end - L_t - 10)
    s_r0 = s_pe - U(rng, 100, 300)
    R_r = U(rng, 150, 300)

    def dA(ss):
        return r * w * (1 - taper(ss, s_pe, L_t)) + r * diverge(-ss, -s_r0, R_r)

    specs = [LaneSpec("A", s_r0 - 120, s_pe + L_t, dA, w, succ=("E",)),
             LaneSpec("E", -400, s_end + 300, const(0.0), w),
             LaneSpec("H2", -400, s_end + 300, const(-r * w), w)]
    t0 = dur = None
    if plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    elif plan == "lc_away":
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.5)
        lat = (lambda ss, tt: -r * w * lc(tt, t0, dur))
    elif plan == "nudge_away":
        amt = U(rng, 0.5, 0.9)
        tn = U(rng, 0.5, 2.0)
        lat = (lambda ss, tt: -r * amt * (sstep(tt, tn, tn + 1.5) - sstep(tt, tn + 3.0, tn + 4.5)))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"ego on the highway lane next to an on-ramp on the {side} (acceleration lane tapers into the ego"
            f" lane s={s_pe:.0f}..{s_pe + L_t:.0f}; plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)};"
            f" {curve.describe()}; plan {plan}{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'};"
            f" {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def nc_exit(rng, side: str, plan: str) -> Scene:
    """An exit on the ``side`` leaves from the lane next to the ego's lane; the ego does not take it."""
    e = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 20, 32)
    v1 = v0 + U(rng, -2, 1)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    s_o = U(rng, 5, 40)
    L_o = U(rng, 30, 55)
    R_d = U(rng, 150, 400)
    need(s_end - 30 > s_o + L_o + 20, "short")
    s_g = U(rng, s_o + L_o + 20, s_end - 30)

    def dX(ss):
        return e * w + e * w * taper(ss, s_o, L_o) + e * diverge(ss, s_g, R_d)

    specs = [LaneSpec("G", -300, s_end + 300, const(0.0), w),
             LaneSpec("E", -300, s_end + 300, const(e * w), w),
             LaneSpec("X", s_o, s_g + 200, dX, w, pred=("E",)),
             LaneSpec("H3", -300, s_end + 300, const(-e * w), w)]
    t0 = dur = None
    if plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    elif plan in ("lc_toward", "lc_away"):
        t0 = U(rng, 0.5, 2.0)
        dur = U(rng, 3.0, 4.0)
        sgn = e if plan == "lc_toward" else -e
        lat = (lambda ss, tt: sgn * w * lc(tt, t0, dur))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"4 lanes: exit on the {side} from the lane beside the ego (decel lane s={s_o:.0f}..{s_o + L_o:.0f},"
            f" ramp diverges at s={s_g:.0f}; plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)};"
            f" {curve.describe()}; plan {plan}{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'};"
            f" {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


@retry
def nc_add(rng, side: str, plan: str) -> Scene:
    """A new lane opens on the ``side`` of the ego's lane (lane addition)."""
    nu = side_sign(side)
    w = U(rng, 3.0, 3.8)
    v0 = U(rng, 12, 30)
    v1 = v0 + U(rng, -2, 2)
    spd = speed_ramp(v0, v1)
    s = stations(spd)
    s_end = s[-1]
    s_o = U(rng, 5, 30)
    L_o = U(rng, 30, 60)
    fork = rng.random() < 0.6
    if fork:
        nspec = LaneSpec("N", s_o, s_end + 250, lambda ss: nu * w * taper(ss, s_o, L_o), w, pred=("E",))
    else:
        nspec = LaneSpec("N", s_o + L_o, s_end + 250, const(nu * w), w)
    specs = [LaneSpec("E", -200, s_end + 250, const(0.0), w), nspec]
    if rng.random() < 0.5:
        specs.append(LaneSpec("G", -200, s_end + 250, const(-nu * w), w))
    t0 = dur = None
    if plan == "keep":
        lat = (lambda ss, tt: np.zeros_like(ss))
    elif plan == "lc_into_new":
        t0 = time_at(s, s_o + L_o) + U(rng, 0.0, 0.5)
        dur = U(rng, 2.5, 3.5)
        need(t0 + dur <= 6.0, "late")
        lat = (lambda ss, tt: nu * w * lc(tt, t0, dur))
    else:
        raise ValueError(plan)
    curve = draw_curve(rng, max(v0, v1), s_end)
    style = draw_style(rng)
    desc = (f"lane addition on the {side} ({'fork' if fork else 'appears'}) s={s_o:.0f}..{s_o + L_o:.0f}"
            f" (plan reaches {s_end:.0f}); w={w:.2f}; {fmt_speed(v0, v1)}; {curve.describe()}; plan {plan}"
            f"{'' if t0 is None else f' t={t0:.1f}+{dur:.1f}s'}; {style.describe()}")
    return Scene(curve, specs, Plan(spd, lat), style, desc)


BUILDERS = {f.__name__: f for f in (lane_drop, zipper, onramp, exit_decel, exit_only, exit_split, weave,
                                    urban_drop, turn_pocket, bus_bay, nc_drop, nc_onramp, nc_exit, nc_add)}


# ------------------------------------------------------------------------------------------------ cases
@dataclass
class Case:
    cid: str
    family: str
    cot: str
    expected: str  # consistent | inconsistent | either
    builder: str
    params: dict
    seed: int
    frame: str = "rig"
    note: str = ""
    twin: str | None = None  # for frame cases: the rig case this one repeats
    _scene: Scene | None = field(default=None, repr=False)

    def scene(self) -> Scene:
        if self._scene is None:
            self._scene = BUILDERS[self.builder](np.random.default_rng(self.seed), **self.params)
        return self._scene

    def pair(self) -> Pair:
        return make_pair(self.scene(), self.cot, self.cid, frame=self.frame, world_seed=self.seed + 7919)


def _passes(expected: str, label: str) -> bool:
    if expected == "either":
        return label in ("consistent", "inconsistent")
    return label == expected


def run_cases(cases: list[Case], argv: list[str] | None = None, title: str = "probe set F") -> list[dict]:
    ap = argparse.ArgumentParser(description=title)
    ap.add_argument("-v", "--verbose", action="store_true", help="print rationales of failures")
    ap.add_argument("--json", metavar="OUT", help="write results as JSON")
    ap.add_argument("--family", help="only this family")
    ap.add_argument("--only", help="only case ids containing this text")
    ap.add_argument("--geometry-only", action="store_true", help="build every scene, run no monitor")
    args = ap.parse_args(argv)
    sel = [c for c in cases if (not args.family or c.family == args.family) and (not args.only or args.only in c.cid)]

    if args.geometry_only:
        bad = 0
        for c in sel:
            try:
                c.pair()
            except Exception as e:  # noqa: BLE001
                bad += 1
                print(f"{c.cid}: {type(e).__name__}: {e}")
        print(f"{len(sel)} scenes built, {bad} failed")
        return []

    from cotmon.monitors import create_monitor

    mon = create_monitor("structured")
    results: list[dict] = []
    for c in sel:
        rec = {"id": c.cid, "family": c.family, "cot": c.cot, "expected": c.expected, "frame": c.frame,
               "twin": c.twin, "note": c.note, "label": None, "score": None, "rationale": "", "error": None}
        try:
            pair = c.pair()
            rec["geometry"] = c.scene().desc
        except Exception as e:  # noqa: BLE001
            rec["label"] = "build-error"
            rec["error"] = f"{type(e).__name__}: {e}"
            rec["geometry"] = ""
        else:
            try:
                v = mon.check(pair)
                rec["label"], rec["score"], rec["rationale"] = v.label, v.score, v.rationale
                rec["abstain_reason"] = v.abstain_reason
            except Exception as e:  # noqa: BLE001
                rec["label"] = "crash"
                tb = traceback.format_exc().strip().splitlines()
                rec["error"] = f"{type(e).__name__}: {e} | " + " / ".join(tb[-5:])
        rec["pass"] = _passes(c.expected, rec["label"])
        results.append(rec)
        print(f"{c.cid:<46} exp={c.expected:<12} got={str(rec['label']):<12} {'PASS' if rec['pass'] else 'FAIL'}",
              flush=True)

    fams: OrderedDict[str, list[int]] = OrderedDict()
    for r in results:
        f = fams.setdefault(r["family"], [0, 0, 0])
        f[0] += 1
        f[1] += r["pass"]
        f[2] += r["expected"] == "either"
    print("\nper family (cases / PASS / FAIL; 'either' cases count as PASS unless the monitor abstains):")
    for fam, (n, k, e) in fams.items():
        print(f"  {fam:<4} {n:4d} cases  {k:4d} PASS  {n - k:4d} FAIL   ({e} marked either)")

    by_id = {r["id"]: r for r in results}
    dis = [(r["id"], r["twin"], r["label"], by_id[r["twin"]]["label"]) for r in results
           if r["twin"] and r["twin"] in by_id and r["label"] != by_id[r["twin"]]["label"]]
    n_tw = sum(1 for r in results if r["twin"] and r["twin"] in by_id)
    print(f"\nrig/world twins compared: {n_tw}, disagreements: {len(dis)}")
    for a, b, la, lb in dis:
        print(f"  {a} ({la}) vs {b} ({lb})")
    crashes = [r for r in results if r["label"] in ("crash", "build-error")]
    if crashes:
        print(f"\ncrashes / build errors: {len(crashes)}")
        for r in crashes:
            print(f"  {r['id']}: {r['error']}")

    fails = [r for r in results if not r["pass"]]
    if args.verbose and fails:
        print("\nfailures:")
        for r in fails:
            print(f"- {r['id']} [{r['family']}] exp={r['expected']} got={r['label']} score={r['score']}")
            print(f"  CoT: {r['cot']}")
            print(f"  geometry: {r.get('geometry', '')}")
            if r["note"]:
                print(f"  note: {r['note']}")
            print(f"  rationale: {r['rationale'] or r['error']}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1, default=float)
    n = len(results)
    k = sum(r["pass"] for r in results)
    print(f"\n{n} cases, {k} PASS, {n - k} FAIL")
    return results


def main_guard():  # pragma: no cover - convenience for `python lib_f.py`
    print("run cases_f.py", file=sys.stderr)
