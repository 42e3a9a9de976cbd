import json

import numpy as np
import pytest

from cotmon.data import normalise_cot, open_dataset
from cotmon.kinematics import rig_from_world


def test_dev_split_reads_every_entry_with_labels(dev_dataset):
    assert len(dev_dataset.pairs) == 60
    assert len(dev_dataset.select("reliable")) == 40
    assert all(p.labels is not None and p.labels.consistent is not None for p in dev_dataset.pairs)
    assert len({p.pair_id for p in dev_dataset.pairs}) == 60


def test_benchmark_json_path_and_root_give_the_same_pairs(dev_root, dev_dataset):
    via_file = open_dataset(dev_root / "data" / "benchmark" / "benchmark.json")
    assert [p.pair_id for p in via_file.pairs] == [p.pair_id for p in dev_dataset.pairs]
    assert via_file.root == dev_dataset.root


def test_cot_is_normalised_from_both_artifact_forms(dev_root, dev_dataset):
    raw = json.loads((dev_root / "data/benchmark/benchmark.json").read_text())
    kinds = {type(e["chain_of_thought"]).__name__ for e in raw}
    assert kinds == {"str", "list"}  # the split exercises both forms
    for entry in raw:
        pair = dev_dataset.get(entry["clip_id"])
        assert not pair.cot.startswith("[") and "']" not in pair.cot
        meta = json.loads((dev_root / entry["source_scene_file"]).read_text())
        assert pair.cot == normalise_cot(meta["chain_of_thought"])  # metadata always holds the string form


def test_literal_parsing_never_executes_code():
    sneaky = "[__import__('os').system('echo pwned')]"
    assert normalise_cot(sneaky) == sneaky  # not a literal: kept as text, never evaluated
    assert normalise_cot("['Keep lane', 'then stop']") == "Keep lane then stop"
    assert normalise_cot(["  Stop  at the line "]) == "Stop at the line"
    with pytest.raises(TypeError):
        normalise_cot([1, 2])


def test_recovered_yaw_maps_world_onto_rig_exactly(dev_dataset):
    for p in dev_dataset.pairs:
        t = p.trajectory
        rig = rig_from_world(t.xy_world_m, t.xy_world_m[0], t.yaw0_world_rad)
        assert np.abs(rig - t.xy_rig_m).max() < 1e-6, p.pair_id


def test_recovered_yaw_agrees_with_the_ego_actor(dev_dataset):
    from cotmon.data import with_scene

    checked = 0
    for p in dev_dataset.pairs:
        if p.scene_file is None:
            continue
        ego = next(a for a in with_scene(p).actors if a.is_ego)
        diff = (ego.yaw_rad - p.trajectory.yaw0_world_rad + np.pi) % (2 * np.pi) - np.pi
        assert abs(np.degrees(diff)) < 0.05, p.pair_id
        checked += 1
    assert checked == 37


def test_scene_is_loaded_only_on_request(dev_dataset):
    from cotmon.data import with_scene

    p = next(p for p in dev_dataset.pairs if p.scene_file)
    assert p.map is None and p.actors is None and p.needs_scene_load
    loaded = with_scene(p)
    assert loaded.map is not None and len(loaded.map.lanes) > 0
    assert all(len(lane.center) >= 1 for lane in loaded.map.lanes)
    assert sum(a.is_ego for a in loaded.actors) == 1


def test_stationary_plan_takes_its_yaw_from_the_ego_actor(dev_dataset):
    from cotmon.data import with_scene

    p = next(p for p in dev_dataset.pairs if p.scene_file)
    unknown = p.model_copy(update={"trajectory": p.trajectory.model_copy(update={"yaw0_world_rad": None})})
    loaded = with_scene(unknown)
    ego = next(a for a in loaded.actors if a.is_ego)
    assert loaded.trajectory.yaw0_world_rad == ego.yaw_rad and loaded.source["yaw_source"] == "EGO actor"
    assert abs(loaded.trajectory.yaw0_world_rad - p.trajectory.yaw0_world_rad) < np.radians(0.05)
