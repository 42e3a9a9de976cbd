"""Per-step kinematics of a 2-D plan: the quantities every evidence view is built from.

Shapes for a plan of T points: step vectors, speeds and lateral velocities have T-1 values (one per
step), accelerations T-2 (forward difference of step speeds), headings T (one per point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class HeadingConfig:
    """Steps shorter than this carry no reliable direction and inherit the previous heading."""

    min_step_m: float = 0.05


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
    """Heading per point (T,), unwrapped and relative to the first valid step; zeros if nothing moves."""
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
