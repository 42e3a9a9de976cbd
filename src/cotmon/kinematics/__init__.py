"""Trajectory math, pure numpy: frames (world <-> rig) and per-step kinematics."""

from cotmon.kinematics.frames import recover_yaw_rad, rig_from_world, world_from_rig
from cotmon.kinematics.profile import HeadingConfig, StepKinematics, step_kinematics

__all__ = [
    "HeadingConfig",
    "StepKinematics",
    "recover_yaw_rad",
    "rig_from_world",
    "step_kinematics",
    "world_from_rig",
]
