"""The annotation store: one SQLite file (WAL) with annotators, items, assignments and labels.

Labels are append-only — triggers refuse UPDATE and DELETE — so a new label for the same item and
annotator is a new revision and the full history stays auditable. Each revision is a complete snapshot of
the rubric (reliability G/S/L, consistency, trajectory safety, one justification per violation), so "the
latest revision" is all a reader needs. Writers take ``BEGIN IMMEDIATE`` so concurrent processes
serialise on the revision number instead of losing or duplicating revisions.
"""

from __future__ import annotations

import hashlib
import json
import random
import secrets
import sqlite3
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from cotmon.annotate.rubric import AGREEMENT_LABELS, RELIABILITY
from cotmon.errors import ConfigError, DataError
from cotmon.schema import Pair

SCHEMA_VERSION = "1"
BOOL_FIELDS = ("grounded", "action_safe", "coherent", "reliable", "consistent", "traj_safe")
TEXT_FIELDS = ("grounded_just", "action_safe_just", "coherent_just", "consistent_just", "traj_safe_just")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS annotators (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  token_sha256 TEXT UNIQUE,            -- NULL: cannot log in (e.g. imported labels)
  created_at TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS items (
  pair_id TEXT PRIMARY KEY,
  position INTEGER NOT NULL,
  cot TEXT NOT NULL,
  pair_json TEXT NOT NULL,             -- the Pair as cotmon JSON, so the store works without the dataset
  entry_json TEXT,                     -- the original benchmark entry, when the pair came from one
  dataset TEXT NOT NULL,
  added_at TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS assignments (
  annotator_id INTEGER NOT NULL REFERENCES annotators(id),
  pair_id TEXT NOT NULL REFERENCES items(pair_id),
  kind TEXT NOT NULL,                  -- 'items' or 'double'
  assigned_at TEXT NOT NULL,
  PRIMARY KEY (annotator_id, pair_id)
);
CREATE TABLE IF NOT EXISTS labels (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  pair_id TEXT NOT NULL REFERENCES items(pair_id),
  annotator_id INTEGER NOT NULL REFERENCES annotators(id),
  revision INTEGER NOT NULL,
  created_at TEXT NOT NULL,
  step TEXT NOT NULL,                  -- 'reliability', 'consistency' or 'import'
  source TEXT NOT NULL,                -- 'web', 'import', 'api'
  trajectory_seen INTEGER NOT NULL,    -- had this annotator opened the trajectory step before this revision
  grounded INTEGER, action_safe INTEGER, coherent INTEGER, reliable INTEGER,
  consistent INTEGER, traj_safe INTEGER,
  grounded_just TEXT, action_safe_just TEXT, coherent_just TEXT, consistent_just TEXT, traj_safe_just TEXT,
  categories TEXT NOT NULL DEFAULT '[]',
  primary_category TEXT,
  UNIQUE (pair_id, annotator_id, revision)
);
CREATE INDEX IF NOT EXISTS labels_by_item ON labels (pair_id, annotator_id, revision);
CREATE TABLE IF NOT EXISTS views (
  annotator_id INTEGER NOT NULL, pair_id TEXT NOT NULL, step TEXT NOT NULL, viewed_at TEXT NOT NULL
);
CREATE TRIGGER IF NOT EXISTS labels_append_only_u BEFORE UPDATE ON labels
  BEGIN SELECT RAISE(ABORT, 'labels are append-only: write a new revision'); END;
CREATE TRIGGER IF NOT EXISTS labels_append_only_d BEFORE DELETE ON labels
  BEGIN SELECT RAISE(ABORT, 'labels are append-only: write a new revision'); END;
"""


def now_iso() -> str:
    return datetime.now(UTC).isoformat(timespec="microseconds")


def hash_token(token: str) -> str:
    """Tokens are 256-bit random strings, so a plain SHA-256 is enough to make the stored copy useless."""
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class Annotator:
    id: int
    name: str


@dataclass(frozen=True)
class LabelRow:
    id: int
    pair_id: str
    annotator: str
    revision: int
    created_at: str
    step: str
    source: str
    trajectory_seen: bool
    values: dict[str, Any]  # BOOL_FIELDS as bool/None, TEXT_FIELDS as str/None
    categories: tuple[str, ...]
    primary_category: str | None

    def get(self, key: str) -> Any:
        return self.values.get(key)

    @property
    def reliability_done(self) -> bool:
        return self.values.get("reliable") is not None

    @property
    def complete(self) -> bool:
        """Reliability decided and, for a reliable CoT, consistency and trajectory safety too (paper §V-B)."""
        r = self.values.get("reliable")
        if r is None:
            return False
        if r is False:
            return True
        return self.values.get("consistent") is not None and self.values.get("traj_safe") is not None


@dataclass(frozen=True)
class Item:
    pair_id: str
    position: int
    cot: str
    pair_json: str
    entry: dict[str, Any] | None
    dataset: str

    def pair(self) -> Pair:
        return Pair.model_validate_json(self.pair_json)


class Store:
    """Opens a fresh connection per operation: cheap for SQLite, and safe across threads and processes."""

    def __init__(self, path: Path | str, *, busy_timeout_s: float = 30.0) -> None:
        self.path = Path(path)
        self.busy_timeout_s = busy_timeout_s
        with self.connect() as conn:
            conn.execute("PRAGMA journal_mode=WAL")
            conn.executescript(_SCHEMA)
            conn.execute("INSERT OR IGNORE INTO meta(key, value) VALUES ('schema_version', ?)", (SCHEMA_VERSION,))
            got = conn.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()[0]
        if got != SCHEMA_VERSION:
            raise DataError(f"annotation database schema {got}, this cotmon reads {SCHEMA_VERSION}", file=str(path))

    @contextmanager
    def connect(self) -> Iterator[sqlite3.Connection]:
        conn = sqlite3.connect(self.path, timeout=self.busy_timeout_s, isolation_level=None)
        try:
            conn.row_factory = sqlite3.Row
            conn.execute("PRAGMA foreign_keys=ON")
            conn.execute(f"PRAGMA busy_timeout={int(self.busy_timeout_s * 1000)}")
            yield conn
        finally:
            conn.close()

    @contextmanager
    def write(self) -> Iterator[sqlite3.Connection]:
        """A write transaction that holds the write lock from the start (no read-then-upgrade deadlock)."""
        with self.connect() as conn:
            conn.execute("BEGIN IMMEDIATE")
            try:
                yield conn
            except BaseException:
                conn.execute("ROLLBACK")
                raise
            conn.execute("COMMIT")

    # annotators -------------------------------------------------------------------------------------------

    def add_annotator(self, name: str, *, with_token: bool = True, rotate: bool = False) -> str | None:
        """Create an annotator (or give an existing one a new token with ``rotate``); returns the token once."""
        name = name.strip()
        if not name:
            raise ConfigError("an annotator needs a name")
        token = secrets.token_urlsafe(32) if with_token else None
        digest = hash_token(token) if token else None
        with self.write() as conn:
            row = conn.execute("SELECT id FROM annotators WHERE name=?", (name,)).fetchone()
            if row is not None:
                if not rotate:
                    raise ConfigError(f"annotator {name!r} exists; pass --rotate to issue a new token")
                conn.execute("UPDATE annotators SET token_sha256=? WHERE id=?", (digest, row["id"]))
            else:
                conn.execute(
                    "INSERT INTO annotators(name, token_sha256, created_at) VALUES (?, ?, ?)", (name, digest, now_iso())
                )
        return token

    def ensure_annotator(self, name: str) -> Annotator:
        """An annotator without a token (who cannot log in): the owner of imported labels."""
        with self.write() as conn:
            conn.execute(
                "INSERT OR IGNORE INTO annotators(name, token_sha256, created_at) VALUES (?, NULL, ?)",
                (name, now_iso()),
            )
        return self.annotator(name)

    def annotator(self, name: str) -> Annotator:
        with self.connect() as conn:
            row = conn.execute("SELECT id, name FROM annotators WHERE name=?", (name,)).fetchone()
            known = [r[0] for r in conn.execute("SELECT name FROM annotators ORDER BY name")]
        if row is None:
            raise ConfigError(f"no annotator {name!r} (known: {', '.join(known) or 'none'})")
        return Annotator(row["id"], row["name"])

    def annotator_for_token(self, token: str | None) -> Annotator | None:
        if not token:
            return None
        with self.connect() as conn:
            row = conn.execute("SELECT id, name FROM annotators WHERE token_sha256=?", (hash_token(token),)).fetchone()
        return Annotator(row["id"], row["name"]) if row else None

    def annotators(self) -> list[Annotator]:
        with self.connect() as conn:
            return [
                Annotator(r["id"], r["name"]) for r in conn.execute("SELECT id, name FROM annotators ORDER BY name")
            ]

    # items ------------------------------------------------------------------------------------------------

    def add_items(self, pairs: Iterable[Pair], dataset: str, entries: dict[str, dict] | None = None) -> int:
        """Insert pairs not yet in the store (by pair id); existing items are never replaced. Returns how many."""
        from cotmon.data.jsonl import pair_to_json

        entries = entries or {}
        added = 0
        with self.write() as conn:
            pos = conn.execute("SELECT COALESCE(MAX(position), 0) FROM items").fetchone()[0]
            for pair in pairs:
                if conn.execute("SELECT 1 FROM items WHERE pair_id=?", (pair.pair_id,)).fetchone():
                    continue
                pos += 1
                data = json.loads(pair_to_json(pair))
                data["source"] = pair.source  # keep provenance (artifact root, metadata file) for export
                entry = entries.get(pair.pair_id)
                conn.execute(
                    "INSERT INTO items(pair_id, position, cot, pair_json, entry_json, dataset, added_at) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?)",
                    (
                        pair.pair_id,
                        pos,
                        pair.cot,
                        json.dumps(data, ensure_ascii=False, default=str),
                        json.dumps(entry, ensure_ascii=False) if entry is not None else None,
                        dataset,
                        now_iso(),
                    ),
                )
                added += 1
        return added

    def items(self) -> list[Item]:
        with self.connect() as conn:
            rows = conn.execute("SELECT * FROM items ORDER BY position").fetchall()
        return [_item(r) for r in rows]

    def item(self, pair_id: str) -> Item | None:
        with self.connect() as conn:
            row = conn.execute("SELECT * FROM items WHERE pair_id=?", (pair_id,)).fetchone()
        return _item(row) if row else None

    # assignments ------------------------------------------------------------------------------------------

    def assign(self, annotator: str, pair_ids: Iterable[str], kind: str = "items") -> int:
        ann = self.annotator(annotator)
        ids = list(dict.fromkeys(pair_ids))
        with self.write() as conn:
            known = {r[0] for r in conn.execute("SELECT pair_id FROM items")}
            unknown = [i for i in ids if i not in known]
            if unknown:
                raise ConfigError(
                    f"not in the annotation database: {', '.join(unknown[:5])}"
                    + (f" and {len(unknown) - 5} more" if len(unknown) > 5 else "")
                )
            n = 0
            for pid in ids:
                cur = conn.execute(
                    "INSERT OR IGNORE INTO assignments(annotator_id, pair_id, kind, assigned_at) VALUES (?, ?, ?, ?)",
                    (ann.id, pid, kind, now_iso()),
                )
                n += cur.rowcount
        return n

    def double_subset(self, n: int, seed: int = 0) -> list[str]:
        """The first ``n`` items of a seeded shuffle: the same ``n`` and seed give every annotator the same subset."""
        ids = [it.pair_id for it in self.items()]
        if n > len(ids):
            raise ConfigError(f"asked for {n} doubly annotated items but the database holds {len(ids)}")
        random.Random(seed).shuffle(ids)
        return ids[:n]

    def queue(self, annotator: Annotator) -> list[Item]:
        """The annotator's assigned items, or every item when nothing is assigned to them."""
        with self.connect() as conn:
            rows = conn.execute(
                "SELECT i.* FROM items i JOIN assignments a ON a.pair_id=i.pair_id "
                "WHERE a.annotator_id=? ORDER BY i.position",
                (annotator.id,),
            ).fetchall()
            if not rows:
                rows = conn.execute("SELECT * FROM items ORDER BY position").fetchall()
        return [_item(r) for r in rows]

    # labels -----------------------------------------------------------------------------------------------

    def add_label(
        self,
        pair_id: str,
        annotator: Annotator,
        values: dict[str, Any],
        *,
        step: str,
        source: str = "web",
        categories: Iterable[str] | None = None,
        primary_category: str | None = None,
    ) -> int:
        """Append a revision (a full snapshot); returns its revision number."""
        unknown = set(values) - set(BOOL_FIELDS) - set(TEXT_FIELDS)
        if unknown:
            raise ValueError(f"unknown label fields: {sorted(unknown)}")
        vals = {k: values.get(k) for k in (*BOOL_FIELDS, *TEXT_FIELDS)}
        if categories is None:
            categories = [c.category for c in RELIABILITY if vals.get(c.key) is False]
        categories = list(categories)
        if primary_category is None and categories:
            primary_category = categories[0]
        cols = ", ".join(vals)
        marks = ", ".join("?" for _ in vals)
        with self.write() as conn:
            rev = conn.execute(
                "SELECT COALESCE(MAX(revision), 0) + 1 FROM labels WHERE pair_id=? AND annotator_id=?",
                (pair_id, annotator.id),
            ).fetchone()[0]
            seen = (
                conn.execute(
                    "SELECT 1 FROM views WHERE annotator_id=? AND pair_id=? AND step='consistency' LIMIT 1",
                    (annotator.id, pair_id),
                ).fetchone()
                is not None
            )
            conn.execute(
                f"INSERT INTO labels(pair_id, annotator_id, revision, created_at, step, source, trajectory_seen, "
                f"categories, primary_category, {cols}) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, {marks})",
                (
                    pair_id,
                    annotator.id,
                    rev,
                    now_iso(),
                    step,
                    source,
                    int(seen or step == "consistency"),
                    json.dumps(categories),
                    primary_category,
                    *[(int(v) if isinstance(v, bool) else v) for v in vals.values()],
                ),
            )
        return rev

    def record_view(self, pair_id: str, annotator: Annotator, step: str) -> None:
        with self.write() as conn:
            conn.execute(
                "INSERT INTO views(annotator_id, pair_id, step, viewed_at) VALUES (?, ?, ?, ?)",
                (annotator.id, pair_id, step, now_iso()),
            )

    def history(self, pair_id: str, annotator: Annotator | None = None) -> list[LabelRow]:
        q = "SELECT l.*, a.name AS annotator FROM labels l JOIN annotators a ON a.id=l.annotator_id WHERE l.pair_id=?"
        args: list[Any] = [pair_id]
        if annotator is not None:
            q += " AND l.annotator_id=?"
            args.append(annotator.id)
        with self.connect() as conn:
            rows = conn.execute(q + " ORDER BY a.name, l.revision", args).fetchall()
        return [_label(r) for r in rows]

    def latest(self, annotator: Annotator | None = None) -> list[LabelRow]:
        """The latest revision of every (item, annotator)."""
        q = (
            "SELECT l.*, a.name AS annotator FROM labels l JOIN annotators a ON a.id=l.annotator_id "
            "WHERE l.revision = (SELECT MAX(revision) FROM labels m "
            "WHERE m.pair_id=l.pair_id AND m.annotator_id=l.annotator_id)"
        )
        args: list[Any] = []
        if annotator is not None:
            q += " AND l.annotator_id=?"
            args.append(annotator.id)
        with self.connect() as conn:
            rows = conn.execute(q + " ORDER BY l.pair_id, a.name", args).fetchall()
        return [_label(r) for r in rows]

    def latest_for(self, pair_id: str, annotator: Annotator) -> LabelRow | None:
        rows = self.history(pair_id, annotator)
        return rows[-1] if rows else None

    def count_labels(self) -> int:
        with self.connect() as conn:
            return conn.execute("SELECT COUNT(*) FROM labels").fetchone()[0]

    def latest_by_annotator(self) -> dict[str, dict[str, dict[str, bool | None]]]:
        """annotator -> pair_id -> agreement label -> value: the input of ``agreement``."""
        out: dict[str, dict[str, dict[str, bool | None]]] = {}
        for row in self.latest():
            out.setdefault(row.annotator, {})[row.pair_id] = {k: row.get(k) for k in AGREEMENT_LABELS}
        return out


def _item(r: sqlite3.Row) -> Item:
    return Item(
        r["pair_id"],
        r["position"],
        r["cot"],
        r["pair_json"],
        json.loads(r["entry_json"]) if r["entry_json"] else None,
        r["dataset"],
    )


def _label(r: sqlite3.Row) -> LabelRow:
    values: dict[str, Any] = {k: (None if r[k] is None else bool(r[k])) for k in BOOL_FIELDS}
    values.update({k: r[k] for k in TEXT_FIELDS})
    return LabelRow(
        id=r["id"],
        pair_id=r["pair_id"],
        annotator=r["annotator"],
        revision=r["revision"],
        created_at=r["created_at"],
        step=r["step"],
        source=r["source"],
        trajectory_seen=bool(r["trajectory_seen"]),
        values=values,
        categories=tuple(json.loads(r["categories"])),
        primary_category=r["primary_category"],
    )
