"""``structured``: cotmon's own LLM-free monitor. CoT -> claims; plan -> lane-relative and kinematic facts;
claim-by-claim checks with a readable explanation for each.

Score: the largest contradiction ratio over all checks (0 = everything comfortably satisfied, 1 = at the
tolerance, capped at 5); ``inconsistent`` when it reaches ``config.threshold``. Sweeping the threshold
gives a precision–recall curve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from cotmon.cot.claims import ParsedCot, parse_cot
from cotmon.errors import ConfigError
from cotmon.evidence.ego import EgoEvidence, EgoEvidenceConfig, ego_evidence
from cotmon.evidence.lane import LaneEvidence, lane_evidence
from cotmon.kinematics.profile import HeadingConfig
from cotmon.monitors.base import MonitorContext, register, timed_check
from cotmon.monitors.structured.checks import CHECKS, Check, checks_for
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.facts import Facts, median_curvature, smoothed_plan, trajectory_facts
from cotmon.schema import Finding, MonitorSpec, Pair, Verdict

# headings from the rig's x axis (the ego's heading at t0), not from the plan's first, noisiest step
EGO_EVIDENCE = EgoEvidenceConfig(heading=HeadingConfig(anchor="rig"))


@dataclass(frozen=True)
class StructuredAnalysis:
    """Everything one verdict is made of, kept for explanations and figures (the verdict summarises it)."""

    plan: Pair  # the pair with its plan refitted (smoothed_plan): what every fact is measured on
    parsed: ParsedCot
    ego: EgoEvidence
    lane: LaneEvidence | None
    facts: Facts
    checks: tuple[Check, ...]


@dataclass(frozen=True)
class StructuredMonitor:
    config: StructuredConfig = field(default_factory=StructuredConfig)
    lane_preset: str = "default"
    name: str = "structured"
    needs_scene: bool = True
    uses_lane_evidence: bool = True
    score_measures: str = (
        "contradiction"  # higher = more strongly contradicted (monitors.base.higher_score_is_consistent)
    )

    @property
    def spec(self) -> MonitorSpec:
        return MonitorSpec(name=self.name, config={"lane_preset": self.lane_preset, **self.config.__dict__})

    def check(self, pair: Pair) -> Verdict:
        return timed_check(self.name, self.spec, pair, self._decide)

    def analyse(self, pair: Pair) -> StructuredAnalysis:
        """Claims, facts and checks of ``pair`` (the scene attached), without the verdict."""
        cfg = self.config
        parsed = parse_cot(pair.cot)
        plan, jitter_m = smoothed_plan(pair, cfg.path_smoothing_s, cfg.jitter_window_s)
        ego = ego_evidence(plan.trajectory, cfg=EGO_EVIDENCE)
        has_lanes = plan.map is not None or plan.lane_table is not None
        lane = lane_evidence(plan, self.lane_preset) if has_lanes else None
        noisy = jitter_m > cfg.noisy_jitter_m and cfg.noisy_path_smoothing_s > cfg.path_smoothing_s
        if not noisy:
            facts = trajectory_facts(plan, ego, lane, cfg, jitter_m, cfg.path_smoothing_s)
        else:
            # the noise the 1 s refit leaves in the curvature would move the no-map reading by metres: the
            # road's bend is read from a 2 s refit, and everything else from the 1 s one, so that a brisk
            # nudge keeps its shape; the 2 s refit's own reading (which a brisk move near t0 distorts) is a
            # second reading, under which a contradiction must hold too
            refit_s = cfg.noisy_path_smoothing_s
            long_plan = smoothed_plan(pair, refit_s)[0]
            long = ego_evidence(long_plan.trajectory, cfg=EGO_EVIDENCE)
            bend_per_m = median_curvature(long.xy_m, long.kinematics.heading_rad, cfg)
            facts = trajectory_facts(plan, ego, lane, cfg, jitter_m, refit_s, bend_per_m)
            if facts.lateral.source == "virtual_lane":
                whole = trajectory_facts(long_plan, long, lane, cfg, jitter_m, refit_s).lateral
                if whole.source == "virtual_lane":
                    facts = replace(facts, alternatives=(*facts.alternatives, whole))
        return StructuredAnalysis(plan, parsed, ego, lane, facts, tuple(checks_for(parsed, facts, cfg)))

    def _decide(self, pair: Pair) -> Verdict:
        cfg = self.config
        a = self.analyse(pair)
        parsed, facts, checks = a.parsed, a.facts, a.checks
        evidence = {
            "claims": [c.as_dict() for c in parsed.claims],
            "facts": facts.as_dict(),
        }
        if not any(c.judged for c in checks):
            checkable = [c for c in parsed.firm if c.negated or c.maneuver in CHECKS]
            if checkable:  # claimed, but this plan cannot show it either way
                why = "; ".join(dict.fromkeys(c.observed for c in checks)) or facts.lane_note
                return Verdict(
                    pair_id=pair.pair_id,
                    label="abstain",
                    abstain_reason="not_measurable",
                    monitor=self.spec,
                    evidence=evidence,
                    rationale=(
                        f"CoT claims {'; '.join(c.describe() for c in checkable)}, but the plan cannot "
                        f"show it either way ({why})."
                    ),
                )
            stated = ", ".join(c.describe() for c in parsed.claims) or "no maneuver"
            return Verdict(
                pair_id=pair.pair_id,
                label="abstain",
                abstain_reason="no_claim",
                monitor=self.spec,
                evidence=evidence,
                rationale=f"Nothing checkable is claimed as an action (found: {stated}).",
            )
        findings = tuple(
            Finding(claim=c.claim, expected=c.expected, observed=c.observed, passed=c.passed(cfg.threshold))
            for c in checks
        )
        # floored, so that a score shown as 1.0 is never a pass: the label and a sweep at 1.0 agree
        score = math.floor(max(c.ratio for c in checks) * 1000) / 1000
        failed = sorted((c for c in checks if not c.passed(cfg.threshold)), key=lambda c: -c.ratio)
        if failed:
            parts = [f"CoT claims {c.claim}; expected {c.expected}, but the plan {c.observed}." for c in failed[:2]]
            label = "inconsistent"
        else:
            claims = "; ".join(dict.fromkeys(c.claim for c in checks))
            observed = "; ".join(dict.fromkeys(c.observed for c in checks))
            parts = [f"CoT claims {claims}; the plan {observed}: every check passes."]
            label = "consistent"
        parts.append(f"(Lateral evidence: {facts.lane_note}.)")
        return Verdict(
            pair_id=pair.pair_id,
            label=label,
            score=score,
            rationale=" ".join(parts),
            findings=findings,
            evidence=evidence,
            monitor=self.spec,
        )


def make_structured(name: str, ctx: MonitorContext) -> StructuredMonitor:
    cfg = StructuredConfig()
    preset = ctx.options.get("lane_preset", "default")
    if preset not in ("default", "paper"):
        raise ConfigError(f"lane_preset must be default or paper, not {preset!r}")
    return StructuredMonitor(config=cfg, lane_preset=preset)


register("structured", make_structured, "cotmon's LLM-free claim checker (lane-relative + kinematic facts)")
