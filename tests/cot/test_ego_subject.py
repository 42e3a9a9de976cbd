"""Third-person ego verbs ("the ego vehicle keeps its lane") read like the commands the lexicon knows."""

import pytest

from cotmon.cot.claims import ego_base_forms, normalise, parse_cot


def firm(cot):
    return [(c.maneuver, c.direction, c.text) for c in parse_cot(cot).firm if not c.negated]


@pytest.mark.parametrize("cot, expected", [
    ("Ego keeps its lane since the road ahead is clear.", [("keep_lane", None, "keeps its lane")]),
    ("The ego vehicle gently slows and then stops at the line.", [("slow", None, "slows"), ("stop", None, "stops")]),
    ("Ego switches to the right lane and gives way to the pickup.",
     [("lane_change", "right", "switches to the right lane"), ("yield", None, "gives way")]),
    ("Given the stationary car, ego edges slightly leftward within the lane.",
     [("nudge", "left", "edges slightly leftward")]),
    ("Our car moves over one lane to the left.", [("lane_change", "left", "moves over one lane to the left")]),
    ("Ego carries on through the intersection.", [("proceed", None, "carries on")]),
])
def test_ego_subject_verbs_become_claims_quoted_in_the_cots_own_words(cot, expected):
    assert firm(cot) == expected


def test_other_road_users_keep_their_third_person_verbs():
    text = normalise("Ego keeps its lane; the car ahead slows and stops.")
    scan, _ = ego_base_forms(text)
    assert scan == "ego keep its lane; the car ahead slows and stops."
    assert firm("The truck ahead slows down.") == []


def test_the_index_map_cuts_quotes_from_the_original_text():
    text = normalise("Then ego switches lanes and carries on.")
    scan, where = ego_base_forms(text)
    assert scan == "then ego switch lanes and carry on."
    assert len(where) == len(scan) + 1 and where[-1] == len(text)
    start = scan.index("switch")
    assert text[where[start]:where[start + len("switch lanes")]] == "switches lanes"
    assert text[where[scan.index("carry")]:where[scan.index("carry") + len("carry on")]] == "carries on"


def test_words_that_are_not_ego_verbs_are_left_alone():
    for cot in ("Ego's lane ends ahead, so merge left.", "Ego lanes are narrow here.", "The ego is slowing."):
        text = normalise(cot)
        assert ego_base_forms(text)[0] == text
