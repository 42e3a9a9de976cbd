"""The SQLite store: append-only revisions, hashed tokens, assignments, and concurrent writers."""

import sqlite3
import subprocess
import sys
import textwrap
import time

import pytest

from cotmon.annotate.db import Store, hash_token
from cotmon.demo import demo_pairs
from cotmon.errors import ConfigError


@pytest.fixture()
def store(tmp_path):
    s = Store(tmp_path / "a.sqlite")
    s.add_items(demo_pairs()[:6], "demo")
    return s


def test_database_is_in_wal_mode(store):
    with store.connect() as conn:
        assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_a_new_label_is_a_new_revision_and_old_ones_stay(store):
    store.add_annotator("alice")
    alice = store.annotator("alice")
    pid = store.items()[0].pair_id
    assert store.add_label(pid, alice, {"grounded": True, "reliable": True}, step="reliability") == 1
    assert (
        store.add_label(
            pid, alice, {"grounded": False, "grounded_just": "no such car", "reliable": False}, step="reliability"
        )
        == 2
    )
    hist = store.history(pid, alice)
    assert [(h.revision, h.get("grounded")) for h in hist] == [(1, True), (2, False)]
    assert store.latest_for(pid, alice).categories == ("scene_entity_hallucination",)


def test_labels_cannot_be_updated_or_deleted(store):
    store.add_annotator("alice")
    pid = store.items()[0].pair_id
    store.add_label(pid, store.annotator("alice"), {"reliable": True}, step="reliability")
    with store.connect() as conn:
        with pytest.raises(sqlite3.IntegrityError, match="append-only"):
            conn.execute("UPDATE labels SET reliable=0")
        with pytest.raises(sqlite3.IntegrityError, match="append-only"):
            conn.execute("DELETE FROM labels")
    assert store.count_labels() == 1


def test_token_is_stored_only_as_a_hash(store, tmp_path):
    token = store.add_annotator("bob")
    assert store.annotator_for_token(token).name == "bob"
    assert store.annotator_for_token(token + "x") is None and store.annotator_for_token("") is None
    raw = b"".join(p.read_bytes() for p in tmp_path.glob("a.sqlite*"))
    assert token.encode() not in raw and hash_token(token).encode() in raw
    with pytest.raises(ConfigError, match="exists"):
        store.add_annotator("bob")
    new = store.add_annotator("bob", rotate=True)
    assert store.annotator_for_token(token) is None and store.annotator_for_token(new).name == "bob"


def test_items_are_never_replaced(store):
    first = store.items()[0]
    changed = demo_pairs()[0].model_copy(update={"cot": "Something else entirely."})
    assert store.add_items([changed], "other") == 0
    assert store.item(first.pair_id).cot == first.cot


def test_assignment_limits_the_queue_and_double_subset_is_shared(store):
    store.add_annotator("alice")
    store.add_annotator("bob")
    assert len(store.queue(store.annotator("alice"))) == 6  # nothing assigned: everything
    subset = store.double_subset(3, seed=7)
    assert subset == store.double_subset(3, seed=7) and len(set(subset)) == 3
    store.assign("bob", subset, "double")
    order = [it.pair_id for it in store.items()]
    assert [it.pair_id for it in store.queue(store.annotator("bob"))] == sorted(subset, key=order.index)
    with pytest.raises(ConfigError, match="not in the annotation database"):
        store.assign("bob", ["nope"])
    with pytest.raises(ConfigError, match="no annotator"):
        store.assign("carol", subset)


_WRITER = textwrap.dedent("""
    import sys, time
    from pathlib import Path
    from cotmon.annotate.db import Store
    db, me, shared_item, own_item, n, go = sys.argv[1:7]
    store = Store(db)
    shared, mine = store.annotator("shared"), store.annotator(me)
    Path(go + "." + me).touch()  # ready: imported and connected
    while not Path(go).exists():
        time.sleep(0.005)
    for i in range(int(n)):
        store.add_label(shared_item, shared, {"consistent": i % 2 == 0, "consistent_just": me}, step="consistency")
        store.add_label(own_item, mine, {"reliable": True}, step="reliability")
        time.sleep(0.002)  # let the other writer in (SQLite's busy handler otherwise starves it)
""")


def test_two_processes_writing_concurrently_lose_nothing(store, tmp_path):
    n = 100
    for name in ("shared", "p1", "p2"):
        store.add_annotator(name)
    ids = [it.pair_id for it in store.items()]
    go = tmp_path / "go"
    procs = [
        subprocess.Popen([sys.executable, "-c", _WRITER, str(store.path), f"p{k}", ids[0], ids[k], str(n), str(go)])
        for k in (1, 2)
    ]
    deadline = time.monotonic() + 60
    while not all((tmp_path / f"go.p{k}").exists() for k in (1, 2)) and time.monotonic() < deadline:
        time.sleep(0.01)
    go.touch()
    assert [p.wait(timeout=120) for p in procs] == [0, 0]
    assert store.count_labels() == 4 * n
    shared = store.history(ids[0], store.annotator("shared"))
    assert sorted(h.revision for h in shared) == list(range(1, 2 * n + 1))
    writers = [h.get("consistent_just") for h in shared]
    assert writers.count("p1") == n and writers.count("p2") == n
    own = [store.history(ids[k]) for k in (1, 2)]
    assert [len(h) for h in own] == [n, n]
    # the two writers really ran at the same time: their write windows overlap
    (s1, e1), (s2, e2) = [(h[0].created_at, h[-1].created_at) for h in own]
    assert s1 < e2 and s2 < e1
