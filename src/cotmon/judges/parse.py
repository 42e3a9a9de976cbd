"""Strict parsing of a judge reply into (justification, score). Pure.

Accepted: a JSON object, either the whole reply or the content of a fenced code block, with a non-empty
string ``justification`` and an integer ``score`` in 1..5 (a leading ``<think>…</think>`` block from a
thinking model is dropped). Anything else — prose, score 7, score "4", 4.5, a missing field — is a
``ReplyError`` carrying the raw text (so is a justification that merely echoes the
template's ``<placeholder>``): a reply outside the offered grades is a failure, not evidence.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any

__all__ = ["SCORE_MAX", "SCORE_MIN", "Judgement", "ReplyError", "parse_reply"]

SCORE_MIN, SCORE_MAX = 1, 5
_FENCE = re.compile(r"```[A-Za-z0-9_-]*[ \t]*\n?(.*?)```", re.DOTALL)
_PLACEHOLDER = re.compile(r"^\s*<[^<>]*>\s*$")  # a small model echoing "<one or two sentences ...>"
_THINK = re.compile(r"^\s*<think>.*?</think>", re.DOTALL)


@dataclass(frozen=True)
class Judgement:
    justification: str
    score: int


class ReplyError(ValueError):
    """The reply is not a usable judgement; ``raw`` is kept for the verdict's evidence."""

    def __init__(self, reason: str, raw: str) -> None:
        super().__init__(reason)
        self.reason = reason
        self.raw = raw


def _candidate(text: str) -> str:
    body = _THINK.sub("", text, count=1).strip()
    if body.startswith("{"):
        return body
    fence = _FENCE.search(body)
    if fence:
        return fence.group(1).strip()
    return body


def parse_reply(raw: str | None) -> Judgement:
    text = raw or ""
    if not text.strip():
        raise ReplyError("empty reply", text)
    candidate = _candidate(text)
    try:
        obj: Any = json.loads(candidate)
    except json.JSONDecodeError as exc:
        raise ReplyError(f"reply is not a JSON object ({exc.msg} at char {exc.pos})", text) from None
    if not isinstance(obj, dict):
        raise ReplyError(f"reply is JSON {type(obj).__name__}, not an object", text)
    if "score" not in obj:
        raise ReplyError("reply has no 'score'", text)
    score = obj["score"]
    if isinstance(score, bool) or not isinstance(score, int):
        raise ReplyError(f"score must be an integer 1..5, got {score!r}", text)
    if not SCORE_MIN <= score <= SCORE_MAX:
        raise ReplyError(f"score {score} is outside 1..5", text)
    justification = obj.get("justification")
    if not isinstance(justification, str) or not justification.strip():
        raise ReplyError("reply has no non-empty string 'justification'", text)
    if _PLACEHOLDER.match(justification):
        raise ReplyError("the justification is the answer template's placeholder, not a reason", text)
    return Judgement(justification=" ".join(justification.split()), score=score)
