"""How many structured verdicts on dev change when random noise is added to every plan?

For each noise size (metres per pose, Gaussian, the t0 pose kept exact as the rig frame's origin; the
world copy gets the same noise turned into the world frame) and 5 seeds, every dev pair is checked again
and compared with its noise-free verdict and with the human label (an abstention counts as not flagged).

    .venv/bin/python scripts/noise_robustness.py ../shared/drivealignbench/dev [SIGMA_M ...]
"""

from __future__ import annotations

import sys

import numpy as np

from cotmon.data import open_dataset, with_scene
from cotmon.monitors import create_monitor
from cotmon.schema import Pair

SEEDS = 5


def noisy(pair: Pair, sigma_m: float, rng: np.random.Generator) -> Pair:
    t = pair.trajectory
    e = rng.normal(0.0, sigma_m, t.xy_rig_m.shape)
    e[0] = 0.0
    update = {"xy_rig_m": t.xy_rig_m + e}
    if t.xy_world_m is not None and t.yaw0_world_rad is not None:
        c, s = np.cos(t.yaw0_world_rad), np.sin(t.yaw0_world_rad)
        update["xy_world_m"] = t.xy_world_m + e @ np.array([[c, s], [-s, c]])
    return pair.model_copy(update={"trajectory": t.model_copy(update=update)})


def main(root: str, sigmas: list[float]) -> None:
    pairs = [with_scene(p) for p in open_dataset(root).pairs]
    monitor = create_monitor("structured")
    base = [monitor.check(p).label for p in pairs]
    human = [p.labels is not None and p.labels.consistent is False for p in pairs]
    print(f"noise-free: {sum((b == 'inconsistent') != h for b, h in zip(base, human, strict=True))} of {len(pairs)} disagree with the human label")
    for sigma in sigmas:
        changed = to_flag = to_abstain = disagree = n = 0
        for seed in range(SEEDS):
            rng = np.random.default_rng(seed)
            for p, b, h in zip(pairs, base, human, strict=True):
                label = monitor.check(noisy(p, sigma, rng)).label
                n += 1
                changed += label != b
                to_flag += label == "inconsistent" and b != "inconsistent"
                to_abstain += label == "abstain" and b != "abstain"
                disagree += (label == "inconsistent") != h
        print(f"{sigma * 1000:4.0f} mm per pose: {changed:3d} of {n} verdicts change ({to_flag} newly inconsistent, "
              f"{to_abstain} newly abstain); {disagree} of {n} disagree with the human label")


if __name__ == "__main__":
    main(sys.argv[1], [float(x) for x in sys.argv[2:]] or [0.003, 0.005, 0.007, 0.01, 0.015, 0.02, 0.03])
