"""How far does centimetre jitter move the no-map lateral reading, with and without the path refit?

For every dev plan of at least 20 m, random jitter (1 cm by default, 8 draws, the t0 pose kept exact as
the rig frame's origin) is added to the poses, and the RMS change of the final offset from the
median-curvature virtual lane is taken. No label is involved.

    .venv/bin/python scripts/jitter_sensitivity.py ../shared/drivealignbench/dev [SIGMA_M]
"""

from __future__ import annotations

import sys

import numpy as np

from cotmon.data import open_dataset
from cotmon.evidence.ego import EgoEvidenceConfig, ego_evidence
from cotmon.kinematics.profile import HeadingConfig
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.facts import smoothed_plan, virtual_lane_offsets
from cotmon.schema import Pair


def final_offset(pair: Pair, window_s: float, anchor: str, cfg: StructuredConfig) -> float:
    plan, _ = smoothed_plan(pair, window_s)
    ego = ego_evidence(plan.trajectory, cfg=EgoEvidenceConfig(heading=HeadingConfig(anchor=anchor)))  # type: ignore[arg-type]
    return float(virtual_lane_offsets(ego.xy_m, ego.kinematics.heading_rad, cfg, ego.kinematics.dt_s)["median"][-1])


def main(root: str, sigma_m: float) -> None:
    cfg = StructuredConfig()
    rng = np.random.default_rng(0)
    pairs = [p for p in open_dataset(root).select("all")
             if np.hypot(*np.diff(p.trajectory.xy_rig_m, axis=0).T).sum() >= 20]
    for label, window_s, anchor in [("poses as given, first-step headings", 0.0, "first_step"),
                                    ("1 s refit, rig-anchored headings (the monitor)", cfg.path_smoothing_s, "rig")]:
        rms = []
        for p in pairs:
            base = final_offset(p, window_s, anchor, cfg)
            moved = []
            for _ in range(8):
                noise = rng.normal(0.0, sigma_m, p.trajectory.xy_rig_m.shape)
                noise[0] = 0.0
                traj = p.trajectory.model_copy(update={"xy_rig_m": p.trajectory.xy_rig_m + noise, "xy_world_m": None})
                moved.append(final_offset(p.model_copy(update={"trajectory": traj}), window_s, anchor, cfg))
            rms.append(float(np.sqrt(np.mean((np.asarray(moved) - base) ** 2))))
        print(f"{label}: {sigma_m * 100:g} cm jitter moves the final no-map offset by {np.median(rms):.2f} m RMS "
              f"(median over {len(pairs)} plans; p90 {np.percentile(rms, 90):.2f} m)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "../shared/drivealignbench/dev",
         float(sys.argv[2]) if len(sys.argv) > 2 else 0.01)
