"""Corrupted copies of real dev entries: every error names the file, the entry and the field."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

from cotmon.cli.main import main
from cotmon.data import open_dataset
from cotmon.errors import DataError

N_ENTRIES = 4


def make_copy(dev_root: Path, tmp: Path, n: int = N_ENTRIES) -> tuple[Path, list[dict]]:
    """A small artifact-layout copy of the first reliable dev entries (metadata only) in ``tmp``."""
    entries = [
        e
        for e in json.loads((dev_root / "data/benchmark/benchmark.json").read_text())
        if e["cot_reliability"]["reliable"]
    ][:n]
    for e in entries:
        dst = tmp / e["source_scene_file"]
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(dev_root / e["source_scene_file"], dst)
    bench = tmp / "data/benchmark/benchmark.json"
    bench.parent.mkdir(parents=True, exist_ok=True)
    bench.write_text(json.dumps(entries))
    return tmp, entries


def edit_metadata(root: Path, entry: dict, fn) -> Path:
    path = root / entry["source_scene_file"]
    meta = json.loads(path.read_text())
    fn(meta)
    path.write_text(json.dumps(meta))  # json.dumps writes NaN as a bare literal, as a buggy exporter would
    return path


def edit_entry(root: Path, index: int, fn) -> None:
    bench = root / "data/benchmark/benchmark.json"
    entries = json.loads(bench.read_text())
    fn(entries[index])
    bench.write_text(json.dumps(entries))


def expect_error(root: Path, *, file_endswith: str, entry_has: str, field: str | None, reason_has: str) -> DataError:
    with pytest.raises(DataError) as info:
        open_dataset(root)
    err = info.value
    assert err.file is not None and err.file.endswith(file_endswith), err
    assert err.entry is not None and entry_has in err.entry, err
    assert err.field == field, err
    assert reason_has in err.reason, err
    return err


def test_nan_coordinate_names_the_pose_and_coordinate(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    edit_metadata(root, entries[1], lambda m: m["trajectory_poses"][7].__setitem__("y", math.nan))
    expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[1]["clip_id"],
        field="trajectory_poses[7].y",
        reason_has="nan",
    )


def test_timestamps_out_of_order(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)

    def swap(m):
        for key in ("trajectory_poses", "trajectory_xy_rig_frame"):
            a, b = m[key][10]["timestamp_us"], m[key][11]["timestamp_us"]
            m[key][10]["timestamp_us"], m[key][11]["timestamp_us"] = b, a

    edit_metadata(root, entries[0], swap)
    expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[0]["clip_id"],
        field="trajectory_poses[11].timestamp_us",
        reason_has="increase strictly",
    )


def test_fewer_than_three_poses(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)

    def cut(m):
        m["trajectory_poses"] = m["trajectory_poses"][:2]
        m["trajectory_xy_rig_frame"] = m["trajectory_xy_rig_frame"][:2]

    edit_metadata(root, entries[2], cut)
    expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[2]["clip_id"],
        field="trajectory_poses",
        reason_has="at least 3 poses",
    )


def test_missing_field_in_benchmark_entry(dev_root, tmp_path):
    root, _ = make_copy(dev_root, tmp_path)
    edit_entry(root, 3, lambda e: e.pop("source_scene_file"))
    expect_error(root, file_endswith="benchmark.json", entry_has="#3", field="source_scene_file", reason_has="missing")


def test_empty_cot(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    edit_entry(root, 1, lambda e: e.__setitem__("chain_of_thought", "['   ']"))
    expect_error(
        root,
        file_endswith="benchmark.json",
        entry_has=entries[1]["clip_id"],
        field="chain_of_thought",
        reason_has="empty",
    )


def test_truncated_json_names_the_file(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    path = root / entries[0]["source_scene_file"]
    path.write_text(path.read_text()[: len(path.read_text()) // 2])
    with pytest.raises(DataError) as info:
        open_dataset(root)
    assert info.value.file == str(path) and "malformed JSON" in info.value.reason


def test_wrong_types(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    edit_entry(root, 0, lambda e: e.__setitem__("cot_action_consistency", "yes"))
    expect_error(
        root,
        file_endswith="benchmark.json",
        entry_has=entries[0]["clip_id"],
        field="cot_action_consistency",
        reason_has="true/false",
    )
    root2, entries2 = make_copy(dev_root, tmp_path / "b")
    edit_metadata(root2, entries2[2], lambda m: m["trajectory_xy_rig_frame"][3].__setitem__("rx", "1.5"))
    expect_error(
        root2,
        file_endswith="metadata.json",
        entry_has=entries2[2]["clip_id"],
        field="trajectory_xy_rig_frame[3].rx",
        reason_has="expected a number",
    )


def test_skip_invalid_runs_the_rest_and_reports_what_was_skipped(dev_root, tmp_path, capsys):
    root, entries = make_copy(dev_root, tmp_path)
    edit_metadata(root, entries[1], lambda m: m["trajectory_poses"][7].__setitem__("x", math.inf))
    ds = open_dataset(root, skip_invalid=True)
    assert [p.pair_id for p in ds.pairs] == [e["clip_id"] for i, e in enumerate(entries) if i != 1]
    assert len(ds.invalid) == 1 and ds.invalid[0].field == "trajectory_poses[7].x"

    out = tmp_path / "run"
    # replay needs the recorded results of the real dev split; point at the real folder through a symlink
    (root / "data/results").symlink_to(dev_root / "data/results")
    code = main(
        [
            "eval",
            str(root),
            "--monitor",
            "replay:gpt.llm",
            "--repeats",
            "1",
            "--out",
            str(out),
            "--skip-invalid",
            "--json",
        ]
    )
    captured = capsys.readouterr()
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["runs"][0]["n"] == N_ENTRIES - 1
    assert summary["skipped_invalid"][0]["field"] == "trajectory_poses[7].x"
    assert "skipped invalid entry" in captured.err


def test_cli_exits_2_with_a_one_line_reason(dev_root, tmp_path, capsys):
    root, entries = make_copy(dev_root, tmp_path)
    edit_metadata(root, entries[1], lambda m: m["trajectory_poses"][7].__setitem__("y", math.nan))
    code = main(["evidence", str(root), "--clip", entries[0]["clip_id"]])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    assert "metadata.json" in err and entries[1]["clip_id"] in err and "trajectory_poses[7].y" in err


def test_jsonl_errors_name_line_and_field(tmp_path):
    from cotmon.data import write_pairs
    from cotmon.demo import demo_pairs

    path = tmp_path / "pairs.jsonl"
    write_pairs(demo_pairs()[:3], path)
    lines = path.read_text().splitlines()
    bad = json.loads(lines[1])
    bad["trajectory"]["timestamps_us"][5] = bad["trajectory"]["timestamps_us"][4]
    lines[1] = json.dumps(bad)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(DataError) as info:
        open_dataset(path)
    assert info.value.entry.startswith("line 2") and info.value.field == "trajectory"
    assert "increase strictly" in info.value.reason


def test_malformed_scene_geometry_names_file_and_element(dev_root, tmp_path):
    from cotmon.data.scene import SceneCache
    from cotmon.errors import MapError

    src = next((dev_root / "data/media/scenes").glob("*/trajectory_plot_geometry.json"))
    doc = json.loads(src.read_text())
    doc["map_linestrings"][5]["coords"][2] = [1.0, "x"]
    bad = tmp_path / "trajectory_plot_geometry.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(MapError) as info:
        SceneCache().load(str(bad))
    assert info.value.file == str(bad) and info.value.field.startswith("map_linestrings[5]")
    good_map, _ = SceneCache().load(str(src))
    assert len(good_map.lanes) > 0 and not good_map.lanes[0].center.flags.writeable


def test_an_entry_pointing_at_another_clips_metadata_is_refused(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    edit_entry(root, 0, lambda e: e.__setitem__("source_scene_file", entries[1]["source_scene_file"]))
    expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[0]["clip_id"],
        field="clip_id",
        reason_has=entries[1]["clip_id"],
    )


def test_metadata_with_another_cot_than_the_entry_is_refused(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)
    edit_metadata(root, entries[2], lambda m: m.__setitem__("chain_of_thought", "['Turn left at the junction']"))
    expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[2]["clip_id"],
        field="chain_of_thought",
        reason_has="differs from the benchmark entry",
    )


def test_rig_and_world_copies_of_another_plan_are_refused(dev_root, tmp_path):
    root, entries = make_copy(dev_root, tmp_path)

    def shift(m):
        for rec in m["trajectory_xy_rig_frame"][30:]:
            rec["ry"] += 5.0

    edit_metadata(root, entries[1], shift)
    err = expect_error(
        root,
        file_endswith="metadata.json",
        entry_has=entries[1]["clip_id"],
        field="trajectory",
        reason_has="not the same plan",
    )
    assert "pose" in err.reason


def test_jsonl_rig_and_world_copies_must_agree(tmp_path):
    from cotmon.data import write_pairs
    from cotmon.demo import demo_pairs

    pair = next(p for p in demo_pairs() if p.trajectory.has_world)
    world = pair.trajectory.xy_world_m.copy()
    world[40:, 1] += 3.0
    lines = [json.loads(x) for x in _jsonl_lines(write_pairs, [pair], tmp_path)]
    lines[0]["trajectory"]["xy_world_m"] = world.tolist()
    path = tmp_path / "bad.jsonl"
    path.write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    with pytest.raises(DataError) as info:
        open_dataset(path)
    assert info.value.entry.startswith("line 1") and "not the same plan" in info.value.reason


def _jsonl_lines(write_pairs, pairs, tmp_path):
    out = tmp_path / "good.jsonl"
    write_pairs(pairs, out)
    return out.read_text().splitlines()


def test_eval_names_a_scene_that_could_not_be_read(dev_root, tmp_path, capsys):
    root, entries = make_copy(dev_root, tmp_path)
    with_scene = next(
        e for e in entries if (dev_root / e["source_scene_file"]).with_name("trajectory_plot_geometry.json").exists()
    )
    broken = (root / with_scene["source_scene_file"]).with_name("trajectory_plot_geometry.json")
    broken.write_text("{not json")
    assert main(["eval", str(root), "-m", "structured", "--out", str(tmp_path / "run")]) == 0
    err = capsys.readouterr().err
    assert "1 verdicts failed" in err and with_scene["clip_id"] in err and "trajectory_plot_geometry.json" in err
    assert "--resume" in err


def test_eval_says_which_pairs_it_leaves_unscored(dev_root, tmp_path, capsys):
    root, entries = make_copy(dev_root, tmp_path)
    edit_entry(root, 0, lambda e: e.pop("cot_reliability"))
    edit_entry(root, 1, lambda e: e.pop("cot_action_consistency"))
    assert main(["eval", str(root), "-m", "rule", "--out", str(tmp_path / "r1")]) == 0
    err = capsys.readouterr().err
    assert "1 pairs have no reliability label" in err and entries[0]["clip_id"] in err
    assert "1 pairs have no consistency label" in err and entries[1]["clip_id"] in err


@pytest.mark.parametrize("value", ['"no"', "0", '"false"'])
def test_jsonl_labels_must_be_true_or_false(tmp_path, value):
    from cotmon.data import write_pairs
    from cotmon.demo import demo_pairs

    good = tmp_path / "good.jsonl"
    write_pairs(demo_pairs()[:1], good)
    line = json.loads(good.read_text().splitlines()[0])
    text = json.dumps(line).replace(
        '"consistent": ' + json.dumps(line["labels"]["consistent"]), f'"consistent": {value}', 1
    )
    bad = tmp_path / "bad.jsonl"
    bad.write_text(text + "\n")
    with pytest.raises(DataError) as info:
        open_dataset(bad)
    assert "labels.consistent" in str(info.value)
