"""``cotmon stream``: replay a dataset against a running ``cotmon serve`` and report latency and errors."""

from __future__ import annotations

import os
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from cotmon.cli.common import console, load, print_json
from cotmon.errors import ConfigError


class SceneChoice(str, Enum):
    upload = "upload"
    strip = "strip"
    keep = "keep"


def stream(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    url: Annotated[str, typer.Option(help="Service base URL, e.g. http://127.0.0.1:8000")],
    rate: Annotated[float, typer.Option(min=0.001, help="Requests per second (open loop)")] = 10.0,
    duration: Annotated[float, typer.Option(min=0.001, help="Seconds to send for")] = 10.0,
    monitor: Annotated[str | None, typer.Option(help="Monitor to ask for (default: the service's)")] = None,
    scenes: Annotated[
        SceneChoice,
        typer.Option(
            help="upload: send each scene once, then scene_id per request; strip: no scene; keep: as in the file"
        ),
    ] = SceneChoice.upload,
    concurrency: Annotated[int, typer.Option(min=1, help="Requests in flight at most")] = 4,
    token_env: Annotated[str | None, typer.Option(help="Environment variable holding the bearer token")] = None,
    timeout: Annotated[float, typer.Option(min=0.001, help="Per-request timeout in seconds")] = 5.0,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object")] = False,
) -> None:
    """Send the dataset's pairs (cycling) at a fixed rate; print latency percentiles and the error count.

    Exits 1 if any request failed."""
    from cotmon.client import Client
    from cotmon.serve.stream import run_stream

    token = os.environ.get(token_env) if token_env else None
    if token_env and not token:
        raise ConfigError(f"--token-env {token_env}: that environment variable is not set or empty")
    ds = load(dataset)
    with Client(url, token=token, timeout_s=timeout, max_connections=max(1, concurrency)) as client:
        client.health()  # fail with a clear message before the clock starts
        result = run_stream(
            client,
            ds.pairs,
            rate_hz=rate,
            duration_s=duration,
            monitor=monitor,
            scenes=scenes.value,
            concurrency=concurrency,
        )
    if as_json:
        print_json(result)
    else:
        lat = result["latency_ms"]
        table = Table(
            title=f"cotmon stream — {result['sent']} requests to {result['url']} at {rate:g}/s "
            f"(achieved {result['achieved_rate_hz']}/s)",
            title_justify="left",
        )
        for col in ("ok", "errors", "p50 ms", "p90 ms", "p99 ms", "max ms", "max send lag ms"):
            table.add_column(col, justify="right")
        fmt = lambda v: "-" if v is None else f"{v:.2f}"  # noqa: E731
        table.add_row(
            str(result["ok"]),
            str(result["errors"]),
            fmt(lat["p50"]),
            fmt(lat["p90"]),
            fmt(lat["p99"]),
            fmt(lat["max"]),
            fmt(result["max_send_lag_ms"]),
        )
        console.print(table)
        console.print(
            f"labels: {result['labels']}; abstain reasons: {result['abstain_reasons'] or 'none'}; "
            f"scenes uploaded: {result['scenes_uploaded']} in {result['setup_s']} s"
        )
        for sample in result["error_samples"]:
            console.print(f"[red]error[/] {sample}")
    if result["errors"]:
        raise typer.Exit(1)


def register(app: typer.Typer) -> None:
    app.command()(stream)
