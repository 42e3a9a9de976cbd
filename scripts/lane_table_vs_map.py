"""Is a recorded lane table as good a lane reference as the map, where both exist?

The artifact's F-LLM run files keep a lane table for every reliable clip, also those whose map geometry our
copy has. For those, the structured monitor is run twice: on the map (cotmon's own route), and on the
recorded table alone (the map taken away). The verdicts that differ, and how far the final offsets from the
two references disagree, say how much the no-map clips can lean on their tables. The human labels are
printed beside the verdicts; nothing here is fitted to them.

    .venv/bin/python scripts/lane_table_vs_map.py ../shared/drivealignbench/dev
"""

from __future__ import annotations

import sys

import numpy as np

from cotmon.data import open_dataset, with_scene
from cotmon.data.lane_tables import recorded_lane_records, recorded_lane_table
from cotmon.evidence.lane import lane_evidence
from cotmon.monitors import create_monitor


def main(root: str) -> None:
    ds = open_dataset(root)
    records = recorded_lane_records(ds.root)
    mon = create_monitor("structured")
    n = same = 0
    gaps = []
    for pair in ds.select("reliable"):
        if pair.scene_file is None or pair.pair_id not in records:
            continue
        table = recorded_lane_table(records[pair.pair_id], pair.trajectory)
        if table is None:
            print(f"{pair.pair_id}: the recorded rows are not this plan's")
            continue
        on_map = with_scene(pair)
        on_table = pair.model_copy(update={"scene_file": None, "lane_table": table})
        a, b = mon.check(on_map), mon.check(on_table)
        lm, lt = lane_evidence(on_map), lane_evidence(on_table)
        if lm.available and lt.available:
            gaps.append(abs(float(lm.delta_offset_m[-1]) - float(lt.delta_offset_m[-1])))
        n += 1
        same += a.label == b.label
        if a.label != b.label:
            truth = "consistent" if pair.labels.consistent else "inconsistent"
            print(f"{pair.pair_id[7:15]}  map: {a.label:12}  table: {b.label:12}  human: {truth}")
            print(f"    table: {b.rationale}")
    print(f"{same} of {n} reliable clips with geometry get the same verdict from their recorded lane table alone")
    if gaps:
        g = np.array(gaps)
        print(
            f"final offset change from t0, map route vs recorded table: median {np.median(g):.2f} m, "
            f"p90 {np.quantile(g, 0.9):.2f} m, max {g.max():.2f} m over {len(g)} clips"
        )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "../shared/drivealignbench/dev")
