"""The SQLite response cache: where it lives, what keys it, and that threads can share it."""

from __future__ import annotations

import sqlite3
import threading
from pathlib import Path

from cotmon.judges.cache import ResponseCache, cache_key, default_cache_path

MSG = [{"role": "system", "content": "s"}, {"role": "user", "content": "u"}]


def test_default_cache_path_follows_cotmon_cache_dir_then_xdg_then_home(tmp_path):
    assert default_cache_path({"COTMON_CACHE_DIR": str(tmp_path)}) == tmp_path / "judge-cache.sqlite"
    assert default_cache_path({"XDG_CACHE_HOME": str(tmp_path)}) == tmp_path / "cotmon" / "judge-cache.sqlite"
    assert default_cache_path({}) == Path.home() / ".cache" / "cotmon" / "judge-cache.sqlite"


def test_every_key_part_changes_the_key():
    base = cache_key("http://a/v1", "m", MSG, {"seed": 42}, 1)
    variants = [
        cache_key("http://b/v1", "m", MSG, {"seed": 42}, 1),
        cache_key("http://a/v1", "m2", MSG, {"seed": 42}, 1),
        cache_key("http://a/v1", "m", [*MSG[:1], {"role": "user", "content": "v"}], {"seed": 42}, 1),
        cache_key("http://a/v1", "m", MSG, {"seed": 42, "temperature": 0.0}, 1),
        cache_key("http://a/v1", "m", MSG, {"seed": 42}, 2),
    ]
    assert len({base, *variants}) == 6
    assert cache_key("http://a/v1/", "m", MSG, {"seed": 42}, 1) == base  # trailing slash is the same server


def test_cache_persists_across_instances_in_wal_mode(tmp_path):
    path = tmp_path / "c.sqlite"
    c1 = ResponseCache(path)
    c1.put("k", model="m", base_url="u", payload={"text": "t", "prompt_tokens": 3})
    c1.close()
    c2 = ResponseCache(path)
    assert c2.get("k") == {"text": "t", "prompt_tokens": 3}
    assert c2.get("missing") is None
    mode = sqlite3.connect(path).execute("PRAGMA journal_mode").fetchone()[0]
    assert mode == "wal"


def test_many_threads_write_and_read_without_losing_rows(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    errors: list[BaseException] = []

    def work(t: int) -> None:
        try:
            for i in range(50):
                cache.put(f"{t}-{i}", model="m", base_url="u", payload={"text": str(i)})
                assert cache.get(f"{t}-{i}") == {"text": str(i)}
        except BaseException as exc:  # surfaced below; a thread's assert would otherwise vanish
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(8)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors
    assert len(cache) == 400
