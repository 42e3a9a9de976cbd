"""Run-directory contracts: resume checks the request, failed verdicts are retried, nothing half-made."""

import json

import pytest

from cotmon.data import open_dataset, write_pairs
from cotmon.demo import demo_pairs
from cotmon.errors import ConfigError, DataError
from cotmon.evaluate import EvalPlan, run_eval
from cotmon.evaluate.store import VerdictRecord, load_records


@pytest.fixture()
def demo_ds(tmp_path):
    path = tmp_path / "demo.jsonl"
    write_pairs(demo_pairs(), path)
    return open_dataset(path)


def test_resume_refuses_a_different_request(demo_ds, tmp_path):
    out = tmp_path / "run"
    run_eval(demo_ds, EvalPlan(monitors=("rule",), subset="all"), out)
    with pytest.raises(ConfigError, match="monitors"):
        run_eval(demo_ds, EvalPlan(monitors=("structured",), subset="all"), out, resume=True)
    with pytest.raises(ConfigError, match="options"):
        run_eval(
            demo_ds, EvalPlan(monitors=("rule",), subset="all", options={"lane_preset": "paper"}), out, resume=True
        )
    assert json.loads((out / "run.json").read_text())["monitors"] == ["rule"]


def test_resume_retries_failed_verdicts_and_the_newest_line_wins(demo_ds, tmp_path):
    out = tmp_path / "run"
    run_eval(demo_ds, EvalPlan(monitors=("rule",), subset="all"), out)
    first = load_records(out / "verdicts.jsonl")[0]
    failed = VerdictRecord(**{**first.__dict__, "label": "abstain", "abstain_reason": "error", "error": "boom"})
    lines = (out / "verdicts.jsonl").read_text().splitlines()
    lines[0] = json.dumps(failed.to_json())
    (out / "verdicts.jsonl").write_text("\n".join(lines) + "\n")
    summary = run_eval(demo_ds, EvalPlan(monitors=("rule",), subset="all"), out, resume=True)
    assert summary.runs[0].errors == 0
    records = load_records(out / "verdicts.jsonl")
    assert len(records) == len(demo_ds.pairs) and records[0].label == first.label and records[0].error is None
    assert len((out / "verdicts.jsonl").read_text().splitlines()) == len(demo_ds.pairs) + 1


def test_a_bad_monitor_config_writes_nothing(demo_ds, tmp_path, monkeypatch):
    for var in ("COTMON_JUDGE", "COTMON_BASE_URL", "COTMON_MODEL"):  # a judge set in the shell would be used
        monkeypatch.delenv(var, raising=False)
    out = tmp_path / "run"
    with pytest.raises(ConfigError):
        run_eval(demo_ds, EvalPlan(monitors=("rule", "llm"), subset="all"), out)  # llm without a judge
    assert not (out / "verdicts.jsonl").exists() and not (out / "run.json").exists()


def test_an_empty_subset_is_bad_input(tmp_path):
    path = tmp_path / "unlabelled.jsonl"
    write_pairs([p.model_copy(update={"labels": None}) for p in demo_pairs()[:3]], path)
    with pytest.raises(DataError, match="no pairs to evaluate"):
        run_eval(open_dataset(path), EvalPlan(monitors=("rule",)), tmp_path / "run")


def test_summary_reports_only_the_runs_asked_for(demo_ds, tmp_path):
    out = tmp_path / "run"
    run_eval(demo_ds, EvalPlan(monitors=("rule", "structured"), subset="all"), out)
    (out / "run.json").unlink()  # a hand-made resume with fewer monitors
    summary = run_eval(demo_ds, EvalPlan(monitors=("rule",), subset="all"), out, resume=True)
    assert [r.monitor for r in summary.runs] == ["rule"]


def test_the_key_variable_name_is_kept_but_never_a_key(demo_ds, tmp_path):
    out = tmp_path / "run"
    run_eval(demo_ds, EvalPlan(monitors=("rule",), subset="all", options={"api_key_env": "MY_KEY"}), out)
    assert json.loads((out / "run.json").read_text())["options"] == {"api_key_env": "MY_KEY"}
