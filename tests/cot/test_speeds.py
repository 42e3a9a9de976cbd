"""Speeds stated as numbers: which maneuver they attach to, their unit and bound, and which they do not."""

import pytest

from cotmon.cot import parse_cot
from cotmon.cot.speeds import stated_speed


def target(cot: str):
    found = [(c.maneuver, round(c.target.mps, 2), c.target.bound) for c in parse_cot(cot).claims if c.target]
    return found[0] if found else None


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Slow down to 25 mph for the school zone", ("slow", 11.18, "about")),
        ("Reduce speed to 30 km/h ahead of the speed bump", ("slow", 8.33, "about")),
        ("Accelerate smoothly to about 100 km/h, then keep lane", ("accelerate", 27.78, "about")),
        ("Speed up to 20 m/s to merge", ("accelerate", 20.0, "about")),
        ("Maintain 50 mph on the highway", ("keep_speed", 22.35, "about")),
        ("Keep a steady 40 kilometers per hour", ("keep_speed", 11.11, "about")),
        ("Keep speed below 30 km/h in the school zone", ("keep_speed", 8.33, "at_most")),
        ("Slow down to under 20 mph near the crosswalk", ("slow", 8.94, "at_most")),
        ("Accelerate to at least 80 km/h to match the traffic", ("accelerate", 22.22, "at_least")),
        ("Drive at 30 km/h through the parking lot", ("keep_speed", 8.33, "about")),
    ],
)
def test_a_number_after_the_maneuver_is_its_target(cot, expected):
    assert target(cot) == expected


@pytest.mark.parametrize(
    "cot",
    [
        "Accelerate to the speed limit since a 60 km/h speed limit sign is posted ahead",  # the sign is the reason
        "Slow down since the car ahead is at 20 mph",  # another car's speed
        "Slow down, the limit drops to 40 km/h",  # after a comma: the situation
        "Keep 2 car lengths to the lead vehicle",  # a distance, not a speed
        "Slow down to 25 for the school zone",  # no unit: not read
        "Keep lane at 30 km/h",  # keep lane takes no speed
    ],
)
def test_no_target_where_the_number_is_not_the_egos_speed(cot):
    assert target(cot) is None


def test_the_search_stops_at_the_clause_end():
    text = "slow down since the limit is 30 km/h"
    assert stated_speed(text, len("slow down"), len("slow down")) is None
    assert stated_speed("slow down to 30 km/h", 9, 20).text == "30 km/h"


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Do not exceed 30 mph in the school zone", ("keep_speed", 13.41, "at_most")),
        ("Never go above 50 km/h on this street", ("keep_speed", 13.89, "at_most")),
        ("Stay below 30 km/h near the playground", ("keep_speed", 8.33, "at_most")),
        ("Remain at 40 km/h behind the bus", ("keep_speed", 11.11, "about")),
    ],
)
def test_caps_and_holds_without_a_speed_noun(cot, expected):
    assert target(cot) == expected
    assert not any(c.negated for c in parse_cot(cot).claims)  # "do not exceed" caps the speed; nothing is forbidden


@pytest.mark.parametrize(
    "cot",
    [
        "We are driving at 50 mph; slow down for the stopped car",  # the present speed, not an action
        "The ego is traveling at 20 m/s and should keep lane",
        "Slow down for the cyclist riding at 15 km/h",  # another road user's speed
        "Slow down behind the truck at 40 km/h",
        "Accelerate at 2 m/s^2 toward the limit",  # an acceleration
        "Decelerate at 3 meters per second squared",
        "Slow down 10 mph for the curve",  # a difference
        "Drive 10 km/h below the speed limit",
        "Keep speed within 5 km/h of the limit",
    ],
)
def test_speeds_that_are_no_target(cot):
    assert target(cot) is None


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Do not go faster than 30 mph", ("keep_speed", 13.41, "at_most")),
        ("Don't exceed the 30 mph limit", ("keep_speed", 13.41, "at_most")),
        ("Don't accelerate above 50 km/h", ("keep_speed", 13.89, "at_most")),  # a negated speed-up caps
        ("Do not slow below 20 km/h", ("keep_speed", 5.56, "at_least")),  # a negated slowdown floors
        ("Slow down from over 50 km/h to 30 km/h", ("slow", 8.33, "about")),
        ("Slow down to 30 km/h or less", ("slow", 8.33, "at_most")),
        ("Stay above 30 km/h", ("keep_speed", 8.33, "at_least")),
    ],
)
def test_bounds_from_the_wording_around_the_number(cot, expected):
    assert target(cot) == expected
    assert not any(c.negated for c in parse_cot(cot).claims)


def test_other_road_users_pulling_out_are_no_ego_claim():
    claims = parse_cot("The bus will pull out of the bay into traffic. Keep lane and slow down.").claims
    assert [c.maneuver for c in claims] == ["keep_lane", "slow"]


def test_a_target_then_an_alternative_is_one_claim():
    (claim,) = parse_cot("Slow down to 20 km/h or stop").claims
    assert claim.options == (("slow", None), ("stop", None)) and claim.describe().startswith("slow to 20 km/h or stop")
