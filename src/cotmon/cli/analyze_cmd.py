"""``cotmon analyze``: the paper's label analyses (RQ1, RQ2, RQ4) and their figures."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from cotmon.cli.common import console, err_console, load, print_json
from cotmon.errors import ConfigError
from cotmon.evaluate.analyses import Analysis, GroupRate, analyze
from cotmon.report import figures as F
from cotmon.report.html import load_run


def run_dirs(runs: list[Path] | None, extra: list[str]) -> list[Path]:
    """``--runs D1 D2 ...``: click gives the first after the flag, the rest arrive as extra arguments."""
    if extra and not runs:
        raise ConfigError(f"unexpected arguments: {' '.join(extra)} (run directories go after --runs)")
    return [*(runs or []), *(Path(x) for x in extra)]


def _rate_table(title: str, groups: tuple[GroupRate, ...]) -> Table:
    t = Table(title=title, title_justify="left")
    for c in ("label", "key", "reliable", "n", "rate", "in Fig. 3"):
        t.add_column(c, justify="left" if c in ("label", "key") else "right")
    for g in groups:
        key = " ∪ ".join(g.members) if g.members else g.key
        t.add_row(
            g.label, key, str(g.reliable), str(g.n), f"{100 * g.rate:.1f}%", "yes" if g.in_figure else "[yellow]no[/]"
        )
    return t


def print_analysis(a: Analysis) -> None:
    rel, saf = a.reliability, a.safety
    console.print(
        f"[bold]RQ1[/] reliable: {rel.reliable}/{rel.total} ({100 * rel.rate:.1f}%)"
        + (f"; {rel.unlabelled} pairs without a reliability label left out" if rel.unlabelled else "")
    )
    console.print(
        f"unreliable ({rel.unreliable}) by criterion (multi-label): "
        + ", ".join(f"{k} {v}" for k, v in rel.criteria.items())
        + f"; more than one criterion: {rel.multi_criteria}"
        + "".join(f"; other category {k}: {v}" for k, v in rel.other_categories.items())
    )
    console.print(_rate_table("RQ2 reliability by longitudinal decision", rel.longitudinal))
    console.print(_rate_table("RQ2 reliability by lateral decision", rel.lateral))
    console.print(_rate_table("RQ2 reliability by causal factor (Fig. 3 rows)", rel.causal))
    for n in rel.notes:
        console.print(f"note: {n}")
    t = Table(title=f"RQ4 consistency × safety (reliable subset, n={saf.n})", title_justify="left")
    for c in ("CoT–trajectory label", "unsafe", "safe", "total", "unsafe rate"):
        t.add_column(c, justify="left" if c.startswith("CoT") else "right")
    for r in saf.rows():
        t.add_row(r["label"], str(r["unsafe"]), str(r["safe"]), str(r["total"]), f"{100 * r['unsafe_rate']:.1f}%")
    console.print(t)
    c = saf.as_confusion
    console.print(f"inconsistent ⇒ unsafe: precision {c.precision:.2f}, recall {c.recall:.2f}, F1 {c.f1:.2f}")
    if a.monitors:
        t = Table(title="Unsafe pairs each monitor flags as inconsistent", title_justify="left")
        for col in ("monitor", "unsafe-inconsistent flagged (per run)", "unsafe-consistent flagged (per run)"):
            t.add_column(col, justify="left" if col == "monitor" else "right")
        for m in a.monitors:
            t.add_row(
                m.monitor,
                ", ".join(
                    f"#{r.repeat}: {len(r.flagged_unsafe_inconsistent)}/{m.n_unsafe_inconsistent}" for r in m.runs
                ),
                ", ".join(f"#{r.repeat}: {len(r.flagged_unsafe_consistent)}/{m.n_unsafe_consistent}" for r in m.runs),
            )
        console.print(t)


def analyze_(
    ctx: typer.Context,
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    out: Annotated[
        Path | None, typer.Option("--out", help="Write analysis.json and the figures (PNG + SVG) here")
    ] = None,
    runs: Annotated[
        list[Path] | None, typer.Option("--runs", help="Run directories (cotmon eval --out): --runs D1 D2 ...")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object (reliability, safety)")] = False,
) -> None:
    """RQ1/RQ2 reliability and RQ4 safety analyses from the human labels; monitor coverage with --runs."""
    ds = load(dataset)
    loaded = [load_run(d) for d in run_dirs(runs, list(ctx.args))]
    for note in (n for r in loaded for n in r.notes):
        err_console.print(f"warning: {note}", markup=False, highlight=False)
    records = [x for r in loaded for x in r.records]
    reps = {m: int(v["repeat"]) for r in loaded for m, v in r.summary.representative.items()}
    result = analyze(ds.pairs, records, reps)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        import json

        (out / "analysis.json").write_text(json.dumps(result.as_dict(), indent=2, ensure_ascii=False) + "\n")
        written = [
            *F.save_figure(F.reliability_figure(result.reliability), out, "reliability_by_category"),
            *F.save_figure(F.safety_figure(result.safety), out, "consistency_safety"),
        ]
        if loaded:
            ms = [
                m
                for r in loaded
                for m in F.monitor_runs(r.summary, suffix=f" ({r.path.name})" if len(loaded) > 1 else "", judge=r.judge)
            ]
            written += [
                *F.save_figure(F.comparison_figure(ms), out, "monitors_table"),
                *F.save_figure(F.repeated_f1_figure(ms), out, "repeated_f1"),
                *F.save_figure(F.confusion_grid_figure(ms), out, "confusion_matrices"),
            ]
    if as_json:
        print_json(result.as_dict())
        return
    print_analysis(result)
    if out is not None:
        console.print(f"wrote {out / 'analysis.json'} and {len(written)} figure files in {out}")


def register(app: typer.Typer) -> None:
    app.command("analyze", context_settings={"allow_extra_args": True})(analyze_)
