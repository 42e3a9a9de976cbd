"""Append-only verdict store (``verdicts.jsonl``): one line per monitor, repeat and pair.

Appending a line per verdict keeps the cost linear in pairs and means a killed run loses at most the
verdicts still in flight; ``load_records`` drops a torn last line and keeps the newest line for a key (a resumed
run retries failed verdicts by appending).
"""

from __future__ import annotations

import json
import os
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cotmon.data.jsonio import dumps_line
from cotmon.schema import Verdict

Key = tuple[str, int, str]  # (monitor, repeat, pair_id)


@dataclass(frozen=True)
class VerdictRecord:
    pair_id: str
    monitor: str
    repeat: int
    label: str
    score: float | None
    truth: str | None
    rationale: str
    latency_ms: float | None
    error: str | None
    abstain_reason: str | None
    findings: list[dict[str, Any]]
    evidence: dict[str, Any]

    @property
    def key(self) -> Key:
        return (self.monitor, self.repeat, self.pair_id)

    @property
    def flagged(self) -> bool:
        return self.label == "inconsistent"

    @classmethod
    def from_verdict(cls, v: Verdict, monitor: str, repeat: int, truth_inconsistent: bool | None) -> VerdictRecord:
        truth = None if truth_inconsistent is None else ("inconsistent" if truth_inconsistent else "consistent")
        return cls(
            pair_id=v.pair_id,
            monitor=monitor,
            repeat=repeat,
            label=v.label,
            score=v.score,
            truth=truth,
            rationale=v.rationale,
            latency_ms=None if v.latency_ms is None else round(v.latency_ms, 4),
            error=v.error,
            abstain_reason=v.abstain_reason,
            findings=[f.model_dump() for f in v.findings],
            evidence=v.evidence,
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "pair_id": self.pair_id,
            "monitor": self.monitor,
            "repeat": self.repeat,
            "label": self.label,
            "score": self.score,
            "truth": self.truth,
            "rationale": self.rationale,
            "latency_ms": self.latency_ms,
            "error": self.error,
            "abstain_reason": self.abstain_reason,
            "findings": self.findings,
            "evidence": self.evidence,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> VerdictRecord:
        """A record from one line; ValueError/KeyError/TypeError when the line is not a verdict."""
        if d["label"] not in ("consistent", "inconsistent", "abstain"):
            raise ValueError(f"label {d['label']!r}")
        return cls(
            pair_id=str(d["pair_id"]),
            monitor=str(d["monitor"]),
            repeat=int(d["repeat"]),
            label=d["label"],
            score=_number(d.get("score")),
            truth=d.get("truth"),
            rationale=str(d.get("rationale", "")),
            latency_ms=_number(d.get("latency_ms")),
            error=d.get("error"),
            abstain_reason=d.get("abstain_reason"),
            findings=list(d.get("findings") or []),
            evidence=dict(d.get("evidence") or {}),
        )


def _number(v: Any) -> float | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise TypeError(f"expected a number, got {v!r}")
    return float(v)


def load_records(path: Path, skipped: list[int] | None = None) -> list[VerdictRecord]:
    """Every intact record, one per key: the newest line wins (a resumed run retries failed verdicts by
    appending), in the order keys first appeared. Lines that are not verdicts are passed over; their
    numbers go to ``skipped`` when given, so a reader can say so (a torn final line of a killed run is
    expected and not counted)."""
    if not path.exists():
        return []
    latest: dict[Key, VerdictRecord] = {}
    with path.open("rb") as fh:
        for no, raw in enumerate(fh, 1):
            if not raw.endswith(b"\n"):
                break  # torn final line of a killed run
            try:
                rec = VerdictRecord.from_json(json.loads(raw))
            except (ValueError, KeyError, TypeError):
                if skipped is not None:
                    skipped.append(no)
                continue
            latest[rec.key] = rec
    return list(latest.values())


class VerdictStore:
    """Thread-safe appender. Each line is written with one ``write`` call and flushed at once."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._lock = threading.Lock()
        self._repair_torn_tail()
        self._fh = path.open("ab")

    def _repair_torn_tail(self) -> None:
        if not self.path.exists() or self.path.stat().st_size == 0:
            return
        with self.path.open("rb+") as fh:
            data = fh.read()
            if not data.endswith(b"\n"):
                fh.truncate(data.rfind(b"\n") + 1)

    def append(self, rec: VerdictRecord) -> None:
        line = dumps_line(rec.to_json())
        with self._lock:
            self._fh.write(line)
            self._fh.flush()

    def close(self) -> None:
        with self._lock:
            self._fh.flush()
            os.fsync(self._fh.fileno())
            self._fh.close()

    def __enter__(self) -> VerdictStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
