"""How well does each no-map road model reproduce the lane-relative offset where the map is known?

For every pair whose lane reference the structured monitor would use, the lane-relative offset (from the
map) is the reference, and each virtual-lane model — how the road is assumed to bend when there is no
map — is scored by the error of its final lateral offset. No human label is involved, so this can choose
the model without fitting the consistency labels.

    .venv/bin/python scripts/virtual_lane_vs_map.py ../shared/drivealignbench/dev
"""

from __future__ import annotations

import sys

import numpy as np

from cotmon.data import open_dataset, with_scene
from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.facts import (
    _offset_from_road,
    lane_reference_usable,
    smoothed_plan,
    virtual_lane_offsets,
)
from cotmon.monitors.structured.monitor import EGO_EVIDENCE


def offset_models(xy: np.ndarray, h: np.ndarray, cfg: StructuredConfig, dt_s: float) -> dict[str, np.ndarray]:
    """Lateral offsets under each road model: the monitor's own two readings, and three alternatives."""
    ds = np.hypot(*np.diff(xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(ds)])
    kappa = np.diff(h)[ds > cfg.min_step_for_curvature_m] / ds[ds > cfg.min_step_for_curvature_m]
    trimmed = np.sort(kappa)[len(kappa) // 5: len(kappa) - len(kappa) // 5]
    readings = virtual_lane_offsets(xy, h, cfg, dt_s)
    return {
        "straight (raw ego frame)": _offset_from_road(ds, h, np.full_like(s, h[0])),
        "median curvature (default)": readings["median"],
        "endpoints": readings["endpoints"],
        "initial curvature (first 1 s)": _offset_from_road(ds, h, h[0] + np.median(kappa[:10]) * s),
        "trimmed-mean curvature": _offset_from_road(ds, h, h[0] + np.mean(trimmed) * s),
    }


def main(root: str) -> None:
    cfg = StructuredConfig()
    errors: dict[str, list[float]] = {}
    kappa_miss: list[float] = []  # |plan median curvature - route mean curvature| on gentle lane-keeping routes
    for pair in open_dataset(root).select("all"):
        pair = with_scene(pair)
        if pair.map is None:
            continue
        lane = lane_evidence(pair)
        if not lane_reference_usable(lane, cfg):
            continue
        plan, _ = smoothed_plan(pair, cfg.path_smoothing_s)  # the path the monitor itself reads
        ego = ego_evidence(plan.trajectory, cfg=EGO_EVIDENCE)
        if float(ego.kinematics.step_len_m.sum()) < 20:
            continue
        truth = np.asarray(lane.offset_m) - lane.offset_m[0]
        h, ds = ego.kinematics.heading_rad, ego.kinematics.step_len_m
        route_turn = float(lane.route_heading_rad[-1] - lane.route_heading_rad[0])
        if abs(np.degrees(route_turn)) < cfg.virtual_lane_uncertain_deg and abs(truth[-1]) < 1.0:
            moving = ds > cfg.min_step_for_curvature_m
            plan_kappa = float(np.median(np.diff(h)[moving] / ds[moving]))
            kappa_miss.append(abs(plan_kappa - route_turn / max(float(lane.s_m[-1]), 1.0)))
        models = offset_models(ego.xy_m, ego.kinematics.heading_rad, cfg, ego.kinematics.dt_s)
        for name, offset in models.items():
            errors.setdefault(name, []).append(abs(offset[-1] - truth[-1]))
    n = len(next(iter(errors.values()), []))
    print(f"{n} pairs with a usable lane reference and at least 20 m of path; error of the final lateral offset:")
    for name, e in errors.items():
        a = np.asarray(e)
        print(f"  {name:32s} median {np.median(a):.2f} m  p75 {np.percentile(a, 75):.2f} m  over 1 m: {(a > 1).sum()}/{n}")
    k = np.asarray(kappa_miss) * 1000
    if k.size:
        print(f"{k.size} of them keep their lane on a gentle route (under {cfg.virtual_lane_uncertain_deg:.0f}° of turning, "
              f"final offset under 1 m); the plan's median curvature misses the route's by {np.median(k):.2f}/km "
              f"(median), {np.percentile(k, 75):.2f}/km (p75)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "../shared/drivealignbench/dev")
