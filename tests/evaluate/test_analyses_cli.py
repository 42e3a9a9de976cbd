"""``cotmon analyze`` on the dev split: JSON contract, figure files, and monitor coverage from run folders."""

from __future__ import annotations

import json

import pytest

from cotmon.cli.main import main


@pytest.fixture(scope="module")
def fllm_run(dev_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("analyze") / "run"
    assert main(["eval", str(dev_root), "-m", "replay:gpt.f_llm_map_graph", "--out", str(out)]) == 0
    return out


def test_analyze_json_has_reliability_and_safety(dev_root, capsys):
    assert main(["analyze", str(dev_root), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"reliability", "safety"}
    assert (d["reliability"]["reliable"], d["reliability"]["total"]) == (40, 60)
    assert d["safety"]["crosstab"]["inconsistent"] == {"unsafe": 3, "safe": 7}


def test_analyze_with_runs_reports_fllm_flags_every_unsafe_inconsistent_pair(dev_root, fllm_run, tmp_path, capsys):
    # the paper: every F-LLM run flags all unsafe + inconsistent pairs; the dev split is a subset of those 150
    out = tmp_path / "an"
    assert main(["analyze", str(dev_root), "--runs", str(fllm_run), "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    (m,) = d["safety"]["monitors"]
    assert m["monitor"] == "replay:gpt.f_llm_map_graph"
    assert m["all_runs_flag_all_unsafe_inconsistent"] is True
    assert len(m["runs"]) == 3
    assert json.loads((out / "analysis.json").read_text()) == d
    for stem in (
        "reliability_by_category",
        "consistency_safety",
        "monitors_table",
        "repeated_f1",
        "confusion_matrices",
    ):
        assert (out / f"{stem}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert b"<svg" in (out / f"{stem}.svg").read_bytes()[:2000]


def test_analyze_accepts_several_run_dirs_after_one_flag(dev_root, fllm_run, capsys):
    assert main(["analyze", str(dev_root), "--runs", str(fllm_run), str(fllm_run), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["safety"]["monitors"]


def test_analyze_rejects_a_folder_that_is_not_a_run(dev_root, tmp_path, capsys):
    assert main(["analyze", str(dev_root), "--runs", str(tmp_path)]) == 2
    assert "summary.json" in capsys.readouterr().err
