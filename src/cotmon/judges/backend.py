"""The provider backend: one chat-completion request to an OpenAI-compatible server, nothing more.

Retries, the cache and the concurrency limit live in ``cotmon.judges.judge.Judge``; this class does one
HTTP attempt per ``send``. The SDK's own retries are switched off so every attempt is ours to count.
JSON mode is decided per instance: the first 400 that complains about ``response_format`` turns it off
for this backend only (other servers in the same process keep asking for it).
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass
from typing import Any

from cotmon.judges.config import JudgeConfig

__all__ = ["ChatReply", "JsonModeRejected", "OpenAIBackend"]

_JSON_MODE_COMPLAINT = re.compile(r"response_format|json_object|json[ _]mode", re.IGNORECASE)


@dataclass(frozen=True)
class ChatReply:
    text: str
    prompt_tokens: int | None
    completion_tokens: int | None
    model: str | None
    finish_reason: str | None


class JsonModeRejected(Exception):
    """The server refused ``response_format``; the same request should be sent again without it."""


class OpenAIBackend:
    """Chat completions over the ``openai`` SDK (OpenAI, Moonshot, vLLM, SGLang, llama.cpp servers)."""

    def __init__(self, cfg: JudgeConfig, api_key: str) -> None:
        import openai

        self.cfg = cfg
        self._client = openai.OpenAI(
            api_key=api_key,
            base_url=cfg.base_url,
            timeout=openai.Timeout(cfg.timeout_s, connect=min(cfg.connect_timeout_s, cfg.timeout_s)),
            max_retries=0,
        )
        self.base_url = str(self._client.base_url).rstrip("/")
        self._json_mode = cfg.json_mode
        self._lock = threading.Lock()

    @property
    def json_mode(self) -> bool:
        return self._json_mode

    def send(self, messages: list[dict[str, Any]], decoding: dict[str, Any]) -> ChatReply:
        import openai

        params = dict(decoding)
        extra_body = params.pop("extra_body", None)
        json_mode = self._json_mode
        if json_mode:
            params["response_format"] = {"type": "json_object"}
        try:
            resp = self._client.chat.completions.create(
                model=self.cfg.model, messages=messages, extra_body=extra_body, **params
            )
        except openai.APIStatusError as exc:
            if json_mode and exc.status_code in (400, 422) and _JSON_MODE_COMPLAINT.search(str(exc)):
                with self._lock:
                    self._json_mode = False
                raise JsonModeRejected(str(exc)) from exc
            raise
        if not getattr(resp, "choices", None):
            raise ValueError("the server returned no choices")
        choice = resp.choices[0]
        usage = getattr(resp, "usage", None)
        return ChatReply(
            text=choice.message.content or "",
            prompt_tokens=getattr(usage, "prompt_tokens", None),
            completion_tokens=getattr(usage, "completion_tokens", None),
            model=getattr(resp, "model", None),
            finish_reason=getattr(choice, "finish_reason", None),
        )
