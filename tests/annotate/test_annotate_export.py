"""Export to the benchmark.json shape and import back: labels, trajectories and `cotmon eval` survive."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from cotmon.annotate.db import Store
from cotmon.annotate.export import export_benchmark, import_benchmark, sync_dataset
from cotmon.cli.main import main
from cotmon.data import open_dataset, with_scene
from cotmon.data.artifact import find_artifact_root
from cotmon.errors import ConfigError

ENTRY_KEYS = {
    "clip_id",
    "scene_folder",
    "labels",
    "cot_action_consistency",
    "cot_reliability",
    "planned_trajectory_safe",
    "planned_trajectory_safety_justification",
    "chain_of_thought",
    "source_scene_file",
    "rollout_mp4",
    "justification",
    "note",
    "checkpoint_path",
}


def test_import_then_export_reproduces_the_dev_benchmark(dev_root, tmp_path):
    store = Store(tmp_path / "a.sqlite")
    assert import_benchmark(store, dev_root) == (60, 60)
    assert import_benchmark(store, dev_root) == (0, 0)  # unchanged labels are not written twice
    out = tmp_path / "elsewhere" / "benchmark.json"
    res = export_benchmark(store, out)
    assert len(res.exported) == 60 and res.written_scenes == 0
    exported = json.loads(out.read_text())
    original = json.loads((dev_root / "data/benchmark/benchmark.json").read_text())
    assert all(set(e) == ENTRY_KEYS for e in exported)
    for e, o in zip(exported, original, strict=True):
        assert e["clip_id"] == o["clip_id"]
        for key in (
            "cot_action_consistency",
            "cot_reliability",
            "planned_trajectory_safe",
            "planned_trajectory_safety_justification",
            "chain_of_thought",
            "labels",
            "justification",
        ):
            assert e[key] == o[key], (o["clip_id"], key)
        assert Path(e["source_scene_file"]).is_absolute()
        assert Path(e["source_scene_file"]) == (dev_root / o["source_scene_file"]).resolve()
    back = open_dataset(out)
    orig = open_dataset(dev_root)
    for p, q in zip(back.pairs, orig.pairs, strict=True):
        assert p.labels == q.labels and p.cot == q.cot
        assert np.array_equal(p.trajectory.xy_rig_m, q.trajectory.xy_rig_m)
        assert p.image == q.image and p.scene_file == q.scene_file


def test_jsonl_pairs_export_with_generated_scene_folders(tmp_path, evil_jsonl, evil_cot):
    store = Store(tmp_path / "a.sqlite")
    sync_dataset(store, evil_jsonl)
    store.add_annotator("alice")
    alice = store.annotator("alice")
    items = store.items()
    store.add_label(
        items[0].pair_id,
        alice,
        {
            "grounded": True,
            "action_safe": True,
            "coherent": True,
            "reliable": True,
            "consistent": False,
            "consistent_just": "plan turns",
            "traj_safe": False,
            "traj_safe_just": "crosses the line",
        },
        step="consistency",
    )
    store.add_label(
        items[1].pair_id,
        alice,
        {"grounded": False, "grounded_just": "no truck", "action_safe": True, "coherent": True, "reliable": False},
        step="reliability",
    )
    store.add_label(
        items[2].pair_id,
        alice,
        {"grounded": True, "action_safe": True, "coherent": True, "reliable": True},
        step="reliability",
    )  # unfinished
    out = tmp_path / "out" / "bench.json"
    res = export_benchmark(store, out)
    assert res.exported == [items[0].pair_id, items[1].pair_id]
    assert res.incomplete == [items[2].pair_id] and len(res.unlabelled) == 2
    ds = open_dataset(out)
    src = {p.pair_id: p for p in open_dataset(evil_jsonl).pairs}
    a, b = ds.pairs
    assert a.cot == " ".join(evil_cot.split())
    assert np.allclose(a.trajectory.xy_rig_m, src[a.pair_id].trajectory.xy_rig_m)
    assert a.labels.consistent is False and a.labels.safe is False
    assert a.labels.consistency_justification == "Action inconsistent: plan turns"
    assert a.labels.safety_justification == "crosses the line"
    assert b.labels.reliable is False and b.labels.unreliability_categories == ("scene_entity_hallucination",)
    assert b.labels.reliability_justification == "no truck" and b.labels.consistent is None
    assert with_scene(a).map is not None and len(with_scene(a).map.lanes) == len(src[a.pair_id].map.lanes)


def test_disagreements_must_be_adjudicated_before_export(tmp_path, evil_jsonl):
    store = Store(tmp_path / "a.sqlite")
    sync_dataset(store, evil_jsonl)
    pid = store.items()[0].pair_id
    full = {"grounded": True, "action_safe": True, "coherent": True, "reliable": True, "traj_safe": True}
    for name, consistent in (("alice", True), ("bob", False)):
        store.add_annotator(name)
        store.add_label(
            pid, store.annotator(name), {**full, "consistent": consistent, "consistent_just": "x"}, step="consistency"
        )
    with pytest.raises(ConfigError, match="disagreeing labels"):
        export_benchmark(store, tmp_path / "b.json")
    assert (
        json.loads(Path(export_benchmark(store, tmp_path / "b.json", prefer=["bob"]).out).read_text())[0][
            "cot_action_consistency"
        ]
        is False
    )
    # adjudicated: alice saves a new revision that agrees with bob
    store.add_label(
        pid, store.annotator("alice"), {**full, "consistent": False, "consistent_just": "agreed"}, step="consistency"
    )
    entry = json.loads(export_benchmark(store, tmp_path / "c.json").out.read_text())[0]
    assert entry["cot_action_consistency"] is False and "also labelled by" in entry["note"]


def test_cli_commands_work_on_the_database(tmp_path, evil_jsonl, capsys):
    db = str(tmp_path / "a.sqlite")
    assert main(["annotate", "add-annotator", "alice", "--db", db]) == 0
    token = capsys.readouterr().out.strip()
    assert len(token) >= 40
    assert main(["annotate", "add-annotator", "alice", "--db", db]) == 2
    capsys.readouterr()
    assert (
        main(["annotate", "assign", "--db", db, "--annotator", "alice", "--double", "3", "--dataset", str(evil_jsonl)])
        == 0
    )
    store = Store(db)
    assert len(store.queue(store.annotator_for_token(token))) == 3
    assert main(["annotate", "assign", "--db", db, "--annotator", "alice", "--items", "nope"]) == 2
    assert "nope" in capsys.readouterr().err
    # any part of an id that names one item will do, as --clip takes elsewhere; one naming several is refused
    ids = [it.pair_id for it in store.items()]
    unique = next(i for i in ids if sum(i[5:] in j for j in ids) == 1)  # the id without its "demo-"
    assert main(["annotate", "assign", "--db", db, "--annotator", "bob", "--items", unique[5:]]) == 2  # no bob yet
    capsys.readouterr()
    assert main(["annotate", "add-annotator", "bob", "--db", db]) == 0
    bob = capsys.readouterr().out.strip()
    assert main(["annotate", "assign", "--db", db, "--annotator", "bob", "--items", unique[5:]]) == 0
    assert [it.pair_id for it in store.queue(store.annotator_for_token(bob))] == [unique]
    assert main(["annotate", "assign", "--db", db, "--annotator", "bob", "--items", "demo"]) == 2
    assert "give more of the id" in capsys.readouterr().err
    assert main(["annotate", "import", str(evil_jsonl), "--db", db, "--as", "demo-truth"]) == 0
    assert "5 label revisions written" in capsys.readouterr().out
    assert main(["annotate", "agreement", "--db", db, "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"agreement": [], "disagreements": []}
    out = tmp_path / "x" / "bench.json"
    assert main(["annotate", "export", "--db", db, "--out", str(out)]) == 0
    assert len(open_dataset(out).pairs) == 5


def test_exported_labels_replay_through_cotmon_eval(dev_root, tmp_path):
    store = Store(tmp_path / "a.sqlite")
    import_benchmark(store, dev_root)
    out = tmp_path / "bench.json"
    export_benchmark(store, out)
    run = tmp_path / "run"
    assert main(["eval", str(out), "-m", "replay:gpt.llm", "--subset", "all", "--out", str(run)]) == 0
    ref = tmp_path / "ref"
    assert main(["eval", str(dev_root), "-m", "replay:gpt.llm", "--subset", "all", "--out", str(ref)]) == 0
    s, r = (json.loads((d / "summary.json").read_text()) for d in (run, ref))
    strip = ("dataset", "latency_ms")
    assert [{k: v for k, v in x.items() if k not in strip} for x in s["runs"]] == [
        {k: v for k, v in x.items() if k not in strip} for x in r["runs"]
    ]


def test_reader_finds_the_artifact_root_from_absolute_paths(dev_root):
    probe = {"source_scene_file": str(dev_root.resolve() / "data/media/scenes/c/metadata.json")}
    assert find_artifact_root(Path("/tmp/elsewhere/benchmark.json"), [probe]) == dev_root.resolve()
