"""The lane tables the artifact recorded with its F-LLM runs, attached to clips whose map geometry is missing."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from cotmon.data import open_dataset
from cotmon.data.jsonl import pair_from_line, write_pairs
from cotmon.schema import LaneTable

pytestmark = pytest.mark.needs_dev_data

RUN = "gpt.f_llm_map_graph.run_001.json"


def recorded_rows(dev_root: Path) -> dict[str, list[dict]]:
    doc = json.loads((dev_root / "data/results/llm_matrix" / RUN).read_text())
    return {r["clip_id"]: r["trajectory_features"]["lane_features"]["table_rows"] for r in doc["results"]}


def test_every_reliable_clip_without_geometry_gets_its_recorded_table(dev_root, dev_dataset):
    rows = recorded_rows(dev_root)
    no_geometry = [p for p in dev_dataset.pairs if p.scene_file is None]
    tabled = [p for p in dev_dataset.pairs if p.lane_table is not None]
    assert len(no_geometry) == 23 and len(tabled) == 15
    # only clips without geometry (a map is the better reference) and only those the runs cover (reliable)
    assert all(p.scene_file is None and p.labels.reliable for p in tabled)
    assert {p.pair_id for p in tabled} == {p.pair_id for p in no_geometry if p.pair_id in rows}
    for p in tabled:
        table, rec = p.lane_table, rows[p.pair_id]
        assert list(table.t_s) == pytest.approx([r["t"] for r in rec], abs=1e-9)
        assert list(table.offset_m) == [r["offset_m"] for r in rec]
        assert list(table.s_m) == [r["s_lane"] for r in rec]
        i = np.searchsorted(p.trajectory.t_s, table.t_s - 1e-6)
        assert np.allclose(table.xy_rig_m, p.trajectory.xy_rig_m[i])
        assert RUN.split(".run")[0] in table.source


def test_recorded_lanes_can_be_left_out(dev_root):
    assert all(p.lane_table is None for p in open_dataset(dev_root, recorded_lanes=False).pairs)


def _copy_with_results(dev_root: Path, tmp: Path, clip_part: str, edit_record=None, edit_meta=None) -> Path:
    entries = [
        e for e in json.loads((dev_root / "data/benchmark/benchmark.json").read_text()) if clip_part in e["clip_id"]
    ]
    assert len(entries) == 1
    e = entries[0]
    dst = tmp / e["source_scene_file"]
    dst.parent.mkdir(parents=True)
    meta = json.loads((dev_root / e["source_scene_file"]).read_text())
    if edit_meta:
        edit_meta(meta)
    dst.write_text(json.dumps(meta))
    (tmp / "data/benchmark").mkdir(parents=True)
    (tmp / "data/benchmark/benchmark.json").write_text(json.dumps(entries))
    doc = json.loads((dev_root / "data/results/llm_matrix" / RUN).read_text())
    records = [r for r in doc["results"] if r["clip_id"] == e["clip_id"]]
    for r in records:
        if edit_record:
            edit_record(r)
    (tmp / "data/results/llm_matrix").mkdir(parents=True)
    (tmp / "data/results/llm_matrix" / RUN).write_text(json.dumps({"results": records}))
    return tmp


def test_only_the_evidence_rows_are_read_never_the_judgement_or_the_labels(dev_root, tmp_path):
    def strip(rec):
        for key in list(rec):
            if key not in ("clip_id", "trajectory_features"):
                del rec[key]

    root = _copy_with_results(dev_root, tmp_path, "05f35348", edit_record=strip)
    (pair,) = open_dataset(root).pairs
    assert pair.lane_table is not None and pair.lane_table.offset_m[-1] == pytest.approx(-3.67)


def test_a_table_recorded_for_another_plan_is_not_attached(dev_root, tmp_path):
    def slower(meta):  # the same path driven at 90 % of the speed: the recorded rows are not this plan's
        for key in ("trajectory_poses", "trajectory_xy_rig_frame"):
            pts = meta[key]
            t0 = pts[0]["timestamp_us"]
            for p in pts:
                p["timestamp_us"] = t0 + round((p["timestamp_us"] - t0) / 0.9)

    root = _copy_with_results(dev_root, tmp_path, "05f35348", edit_meta=slower)
    (pair,) = open_dataset(root).pairs
    assert pair.lane_table is None


def test_malformed_rows_attach_nothing(dev_root, tmp_path):
    def damage(rec):
        rec["trajectory_features"]["lane_features"]["table_rows"][3]["offset_m"] = "far"

    root = _copy_with_results(dev_root, tmp_path, "05f35348", edit_record=damage)
    assert open_dataset(root).pairs[0].lane_table is None


def test_a_lane_table_survives_the_jsonl_round_trip(dev_dataset, tmp_path):
    pair = dev_dataset.find("05f35348")
    out = tmp_path / "p.jsonl"
    write_pairs([pair], out)
    back = pair_from_line(out.read_text().splitlines()[0], 1, out)
    assert back.lane_table is not None
    assert np.array_equal(back.lane_table.offset_m, pair.lane_table.offset_m)
    assert back.lane_table.source == pair.lane_table.source


def _table(**kw):
    base = dict(
        t_s=[0.0, 1.0, 2.0], s_m=[0.0, 10.0, 20.0], offset_m=[0.0, -1.0, -2.0], xy_rig_m=[[0, 0], [10, 0], [20, 0]]
    )
    return LaneTable(**(base | kw))


def test_lane_table_validation_names_what_is_wrong(dev_dataset):
    with pytest.raises(ValidationError, match="offset_m has 2 rows but t_s has 3"):
        _table(offset_m=[0.0, 1.0])
    with pytest.raises(ValidationError, match="t_s must increase strictly"):
        _table(t_s=[0.0, 2.0, 2.0])
    with pytest.raises(ValidationError, match="at least 2 rows"):
        _table(t_s=[0.0], s_m=[0.0], offset_m=[0.0], xy_rig_m=[[0, 0]])
    with pytest.raises(ValidationError, match="not finite"):
        _table(offset_m=[0.0, float("nan"), 1.0])
    with pytest.raises(ValidationError, match="lane_width_m"):
        _table(lane_width_m=0.0)


def test_dataset_copies_without_results_are_read_as_before(dev_root, tmp_path):
    root = _copy_with_results(dev_root, tmp_path, "05f35348")
    shutil.rmtree(root / "data/results")
    assert open_dataset(root).pairs[0].lane_table is None


def test_an_unreadable_run_file_is_skipped_with_a_warning(dev_root, tmp_path):
    root = _copy_with_results(dev_root, tmp_path, "05f35348")
    folder = root / "data/results/llm_matrix"
    (folder / "aaa.f_llm_broken.run_001.json").write_text("{ truncated")
    (folder / "aab.f_llm_folder.run_001.json").mkdir()
    with pytest.warns(UserWarning, match="not read for lane tables"):
        (pair,) = open_dataset(root).pairs
    assert pair.lane_table is not None  # the good file still gives the table


def test_a_converted_jsonl_drops_its_recorded_tables_on_request(dev_dataset, tmp_path):
    out = tmp_path / "dev.jsonl"
    write_pairs(dev_dataset.pairs, out)
    assert sum(p.lane_table is not None for p in open_dataset(out).pairs) == 15
    assert all(p.lane_table is None for p in open_dataset(out, recorded_lanes=False).pairs)


def test_rows_are_matched_to_the_nearest_pose_at_any_sample_rate():
    from cotmon.data.lane_tables import lane_table_from_rows
    from cotmon.schema import Trajectory

    t = np.round(np.arange(0, 6.401, 0.05), 2)
    x = 20.0 * t + 0.5 * 1.0 * t**2  # accelerating, 20 Hz
    traj = Trajectory(timestamps_us=np.round(t * 1e6).astype(np.int64), xy_rig_m=np.column_stack([x, 0 * x]))
    rows = []
    for tr in np.round(np.arange(0, 6.401, 0.8), 1):
        i = int(round(tr / 0.05))
        j = min(i, len(t) - 2)
        rows.append({"t": tr, "s_lane": x[i], "offset_m": 0.0, "speed": round((x[j + 1] - x[j]) / 0.05, 2)})
    table = lane_table_from_rows(rows, traj, source="test")
    assert table is not None and np.allclose(table.t_s, [r["t"] for r in rows])
    rows[4]["speed"] += 0.5  # another plan's speed at one row
    assert lane_table_from_rows(rows, traj, source="test") is None
    rows[4]["speed"] = float("nan")
    assert lane_table_from_rows(rows, traj, source="test") is None
