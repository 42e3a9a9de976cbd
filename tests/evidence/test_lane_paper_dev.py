"""The ``paper`` lane preset reproduces the artifact's recorded lane features on the dev split."""

from __future__ import annotations

import json

import pytest

from cotmon.data import with_scene
from cotmon.evidence.lane import lane_evidence

RESULTS = "data/results/llm_matrix/gpt.f_llm_map_graph.run_001.json"
pytestmark = pytest.mark.needs_dev_data


@pytest.fixture(scope="module")
def recorded(dev_root):
    path = dev_root / RESULTS
    if not path.exists():
        pytest.skip(f"{RESULTS} not in the dev split")
    return {r["clip_id"]: r["trajectory_features"]["lane_features"] for r in json.loads(path.read_text())["results"]}


def _pairs_with_geometry(dev_dataset, recorded):
    out = []
    for cid, lf in recorded.items():
        pair = dev_dataset.get(cid)
        if pair.scene_file is not None and lf:
            out.append((with_scene(pair), lf))
    if not out:
        pytest.skip("no dev pair has both geometry and recorded lane features")
    return out


def test_paper_preset_matches_recorded_lane_table_and_route_heading(dev_dataset, recorded):
    pairs = _pairs_with_geometry(dev_dataset, recorded)
    assert len(pairs) >= 20
    good = total = 0
    for pair, lf in pairs:
        ev = lane_evidence(pair, "paper")
        assert ev.available, (pair.pair_id, ev.reason)
        assert len(ev.rows) == len(lf["table_rows"])
        for mine, theirs in zip(ev.rows, lf["table_rows"], strict=True):
            total += 1
            good += all(abs(mine[k] - theirs[k]) <= 0.05 for k in ("s_lane", "offset_m", "delta_offset_m"))
        rec = lf["summary_stats"]["route_net_heading_change_deg"]
        assert abs(ev.summary["route_net_heading_change_deg"] - rec) <= 1.0, pair.pair_id
    assert good / total >= 0.95


def test_default_preset_route_heading_is_free_of_junction_kinks(dev_dataset, recorded):
    for pair, _ in _pairs_with_geometry(dev_dataset, recorded):
        ev = lane_evidence(pair, "default")
        if ev.available:
            s = ev.summary
            # total turning of the route cannot exceed its net turning by junction artefacts
            assert s["route_total_heading_change_deg"] <= abs(s["route_net_heading_change_deg"]) + 45, pair.pair_id
