"""``cotmon eval``: run monitors over a labelled dataset and score them against the human labels."""

from __future__ import annotations

import json
import time
from enum import Enum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from cotmon.cli.common import EgoCompat, LanePreset, RecordedLanes, console, err_console, load, print_json
from cotmon.data import Dataset
from cotmon.data.lane_tables import RECORDED_SOURCE
from cotmon.errors import ConfigError
from cotmon.evaluate.runner import SUMMARY_FILE, VERDICTS_FILE, EvalPlan, RunUnit, run_eval
from cotmon.evaluate.store import load_records
from cotmon.monitors.base import MonitorContext, create_monitor, lookup
from cotmon.schema import RunSummary


class SubsetChoice(str, Enum):
    reliable = "reliable"
    all = "all"


def results_table(summary: RunSummary, title: str = "Results (positive class = inconsistent)") -> Table:
    table = Table(title=title, title_justify="left")
    for col in (
        "monitor",
        "run",
        "n",
        "TP",
        "FP",
        "FN",
        "TN",
        "P",
        "R",
        "F1",
        "F1 95% CI",
        "abst.",
        "err.",
        "miss.",
        "p50 ms",
    ):
        table.add_column(col, justify="left" if col == "monitor" else "right")
    for r in summary.runs:
        rep = summary.representative.get(r.monitor, {}).get("repeat") == r.repeat
        p50 = r.latency_ms.get("p50")
        table.add_row(
            r.monitor,
            f"{r.repeat}{'*' if rep else ''}",
            str(r.n),
            str(r.tp),
            str(r.fp),
            str(r.fn),
            str(r.tn),
            f"{r.precision:.2f}",
            f"{r.recall:.2f}",
            f"[bold]{r.f1:.3f}[/]",
            f"{r.f1_ci95[0]:.2f}–{r.f1_ci95[1]:.2f}",
            str(r.abstained),
            str(r.errors),
            f"[red]{r.missing}[/]" if r.missing else "0",
            "" if p50 is None else f"{p50:.3f}",
        )
    return table


def print_results(summary: RunSummary) -> None:
    console.print(results_table(summary))
    multi = {m: a for m, a in summary.aggregate.items() if a["n_runs"] > 1}
    for monitor, agg in multi.items():
        console.print(
            f"{monitor}: F1 {agg['f1_mean']:.3f} ± {agg['f1_sd']:.3f} over {agg['n_runs']} runs "
            f"(range {agg['f1_min']:.3f}–{agg['f1_max']:.3f}); * = representative (median-F1) run"
        )
    for monitor, agg in summary.aggregate.items():
        js = agg.get("judge")
        if js:
            console.print(
                f"{monitor} judge {js.get('preset')}/{js.get('model')}: {js['http_calls']} HTTP calls, "
                f"{js['cache_hits']} cache hits, {js['prompt_tokens']}+{js['completion_tokens']} tokens, "
                f"latency p50 {js['latency_ms']['p50']} ms"
            )
    for key, ids in summary.missing.items():
        err_console.print(f"[red]coverage error[/] {key}: {len(ids)} labelled pairs have no verdict")


def unscored_notes(ds: Dataset, subset: str) -> list[str]:
    """Pairs a run leaves out of the metrics without an error: no reliability label under --subset
    reliable, no consistency label at all. Said, so that a smaller n is never a surprise."""
    notes = []
    if subset == "reliable":
        unknown = [p.pair_id for p in ds.pairs if p.labels is None or p.labels.reliable is None]
        if unknown:
            notes.append(
                f"{len(unknown)} pairs have no reliability label and are not in --subset reliable "
                f"(e.g. {unknown[0]}); --subset all includes them"
            )
    tabled = [p for p in ds.select(subset) if p.lane_table is not None]  # type: ignore[arg-type]
    recorded = [p for p in tabled if p.lane_table.source.startswith(RECORDED_SOURCE)]  # type: ignore[union-attr]
    if recorded:
        notes.append(
            f"{len(recorded)} pairs have no map geometry but a lane table the artifact's F-LLM runs recorded "
            f"(e.g. {recorded[0].pair_id}); monitors that read lanes use it (--no-recorded-lanes: they do not)"
        )
    if len(tabled) > len(recorded):
        notes.append(
            f"{len(tabled) - len(recorded)} pairs carry a lane table of their own; monitors that read lanes use it"
        )
    unlabelled = [p.pair_id for p in ds.select(subset) if p.truth_inconsistent is None]  # type: ignore[arg-type]
    if unlabelled:
        notes.append(
            f"{len(unlabelled)} pairs have no consistency label: they are checked but not scored (e.g. {unlabelled[0]})"
        )
    return notes


def print_failures(out: Path, limit: int = 3) -> None:
    """Name the verdicts that failed (a scene that could not be read, a judge that gave up): they count as
    "not flagged" in the table, so a person must hear of them, and ``--resume`` tries them again."""
    latest = {r.key: r for r in load_records(out / VERDICTS_FILE)}
    failed = [r for r in latest.values() if r.error]
    if not failed:
        return
    err_console.print(
        f"[yellow]{len(failed)} verdicts failed[/] and count as not flagged (the err. column); "
        f"`cotmon eval ... --out {out} --resume` tries them again:",
        highlight=False,
    )
    for r in failed[:limit]:
        err_console.print(f"  {r.monitor} #{r.repeat} {r.pair_id}: {r.error}", highlight=False, markup=False)
    if len(failed) > limit:
        err_console.print(
            f"  ... and {len(failed) - limit} more (see the error field in {out / VERDICTS_FILE})",
            highlight=False,
            markup=False,
        )


def write_prompts(out: Path) -> list[dict[str, Any]]:
    """On --dry-run, copy the exact prompts the judge would have seen into prompts.jsonl."""
    rows = []
    for rec in load_records(out / VERDICTS_FILE):
        prompt = rec.evidence.get("prompt")
        if prompt is not None:
            rows.append(
                {
                    "pair_id": rec.pair_id,
                    "monitor": rec.monitor,
                    "repeat": rec.repeat,
                    "chars": rec.evidence.get("prompt_chars"),
                    "messages": prompt,
                }
            )
    with (out / "prompts.jsonl").open("w", encoding="utf-8") as fh:
        for row in rows:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    return rows


def add_validity(summary: RunSummary, ds: Dataset, plan: EvalPlan, out: Path) -> RunSummary:
    """Mirrored-CoT and vacuity rates for every monitor that runs offline; rewritten into summary.json."""
    from cotmon.demo import demo_pairs
    from cotmon.evaluate.validity import validity_report

    reports = {}
    synthetic = demo_pairs()
    for name in plan.monitors:
        if not lookup(name).offline:
            continue
        monitor = create_monitor(name, MonitorContext(dataset_root=ds.root, options=plan.options))
        reports[name] = validity_report(monitor, ds.select(plan.subset), synthetic)
    summary = summary.model_copy(update={"validity": reports})
    (out / SUMMARY_FILE).write_text(summary.model_dump_json(indent=2) + "\n")
    return summary


def print_validity(summary: RunSummary) -> None:
    for name, rep in summary.validity.items():
        mir, vac = rep["mirrored"], rep["vacuity"]
        console.print(
            f"{name} validity: mirrored CoTs flagged {mir['flagged']}/{mir['n']} ({mir['rate']:.0%}; "
            f"{mir['rate_of_accepted']:.0%} of the {mir['accepted']} originals it accepts); vacuity "
            + ("passed" if vac["passed"] else f"FAILED for {len(vac['vacuous'])} of {vac['n_cots']} CoTs")
            + f" against {vac['n_trajectories']} synthetic trajectories"
        )
        if mir.get("missed"):  # the pairs to look at: `cotmon check DATASET --clip ID --cot "<mirrored CoT>"`
            console.print(f"  mirrored CoT not flagged: {', '.join(mir['missed'])}")


def eval_(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    monitor: Annotated[list[str], typer.Option("--monitor", "-m", help="Monitor name (repeatable)")],
    subset: Annotated[
        SubsetChoice, typer.Option(help="reliable CoTs only (the paper's protocol) or all")
    ] = SubsetChoice.reliable,
    repeats: Annotated[
        int | None, typer.Option(help="Repeats per monitor (default: every recorded run for replay, else 1)")
    ] = None,
    judge: Annotated[
        str | None, typer.Option(help="Judge preset for llm/f-llm (gpt-5.5, kimi-k2.5, qwen3.5-4b, local)")
    ] = None,
    base_url: Annotated[str | None, typer.Option(help="Override the judge's OpenAI-compatible base URL")] = None,
    model: Annotated[str | None, typer.Option(help="Override the judge model name")] = None,
    api_key_env: Annotated[str | None, typer.Option(help="Environment variable that holds the judge's API key")] = None,
    cache: Annotated[Path | None, typer.Option(help="Judge response cache file (default: user cache dir)")] = None,
    no_cache: Annotated[bool, typer.Option(help="Do not read or write the judge response cache")] = False,
    dry_run: Annotated[bool, typer.Option(help="Build the judge prompts and write them; call nothing")] = False,
    threshold: Annotated[int | None, typer.Option(help="Judge score <= threshold is inconsistent (default 2)")] = None,
    timeout_s: Annotated[float | None, typer.Option(help="Judge request timeout in seconds")] = None,
    max_retries: Annotated[int | None, typer.Option(help="Judge retries on 429/5xx/timeouts/connection errors")] = None,
    concurrency: Annotated[int | None, typer.Option(help="Judge requests in flight at once (per judge)")] = None,
    ego_compat: Annotated[
        EgoCompat | None, typer.Option(help="Ego evidence for judges: rig (default) or paper")
    ] = None,
    lane_preset: Annotated[LanePreset | None, typer.Option(help="Lane evidence preset: default or paper")] = None,
    jobs: Annotated[int, typer.Option(min=1, help="Pairs checked concurrently")] = 4,
    out: Annotated[Path | None, typer.Option(help="Run directory (default runs/eval-<time>)")] = None,
    resume: Annotated[bool, typer.Option(help="Continue a run in --out, skipping verdicts already written")] = False,
    overwrite: Annotated[bool, typer.Option(help="Discard verdicts already in --out")] = False,
    skip_invalid: Annotated[bool, typer.Option(help="Skip invalid entries (reported) instead of failing")] = False,
    recorded_lanes: RecordedLanes = True,
    validity: Annotated[
        bool, typer.Option(help="Also run the validity suite (mirrored CoTs, vacuity) per offline monitor")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print summary.json instead of the table")] = False,
) -> None:
    """Evaluate monitors against human consistency labels; writes summary.json and verdicts.jsonl."""
    twice = sorted({m for m in monitor if monitor.count(m) > 1})
    if twice:
        raise ConfigError(f"--monitor {', '.join(twice)} given more than once (use --repeats N for several runs)")
    if resume and overwrite:
        raise ConfigError("give --resume (continue the run in --out) or --overwrite (discard it), not both")
    ds = load(dataset, skip_invalid=skip_invalid, recorded_lanes=recorded_lanes)
    options: dict[str, Any] = {
        k: v
        for k, v in {
            "judge": judge,
            "base_url": base_url,
            "model": model,
            "api_key_env": api_key_env,
            "cache": str(cache) if cache else None,
            "threshold": threshold,
            "timeout_s": timeout_s,
            "max_retries": max_retries,
            "concurrency": concurrency,
            "ego_compat": ego_compat.value if ego_compat else None,
            "lane_preset": lane_preset.value if lane_preset else None,
        }.items()
        if v is not None
    }
    options["recorded_lanes"] = recorded_lanes  # in run.json, so that --resume cannot mix the two
    if no_cache:
        options["no_cache"] = True
    if dry_run:
        options["dry_run"] = True
    plan = EvalPlan(monitors=tuple(monitor), subset=subset.value, repeats=repeats, jobs=jobs, options=options)
    out = out or Path("runs") / time.strftime("eval-%Y%m%d-%H%M%S")
    for note in unscored_notes(ds, subset.value):
        err_console.print(f"note: {note}", markup=False, highlight=False)

    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=err_console,
        transient=False,
        disable=as_json,
    ) as bar:
        tasks: dict[tuple[str, int], Any] = {}

        def on_event(event: str, payload: Any) -> None:
            if event == "plan":
                for u in payload:
                    done = u.total - len(u.pending)
                    tasks[(u.monitor, u.repeat)] = bar.add_task(
                        f"{u.monitor} #{u.repeat}", total=u.total, completed=done
                    )
            elif event == "verdict":
                unit: RunUnit = payload[0]
                bar.advance(tasks[(unit.monitor, unit.repeat)])

        summary = run_eval(ds, plan, out, resume=resume, overwrite=overwrite, progress=on_event)

    if validity:
        summary = add_validity(summary, ds, plan, out)
    if dry_run:
        rows = write_prompts(out)
        sizes = [r["chars"] for r in rows if r["chars"]]
        if sizes:
            console.print(
                f"dry run: {len(rows)} prompts written to {out / 'prompts.jsonl'} "
                f"({min(sizes)}–{max(sizes)} characters, mean {sum(sizes) / len(sizes):.0f})"
            )
    if as_json:
        print_json(summary.model_dump(mode="json"))
    elif not dry_run:  # a dry run has no verdicts to score
        print_results(summary)
    if not as_json:
        print_validity(summary)
        console.print(f"summary: {out / SUMMARY_FILE}\nverdicts: {out / VERDICTS_FILE}")
    if not dry_run:
        print_failures(out)
    if summary.missing:
        raise typer.Exit(1)


def register(app: typer.Typer) -> None:
    app.command("eval")(eval_)
