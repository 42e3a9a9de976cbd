"""Persistent judge response cache (SQLite, WAL) so a rerun costs nothing and a killed run resumes.

Keyed by (base URL, model, messages, decoding params, repeat index). Only replies that parsed into a
valid judgement are stored, so a transient garbage reply is asked again next time. One connection per
thread (SQLite connections must not be shared across threads); WAL lets readers and a writer overlap.
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import threading
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

__all__ = ["CACHE_FILE", "ResponseCache", "cache_key", "default_cache_path"]

CACHE_FILE = "judge-cache.sqlite"
_SCHEMA = """
CREATE TABLE IF NOT EXISTS responses (
  key TEXT PRIMARY KEY,
  model TEXT NOT NULL,
  base_url TEXT NOT NULL,
  payload TEXT NOT NULL,
  created REAL NOT NULL
)
"""


def default_cache_path(env: Mapping[str, str] | None = None) -> Path:
    """``$COTMON_CACHE_DIR`` or ``$XDG_CACHE_HOME/cotmon`` or ``~/.cache/cotmon``, then judge-cache.sqlite."""
    env = os.environ if env is None else env
    if env.get("COTMON_CACHE_DIR"):
        return Path(env["COTMON_CACHE_DIR"]).expanduser() / CACHE_FILE
    base = Path(env["XDG_CACHE_HOME"]).expanduser() if env.get("XDG_CACHE_HOME") else Path.home() / ".cache"
    return base / "cotmon" / CACHE_FILE


def cache_key(
    base_url: str, model: str, messages: list[dict[str, Any]], decoding: Mapping[str, Any], repeat: int
) -> str:
    blob = json.dumps(
        {
            "base_url": base_url.rstrip("/"),
            "model": model,
            "messages": messages,
            "decoding": dict(decoding),
            "repeat": int(repeat),
        },
        sort_keys=True,
        ensure_ascii=False,
        separators=(",", ":"),
    )
    return hashlib.sha256(blob.encode()).hexdigest()


class ResponseCache:
    """Thread-safe key -> JSON payload store: one connection shared by every thread, serialised by a lock
    (a cache lookup takes microseconds next to a judge call, and there is nothing to leak per thread)."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path).expanduser()
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db: sqlite3.Connection | None = sqlite3.connect(self.path, timeout=30.0, check_same_thread=False)
        with self._lock:
            self._db.execute("PRAGMA busy_timeout=30000")
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute(_SCHEMA)
            self._db.commit()

    def _conn(self) -> sqlite3.Connection:
        if self._db is None:
            raise sqlite3.ProgrammingError(f"the response cache {self.path} is closed")
        return self._db

    def get(self, key: str) -> dict[str, Any] | None:
        with self._lock:
            row = self._conn().execute("SELECT payload FROM responses WHERE key = ?", (key,)).fetchone()
        return json.loads(row[0]) if row else None

    def put(self, key: str, *, model: str, base_url: str, payload: Mapping[str, Any]) -> None:
        text = json.dumps(dict(payload), ensure_ascii=False, sort_keys=True)
        with self._lock:
            conn = self._conn()
            conn.execute(
                "INSERT OR REPLACE INTO responses (key, model, base_url, payload, created) VALUES (?, ?, ?, ?, ?)",
                (key, model, base_url, text, time.time()),
            )
            conn.commit()

    def __len__(self) -> int:
        with self._lock:
            return int(self._conn().execute("SELECT COUNT(*) FROM responses").fetchone()[0])

    def close(self) -> None:
        with self._lock:
            if self._db is not None:
                self._db.close()
                self._db = None
