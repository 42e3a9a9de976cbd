"""LLM monitor + judge layer against a scripted stand-in HTTP server on loopback (see scripted_server.py).

Every failure mode must end as a retried success or a recorded judge error (an abstention with
``abstain_reason="error"``), never as a verdict.
"""

from __future__ import annotations

import json
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from scripted_server import ScriptedServer, Step, reply_step

from cotmon.judges import Judge, open_cache, resolve_judge_config
from cotmon.monitors.base import MonitorContext
from cotmon.monitors.llm.monitor import make_llm_monitor
from cotmon.schema import Pair, Trajectory


def straight_pair(pair_id: str = "straight-10mps", cot: str = "Keep lane and hold speed.") -> Pair:
    t = np.arange(65) * 100_000
    xy = np.stack([np.arange(65) * 1.0, np.zeros(65)], axis=1)
    return Pair(pair_id=pair_id, cot=cot, trajectory=Trajectory(timestamps_us=t, xy_rig_m=xy))


def monitor_for(server: ScriptedServer, tmp_path, name: str = "llm", repeat: int = 1, **opts):
    options = {
        "judge": "local",
        "base_url": server.base_url,
        "cache": str(tmp_path / "cache.sqlite"),
        "timeout_s": 2.0,
        "max_retries": 3,
        "backoff_base_s": 0.01,
        "concurrency": 4,
        **opts,
    }
    return make_llm_monitor(name, MonitorContext(repeat=repeat, options=options))


def assert_judge_error(verdict, *, contains: str) -> None:
    assert verdict.label == "abstain"
    assert verdict.abstain_reason == "error"
    assert verdict.score is None
    assert contains in verdict.error


def test_scripted_stand_in_server_429_with_retry_after_is_honoured_then_succeeds(tmp_path):
    script = [Step(status=429, headers={"Retry-After": "0.3"}), reply_step(5)]
    with ScriptedServer(script) as srv:
        t0 = time.perf_counter()
        v = monitor_for(srv, tmp_path).check(straight_pair())
        elapsed = time.perf_counter() - t0
    assert v.label == "consistent" and v.score == 5.0
    assert srv.count == 2 and v.evidence["judge"]["calls"] == 2
    assert v.evidence["judge"]["attempts"][0]["status"] == 429
    assert v.evidence["judge"]["attempts"][0]["wait_s"] == 0.3
    assert elapsed >= 0.3  # base backoff is 0.01 s, so only Retry-After explains the wait


def test_scripted_stand_in_server_500_twice_then_success_is_retried(tmp_path):
    with ScriptedServer([Step(status=500), Step(status=503), reply_step(2)]) as srv:
        v = monitor_for(srv, tmp_path).check(straight_pair())
    assert v.label == "inconsistent" and v.score == 2.0
    assert srv.count == 3 and v.evidence["judge"]["calls"] == 3


def test_scripted_stand_in_server_500_past_max_retries_is_a_judge_error(tmp_path):
    with ScriptedServer(default=Step(status=500)) as srv:
        v = monitor_for(srv, tmp_path, max_retries=2).check(straight_pair())
    assert_judge_error(v, contains="500")
    assert srv.count == 3 and v.evidence["judge"]["calls"] == 3


def test_scripted_stand_in_server_hung_response_times_out_and_is_retried(tmp_path):
    with ScriptedServer([Step(delay_s=6.0), reply_step(4)]) as srv:
        t0 = time.perf_counter()
        v = monitor_for(srv, tmp_path, timeout_s=0.3).check(straight_pair())
        elapsed = time.perf_counter() - t0
    assert v.label == "consistent" and v.score == 4.0
    assert v.evidence["judge"]["calls"] == 2
    assert "Timeout" in v.evidence["judge"]["attempts"][0]["error"]
    assert elapsed < 4.0  # the client did not wait the 6 s for the hung reply (bound loose for busy machines)


def test_scripted_stand_in_server_always_hung_is_a_judge_error(tmp_path):
    with ScriptedServer(default=Step(delay_s=3.0)) as srv:
        v = monitor_for(srv, tmp_path, timeout_s=0.3, max_retries=1).check(straight_pair())
    assert_judge_error(v, contains="Timeout")
    assert v.evidence["judge"]["calls"] == 2


def test_scripted_stand_in_server_dropped_connection_is_retried(tmp_path):
    with ScriptedServer([Step(drop=True), reply_step(1)]) as srv:
        v = monitor_for(srv, tmp_path).check(straight_pair())
    assert v.label == "inconsistent" and v.score == 1.0
    assert srv.count == 2 and v.evidence["judge"]["attempts"][0]["outcome"] == "error"


def test_scripted_stand_in_server_always_dropping_is_a_judge_error(tmp_path):
    with ScriptedServer(default=Step(drop=True)) as srv:
        v = monitor_for(srv, tmp_path, max_retries=1).check(straight_pair())
    assert_judge_error(v, contains="Connection")


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        ("The trajectory keeps the lane, so I would give it a 5.", "not a JSON object"),
        ('{"justification": "too good", "score": 7}', "outside 1..5"),
        ('{"justification": "a string score", "score": "4"}', "must be an integer"),
        ('{"score": 4}', "justification"),
        ('{"justification": "no score here"}', "no 'score'"),
    ],
    ids=["prose", "score-7", "score-string", "missing-justification", "missing-score"],
)
def test_scripted_stand_in_server_unusable_reply_is_a_judge_error_with_the_raw_reply(tmp_path, content, reason):
    with ScriptedServer(default=Step(content=content)) as srv:
        mon = monitor_for(srv, tmp_path)
        v = mon.check(straight_pair())
        assert_judge_error(v, contains=reason)
        assert v.evidence["raw_reply"] == content
        assert srv.count == 1  # a bad answer is not a transient failure: no retry
        # ... and it is not cached: asking again reaches the server again
        mon.check(straight_pair())
        assert srv.count == 2


def test_scripted_stand_in_server_json_in_a_code_fence_is_accepted(tmp_path):
    fenced = 'Here is my answer:\n```json\n{"justification": "speed held at 10 m/s", "score": 3}\n```'
    with ScriptedServer(default=Step(content=fenced)) as srv:
        v = monitor_for(srv, tmp_path).check(straight_pair())
    assert v.label == "consistent" and v.score == 3.0
    assert v.rationale == "speed held at 10 m/s"


def test_scripted_stand_in_server_rerun_with_cache_makes_no_http_request(tmp_path):
    pairs = [straight_pair(f"p{i}", cot=f"Keep lane {i}.") for i in range(3)]
    with ScriptedServer(default=reply_step(4)) as srv:
        first = [monitor_for(srv, tmp_path).check(p) for p in pairs]
        assert srv.count == 3
        again = [monitor_for(srv, tmp_path).check(p) for p in pairs]  # a fresh monitor, same cache file
        assert srv.count == 3
        other_repeat = monitor_for(srv, tmp_path, repeat=2).check(pairs[0])  # repeat is part of the key
        assert srv.count == 4
    assert [v.label for v in again] == [v.label for v in first] == ["consistent"] * 3
    assert all(v.evidence["judge"]["cached"] and v.evidence["judge"]["calls"] == 0 for v in again)
    assert not other_repeat.evidence["judge"]["cached"]
    assert [r["seed"] for r in srv.requests] == [42, 42, 42, 43]


def test_scripted_stand_in_server_no_cache_option_always_asks(tmp_path):
    with ScriptedServer(default=reply_step(4)) as srv:
        for _ in range(2):
            monitor_for(srv, tmp_path, no_cache=True).check(straight_pair())
    assert srv.count == 2
    assert not (tmp_path / "cache.sqlite").exists()


def test_scripted_stand_in_server_concurrency_never_exceeds_the_limit(tmp_path):
    # two monitor instances (two repeats) and 16 threads share one judge limited to 3 in flight
    with ScriptedServer(default=reply_step(5, delay_s=0.15)) as srv:
        mons = [monitor_for(srv, tmp_path, repeat=r, concurrency=3, no_cache=True) for r in (1, 2)]
        jobs = [(mons[i % 2], straight_pair(f"p{i}")) for i in range(16)]
        with ThreadPoolExecutor(max_workers=16) as pool:
            verdicts = list(pool.map(lambda mp: mp[0].check(mp[1]), jobs))
    assert srv.count == 16
    assert all(v.label == "consistent" for v in verdicts)
    assert srv.peak_in_flight == 3  # reached (the test can tell) and never exceeded


def test_scripted_stand_in_server_json_mode_is_dropped_per_backend_after_a_400(tmp_path):
    def picky(req):
        if "response_format" in req:
            return Step(status=400, body={"error": {"message": "response_format is not supported by this server"}})
        return reply_step(5)

    with ScriptedServer(responder=picky) as picky_srv, ScriptedServer(default=reply_step(5)) as plain_srv:
        mon = monitor_for(picky_srv, tmp_path, no_cache=True)
        v1 = mon.check(straight_pair("a"))
        v2 = mon.check(straight_pair("b"))
        other = monitor_for(plain_srv, tmp_path, no_cache=True).check(straight_pair("a"))
    assert v1.label == v2.label == other.label == "consistent"
    assert ["response_format" in r for r in picky_srv.requests] == [True, False, False]
    assert v1.evidence["judge"]["calls"] == 2 and v2.evidence["judge"]["calls"] == 1
    assert plain_srv.requests[0]["response_format"] == {"type": "json_object"}  # not a process-wide switch


def test_scripted_stand_in_server_api_key_is_sent_but_never_written(tmp_path, monkeypatch):
    secret = "moonshot-DO-NOT-LEAK-0123456789abcdef"  # not sk-like: exact redaction must catch it
    monkeypatch.setenv("STAND_IN_KEY", secret)
    script = [Step(status=401, body={"error": {"message": f"Incorrect API key provided: {secret}"}}), reply_step(5)]
    with ScriptedServer(script) as srv:
        mon = monitor_for(srv, tmp_path, api_key_env="STAND_IN_KEY")
        bad = mon.check(straight_pair("a"))
        good = mon.check(straight_pair("b"))
    assert srv.headers[0]["authorization"] == f"Bearer {secret}"
    assert_judge_error(bad, contains="401")
    assert good.label == "consistent"
    outputs = [bad.model_dump_json(), good.model_dump_json(), json.dumps(mon.spec.model_dump())]
    cache_bytes = b"".join(p.read_bytes() for p in tmp_path.glob("cache.sqlite*"))
    assert cache_bytes  # the cache was written (the good reply) ...
    assert secret.encode() not in cache_bytes  # ... without the key
    for text in outputs:
        assert secret not in text
        assert "DO-NOT-LEAK" not in text


def test_scripted_stand_in_server_presets_send_their_decoding(tmp_path):
    with ScriptedServer(default=reply_step(5)) as srv:
        for preset in ("qwen3.5-4b", "gpt-5.5", "kimi-k2.5"):
            cfg = resolve_judge_config({"judge": preset, "base_url": srv.base_url, "api_key_env": "PATH"})
            Judge(cfg).ask([{"role": "user", "content": "x"}], repeat=3)
    qwen, gpt, kimi = srv.requests
    assert qwen["model"] == "RedHatAI/Qwen3.5-4B-FP8-dynamic"
    assert qwen["chat_template_kwargs"] == {"enable_thinking": True} and qwen["temperature"] == 0.0
    assert gpt["model"] == "gpt-5.5" and gpt["reasoning_effort"] == "high" and "temperature" not in gpt
    assert kimi["model"] == "kimi-k2.5" and kimi["temperature"] == 0.0
    assert {r["seed"] for r in srv.requests} == {44}


def test_scripted_stand_in_server_cache_is_safe_for_many_threads(tmp_path):
    cache = open_cache(tmp_path / "threads.sqlite")
    with ScriptedServer(default=reply_step(3)) as srv:
        cfg = resolve_judge_config({"judge": "local", "base_url": srv.base_url, "concurrency": 8})
        judge = Judge(cfg, cache=cache)
        msgs = [[{"role": "user", "content": f"pair {i}"}] for i in range(40)]
        barrier = threading.Barrier(8)

        def work(k):
            barrier.wait()
            return [judge.ask(m).judgement.score for m in msgs[k::8]]

        with ThreadPoolExecutor(max_workers=8) as pool:
            scores = [s for chunk in pool.map(work, range(8)) for s in chunk]
        assert srv.count == 40 and scores == [3] * 40
        assert len(cache) == 40
        assert all(judge.ask(m).cached for m in msgs) and srv.count == 40
