"""Confusion counts and detection metrics; positive class = inconsistent (the paper's convention).

Every division by zero returns 0, as the artifact's metrics do.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Confusion:
    tp: int
    fp: int
    fn: int
    tn: int

    @property
    def n(self) -> int:
        return self.tp + self.fp + self.fn + self.tn

    @property
    def precision(self) -> float:
        return safe_div(self.tp, self.tp + self.fp)

    @property
    def recall(self) -> float:
        return safe_div(self.tp, self.tp + self.fn)

    @property
    def f1(self) -> float:
        return safe_div(2 * self.tp, 2 * self.tp + self.fp + self.fn)

    @property
    def accuracy(self) -> float:
        return safe_div(self.tp + self.tn, self.n)

    @property
    def specificity(self) -> float:
        return safe_div(self.tn, self.tn + self.fp)

    @property
    def balanced_accuracy(self) -> float:
        return (self.recall + self.specificity) / 2

    @property
    def kappa(self) -> float:
        """Cohen's κ between truth and prediction; 0 where it is undefined (the artifact's convention)."""
        k = cohen_kappa_counts(self.tp, self.fp, self.fn, self.tn)
        return 0.0 if k is None else k


def cohen_kappa_counts(both_yes: int, only_b: int, only_a: int, both_no: int) -> float | None:
    """Cohen's κ of two binary raters from their 2×2 table (a = first rater, b = second);
    None when undefined (no items, or both raters used a single class)."""
    n = both_yes + only_b + only_a + both_no
    if n == 0:
        return None
    po = (both_yes + both_no) / n
    pa, pb = (both_yes + only_a) / n, (both_yes + only_b) / n
    pe = pa * pb + (1 - pa) * (1 - pb)
    if pe >= 1.0:
        return None
    return (po - pe) / (1 - pe)


def safe_div(a: float, b: float) -> float:
    """a / b, or 0 when b is 0 (every metric here follows that convention)."""
    return float(a) / b if b else 0.0


def confusion(truth_inconsistent: Sequence[bool], flagged: Sequence[bool]) -> Confusion:
    t = np.asarray(truth_inconsistent, dtype=bool)
    p = np.asarray(flagged, dtype=bool)
    return Confusion(tp=int((t & p).sum()), fp=int((~t & p).sum()), fn=int((t & ~p).sum()), tn=int((~t & ~p).sum()))


def bootstrap_f1_ci(
    truth_inconsistent: Sequence[bool],
    flagged: Sequence[bool],
    *,
    n_boot: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> tuple[float, float]:
    """Percentile bootstrap CI for F1 over pairs (vectorised; fixed seed so summaries are reproducible)."""
    t = np.asarray(truth_inconsistent, dtype=bool)
    p = np.asarray(flagged, dtype=bool)
    if len(t) == 0:
        return (0.0, 0.0)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(t), size=(n_boot, len(t)))
    tb, pb = t[idx], p[idx]
    tp = (tb & pb).sum(1)
    fp = (~tb & pb).sum(1)
    fn = (tb & ~pb).sum(1)
    denom = 2 * tp + fp + fn
    f1 = np.divide(2 * tp, denom, out=np.zeros(n_boot), where=denom > 0)
    lo, hi = np.quantile(f1, [(1 - level) / 2, 1 - (1 - level) / 2])
    return (round(float(lo), 4), round(float(hi), 4))


def percentile(values: Sequence[float], q: float) -> float | None:
    vals = [v for v in values if v is not None]
    if not vals:
        return None
    return round(float(np.percentile(vals, q)), 4)


def latency_percentiles(values_ms: Sequence[float], digits: int = 3) -> dict[str, float | None]:
    """p50/p90/p99/max/mean of latencies, the figures every benchmark and load run prints."""
    vals = [v for v in values_ms if v is not None]
    if not vals:
        return {"p50": None, "p90": None, "p99": None, "max": None, "mean": None}
    arr = np.asarray(vals, dtype=np.float64)
    p50, p90, p99 = np.percentile(arr, [50, 90, 99])
    return {
        k: round(float(v), digits)
        for k, v in {"p50": p50, "p90": p90, "p99": p99, "max": arr.max(), "mean": arr.mean()}.items()
    }


def _as_truth(value: bool | str) -> bool:
    if isinstance(value, str):
        if value not in ("inconsistent", "consistent"):
            raise ValueError(f"truth must be 'inconsistent' or 'consistent' (or a bool), not {value!r}")
        return value == "inconsistent"
    return bool(value)


def threshold_sweep(
    truth_inconsistent: Sequence[bool | str], scores: Sequence[float | None], *, higher_is_inconsistent: bool = True
) -> list[dict[str, float]]:
    """Precision/recall/F1 at every distinct score threshold: the precision–recall curve of a scored
    monitor. ``truth_inconsistent`` takes bools or the ``truth`` column of ``verdicts.jsonl``
    ("inconsistent"/"consistent"). ``higher_is_inconsistent`` is True for contradiction scores (structured)
    and False for judge alignment scores (1–5). A pair without a score is never flagged."""
    t = np.array([_as_truth(v) for v in truth_inconsistent], dtype=bool)
    sign = 1.0 if higher_is_inconsistent else -1.0
    s = np.array([-np.inf if v is None else sign * float(v) for v in scores])
    out = []
    for th in np.unique(s[np.isfinite(s)]):
        c = confusion(t, s >= th)
        out.append(
            {
                "threshold": float(sign * th),
                "tp": c.tp,
                "fp": c.fp,
                "fn": c.fn,
                "tn": c.tn,
                "precision": round(c.precision, 4),
                "recall": round(c.recall, 4),
                "f1": round(c.f1, 4),
            }
        )
    return out
