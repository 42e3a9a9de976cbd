"""Third-person ego verbs ("the ego vehicle keeps its lane") read like the commands the lexicon knows."""

import pytest

from cotmon.cot.claims import default_lexicon, normalise, parse_cot
from cotmon.cot.subjects import ego_base_forms

VERBS = default_lexicon().ego_verbs


def firm(cot):
    return [(c.maneuver, c.direction, c.text) for c in parse_cot(cot).firm if not c.negated]


@pytest.mark.parametrize(
    "cot, expected",
    [
        ("Ego keeps its lane since the road ahead is clear.", [("keep_lane", None, "keeps its lane")]),
        (
            "The ego vehicle gently slows and then stops at the line.",
            [("slow", None, "slows"), ("stop", None, "stops")],
        ),
        (
            "Ego switches to the right lane and gives way to the pickup.",
            [("lane_change", "right", "switches to the right lane"), ("yield", None, "gives way")],
        ),
        (
            "Given the stationary car, ego edges slightly leftward within the lane.",
            [("nudge", "left", "edges slightly leftward")],
        ),
        ("Our car moves over one lane to the left.", [("lane_change", "left", "moves over one lane to the left")]),
        ("Ego carries on through the intersection.", [("proceed", None, "carries on")]),
    ],
)
def test_ego_subject_verbs_become_claims_quoted_in_the_cots_own_words(cot, expected):
    assert firm(cot) == expected


def test_other_road_users_keep_their_third_person_verbs():
    text = normalise("Ego keeps its lane; the car ahead slows and stops.")
    scan, _ = ego_base_forms(text, VERBS)
    assert scan == "ego keep its lane; the car ahead slows and stops."
    assert firm("The truck ahead slows down.") == []


def test_the_index_map_cuts_quotes_from_the_original_text():
    text = normalise("Then ego switches lanes and carries on.")
    scan, where = ego_base_forms(text, VERBS)
    assert scan == "then ego switch lanes and carry on."
    assert len(where) == len(scan) + 1 and where[-1] == len(text)
    start = scan.index("switch")
    assert text[where[start] : where[start + len("switch lanes")]] == "switches lanes"
    assert text[where[scan.index("carry")] : where[scan.index("carry") + len("carry on")]] == "carries on"


def test_words_that_are_not_ego_verbs_are_left_alone():
    for cot in ("Ego's lane ends ahead, so merge left.", "Ego lanes are narrow here.", "The ego is slowing."):
        text = normalise(cot)
        assert ego_base_forms(text, VERBS)[0] == text


@pytest.mark.parametrize(
    "cot, expected",
    [
        (
            "The AV keeps to its current lane as the lane ahead is clear.",
            [("keep_lane", None, "keeps to its current lane")],
        ),
        ("The autonomous car turns left through the intersection.", [("turn", "left", "turns left")]),
        # a CoT that never speaks of the ego in the first person may call itself "the vehicle"
        (
            "After clearing the green-light intersection, the vehicle changes to the left lane.",
            [("lane_change", "left", "changes to the left lane")],
        ),
        # one that does means somebody else by it
        ("The vehicle merges into our lane, so slow down.", [("slow", None, "slow down")]),
        ("Keep lane. The vehicle ahead slows down.", [("keep_lane", None, "keep lane")]),
        # and so does one that gives the ego commands
        ("The vehicle merges from the right; yield to it.", [("yield", None, "yield")]),
        ("The vehicle merges from the right, so slow down.", [("slow", None, "slow down")]),
    ],
)
def test_other_names_of_the_ego(cot, expected):
    assert firm(cot) == expected


def test_what_another_road_user_blocks_is_not_an_ego_action():
    assert firm("Truck alongside in the right lane blocks merging right now, so wait for a gap.") == [
        ("wait", None, "wait")
    ]
    assert firm("Cones rule out a lane change; keep lane.") == [("keep_lane", None, "keep lane")]


@pytest.mark.parametrize(
    "cot, maneuver",
    [
        ("Our plan is to keep our lane, as it is clear ahead.", "keep_lane"),
        ("The AV keeps back from the lead vehicle as it moves slowly ahead.", "keep_distance"),
        ("Green light, carry the current speed through the intersection.", "keep_speed"),
        ("Since the lead vehicle is slowing, I will keep my distance from it.", "keep_distance"),
        ("Follow at a distance; the lead vehicle is directly ahead in the lane.", "keep_distance"),
        ("The lead car ahead is moving at a slow pace. Maintain distance behind it.", "keep_distance"),
        ("Hold for an opening; a car alongside in the right lane blocks merging right just now.", "wait"),
    ],
)
def test_more_ways_to_say_it(cot, maneuver):
    assert [m for m, _, _ in firm(cot)] == [maneuver]


def firm_claims(cot):
    return [(c.maneuver, c.direction, c.negated) for c in parse_cot(cot).firm]


@pytest.mark.parametrize(
    "cot, expected",
    [
        # the ego's chain of verbs ends where another road user's clause starts
        ("Ego keeps its lane since the truck on the right slows, and merges left.", [("keep_lane", None, False)]),
        ("Ego keeps its lane while the truck merges left and slows.", [("keep_lane", None, False)]),
        ("Ego holds its lane and the bus ahead then pulls over to the right.", [("keep_lane", None, False)]),
        # ego as an object is nobody's subject
        ("The car behind ego keeps its distance.", []),
        ("A motorcycle behind ego speeds up and passes on the left.", []),
        ("Keep lane. The car to the left of ego moves into the right lane.", [("keep_lane", None, False)]),
        ("The car ahead of ego turns right.", []),
        # the chain starts at any verb of the ego, and negations and hedges hold
        ("Ego signals left and moves into the left lane.", [("lane_change", "left", False)]),
        ("Ego avoids changing lanes and keeps its speed.", [("lane_change", None, True), ("keep_speed", None, False)]),
        ("Ego never slows.", [("slow", None, True)]),
        ("Ego tries to merge left.", []),
    ],
)
def test_review_cases_of_ego_subjects(cot, expected):
    assert firm_claims(cot) == expected


@pytest.mark.parametrize(
    "cot, expected",
    [
        # "with" + a maneuver of the ego is its manner
        ("With a slight nudge to the left, pass the parked car.", ("nudge", "left", False)),
        ("With light braking, keep distance to the lead car.", ("slow", None, False)),
        # a command before the comma ends the situation
        ("With the light green turn left, and accelerate after the turn.", ("turn", "left", False)),
        ("With the lead car slowing keep distance, since it may stop.", ("keep_distance", None, False)),
    ],
)
def test_review_cases_of_with_openers(cot, expected):
    assert expected in firm_claims(cot)


@pytest.mark.parametrize(
    "cot, expected",
    [
        ("It is time for merging left, the gap is open.", [("lane_change", "left", False)]),
        ("Take the right turn lane to exit.", []),
        ("Work to merge left before the lane ends.", []),  # an effort toward a maneuver, like "try to"
        ("Ego works to open a usable gap.", [("create_gap", None, False)]),  # an effort kept up is the action
    ],
)
def test_review_cases_of_for_turn_lanes_and_work_to(cot, expected):
    assert firm_claims(cot) == expected
