"""Geometry for the synthetic demo scenes: reference paths, lane polylines, and plans that follow them.

Everything is built in the rig frame at t0 (ego at the origin heading +x) and then placed in a world frame
with a scene-specific origin and yaw, so that readers and monitors exercise the world -> rig transform.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

DT_S = 0.1
N_POSES = 65  # 6.4 s at 10 Hz, as Alpamayo plans
LANE_WIDTH_M = 3.6


def straight(start: tuple[float, float], heading_rad: float, length_m: float, step_m: float = 1.0) -> np.ndarray:
    n = max(2, int(round(length_m / step_m)) + 1)
    s = np.linspace(0.0, length_m, n)
    return np.column_stack([start[0] + s * math.cos(heading_rad), start[1] + s * math.sin(heading_rad)])


def arc(
    start: tuple[float, float], heading_rad: float, radius_m: float, turn_rad: float, step_m: float = 1.0
) -> np.ndarray:
    """Circular arc starting at ``start`` with tangent ``heading_rad``; positive ``turn_rad`` turns left."""
    side = 1.0 if turn_rad > 0 else -1.0
    cx = start[0] - side * radius_m * math.sin(heading_rad)
    cy = start[1] + side * radius_m * math.cos(heading_rad)
    n = max(2, int(abs(turn_rad) * radius_m / step_m) + 1)
    phi0 = heading_rad - side * math.pi / 2
    phi = phi0 + np.linspace(0.0, turn_rad, n)
    return np.column_stack([cx + radius_m * np.cos(phi), cy + radius_m * np.sin(phi)])


def chain(*parts: np.ndarray) -> np.ndarray:
    """Concatenate polylines, dropping the duplicated joint points."""
    out = [parts[0]]
    for p in parts[1:]:
        out.append(p[1:] if np.allclose(p[0], out[-1][-1]) else p)
    return np.vstack(out)


def end_heading(poly: np.ndarray) -> float:
    d = poly[-1] - poly[-2]
    return math.atan2(d[1], d[0])


def arclength(poly: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poly, axis=0).T))])


def offset_polyline(poly: np.ndarray, offset_m: float) -> np.ndarray:
    """A parallel polyline ``offset_m`` to the left (negative: right)."""
    tangent = np.gradient(poly, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    return poly + offset_m * normal


def sample_along(poly: np.ndarray, s_m: np.ndarray, lateral_m: np.ndarray) -> np.ndarray:
    """Points at arc length ``s_m`` along ``poly`` shifted ``lateral_m`` to the left."""
    cum = arclength(poly)
    x = np.interp(s_m, cum, poly[:, 0])
    y = np.interp(s_m, cum, poly[:, 1])
    tangent = np.gradient(poly, axis=0)
    tx = np.interp(s_m, cum, tangent[:, 0])
    ty = np.interp(s_m, cum, tangent[:, 1])
    norm = np.hypot(tx, ty)
    return np.column_stack([x - lateral_m * ty / norm, y + lateral_m * tx / norm])


@dataclass(frozen=True)
class Motion:
    """A plan as a speed profile and a lateral-offset profile along a reference path."""

    speed_mps: Callable[[np.ndarray], np.ndarray]
    lateral_m: Callable[[np.ndarray], np.ndarray]

    def along(self, reference: np.ndarray, s0_m: float = 0.0) -> np.ndarray:
        t = np.arange(N_POSES) * DT_S
        v = np.clip(self.speed_mps(t), 0.0, None)
        s = s0_m + np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT_S)])
        return sample_along(reference, s, self.lateral_m(t))


def smoothstep(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """0 before t0, 1 after t1, a smooth cubic in between: the shape of a comfortable lane change."""
    x = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return x * x * (3 - 2 * x)


def constant(value: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: np.full_like(t, value, dtype=float)


def ramp(v0: float, v1: float, t0: float, t1: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: v0 + (v1 - v0) * np.clip((t - t0) / (t1 - t0), 0.0, 1.0)


def shift(amount_m: float, t0: float, t1: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda t: amount_m * smoothstep(t, t0, t1)


def bump(amount_m: float, t0: float, t1: float, t2: float, t3: float) -> Callable[[np.ndarray], np.ndarray]:
    """Move ``amount_m`` sideways between t0 and t1, hold, and come back between t2 and t3 (a nudge)."""
    return lambda t: amount_m * (smoothstep(t, t0, t1) - smoothstep(t, t2, t3))


def box(center: tuple[float, float], heading_rad: float, length_m: float = 4.6, width_m: float = 1.9) -> np.ndarray:
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    hl, hw = length_m / 2, width_m / 2
    corners = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw], [hl, hw]])
    return corners @ np.array([[c, s], [-s, c]]) + np.asarray(center)
