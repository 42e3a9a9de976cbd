"""Live-server fixtures: a real uvicorn on 127.0.0.1 (a free port) in a thread, so tests go over a socket."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest

pytest.importorskip("fastapi")
uvicorn = pytest.importorskip("uvicorn")


@contextmanager
def live_server(app) -> Iterator[str]:
    """Serve ``app`` on a free loopback port; yields the base URL and stops the server afterwards."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM, socket.IPPROTO_TCP)  # proto set: asyncio then sets TCP_NODELAY
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", access_log=False))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 10
    while not server.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.01)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=10)
        sock.close()


@pytest.fixture(scope="module")
def rule_url(dev_root) -> Iterator[str]:
    """The service with the rule monitor by default and the dev split as its dataset root (for replay:)."""
    from cotmon.serve import create_app

    with live_server(create_app("rule", dataset_root=dev_root, budget_ms=5000)) as url:
        yield url


@pytest.fixture(scope="session")
def serve_live():
    """``live_server`` for tests that build their own app: ``with serve_live(app) as url: ...``."""
    return live_server
