"""Geometry helpers for review AA (see cases_aa.py for the reading rules and the case set).

A scene is built in a road frame: the centre of the ego's origin lane is a curve C(s) whose curvature
kappa(s) is piecewise (straight, constant arc, arc entered or left inside the horizon through a short
spiral). The ego's position at time t is C(s(t)) + d(t) N(s(t)), with s(t) its progress along that
centre and d(t) its signed offset (+ left). The whole plan is then moved into the rig frame of t0
(first pose at the origin, the plan's initial heading along +x). A lane table is the ego's projection on
a reference lane (the origin lane, or a parallel lane at +-W), sampled every 0.8 s like the recorded
tables, its positions the plan's own poses.

Nothing here reads cotmon: it is plain numpy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

DT = 0.1
N_POSES = 65
HORIZON = 6.4
FINE_DT = 0.001
ROW_DT = 0.8


def mj(u):
    """Min-jerk 0->1 on u in [0, 1] (clipped outside)."""
    u = np.clip(u, 0.0, 1.0)
    return 10 * u**3 - 15 * u**4 + 6 * u**5


# ----------------------------------------------------------------------------------------- road


@dataclass
class Road:
    kind: str = "straight"  # straight | const | enter | leave
    radius: float = math.inf
    sign: int = 1  # +1 left curve, -1 right curve
    s_change: float = 0.0  # where the spiral starts (enter/leave)
    spiral: float = 30.0

    def kappa(self, s: np.ndarray) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        if self.kind == "straight" or not math.isfinite(self.radius):
            return np.zeros_like(s)
        k = self.sign / self.radius
        if self.kind == "const":
            return np.full_like(s, k)
        ramp = np.clip((s - self.s_change) / self.spiral, 0.0, 1.0)
        if self.kind == "enter":
            return k * ramp
        if self.kind == "leave":
            return k * (1.0 - ramp)
        raise ValueError(self.kind)

    def describe(self) -> str:
        if self.kind == "straight":
            return "straight"
        side = "L" if self.sign > 0 else "R"
        extra = f"@{self.s_change:.0f}m" if self.kind in ("enter", "leave") else ""
        return f"{self.kind}{side}R{self.radius:.0f}{extra}"


class Centre:
    """The origin lane's centre, integrated on a fine grid of arc length (s from -20 m)."""

    def __init__(self, road: Road, s_max: float):
        self.ds = 0.02
        self.s = np.arange(-20.0, s_max + 40.0, self.ds)
        k = road.kappa(np.maximum(self.s, 0.0))
        k[self.s < 0] = road.kappa(np.array([0.0]))[0]
        self.k = k
        th = np.zeros_like(self.s)
        i0 = int(round(20.0 / self.ds))
        # integrate heading from s=0 both ways
        th[i0:] = np.concatenate([[0.0], np.cumsum(0.5 * (k[i0 + 1 :] + k[i0:-1]) * self.ds)])
        back = np.cumsum((0.5 * (k[1 : i0 + 1] + k[:i0]) * self.ds)[::-1])[::-1]
        th[:i0] = -back
        self.th = th
        cx = np.zeros_like(self.s)
        cy = np.zeros_like(self.s)
        dx = np.cos(th)
        dy = np.sin(th)
        cx[i0:] = np.concatenate([[0.0], np.cumsum(0.5 * (dx[i0 + 1 :] + dx[i0:-1]) * self.ds)])
        cy[i0:] = np.concatenate([[0.0], np.cumsum(0.5 * (dy[i0 + 1 :] + dy[i0:-1]) * self.ds)])
        cx[:i0] = -np.cumsum((0.5 * (dx[1 : i0 + 1] + dx[:i0]) * self.ds)[::-1])[::-1]
        cy[:i0] = -np.cumsum((0.5 * (dy[1 : i0 + 1] + dy[:i0]) * self.ds)[::-1])[::-1]
        self.cx, self.cy = cx, cy

    def at(self, s):
        x = np.interp(s, self.s, self.cx)
        y = np.interp(s, self.s, self.cy)
        th = np.interp(s, self.s, self.th)
        k = np.interp(s, self.s, self.k)
        return x, y, th, k

    def s_ref(self, s, c):
        """Progress along the parallel lane at lateral offset c (c=0: this lane)."""
        integrand = 1.0 - self.k * c
        i0 = int(round(20.0 / self.ds))
        cum = np.zeros_like(self.s)
        cum[i0:] = np.concatenate([[0.0], np.cumsum(0.5 * (integrand[i0 + 1 :] + integrand[i0:-1]) * self.ds)])
        cum[:i0] = -np.cumsum((0.5 * (integrand[1 : i0 + 1] + integrand[:i0]) * self.ds)[::-1])[::-1]
        return np.interp(s, self.s, cum)


# ------------------------------------------------------------------------------------ speed


@dataclass
class Speed:
    v0: float
    v1: float  # speed reached at t_b (0 = stop)
    t_a: float = 0.0
    t_b: float = 6.4

    def v(self, t):
        u = np.clip((t - self.t_a) / max(self.t_b - self.t_a, 1e-6), 0.0, 1.0)
        sm = 0.5 - 0.5 * np.cos(math.pi * u)
        return self.v0 + (self.v1 - self.v0) * sm

    def s_of_t(self, t_fine):
        v = self.v(t_fine)
        s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t_fine))])
        return s, v


# ---------------------------------------------------------------------------------- lateral


@dataclass
class Lateral:
    """d(te) in metres from the origin lane centre, te = progress-time (s / mean speed)."""

    kind: str  # keep | centre | lc | nudge | lc2
    d0: float = 0.0
    drift: float = 0.0  # keep: change over the horizon
    wob_a: float = 0.0
    wob_T: float = 5.0
    wob_phi: float = 0.0
    side: int = 1  # +1 left, -1 right (lc, nudge, lc2)
    width: float = 3.6
    ts: float = 0.0  # lc start / nudge start
    T: float = 5.0  # lc duration / lc2 full duration
    amp: float = 0.0  # nudge amplitude
    up: float = 1.5
    hold: float = 1.0
    down: float = 1.5
    u0: float = 0.5  # lc2 phase at t0
    d_end: float = 0.0  # centre: where it ends
    extra: float = 0.0  # lc: small final mis-centring

    def d(self, te):
        te = np.asarray(te, dtype=float)
        wob = self.wob_a * np.sin(2 * math.pi * te / self.wob_T + self.wob_phi) - self.wob_a * math.sin(self.wob_phi)
        if self.kind == "keep":
            return self.d0 + self.drift * te / HORIZON + wob
        if self.kind == "centre":
            return self.d0 + (self.d_end - self.d0) * mj(te / self.T) + wob
        if self.kind == "lc":
            return self.d0 + (self.side * self.width + self.extra) * mj((te - self.ts) / self.T) + wob
        if self.kind == "nudge":
            up = mj((te - self.ts) / self.up)
            dn = mj((te - self.ts - self.up - self.hold) / self.down)
            return self.d0 + self.side * self.amp * (up - dn) + wob
        if self.kind == "lc2":
            # the second half of a lane change that began before t0; d is from the ORIGIN lane centre,
            # the one the ego leaves; it starts at side*W*mj(u0) and settles at side*W (+ d0 mis-centring)
            g = mj(self.u0 + te / self.T)
            return self.side * self.width * g + self.d0 * (g - mj(self.u0)) / (1 - mj(self.u0)) + wob
        raise ValueError(self.kind)


# ------------------------------------------------------------------------------------ scene


@dataclass
class Scene:
    road: Road
    speed: Speed
    lateral: Lateral
    ref_c: float = 0.0  # table reference lane: lateral offset of its centre from the origin lane
    bias: float = 0.0  # registration: constant error of the table's offsets
    noise: float = 0.0  # pose noise sigma (m)
    rows_end: float = 6.4  # last row time
    width: float = 3.6
    give_width: bool = True
    seed: int = 0
    # outputs
    t: np.ndarray = field(default=None, repr=False)
    xy: np.ndarray = field(default=None, repr=False)
    d_true: np.ndarray = field(default=None, repr=False)  # offset from origin lane at poses
    v_pose: np.ndarray = field(default=None, repr=False)
    table: dict = field(default=None, repr=False)

    def build(self) -> "Scene":
        tf = np.arange(0.0, HORIZON + FINE_DT / 2, FINE_DT)
        s_f, v_f = self.speed.s_of_t(tf)
        s_tot = s_f[-1]
        vmean = max(s_tot / HORIZON, 1e-6)
        te_f = s_f / vmean
        d_f = self.lateral.d(te_f)
        cen = Centre(self.road, s_tot + 10)
        cx, cy, th, _k = cen.at(s_f)
        px = cx - d_f * np.sin(th)
        py = cy + d_f * np.cos(th)
        # initial heading: direction of motion at t0
        j = 5
        h0 = math.atan2(py[j] - py[0], px[j] - px[0])
        c, s = math.cos(h0), math.sin(h0)
        dx, dy = px - px[0], py - py[0]
        rx = c * dx + s * dy
        ry = -s * dx + c * dy
        step = int(round(DT / FINE_DT))
        idx = np.arange(0, len(tf), step)[:N_POSES]
        self.t = tf[idx]
        xy = np.column_stack([rx[idx], ry[idx]])
        if self.noise > 0:
            rng = np.random.default_rng(self.seed + 7919)
            nz = rng.normal(0.0, self.noise, size=xy.shape)
            nz[0] = 0.0  # the first pose stays the rig origin
            xy = xy + nz
        self.xy = xy
        self.d_true = d_f[idx]
        self.v_pose = v_f[idx]
        # table
        rstep = int(round(ROW_DT / DT))
        ridx = np.arange(0, N_POSES, rstep)
        ridx = ridx[self.t[ridx] <= self.rows_end + 1e-9]
        s_rows = cen.s_ref(s_f[idx][ridx], self.ref_c)
        off_rows = self.d_true[ridx] - self.ref_c + self.bias
        self.table = {
            "t_s": [round(float(x), 1) for x in self.t[ridx]],
            "s_m": [round(float(x), 2) for x in s_rows],
            "offset_m": [round(float(x), 2) for x in off_rows],
            "xy_rig_m": [[float(a), float(b)] for a, b in self.xy[ridx]],
        }
        if self.give_width:
            self.table["lane_width_m"] = round(float(self.width), 2)
        return self

    # realism gauge (not a monitor): largest sideways step per row relative to the plan's travel
    def lateral_ratio(self) -> float:
        off = np.array(self.table["offset_m"])
        xy = np.array(self.table["xy_rig_m"])
        trav = np.hypot(*np.diff(xy, axis=0).T)
        dd = np.abs(np.diff(off))
        ok = trav > 0.05
        if not ok.any():
            return 0.0
        r = dd[ok] / trav[ok]
        still = (~ok) & (dd > 0.02)
        return float(max(r.max(), 10.0 if still.any() else 0.0))
