import json
from pathlib import Path

import numpy as np
import pytest

from cotmon.evidence.ego import ego_evidence, table_indices


def recorded_ego(dev_root):
    for f in sorted((dev_root / "data/results/llm_matrix").glob("*.run_*.json")):
        for rec in json.loads(f.read_text())["results"]:
            feats = rec["trajectory_features"]
            yield f.name, rec["clip_id"], feats.get("ego_features", feats)


def test_paper_compat_equals_every_recorded_ego_table(dev_root, dev_dataset):
    n = 0
    for fname, clip, ego in recorded_ego(dev_root):
        ev = ego_evidence(dev_dataset.get(clip).trajectory, "paper")
        assert list(ev.rows) == ego["table_rows"], (fname, clip)
        assert ev.summary == ego["summary_stats"], (fname, clip)
        n += 1
    assert n == 14 * 40


def test_rig_frame_ends_at_the_recorded_rig_point(dev_root, dev_dataset):
    for p in dev_dataset.pairs:
        meta = json.loads(Path(p.source["metadata_file"]).read_text())
        last = meta["trajectory_xy_rig_frame"][-1]
        ev = ego_evidence(p.trajectory)
        assert abs(ev.xy_m[-1, 0] - last["rx"]) < 0.01 and abs(ev.xy_m[-1, 1] - last["ry"]) < 0.01
        assert ev.summary["final_lateral_m"] == pytest.approx(last["ry"], abs=0.006)


def test_paper_and_rig_frames_differ_when_the_ego_is_rotated(dev_dataset):
    rotated = [p for p in dev_dataset.pairs if abs(p.trajectory.yaw0_world_rad) > np.radians(30)]
    assert rotated
    for p in rotated:
        rig, paper = ego_evidence(p.trajectory), ego_evidence(p.trajectory, "paper")
        assert abs(rig.summary["final_lateral_m"] - paper.summary["final_lateral_m"]) > 1.0
        # heading is relative to the first step, so it does not depend on the frame
        assert rig.summary["traj_net_heading_change_deg"] == pytest.approx(
            paper.summary["traj_net_heading_change_deg"], abs=0.11
        )


def test_table_is_sampled_every_800_ms_with_the_last_point():
    assert table_indices(65, 0.1, 0.8, paper=False) == [0, 8, 16, 24, 32, 40, 48, 56, 64]
    assert table_indices(60, 0.1, 0.8, paper=False)[-1] == 59
