"""Run folders damaged after the fact: report and analyze name the file and field, or say what they left out."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from cotmon.cli.main import main

pytestmark = pytest.mark.needs_dev_data


@pytest.fixture(scope="module")
def good_run(dev_root, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("damaged") / "run"
    assert main(["eval", str(dev_root), "-m", "rule", "--out", str(out)]) == 0
    return out


def _copy(good_run: Path, tmp_path: Path) -> Path:
    run = tmp_path / "run"
    shutil.copytree(good_run, run)
    return run


@pytest.mark.parametrize("command", ["report", "analyze"])
def test_a_truncated_summary_names_the_file(good_run, dev_root, tmp_path, capsys, command):
    run = _copy(good_run, tmp_path)
    text = (run / "summary.json").read_text()
    (run / "summary.json").write_text(text[: len(text) // 2])
    args = (
        ["report", str(run), "--no-images"] if command == "report" else ["analyze", str(dev_root), "--runs", str(run)]
    )
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "summary.json" in err and "Traceback" not in err


def test_a_wrong_type_in_the_summary_names_the_field(good_run, tmp_path, capsys):
    run = _copy(good_run, tmp_path)
    summary = json.loads((run / "summary.json").read_text())
    summary["runs"][0]["f1"] = "abc"
    (run / "summary.json").write_text(json.dumps(summary))
    assert main(["report", str(run), "--no-images"]) == 2
    assert "runs.0.f1" in capsys.readouterr().err


def test_a_broken_run_json_names_the_file(good_run, tmp_path, capsys):
    run = _copy(good_run, tmp_path)
    (run / "run.json").write_text("{")
    assert main(["report", str(run), "--no-images"]) == 2
    assert "run.json" in capsys.readouterr().err


def test_verdict_lines_that_are_not_verdicts_are_named(good_run, tmp_path, capsys):
    run = _copy(good_run, tmp_path)
    lines = (run / "verdicts.jsonl").read_text().splitlines()
    bad = json.loads(lines[2])
    bad["score"] = "high"
    lines[2] = json.dumps(bad)
    (run / "verdicts.jsonl").write_text("\n".join(lines) + "\n")
    assert main(["report", str(run), "--no-images", "--out", str(tmp_path / "r.html")]) == 0
    err = capsys.readouterr().err
    assert "1 lines are not verdicts" in err and "line 3" in err


def test_a_run_without_verdicts_says_so(good_run, tmp_path, capsys):
    run = _copy(good_run, tmp_path)
    (run / "verdicts.jsonl").unlink()
    assert main(["report", str(run), "--no-images", "--out", str(tmp_path / "r.html")]) == 0
    assert "verdicts.jsonl not found" in capsys.readouterr().err
