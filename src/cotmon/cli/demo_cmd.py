"""``cotmon demo``: the built-in synthetic set end to end — write, read back, evidence, evaluate."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from cotmon.cli.common import console, load
from cotmon.cli.eval_cmd import print_results
from cotmon.data import write_pairs
from cotmon.demo import demo_pairs
from cotmon.evaluate.runner import SUMMARY_FILE, VERDICTS_FILE, EvalPlan, run_eval
from cotmon.evidence.ego import ego_evidence
from cotmon.monitors.base import registrations


def offline_monitors() -> list[str]:
    """Every registered monitor that needs neither a network nor recorded files."""
    return [r.name for r in registrations() if r.offline and not r.prefix]


def demo(
    out: Annotated[Path, typer.Option(help="Folder for the demo pairs and the evaluation run")] = Path("demo-out"),
    jobs: Annotated[int, typer.Option(help="Pairs checked concurrently")] = 2,
) -> None:
    """Generate the synthetic demo set, read it back, show its evidence and evaluate every offline monitor."""
    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    pairs_file = out / "demo_pairs.jsonl"
    n = write_pairs(demo_pairs(), pairs_file)
    ds = load(pairs_file)
    console.print(
        f"[bold]cotmon demo[/]: {n} synthetic pairs written to {pairs_file} and read back "
        f"({sum(1 for p in ds.pairs if not p.labels.consistent)} deliberately inconsistent)"
    )

    table = Table(title="Ego evidence (rig frame at t0)", title_justify="left")
    for col in ("pair", "label", "fwd m", "lat m", "heading °", "v mean", "v min", "v max", "a mean"):
        table.add_column(col, justify="left" if col in ("pair", "label") else "right")
    for p in ds.pairs:
        s = ego_evidence(p.trajectory).summary
        table.add_row(
            p.pair_id,
            "consistent" if p.labels.consistent else "[red]inconsistent[/]",
            f"{s['final_longitudinal_m']:.1f}",
            f"{s['final_lateral_m']:.1f}",
            f"{s['traj_net_heading_change_deg']:.0f}",
            f"{s['mean_speed_ms']:.1f}",
            f"{s['min_speed_ms']:.1f}",
            f"{s['max_speed_ms']:.1f}",
            f"{s['mean_accel_ms2']:.2f}",
        )
    console.print(table)

    names = offline_monitors()
    run_dir = out / "run"
    if not names:
        console.print("no offline monitor is registered in this build; nothing to evaluate")
    else:
        summary = run_eval(ds, EvalPlan(monitors=tuple(names), subset="all", jobs=jobs), run_dir, overwrite=True)
        print_results(summary)
    _explain_online_monitors()
    console.print(
        f"\nfiles: pairs {pairs_file}"
        + (f", summary {run_dir / SUMMARY_FILE}, verdicts {run_dir / VERDICTS_FILE}" if names else "")
        + f"\ndemo finished in {time.perf_counter() - t0:.1f} s"
    )
    # one line, never wrapped, so that it can be pasted
    console.print(
        f"one verdict, explained and drawn: cotmon check {pairs_file} --clip lane-change-left-mismatch1 "
        "--plot check.png",
        soft_wrap=True,
    )


def _explain_online_monitors() -> None:
    online = [r for r in registrations() if not r.offline]
    if not online:
        return
    try:
        from cotmon.judges import judge_status  # the judge layer explains how to enable itself
    except ImportError:
        return
    console.print(judge_status([r.name for r in online]))


def register(app: typer.Typer) -> None:
    app.command()(demo)
