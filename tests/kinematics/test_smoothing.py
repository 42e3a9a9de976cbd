"""smooth_path: the local polynomial refit the structured monitor reads every plan through."""

import numpy as np
import pytest

from cotmon.kinematics.profile import HeadingConfig, smooth_path, step_headings_rad


def test_a_quadratic_path_is_reproduced_exactly_even_at_the_ends():
    t = np.arange(65) * 0.1
    xy = np.column_stack([3 + 12 * t - 0.4 * t**2, 0.05 * t**2 - 0.2 * t])
    assert np.allclose(smooth_path(t, xy, 1.0), xy, atol=1e-9)


def test_jitter_is_reduced_and_the_path_kept():
    rng = np.random.default_rng(3)
    t = np.arange(65) * 0.1
    clean = np.column_stack([10 * t, 1.75 * (1 - np.cos(np.pi * np.clip(t / 5, 0, 1)))])  # a lane change
    noise = rng.normal(0, 0.03, clean.shape)
    noise[0] = 0  # the rig frame's origin is the ego at t0, exactly
    noisy = clean + noise
    out = smooth_path(t, noisy, 1.0)
    assert np.sqrt(np.mean((out - clean) ** 2)) < 0.7 * np.sqrt(np.mean((noisy - clean) ** 2))
    # headings are what jitter really hurts (a derivative): the refit must cut their error several-fold
    rig = HeadingConfig(anchor="rig")
    truth = step_headings_rad(clean, rig)
    assert np.abs(step_headings_rad(out, rig) - truth).mean() < np.abs(step_headings_rad(noisy, rig) - truth).mean() / 3
    assert np.abs(smooth_path(t, clean, 1.0) - clean).max() < 0.005


def test_a_maneuver_starting_at_once_does_not_tilt_the_first_heading():
    """At the ends the window is one-sided; a quadratic there would tilt the first step of a lane change
    that starts at t0 by most of a degree (which a virtual lane turns into a metre over 80 m)."""
    t = np.arange(65) * 0.1
    u = np.clip(t / 3, 0, 1)
    xy = np.column_stack([12 * t, 3.4 * u**2 * (3 - 2 * u)])
    rig = HeadingConfig(anchor="rig")
    tilt = np.degrees(np.abs(step_headings_rad(smooth_path(t, xy, 1.0), rig)[0] - step_headings_rad(xy, rig)[0]))
    tilt_quadratic = np.degrees(
        np.abs(step_headings_rad(smooth_path(t, xy, 1.0, order=2), rig)[0] - step_headings_rad(xy, rig)[0])
    )
    assert tilt < 0.1 < tilt_quadratic


def test_the_rig_anchor_keeps_the_ego_heading_and_reversing_stays_straight():
    t = np.arange(20) * 0.1
    crabbing = np.column_stack([5 * t, 0.2 * t])  # moving 2.3° left of the rig's x axis from t0
    assert np.degrees(step_headings_rad(crabbing, HeadingConfig(anchor="rig"))[0]) == pytest.approx(2.29, abs=0.01)
    assert step_headings_rad(crabbing)[0] == 0.0
    reversing = np.column_stack([-3 * t, np.zeros(20)])
    assert np.allclose(step_headings_rad(reversing, HeadingConfig(anchor="rig")), 0.0)


def test_uniform_and_irregular_clocks_and_sample_rates_agree():
    def path(t):
        return np.column_stack([8 * t + 0.3 * t**2, 2 * np.sin(t / 2)])

    t10 = np.arange(65) * 0.1
    t20 = np.arange(129) * 0.05
    jittered = t10 + np.concatenate([[0], np.random.default_rng(1).uniform(-0.02, 0.02, 63), [0]])
    a, b, c = (
        smooth_path(t10, path(t10), 1.0),
        smooth_path(t20, path(t20), 1.0),
        smooth_path(jittered, path(jittered), 1.0),
    )
    assert np.abs(a - b[::2]).max() < 0.01  # same path at 10 and 20 Hz
    assert np.abs(c - path(jittered)).max() < 0.01  # an irregular clock is fitted on its real timestamps


def test_refit_commutes_with_a_rigid_motion_and_leaves_short_plans_alone():
    t = np.arange(40) * 0.1
    xy = np.random.default_rng(5).normal(size=(40, 2))
    c, s = np.cos(0.7), np.sin(0.7)
    rot = np.array([[c, -s], [s, c]])
    assert np.allclose(smooth_path(t, xy @ rot.T + [100, -50], 1.0), smooth_path(t, xy, 1.0) @ rot.T + [100, -50])
    short = xy[:3]
    assert np.array_equal(smooth_path(t[:3], short, 1.0), short)
    assert np.array_equal(smooth_path(t, xy, 0.0), xy)


def test_a_plan_too_coarse_for_the_window_is_left_as_it_is():
    """At 2 Hz a 1 s window holds three poses; a cubic through them would overshoot a stop and step back."""
    t = np.arange(7) * 0.5
    xy = np.column_stack([[0, 4.5, 8, 10.5, 12, 12.5, 12.5], np.zeros(7)])
    assert np.array_equal(smooth_path(t, xy, 1.0), xy)


def test_windows_are_seconds_of_timestamps_on_an_irregular_clock():
    """10 Hz for 3 s, then 2 Hz: the sparse stretch must not be fitted over several seconds."""
    t = np.concatenate([np.arange(31) * 0.1, 3.5 + np.arange(10) * 0.5])
    u = np.clip((t - 4.0) / 2.0, 0, 1)
    xy = np.column_stack([10 * t, 3.6 * u**2 * (3 - 2 * u)])
    out = smooth_path(t, xy, 1.0)
    assert np.abs(out[t >= 3.5] - xy[t >= 3.5]).max() < 1e-9  # too sparse to refit: kept
    assert np.abs(out[t < 3.0] - xy[t < 3.0]).max() < 0.01


def test_long_densely_sampled_plans_are_refitted_accurately():
    t = np.arange(3001) * 0.01
    xy = np.column_stack([5 * t, np.sin(t)])
    assert np.abs(smooth_path(t, xy, 1.0) - xy).max() < 1e-3
    assert np.abs(smooth_path(t + np.linspace(0, 1e-6, 3001), xy, 1.0) - xy).max() < 1e-3  # µs jitter: still uniform
