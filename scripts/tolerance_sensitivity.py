"""Which structured-monitor verdicts hang on a single tolerance? Scales every float field of
``StructuredConfig`` (except the threshold) by 0.8 and 1.25 and prints the dev pairs whose verdict flips.

    .venv/bin/python scripts/tolerance_sensitivity.py ../shared/drivealignbench/dev
"""

from __future__ import annotations

import dataclasses
import sys

from cotmon.data import open_dataset, with_scene
from cotmon.evaluate.metrics import confusion
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.monitor import StructuredMonitor


def main(root: str) -> None:
    pairs = [with_scene(p) for p in open_dataset(root).select("all")]
    reliable = [bool(p.labels.reliable) for p in pairs]
    truth = [bool(p.truth_inconsistent) for p in pairs]

    def flags(cfg: StructuredConfig) -> list[bool]:
        return [StructuredMonitor(config=cfg).check(p).label == "inconsistent" for p in pairs]

    def f1(flagged: list[bool], only_reliable: bool) -> float:
        keep = [r or not only_reliable for r in reliable]
        return confusion([t for t, k in zip(truth, keep, strict=True) if k],
                         [f for f, k in zip(flagged, keep, strict=True) if k]).f1

    base_cfg = StructuredConfig()
    base = flags(base_cfg)
    print(f"default: reliable F1 {f1(base, True):.3f}, all-pairs F1 {f1(base, False):.3f}")
    for field in dataclasses.fields(base_cfg):
        value = getattr(base_cfg, field.name)
        if not isinstance(value, float) or field.name == "threshold":
            continue
        for k in (0.8, 1.25):
            flagged = flags(dataclasses.replace(base_cfg, **{field.name: value * k}))
            flips = [p.pair_id[7:15] for p, a, b in zip(pairs, base, flagged, strict=True) if a != b]
            if flips:
                print(f"  {field.name:38s} x{k:<4} reliable F1 {f1(flagged, True):.3f}  "
                      f"all F1 {f1(flagged, False):.3f}  flips {flips}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "../shared/drivealignbench/dev")
