import math

import numpy as np
import pytest

from cotmon.kinematics import recover_yaw_rad, rig_from_world, step_kinematics, world_from_rig
from cotmon.kinematics.profile import step_headings_rad


@pytest.mark.parametrize("yaw", [0.0, 0.3, -1.2, 3.0, -3.1])
def test_world_rig_round_trip_and_yaw_recovery(yaw):
    rig = np.column_stack([np.linspace(0, 40, 65), 0.02 * np.linspace(0, 40, 65) ** 1.5])
    origin = np.array([512.3, -88.1])
    world = world_from_rig(rig, origin, yaw)
    assert np.allclose(rig_from_world(world, origin, yaw), rig)
    assert recover_yaw_rad(world, rig) == pytest.approx(yaw)


def test_yaw_is_undefined_for_a_plan_that_never_moves():
    still = np.zeros((65, 2))
    assert recover_yaw_rad(still + 5, still) is None


def test_short_steps_inherit_the_previous_heading():
    xy = np.array([[0, 0], [0.001, 0], [1, 0], [1.7, 0.7], [1.7001, 0.7], [1.7001, 0.70001]])
    h = step_headings_rad(xy)
    assert h[0] == 0 and h[2] == pytest.approx(math.pi / 4)
    assert h[3] == h[4] == h[5] == pytest.approx(math.pi / 4)


def test_constant_acceleration_profile():
    t = np.arange(65) * 0.1
    xy = np.column_stack([5 * t + 0.5 * 1.0 * t**2, np.zeros_like(t)])
    k = step_kinematics(xy, 0.1)
    assert np.allclose(k.accel_mps2, 1.0)
    assert k.speed_mps[0] == pytest.approx(5.05)
