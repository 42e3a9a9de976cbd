"""``cotmon bench``: stage timings per pair."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from cotmon.cli.common import RecordedLanes, console, load, print_json
from cotmon.evaluate.bench import run_bench
from cotmon.monitors.base import MonitorContext, create_monitor


def bench(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    monitor: Annotated[str | None, typer.Option(help="Also time this monitor's whole check")] = None,
    reps: Annotated[int, typer.Option(min=1, help="Calls per pair per stage (the median is kept)")] = 5,
    recorded_lanes: RecordedLanes = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object")] = False,
) -> None:
    """Time the load, evidence and check stages per pair and print percentiles."""
    ds = load(dataset, recorded_lanes=recorded_lanes)
    mon = create_monitor(monitor, MonitorContext(dataset_root=ds.root)) if monitor else None
    result = run_bench(ds, mon, reps=reps)
    if as_json:
        print_json(result)
        return
    table = Table(
        title=f"cotmon bench — {result['n_pairs']} pairs, monitor {result['monitor'] or '(none)'}", title_justify="left"
    )
    for col in ("stage", "n", "p50 ms", "p90 ms", "p99 ms", "max ms", "pass s"):
        table.add_column(col, justify="left" if col == "stage" else "right")
    for name, s in result["stages"].items():
        table.add_row(
            name,
            str(s["n"]),
            f"{s['p50_ms']:.3f}",
            f"{s['p90_ms']:.3f}",
            f"{s['p99_ms']:.3f}",
            f"{s['max_ms']:.3f}",
            f"{s['total_ms'] / 1e3:.3f}",
        )
    console.print(table)


def register(app: typer.Typer) -> None:
    app.command()(bench)
