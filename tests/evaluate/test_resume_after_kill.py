"""A real subprocess is SIGKILLed mid-run and resumed: same verdicts, no duplicates, nothing missing."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

SCRIPT = Path(__file__).with_name("slow_replay_script.py")


def eval_args(dev_root, out, *extra):
    return [str(dev_root), "-m", "slow-replay", "--repeats", "3", "--jobs", "2", "--out", str(out), "--json", *extra]


def verdict_lines(out):
    return [json.loads(line) for line in (out / "verdicts.jsonl").read_text().splitlines()]


def test_sigkill_then_resume_equals_an_uninterrupted_run(dev_root, tmp_path):
    killed = tmp_path / "killed"
    proc = subprocess.Popen(
        [sys.executable, str(SCRIPT), "0.01", "eval", *eval_args(dev_root, killed)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env={**os.environ, "HOLD_AFTER": "50"},
    )  # checks after the 50th hang until killed
    verdicts = killed / "verdicts.jsonl"
    deadline = time.time() + 60
    while time.time() < deadline:
        if verdicts.exists() and verdicts.read_bytes().count(b"\n") >= 50:
            break
        time.sleep(0.01)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = verdicts.read_bytes().count(b"\n")
    assert 50 <= partial < 120, "the kill must land mid-run"
    assert not (killed / "summary.json").exists()

    resumed = subprocess.run(
        [sys.executable, str(SCRIPT), "0", "eval", *eval_args(dev_root, killed, "--resume")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert resumed.returncode == 0, resumed.stderr
    clean = tmp_path / "clean"
    full = subprocess.run(
        [sys.executable, str(SCRIPT), "0", "eval", *eval_args(dev_root, clean)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert full.returncode == 0, full.stderr

    def key(v):
        return (v["repeat"], v["pair_id"])

    a, b = verdict_lines(killed), verdict_lines(clean)
    assert len(a) == len({key(v) for v in a}) == 120  # no duplicates, none missing
    assert sorted((key(v), v["label"], v["score"]) for v in a) == sorted((key(v), v["label"], v["score"]) for v in b)
    sa, sb = (json.loads((d / "summary.json").read_text()) for d in (killed, clean))
    strip = [{k: r[k] for k in ("repeat", "tp", "fp", "fn", "tn", "missing")} for r in sa["runs"]]
    assert strip == [{k: r[k] for k in ("repeat", "tp", "fp", "fn", "tn", "missing")} for r in sb["runs"]]


def test_existing_run_is_not_overwritten_without_asking(dev_root, tmp_path):
    out = tmp_path / "run"
    args = [sys.executable, str(SCRIPT), "0", "eval", *eval_args(dev_root, out)]
    assert subprocess.run(args, capture_output=True, timeout=120).returncode == 0
    again = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert again.returncode == 2 and "--resume" in again.stderr
    assert len(verdict_lines(out)) == 120
