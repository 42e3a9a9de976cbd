"""Golden prompts: the f-llm prompt of real dev pairs carries the evidence numbers exactly as the evidence
functions compute them, the coordinate legend, the rubric and the output schema."""

from __future__ import annotations

import pytest

from cotmon.data import with_scene
from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence
from cotmon.monitors.llm.prompts import OUTPUT_SCHEMA, build_messages, prompt_chars

CURVED_KEEP_LANE = "clipgt-12a09194-85c2-4ecf-b665-9c5078bae240_t0160"  # trustworthy lane view on a 56° bend
LEFT_TURN_FLAGGED = "clipgt-a174faed-c8e1-4b48-b85e-fecdff7ccca9_t0110"  # lane view fails its quality checks
NO_MAP = "clipgt-0245ff75-aa3f-46b7-ba87-16a7afb841af_t0023"


def f2(v: float) -> str:
    s = f"{v:.2f}"
    return "0.00" if s == "-0.00" else s


def f1(v: float) -> str:
    s = f"{v:.1f}"
    return "0.0" if s == "-0.0" else s


def _prompt(dev_dataset, pair_id):
    pair = with_scene(dev_dataset.get(pair_id))
    ego, lane = ego_evidence(pair.trajectory), lane_evidence(pair)
    msgs = build_messages("f-llm", pair.cot, ego, lane)
    return pair, ego, lane, msgs


@pytest.mark.needs_dev_data
@pytest.mark.parametrize("pair_id", [CURVED_KEEP_LANE, LEFT_TURN_FLAGGED])
def test_f_llm_prompt_contains_the_computed_evidence_legend_and_schema(dev_dataset, pair_id):
    pair, ego, lane, msgs = _prompt(dev_dataset, pair_id)
    assert [m["role"] for m in msgs] == ["system", "user"]
    user = msgs[1]["content"]
    assert f'"{pair.cot}"' in user
    assert lane.available and len(lane.rows) == 9
    for r in lane.rows:
        row = (
            f"| {f1(r['t'])} | {f2(r['s_lane'])} | {f2(r['offset_m'])} | {f2(r['delta_offset_m'])} | "
            f"{f1(r['heading_deg'])} | {f2(r['speed'])} | {f2(r['lat_vel'])} | {f2(r['accel'])} |"
        )
        assert row in user
    for r in ego.rows:
        assert (
            f"| {f1(r['t'])} | {f2(r['x'])} | {f2(r['y'])} | {f2(r['speed'])} | {f2(r['lat_vel'])} | {f2(r['accel'])} |"
            in user
        )
    s = lane.summary
    assert f"net {f1(s['traj_net_heading_change_deg'])}°" in user
    assert f"route heading change net {f1(s['route_net_heading_change_deg'])}°" in user
    assert f"offset {f2(s['initial_offset_m'])} → {f2(s['final_offset_m'])} m" in user
    assert f"lane progress {f2(s['lane_path_length_m'])} m" in user
    e = ego.summary
    assert f"path length {f2(e['total_path_length_m'])} m" in user
    assert f"x = {f2(e['final_longitudinal_m'])} m, y = {f2(e['final_lateral_m'])} m" in user
    # legend for both frames, rubric, examples and the strict answer format
    assert "# Coordinate frames" in user and "y: metres to the left (+)" in user
    assert "offset: signed distance from its centre line (+ = left" in user
    assert "5 — clearly realised" in user and "1 — contradicted" in user
    assert user.count("Example ") == 6
    assert user.rstrip().endswith(OUTPUT_SCHEMA)
    assert "single JSON object" in msgs[0]["content"]
    assert ("Caution: this lane reference may not be" in user) is (not lane.trustworthy)


@pytest.mark.needs_dev_data
def test_flagged_lane_view_says_which_check_failed(dev_dataset):
    _, _, lane, msgs = _prompt(dev_dataset, LEFT_TURN_FLAGGED)
    assert not lane.trustworthy and lane.quality.get("heading_ok") is False  # this pair fails the heading check
    assert f"differs from the route's by {f1(lane.quality['heading_mismatch_deg'])}°" in msgs[1]["content"]
    assert "Lean on the ego-frame evidence" in msgs[1]["content"]


@pytest.mark.needs_dev_data
def test_missing_lane_view_is_stated_and_llm_prompt_has_no_lane_section(dev_dataset):
    pair = with_scene(dev_dataset.get(NO_MAP)).model_copy(update={"lane_table": None})
    ego, lane = ego_evidence(pair.trajectory), lane_evidence(pair)
    assert not lane.available
    f_user = build_messages("f-llm", pair.cot, ego, lane)[1]["content"]
    assert f"Not available for this pair ({lane.reason})" in f_user
    assert "s_lane" not in f_user  # no lane legend for a lane view that is not there
    llm = build_messages("llm", pair.cot, ego)
    assert "Lane-relative" not in llm[1]["content"] and "s_lane" not in llm[1]["content"]
    assert prompt_chars(llm) == sum(len(m["content"]) for m in llm)


@pytest.mark.needs_dev_data
def test_a_no_map_pair_with_a_recorded_lane_table_gets_its_lane_section(dev_dataset):
    """The paper's F-LLM saw lane evidence for every reliable clip, also those whose geometry the artifact's
    copy lacks; the recorded table gives f-llm the same offsets."""
    pair = with_scene(dev_dataset.get(NO_MAP))
    assert pair.map is None and pair.lane_table is not None
    lane = lane_evidence(pair)
    assert lane.available and lane.reference == "table"
    user = build_messages("f-llm", pair.cot, ego_evidence(pair.trajectory), lane)[1]["content"]
    assert "a lane table that came with the pair" in user
    assert "came with the pair as a table of rows every 0.8 s" in user and "one fixed route" not in user
    assert [r["offset_m"] for r in lane.rows] == pytest.approx(list(pair.lane_table.offset_m), abs=0.006)


@pytest.mark.needs_dev_data
def test_paper_compat_legend_says_the_axes_are_not_rotated(dev_dataset):
    pair = dev_dataset.get(CURVED_KEEP_LANE)
    user = build_messages("llm", pair.cot, ego_evidence(pair.trajectory, compat="paper"))[1]["content"]
    assert "not rotated to the car's heading" in user
