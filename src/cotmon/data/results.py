"""Recorded judge outputs of the artifact: ``data/results/llm_matrix/<stem>.run_<NNN>.json``."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cotmon.data.jsonio import read_json
from cotmon.errors import DataError

RESULTS_DIR = Path("data/results/llm_matrix")
RUN_FILE_NAME = re.compile(r"^(?P<stem>.+)\.run_(?P<n>\d{3})\.json$")


@dataclass(frozen=True)
class RecordedJudgement:
    clip_id: str
    score: int | None
    justification: str | None
    error: str | None
    record: dict[str, Any]


def recorded_runs(root: Path, stem: str) -> list[tuple[int, Path]]:
    """(repeat, file) for every recorded run of ``stem``, in repeat order."""
    folder = root / RESULTS_DIR
    runs = []
    if folder.is_dir():
        for f in folder.iterdir():
            m = RUN_FILE_NAME.match(f.name)
            if m and m.group("stem") == stem:
                runs.append((int(m.group("n")), f))
    return sorted(runs)


def recorded_stems(root: Path) -> list[str]:
    folder = root / RESULTS_DIR
    if not folder.is_dir():
        return []
    return sorted({m.group("stem") for f in folder.iterdir() if (m := RUN_FILE_NAME.match(f.name))})


def load_recorded_run(path: Path) -> dict[str, RecordedJudgement]:
    doc = read_json(path, fast=True)
    results = doc.get("results") if isinstance(doc, dict) else None
    if not isinstance(results, list):
        raise DataError("expected an object with a results list", file=str(path), field="results")
    out: dict[str, RecordedJudgement] = {}
    for i, rec in enumerate(results):
        if not isinstance(rec, dict) or not isinstance(rec.get("clip_id"), str):
            raise DataError("expected an object with clip_id", file=str(path), entry=f"results[{i}]")
        ev = rec.get("evaluation") or {}
        align = ev.get("cot_output_alignment") if isinstance(ev, dict) else None
        score = align.get("score") if isinstance(align, dict) else None
        err = None
        if not isinstance(score, int) or isinstance(score, bool) or not 1 <= score <= 5:
            err = ev.get("error") if isinstance(ev, dict) and ev.get("error") else f"no usable score ({score!r})"
            score = None
        out[rec["clip_id"]] = RecordedJudgement(
            clip_id=rec["clip_id"],
            score=score,
            justification=align.get("justification") if isinstance(align, dict) else None,
            error=err,
            record=rec,
        )
    return out
