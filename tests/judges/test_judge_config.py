"""Presets, COTMON_* environment overrides, option overrides, and the key staying out of configs."""

from __future__ import annotations

import random

import pytest

from cotmon.errors import ConfigError
from cotmon.judges import PRESETS, RetryPolicy, api_key_for, judge_status, resolve_judge_config, seed_for_repeat


def test_no_judge_is_a_config_error_that_lists_the_presets():
    with pytest.raises(ConfigError) as info:
        resolve_judge_config({}, env={})
    for name in ("gpt-5.5", "kimi-k2.5", "qwen3.5-4b", "local"):
        assert name in str(info.value)


def test_unknown_preset_lists_the_presets():
    with pytest.raises(ConfigError, match=r"qwen3\.5-4b"):
        resolve_judge_config({"judge": "gpt-4"}, env={})


def test_presets_carry_the_paper_decoding():
    gpt, kimi, qwen, local = (PRESETS[k] for k in ("gpt-5.5", "kimi-k2.5", "qwen3.5-4b", "local"))
    assert gpt.base_url is None and gpt.api_key_env == "OPENAI_API_KEY"
    assert "temperature" not in gpt.decoding(1) and gpt.decoding(1)["reasoning_effort"] == "high"
    assert kimi.base_url == "https://api.moonshot.ai/v1" and kimi.api_key_env == "MOONSHOT_API_KEY"
    assert kimi.decoding(1)["temperature"] == 0.0
    assert qwen.base_url == "http://127.0.0.1:8000/v1" and qwen.model == "RedHatAI/Qwen3.5-4B-FP8-dynamic"
    assert qwen.decoding(1)["extra_body"]["chat_template_kwargs"] == {"enable_thinking": True}
    assert not local.api_key_required


def test_seed_is_42_plus_repeat_minus_one():
    assert [seed_for_repeat(r) for r in (1, 2, 3)] == [42, 43, 44]
    assert PRESETS["kimi-k2.5"].decoding(3)["seed"] == 44


def test_options_override_environment_which_overrides_the_preset():
    env = {
        "COTMON_JUDGE": "kimi-k2.5",
        "COTMON_MODEL": "env-model",
        "COTMON_BASE_URL": "http://env:1/v1",
        "COTMON_JUDGE_TIMEOUT_S": "7.5",
        "COTMON_JUDGE_MAX_RETRIES": "1",
    }
    cfg = resolve_judge_config({}, env=env)
    assert (cfg.preset, cfg.model, cfg.base_url, cfg.timeout_s, cfg.max_retries) == (
        "kimi-k2.5",
        "env-model",
        "http://env:1/v1",
        7.5,
        1,
    )
    cfg = resolve_judge_config({"judge": "local", "model": "opt-model", "timeout_s": 3}, env=env)
    assert (cfg.preset, cfg.model, cfg.base_url, cfg.timeout_s) == ("local", "opt-model", "http://env:1/v1", 3.0)


def test_local_judge_url_points_the_local_preset():
    cfg = resolve_judge_config({"judge": "local"}, env={"COTMON_LOCAL_JUDGE_URL": "http://127.0.0.1:9999/v1"})
    assert cfg.base_url == "http://127.0.0.1:9999/v1"


@pytest.mark.parametrize("bad", [{"concurrency": 0}, {"timeout_s": 0}, {"max_retries": -1}, {"timeout_s": "soon"}])
def test_bad_judge_options_are_config_errors(bad):
    with pytest.raises(ConfigError):
        resolve_judge_config({"judge": "local", **bad}, env={})


def test_missing_key_is_a_config_error_naming_the_variable_not_a_value():
    cfg = resolve_judge_config({"judge": "gpt-5.5"}, env={})
    with pytest.raises(ConfigError, match=r"\$OPENAI_API_KEY"):
        api_key_for(cfg, env={})
    assert api_key_for(cfg, env={"OPENAI_API_KEY": "k-1"}) == "k-1"
    assert api_key_for(resolve_judge_config({"judge": "local"}, env={}), env={}) == "EMPTY"


def test_naming_a_key_variable_for_a_local_judge_makes_it_required():
    cfg = resolve_judge_config({"judge": "local", "api_key_env": "MY_KEY"}, env={})
    with pytest.raises(ConfigError, match="MY_KEY"):
        api_key_for(cfg, env={})


def test_public_config_names_the_key_variable_only():
    env = {"COTMON_JUDGE": "kimi-k2.5", "MOONSHOT_API_KEY": "secret-value-123"}
    cfg = resolve_judge_config({}, env=env)
    assert "secret-value-123" not in repr(cfg) and "secret-value-123" not in str(cfg.public())
    assert cfg.public()["api_key_env"] == "MOONSHOT_API_KEY"


def test_judge_status_explains_how_to_enable_and_when_it_is_ready():
    off = judge_status(["llm", "f-llm"], env={})
    assert "not enabled" in off and "--judge" in off and "make local-judge" in off
    assert "OPENAI_API_KEY" in judge_status(options={"judge": "gpt-5.5"}, env={})
    on = judge_status(env={"COTMON_JUDGE": "kimi-k2.5", "MOONSHOT_API_KEY": "x"})
    assert on.startswith("llm, f-llm: available") and "kimi-k2.5" in on


def test_backoff_grows_exponentially_with_jitter_and_honours_retry_after():
    policy = RetryPolicy(max_retries=5, base_delay_s=1.0, max_delay_s=10.0)
    rng = random.Random(0)
    for k in range(6):
        cap = min(10.0, 2.0**k)
        delays = [policy.delay_s(k, rng=rng) for _ in range(50)]
        assert all(0.5 * cap <= d <= cap for d in delays)
        assert len(set(delays)) > 1  # jittered
    assert policy.delay_s(0, retry_after=3.0) == 3.0
    assert policy.delay_s(0, retry_after=999.0) == 10.0
