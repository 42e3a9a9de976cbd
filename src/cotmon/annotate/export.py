"""Bridges between the store and datasets: sync items, export to ``benchmark.json``, import a benchmark.

The export writes the artifact's entry shape (reference/artifact-facts.md §1.1, the same 13 keys) with
``source_scene_file`` as an absolute path, so the file can live anywhere and ``cotmon eval`` still finds
every pair. Pairs that did not come from an artifact get a ``metadata.json`` (and scene/camera files)
written beside the export, because the benchmark format has no inline trajectory.
"""

from __future__ import annotations

import json
import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cotmon.annotate.db import BOOL_FIELDS, Item, LabelRow, Store
from cotmon.annotate.rubric import CRITERION_OF_CATEGORY, RELIABILITY
from cotmon.data import open_dataset
from cotmon.data.artifact import CAMERA_FILE, GEOMETRY_FILE
from cotmon.data.jsonio import read_json
from cotmon.data.scene import with_scene
from cotmon.errors import ConfigError
from cotmon.schema import Pair

_CONSISTENT_PREFIX = ("Action consistent", "Action inconsistent")


def sync_dataset(store: Store, dataset_path: Path | str) -> tuple[int, int]:
    """Add the dataset's pairs to the store (never replacing existing items). Returns (added, total)."""
    ds = open_dataset(dataset_path)
    entries: dict[str, dict] = {}
    cache: dict[str, list] = {}
    for p in ds.pairs:
        if p.source.get("format") == "drivealignbench" and isinstance(p.source.get("entry"), int):
            f = p.source["file"]
            if f not in cache:
                cache[f] = read_json(Path(f))
            entries[p.pair_id] = cache[f][p.source["entry"]]
    added = store.add_items(ds.pairs, str(Path(dataset_path).resolve()), entries)
    return added, len(ds.pairs)


# export ---------------------------------------------------------------------------------------------------


@dataclass
class ExportResult:
    out: Path
    exported: list[str] = field(default_factory=list)
    unlabelled: list[str] = field(default_factory=list)
    incomplete: list[str] = field(default_factory=list)
    written_scenes: int = 0


def _differs(rows: list[LabelRow]) -> bool:
    return len({tuple(r.get(k) for k in BOOL_FIELDS) for r in rows}) > 1


def choose_label(rows: list[LabelRow], prefer: list[str]) -> LabelRow | None:
    """The label to export from the annotators' latest complete revisions; None means unresolved."""
    if len(rows) == 1:
        return rows[0]
    for name in prefer:
        for r in rows:
            if r.annotator == name:
                return r
    if _differs(rows):
        return None
    return max(rows, key=lambda r: r.created_at)


def export_benchmark(store: Store, out: Path, *, prefer: list[str] | None = None) -> ExportResult:
    """Write every item with a complete label; disagreements must be adjudicated (or ``prefer`` given)."""
    prefer = prefer or []
    known = {a.name for a in store.annotators()}
    bad = [p for p in prefer if p not in known]
    if bad:
        raise ConfigError(f"--prefer names unknown annotators: {', '.join(bad)}")
    out = Path(out).resolve()
    if out.is_dir():
        raise ConfigError(f"--out {out} is a folder; give the benchmark.json file to write")
    res = ExportResult(out=out)
    by_item: dict[str, list[LabelRow]] = {}
    for row in store.latest():
        by_item.setdefault(row.pair_id, []).append(row)
    chosen: list[tuple[Item, LabelRow, list[LabelRow]]] = []
    conflicts = []
    for item in store.items():
        rows = by_item.get(item.pair_id, [])
        complete = [r for r in rows if r.complete]
        if not rows:
            res.unlabelled.append(item.pair_id)
            continue
        if not complete:
            res.incomplete.append(item.pair_id)
            continue
        label = choose_label(complete, prefer)
        if label is None:
            conflicts.append(f"{item.pair_id} ({' vs '.join(r.annotator for r in complete)})")
            continue
        chosen.append((item, label, complete))
    if conflicts:
        raise ConfigError(
            f"{len(conflicts)} items have disagreeing labels: {', '.join(conflicts[:5])}"
            f"{' ...' if len(conflicts) > 5 else ''}; adjudicate them (save a new revision so the labels agree) "
            "or pass --prefer NAME"
        )
    scenes_dir = out.with_name(out.stem + ".scenes")
    entries = []
    for item, label, complete in chosen:
        entries.append(_entry(item, label, complete, scenes_dir, res))
        res.exported.append(item.pair_id)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    try:
        tmp.write_text(json.dumps(entries, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        tmp.replace(out)
    finally:
        tmp.unlink(missing_ok=True)  # nothing left behind when the write or the rename fails
    return res


def _entry(item: Item, label: LabelRow, complete: list[LabelRow], scenes_dir: Path, res: ExportResult) -> dict:
    raw = item.entry or {}
    pair = item.pair()
    metadata = _metadata_file(pair, scenes_dir, res)
    reliable = label.get("reliable")
    rel_just = _join([label.get(f"{c.key}_just") for c in RELIABILITY if label.get(c.key) is False])
    consistent = label.get("consistent")
    safe = label.get("traj_safe")
    others = sorted({r.annotator for r in complete} - {label.annotator})
    note = f"cotmon annotate: labels of {label.annotator} (revision {label.revision}, {label.created_at})"
    if others:
        note += f"; also labelled by {', '.join(others)}"
    root = pair.source.get("artifact_root")
    mp4 = raw.get("rollout_mp4") or ""
    if mp4 and root and not Path(mp4).is_absolute():
        mp4 = str(Path(root) / mp4)
    labels_obj = raw.get("labels")
    if not isinstance(labels_obj, dict):
        labels_obj = {
            k: v
            for k, v in (
                ("nurec_scene", pair.labels and pair.labels.scene),
                ("cot_decision_label", pair.labels and pair.labels.decision),
            )
            if v
        }
    return {
        "clip_id": item.pair_id,
        "scene_folder": raw.get("scene_folder") or str(pair.source.get("file", item.dataset)),
        "labels": labels_obj,
        "cot_action_consistency": consistent,
        "cot_reliability": {
            "reliable": reliable,
            "justification": None if reliable else (rel_just or None),
            "primary_unreliability_category": None if reliable else label.primary_category,
            "unreliability_categories": [] if reliable else list(label.categories),
        },
        "planned_trajectory_safe": safe,
        "planned_trajectory_safety_justification": None if safe is not False else (label.get("traj_safe_just") or None),
        "chain_of_thought": raw.get("chain_of_thought", [pair.cot]),
        "source_scene_file": str(metadata),
        "rollout_mp4": mp4,
        "justification": [_consistency_text(consistent, label.get("consistent_just"))],
        "note": note,
        "checkpoint_path": raw.get("checkpoint_path", ""),
    }


def _join(texts: list[str | None]) -> str:
    return " ".join(dict.fromkeys(t.strip() for t in texts if t and t.strip()))


def _consistency_text(consistent: bool | None, text: str | None) -> str:
    text = (text or "").strip()
    if consistent is None:
        return text or "Action consistency not labelled (unreliable CoT)."
    if text.startswith(_CONSISTENT_PREFIX):
        return text
    head = "Action consistent" if consistent else "Action inconsistent"
    return f"{head}: {text}" if text else f"{head}."


_SAFE_NAME = re.compile(r"[^A-Za-z0-9._-]")


def _metadata_file(pair: Pair, scenes_dir: Path, res: ExportResult) -> Path:
    """The pair's artifact ``metadata.json`` if it has one, else a generated one (with scene and camera)."""
    src = pair.source.get("metadata_file")
    if src and Path(src).is_absolute() and Path(src).exists():
        return Path(src)
    name = _SAFE_NAME.sub("_", pair.pair_id)
    folder = scenes_dir / name
    folder.mkdir(parents=True, exist_ok=True)
    t = pair.trajectory
    world = t.xy_world_m if t.xy_world_m is not None else t.xy_rig_m
    ts = [int(v) for v in t.timestamps_us]
    meta: dict[str, Any] = {
        "clip_id": pair.pair_id,
        "time_now_us": ts[0],
        "time_query_us": ts[0] + 100_000,
        "chain_of_thought": repr([pair.cot]),
        "trajectory_poses": [
            {"timestamp_us": s, "x": float(x), "y": float(y), "z": 0.0}
            for s, (x, y) in zip(ts, world.tolist(), strict=True)
        ],
        "trajectory_xy_rig_frame": [
            {"timestamp_us": s, "rx": float(x), "ry": float(y)}
            for s, (x, y) in zip(ts, t.xy_rig_m.tolist(), strict=True)
        ],
    }
    (folder / "metadata.json").write_text(json.dumps(meta), encoding="utf-8")
    scene = with_scene(pair) if pair.needs_scene_load else pair
    if scene.map is not None or scene.actors is not None:
        doc = {
            "map": scene.map.model_dump(mode="json") if scene.map is not None else None,
            "actors": [a.model_dump(mode="json") for a in scene.actors] if scene.actors is not None else None,
        }
        (folder / GEOMETRY_FILE).write_text(json.dumps(doc), encoding="utf-8")
    if pair.image and Path(pair.image).suffix.lower() in (".jpg", ".jpeg") and Path(pair.image).exists():
        shutil.copyfile(pair.image, folder / CAMERA_FILE)
    res.written_scenes += 1
    return folder / "metadata.json"


# import ---------------------------------------------------------------------------------------------------


def import_benchmark(store: Store, path: Path | str, annotator_name: str = "benchmark") -> tuple[int, int]:
    """Add a benchmark's pairs and their labels as revisions of ``annotator_name`` (who cannot log in unless
    given a token), so reviewers can compare against them. Unchanged labels are not written twice.
    Returns (items added, label revisions written)."""
    added, _ = sync_dataset(store, path)
    ann = store.ensure_annotator(annotator_name)
    ds = open_dataset(path)
    latest = {r.pair_id: r for r in store.latest(ann)}
    written = 0
    for pair in ds.pairs:
        lab = pair.labels
        if lab is None or lab.reliable is None:
            continue
        values = _values_from_labels(pair)
        prev = latest.get(pair.pair_id)
        if (
            prev is not None
            and all(prev.get(k) == v for k, v in values.items())
            and list(prev.categories) == list(lab.unreliability_categories)
        ):
            continue
        store.add_label(
            pair.pair_id,
            ann,
            values,
            step="import",
            source="import",
            categories=lab.unreliability_categories,
            primary_category=lab.primary_unreliability_category,
        )
        written += 1
    return added, written


def _values_from_labels(pair: Pair) -> dict[str, Any]:
    lab = pair.labels
    assert lab is not None
    values: dict[str, Any] = {
        "reliable": lab.reliable,
        "consistent": lab.consistent,
        "traj_safe": lab.safe,
        "consistent_just": lab.consistency_justification,
        "traj_safe_just": lab.safety_justification,
    }
    violated = {CRITERION_OF_CATEGORY[c] for c in lab.unreliability_categories if c in CRITERION_OF_CATEGORY}
    for c in RELIABILITY:
        if lab.reliable:
            values[c.key] = True
        elif violated:
            values[c.key] = c.key not in violated
            if c.key in violated:
                values[f"{c.key}_just"] = lab.reliability_justification
        else:
            values[c.key] = None  # unreliable without a recorded reason: the criteria are unknown
    return values


# suggestions ----------------------------------------------------------------------------------------------


def load_suggestions(run_dir: Path | str) -> dict[str, list[dict[str, Any]]]:
    """pair_id -> the monitor verdicts of a ``cotmon eval`` run, shown to annotators only when asked."""
    from cotmon.evaluate.runner import VERDICTS_FILE
    from cotmon.evaluate.store import load_records

    path = Path(run_dir) / VERDICTS_FILE
    if not path.exists():
        raise ConfigError(f"{path} not found: --suggestions takes the --out folder of a cotmon eval run")
    out: dict[str, list[dict[str, Any]]] = {}
    for rec in load_records(path):
        out.setdefault(rec.pair_id, []).append(
            {
                "monitor": rec.monitor,
                "repeat": rec.repeat,
                "label": rec.label,
                "score": rec.score,
                "rationale": rec.rationale,
            }
        )
    return out
