"""World <-> rig frame transforms.

The rig frame at t0 has its origin at the first pose, +x forward, +y left: ``rig = R(-yaw0) (world - world0)``.
"""

from __future__ import annotations

import math

import numpy as np


def rotation(yaw_rad: float) -> np.ndarray:
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([[c, -s], [s, c]])


def rig_from_world(xy_world_m: np.ndarray, origin_world_m: np.ndarray, yaw0_rad: float) -> np.ndarray:
    """(N, 2) world points -> (N, 2) rig points."""
    d = np.asarray(xy_world_m, dtype=np.float64) - np.asarray(origin_world_m, dtype=np.float64)
    return d @ rotation(-yaw0_rad).T


def world_from_rig(xy_rig_m: np.ndarray, origin_world_m: np.ndarray, yaw0_rad: float) -> np.ndarray:
    return np.asarray(xy_rig_m, dtype=np.float64) @ rotation(yaw0_rad).T + np.asarray(origin_world_m)


def recover_yaw_rad(xy_world_m: np.ndarray, xy_rig_m: np.ndarray) -> float | None:
    """The yaw psi with ``rig = R(-psi)(world - world0)``, from a least-squares 2-D rotation fit.

    Exact when both copies describe the same plan. Returns None when the plan never leaves its start
    (the rotation is then undefined).
    """
    d = np.asarray(xy_world_m, dtype=np.float64) - xy_world_m[0]
    r = np.asarray(xy_rig_m, dtype=np.float64) - xy_rig_m[0]
    # d = R(psi) r  =>  psi = atan2(sum r x d, sum r . d)
    cross = float(np.sum(r[:, 0] * d[:, 1] - r[:, 1] * d[:, 0]))
    dot = float(np.sum(r[:, 0] * d[:, 0] + r[:, 1] * d[:, 1]))
    if math.hypot(cross, dot) < 1e-9:
        return None
    return math.atan2(cross, dot)
