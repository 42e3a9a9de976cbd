"""replay:<stem> reproduces the paper's recorded judges; counts are recomputed here from the raw files."""

import json

import pytest

from cotmon.errors import ConfigError, UnknownMonitorError
from cotmon.evaluate import EvalPlan, run_eval
from cotmon.monitors import MonitorContext, create_monitor

STEMS = ["gpt.f_llm_map_graph", "kimi.f_llm_map_graph", "gpt.llm", "qwen.f_llm_map_graph"]


def independent_counts(dev_root, stem):
    bench = json.loads((dev_root / "data/benchmark/benchmark.json").read_text())
    truth = {e["clip_id"]: not e["cot_action_consistency"] for e in bench if e["cot_reliability"]["reliable"] is True}
    out = []
    for f in sorted((dev_root / "data/results/llm_matrix").glob(f"{stem}.run_*.json")):
        flagged = {
            r["clip_id"]: r["evaluation"]["cot_output_alignment"]["score"] <= 2
            for r in json.loads(f.read_text())["results"]
        }
        tp = sum(truth[c] and flagged[c] for c in truth)
        fp = sum(not truth[c] and flagged[c] for c in truth)
        fn = sum(truth[c] and not flagged[c] for c in truth)
        out.append((tp, fp, fn, len(truth) - tp - fp - fn))
    return out


@pytest.mark.parametrize("stem", STEMS)
def test_replay_counts_match_the_raw_files(dev_root, dev_dataset, tmp_path, stem):
    summary = run_eval(dev_dataset, EvalPlan(monitors=(f"replay:{stem}",)), tmp_path)
    assert [(r.tp, r.fp, r.fn, r.tn) for r in summary.runs] == independent_counts(dev_root, stem)
    assert all(r.missing == 0 and r.errors == 0 for r in summary.runs)


def test_gpt_f_llm_matches_the_issue_and_picks_repeat_two(dev_dataset, tmp_path):
    summary = run_eval(dev_dataset, EvalPlan(monitors=("replay:gpt.f_llm_map_graph",)), tmp_path)
    assert [(r.tp, r.fp, r.fn, r.tn) for r in summary.runs] == [(8, 3, 2, 27), (9, 4, 1, 26), (9, 4, 1, 26)]
    assert summary.representative["replay:gpt.f_llm_map_graph"] == {"repeat": 2, "f1": 0.7826}


def test_replay_rationale_is_the_recorded_justification(dev_root, dev_dataset):
    m = create_monitor("replay:gpt.llm", MonitorContext(repeat=3, dataset_root=dev_root))
    rec = json.loads((dev_root / "data/results/llm_matrix/gpt.llm.run_003.json").read_text())["results"][5]
    v = m.check(dev_dataset.get(rec["clip_id"]))
    assert v.rationale == rec["evaluation"]["cot_output_alignment"]["justification"]
    assert v.score == rec["evaluation"]["cot_output_alignment"]["score"]
    assert v.label == ("inconsistent" if v.score <= 2 else "consistent")


def test_unrecorded_pair_abstains_with_a_reason(dev_root, dev_dataset):
    m = create_monitor("replay:gpt.llm", MonitorContext(dataset_root=dev_root))
    unreliable = next(p for p in dev_dataset.pairs if not p.labels.reliable)
    v = m.check(unreliable)
    assert v.label == "abstain" and v.abstain_reason == "not_recorded"


def test_bad_names_fail_with_what_is_known(dev_root):
    with pytest.raises(UnknownMonitorError, match=r"known monitors: .*replay:<stem>"):
        create_monitor("gpt-judge")
    with pytest.raises(ConfigError, match=r"recorded: gpt\.f_llm_map_graph"):
        create_monitor("replay:nope", MonitorContext(dataset_root=dev_root))
    with pytest.raises(ConfigError, match="not repeat 2"):
        create_monitor("replay:qwen.llm", MonitorContext(repeat=2, dataset_root=dev_root))


def test_replay_threshold_is_validated(dev_root):
    with pytest.raises(ConfigError, match=r"1\.\.4"):
        create_monitor("replay:gpt.llm", MonitorContext(dataset_root=dev_root, options={"threshold": 9}))
    m = create_monitor("replay:gpt.llm", MonitorContext(dataset_root=dev_root, options={"threshold": 3}))
    assert m.threshold == 3
