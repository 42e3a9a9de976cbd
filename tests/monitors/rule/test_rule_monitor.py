"""The registered rule monitors end to end on scenario pairs: every verdict path, rationale and findings."""

from __future__ import annotations

import pytest
import rule_scenarios as sc

from cotmon.errors import ConfigError
from cotmon.monitors import MonitorContext, create_monitor, registrations
from cotmon.monitors.rule import RuleConfig, RuleMonitor, artifact_cot_text
from cotmon.schema import Verdict


@pytest.fixture(scope="module")
def rule():
    return create_monitor("rule")


@pytest.fixture(scope="module")
def paper():
    return create_monitor("rule-paper")


@pytest.fixture(scope="module")
def fam():
    return create_monitor("rule-family")


def test_three_presets_are_registered_offline():
    regs = {r.name: r for r in registrations()}
    for name in ("rule", "rule-paper", "rule-family"):
        assert regs[name].offline
        mon = create_monitor(name)
        assert mon.name == name and mon.spec.name == name and not mon.needs_scene
    assert create_monitor("rule-paper").spec.config["no_intent"] == "inconsistent"
    assert create_monitor("rule-family").spec.config["match_mode"] == "family"


def test_keep_lane_and_speed_on_a_straight_cruise_is_consistent(rule):
    v = rule.check(sc.pair("Keep lane and maintain speed through the green light", sc.straight_cruise()))
    assert isinstance(v, Verdict)
    assert v.label == "consistent" and v.score == 1.0
    assert '"maintain speed" → maintain_speed' in v.rationale
    assert '"keep lane" → go_straight' in v.rationale
    assert "trajectory label #0 maintain_speed (t 0.0–6.4 s)" in v.rationale
    assert all(f.passed for f in v.findings) and len(v.findings) == 2
    assert v.latency_ms is not None and v.latency_ms > 0


def test_accelerate_while_standing_still_is_inconsistent_and_says_what_was_missing(rule):
    v = rule.check(sc.pair("Accelerate to merge into traffic", sc.full_stop()))
    assert v.label == "inconsistent" and v.score == 0.0
    assert "no trajectory label equal to gentle_accelerate in [stop]" in v.rationale
    (finding,) = v.findings
    assert not finding.passed
    assert "gentle_accelerate" in finding.claim and "[stop]" in finding.observed


def test_silent_axis_imposes_nothing(rule):
    v = rule.check(sc.pair("Come to a stop behind the lead vehicle", sc.brake_to_stop()))
    assert v.label == "consistent"
    assert "Lateral: no claim in the CoT (trajectory [go_straight])" in v.rationale
    assert v.evidence["lateral"]["verdict"] == "no_intent"


def test_both_claims_must_hold_for_consistency(rule):
    v = rule.check(sc.pair("Slow down and turn left", sc.gentle_braking()))
    assert v.label == "inconsistent"
    assert [f.passed for f in v.findings] == [True, False]


def test_claims_must_appear_in_order(rule):
    ok = rule.check(sc.pair("Slow down and come to a stop", sc.brake_to_stop()))
    assert ok.label == "consistent"
    assert ok.evidence["longitudinal"]["matched_trajectory_indices"] == [1, 2]
    reversed_order = rule.check(sc.pair("Stop, then slow down", sc.brake_to_stop()))
    assert reversed_order.label == "inconsistent"
    assert [f.passed for f in reversed_order.findings] == [True, False]


def test_no_phrase_abstains_in_rule_and_is_inconsistent_in_the_paper_setting(rule, paper, fam):
    p = sc.pair("Proceed through the intersection behind the truck", sc.straight_cruise())
    v = rule.check(p)
    assert v.label == "abstain" and v.abstain_reason == "no_intent" and not v.flagged
    assert fam.check(p).label == "abstain"
    vp = paper.check(p)
    assert vp.label == "inconsistent" and vp.flagged
    assert "invalid_parse" in vp.rationale and vp.evidence["decision"] == "invalid_parse"


def test_negated_claim_is_no_claim(rule):
    v = rule.check(sc.pair("Do not accelerate here", sc.full_stop()))
    assert v.label == "abstain" and v.abstain_reason == "no_intent"
    assert v.evidence["matches"][0]["negated"] is True


def test_reason_after_the_causal_connective_is_not_checked(rule):
    v = rule.check(sc.pair("Keep lane because the vehicle ahead may turn left", sc.straight_cruise()))
    assert v.label == "consistent"
    assert [m["action"] for m in v.evidence["matches"]] == [True, False]


def test_family_mode_accepts_a_stronger_maneuver_of_the_same_family(rule, fam):
    p = sc.pair("Accelerate to match the flow", sc.strong_acceleration())
    assert rule.check(p).label == "inconsistent"
    v = fam.check(p)
    assert v.label == "consistent"
    assert "strong_accelerate" in v.rationale


@pytest.mark.parametrize(
    ("cot", "builder", "label"),
    [
        ("Turn right at the intersection", sc.right_turn, "consistent"),
        ("Turn right at the intersection", sc.left_curve, "inconsistent"),
        ("Make a sharp left onto the ramp", sc.sharp_left_turn, "consistent"),
        ("Lane change to the left to pass", sc.left_lane_change, "consistent"),
        ("Brake hard for the crossing pedestrian", sc.hard_braking, "consistent"),
        ("Brake hard for the crossing pedestrian", sc.gentle_braking, "inconsistent"),
        ("Back up slowly", sc.reverse_straight, "consistent"),
        ("Reverse left into the bay", sc.reverse_left_arc, "consistent"),
        ("Reverse right into the bay", sc.reverse_left_arc, "inconsistent"),
        ("Pull away once the light is green", sc.stop_then_accelerate, "consistent"),
    ],
)
def test_scenario_verdicts(rule, cot, builder, label):
    assert rule.check(sc.pair(cot, builder())).label == label


def test_bare_stop_in_stop_line_counts_as_a_claim_as_in_the_paper(rule):
    # known brittleness kept for fidelity: "stop line" claims stop, here after the pull-away
    v = rule.check(sc.pair("Pull away from the stop line", sc.stop_then_accelerate()))
    assert v.evidence["longitudinal"]["cot_sequence"] == ["gentle_accelerate", "stop"]
    assert v.label == "inconsistent"


def test_gradual_lane_change_stays_under_the_curvature_band_and_is_flagged(rule):
    # the paper's main false-positive source, reproduced on purpose
    v = rule.check(sc.pair("Change lanes to the left to overtake", sc.gradual_left_lane_change()))
    assert v.label == "inconsistent"
    assert v.evidence["lateral"]["trajectory_sequence"] == ["go_straight"]


def test_findings_and_evidence_carry_both_sequences(rule):
    v = rule.check(sc.pair("Slow down then accelerate", sc.brake_to_stop()))
    ev = v.evidence["longitudinal"]
    assert ev["cot_sequence"] == ["gentle_decelerate", "gentle_accelerate"]
    assert ev["trajectory_sequence"] == ["maintain_speed", "gentle_decelerate", "stop"]
    first, second = v.findings
    assert "CoT sequence [gentle_decelerate, gentle_accelerate]" in first.claim
    assert "[maintain_speed, gentle_decelerate, stop]" in first.expected
    assert first.passed and not second.passed


def test_artifact_form_text_is_used_only_in_the_paper_setting(rule, paper):
    p = sc.pair("Accelerate now", sc.gentle_acceleration(), cot_raw=["Accelerate now"])
    assert artifact_cot_text(p) == "['Accelerate now']"
    assert paper.check(p).evidence["matches"][0]["start"] == 2
    assert rule.check(p).evidence["matches"][0]["start"] == 0
    assert paper.check(p).label == rule.check(p).label == "consistent"


def test_options_override_the_preset_and_bad_values_fail_as_config_errors():
    mon = create_monitor("rule", MonitorContext(options={"match_mode": "family"}))
    assert mon.spec.config["match_mode"] == "family"
    with pytest.raises(ConfigError):
        create_monitor("rule", MonitorContext(options={"no_intent": "maybe"}))


def test_config_validation():
    with pytest.raises(ValueError):
        RuleConfig(match_mode="fuzzy")
    assert RuleMonitor("custom", RuleConfig(no_intent="inconsistent")).spec.config["no_intent"] == "inconsistent"
