"""``cotmon report``: one self-contained HTML page for a run directory."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from cotmon.cli.analyze_cmd import run_dirs
from cotmon.cli.common import console, err_console, load
from cotmon.report.html import ReportOptions, load_run, write_report


def report(
    ctx: typer.Context,
    run_dir: Annotated[Path, typer.Argument(help="A run directory written by cotmon eval --out")],
    runs: Annotated[
        list[Path] | None, typer.Option("--runs", help="More run directories to compare: --runs D1 D2 ...")
    ] = None,
    out: Annotated[Path | None, typer.Option("--out", help="HTML file (default RUN_DIR/report.html)")] = None,
    dataset: Annotated[Path | None, typer.Option("--dataset", help="Dataset, if it moved since the run")] = None,
    images: Annotated[
        bool,
        typer.Option(
            "--images/--no-images",
            help="Camera frames, BEV plots and (for the structured monitor) its facts figure on the cards",
        ),
    ] = True,
) -> None:
    """Write the summary table, figures and a filterable card per pair as one offline HTML file."""
    run = load_run(run_dir)
    extra = [load_run(d) for d in run_dirs(runs, list(ctx.args))]
    for note in (n for r in (run, *extra) for n in r.notes):
        err_console.print(f"warning: {note}", markup=False, highlight=False)
    ds = load(dataset, recorded_lanes=run.recorded_lanes) if dataset is not None else None
    with Progress(
        TextColumn("pair cards"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), console=err_console
    ) as bar:
        task = bar.add_task("cards", total=None)

        def advance(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        path = write_report(
            run,
            out or run_dir / "report.html",
            extra,
            dataset=ds,
            options=ReportOptions(images=images),
            progress=advance,
        )
    console.print(f"report: {path} ({path.stat().st_size / 1e6:.1f} MB)")


def register(app: typer.Typer) -> None:
    app.command("report", context_settings={"allow_extra_args": True})(report)
