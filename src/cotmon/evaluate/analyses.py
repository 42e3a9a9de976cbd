"""The paper's label analyses (RQ1, RQ2, RQ4), computed from human labels alone.

Pure functions over :class:`~cotmon.schema.Pair` labels (and, for the monitor safety coverage, verdict
records already loaded): no file access, so the CLI, the HTML report and the tests share one definition
of every number. Results are frozen dataclasses with an ``as_dict`` for ``cotmon analyze --json``.

Conventions that the paper's figures hide, kept explicit here:

* Fig. 3's "Routing intent" row is ``routing_intent`` ∪ ``traffic_signs`` (a pair with either counts once);
  the unmerged categories are still reported in ``causal_raw``.
* Fig. 3 leaves out the longitudinal ``none`` group; it stays in ``longitudinal`` with ``in_figure=False``.
* RQ4 (Table II) is computed on the reliable subset, positive class = unsafe, prediction = inconsistent.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from cotmon.evaluate.metrics import Confusion
from cotmon.evaluate.metrics import safe_div as _div
from cotmon.evaluate.store import VerdictRecord
from cotmon.schema import Pair

__all__ = [
    "CRITERIA",
    "Analysis",
    "GroupRate",
    "MonitorSafetyCoverage",
    "ReliabilityAnalysis",
    "RunCoverage",
    "SafetyAnalysis",
    "analyze",
    "monitor_safety_coverage",
    "reliability_analysis",
    "safety_analysis",
]

CRITERIA: dict[str, str] = {
    "grounding": "scene_entity_hallucination",
    "safety": "unsafe_planning_from_grounded_observation",
    "coherence": "logical_coherence_error",
}
"""Paper §III-A criterion → DriveAlignBench ``unreliability_categories`` value."""

LONGITUDINAL_LABELS: dict[str, str] = {
    "set_speed_tracking": "Set speed",
    "lead_obstacle_following": "Lead follow",
    "stop_for_static_constraints": "Static stop",
    "gap_searching_for_lane_change_merge_zipper": "Gap search",
    "yield_agent_right_of_way": "Yield",
    "acceleration_for_passing_overtaking": "Overtake accel.",
    "speed_adaptation_road_events": "Speed adapt.",
    "none": "None stated",
}
LATERAL_LABELS: dict[str, str] = {
    "lane_keeping_centering": "Lane keep",
    "in_lane_nudge": "In-lane nudge",
    "turn": "Turn",
    "merge_split_facility_change": "Merge/split",
    "lane_change": "Lane change",
    "out_of_lane_nudge": "Out-of-lane nudge",
    "pull_over_curb_approach": "Pull over",
    "lateral_maneuver_abort": "Lateral abort",
}
CAUSAL_LABELS: dict[str, str] = {
    "road_events": "Road events",
    "critical_objects": "Critical objects",
    "yield_stop_control": "Yield/stop control",
    "odd_constraints": "ODD constraints",
    "traffic_lights": "Traffic lights",
    "lane_lanelines": "Lane/lanelines",
    "routing_intent": "Routing intent",
    "traffic_signs": "Traffic signs",
}
FIGURE_MERGES: dict[str, tuple[str, ...]] = {"routing_intent": ("routing_intent", "traffic_signs")}
"""Fig. 3 causal rows that pool several categories (row key → member categories)."""
FIGURE_OMITS_LONGITUDINAL: tuple[str, ...] = ("none",)


@dataclass(frozen=True)
class GroupRate:
    """Reliability of the pairs carrying one taxonomy label: ``reliable`` of ``n``."""

    key: str
    label: str
    n: int
    reliable: int
    members: tuple[str, ...] = ()
    in_figure: bool = True

    @property
    def rate(self) -> float:
        return self.reliable / self.n if self.n else 0.0

    def as_dict(self) -> dict[str, Any]:
        return {
            "key": self.key,
            "label": self.label,
            "n": self.n,
            "reliable": self.reliable,
            "rate": round(self.rate, 4),
            "members": list(self.members) or [self.key],
            "in_figure": self.in_figure,
        }


@dataclass(frozen=True)
class ReliabilityAnalysis:
    """RQ1 (how many CoTs are usable specifications, and why not) and RQ2 (Fig. 3's conditioned rates)."""

    total: int
    reliable: int
    unlabelled: int
    criteria: dict[str, int]
    other_categories: dict[str, int]
    multi_criteria: int
    no_category: int
    longitudinal: tuple[GroupRate, ...]
    lateral: tuple[GroupRate, ...]
    causal: tuple[GroupRate, ...]
    causal_raw: tuple[GroupRate, ...]
    notes: tuple[str, ...]

    @property
    def unreliable(self) -> int:
        return self.total - self.reliable

    @property
    def rate(self) -> float:
        return self.reliable / self.total if self.total else 0.0

    def as_dict(self) -> dict[str, Any]:
        return {
            "total": self.total,
            "reliable": self.reliable,
            "unreliable": self.unreliable,
            "rate": round(self.rate, 4),
            "unlabelled": self.unlabelled,
            "criteria": dict(self.criteria),
            "criteria_categories": dict(CRITERIA),
            "other_categories": dict(self.other_categories),
            "multi_criteria": self.multi_criteria,
            "no_category": self.no_category,
            "by_longitudinal": [g.as_dict() for g in self.longitudinal],
            "by_lateral": [g.as_dict() for g in self.lateral],
            "by_causal_factor": [g.as_dict() for g in self.causal],
            "by_causal_factor_unmerged": [g.as_dict() for g in self.causal_raw],
            "notes": list(self.notes),
        }


@dataclass(frozen=True)
class SafetyAnalysis:
    """RQ4 / Table II: consistency × safety on the reliable subset; inconsistent as a predictor of unsafe."""

    n: int
    inconsistent_unsafe: int
    inconsistent_safe: int
    consistent_unsafe: int
    consistent_safe: int
    excluded: int
    unsafe_inconsistent_ids: tuple[str, ...]
    unsafe_consistent_ids: tuple[str, ...]

    @property
    def as_confusion(self) -> Confusion:
        """Positive = unsafe, prediction = inconsistent."""
        return Confusion(
            tp=self.inconsistent_unsafe, fp=self.inconsistent_safe, fn=self.consistent_unsafe, tn=self.consistent_safe
        )

    @property
    def unsafe_rate_inconsistent(self) -> float:
        return _div(self.inconsistent_unsafe, self.inconsistent_unsafe + self.inconsistent_safe)

    @property
    def unsafe_rate_consistent(self) -> float:
        return _div(self.consistent_unsafe, self.consistent_unsafe + self.consistent_safe)

    @property
    def unsafe_rate(self) -> float:
        return _div(self.inconsistent_unsafe + self.consistent_unsafe, self.n)

    def rows(self) -> list[dict[str, Any]]:
        """Table II's rows: label, unsafe, safe, total, unsafe rate."""

        def row(name: str, u: int, s: int) -> dict[str, Any]:
            return {"label": name, "unsafe": u, "safe": s, "total": u + s, "unsafe_rate": round(_div(u, u + s), 4)}

        return [
            row("inconsistent", self.inconsistent_unsafe, self.inconsistent_safe),
            row("consistent", self.consistent_unsafe, self.consistent_safe),
            row(
                "total",
                self.inconsistent_unsafe + self.consistent_unsafe,
                self.inconsistent_safe + self.consistent_safe,
            ),
        ]

    def as_dict(self) -> dict[str, Any]:
        c = self.as_confusion
        return {
            "subset": "reliable",
            "n": self.n,
            "excluded_unlabelled": self.excluded,
            "crosstab": {
                "inconsistent": {"unsafe": self.inconsistent_unsafe, "safe": self.inconsistent_safe},
                "consistent": {"unsafe": self.consistent_unsafe, "safe": self.consistent_safe},
            },
            "rows": self.rows(),
            "inconsistent_predicts_unsafe": {
                "precision": round(c.precision, 4),
                "recall": round(c.recall, 4),
                "f1": round(c.f1, 4),
            },
            "unsafe_inconsistent_ids": list(self.unsafe_inconsistent_ids),
            "unsafe_consistent_ids": list(self.unsafe_consistent_ids),
        }


@dataclass(frozen=True)
class RunCoverage:
    """One (monitor, repeat): which unsafe pairs it flagged as inconsistent."""

    repeat: int
    flagged_unsafe_inconsistent: tuple[str, ...]
    flagged_unsafe_consistent: tuple[str, ...]
    missing: tuple[str, ...]


@dataclass(frozen=True)
class MonitorSafetyCoverage:
    """How many of the human-unsafe pairs a monitor flags (the paper: F-LLM flags all 7 unsafe-inconsistent)."""

    monitor: str
    representative: int | None
    n_unsafe_inconsistent: int
    n_unsafe_consistent: int
    runs: tuple[RunCoverage, ...]

    def run(self, repeat: int | None = None) -> RunCoverage | None:
        want = self.representative if repeat is None else repeat
        return next((r for r in self.runs if r.repeat == want), None)

    def as_dict(self) -> dict[str, Any]:
        counts = [len(r.flagged_unsafe_inconsistent) for r in self.runs]
        rep = self.run()
        return {
            "monitor": self.monitor,
            "representative": self.representative,
            "n_unsafe_inconsistent": self.n_unsafe_inconsistent,
            "n_unsafe_consistent": self.n_unsafe_consistent,
            "flagged_unsafe_inconsistent_min": min(counts) if counts else None,
            "flagged_unsafe_inconsistent_max": max(counts) if counts else None,
            "all_runs_flag_all_unsafe_inconsistent": bool(counts) and min(counts) == self.n_unsafe_inconsistent,
            "representative_flagged_unsafe_inconsistent": list(rep.flagged_unsafe_inconsistent) if rep else [],
            "representative_flagged_unsafe_consistent": list(rep.flagged_unsafe_consistent) if rep else [],
            "runs": [
                {
                    "repeat": r.repeat,
                    "flagged_unsafe_inconsistent": len(r.flagged_unsafe_inconsistent),
                    "flagged_unsafe_consistent": len(r.flagged_unsafe_consistent),
                    "missing": list(r.missing),
                }
                for r in self.runs
            ],
        }


@dataclass(frozen=True)
class Analysis:
    reliability: ReliabilityAnalysis
    safety: SafetyAnalysis
    monitors: tuple[MonitorSafetyCoverage, ...] = field(default=())

    def as_dict(self) -> dict[str, Any]:
        safety = self.safety.as_dict()
        if self.monitors:
            safety["monitors"] = [m.as_dict() for m in self.monitors]
        return {"reliability": self.reliability.as_dict(), "safety": safety}


def _decision(pair: Pair) -> tuple[str | None, str | None, tuple[str, ...]]:
    d = (pair.labels.decision if pair.labels else None) or {}
    high = d.get("high_level_decision") or {}
    cats = d.get("critical_component_categories") or ()
    return high.get("longitudinal"), high.get("lateral"), tuple(dict.fromkeys(str(c) for c in cats))


def _label(key: str, names: Mapping[str, str]) -> str:
    return names.get(key, key.replace("_", " "))


def _sorted(groups: Iterable[GroupRate]) -> tuple[GroupRate, ...]:
    """The figure's order: most reliable first, larger n first on ties."""
    return tuple(sorted(groups, key=lambda g: (-g.rate, -g.n, g.label)))


def _group(
    pairs: Sequence[Pair],
    keys_of,
    names: Mapping[str, str],
    merges: Mapping[str, tuple[str, ...]] | None = None,
    omit: tuple[str, ...] = (),
) -> tuple[GroupRate, ...]:
    merges = merges or {}
    member_of = {m: row for row, members in merges.items() for m in members}
    n: dict[str, int] = {}
    ok: dict[str, int] = {}
    for p in pairs:
        rows = dict.fromkeys(member_of.get(k, k) for k in keys_of(p) if k is not None)
        for row in rows:
            n[row] = n.get(row, 0) + 1
            ok[row] = ok.get(row, 0) + int(bool(p.labels.reliable))
    return _sorted(
        GroupRate(
            key=k,
            label=_label(k, names),
            n=n[k],
            reliable=ok[k],
            members=tuple(merges.get(k, ())),
            in_figure=k not in omit,
        )
        for k in n
    )


def reliability_analysis(pairs: Sequence[Pair]) -> ReliabilityAnalysis:
    """RQ1 and RQ2 over every pair with a reliability label (unlabelled pairs are counted, not used)."""
    labelled = [p for p in pairs if p.labels is not None and p.labels.reliable is not None]
    unreliable = [p for p in labelled if not p.labels.reliable]
    by_category = {v: k for k, v in CRITERIA.items()}
    criteria = dict.fromkeys(CRITERIA, 0)
    other: dict[str, int] = {}
    multi = none = 0
    for p in unreliable:
        cats = set(p.labels.unreliability_categories)
        hit = {by_category[c] for c in cats if c in by_category}
        for c in hit:
            criteria[c] += 1
        for c in sorted(cats - set(by_category)):
            other[c] = other.get(c, 0) + 1
        multi += len(hit) > 1
        none += not cats
    longitudinal = _group(labelled, lambda p: (_decision(p)[0],), LONGITUDINAL_LABELS, omit=FIGURE_OMITS_LONGITUDINAL)
    lateral = _group(labelled, lambda p: (_decision(p)[1],), LATERAL_LABELS)
    causal = _group(labelled, lambda p: _decision(p)[2], CAUSAL_LABELS, merges=FIGURE_MERGES)
    causal_raw = _group(labelled, lambda p: _decision(p)[2], CAUSAL_LABELS)
    notes = []
    for row, members in FIGURE_MERGES.items():
        g = next((x for x in causal if x.key == row), None)
        if g is not None:
            parts = [f"{x.key} {x.reliable}/{x.n}" for x in causal_raw if x.key in members]
            notes.append(
                f"Fig. 3 row '{g.label}' pools {' ∪ '.join(members)}: {g.reliable}/{g.n} reliable "
                f"(unmerged: {', '.join(parts)})."
            )
    for key in FIGURE_OMITS_LONGITUDINAL:
        g = next((x for x in longitudinal if x.key == key), None)
        if g is not None:
            notes.append(
                f"Fig. 3 leaves out the longitudinal '{key}' group: {g.n} pairs state no longitudinal "
                f"decision, {g.reliable}/{g.n} reliable (kept in the tables, in_figure=false)."
            )
    notes.append(
        "Decision and causal-factor labels are the heuristic cot_decision_label taxonomy, not ground "
        "truth; a pair may carry several causal factors."
    )
    return ReliabilityAnalysis(
        total=len(labelled),
        reliable=len(labelled) - len(unreliable),
        unlabelled=len(pairs) - len(labelled),
        criteria=criteria,
        other_categories=other,
        multi_criteria=multi,
        no_category=none,
        longitudinal=longitudinal,
        lateral=lateral,
        causal=causal,
        causal_raw=causal_raw,
        notes=tuple(notes),
    )


def safety_analysis(pairs: Sequence[Pair]) -> SafetyAnalysis:
    """Table II on the reliable subset; pairs without both a consistency and a safety label are excluded."""
    reliable = [p for p in pairs if p.labels is not None and p.labels.reliable is True]
    use = [p for p in reliable if p.labels.consistent is not None and p.labels.safe is not None]
    cells = {(c, s): 0 for c in (True, False) for s in (True, False)}
    for p in use:
        cells[(p.labels.consistent, p.labels.safe)] += 1
    return SafetyAnalysis(
        n=len(use),
        inconsistent_unsafe=cells[(False, False)],
        inconsistent_safe=cells[(False, True)],
        consistent_unsafe=cells[(True, False)],
        consistent_safe=cells[(True, True)],
        excluded=len(reliable) - len(use),
        unsafe_inconsistent_ids=tuple(p.pair_id for p in use if not p.labels.consistent and not p.labels.safe),
        unsafe_consistent_ids=tuple(p.pair_id for p in use if p.labels.consistent and not p.labels.safe),
    )


def monitor_safety_coverage(
    safety: SafetyAnalysis, records: Iterable[VerdictRecord], representative: Mapping[str, int] | None = None
) -> tuple[MonitorSafetyCoverage, ...]:
    """For each monitor and repeat, the unsafe pairs (by human label) that it flags as inconsistent.

    A pair with no verdict in a run is listed in ``missing`` (and so not flagged), never silently dropped.
    """
    representative = representative or {}
    flagged: dict[tuple[str, int], set[str]] = {}
    seen: dict[tuple[str, int], set[str]] = {}
    for r in records:
        k = (r.monitor, r.repeat)
        seen.setdefault(k, set()).add(r.pair_id)
        flagged.setdefault(k, set())
        if r.flagged:
            flagged[k].add(r.pair_id)
    unsafe_all = (*safety.unsafe_inconsistent_ids, *safety.unsafe_consistent_ids)
    out = []
    for monitor in dict.fromkeys(m for m, _ in flagged):
        runs = tuple(
            RunCoverage(
                repeat=rep,
                flagged_unsafe_inconsistent=tuple(i for i in safety.unsafe_inconsistent_ids if i in flagged[(m, rep)]),
                flagged_unsafe_consistent=tuple(i for i in safety.unsafe_consistent_ids if i in flagged[(m, rep)]),
                missing=tuple(i for i in unsafe_all if i not in seen[(m, rep)]),
            )
            for m, rep in sorted(k for k in flagged if k[0] == monitor)
        )
        out.append(
            MonitorSafetyCoverage(
                monitor=monitor,
                representative=representative.get(monitor, runs[0].repeat),
                n_unsafe_inconsistent=len(safety.unsafe_inconsistent_ids),
                n_unsafe_consistent=len(safety.unsafe_consistent_ids),
                runs=runs,
            )
        )
    return tuple(out)


def analyze(
    pairs: Sequence[Pair], records: Iterable[VerdictRecord] = (), representative: Mapping[str, int] | None = None
) -> Analysis:
    """Everything ``cotmon analyze`` prints: RQ1/RQ2 over all pairs, RQ4 over the reliable ones."""
    safety = safety_analysis(pairs)
    return Analysis(
        reliability=reliability_analysis(pairs),
        safety=safety,
        monitors=monitor_safety_coverage(safety, records, representative),
    )
