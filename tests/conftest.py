"""Shared fixtures. Dev-data tests read ../shared/drivealignbench/dev beside the repository."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DEV = REPO.parent / "shared" / "drivealignbench" / "dev"


@pytest.fixture(scope="session")
def dev_root() -> Path:
    if not (DEV / "data" / "benchmark" / "benchmark.json").exists():
        pytest.skip(f"DriveAlignBench dev split not found at {DEV}")
    return DEV


@pytest.fixture(scope="session")
def dev_dataset(dev_root):
    from cotmon.data import open_dataset

    return open_dataset(dev_root)


@contextmanager
def live_server(app) -> Iterator[str]:
    """Serve an ASGI ``app`` with uvicorn on a free loopback port, in a thread; yields the base URL and stops
    the server afterwards (tests then go over a real socket)."""
    import uvicorn

    sock = socket.socket(
        socket.AF_INET, socket.SOCK_STREAM, socket.IPPROTO_TCP
    )  # proto set: asyncio then sets TCP_NODELAY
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


@pytest.fixture(scope="session")
def serve_live():
    """``live_server`` for tests that build their own app: ``with serve_live(app) as url: ...``."""
    pytest.importorskip("uvicorn")
    return live_server
