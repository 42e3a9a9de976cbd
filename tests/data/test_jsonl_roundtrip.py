import json

import jsonschema
import numpy as np

from cotmon.cli.main import main
from cotmon.data import open_dataset, pair_json_schema, with_scene, write_pairs
from cotmon.demo import demo_pairs


def test_artifact_to_jsonl_keeps_every_pair(dev_dataset, tmp_path):
    path = tmp_path / "dev.jsonl"
    write_pairs(dev_dataset.pairs, path)
    back = open_dataset(path)
    assert [p.pair_id for p in back.pairs] == [p.pair_id for p in dev_dataset.pairs]
    for a, b in zip(dev_dataset.pairs, back.pairs, strict=True):
        assert a.cot == b.cot
        assert np.array_equal(a.trajectory.xy_rig_m, b.trajectory.xy_rig_m)
        assert np.array_equal(a.trajectory.timestamps_us, b.trajectory.timestamps_us)
        assert a.trajectory.yaw0_world_rad == b.trajectory.yaw0_world_rad
        assert a.labels == b.labels
        assert a.scene_file == b.scene_file and a.image == b.image


def test_jsonl_lines_validate_against_the_exported_schema(tmp_path):
    path = tmp_path / "demo.jsonl"
    write_pairs(demo_pairs(), path)
    validator = jsonschema.Draft202012Validator(pair_json_schema())
    for line in path.read_text().splitlines():
        validator.validate(json.loads(line))


def test_inline_maps_and_topology_round_trip(tmp_path):
    pairs = demo_pairs()
    path = tmp_path / "demo.jsonl"
    write_pairs(pairs, path)
    back = open_dataset(path)
    junction = next(p for p in back.pairs if "turn-left" in p.pair_id)
    assert junction.map.has_topology
    approach = next(lane for lane in junction.map.lanes if lane.id == "approach")
    assert approach.successors == ("through", "left_turn", "right_turn")
    original = next(p for p in pairs if p.pair_id == junction.pair_id)
    assert np.allclose(approach.center, next(la for la in original.map.lanes if la.id == "approach").center)


def test_scene_file_reference_survives_conversion(dev_dataset, tmp_path):
    path = tmp_path / "dev.jsonl"
    write_pairs(dev_dataset.pairs, path)
    back = open_dataset(path)
    p = next(p for p in back.pairs if p.scene_file)
    assert len(with_scene(p).map.lanes) == len(with_scene(dev_dataset.get(p.pair_id)).map.lanes)


def test_replay_verdicts_are_the_same_from_jsonl(dev_root, tmp_path):
    jsonl = tmp_path / "dev.jsonl"
    assert main(["convert", str(dev_root), "--out", str(jsonl)]) == 0
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["eval", str(dev_root), "-m", "replay:kimi.llm", "--out", str(a), "--json"]) == 0
    assert main(["eval", str(jsonl), "-m", "replay:kimi.llm", "--out", str(b), "--json"]) == 0

    def verdicts(d):
        return sorted(
            (r["repeat"], r["pair_id"], r["label"], r["score"])
            for r in map(json.loads, (d / "verdicts.jsonl").read_text().splitlines())
        )

    assert verdicts(a) == verdicts(b) and len(verdicts(a)) == 3 * 40


def test_schema_command_prints_a_versioned_json_schema(capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema["$schema"].endswith("2020-12/schema")
    assert "1." in schema["title"] and "trajectory" in schema["properties"]
