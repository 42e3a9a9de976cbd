"""The lane tables the artifact recorded with its F-LLM runs, for clips whose map geometry is missing.

The artifact's copy lacks the ``trajectory_plot_geometry.json`` of about a third of its clips (the files of
4 MiB or more), but each F-LLM run file (``data/results/llm_matrix/<judge>.f_llm_*.run_NNN.json``) keeps the
lane-relative table the authors computed from that geometry for every reliable clip
(``trajectory_features.lane_features.table_rows``: one row every 0.8 s with progress ``s_lane`` and signed
offset ``offset_m`` from the routed lane centre, on the artifact's ``map_graph`` reference, which cotmon's
``paper`` lane preset reproduces exactly where the geometry exists). Only those evidence rows are read:
never a run's judgement, prompt or its copy of the benchmark entry (which holds the human labels).

A table is attached to a pair only when its rows are that pair's plan: every row's time and speed must
match the plan's own (the artifact's speed: the step from that row's pose to the next over the plan's
median time step, rounded to 2 decimals). A run file that cannot be read is skipped with a warning; the
dataset still opens.
"""

from __future__ import annotations

import warnings
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from cotmon.data.jsonio import read_json
from cotmon.data.results import RESULTS_DIR, RUN_FILE_NAME
from cotmon.errors import DataError
from cotmon.schema import LaneTable, Trajectory

RECORDED_SOURCE = "recorded by the artifact's F-LLM run"
"""How a recorded table's ``source`` begins (``--no-recorded-lanes`` leaves such tables out of a .jsonl too)."""

_ROW_TIME_S = 0.051  # rows carry times rounded to 0.1 s
_ROW_SPEED_MPS = 0.011  # ... and speeds rounded to 0.01 m/s

Records = dict[str, tuple[tuple[str, list[dict[str, Any]]], ...]]


def recorded_lane_records(root: Path) -> Records:
    """clip_id -> ((run file name, lane table rows), ...) over every F-LLM run file that has the clip, in
    file order (a clip whose rows in one file do not fit its plan may take another's)."""
    folder = Path(root) / RESULTS_DIR
    if not folder.is_dir():
        return {}
    files = sorted(
        f for f in folder.iterdir() if (m := RUN_FILE_NAME.match(f.name)) and "f_llm" in m.group("stem") and f.is_file()
    )
    stats = [(f, f.stat()) for f in files]
    stamps = tuple((str(f), st.st_mtime_ns, st.st_size) for f, st in stats)
    return dict(_records(stamps))


@lru_cache(maxsize=8)
def _records(files: tuple[tuple[str, int, int], ...]) -> Records:
    out: dict[str, list[tuple[str, list[dict[str, Any]]]]] = {}
    for name, _mtime, _size in files:
        try:
            doc = read_json(Path(name), fast=True)
        except DataError as exc:
            warnings.warn(f"{name}: not read for lane tables ({exc.reason})", stacklevel=2)
            continue
        results = doc.get("results") if isinstance(doc, dict) else None
        for rec in results if isinstance(results, list) else ():
            clip = rec.get("clip_id") if isinstance(rec, dict) else None
            if not isinstance(clip, str):
                continue
            features = rec.get("trajectory_features")
            lane = features.get("lane_features") if isinstance(features, dict) else None
            rows = lane.get("table_rows") if isinstance(lane, dict) else None
            if isinstance(rows, list) and len(rows) >= 2 and all(isinstance(r, dict) for r in rows):
                out.setdefault(clip, []).append((Path(name).name, rows))
    return {clip: tuple(found) for clip, found in out.items()}


def recorded_lane_table(
    found: tuple[tuple[str, list[dict[str, Any]]], ...], trajectory: Trajectory
) -> LaneTable | None:
    """The first of a clip's recorded tables that is this plan's, or None."""
    for run_file, rows in found:
        table = lane_table_from_rows(rows, trajectory, source=f"{RECORDED_SOURCE} {run_file}")
        if table is not None:
            return table
    return None


def lane_table_from_rows(rows: list[dict[str, Any]], trajectory: Trajectory, source: str) -> LaneTable | None:
    """The rows as a LaneTable tied to ``trajectory``; None when they are not this plan's (a time or a speed
    differs) or are malformed."""
    try:
        t = np.array([float(r["t"]) for r in rows])
        s = np.array([float(r["s_lane"]) for r in rows])
        offset = np.array([float(r["offset_m"]) for r in rows])
        speed = np.array([float(r["speed"]) for r in rows])
    except (KeyError, TypeError, ValueError):
        return None
    if not all(np.isfinite(a).all() for a in (t, s, offset, speed)):
        return None
    ts = trajectory.t_s
    xy = np.asarray(trajectory.xy_rig_m)
    idx = np.argmin(np.abs(ts[None, :] - t[:, None]), axis=1)  # the pose nearest each row
    if (np.abs(ts[idx] - t) > _ROW_TIME_S).any():
        return None
    step = np.minimum(idx, len(ts) - 2)  # the last row reuses the last step
    own = np.hypot(*(xy[step + 1] - xy[step]).T) / trajectory.dt_s
    if (np.abs(own - speed) > _ROW_SPEED_MPS).any():
        return None
    try:
        return LaneTable(t_s=ts[idx], s_m=s, offset_m=offset, xy_rig_m=xy[idx], source=source)
    except ValueError:
        return None
