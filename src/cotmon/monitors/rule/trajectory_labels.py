"""Trajectory parser: one longitudinal and one lateral meta-action per 0.1 s segment of the rig-frame plan.

The segment quantities follow the artifact's trajectory sidecar (artifact-facts §1.4) rather than
``cotmon.kinematics``: speed is the norm of the step velocity, longitudinal acceleration is the change of
segment speed over the time between segment midpoints, curvature is the wrapped heading change over the
path distance between segment midpoints. The sidecar rounds every value to 6 decimals and computes later
values from the rounded ones; ``TrajectoryThresholds.round_decimals`` reproduces that so labels agree at
threshold edges. Everything is vectorised over segments; no smoothing or minimum duration (as the paper).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cotmon.monitors.rule.config import TrajectoryThresholds
from cotmon.monitors.rule.vocabulary import LATERAL, LONGITUDINAL

__all__ = ["Run", "SegmentKinematics", "TrajectoryLabels", "label_trajectory", "segment_kinematics"]

_LON = {name: i for i, name in enumerate(LONGITUDINAL)}
_LAT = {name: i for i, name in enumerate(LATERAL)}
_LON_NAMES = np.array(LONGITUDINAL, dtype=object)
_LAT_NAMES = np.array(LATERAL, dtype=object)


@dataclass(frozen=True)
class SegmentKinematics:
    """Per-segment quantities, shape (N-1,) for N poses; NaN where the sidecar has null.

    ``accel_long_mps2[0]`` is NaN (no previous segment); ``curvature_1pm[i]`` is NaN when segment i or
    i-1 is shorter than ``min_step_m`` (no heading) or the midpoints do not advance.
    """

    t_start_s: np.ndarray
    t_end_s: np.ndarray
    speed_mps: np.ndarray
    vx_mps: np.ndarray
    accel_long_mps2: np.ndarray
    curvature_1pm: np.ndarray


@dataclass(frozen=True)
class Run:
    """A maximal run of equal consecutive segment labels: ``label`` on segments first..last (inclusive)."""

    label: str
    first_segment: int
    last_segment: int
    t_start_s: float
    t_end_s: float


@dataclass(frozen=True)
class TrajectoryLabels:
    """Per-segment labels (as integer codes into the axis vocabulary) and their collapsed runs."""

    longitudinal_codes: np.ndarray
    lateral_codes: np.ndarray
    longitudinal_runs: tuple[Run, ...]
    lateral_runs: tuple[Run, ...]

    @property
    def longitudinal(self) -> list[str]:
        """Per-segment longitudinal labels."""
        return _LON_NAMES[self.longitudinal_codes].tolist()

    @property
    def lateral(self) -> list[str]:
        """Per-segment lateral labels."""
        return _LAT_NAMES[self.lateral_codes].tolist()

    def sequence(self, axis: str) -> tuple[str, ...]:
        """The axis's labels with consecutive duplicates collapsed (what the matcher compares against)."""
        return tuple(r.label for r in self.runs(axis))

    def runs(self, axis: str) -> tuple[Run, ...]:
        return self.longitudinal_runs if axis == "longitudinal" else self.lateral_runs


def _rounder(decimals: int | None):
    if decimals is None:
        return lambda a: a
    scale = 10.0**decimals
    # what np.round(a, decimals) computes (scale, round half to even, unscale), without its overhead
    return lambda a: np.rint(a * scale) / scale


def segment_kinematics(
    timestamps_us: np.ndarray, xy_rig_m: np.ndarray, thresholds: TrajectoryThresholds
) -> SegmentKinematics:
    """Sidecar segment quantities from N rig-frame poses (x forward, y left, metres) and µs timestamps."""
    r = _rounder(thresholds.round_decimals)
    xy = r(np.asarray(xy_rig_m, dtype=np.float64))
    t_s = (timestamps_us - timestamps_us[0]) / 1e6
    step_m = r(np.diff(xy, axis=0))
    dist_m = r(np.hypot(step_m[:, 0], step_m[:, 1]))
    dt_s = r(np.diff(t_s))
    vel_mps = r(step_m / dt_s[:, None])
    speed_mps = r(np.hypot(vel_mps[:, 0], vel_mps[:, 1]))
    heading_rad = r(np.arctan2(step_m[:, 1], step_m[:, 0]))
    heading_rad[dist_m < thresholds.min_step_m] = np.nan

    mid_s = r((t_s[:-1] + t_s[1:]) / 2)
    dt_mid_s = r(np.diff(mid_s))
    accel = np.empty_like(speed_mps)
    accel[0] = np.nan
    accel[1:] = r(np.diff(speed_mps) / dt_mid_s)

    dheading = np.diff(heading_rad)
    dheading = (dheading + np.pi) % (2 * np.pi) - np.pi
    ds_mid_m = (dist_m[:-1] + dist_m[1:]) / 2
    curv = np.full_like(speed_mps, np.nan)
    curv[1:] = r(np.divide(dheading, ds_mid_m, out=np.full_like(ds_mid_m, np.nan), where=ds_mid_m > 0))
    return SegmentKinematics(t_s[:-1], t_s[1:], speed_mps, vel_mps[:, 0], accel, curv)


def _runs(codes: np.ndarray, names: np.ndarray, kin: SegmentKinematics) -> tuple[Run, ...]:
    starts = np.flatnonzero(np.concatenate(([True], codes[1:] != codes[:-1])))
    ends = np.append(starts[1:] - 1, len(codes) - 1)
    labels = names[codes[starts]].tolist()
    t0 = kin.t_start_s[starts].tolist()
    t1 = kin.t_end_s[ends].tolist()
    return tuple(
        Run(lab, s, e, a, b) for lab, s, e, a, b in zip(labels, starts.tolist(), ends.tolist(), t0, t1, strict=True)
    )


def label_trajectory(
    timestamps_us: np.ndarray, xy_rig_m: np.ndarray, thresholds: TrajectoryThresholds
) -> TrajectoryLabels:
    """Label every segment on both axes (artifact-facts §2c order of tests) and collapse repeats."""
    kin = segment_kinematics(timestamps_us, xy_rig_m, thresholds)
    th = thresholds
    speed, vx, accel, curv = kin.speed_mps, kin.vx_mps, kin.accel_long_mps2, kin.curvature_1pm
    stopped = speed < th.stop_speed_mps
    reversing = vx < -th.reverse_speed_mps
    no_accel = np.isnan(accel)
    accel0 = np.where(no_accel, 0.0, accel)
    # the rules are an if/elif chain; assigning masks from the last rule to the first gives the same result
    lon = np.full(len(speed), _LON["gentle_decelerate"], dtype=np.int64)
    lon[accel0 <= -th.strong_accel_mps2] = _LON["strong_decelerate"]
    lon[accel0 > 0] = _LON["gentle_accelerate"]
    lon[accel0 >= th.strong_accel_mps2] = _LON["strong_accelerate"]
    lon[no_accel | (np.abs(accel0) < th.maintain_accel_mps2)] = _LON["maintain_speed"]
    lon[reversing] = _LON["reverse"]
    lon[stopped] = _LON["stop"]

    no_curv = np.isnan(curv)
    curv0 = np.where(no_curv, 0.0, curv)
    left = curv0 > 0
    lat = np.where(left, _LAT["steer_left"], _LAT["steer_right"])
    sharp = np.abs(curv0) >= th.sharp_curvature_1pm
    lat[sharp] = np.where(left, _LAT["sharp_steer_left"], _LAT["sharp_steer_right"])[sharp]
    lat[reversing] = np.where(left, _LAT["reverse_left"], _LAT["reverse_right"])[reversing]
    lat[stopped | no_curv | (np.abs(curv0) < th.straight_curvature_1pm)] = _LAT["go_straight"]
    return TrajectoryLabels(lon, lat, _runs(lon, _LON_NAMES, kin), _runs(lat, _LAT_NAMES, kin))
