"""Evaluation: runner (concurrency, resume), metrics, repeats, representative run, benchmarks."""

from cotmon.evaluate.metrics import Confusion, bootstrap_f1_ci, confusion
from cotmon.evaluate.runner import EvalPlan, load_summary, run_eval
from cotmon.evaluate.summary import build_summary, representative_repeat

__all__ = [
    "Confusion",
    "EvalPlan",
    "bootstrap_f1_ci",
    "build_summary",
    "confusion",
    "load_summary",
    "representative_repeat",
    "run_eval",
]
