"""Named scenario builders for the rule monitor's tests: each builds a 10 Hz, 6.4 s rig-frame plan in code.

Plans are built from a per-segment speed profile and a path curvature so the quantity a test is about is
known exactly: the step heading advances by κ times the distance between segment midpoints, which is
what the sidecar's curvature estimate measures.
"""

from __future__ import annotations

import numpy as np

from cotmon.schema import Labels, Pair, Trajectory

N_POSES = 65
DT_S = 0.1
T0_US = 1_000_000_000


def plan(speed_mps, curvature_1pm=0.0, *, reverse: bool = False) -> Trajectory:
    """A plan with the given per-segment speeds (scalar or N-1 values) and path curvature (+ = left)."""
    n_seg = N_POSES - 1
    speed = np.broadcast_to(np.asarray(speed_mps, dtype=float), (n_seg,))
    kappa = np.broadcast_to(np.asarray(curvature_1pm, dtype=float), (n_seg,))
    ds = speed * DT_S
    heading = np.zeros(n_seg)
    for i in range(1, n_seg):
        heading[i] = heading[i - 1] + kappa[i] * (ds[i - 1] + ds[i]) / 2
    sign = -1.0 if reverse else 1.0
    steps = sign * ds[:, None] * np.stack([np.cos(heading), np.sin(heading)], axis=1)
    xy = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    ts = T0_US + np.arange(N_POSES, dtype=np.int64) * int(DT_S * 1e6)
    return Trajectory(timestamps_us=ts, xy_rig_m=xy)


def _ramp(v0_mps: float, accel_mps2: float) -> np.ndarray:
    return np.maximum(v0_mps + accel_mps2 * DT_S * np.arange(N_POSES - 1), 0.0)


def straight_cruise(speed_mps: float = 10.0) -> Trajectory:
    return plan(speed_mps)


def full_stop() -> Trajectory:
    """Stationary for the whole horizon."""
    return plan(0.0)


def gentle_acceleration(v0_mps: float = 5.0, accel_mps2: float = 1.0) -> Trajectory:
    return plan(_ramp(v0_mps, accel_mps2))


def strong_acceleration(v0_mps: float = 5.0, accel_mps2: float = 2.5) -> Trajectory:
    return plan(_ramp(v0_mps, accel_mps2))


def gentle_braking(v0_mps: float = 12.0, accel_mps2: float = -1.0) -> Trajectory:
    return plan(_ramp(v0_mps, accel_mps2))


def hard_braking(v0_mps: float = 25.0, accel_mps2: float = -3.0) -> Trajectory:
    return plan(_ramp(v0_mps, accel_mps2))


def brake_to_stop(v0_mps: float = 3.0, accel_mps2: float = -1.0) -> Trajectory:
    """Gentle braking that reaches standstill after 3 s and stays there."""
    return plan(_ramp(v0_mps, accel_mps2))


def stop_then_accelerate() -> Trajectory:
    """Stationary for 2 s, then pulls away at 1 m/s²."""
    return plan(np.maximum(0.0, 1.0 * DT_S * (np.arange(N_POSES - 1) - 20)))


def reverse_straight(speed_mps: float = 1.5) -> Trajectory:
    return plan(speed_mps, reverse=True)


def reverse_left_arc(speed_mps: float = 1.5, radius_m: float = 8.0) -> Trajectory:
    return plan(speed_mps, 1.0 / radius_m, reverse=True)


def reverse_right_arc(speed_mps: float = 1.5, radius_m: float = 8.0) -> Trajectory:
    return plan(speed_mps, -1.0 / radius_m, reverse=True)


def left_curve(speed_mps: float = 10.0, radius_m: float = 50.0) -> Trajectory:
    """Curvature 0.02 1/m: steer_left (between the 0.005 and 0.05 bands)."""
    return plan(speed_mps, 1.0 / radius_m)


def right_turn(speed_mps: float = 6.0, radius_m: float = 40.0) -> Trajectory:
    """A wide right turn at an intersection, curvature -0.025 1/m: steer_right."""
    return plan(speed_mps, -1.0 / radius_m)


def sharp_left_turn(speed_mps: float = 2.0, radius_m: float = 10.0) -> Trajectory:
    """Curvature 0.1 1/m: sharp_steer_left; 73° in total, so the plan never points backwards in the rig
    frame (past 90° the rig-frame forward velocity turns negative and the rules say ``reverse``)."""
    return plan(speed_mps, 1.0 / radius_m)


def sharp_right_turn(speed_mps: float = 2.0, radius_m: float = 10.0) -> Trajectory:
    return plan(speed_mps, -1.0 / radius_m)


def u_turn(speed_mps: float = 4.0, radius_m: float = 8.0) -> Trajectory:
    """A 180° left U-turn: once the heading passes 90° the rig-frame forward velocity is negative."""
    return plan(speed_mps, 1.0 / radius_m)


def _lane_change(direction: float, duration_s: float, speed_mps: float, width_m: float) -> Trajectory:
    """Cosine lane change of ``width_m`` over ``duration_s`` starting at t = 1 s, then straight."""
    t = np.arange(N_POSES) * DT_S
    u = np.clip((t - 1.0) / duration_s, 0.0, 1.0)
    xy = np.stack([speed_mps * t, direction * width_m * (1 - np.cos(np.pi * u)) / 2], axis=1)
    ts = T0_US + np.arange(N_POSES, dtype=np.int64) * int(DT_S * 1e6)
    return Trajectory(timestamps_us=ts, xy_rig_m=xy)


def left_lane_change(duration_s: float = 3.0, speed_mps: float = 10.0, width_m: float = 3.5) -> Trajectory:
    """A brisk lane change: peak curvature ≈ 0.019 1/m, so steer_left then steer_right (the recentre)."""
    return _lane_change(+1.0, duration_s, speed_mps, width_m)


def right_lane_change(duration_s: float = 3.0, speed_mps: float = 10.0, width_m: float = 3.5) -> Trajectory:
    return _lane_change(-1.0, duration_s, speed_mps, width_m)


def gradual_left_lane_change(duration_s: float = 5.0, speed_mps: float = 20.0, width_m: float = 3.5) -> Trajectory:
    """A highway lane change whose peak curvature (≈ 0.0017 1/m) stays under the 0.005 band: go_straight
    throughout — the paper's known blind spot for lane changes."""
    return _lane_change(+1.0, duration_s, speed_mps, width_m)


def pair(
    cot: str, trajectory: Trajectory, *, pair_id: str = "scenario", consistent: bool | None = None, cot_raw=None
) -> Pair:
    source = {"cot_raw": cot_raw} if cot_raw is not None else {}
    labels = Labels(consistent=consistent, reliable=True) if consistent is not None else None
    return Pair(pair_id=pair_id, cot=cot, trajectory=trajectory, labels=labels, source=source)
