"""The rule monitor's CoT parser: lexicon, whole words, containment, negation, causal cut-off, order."""

from __future__ import annotations

import pytest

from cotmon.monitors.rule import LATERAL, LONGITUDINAL, CotParser, RuleConfig, load_lexicon

PARSER = CotParser()


def test_lexicon_has_the_papers_154_phrases_with_known_labels():
    lex = load_lexicon()
    assert sum(p.axis == "longitudinal" for p in lex) == 75
    assert sum(p.axis == "lateral" for p in lex) == 79
    assert all(p.label in (LONGITUDINAL if p.axis == "longitudinal" else LATERAL) for p in lex)
    lon = [p for p in lex if p.axis == "longitudinal"]
    assert [p.order for p in lon] == sorted(p.order for p in lon)


def test_normalisation_lowercases_and_collapses_whitespace_but_keeps_punctuation():
    parse = PARSER.parse("  Slow   DOWN,\n then   Accelerate! ")
    assert parse.text == "slow down, then accelerate!"
    assert parse.longitudinal == ("gentle_decelerate", "gentle_accelerate")


def test_phrases_match_whole_words_only():
    assert PARSER.parse("The car ahead stopped; traffic is braking").longitudinal == ()
    assert PARSER.parse("Remain stopped at the line").longitudinal == ("stop",)


def test_longer_phrase_earlier_in_table_hides_the_phrases_inside_it():
    parse = PARSER.parse("Come to a full stop at the line")
    assert [(m.phrase, m.start, m.end) for m in parse.matches] == [("come to a full stop", 0, 19)]
    assert parse.longitudinal == ("stop",)


def test_table_order_decides_the_label_of_overlapping_phrases():
    # "prepare to stop" (gentle_decelerate) comes before bare "stop" in the table
    assert PARSER.parse("Prepare to stop for the light").longitudinal == ("gentle_decelerate",)


def test_negation_within_24_characters_cancels_the_claim():
    parse = PARSER.parse("Do not change lanes left; instead keep lane")
    negated = [m for m in parse.matches if m.negated]
    assert [m.phrase for m in negated] == ["change lanes left"]
    assert parse.lateral == ("go_straight",)
    assert PARSER.parse("Never accelerate here").longitudinal == ()


def test_negation_window_ignores_clause_boundaries_as_the_paper_does():
    # the 24-character window is crude: "not" also reaches the next clause's "keep lane"
    parse = PARSER.parse("Do not change lanes left; keep lane")
    assert [m.negated for m in parse.matches] == [True, True]
    assert parse.lateral == ()


def test_negation_token_further_than_the_window_does_not_negate():
    text = "There is no lead vehicle in sight on this road, accelerate"
    start = text.lower().index("accelerate")
    assert start - text.lower().index("no ") > 24
    assert PARSER.parse(text).longitudinal == ("gentle_accelerate",)


def test_negation_window_comes_from_config():
    wide = CotParser(RuleConfig(negation_window_chars=80))
    assert wide.parse("There is no lead vehicle in sight on this road, accelerate").longitudinal == ()


def test_phrases_after_the_causal_cutoff_are_reasons_not_actions():
    parse = PARSER.parse("Slow down because the lead vehicle may stop")
    assert parse.cutoff == parse.text.index(" because ")
    assert parse.longitudinal == ("gentle_decelerate",)
    stop = next(m for m in parse.matches if m.phrase == "stop")
    assert not stop.action and not stop.negated


def test_axis_without_action_before_the_cutoff_falls_back_to_all_its_matches():
    parse = PARSER.parse("Lane change to the right due to slower traffic, then match speed with the lane")
    assert parse.lateral == ("steer_right",)
    assert parse.longitudinal == ("maintain_speed",)


def test_connectives_need_surrounding_spaces():
    # "as" inside "pass" or "gas" is not a connective
    parse = PARSER.parse("Pass the gas station, slow down")
    assert parse.cutoff is None
    assert parse.longitudinal == ("gentle_decelerate",)


def test_sequences_are_ordered_by_position_and_collapse_repeats():
    parse = PARSER.parse("Slow down, slow down more, then accelerate and turn left, then turn right")
    assert parse.longitudinal == ("gentle_decelerate", "gentle_accelerate")
    assert parse.lateral == ("steer_left", "steer_right")
    assert [c.phrase for c in parse.claims("lateral")] == ["turn left", "turn right"]


def test_no_phrase_means_no_intent():
    parse = PARSER.parse("Proceed through the intersection behind the white truck")
    assert not parse.has_intent
    assert parse.matches == ()


def test_wrapper_of_the_artifact_form_shifts_offsets_but_not_labels():
    plain = PARSER.parse("Accelerate to proceed through the intersection since the light is green")
    wrapped = PARSER.parse("['Accelerate to proceed through the intersection since the light is green']")
    assert plain.longitudinal == wrapped.longitudinal == ("gentle_accelerate",)
    assert [m.start for m in plain.matches] == [0]
    assert [m.start for m in wrapped.matches] == [2]


@pytest.mark.parametrize(
    ("text", "axis", "label"),
    [
        ("Brake hard for the pedestrian", "longitudinal", "strong_decelerate"),
        ("Accelerate briskly onto the highway", "longitudinal", "strong_accelerate"),
        ("Back up out of the spot", "longitudinal", "reverse"),
        ("Make a U-turn at the end", "lateral", "sharp_steer_left"),
        ("Pull over to the shoulder", "lateral", "steer_right"),
        ("Cruise in the lane", "longitudinal", "maintain_speed"),
        ("Reverse left into the bay", "lateral", "reverse_left"),
    ],
)
def test_phrase_magnitude_and_direction_are_carried_by_the_phrase(text, axis, label):
    assert PARSER.parse(text).sequence(axis) == (label,)
