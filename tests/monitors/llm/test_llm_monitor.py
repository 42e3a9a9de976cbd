"""The llm / f-llm monitors: threshold, abstentions, dry run, registry and configuration."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cotmon.errors import ConfigError
from cotmon.judges import Judge, resolve_judge_config
from cotmon.judges.backend import ChatReply
from cotmon.monitors.base import MonitorContext, create_monitor, lookup
from cotmon.monitors.llm import LLMMonitor, LLMSettings, prompt_sizes, write_dry_run
from cotmon.schema import Pair, Trajectory


class CannedBackend:
    """A stand-in for a hosted LLM, in process: answers every request with the same text and remembers the
    messages (no network; the wire format is tested against a scripted loopback server in tests/judges)."""

    base_url = "http://canned.invalid/v1"

    def __init__(self, text: str) -> None:
        self.text = text
        self.seen: list[list[dict]] = []

    def send(self, messages, decoding):
        self.seen.append(messages)
        return ChatReply(self.text, 100, 10, "canned", "stop")


def straight_pair(pair_id: str = "p") -> Pair:
    t = np.arange(65) * 100_000
    xy = np.stack([np.arange(65) * 1.0, np.zeros(65)], axis=1)
    return Pair(pair_id=pair_id, cot="Keep lane.", trajectory=Trajectory(timestamps_us=t, xy_rig_m=xy))


def canned_monitor(score, threshold: int = 2, variant: str = "llm") -> LLMMonitor:
    cfg = resolve_judge_config({"judge": "local"}, env={})
    text = json.dumps({"justification": f"scored {score}", "score": score})
    judge = Judge(cfg, backend=CannedBackend(text))
    return LLMMonitor(LLMSettings(variant=variant, threshold=threshold), cfg, judge)


@pytest.mark.parametrize(
    ("score", "threshold", "label"),
    [
        (1, 2, "inconsistent"),
        (2, 2, "inconsistent"),
        (3, 2, "consistent"),
        (5, 2, "consistent"),
        (3, 3, "inconsistent"),
        (4, 3, "consistent"),
    ],
)
def test_canned_stand_in_judge_score_at_or_below_threshold_is_inconsistent(score, threshold, label):
    v = canned_monitor(score, threshold).check(straight_pair())
    assert v.label == label and v.score == float(score)
    assert v.rationale == f"scored {score}"
    assert v.evidence["judge"]["prompt_tokens"] == 100 and v.evidence["judge"]["calls"] == 1
    assert len(v.evidence["prompt_sha256"]) == 64 and v.evidence["raw_reply"].startswith("{")
    assert v.monitor.config["threshold"] == threshold and v.monitor.judge["preset"] == "local"


def test_dry_run_builds_the_prompt_and_calls_nothing():
    mon = create_monitor("f-llm", MonitorContext(options={"dry_run": True}))  # no judge needed
    assert mon.needs_scene
    v = mon.check(straight_pair())
    assert v.label == "abstain" and v.abstain_reason == "dry_run" and v.error is None
    msgs = v.evidence["prompt"]
    assert [m["role"] for m in msgs] == ["system", "user"]
    assert v.evidence["prompt_chars"] == sum(len(m["content"]) for m in msgs)
    assert "Not available for this pair (no map)" in msgs[1]["content"]
    assert "judge" not in v.evidence


def test_dry_run_prompt_is_the_prompt_a_canned_stand_in_judge_receives():
    dry = create_monitor("llm", MonitorContext(options={"dry_run": True})).check(straight_pair())
    live = canned_monitor(4)
    live.check(straight_pair())
    assert live.judge.backend.seen == [dry.evidence["prompt"]]


def test_write_dry_run_writes_one_line_per_pair_and_monitor(tmp_path):
    pairs = [straight_pair(f"p{i}") for i in range(3)]
    lines = write_dry_run(pairs, ["llm", "f-llm"], lambda name: MonitorContext(repeat=2), tmp_path)
    written = [json.loads(x) for x in (tmp_path / "prompts.jsonl").read_text().splitlines()]
    assert [(w["monitor"], w["pair_id"], w["repeat"]) for w in written] == [
        (m, f"p{i}", 2) for m in ("llm", "f-llm") for i in range(3)
    ]
    assert all(w["prompt_chars"] == sum(len(m["content"]) for m in w["messages"]) for w in written)
    assert "messages" not in lines[0]
    sizes = prompt_sizes(lines)
    assert sizes["llm"]["n"] == 3 and sizes["f-llm"]["chars_min"] > 0


def test_no_judge_is_a_config_error_listing_presets(monkeypatch):
    monkeypatch.delenv("COTMON_JUDGE", raising=False)
    with pytest.raises(ConfigError, match=r"gpt-5\.5.*kimi-k2\.5.*qwen3\.5-4b.*local"):
        create_monitor("llm", MonitorContext())


def test_missing_api_key_fails_when_the_monitor_is_built(monkeypatch, tmp_path):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(ConfigError, match="OPENAI_API_KEY"):
        create_monitor("llm", MonitorContext(options={"judge": "gpt-5.5", "cache": str(tmp_path / "c.sqlite")}))


@pytest.mark.parametrize(
    "opts", [{"threshold": 5}, {"threshold": 0}, {"threshold": "two"}, {"ego_compat": "world"}, {"lane_preset": "best"}]
)
def test_bad_monitor_options_are_config_errors(opts):
    with pytest.raises(ConfigError):
        create_monitor("llm", MonitorContext(options={"dry_run": True, **opts}))


def test_llm_and_f_llm_are_registered_as_online():
    for name in ("llm", "f-llm"):
        reg = lookup(name)
        assert reg.name == name and reg.offline is False and not reg.prefix


def test_paper_compat_without_world_poses_abstains_with_an_error():
    mon = create_monitor("llm", MonitorContext(options={"dry_run": True, "ego_compat": "paper"}))
    v = mon.check(straight_pair())
    assert v.label == "abstain" and v.abstain_reason == "error" and "world" in v.error
