"""Replay a dataset against a running service at a fixed rate and measure what a simulator would see.

Open-loop schedule: request i is due at ``t0 + i / rate`` whatever earlier answers took (a small pool
sends them), so a slow service shows up as latency and lag instead of silently lowering the rate.
Scenes are uploaded once before the clock starts, and per-cycle requests carry ``scene_id``, as in a
simulator session.
"""

from __future__ import annotations

import threading
import time
from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Literal

import orjson

from cotmon.client import Client, ServiceError, pair_payload
from cotmon.data.scene import with_scene
from cotmon.errors import CotmonError
from cotmon.evaluate.metrics import latency_percentiles
from cotmon.schema import Pair

__all__ = ["SceneMode", "prepare_payloads", "run_stream"]

SceneMode = Literal["upload", "strip", "keep"]


def prepare_payloads(
    client: Client, pairs: Sequence[Pair], monitor: str | None, scenes: SceneMode
) -> tuple[list[bytes], int]:
    """One encoded body per pair, and the number of scenes uploaded. ``upload``: each distinct scene is sent once and referenced by id;
    ``strip``: map, actors and scene_file are left out; ``keep``: the pair as in the JSONL file. A scene
    file that cannot be read raises (DataError naming it) rather than sending the pair without its map."""
    uploaded: dict[str, str] = {}
    out = []
    for pair in pairs:
        body = pair_payload(pair, monitor=monitor)
        if scenes != "keep":
            for key in ("map", "actors", "scene_file"):
                body.pop(key, None)
        if scenes == "upload" and (pair.map is not None or pair.scene_file is not None):
            key = pair.scene_file or f"inline:{pair.pair_id}"
            if key not in uploaded:
                loaded = with_scene(pair)  # a scene that cannot be read is bad input: stop, naming the file
                if loaded.map is not None:
                    uploaded[key] = client.upload_scene(loaded.map, loaded.actors).scene_id
            if key in uploaded:
                body["scene_id"] = uploaded[key]
        out.append(orjson.dumps(body, option=orjson.OPT_SERIALIZE_NUMPY))
    return out, len(uploaded)


_percentiles = latency_percentiles


def run_stream(
    client: Client,
    pairs: Sequence[Pair],
    *,
    rate_hz: float = 50.0,
    duration_s: float = 60.0,
    monitor: str | None = None,
    scenes: SceneMode = "upload",
    concurrency: int = 4,
) -> dict[str, Any]:
    """Send ``rate_hz * duration_s`` checks, cycling through ``pairs``; returns latency and error counts."""
    if not pairs:
        raise CotmonError("the dataset has no pairs to send")
    if rate_hz <= 0 or duration_s <= 0:
        raise CotmonError("--rate and --duration must be positive")
    t_up = time.perf_counter()
    payloads, n_scenes = prepare_payloads(client, pairs, monitor, scenes)
    upload_s = time.perf_counter() - t_up
    n_total = max(1, round(rate_hz * duration_s))
    latencies: list[float] = []
    labels: Counter[str] = Counter()
    reasons: Counter[str] = Counter()
    errors: list[str] = []
    lag_ms = 0.0
    lock = threading.Lock()

    def send(i: int) -> None:
        t0 = time.perf_counter()
        try:
            verdict = client.post_json("/v1/check", payloads[i % len(payloads)])
        except ServiceError as exc:
            with lock:
                errors.append(str(exc))
            return
        ms = (time.perf_counter() - t0) * 1e3
        with lock:
            latencies.append(ms)
            labels[verdict.get("label", "?")] += 1
            if verdict.get("abstain_reason"):
                reasons[verdict["abstain_reason"]] += 1

    with ThreadPoolExecutor(max_workers=max(1, concurrency), thread_name_prefix="cotmon-stream") as pool:
        start = time.perf_counter()
        for i in range(n_total):
            due = start + i / rate_hz
            delay = due - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            else:
                lag_ms = max(lag_ms, -delay * 1e3)
            pool.submit(send, i)
    elapsed = time.perf_counter() - start
    return {
        "url": str(client.base_url),
        "monitor": monitor,
        "scenes": scenes,
        "rate_hz": rate_hz,
        "duration_s": duration_s,
        "sent": n_total,
        "ok": len(latencies),
        "errors": len(errors),
        "error_samples": errors[:5],
        "latency_ms": _percentiles(latencies),
        "achieved_rate_hz": round(n_total / elapsed, 2) if elapsed > 0 else None,
        "max_send_lag_ms": round(lag_ms, 3),
        "labels": dict(labels),
        "abstain_reasons": dict(reasons),
        "scenes_uploaded": n_scenes,
        "setup_s": round(upload_s, 3),
    }
