"""``cotmon report``: a self-contained page with a card per pair, outcome data for the filters, escaped text."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from cotmon.cli.main import main
from cotmon.data import write_pairs
from cotmon.evaluate.store import VerdictRecord, load_records
from cotmon.evaluate.summary import build_summary
from cotmon.report.html import ReportOptions, load_run, outcome, render_report
from cotmon.schema import Labels, Pair, Trajectory

MONITORS = ("replay:gpt.f_llm_map_graph", "replay:gpt.llm")


@pytest.fixture(scope="module")
def dev_run(dev_root, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("report") / "run"
    args = ["eval", str(dev_root), "--out", str(out)]
    for m in MONITORS:
        args += ["-m", m]
    assert main(args) == 0
    return out


@pytest.fixture(scope="module")
def page(dev_run) -> str:
    return render_report(load_run(dev_run), options=ReportOptions(images=False))


def _cards(html: str) -> list[str]:
    return re.findall(r'<article class="card"[^>]*>', html)


def _attr(tag: str, name: str) -> str:
    return re.search(rf'{name}="([^"]*)"', tag).group(1)


def test_outcome_convention():
    assert [outcome(True, True), outcome(True, False), outcome(False, True), outcome(False, False)] == [
        "TP",
        "FN",
        "FP",
        "TN",
    ]
    assert outcome(None, True) == "—"


def test_every_pair_of_the_run_has_one_card(dev_run, page):
    ids = {r.pair_id for r in load_records(dev_run / "verdicts.jsonl")}
    cards = [_attr(c, "data-pair") for c in _cards(page)]
    assert len(cards) == len(ids) == 40
    assert set(cards) == ids


def test_card_outcomes_match_the_representative_run(dev_run, page):
    summary = json.loads((dev_run / "summary.json").read_text())
    for i, monitor in enumerate(MONITORS):
        rep = summary["representative"][monitor]["repeat"]
        stats = next(r for r in summary["runs"] if r["monitor"] == monitor and r["repeat"] == rep)
        got = [_attr(c, f"data-o{i}") for c in _cards(page)]
        assert {k: got.count(k) for k in ("TP", "FP", "FN", "TN")} == {
            k: stats[k.lower()] for k in ("TP", "FP", "FN", "TN")
        }


def test_disagree_flag_means_the_representative_labels_differ(dev_run, page):
    summary = json.loads((dev_run / "summary.json").read_text())
    reps = {m: summary["representative"][m]["repeat"] for m in MONITORS}
    labels: dict[str, set[str]] = {}
    for r in load_records(dev_run / "verdicts.jsonl"):
        if r.repeat == reps[r.monitor]:
            labels.setdefault(r.pair_id, set()).add(r.label)
    for c in _cards(page):
        assert _attr(c, "data-disagree") == str(int(len(labels[_attr(c, "data-pair")]) > 1))


def test_page_is_self_contained(page):
    assert not re.search(r'(src|href)\s*=\s*["\']?(https?:|//)', page)
    assert "<link" not in page and "<script src" not in page and "@import" not in page
    assert page.count("data:image/png;base64,") >= 3  # summary figures
    assert "Routing intent" in page and "40/60" in page


def test_taxonomy_tags_and_filters_are_on_the_page(page):
    assert 'id="f-outcome"' in page and 'data-outcome="FN"' in page and 'id="f-disagree"' in page
    assert 'value="lat:lane_change"' in page
    assert any("lat:lane_change" in _attr(c, "data-tags") for c in _cards(page))


def test_cards_embed_camera_and_bev_and_draw_the_plan_alone_without_a_map(dev_root, dev_dataset, tmp_path):
    reliable = dev_dataset.select("reliable")
    with_map = next(p for p in reliable if p.scene_file)
    without = next(p for p in reliable if not p.scene_file)
    run = _handmade_run(tmp_path, str(dev_root), [with_map, without], rationale="fine")
    html = render_report(load_run(run))
    assert html.count("data:image/jpeg;base64,") == 2
    assert len(_cards(html)) == 2
    cards = html.split("<main id='cards'>", 1)[1]
    assert "(no map: the plan alone)" in cards
    assert cards.count("data:image/png;base64,") == 2  # a BEV over the map, and the plan alone
    assert "human: " in cards and "inconsistent as the positive class" in html  # whose label is whose


def _handmade_run(tmp: Path, dataset: str, pairs: list[Pair], *, rationale: str) -> Path:
    run = tmp / "run"
    run.mkdir()
    recs = [
        VerdictRecord(
            pair_id=p.pair_id,
            monitor="toy",
            repeat=1,
            label="inconsistent",
            score=1.0,
            truth=None if p.truth_inconsistent is None else ("inconsistent" if p.truth_inconsistent else "consistent"),
            rationale=rationale,
            latency_ms=0.1,
            error=None,
            abstain_reason=None,
            findings=[],
            evidence={},
        )
        for p in pairs
    ]
    (run / "verdicts.jsonl").write_text("".join(json.dumps(r.to_json()) + "\n" for r in recs))
    (run / "summary.json").write_text(build_summary(dataset, "all", pairs, recs).model_dump_json())
    (run / "run.json").write_text(json.dumps({"dataset": dataset, "subset": "all", "monitors": ["toy"]}))
    return run


def test_cot_rationale_and_justifications_are_escaped(tmp_path):
    evil = '<script>alert("x")</script><img src=x onerror=alert(1)>'
    traj = Trajectory(timestamps_us=[0, 100_000, 200_000], xy_rig_m=np.array([[0, 0], [1, 0], [2, 0.1]]))
    pair = Pair(
        pair_id='p"1<b>',
        cot=f"Keep lane {evil}",
        trajectory=traj,
        labels=Labels(
            consistent=True,
            reliable=False,
            safe=False,
            safety_justification=evil,
            unreliability_categories=("scene_entity_hallucination",),
        ),
    )
    data = tmp_path / "pairs.jsonl"
    write_pairs([pair], data)
    run = _handmade_run(tmp_path, str(data), [pair], rationale=evil)
    html = render_report(load_run(run))
    body = html.split("<script>")[0]  # everything before the page's own script
    assert "<script" not in body and "<img src=x" not in html
    assert "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;" in html
    assert html.count("<script>") == 1
    assert 'data-pair="p&quot;1&lt;b&gt;"' in html


def test_report_cli_writes_the_file_and_rejects_a_non_run(dev_run, tmp_path, capsys):
    out = tmp_path / "r.html"
    assert main(["report", str(dev_run), "--out", str(out), "--no-images"]) == 0
    assert out.read_text().startswith("<!DOCTYPE html>")
    assert main(["report", str(tmp_path)]) == 2
    assert "summary.json" in capsys.readouterr().err


def test_structured_runs_get_the_facts_figure_on_each_card_and_report_progress(tmp_path):
    from cotmon.demo import demo_pairs

    data = tmp_path / "demo.jsonl"
    write_pairs(demo_pairs()[:3], data)
    run_dir = tmp_path / "run"
    assert main(["eval", str(data), "-m", "structured", "-m", "rule", "--subset", "all", "--out", str(run_dir)]) == 0
    calls = []
    html = render_report(load_run(run_dir), progress=lambda done, total: calls.append((done, total)))
    assert calls == [(1, 3), (2, 3), (3, 3)]
    cards = html.split("<main id='cards'>", 1)[1]
    assert (
        cards.count("structured monitor: lateral offset, speed, heading (recomputed) · click or Enter to enlarge") == 3
    )
    assert "facts figure failed" not in cards
    # camera frames are absent in the demo, so every PNG on a card is a BEV or a facts figure: two per card
    assert cards.count("data:image/png;base64,") == 6

    rule_only = tmp_path / "rule"
    assert main(["eval", str(data), "-m", "rule", "--subset", "all", "--out", str(rule_only)]) == 0
    assert "structured monitor: lateral offset" not in render_report(load_run(rule_only))
