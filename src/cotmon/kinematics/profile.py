"""Per-step kinematics of a 2-D plan: the quantities every evidence view is built from.

Shapes for a plan of T points: step vectors, speeds and lateral velocities have T-1 values (one per
step), accelerations T-2 (forward difference of step speeds), headings T (one per point).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np


@dataclass(frozen=True)
class HeadingConfig:
    """Steps shorter than ``min_step_m`` carry no reliable direction and inherit the previous heading.

    ``anchor``: headings are relative to the first valid step (``"first_step"``, what the judges' tables
    show), or to the rig's x axis (``"rig"``), which *is* the ego's heading at t0 and so is not disturbed
    by noise in the first step. A plan whose first step points backwards keeps the first-step anchor, so
    that reversing straight is not a 180° turn.
    """

    min_step_m: float = 0.05
    anchor: Literal["first_step", "rig"] = "first_step"


@dataclass(frozen=True)
class StepKinematics:
    dt_s: float
    step_len_m: np.ndarray  # (T-1,)
    speed_mps: np.ndarray  # (T-1,)
    vel_xy_mps: np.ndarray  # (T-1, 2)
    accel_mps2: np.ndarray  # (T-2,)
    heading_rad: np.ndarray  # (T,) unwrapped, relative to the first valid step

    @property
    def lat_vel_mps(self) -> np.ndarray:
        return self.vel_xy_mps[:, 1]

    @property
    def net_heading_rad(self) -> float:
        return float(self.heading_rad[-1])

    @property
    def total_heading_rad(self) -> float:
        return float(np.abs(np.diff(self.heading_rad)).sum())


def step_headings_rad(xy: np.ndarray, cfg: HeadingConfig = HeadingConfig()) -> np.ndarray:
    """Heading per point (T,), unwrapped, relative to ``cfg.anchor``; zeros if nothing moves."""
    steps = np.diff(xy, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    valid = lengths >= cfg.min_step_m
    if not valid.any():
        return np.zeros(len(xy))
    raw = np.arctan2(steps[:, 1], steps[:, 0])
    # forward-fill invalid steps from the previous valid one; leading invalid take the first valid
    idx = np.where(valid, np.arange(len(raw)), -1)
    idx = np.maximum.accumulate(idx)
    idx[idx < 0] = int(np.argmax(valid))
    filled = np.unwrap(raw[idx])
    per_point = np.append(filled, filled[-1])
    if cfg.anchor == "rig" and abs(per_point[0]) <= np.pi / 2:
        return per_point
    return per_point - per_point[0]


def step_kinematics(xy: np.ndarray, dt_s: float, heading: HeadingConfig = HeadingConfig()) -> StepKinematics:
    xy = np.asarray(xy, dtype=np.float64)
    steps = np.diff(xy, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    vel = steps / dt_s
    speed = lengths / dt_s
    accel = np.diff(speed) / dt_s
    return StepKinematics(
        dt_s=dt_s,
        step_len_m=lengths,
        speed_mps=speed,
        vel_xy_mps=vel,
        accel_mps2=accel,
        heading_rad=step_headings_rad(xy, heading),
    )


def _refit_weights(t: np.ndarray, window_s: float, order: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(idx, weights), both (T, W): pose i's refit is ``sum_w weights[i, w] * xy[idx[i, w]]``.

    Each pose's window spans ``window_s`` seconds of timestamps, slid inside the plan at its ends. A pose
    whose window holds fewer than ``order + 2`` poses (a coarse plan, or a sparse stretch of an irregular
    one) is kept as it is: a polynomial through so few points only overshoots. None: nothing to refit.
    """
    n = len(t)
    need = order + 2
    if window_s <= 0 or n < need:
        return None
    span = float(t[-1] - t[0])
    lo_t = np.clip(t - window_s / 2, t[0], max(t[0], t[-1] - window_s))
    eps = 1e-9 * max(span, 1.0)
    lo = np.searchsorted(t, lo_t - eps, side="left")
    hi = np.searchsorted(t, lo_t + window_s + eps, side="right")  # exclusive
    count = hi - lo
    fit = count >= need
    if not fit.any():
        return None
    width = int(count.max())
    idx = np.minimum(lo[:, None] + np.arange(width)[None, :], n - 1)  # (T, W)
    inside = (np.arange(width)[None, :] < count[:, None]).astype(np.float64)
    tau = (t[idx] - t[:, None]) / max(span, 1e-9)  # centred on the pose and scaled, for a well-conditioned solve
    vander = tau[..., None] ** np.arange(order + 1) * inside[..., None]  # (T, W, P), rows outside zeroed
    normal = np.einsum("twp,twq->tpq", vander, vander)
    normal[~fit] = np.eye(order + 1)  # placeholders, replaced below
    # the fitted value at the pose is the constant term: row 0 of (VᵀV)⁻¹Vᵀ, per pose
    weights = np.linalg.solve(normal, np.swapaxes(vander, 1, 2))[:, 0, :]  # (T, W)
    keep = np.flatnonzero(~fit)
    weights[keep] = 0.0
    idx[keep] = keep[:, None]
    weights[keep, 0] = 1.0
    return idx, weights


@lru_cache(maxsize=64)
def _uniform_refit_weights(n: int, dt_us: int, window_s: float, order: int) -> tuple[np.ndarray, np.ndarray] | None:
    out = _refit_weights(np.arange(n) * dt_us / 1e6, window_s, order)
    if out is not None:
        for a in out:
            a.setflags(write=False)
    return out


def smooth_path(t_s: np.ndarray, xy: np.ndarray, window_s: float, order: int = 3) -> np.ndarray:
    """Positions (T, D) refitted by a local polynomial over ``window_s`` seconds of timestamps around each
    pose (the window slides inside at the ends); a plan on a uniform clock (steps equal within 1 %) reuses
    cached weights. Cost and memory are O(T · poses per window).

    Headings and curvature are derivatives of the positions, so centimetre jitter or a change of sample
    rate would otherwise move them more than a lane change does. Windows are in seconds, not samples,
    and the fit uses the real timestamps, so 5, 10 and 20 Hz plans of one path give one answer; a plan
    too coarse for its window (under ``order + 2`` poses per second at 1 s) is left as it is. The default
    cubic matters at the ends, where the window is one-sided: a quadratic there tilts the first heading
    whenever a maneuver starts within the window. (In the interior a centred cubic and quadratic fit give
    the same value.)
    """
    t = np.asarray(t_s, dtype=np.float64)
    xy = np.asarray(xy, dtype=np.float64)
    steps = np.diff(t)
    dt = float(np.median(steps)) if len(steps) else 0.0
    if len(steps) and dt > 0 and float(steps.max() - steps.min()) <= 0.01 * dt:
        refit = _uniform_refit_weights(len(t), int(round(dt * 1e6)), float(window_s), order)
    else:
        refit = _refit_weights(t, window_s, order)
    if refit is None:
        return xy
    idx, weights = refit
    return np.einsum("tw,twd->td", weights, xy[idx])
