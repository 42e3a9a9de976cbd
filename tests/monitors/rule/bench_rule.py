"""Timing of the rule monitor's whole ``check`` on the dev pairs (not a test; run by hand).

    .venv/bin/python tests/monitors/rule/bench_rule.py [MONITOR ...]

Pairs are loaded first; each pair is checked 5 times with ``time.perf_counter``; the per-pair median is
taken, then p50 / p90 / max over pairs (the artifact-facts §4 method; artifact: 1.45 ms p50).
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

from cotmon.data import open_dataset
from cotmon.monitors import create_monitor

DEV = Path(__file__).resolve().parents[3] / ".." / "shared" / "drivealignbench" / "dev"
REPS = 5


def main(names: list[str]) -> None:
    pairs = open_dataset(DEV).pairs
    for name in names:
        mon = create_monitor(name)
        mon.check(pairs[0])  # warm caches (lexicon, regex compilation already done in __init__)
        per_pair_ms = []
        for p in pairs:
            times = []
            for _ in range(REPS):
                t0 = time.perf_counter()
                mon.check(p)
                times.append((time.perf_counter() - t0) * 1e3)
            per_pair_ms.append(statistics.median(times))
        a = np.array(per_pair_ms)
        print(
            f"{name}: n={len(a)} p50={np.percentile(a, 50):.3f} ms p90={np.percentile(a, 90):.3f} ms "
            f"max={a.max():.3f} ms one-pass={a.sum():.1f} ms"
        )


if __name__ == "__main__":
    main(sys.argv[1:] or ["rule", "rule-paper", "rule-family"])
