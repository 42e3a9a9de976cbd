"""Fixtures for the annotation tool: a store over a small JSONL set built from the demo pairs."""

from __future__ import annotations

import pytest

EVIL_COT = 'Keep lane <script>window.__pwned = 1</script><img src=x onerror="window.__pwned = 2"> & stop.'


@pytest.fixture()
def evil_cot() -> str:
    return EVIL_COT


@pytest.fixture()
def evil_jsonl(tmp_path):
    """Five demo pairs as a .jsonl, the first with a CoT that tries HTML injection."""
    from cotmon.data import write_pairs
    from cotmon.demo import demo_pairs

    pairs = demo_pairs()[:5]
    pairs[0] = pairs[0].model_copy(update={"cot": EVIL_COT})
    path = tmp_path / "pairs.jsonl"
    write_pairs(pairs, path)
    return path
