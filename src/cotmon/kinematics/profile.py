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


def _smoothing_matrix(t: np.ndarray, window_s: float, order: int) -> np.ndarray | None:
    """(T, T) matrix taking poses to their local-polynomial refit; None when there is nothing to fit."""
    n = len(t)
    if window_s <= 0 or n <= order + 1:
        return None
    dt = float(np.median(np.diff(t)))
    half = max(order, int(round(window_s / dt / 2)))
    width = min(2 * half + 1, n)
    if width <= order + 1:
        return None
    start = np.clip(np.arange(n) - width // 2, 0, n - width)
    idx = start[:, None] + np.arange(width)[None, :]  # (T, W) window of each pose
    span = max(float(t[-1] - t[0]), 1e-9)
    tau = (t[idx] - t[:, None]) / span  # centred on the pose and scaled, for a well-conditioned solve
    vander = tau[..., None] ** np.arange(order + 1)  # (T, W, P)
    normal = np.einsum("twp,twq->tpq", vander, vander)
    # the fitted value at the pose is the constant term: row 0 of (VᵀV)⁻¹Vᵀ, per pose
    weights = np.linalg.solve(normal, np.swapaxes(vander, 1, 2))[:, 0, :]  # (T, W)
    matrix = np.zeros((n, n))
    np.put_along_axis(matrix, idx, weights, axis=1)
    return matrix


@lru_cache(maxsize=64)
def _uniform_smoothing_matrix(n: int, dt_us: int, window_s: float, order: int) -> np.ndarray | None:
    matrix = _smoothing_matrix(np.arange(n) * dt_us / 1e6, window_s, order)
    if matrix is not None:
        matrix.setflags(write=False)
    return matrix


def smooth_path(t_s: np.ndarray, xy: np.ndarray, window_s: float, order: int = 3) -> np.ndarray:
    """Positions (T, D) refitted by a local polynomial over ``window_s`` seconds around each pose (the
    window slides inside at the ends); a plan on a uniform clock reuses one cached (T, T) matrix.

    Headings and curvature are derivatives of the positions, so centimetre jitter or a change of sample
    rate would otherwise move them more than a lane change does. Windows are in seconds, not samples,
    and the fit uses the real timestamps, so 5, 10 and 20 Hz plans of one path give one answer. The
    default cubic matters at the ends, where the window is one-sided: a quadratic there tilts the first
    heading whenever a maneuver starts within the window. (In the interior a centred cubic and quadratic
    fit give the same value.)
    """
    t = np.asarray(t_s, dtype=np.float64)
    xy = np.asarray(xy, dtype=np.float64)
    steps_us = np.round(np.diff(t) * 1e6)
    if len(steps_us) and steps_us.min() == steps_us.max():
        matrix = _uniform_smoothing_matrix(len(t), int(steps_us[0]), float(window_s), order)
    else:
        matrix = _smoothing_matrix(t, window_s, order)
    return xy if matrix is None else matrix @ xy
