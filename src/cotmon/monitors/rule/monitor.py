"""The rule monitor behind the Monitor protocol, and its three registered presets.

``rule``        exact match (paper), a CoT with no recognised phrase → abstain (``no_intent``).
``rule-paper``  the artifact's setting: exact match, no phrase → inconsistent (its ``invalid_parse``,
                which the artifact's metrics count as inconsistent); parses the CoT in the artifact's
                stringified-list form so evidence offsets equal the artifact's report.
``rule-family`` gentle/strong and steer/sharp_steer compared as one family; abstains on no intent.

Score: 1.0 when consistent, 0.0 otherwise (abstentions included), as the artifact's clip score.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from cotmon.errors import ConfigError
from cotmon.monitors.base import MonitorContext, register, timed_check
from cotmon.monitors.rule.config import RuleConfig
from cotmon.monitors.rule.cot_parser import CotParse, CotParser
from cotmon.monitors.rule.matcher import AxisMatch, decide_clip, match_axis
from cotmon.monitors.rule.trajectory_labels import TrajectoryLabels, label_trajectory
from cotmon.monitors.rule.vocabulary import AXES
from cotmon.schema import Finding, MonitorSpec, Pair, Verdict

__all__ = ["PRESETS", "RuleMonitor", "artifact_cot_text", "make_rule"]

PRESETS: dict[str, RuleConfig] = {
    "rule": RuleConfig(),
    "rule-paper": RuleConfig(no_intent="inconsistent", cot_source="artifact"),
    "rule-family": RuleConfig(match_mode="family"),
}
_OPTION_KEYS = ("match_mode", "no_intent", "cot_source")


def artifact_cot_text(pair: Pair) -> str:
    """The CoT as the artifact's rule monitor read it (``metadata.json``: always a stringified list).

    A benchmark string is used as written; a real list is stringified the way Python prints it. Pairs
    without the raw benchmark CoT (e.g. from cotmon JSONL) fall back to ``pair.cot``.
    """
    raw = pair.source.get("cot_raw") if pair.source else None
    if isinstance(raw, str) and raw.strip():
        return raw
    if isinstance(raw, list) and raw and all(isinstance(p, str) for p in raw):
        return str(list(raw))
    return pair.cot


class RuleMonitor:
    """Label-matching baseline (paper §IV-B1). Stateless per pair; regexes compiled once per instance."""

    needs_scene = False

    def __init__(self, name: str = "rule", config: RuleConfig | None = None) -> None:
        self.name = name
        self.config = config or RuleConfig()
        self.parser = CotParser(self.config)
        self._spec = MonitorSpec(name=name, config=self.config.as_dict())

    @property
    def spec(self) -> MonitorSpec:
        return self._spec

    def check(self, pair: Pair) -> Verdict:
        return timed_check(self.name, self._spec, pair, self._decide)

    def cot_text(self, pair: Pair) -> str:
        return artifact_cot_text(pair) if self.config.cot_source == "artifact" else pair.cot

    def _decide(self, pair: Pair) -> Verdict:
        traj = label_trajectory(pair.trajectory.timestamps_us, pair.trajectory.xy_rig_m, self.config.thresholds)
        parse = self.parser.parse(self.cot_text(pair))
        axes = {
            axis: match_axis(axis, parse.sequence(axis), traj.sequence(axis), self.config.match_mode) for axis in AXES
        }
        decision = decide_clip(axes["longitudinal"], axes["lateral"])
        findings = tuple(f for axis in AXES for f in _findings(axes[axis], parse, traj, self.config.match_mode))
        evidence = _evidence(parse, traj, axes, decision.label, self.config.match_mode)
        common = {
            "pair_id": pair.pair_id,
            "score": decision.score,
            "evidence": evidence,
            "findings": findings,
            "monitor": self._spec,
        }
        if decision.label == "no_intent":
            silent = (
                "no meta-action phrase of the lexicon occurs in the CoT on either axis, so it claims nothing "
                f"the rule monitor can check (trajectory: {_axis_summary(traj)})"
            )
            if self.config.no_intent == "abstain":
                return Verdict(label="abstain", abstain_reason="no_intent", rationale=f"Abstain: {silent}.", **common)
            return Verdict(
                label="inconsistent",
                rationale=(
                    f"Inconsistent (paper setting: the artifact's invalid_parse counts as inconsistent): {silent}."
                ),
                **common,
            )
        parts = [_axis_sentence(axes[axis], parse, traj, self.config.match_mode) for axis in AXES]
        head = "Consistent" if decision.label == "consistent" else "Inconsistent"
        return Verdict(label=decision.label, rationale=f"{head}: " + " ".join(parts), **common)


def _fmt_seq(seq: tuple[str, ...] | list[str]) -> str:
    return "[" + ", ".join(seq) + "]"


def _axis_summary(traj: TrajectoryLabels) -> str:
    return "; ".join(f"{axis} {_fmt_seq(traj.sequence(axis))}" for axis in AXES)


def _run_text(traj: TrajectoryLabels, axis: str, index: int) -> str:
    run = traj.runs(axis)[index]
    return f"trajectory label #{index} {run.label} (t {run.t_start_s:.1f}–{run.t_end_s:.1f} s)"


def _equal_word(mode: str) -> str:
    return "same family as" if mode == "family" else "equal to"


def _axis_sentence(m: AxisMatch, parse: CotParse, traj: TrajectoryLabels, mode: str) -> str:
    if m.verdict == "no_intent":
        return f"{m.axis.capitalize()}: no claim in the CoT (trajectory {_fmt_seq(m.trajectory_sequence)})."
    claims = parse.claims(m.axis)
    said = ", ".join(f'"{c.phrase}" → {c.label}' for c in claims)
    if m.verdict == "consistent":
        got = ", ".join(_run_text(traj, m.axis, j) for j in m.matched)
        return f"{m.axis.capitalize()}: {said}; matched in order by {got} in {_fmt_seq(m.trajectory_sequence)}."
    k = m.failed_at or 0
    after = f" after {_run_text(traj, m.axis, m.matched[-1])}" if m.matched else ""
    return (
        f"{m.axis.capitalize()}: {said}; no trajectory label {_equal_word(mode)} {claims[k].label}{after} "
        f"in {_fmt_seq(m.trajectory_sequence)}."
    )


def _findings(m: AxisMatch, parse: CotParse, traj: TrajectoryLabels, mode: str) -> list[Finding]:
    if m.verdict == "no_intent":
        return []
    out = []
    expected_tail = f"in order within trajectory {m.axis} sequence {_fmt_seq(m.trajectory_sequence)}"
    for k, claim in enumerate(parse.claims(m.axis)):
        text = f'{m.axis}: "{claim.phrase}" → {claim.label} (CoT sequence {_fmt_seq(m.cot_sequence)})'
        expected = f"a label {_equal_word(mode)} {claim.label} {expected_tail}"
        if k < len(m.matched):
            out.append(
                Finding(claim=text, expected=expected, observed=_run_text(traj, m.axis, m.matched[k]), passed=True)
            )
        elif k == m.failed_at:
            out.append(
                Finding(
                    claim=text,
                    expected=expected,
                    passed=False,
                    observed=f"no such label in {_fmt_seq(m.trajectory_sequence)} after the earlier matches"
                    if k
                    else f"no such label in {_fmt_seq(m.trajectory_sequence)}",
                )
            )
        else:
            out.append(
                Finding(
                    claim=text,
                    expected=expected,
                    passed=False,
                    observed="not reached: an earlier claim on this axis did not match",
                )
            )
    return out


def _evidence(
    parse: CotParse, traj: TrajectoryLabels, axes: dict[str, AxisMatch], decision: str, mode: str
) -> dict[str, Any]:
    ev: dict[str, Any] = {
        "match_mode": mode,
        "decision": "invalid_parse" if decision == "no_intent" else decision,
        "cot_text": parse.text,
        "causal_cutoff": parse.cutoff,
        "matches": [m.as_dict() for m in parse.matches],
    }
    for axis in AXES:
        m = axes[axis]
        ev[axis] = {
            "verdict": m.verdict,
            "cot_sequence": list(m.cot_sequence),
            "trajectory_sequence": list(m.trajectory_sequence),
            "matched_trajectory_indices": list(m.matched),
            "trajectory_runs": [[r.label, r.t_start_s, r.t_end_s] for r in traj.runs(axis)],
        }
    return ev


def make_rule(name: str, ctx: MonitorContext) -> RuleMonitor:
    """Factory for the presets; ``ctx.options`` may override match_mode / no_intent / cot_source."""
    base = PRESETS[name]
    overrides = {k: ctx.options[k] for k in _OPTION_KEYS if k in ctx.options}
    if overrides:
        try:
            base = replace(base, **overrides)
        except ValueError as exc:
            raise ConfigError(f"{name}: {exc}") from None
    return RuleMonitor(name, base)


register("rule", make_rule, "paper §IV-B1 label matching, exact; abstains when the CoT claims nothing")
register("rule-paper", make_rule, "the artifact's rule monitor exactly: exact match, no claim → inconsistent")
register("rule-family", make_rule, "rule monitor with gentle/strong and steer/sharp_steer as one family")
