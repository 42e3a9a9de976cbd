"""``cotmon serve`` as a real process and ``cotmon stream`` against a live server (short runs)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import pytest

from cotmon.cli.main import main
from cotmon.client import Client, ServiceError

pytestmark = pytest.mark.needs_dev_data


def test_stream_sends_at_the_rate_and_reports_latency_and_no_errors(rule_url, dev_root, capsys):
    code = main(
        ["stream", str(dev_root), "--url", rule_url, "--rate", "20", "--duration", "2", "--scenes", "strip", "--json"]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0, out
    assert out["sent"] == 40 and out["ok"] == 40 and out["errors"] == 0
    assert out["latency_ms"]["p50"] > 0 and out["latency_ms"]["p99"] >= out["latency_ms"]["p50"]
    assert sum(out["labels"].values()) == 40


def _stream_unknown_monitor(url, dev_root, capsys) -> tuple[int, dict]:
    code = main(
        [
            "stream",
            str(dev_root),
            "--url",
            url,
            "--rate",
            "20",
            "--duration",
            "0.5",
            "--scenes",
            "strip",
            "--monitor",
            "oracle",
            "--json",
        ]
    )
    return code, json.loads(capsys.readouterr().out)


def test_stream_counts_failed_requests_as_errors(rule_url, dev_root, capsys):
    _, out = _stream_unknown_monitor(rule_url, dev_root, capsys)
    assert out["errors"] == out["sent"] == 10 and out["ok"] == 0 and "HTTP 404" in out["error_samples"][0]


def test_stream_with_errors_exits_1(rule_url, dev_root, capsys):
    code, _ = _stream_unknown_monitor(rule_url, dev_root, capsys)
    assert code == 1


def test_stream_to_nothing_is_a_one_line_error(dev_root, capsys):
    import socket

    with socket.socket() as s:  # a port that was free a moment ago: nothing listens on it
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    assert main(["stream", str(dev_root), "--url", f"http://127.0.0.1:{port}", "--duration", "0.1"]) == 2
    assert "cannot reach" in capsys.readouterr().err


def _start_serve(*args: str, env: dict | None = None) -> tuple[subprocess.Popen, str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "cotmon.cli.main", "serve", "--port", "0", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, **(env or {})},
    )
    line = proc.stdout.readline()
    if not line.startswith("cotmon serve: http://"):
        proc.kill()
        raise AssertionError(line + proc.stderr.read())
    return proc, line.split()[2]


def test_serve_command_binds_loopback_on_a_free_port_and_requires_the_token():
    proc, url = _start_serve("--token-env", "COTMON_TEST_TOKEN", env={"COTMON_TEST_TOKEN": "tok"})
    try:
        assert url.startswith("http://127.0.0.1:")
        deadline = time.monotonic() + 20
        with Client(url, token="tok") as svc:
            while True:
                try:
                    health = svc.health()
                    break
                except ServiceError:
                    if time.monotonic() > deadline:
                        raise
                    time.sleep(0.05)
            assert health.default_monitor == "rule"
            assert [m.name for m in svc.monitors().monitors if m.default] == ["rule"]
        with Client(url) as anonymous, pytest.raises(ServiceError, match="401"):
            anonymous.monitors()
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_serve_refuses_a_missing_token_variable():
    proc = subprocess.run(
        [sys.executable, "-m", "cotmon.cli.main", "serve", "--port", "0", "--token-env", "COTMON_UNSET_VAR_FOR_TEST"],
        capture_output=True,
        text=True,
        timeout=60,
        env={k: v for k, v in os.environ.items() if k != "COTMON_UNSET_VAR_FOR_TEST"},
    )
    assert proc.returncode == 2 and "COTMON_UNSET_VAR_FOR_TEST" in proc.stderr


def test_stream_refuses_a_scene_it_cannot_read(rule_url, dev_dataset, tmp_path, capsys):
    from cotmon.data import write_pairs

    pair = next(p for p in dev_dataset.pairs if p.scene_file)
    broken = tmp_path / "scene.json"
    broken.write_text("{not json")
    path = tmp_path / "pairs.jsonl"
    write_pairs([pair.model_copy(update={"scene_file": str(broken)})], path)
    assert main(["stream", str(path), "--url", rule_url, "--duration", "0.1", "--scenes", "upload"]) == 2
    assert "scene.json" in capsys.readouterr().err  # not sent on without its map
