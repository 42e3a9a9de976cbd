"""Reader for the DriveAlignBench artifact layout.

A root holds ``data/benchmark/benchmark.json`` (a list of entries) and ``data/media/scenes/<clip>/``;
entry paths are relative to the root. Trajectories come from each entry's ``metadata.json``; the scene
geometry (``trajectory_plot_geometry.json``) is only located here and read when a monitor needs it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from cotmon.data.cot_text import normalise_cot
from cotmon.data.jsonio import read_json
from cotmon.data.lane_tables import recorded_lane_table
from cotmon.errors import DataError
from cotmon.kinematics.frames import recover_yaw_rad
from cotmon.schema import Labels, Pair, Trajectory

GEOMETRY_FILE = "trajectory_plot_geometry.json"
CAMERA_FILE = "camera_front_wide_120fov.jpg"
BENCHMARK_REL = Path("data/benchmark/benchmark.json")


def find_artifact_root(benchmark_file: Path, entries: list[Any]) -> Path:
    """The folder entry paths are relative to: the artifact root if the file sits in the usual place,
    else the file's own folder."""
    benchmark_file = benchmark_file.resolve()
    candidates = []
    if benchmark_file.parent.name == "benchmark" and benchmark_file.parent.parent.name == "data":
        candidates.append(benchmark_file.parent.parent.parent)
    candidates += [benchmark_file.parent, Path.cwd()]
    probe = next(
        (e.get("source_scene_file") for e in entries if isinstance(e, dict) and e.get("source_scene_file")),
        None,
    )
    if probe and Path(probe).is_absolute():
        # an exported benchmark names scene files absolutely: ROOT/data/media/scenes/<clip>/metadata.json
        parts = Path(probe).parents
        if len(parts) > 4 and (parts[1].name, parts[2].name, parts[3].name) == ("scenes", "media", "data"):
            return parts[4]
    if probe:
        for c in candidates:
            if (c / probe).exists():
                return c
    return candidates[0]


def read_benchmark(benchmark_file: Path) -> tuple[Path, list[Any]]:
    entries = read_json(benchmark_file)
    if not isinstance(entries, list):
        raise DataError(f"expected a JSON list of entries, got {type(entries).__name__}", file=str(benchmark_file))
    return find_artifact_root(benchmark_file, entries), entries


def entry_id(entry: Any, index: int) -> str:
    if isinstance(entry, dict) and isinstance(entry.get("clip_id"), str):
        return f"#{index} ({entry['clip_id']})"
    return f"#{index}"


def pair_from_entry(
    entry: Any,
    index: int,
    root: Path,
    benchmark_file: Path,
    lane_records: Mapping[str, tuple[tuple[str, list[dict[str, Any]]], ...]] | None = None,
) -> Pair:
    """Build a validated Pair from one benchmark entry; raises DataError naming file, entry and field.

    ``lane_records`` (data.lane_tables.recorded_lane_records): where the clip's map geometry is missing, the
    lane table the artifact recorded for it is attached as ``lane_table`` (if its rows are this plan's)."""
    bf = str(benchmark_file)
    eid = entry_id(entry, index)
    if not isinstance(entry, dict):
        raise DataError(f"expected an object, got {type(entry).__name__}", file=bf, entry=eid)

    clip_id = _require(entry, "clip_id", str, bf, eid)
    try:
        cot = normalise_cot(_require(entry, "chain_of_thought", (str, list), bf, eid))
    except TypeError as exc:
        raise DataError(str(exc), file=bf, entry=eid, field="chain_of_thought") from None
    if not cot:
        raise DataError("the chain-of-thought is empty", file=bf, entry=eid, field="chain_of_thought")

    scene_rel = _require(entry, "source_scene_file", str, bf, eid)
    metadata_path = root / scene_rel
    trajectory = trajectory_from_metadata(metadata_path, clip_id, cot)
    scene_dir = metadata_path.parent
    geometry = scene_dir / GEOMETRY_FILE
    image = scene_dir / CAMERA_FILE

    labels = labels_from_entry(entry, bf, eid)
    lane_table = None
    if lane_records and not geometry.exists() and clip_id in lane_records:
        lane_table = recorded_lane_table(lane_records[clip_id], trajectory)
    try:
        return Pair(
            pair_id=clip_id,
            cot=cot,
            trajectory=trajectory,
            labels=labels,
            image=str(image) if image.exists() else None,
            scene_file=str(geometry) if geometry.exists() else None,
            lane_table=lane_table,
            source={
                "format": "drivealignbench",
                "artifact_root": str(root),
                "file": bf,
                "entry": index,
                "metadata_file": str(metadata_path),
                "cot_raw": entry["chain_of_thought"],
            },
        )
    except ValidationError as exc:
        raise _wrap(exc, bf, eid) from None


def labels_from_entry(entry: dict[str, Any], file: str, eid: str) -> Labels:
    rel = entry.get("cot_reliability")
    if rel is not None and not isinstance(rel, dict):
        raise DataError(f"expected an object, got {type(rel).__name__}", file=file, entry=eid, field="cot_reliability")
    rel = rel or {}
    reliable = _optional_bool(rel, "reliable", file, eid, "cot_reliability.reliable")
    consistent = _optional_bool(entry, "cot_action_consistency", file, eid, "cot_action_consistency")
    safe = _optional_bool(entry, "planned_trajectory_safe", file, eid, "planned_trajectory_safe")
    cats = rel.get("unreliability_categories") or []
    if not isinstance(cats, list) or not all(isinstance(c, str) for c in cats):
        raise DataError(
            "expected a list of strings", file=file, entry=eid, field="cot_reliability.unreliability_categories"
        )
    justification = entry.get("justification")
    if isinstance(justification, list):
        justification = " ".join(str(j) for j in justification)
    labels_obj = entry.get("labels") if isinstance(entry.get("labels"), dict) else {}
    return Labels(
        consistent=consistent,
        consistency_justification=justification if isinstance(justification, str) else None,
        reliable=reliable,
        unreliability_categories=tuple(cats),
        primary_unreliability_category=rel.get("primary_unreliability_category"),
        reliability_justification=rel.get("justification"),
        safe=safe,
        safety_justification=entry.get("planned_trajectory_safety_justification"),
        decision=labels_obj.get("cot_decision_label"),
        scene=labels_obj.get("nurec_scene"),
    )


def trajectory_from_metadata(path: Path, clip_id: str, cot: str | None = None) -> Trajectory:
    """World and rig copies of the plan from ``metadata.json``, with the t0 world yaw recovered exactly.

    The file must be the entry's own: its ``clip_id`` and (given ``cot``) its chain-of-thought must match
    the benchmark entry's, so a mistyped ``source_scene_file`` cannot score one clip on another's plan."""
    meta = read_json(path)
    f = str(path)
    if not isinstance(meta, dict):
        raise DataError(f"expected an object, got {type(meta).__name__}", file=f, entry=clip_id)
    if "clip_id" in meta and meta["clip_id"] != clip_id:
        raise DataError(
            f"this metadata is clip {_describe(meta['clip_id'])}, not the entry's {clip_id}",
            file=f,
            entry=clip_id,
            field="clip_id",
        )
    if cot is not None and "chain_of_thought" in meta:
        try:
            own = normalise_cot(meta["chain_of_thought"])
        except TypeError as exc:
            raise DataError(str(exc), file=f, entry=clip_id, field="chain_of_thought") from None
        if own != cot:
            raise DataError(
                f"differs from the benchmark entry's chain-of-thought ({_describe(own)} here, {_describe(cot)} there)",
                file=f,
                entry=clip_id,
                field="chain_of_thought",
            )
    world_t, world = _points(meta, "trajectory_poses", ("x", "y"), f, clip_id)
    rig_t, rig = _points(meta, "trajectory_xy_rig_frame", ("rx", "ry"), f, clip_id)
    if len(rig) != len(world):
        raise DataError(
            f"{len(rig)} rig points but {len(world)} world poses",
            file=f,
            entry=clip_id,
            field="trajectory_xy_rig_frame",
        )
    if not np.array_equal(rig_t, world_t):
        i = int(np.argmax(rig_t != world_t))
        raise DataError(
            "timestamps differ from trajectory_poses",
            file=f,
            entry=clip_id,
            field=f"trajectory_xy_rig_frame[{i}].timestamp_us",
        )
    steps = np.diff(world_t)
    if (steps <= 0).any():
        i = int(np.argmax(steps <= 0)) + 1
        raise DataError(
            f"timestamps must increase strictly ({world_t[i]} after {world_t[i - 1]})",
            file=f,
            entry=clip_id,
            field=f"trajectory_poses[{i}].timestamp_us",
        )
    yaw = recover_yaw_rad(world, rig)
    try:
        return Trajectory(timestamps_us=world_t, xy_rig_m=rig, xy_world_m=world, yaw0_world_rad=yaw)
    except ValidationError as exc:
        raise _wrap(exc, f, clip_id, prefix="trajectory") from None


def _points(meta: dict, key: str, coords: tuple[str, str], f: str, eid: str) -> tuple[np.ndarray, np.ndarray]:
    records = meta.get(key)
    if records is None:
        raise DataError("missing field", file=f, entry=eid, field=key)
    if not isinstance(records, list):
        raise DataError(f"expected a list, got {type(records).__name__}", file=f, entry=eid, field=key)
    if len(records) < 3:
        raise DataError(f"a trajectory needs at least 3 poses, got {len(records)}", file=f, entry=eid, field=key)
    ts = np.empty(len(records), dtype=np.int64)
    xy = np.empty((len(records), 2))
    for i, rec in enumerate(records):
        if not isinstance(rec, dict):
            raise DataError(f"expected an object, got {type(rec).__name__}", file=f, entry=eid, field=f"{key}[{i}]")
        t = rec.get("timestamp_us")
        if isinstance(t, bool) or not isinstance(t, int):
            raise DataError(
                f"expected an integer, got {_describe(t)}", file=f, entry=eid, field=f"{key}[{i}].timestamp_us"
            )
        ts[i] = t
        for j, c in enumerate(coords):
            v = rec.get(c)
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise DataError(f"expected a number, got {_describe(v)}", file=f, entry=eid, field=f"{key}[{i}].{c}")
            if not math.isfinite(v):
                raise DataError(f"coordinate is {v}", file=f, entry=eid, field=f"{key}[{i}].{c}")
            xy[i, j] = v
    return ts, xy


def _describe(v: Any) -> str:
    return "nothing (missing)" if v is None else f"{type(v).__name__} {v!r}"[:80]


def _require(obj: dict, key: str, types: type | tuple[type, ...], file: str, eid: str) -> Any:
    if key not in obj:
        raise DataError("missing field", file=file, entry=eid, field=key)
    value = obj[key]
    if not isinstance(value, types):
        names = " or ".join(t.__name__ for t in (types if isinstance(types, tuple) else (types,)))
        raise DataError(f"expected {names}, got {_describe(value)}", file=file, entry=eid, field=key)
    return value


def _optional_bool(obj: dict, key: str, file: str, eid: str, field: str) -> bool | None:
    v = obj.get(key)
    if v is None or isinstance(v, bool):
        return v
    raise DataError(f"expected true/false, got {_describe(v)}", file=file, entry=eid, field=field)


def _wrap(exc: ValidationError, file: str, eid: str, prefix: str = "") -> DataError:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    field = f"{prefix}.{loc}" if prefix and loc else (prefix or loc)
    return DataError(err["msg"].removeprefix("Value error, "), file=file, entry=eid, field=field or None)
