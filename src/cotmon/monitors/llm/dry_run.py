"""``cotmon eval --dry-run``: write the exact judge prompts instead of calling a judge."""

from __future__ import annotations

import json
import statistics
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from cotmon.errors import CotmonError
from cotmon.monitors.base import MonitorContext, create_monitor
from cotmon.schema import Pair

__all__ = ["PROMPTS_FILE", "prompt_sizes", "write_dry_run"]

PROMPTS_FILE = "prompts.jsonl"


def write_dry_run(
    pairs: Iterable[Pair],
    monitor_names: Sequence[str],
    context_factory: Callable[[str], MonitorContext] | None,
    out_dir: Path | str,
) -> list[dict[str, Any]]:
    """Build every (pair, monitor) prompt with ``dry_run`` forced on and write ``out_dir/prompts.jsonl``
    (one line each: pair_id, monitor, repeat, prompt_chars, prompt_sha256, messages).

    Returns the lines without ``messages``. Monitors that build no prompt (rule, replay) are skipped;
    a pair whose prompt cannot be built (bad scene, no world poses for ``ego_compat=paper``) gets a line
    with ``error`` and no messages.
    """
    from cotmon.data import with_scene

    pairs = list(pairs)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summaries: list[dict[str, Any]] = []
    with (out / PROMPTS_FILE).open("w", encoding="utf-8") as fh:
        for name in monitor_names:
            ctx = context_factory(name) if context_factory is not None else MonitorContext()
            ctx = replace(ctx, options={**ctx.options, "dry_run": True})
            monitor = create_monitor(name, ctx)
            for pair in pairs:
                line: dict[str, Any] = {"pair_id": pair.pair_id, "monitor": name, "repeat": ctx.repeat}
                try:
                    loaded = with_scene(pair) if monitor.needs_scene else pair
                    verdict = monitor.check(loaded)
                except CotmonError as exc:
                    line["error"] = str(exc)
                else:
                    if verdict.abstain_reason != "dry_run" and verdict.error is None:
                        break  # not a prompt-building monitor
                    if verdict.error:
                        line["error"] = verdict.error
                    else:
                        line |= {
                            "prompt_chars": verdict.evidence["prompt_chars"],
                            "prompt_sha256": verdict.evidence["prompt_sha256"],
                        }
                        if "lane" in verdict.evidence:
                            line["lane_available"] = verdict.evidence["lane"]["available"]
                        full = {**line, "messages": verdict.evidence["prompt"]}
                        fh.write(json.dumps(full, ensure_ascii=False) + "\n")
                        summaries.append(line)
                        continue
                fh.write(json.dumps(line, ensure_ascii=False) + "\n")
                summaries.append(line)
    return summaries


def prompt_sizes(lines: Iterable[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per monitor: how many prompts, and min / median / max characters (≈ 4 characters per token)."""
    by: dict[str, list[int]] = {}
    errors: dict[str, int] = {}
    for ln in lines:
        if "prompt_chars" in ln:
            by.setdefault(ln["monitor"], []).append(int(ln["prompt_chars"]))
        else:
            errors[ln["monitor"]] = errors.get(ln["monitor"], 0) + 1
    out: dict[str, dict[str, Any]] = {}
    for m in dict.fromkeys([*by, *errors]):
        sizes = by.get(m, [])
        out[m] = {
            "n": len(sizes),
            "errors": errors.get(m, 0),
            "chars_min": min(sizes) if sizes else None,
            "chars_p50": int(statistics.median(sizes)) if sizes else None,
            "chars_max": max(sizes) if sizes else None,
            "chars_total": sum(sizes),
        }
    return out
