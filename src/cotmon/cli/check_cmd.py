"""``cotmon check``: one monitor's verdict on one pair, with its findings (and, for ``structured``, a figure).

``--cot`` replaces the pair's CoT, so a reviewer can ask what the same plan makes of other wording (the
mirrored CoT, a paraphrase, the CoT a model should have written).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from cotmon.cli.common import RecordedLanes, console, err_console, load, output_file, print_json
from cotmon.data import with_scene
from cotmon.errors import ConfigError
from cotmon.evaluate.validity import mirror_cot
from cotmon.monitors import create_monitor
from cotmon.monitors.base import MonitorContext
from cotmon.schema import Pair, Verdict

_JUDGED = ("llm", "f-llm")  # they need an endpoint, a cache and repeats: cotmon eval's job
_COLOR = {"inconsistent": "red", "consistent": "green", "abstain": "yellow"}


def _human(pair: Pair) -> str:
    lab = pair.labels
    if lab is None or lab.consistent is None:
        return "no human label"
    parts = ["consistent" if lab.consistent else "inconsistent"]
    if lab.reliable is not None:
        parts.append("reliable CoT" if lab.reliable else "unreliable CoT")
    if lab.safe is not None:
        parts.append("safe" if lab.safe else "unsafe")
    return "human label: " + ", ".join(parts)


def _print(pair: Pair, verdict: Verdict, replaced_by: str | None) -> None:
    console.print(f"[bold]{escape(pair.pair_id)}[/]  ({_human(pair)}{', of its own CoT' if replaced_by else ''})")
    console.print(f"CoT{f' (from {replaced_by})' if replaced_by else ''}: {escape(pair.cot)}")
    claims = verdict.evidence.get("claims")
    if claims:
        t = Table(title="claims", title_justify="left")
        for col in ("maneuver", "direction", "modality", "negated", "text"):
            t.add_column(col)
        for c in claims:
            t.add_row(
                " / ".join([c["maneuver"], *c["alternatives"]]),
                c["direction"] or "",
                c["modality"],
                "yes" if c["negated"] else "",
                escape(c["text"]),
            )
        console.print(t)
    if verdict.findings:
        t = Table(title="findings", title_justify="left")
        for col in ("", "claim", "expected", "observed"):
            t.add_column(col)
        for f in verdict.findings:
            t.add_row(
                "[green]✓[/]" if f.passed else "[red]✗[/]", escape(f.claim), escape(f.expected), escape(f.observed)
            )
        console.print(t)
    score = "" if verdict.score is None else f" (score {verdict.score:.3f})"
    why = f" ({escape(verdict.abstain_reason)})" if verdict.abstain_reason else ""
    console.print(f"verdict: [{_COLOR.get(verdict.label, 'white')}]{verdict.label}[/]{score}{why}")
    console.print(escape(verdict.rationale))
    if verdict.error:
        console.print(f"[red]error[/]: {escape(verdict.error)}")


def check(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    clip: Annotated[str, typer.Option("--clip", help="Pair id (clip_id), or any part of it that names one pair")],
    monitor: Annotated[
        str, typer.Option("--monitor", "-m", help="Monitor name (offline ones: structured, rule, replay:<stem>)")
    ] = "structured",
    cot: Annotated[
        str | None, typer.Option("--cot", help="Check this CoT against the pair's plan instead of its own")
    ] = None,
    mirror: Annotated[
        bool,
        typer.Option(
            "--mirror", help="Check the pair's CoT with left and right swapped (the validity suite's mirrored CoT)"
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            help="structured only: write the lateral offset, speed and heading over time, with the "
            "tolerances and findings, to this PNG",
        ),
    ] = None,
    recorded_lanes: RecordedLanes = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print the verdict as JSON")] = False,
) -> None:
    """One monitor's verdict on one pair: claims, each finding, the rationale (and a figure with --plot)."""
    if monitor in _JUDGED:
        raise ConfigError(
            f"cotmon check runs offline monitors; judge pairs with {monitor} through "
            f"`cotmon eval DATASET -m {monitor} --judge PRESET`"
        )
    if plot is not None:
        output_file(plot, "--plot")
    if mirror and cot is not None:
        raise ConfigError("give --cot or --mirror, not both")
    ds = load(dataset, recorded_lanes=recorded_lanes)
    pair = with_scene(ds.find(clip))
    mon = create_monitor(monitor, MonitorContext(dataset_root=ds.root))
    if mirror:
        cot = mirror_cot(pair.cot)
        if cot == pair.cot:
            raise ConfigError(f"{pair.pair_id}: the CoT names no side to mirror")
    if cot is not None:
        if not cot.strip():
            raise ConfigError("--cot must not be empty")
        if monitor.startswith("replay:"):
            raise ConfigError(
                f"{monitor} replays recorded verdicts of the pair's own CoT; --cot needs a monitor "
                "that reads the CoT (structured, rule)"
            )
        pair = pair.model_copy(update={"cot": cot})
    if plot is not None and not hasattr(mon, "analyse"):
        raise ConfigError(f"--plot draws the structured monitor's facts; {monitor} has none")
    verdict = mon.check(pair)
    if as_json:
        print_json(verdict.model_dump(mode="json"))
    else:
        _print(pair, verdict, "--mirror" if mirror else ("--cot" if cot is not None else None))
    if plot is not None and verdict.error:
        err_console.print(f"no figure: the monitor failed on this pair ({escape(verdict.error)})")
    elif plot is not None:
        from cotmon.report.plots import save_figure
        from cotmon.report.structured_plot import structured_figure  # matplotlib only when plotting

        save_figure(structured_figure(mon.analyse(pair), verdict, mon.config), plot)
        if not as_json:  # --json keeps stdout one JSON document
            console.print(f"wrote {plot}")


def register(app: typer.Typer) -> None:
    app.command()(check)
