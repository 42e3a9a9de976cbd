"""Live-server fixtures: a real uvicorn on 127.0.0.1 (a free port) in a thread, so tests go over a socket
(``serve_live`` is in tests/conftest.py, shared with the annotation tests)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

pytest.importorskip("fastapi")
pytest.importorskip("uvicorn")


@pytest.fixture(scope="module")
def rule_url(dev_root, serve_live) -> Iterator[str]:
    """The service with the rule monitor by default and the dev split as its dataset root (for replay:)."""
    from cotmon.serve import create_app

    with serve_live(create_app("rule", dataset_root=dev_root, budget_ms=5000)) as url:
        yield url
