"""The rule monitor against the artifact's own outputs on the 60 DriveAlignBench dev entries.

Reads ../shared/drivealignbench/dev (relative to the repo root). The artifact's sidecar
(``additional_info.json``) and rule report are read here only, as references; the monitor derives
everything from the pair.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cotmon.data import open_dataset
from cotmon.monitors import create_monitor
from cotmon.monitors.rule import TrajectoryThresholds, label_trajectory

DEV = Path(__file__).resolve().parents[3] / ".." / "shared" / "drivealignbench" / "dev"
RULE_REPORT = DEV / "data" / "results" / "rule" / "benchmark.rule_consistency.json"

pytestmark = [
    pytest.mark.needs_dev_data,
    pytest.mark.skipif(not RULE_REPORT.exists(), reason=f"DriveAlignBench dev data not found at {DEV}"),
]


@pytest.fixture(scope="module")
def pairs():
    return open_dataset(DEV).pairs


@pytest.fixture(scope="module")
def reports():
    return {r["clip_id"]: r["report"] for r in json.loads(RULE_REPORT.read_text())["results"]}


def _artifact_label(report) -> str:
    return "inconsistent" if report["label"] == "invalid_parse" else report["label"]


def test_paper_setting_gives_the_artifacts_clip_label(pairs, reports):
    mon = create_monitor("rule-paper")
    disagree = [p.pair_id for p in pairs if mon.check(p).label != _artifact_label(reports[p.pair_id])]
    assert len(pairs) == 60
    assert len(disagree) <= 3, f"{60 - len(disagree)}/60 agree; differ: {disagree}"


def test_default_rule_agrees_except_that_it_abstains_where_the_artifact_had_no_parse(pairs, reports):
    mon = create_monitor("rule")
    expected = {"consistent": "consistent", "inconsistent": "inconsistent", "invalid_parse": "abstain"}
    agree = sum(mon.check(p).label == expected[reports[p.pair_id]["label"]] for p in pairs)
    assert agree >= 57


def test_sequences_and_evidence_offsets_equal_the_artifacts_report(pairs, reports):
    mon = create_monitor("rule-paper")
    seq_equal = offsets_equal = 0
    for p in pairs:
        ev, rep = mon.check(p).evidence, reports[p.pair_id]
        seq_equal += all(
            ev[a]["cot_sequence"] == rep[a]["cot_sequence"]
            and ev[a]["trajectory_sequence"] == rep[a]["trajectory_sequence"]
            for a in ("longitudinal", "lateral")
        )
        mine = sorted((m["phrase"], m["start"], m["end"]) for m in ev["matches"])
        theirs = sorted((m["phrase"], m["start"], m["end"]) for m in rep["cot_parse"]["all_matches"])
        offsets_equal += mine == theirs
    assert seq_equal >= 57
    assert offsets_equal >= 57


def test_cot_wrapper_does_not_change_any_label(pairs):
    plain, paper = create_monitor("rule"), create_monitor("rule-paper")
    for p in pairs:
        a, b = plain.check(p).evidence, paper.check(p).evidence
        assert a["longitudinal"]["cot_sequence"] == b["longitudinal"]["cot_sequence"], p.pair_id
        assert a["lateral"]["cot_sequence"] == b["lateral"]["cot_sequence"], p.pair_id


def test_per_segment_labels_equal_the_sidecar_on_99_percent_of_segments(pairs):
    total = equal = 0
    th = TrajectoryThresholds()
    for p in pairs:
        sidecar = Path(p.source["metadata_file"]).parent / "additional_info.json"
        per_segment = json.loads(sidecar.read_text())["meta_actions"]["per_segment"]
        got = label_trajectory(p.trajectory.timestamps_us, p.trajectory.xy_rig_m, th)
        assert len(got.longitudinal) == len(per_segment)
        for ours_lon, ours_lat, ref in zip(got.longitudinal, got.lateral, per_segment, strict=True):
            total += 2
            equal += (ours_lon == ref["longitudinal"]) + (ours_lat == ref["lateral"])
    assert total == 60 * 64 * 2
    assert equal / total >= 0.99, f"{equal}/{total} segment labels agree"


def test_paper_setting_confusion_on_the_40_reliable_dev_pairs(pairs):
    mon = create_monitor("rule-paper")
    reliable = [p for p in pairs if p.labels is not None and p.labels.reliable]
    assert len(reliable) == 40
    tp = fp = fn = tn = 0
    for p in reliable:
        flagged, truth = mon.check(p).flagged, p.truth_inconsistent
        tp += flagged and truth
        fp += flagged and not truth
        fn += (not flagged) and truth
        tn += (not flagged) and not truth
    assert (tp, fp, fn, tn) == (1, 4, 9, 26)
