"""Over a real socket, the service's verdict on every dev pair equals what ``cotmon eval`` wrote."""

from __future__ import annotations

import pytest

from cotmon.client import Client
from cotmon.evaluate.runner import VERDICTS_FILE, EvalPlan, run_eval
from cotmon.evaluate.store import VerdictRecord, load_records
from cotmon.monitors import registrations

pytestmark = pytest.mark.needs_dev_data

# the deterministic monitors that are registered (structured reads scene files under the dataset root),
# and always the recorded F-LLM judge
_REGISTERED = {r.name for r in registrations()}
MONITORS = [m for m in ("rule", "structured") if m in _REGISTERED] + ["replay:gpt.f_llm_map_graph"]


def _comparable(rec: VerdictRecord) -> dict:
    d = rec.to_json()
    d.pop("latency_ms")  # the only field that may differ between two runs
    return d


@pytest.mark.parametrize("monitor", MONITORS)
def test_service_verdicts_equal_offline_eval_for_every_dev_pair(monitor, dev_dataset, rule_url, tmp_path):
    run_eval(dev_dataset, EvalPlan(monitors=(monitor,), subset="all", repeats=1, jobs=1), tmp_path / "run")
    offline = {r.pair_id: _comparable(r) for r in load_records(tmp_path / "run" / VERDICTS_FILE)}
    assert len(offline) == len(dev_dataset.pairs) == 60

    with Client(rule_url) as svc:
        served = {}
        for pair in dev_dataset.pairs:
            v = svc.check(pair, monitor=monitor)
            served[pair.pair_id] = _comparable(VerdictRecord.from_verdict(v, monitor, 1, pair.truth_inconsistent))
    assert served.keys() == offline.keys()
    mismatched = [pid for pid in offline if served[pid] != offline[pid]]
    assert not mismatched, (mismatched[:3], served[mismatched[0]], offline[mismatched[0]])
    assert {d["label"] for d in served.values()} >= {"consistent", "inconsistent"}
