"""Frenet projection: the one-point fast path agrees with the general one, and offsets have the right sign."""

from __future__ import annotations

import numpy as np
import pytest

from cotmon.maps.projection import Reference, project, project_monotone, project_point


def wiggly_reference(seed: int) -> Reference:
    rng = np.random.default_rng(seed)
    heading = np.cumsum(rng.normal(0.0, 0.15, 80))
    steps = np.stack([np.cos(heading), np.sin(heading)], axis=1) * rng.uniform(0.5, 3.0, (80, 1))
    return Reference.from_xy(np.concatenate([[[0.0, 0.0]], np.cumsum(steps, axis=0)]))


@pytest.mark.parametrize("seed", range(5))
def test_project_point_equals_project_exactly(seed: int) -> None:
    ref = wiggly_reference(seed)
    rng = np.random.default_rng(100 + seed)
    pts = ref.xy_m[rng.integers(0, len(ref.xy_m), 200)] + rng.normal(0.0, 4.0, (200, 2))
    general = project(ref, pts)
    for i, p in enumerate(pts):
        one = project_point(ref, p)
        # the route search compares these values with thresholds, so they must be the same floats
        assert (one.s_m, one.offset_m, one.segment, one.dist_m) == (
            general.s_m[i],
            general.offset_m[i],
            general.segment[i],
            general.dist_m[i],
        )


def test_offset_is_positive_left_of_the_reference_direction() -> None:
    ref = Reference.from_xy(np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]]))
    left, right = project_point(ref, np.array([12.0, 1.5])), project_point(ref, np.array([12.0, -2.0]))
    assert (left.s_m, left.offset_m, left.segment) == (12.0, 1.5, 1)
    assert (right.offset_m, right.dist_m) == (-2.0, 2.0)
    pr = project_monotone(ref, np.array([[1.0, 1.0], [5.0, -1.0]]), back_m=1.0, ahead_m=10.0)
    assert pr.offset_m.tolist() == [1.0, -1.0] and pr.s_m.tolist() == [1.0, 5.0]


def test_a_point_beyond_the_end_clamps_to_the_last_vertex() -> None:
    ref = Reference.from_xy(np.array([[0.0, 0.0], [10.0, 0.0]]))
    pr = project_point(ref, np.array([13.0, 4.0]))
    assert (pr.s_m, pr.dist_m) == (10.0, 5.0)
