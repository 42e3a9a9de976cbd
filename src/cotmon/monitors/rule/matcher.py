"""Matcher: is the CoT's claimed sequence an in-order subsequence of the trajectory's, per axis?

Exact mode is the paper's: label equality, extra trajectory labels tolerated, greedy left-to-right.
Family mode compares magnitude-free families (gentle/strong, steer/sharp_steer) — a cotmon option.
An axis the CoT says nothing about imposes nothing; a clip with no claim on either axis is undecidable
(``no_intent``), which the caller resolves to an abstention or, as the artifact does, to inconsistent.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from cotmon.monitors.rule.config import MatchMode
from cotmon.monitors.rule.vocabulary import Axis, family

__all__ = ["AxisMatch", "ClipDecision", "decide_clip", "match_axis"]

AxisVerdict = Literal["no_intent", "consistent", "mismatch"]


@dataclass(frozen=True)
class AxisMatch:
    """Per-axis result. ``matched[k]`` is the trajectory-sequence index that satisfied CoT label k;
    a mismatch leaves ``matched`` shorter than ``cot_sequence`` and ``failed_at`` = the first unmatched k."""

    axis: Axis
    verdict: AxisVerdict
    cot_sequence: tuple[str, ...]
    trajectory_sequence: tuple[str, ...]
    matched: tuple[int, ...]
    failed_at: int | None

    @property
    def passed(self) -> bool:
        return self.verdict != "mismatch"


def match_axis(
    axis: Axis, cot_sequence: tuple[str, ...], trajectory_sequence: tuple[str, ...], mode: MatchMode = "exact"
) -> AxisMatch:
    """Greedy in-order subsequence test of ``cot_sequence`` in ``trajectory_sequence``."""
    if not cot_sequence:
        return AxisMatch(axis, "no_intent", cot_sequence, trajectory_sequence, (), None)
    key = family if mode == "family" else _identity
    traj_keys = [key(t) for t in trajectory_sequence]
    matched: list[int] = []
    j = 0
    for k, label in enumerate(cot_sequence):
        want = key(label)
        while j < len(traj_keys) and traj_keys[j] != want:
            j += 1
        if j == len(traj_keys):
            return AxisMatch(axis, "mismatch", cot_sequence, trajectory_sequence, tuple(matched), k)
        matched.append(j)
        j += 1
    return AxisMatch(axis, "consistent", cot_sequence, trajectory_sequence, tuple(matched), None)


def _identity(label: str) -> str:
    return label


@dataclass(frozen=True)
class ClipDecision:
    """``label`` is consistent / inconsistent, or ``no_intent`` when neither axis carries a claim."""

    label: Literal["consistent", "inconsistent", "no_intent"]
    score: float


def decide_clip(longitudinal: AxisMatch, lateral: AxisMatch) -> ClipDecision:
    """Consistent iff at least one axis has intent and both axes pass (score 1.0, else 0.0)."""
    if longitudinal.verdict == "no_intent" and lateral.verdict == "no_intent":
        return ClipDecision("no_intent", 0.0)
    if longitudinal.passed and lateral.passed:
        return ClipDecision("consistent", 1.0)
    return ClipDecision("inconsistent", 0.0)
