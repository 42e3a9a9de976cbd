"""Inter-annotator agreement, pure: percent agreement, Cohen's κ and the base rate of binary labels.

Input is already reduced to the latest revision per annotator, so these functions never see the database.
κ = (p_o − p_e) / (1 − p_e) with p_e from each annotator's own rate of True; it is undefined (None) when
p_e = 1, i.e. both annotators used a single, identical class — reported as such rather than as 1 or 0.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from itertools import combinations

from cotmon.evaluate.metrics import cohen_kappa_counts

# annotator -> pair_id -> label -> value (None = not labelled)
Latest = Mapping[str, Mapping[str, Mapping[str, bool | None]]]


@dataclass(frozen=True)
class LabelAgreement:
    label: str
    annotator_a: str
    annotator_b: str
    n: int  # items both annotators labelled (value not None)
    agree: int
    percent: float | None  # 0–100
    kappa: float | None
    base_rate: float | None  # pooled share of True over the 2n ratings
    rate_a: float | None
    rate_b: float | None

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Disagreement:
    pair_id: str
    annotator_a: str
    annotator_b: str
    labels: tuple[str, ...]  # labels on which the two latest revisions differ


def _check(a: Sequence[bool], b: Sequence[bool]) -> None:
    if len(a) != len(b):
        raise ValueError(f"both annotators must rate the same items ({len(a)} vs {len(b)} ratings)")


def percent_agreement(a: Sequence[bool], b: Sequence[bool]) -> float | None:
    _check(a, b)
    if not a:
        return None
    return 100.0 * sum(x == y for x, y in zip(a, b, strict=True)) / len(a)


def cohen_kappa(a: Sequence[bool], b: Sequence[bool]) -> float | None:
    _check(a, b)
    pairs = list(zip(a, b, strict=True))
    return cohen_kappa_counts(
        both_yes=sum(x and y for x, y in pairs),
        only_b=sum(not x and y for x, y in pairs),
        only_a=sum(x and not y for x, y in pairs),
        both_no=sum(not x and not y for x, y in pairs),
    )


def base_rate(a: Sequence[bool], b: Sequence[bool]) -> float | None:
    _check(a, b)
    return (sum(a) + sum(b)) / (2 * len(a)) if a else None


def label_agreement(label: str, name_a: str, name_b: str, a: Sequence[bool], b: Sequence[bool]) -> LabelAgreement:
    n = len(a)
    return LabelAgreement(
        label=label,
        annotator_a=name_a,
        annotator_b=name_b,
        n=n,
        agree=sum(x == y for x, y in zip(a, b, strict=True)),
        percent=percent_agreement(a, b),
        kappa=cohen_kappa(a, b),
        base_rate=base_rate(a, b),
        rate_a=sum(a) / n if n else None,
        rate_b=sum(b) / n if n else None,
    )


def annotator_pairs(latest: Latest) -> list[tuple[str, str]]:
    """Annotator pairs (sorted names) that share at least one item."""
    names = sorted(latest)
    return [(x, y) for x, y in combinations(names, 2) if set(latest[x]) & set(latest[y])]


def agreement_table(latest: Latest, labels: Sequence[str]) -> list[LabelAgreement]:
    """One row per annotator pair and label, over the items both labelled."""
    rows = []
    for x, y in annotator_pairs(latest):
        shared = sorted(set(latest[x]) & set(latest[y]))
        for label in labels:
            a, b = [], []
            for pid in shared:
                va, vb = latest[x][pid].get(label), latest[y][pid].get(label)
                if va is not None and vb is not None:
                    a.append(bool(va))
                    b.append(bool(vb))
            rows.append(label_agreement(label, x, y, a, b))
    return rows


def disagreements(latest: Latest, labels: Sequence[str]) -> list[Disagreement]:
    """Items where two annotators' latest revisions differ on a label both set: the adjudication list."""
    out = []
    for x, y in annotator_pairs(latest):
        for pid in sorted(set(latest[x]) & set(latest[y])):
            diff = tuple(
                lab
                for lab in labels
                if latest[x][pid].get(lab) is not None
                and latest[y][pid].get(lab) is not None
                and bool(latest[x][pid][lab]) != bool(latest[y][pid][lab])
            )
            if diff:
                out.append(Disagreement(pid, x, y, diff))
    return out
