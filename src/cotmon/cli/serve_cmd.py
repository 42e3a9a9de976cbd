"""``cotmon serve``: the runtime monitor over HTTP (needs the ``serve`` extra)."""

from __future__ import annotations

import os
import socket
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from cotmon.errors import ConfigError


class LogLevel(str, Enum):
    critical = "critical"
    error = "error"
    warning = "warning"
    info = "info"
    debug = "debug"
    trace = "trace"


def serve(
    host: Annotated[str, typer.Option(help="Interface to bind; loopback unless you mean to expose it")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=0, max=65535, help="TCP port (0: any free port, printed at start)")] = 8000,
    monitor: Annotated[str, typer.Option(help="Default monitor for requests that name none")] = "rule",
    dataset: Annotated[
        Path | None,
        typer.Option(help="Artifact root for replay:<stem> monitors; scene_file paths are read only under it"),
    ] = None,
    token_env: Annotated[
        str | None,
        typer.Option(help="Name of the environment variable holding the bearer token /v1 and /metrics require"),
    ] = None,
    max_body_bytes: Annotated[int, typer.Option(help="Larger request bodies get 413")] = 8 * 1024 * 1024,
    budget_ms: Annotated[
        float, typer.Option(min=0.0, help="Time a check may take before it abstains with reason timeout (0: no limit)")
    ] = 100.0,
    workers: Annotated[int, typer.Option(min=1, help="Threads that run monitor checks")] = 2,
    log_level: Annotated[LogLevel, typer.Option(help="uvicorn log level")] = LogLevel.warning,
) -> None:
    """Serve POST /v1/check, /v1/select, /v1/scenes, GET /v1/monitors, /healthz, /metrics and /docs."""
    try:
        import uvicorn

        from cotmon.serve.app import create_app
    except ImportError as exc:
        raise ConfigError(f"cotmon serve needs the serve extra (pip install 'cotmon[serve]'): {exc}") from None
    token = None
    if token_env:
        token = os.environ.get(token_env)
        if not token:
            raise ConfigError(f"--token-env {token_env}: that environment variable is not set or empty")
    if max_body_bytes < 1:
        raise ConfigError("--max-body-bytes must be positive")
    root = None
    if dataset is not None:
        from cotmon.data import open_dataset

        root = open_dataset(dataset).root
        if root is None:
            raise ConfigError(f"--dataset {dataset}: not an artifact dataset (no recorded results or scenes)")
    app = create_app(
        monitor,
        dataset_root=root,
        token=token,
        max_body_bytes=max_body_bytes,
        budget_ms=budget_ms or None,
        workers=workers,
    )
    # bind first, so port 0 can be reported before serving
    # proto must be IPPROTO_TCP (not 0) or asyncio skips TCP_NODELAY and every answer waits ~40 ms for
    # the client's delayed ACK
    sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        raise ConfigError(f"cannot bind {host}:{port}: {exc.strerror}") from None
    bound = sock.getsockname()[1]
    shown = f"[{host}]" if ":" in host else host
    auth = f", bearer token from ${token_env}" if token else ""
    print(f"cotmon serve: http://{shown}:{bound} (monitor {monitor}, budget {budget_ms:g} ms{auth})", flush=True)
    config = uvicorn.Config(app, log_level=log_level.value, access_log=False, timeout_graceful_shutdown=2)
    uvicorn.Server(config).run(sockets=[sock])


def register(app: typer.Typer) -> None:
    app.command()(serve)
