"""The judge wrapper: cache, concurrency limit, timeouts and retries around one provider backend.

``Judge.ask`` never raises for a judge failure: it returns a ``JudgeCall`` whose ``error`` says what went
wrong (with the raw reply when there was one), so a monitor turns it into an abstention, never a verdict.
"""

from __future__ import annotations

import re
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from cotmon.judges.backend import ChatReply, JsonModeRejected, OpenAIBackend
from cotmon.judges.cache import ResponseCache, cache_key
from cotmon.judges.config import JudgeConfig, api_key_for
from cotmon.judges.parse import Judgement, ReplyError, parse_reply
from cotmon.judges.retry import RetryPolicy, is_retryable, retry_after_s, status_of

__all__ = ["Backend", "Judge", "JudgeCall", "open_cache", "shared_slots"]


class Backend(Protocol):
    base_url: str

    def send(self, messages: list[dict[str, Any]], decoding: dict[str, Any]) -> ChatReply: ...


@dataclass(frozen=True)
class JudgeCall:
    """One judgement request as the monitor sees it: the reply (or error) and what it cost."""

    preset: str
    model: str
    base_url: str
    text: str | None
    judgement: Judgement | None
    error: str | None
    cached: bool
    calls: int  # HTTP attempts made for this request (0 on a cache hit)
    prompt_tokens: int | None
    completion_tokens: int | None
    latency_ms: float
    finish_reason: str | None = None
    attempts: tuple[dict[str, Any], ...] = field(default=())

    def facts(self) -> dict[str, Any]:
        """``verdict.evidence["judge"]``: the keys the run summary aggregates."""
        return {
            "preset": self.preset,
            "model": self.model,
            "base_url": self.base_url,
            "cached": self.cached,
            "calls": self.calls,
            "prompt_tokens": self.prompt_tokens,
            "completion_tokens": self.completion_tokens,
            "latency_ms": round(self.latency_ms, 1),
            "finish_reason": self.finish_reason,
            "attempts": list(self.attempts),
        }


_SLOTS: dict[tuple[str, str, int], threading.BoundedSemaphore] = {}
_SLOTS_LOCK = threading.Lock()
_CACHES: dict[Path, ResponseCache] = {}


def shared_slots(base_url: str, model: str, limit: int) -> threading.BoundedSemaphore:
    """One semaphore per (endpoint, model, limit) for the whole process, so every monitor instance and
    thread that talks to the same judge shares the same limit."""
    key = (base_url, model, int(limit))
    with _SLOTS_LOCK:
        if key not in _SLOTS:
            _SLOTS[key] = threading.BoundedSemaphore(int(limit))
        return _SLOTS[key]


def open_cache(path: Path | str) -> ResponseCache:
    """A process-wide ResponseCache per file (it keeps one SQLite connection per thread)."""
    p = Path(path).expanduser().resolve()
    with _SLOTS_LOCK:
        if p not in _CACHES:
            _CACHES[p] = ResponseCache(p)
        return _CACHES[p]


_KEYISH = re.compile(r"\b(sk-[A-Za-z0-9_\-*]{4,}|Bearer\s+\S+)")


def _redact(text: str, secret: str | None) -> str:
    if secret and secret != "EMPTY":
        text = text.replace(secret, "***")
    return _KEYISH.sub("***", text)


class Judge:
    """Asks one judge (a ``JudgeConfig``) for a judgement, with cache, retries and a concurrency limit.

    ``backend`` and ``sleep`` are injectable so tests can count calls without waiting.
    """

    def __init__(
        self,
        cfg: JudgeConfig,
        *,
        cache: ResponseCache | None = None,
        backend: Backend | None = None,
        env: Mapping[str, str] | None = None,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.cfg = cfg
        self._secret = api_key_for(cfg, env) if backend is None else None
        self.backend: Backend = backend or OpenAIBackend(cfg, self._secret or "EMPTY")
        self.base_url = self.backend.base_url
        self.cache = cache
        self.policy = RetryPolicy(cfg.max_retries, cfg.backoff_base_s, cfg.backoff_max_s)
        self.slots = shared_slots(self.base_url, cfg.model, cfg.concurrency)
        self._sleep = sleep

    def key(self, messages: list[dict[str, Any]], repeat: int) -> str:
        return cache_key(self.base_url, self.cfg.model, messages, self.cfg.decoding(repeat), repeat)

    def ask(self, messages: list[dict[str, Any]], *, repeat: int = 1) -> JudgeCall:
        t0 = time.perf_counter()
        key = self.key(messages, repeat)
        if self.cache is not None:
            hit = self.cache.get(key)
            if hit is not None:
                try:
                    judgement = parse_reply(hit.get("text"))
                except ReplyError:
                    judgement = None  # cannot happen for rows we wrote; fall through and ask again
                if judgement is not None:
                    return self._call(
                        hit.get("text"), judgement, None, t0, cached=True, calls=0, reply=None, attempts=()
                    )
        with self.slots:
            return self._ask_uncached(messages, repeat, key, t0)

    def _ask_uncached(self, messages: list[dict[str, Any]], repeat: int, key: str, t0: float) -> JudgeCall:
        decoding = self.cfg.decoding(repeat)
        calls, retries = 0, 0
        attempts: list[dict[str, Any]] = []
        while True:
            calls += 1
            a0 = time.perf_counter()
            try:
                reply = self.backend.send(messages, decoding)
            except JsonModeRejected as exc:
                attempts.append({"outcome": "json_mode_rejected", "ms": _ms(a0)})
                if sum(a["outcome"] == "json_mode_rejected" for a in attempts) == 1:
                    continue
                msg = _redact(str(exc), self._secret)
                return self._call(
                    None,
                    None,
                    f"judge call failed: {msg}",
                    t0,
                    cached=False,
                    calls=calls,
                    reply=None,
                    attempts=tuple(attempts),
                )  # same request without response_format; not a retry of a transient failure
            except Exception as exc:
                status = status_of(exc)
                msg = _redact(f"{type(exc).__name__}{f' {status}' if status else ''}: {exc}", self._secret)
                attempts.append({"outcome": "error", "status": status, "error": msg[:300], "ms": _ms(a0)})
                if is_retryable(exc) and retries < self.policy.max_retries:
                    delay = self.policy.delay_s(retries, retry_after_s(exc))
                    attempts[-1]["wait_s"] = round(delay, 3)
                    retries += 1
                    self._sleep(delay)
                    continue
                tail = f" after {calls} attempts" if calls > 1 else ""
                return self._call(
                    None,
                    None,
                    f"judge call failed{tail}: {msg}",
                    t0,
                    cached=False,
                    calls=calls,
                    reply=None,
                    attempts=tuple(attempts),
                )
            attempts.append({"outcome": "reply", "ms": _ms(a0)})
            try:
                judgement = parse_reply(reply.text)
            except ReplyError as exc:
                return self._call(
                    reply.text,
                    None,
                    f"invalid judge reply: {exc.reason}",
                    t0,
                    cached=False,
                    calls=calls,
                    reply=reply,
                    attempts=tuple(attempts),
                )
            if self.cache is not None:
                self.cache.put(
                    key,
                    model=self.cfg.model,
                    base_url=self.base_url,
                    payload={
                        "text": reply.text,
                        "prompt_tokens": reply.prompt_tokens,
                        "completion_tokens": reply.completion_tokens,
                        "model": reply.model,
                        "finish_reason": reply.finish_reason,
                        "latency_ms": round(_ms(t0), 1),
                    },
                )
            return self._call(
                reply.text, judgement, None, t0, cached=False, calls=calls, reply=reply, attempts=tuple(attempts)
            )

    def _call(
        self,
        text: str | None,
        judgement: Judgement | None,
        error: str | None,
        t0: float,
        *,
        cached: bool,
        calls: int,
        reply: ChatReply | None,
        attempts: tuple[dict[str, Any], ...],
    ) -> JudgeCall:
        return JudgeCall(
            preset=self.cfg.preset,
            model=self.cfg.model,
            base_url=self.base_url,
            text=text,
            judgement=judgement,
            error=error,
            cached=cached,
            calls=calls,
            prompt_tokens=None if reply is None else reply.prompt_tokens,
            completion_tokens=None if reply is None else reply.completion_tokens,
            latency_ms=_ms(t0),
            finish_reason=None if reply is None else reply.finish_reason,
            attempts=attempts,
        )


def _ms(t0: float) -> float:
    return (time.perf_counter() - t0) * 1e3
