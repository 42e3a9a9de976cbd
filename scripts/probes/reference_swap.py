"""Run a review with another lane reference in place of every map it loads.

    .venv/bin/python scripts/probes/reference_swap.py table scripts/probes/blackbox/cases_w.py -v
    .venv/bin/python scripts/probes/reference_swap.py none  scripts/probes/blackbox/cases_w.py -v

``table``: each map is replaced by the lane table the artifact's reference (``--lane-preset paper``) gives
on it, the kind of table the artifact's F-LLM runs recorded for the clips whose geometry is missing;
``none``: the map is dropped (the plan is read against a virtual lane). Reviews that load dev scenes
through ``with_scene`` (W, Y, Z) then say how a clip without geometry fares with and without its table.
"""

from __future__ import annotations

import runpy
import sys

import numpy as np

import cotmon.data as data
import cotmon.data.scene as scene
from cotmon.evidence.lane import lane_evidence
from cotmon.schema import LaneTable, Pair

_load = scene.with_scene


def _table_of(pair: Pair) -> LaneTable | None:
    lane = lane_evidence(pair, "paper")
    if not lane.available:
        return None
    t = np.array([r["t"] for r in lane.rows])
    idx = np.clip(np.searchsorted(pair.trajectory.t_s, t - 0.051), 0, pair.trajectory.n_poses - 1)
    return LaneTable(
        t_s=pair.trajectory.t_s[idx],
        s_m=[r["s_lane"] for r in lane.rows],
        offset_m=[r["offset_m"] for r in lane.rows],
        xy_rig_m=np.asarray(pair.trajectory.xy_rig_m)[idx],
        source="the paper preset's table of the map",
    )


def main() -> None:
    mode, review, *args = sys.argv[1:]
    if mode not in ("table", "none"):
        raise SystemExit("usage: reference_swap.py table|none REVIEW.py [ARGS]")

    def swapped(pair: Pair, *a, **k) -> Pair:
        p = _load(pair, *a, **k)
        if p.map is None:
            return p
        table = _table_of(p) if mode == "table" else None
        return p.model_copy(update={"map": None, "actors": None, "scene_file": None, "lane_table": table})

    scene.with_scene = data.with_scene = swapped
    sys.argv = [review, *args]
    runpy.run_path(review, run_name="__main__")


if __name__ == "__main__":
    main()
