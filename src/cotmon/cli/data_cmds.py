"""``cotmon convert`` and ``cotmon schema``: cotmon's own JSONL pair format."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from cotmon.cli.common import RecordedLanes, console, load, print_json
from cotmon.data import pair_json_schema, write_pairs


def convert(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    out: Annotated[Path, typer.Option("--out", help="JSONL file to write")],
    skip_invalid: Annotated[bool, typer.Option(help="Leave out invalid entries (reported) instead of failing")] = False,
    recorded_lanes: RecordedLanes = True,
) -> None:
    """Write DATASET in cotmon's JSONL pair format (scene files are referenced by path)."""
    ds = load(dataset, skip_invalid=skip_invalid, recorded_lanes=recorded_lanes)
    out.parent.mkdir(parents=True, exist_ok=True)
    n = write_pairs(ds.pairs, out)
    console.print(f"wrote {n} pairs to {out}" + (f" ({len(ds.invalid)} invalid skipped)" if ds.invalid else ""))


def schema() -> None:
    """Print the JSON Schema of cotmon's pair format."""
    print_json(pair_json_schema())


def register(app: typer.Typer) -> None:
    app.command()(convert)
    app.command()(schema)
