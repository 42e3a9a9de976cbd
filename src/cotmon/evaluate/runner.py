"""Run monitors over a dataset: a thread pool, append-only verdicts, resume, and the summary.

Layout of a run directory:
  run.json        what was asked (dataset, subset, monitors, repeats, options) — checked on --resume
  verdicts.jsonl  one line per (monitor, repeat, pair), appended as each verdict arrives
  summary.json    metrics, coverage and representative runs, rewritten at the end
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from cotmon.data.dataset import Dataset, Subset
from cotmon.data.scene import with_scene
from cotmon.errors import ConfigError, CotmonError, DataError
from cotmon.evaluate.store import VerdictRecord, VerdictStore, load_records
from cotmon.evaluate.summary import build_summary
from cotmon.monitors.base import Monitor, MonitorContext, create_monitor, lookup
from cotmon.schema import Pair, RunSummary, Verdict

RUN_FILE = "run.json"
VERDICTS_FILE = "verdicts.jsonl"
SUMMARY_FILE = "summary.json"

# option keys never written to run.json (secrets are never options; the key's variable *name* is kept)
_PRIVATE = frozenset({"api_key", "token"})


@dataclass(frozen=True)
class EvalPlan:
    monitors: tuple[str, ...]
    subset: Subset = "reliable"
    repeats: int | None = None  # None: every recorded run for replay, else 1
    jobs: int = 4
    options: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RunUnit:
    monitor: str
    repeat: int
    pending: tuple[Pair, ...]
    total: int


ProgressFn = Callable[[str, Any], None]


def repeats_for(name: str, plan: EvalPlan, dataset: Dataset) -> list[int]:
    if plan.repeats is not None:
        if plan.repeats < 1:
            raise ConfigError("--repeats must be at least 1")
        return list(range(1, plan.repeats + 1))
    reg = lookup(name)
    if reg.recorded_repeats is not None:
        n = reg.recorded_repeats(name, MonitorContext(dataset_root=dataset.root, options=plan.options))
        if n:
            return list(range(1, n + 1))
    return [1]


def _run_config(dataset: Dataset, plan: EvalPlan) -> dict[str, Any]:
    opts = {k: v for k, v in plan.options.items() if k not in _PRIVATE}
    return {
        "dataset": str(dataset.path.resolve()),
        "subset": plan.subset,
        "monitors": list(plan.monitors),
        "repeats": plan.repeats,
        "options": opts,
    }


def prepare_out_dir(out: Path, dataset: Dataset, plan: EvalPlan, *, resume: bool, overwrite: bool) -> None:
    out.mkdir(parents=True, exist_ok=True)
    verdicts = out / VERDICTS_FILE
    config = _run_config(dataset, plan)
    if verdicts.exists() and verdicts.stat().st_size > 0:
        if resume:
            prior = load_run_config(out)
            if prior is not None:
                differs = [
                    k for k in ("dataset", "subset", "monitors", "repeats", "options") if prior.get(k) != config[k]
                ]
                if differs:
                    raise ConfigError(
                        f"{out} holds a run with a different {', '.join(differs)} ({RUN_FILE}); resume it with "
                        "the same dataset, subset, monitors, repeats and options, or use another --out"
                    )
            return  # run.json already describes this run
        elif overwrite:
            verdicts.unlink()
            (out / SUMMARY_FILE).unlink(missing_ok=True)
        else:
            raise ConfigError(
                f"{verdicts} already has verdicts; pass --resume to continue or --overwrite to start over"
            )
    (out / RUN_FILE).write_text(json.dumps(config, indent=2) + "\n")


def plan_units(
    dataset: Dataset, plan: EvalPlan, pairs: Sequence[Pair], done: set[tuple[str, int, str]]
) -> list[RunUnit]:
    units = []
    for name in plan.monitors:
        lookup(name)  # unknown names fail before any work starts
        for r in repeats_for(name, plan, dataset):
            pending = tuple(p for p in pairs if (name, r, p.pair_id) not in done)
            units.append(RunUnit(name, r, pending, len(pairs)))
    return units


def check_pair(monitor: Monitor, pair: Pair) -> Verdict:
    """Load the scene if the monitor needs it; a broken scene file becomes an abstention, not a crash."""
    if monitor.needs_scene:
        try:
            pair = with_scene(pair)
        except CotmonError as exc:
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                monitor=monitor.spec,
                abstain_reason="error",
                error=str(exc),
                rationale=f"the scene could not be loaded: {exc}",
            )
    return monitor.check(pair)


def run_eval(
    dataset: Dataset,
    plan: EvalPlan,
    out: Path,
    *,
    resume: bool = False,
    overwrite: bool = False,
    progress: ProgressFn | None = None,
    stop: threading.Event | None = None,
) -> RunSummary:
    """Evaluate every (monitor, repeat) on the subset, appending verdicts; returns the summary written.

    On resume, verdicts already written are kept, except failed ones (``error`` set: a judge that timed
    out, a scene that could not be read), which are tried again; the newest line for a key wins.
    """
    pairs = dataset.select(plan.subset)
    if not pairs:
        raise DataError(
            f"no pairs to evaluate in subset {plan.subset!r} ({len(dataset.pairs)} in the dataset"
            + (f", {len(dataset.invalid)} skipped as invalid" if dataset.invalid else "")
            + ")",
            file=str(dataset.path),
        )
    verdict_path = out / VERDICTS_FILE
    done = {rec.key for rec in load_records(verdict_path) if not rec.error} if resume else set()
    units = plan_units(dataset, plan, pairs, done)
    # build every monitor before writing anything: a configuration error must not leave a half-made run
    monitors = {
        (u.monitor, u.repeat): create_monitor(
            u.monitor, MonitorContext(repeat=u.repeat, dataset_root=dataset.root, options=plan.options)
        )
        for u in units
        if u.pending
    }
    prepare_out_dir(out, dataset, plan, resume=resume, overwrite=overwrite)
    notify = progress or (lambda event, payload: None)
    notify("plan", units)
    with VerdictStore(verdict_path) as store:
        for unit in units:
            notify("start", unit)
            if not unit.pending:
                notify("end", unit)
                continue
            _run_unit(monitors[(unit.monitor, unit.repeat)], unit, store, max(1, plan.jobs), notify, stop)
            notify("end", unit)
            if stop is not None and stop.is_set():
                break
    summary = build_summary(
        str(dataset.path),
        plan.subset,
        pairs,
        load_records(verdict_path),
        skipped_invalid=[i.as_dict() for i in dataset.invalid],
        run_order=[(u.monitor, u.repeat) for u in units],
    )
    (out / SUMMARY_FILE).write_text(summary.model_dump_json(indent=2) + "\n")
    return summary


def _run_unit(
    monitor: Monitor, unit: RunUnit, store: VerdictStore, jobs: int, notify: ProgressFn, stop: threading.Event | None
) -> None:
    def record(pair: Pair, verdict: Verdict) -> None:
        store.append(VerdictRecord.from_verdict(verdict, unit.monitor, unit.repeat, pair.truth_inconsistent))
        notify("verdict", (unit, verdict))

    if jobs == 1:
        for pair in unit.pending:
            if stop is not None and stop.is_set():
                return
            record(pair, check_pair(monitor, pair))
        return
    # bounded submission keeps memory flat and lets a stop request take effect quickly
    with ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="cotmon-eval") as pool:
        queue = list(unit.pending)
        in_flight: dict = {}
        while queue or in_flight:
            while queue and len(in_flight) < jobs * 2 and not (stop is not None and stop.is_set()):
                pair = queue.pop(0)
                in_flight[pool.submit(check_pair, monitor, pair)] = pair
            if not in_flight:
                return
            finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            for fut in finished:
                record(in_flight.pop(fut), fut.result())


def load_summary(run_dir: Path) -> RunSummary:
    """``summary.json`` of a run; a damaged one is a DataError naming the file and the field."""
    path = run_dir / SUMMARY_FILE
    try:
        return RunSummary.model_validate_json(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, RecursionError) as exc:
        raise DataError(f"not readable as JSON text ({type(exc).__name__})", file=str(path)) from None
    except ValidationError as exc:
        err = exc.errors()[0]
        field = ".".join(str(p) for p in err["loc"]) or None
        raise DataError(
            f"{err['msg']} (rerun `cotmon eval` or restore the file)", file=str(path), field=field
        ) from None


def load_run_config(run_dir: Path) -> dict[str, Any] | None:
    """``run.json`` (what a run was asked), or None when there is none; a damaged one is a DataError."""
    path = run_dir / RUN_FILE
    if not path.exists():
        return None
    try:
        config = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise DataError(f"not valid JSON ({exc.msg} at line {exc.lineno})", file=str(path)) from None
    except (UnicodeDecodeError, RecursionError) as exc:
        raise DataError(f"not readable as JSON text ({type(exc).__name__})", file=str(path)) from None
    if not isinstance(config, dict):
        raise DataError(f"expected an object, got {type(config).__name__}", file=str(path))
    return config
