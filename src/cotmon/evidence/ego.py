"""Ego-frame evidence (paper §IV-B2): a table sampled every 0.8 s and a kinematic summary.

The default input is the true rig frame at t0. ``compat="paper"`` reproduces the artifact's LLM baseline,
which fed world poses minus the first pose (translated, never rotated) while calling it the rig frame.
Values are rounded as the artifact rounds them (2 dp, angles and durations 1 dp) for the table and the
summary; the unrounded per-step arrays stay available to monitors in ``EgoEvidence.kinematics``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from cotmon.kinematics.profile import HeadingConfig, StepKinematics, step_kinematics
from cotmon.schema import Trajectory

Compat = Literal["rig", "paper"]


@dataclass(frozen=True)
class EgoEvidenceConfig:
    table_stride_s: float = 0.8
    heading: HeadingConfig = HeadingConfig()


@dataclass(frozen=True)
class EgoEvidence:
    frame: Compat
    xy_m: np.ndarray  # (T, 2) the positions the evidence was computed from
    kinematics: StepKinematics
    rows: tuple[dict[str, float], ...]
    summary: dict[str, Any]

    def as_dict(self) -> dict[str, Any]:
        return {"frame": self.frame, "summary": self.summary, "table_rows": list(self.rows)}


def table_indices(n_points: int, dt_s: float, stride_s: float, *, paper: bool) -> list[int]:
    """Sample indices of the judge table: every ``stride_s`` seconds plus the last point."""
    ratio = stride_s / dt_s
    stride = max(1, int(ratio) if paper else int(round(ratio)))
    idx = list(range(0, n_points, stride))
    if idx[-1] != n_points - 1:
        idx.append(n_points - 1)
    return idx


def ego_input_xy(traj: Trajectory, compat: Compat = "rig") -> np.ndarray:
    if compat == "paper":
        if traj.xy_world_m is None:
            raise ValueError("compat='paper' needs world poses")
        return traj.xy_world_m - traj.xy_world_m[0]
    return np.asarray(traj.xy_rig_m)


def _r(v: float, nd: int = 2) -> float:
    return round(float(v), nd)


def ego_evidence(traj: Trajectory, compat: Compat = "rig", cfg: EgoEvidenceConfig = EgoEvidenceConfig()) -> EgoEvidence:
    xy = ego_input_xy(traj, compat)
    dt = traj.dt_s
    k = step_kinematics(xy, dt, cfg.heading)
    n = len(xy)
    heading_deg = np.degrees(k.heading_rad)
    rows = []
    for i in table_indices(n, dt, cfg.table_stride_s, paper=compat == "paper"):
        s = min(i, n - 2)
        a = min(i, n - 3)
        rows.append(
            {
                "t": _r(i * dt, 1),
                "x": _r(xy[i, 0]),
                "y": _r(xy[i, 1]),
                "heading_deg": _r(heading_deg[i], 1),
                "speed": _r(k.speed_mps[s]),
                "lat_vel": _r(k.lat_vel_mps[s]),
                "accel": _r(k.accel_mps2[a]),
            }
        )
    summary = {
        "reference_frame": "ego_rig",
        "duration_s": _r((n - 1) * dt, 1),
        "total_path_length_m": _r(k.step_len_m.sum()),
        "traj_net_heading_change_deg": _r(math.degrees(k.net_heading_rad), 1),
        "traj_total_heading_change_deg": _r(math.degrees(k.total_heading_rad), 1),
        "final_longitudinal_m": _r(xy[-1, 0] - xy[0, 0]),
        "final_lateral_m": _r(xy[-1, 1] - xy[0, 1]),
        "max_lateral_m": _r(xy[:, 1].max()),
        "min_lateral_m": _r(xy[:, 1].min()),
        "mean_speed_ms": _r(k.speed_mps.mean()),
        "max_speed_ms": _r(k.speed_mps.max()),
        "min_speed_ms": _r(k.speed_mps.min()),
        "mean_accel_ms2": _r(k.accel_mps2.mean()),
    }
    return EgoEvidence(frame=compat, xy_m=xy, kinematics=k, rows=tuple(rows), summary=summary)
