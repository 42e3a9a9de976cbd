import pytest

from cotmon.cot import parse_cot


def firm(cot):
    return [(c.maneuver, c.direction) for c in parse_cot(cot).firm if not c.negated]


def named(cot):
    """The firm claims as "maneuver [side]"."""
    return [c.maneuver + (f" {c.direction}" if c.direction else "") for c in parse_cot(cot).firm]


def named_negated(cot):
    """The firm claims as ("maneuver [side]", negated)."""
    return [(c.maneuver + (f" {c.direction}" if c.direction else ""), c.negated) for c in parse_cot(cot).firm]


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Change lane to the left due to slower traffic ahead", [("lane_change", "left")]),
        (
            "Lane change to the right due to slow traffic, then match its speed after merging.",
            [("lane_change", "right"), ("adjust_speed", None)],
        ),
        ("Merge right to make room for the ambulance", [("lane_change", "right")]),
        ("Move over into the right lane", [("lane_change", "right")]),
        ("Shift left slightly around the cyclist", [("shift", "left")]),
        ("Shift slightly to the left to pass the cyclist", [("nudge", "left")]),
        ("Nudge to the left to clear the cones", [("nudge", "left")]),
        ("Pull ahead since the light turned green", [("accelerate", None)]),
        ("Turn right because the one-way sign directs traffic to the right", [("turn", "right")]),
        ("Make a U-turn at the end of the street", [("u_turn", None)]),
        ("Keep distance to the lead vehicle since it is slowing ahead", [("keep_distance", None)]),
        ("Come to a complete stop at the crosswalk", [("stop", None)]),
        ("Stop for the stop sign since the intersection is controlled by a stop sign", [("stop", None)]),
        ("Keep lane since the lane is clear ahead", [("keep_lane", None)]),
        ("Maintain speed and stay in the current lane", [("keep_speed", None), ("keep_lane", None)]),
        ("Yield to the pedestrian in the crosswalk", [("yield", None)]),
        ("Keep centered in the lane since the road is clear", [("keep_lane", None)]),
        ("Go left around the cones in our lane", [("shift", "left")]),
        ("Steer around the double-parked car", [("shift", None)]),
        ("Split right onto the off-ramp", [("shift", "right")]),
        ("Take the exit ramp on the right", [("shift", "right")]),
        ("Move forward slowly to see the cross traffic", [("creep", None)]),
        ("Continue to follow the lead vehicle", [("keep_distance", None)]),  # "continue" is an auxiliary
    ],
)
def test_paraphrases_map_to_the_same_claims(cot, expected):
    assert firm(cot) == expected


def test_the_reason_is_not_the_action():
    # "slowing" describes the lead vehicle, not the ego
    claims = parse_cot("Keep distance to the lead vehicle since it is slowing down ahead").claims
    assert [(c.maneuver, c.modality) for c in claims] == [("keep_distance", "action"), ("slow", "reason")]


def test_purpose_and_goal_clauses_are_not_firm():
    p = parse_cot("Create a usable gap for a left lane change because a car is alongside")
    assert firm(p.text) == [("create_gap", None)]
    assert any(c.maneuver == "lane_change" and c.modality == "goal" for c in p.claims)
    p = parse_cot("Change to the left lane to prepare for the upcoming left turn")
    assert firm(p.text) == [("lane_change", "left")]


def test_hedges_and_earlier_actions():
    p = parse_cot("Change lanes to the right and prepare to stop for the red light")
    assert [(c.maneuver, c.modality) for c in p.claims] == [("lane_change", "action"), ("stop", "hedged")]
    p = parse_cot("Change to the left lane after turning right")
    assert [(c.maneuver, c.direction, c.modality) for c in p.claims] == [
        ("turn", "right", "earlier"),
        ("lane_change", "left", "action"),
    ]
    assert p.claims[0].order < p.claims[1].order  # the turn comes first in time


@pytest.mark.parametrize(
    "cot",
    [
        "Slow down without changing lanes",
        "Don't change lanes because a car is alongside",
        "No lane change since the left lane is occupied",
        "Do not change lanes yet",
    ],
)
def test_negation_makes_a_prohibition(cot):
    p = parse_cot(cot)
    lane_change = next(c for c in p.claims if c.maneuver == "lane_change")
    assert lane_change.negated and lane_change.firm


def test_alternatives_and_sequences():
    p = parse_cot("Change to the right lane and queue, then slow/stop for the signal")
    alt = next(c for c in p.claims if c.alternatives)
    assert alt.maneuver == "slow" and alt.alternatives == ("stop",)
    assert [c.segment for c in p.claims] == [0, 0, 1]


def test_straight_intent_comes_from_the_action_not_the_reason():
    assert parse_cot("Keep speed through the intersection since the light is green").straight_intent
    assert not parse_cot("Accelerate since the straight traffic light is green").straight_intent


def test_unicode_hyphens_are_folded():
    assert firm("Change to the right\u2011turn lane") == [("lane_change", "right")]


def test_a_condition_after_the_maneuver_hedges_it():
    p = parse_cot("Keep following the lead car and change to the left lane if the gap opens")
    assert [(c.maneuver, c.modality) for c in p.claims] == [("keep_distance", "action"), ("lane_change", "hedged")]
    assert firm("Accelerate once the light turns green") == []


def test_a_maneuver_word_after_another_road_user_describes_that_user():
    assert firm("Yield to the vehicle nudging into our lane from the left") == [("yield", None)]
    assert firm("Keep distance to the truck that is merging from the right") == [("keep_distance", None)]


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Pull out to the left around the bus, then speed back up", [("shift", "left"), ("accelerate", None)]),
        ("Leave room ahead for the bus pulling out from the stop", [("create_gap", None)]),
        ("Change to the left lane due to the right lane ending into a bus stop bay", [("lane_change", "left")]),
        ("Bring the car to a complete stop at the line", [("stop", None)]),
    ],
)
def test_noun_and_particle_uses_are_not_maneuvers(cot, expected):
    assert firm(cot) == expected


def test_an_action_after_the_reason_is_still_an_action():
    p = parse_cot("Slow down due to the lane ending ahead because of construction, and keep our lane")
    assert [(c.maneuver, c.modality) for c in p.claims] == [("slow", "action"), ("keep_lane", "action")]
    # a participle after "and" still describes the reason
    p = parse_cot("Keep distance since the lead car is slowing and turning right")
    assert [(c.maneuver, c.modality) for c in p.claims] == [
        ("keep_distance", "action"),
        ("slow", "reason"),
        ("turn", "reason"),
    ]


def test_a_reason_stated_first():
    assert firm("Since the cones block the right side, nudge left") == [("nudge", "left")]
    assert firm("Because the bus is pulling out, ease off the throttle") == [("slow", None)]
    assert firm("Due to the red light stop at the line") == []  # no telling where the reason ends


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Slow down. Since the light is red, stop.", [("slow", None), ("stop", None)]),
        ("Stop because we cannot tell if the pedestrian will cross.", [("stop", None)]),
        ("Keep lane as the truck will merge once there is room.", [("keep_lane", None)]),
        ("Slow down because the car ahead is going to stop, and turn right.", [("slow", None)]),
        ("Keep distance as the bus may pull out, and merge left.", [("keep_distance", None)]),
        ("The ego vehicle slows down for the pedestrian.", [("slow", None)]),
        ("Pass the cyclist and then stay in lane.", [("shift", None), ("keep_lane", None)]),
        ("Pass the parked car and slow down.", [("shift", None), ("slow", None)]),
        ("Go around the stalled car on the right shoulder", [("shift", None)]),
        ("Overtake the slow tractor on the left since the oncoming lane is clear", [("shift", "left")]),
        ("Brake to a stop.", [("stop", None)]),
        ("Slow down to a stop.", [("stop", None)]),
        ("Drop back to make room for the merging car.", [("create_gap", None)]),
        ("The road splits left ahead; keep lane.", [("keep_lane", None)]),
        ("Keep lane, going around the curve.", [("keep_lane", None)]),
        ("The light is red, so stop.", [("stop", None)]),
        ("Keep lane, so the car behind can pass.", [("keep_lane", None)]),
        (
            "Do not change lanes; keep going in the current lane at the same speed",
            [("keep_lane", None), ("keep_speed", None)],
        ),
    ],
)
def test_clause_roles_in_harder_sentences(cot, expected):
    assert firm(cot) == expected


def test_curly_apostrophes_negate():
    assert firm("Don\u2019t change lanes.") == []
    assert parse_cot("We shouldn\u2019t stop here.").claims[0].negated


def test_so_keeps_an_imperative_ego_maneuver_before_it_an_action():
    # review 9: only a clause with no maneuver, or only other road users' maneuvers, is the reason for ", so"
    assert firm("Change lanes to the left, so accelerate to match traffic") == [
        ("lane_change", "left"),
        ("accelerate", None),
    ]
    assert firm("Keep lane and slow down, so stop behind the bus") == [
        ("keep_lane", None),
        ("slow", None),
        ("stop", None),
    ]
    assert firm("The lead vehicle is braking, so slow down") == [("slow", None)]
    assert firm("The car ahead is speeding up, so maintain current speed") == [("keep_speed", None)]
    assert firm("The light is red, so stop") == [("stop", None)]


def test_until_after_a_prohibition_marks_when_it_lifts():
    # "do not proceed until X" holds now and may lift within the horizon; an affirmed hold until X holds now
    p = parse_cot("Do not proceed until the light turns green")
    assert [(c.maneuver, c.modality, c.negated, c.until) for c in p.claims] == [("proceed", "action", True, True)]
    assert not parse_cot("Do not proceed; the light is red").claims[0].until
    assert firm("Hang back behind the cyclist until there is room to pass") == [("keep_distance", None)]
    assert firm("Sit tight at the light until it turns green") == [("wait", None)]


@pytest.mark.parametrize(
    ("cot", "options", "described"),
    [
        (
            "Turn left or turn right at the intersection",
            [("turn", "left"), ("turn", "right")],
            "turn left or turn right",
        ),
        ("Turn left or right at the intersection", [("turn", "left"), ("turn", "right")], "turn left or turn right"),
        ("Turn left/right at the junction", [("turn", "left"), ("turn", "right")], "turn left or turn right"),
        (
            "Nudge left or change lanes right",
            [("nudge", "left"), ("lane_change", "right")],
            "nudge left or lane change right",
        ),
        ("Slow down or stop", [("slow", None), ("stop", None)], "slow or stop"),
        ("Don't turn left or turn right", [("turn", "left"), ("turn", "right")], "no turn left or turn right"),
    ],
)
def test_alternatives_keep_their_direction(cot, options, described):
    # review 11
    (c,) = parse_cot(cot).claims
    assert list(c.options) == options
    assert c.describe().startswith(described + " (")
    d = c.as_dict()
    assert {"maneuver", "direction", "text", "modality", "negated", "alternatives"} <= set(d)  # backward compatible
    assert d["alternatives"] == [m for m, _ in options[1:]]
    assert d["alternative_directions"] == [x for _, x in options[1:]] and d["standstill"] is False
    assert parse_cot("Wait at the red light").claims[0].as_dict()["standstill"] is True


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Keep lane and coast at the current speed", [("keep_lane", None), ("keep_speed", None)]),
        ("Coast along in the current lane", []),
        ("Coast down the hill", []),
        ("Coast toward the intersection", [("slow", None)]),  # labelled set A: coasting toward a junction slows
    ],
)
def test_coasting_at_speed_is_no_slowdown(cot, expected):
    # review 12
    assert firm(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("We are in a slow-moving queue that keeps stopping, so accelerate gently.", [("accelerate", "action")]),
        ("The lead vehicle is braking, so slow down", [("slow", "action")]),
        (
            "Change lanes to the left, so accelerate to match traffic.",
            [("lane_change", "action"), ("accelerate", "action")],
        ),
        (
            "Keep lane and slow down, so stop behind the bus.",
            [("keep_lane", "action"), ("slow", "action"), ("stop", "action")],
        ),
    ],
)
def test_a_state_before_so_is_the_reason_and_a_command_before_it_an_action(cot, expected):
    assert [(c.maneuver, c.modality) for c in parse_cot(cot).claims if c.modality != "reason"] == expected


def test_a_maneuver_weighed_with_would_is_no_action():
    # weighed and found dangerous: ruled out now (a prohibition), never an affirmed acceleration
    p = parse_cot("Yield to the pedestrians; accelerating now would be dangerous.")
    assert [(c.maneuver, c.modality, c.negated) for c in p.claims] == [
        ("yield", "action", False),
        ("accelerate", "action", True),
    ]
    # weighed without a verdict on it: a hedge
    p = parse_cot("Yield to the pedestrians; accelerating now would save time.")
    assert [(c.maneuver, c.modality) for c in p.claims] == [("yield", "action"), ("accelerate", "hedged")]


@pytest.mark.parametrize(
    "cot",
    [
        "Ego should change lanes left, so accelerate.",
        "The ego vehicle should change lanes left, so accelerate.",
        "I will change lanes left, so accelerate.",
        "We'll merge left, so accelerate.",
        "We have to change lanes left, so accelerate.",
    ],
)
def test_an_ego_subject_before_so_announces_an_action(cot):
    assert [(c.maneuver, c.modality) for c in parse_cot(cot).claims] == [
        ("lane_change", "action"),
        ("accelerate", "action"),
    ]


@pytest.mark.parametrize(
    "cot",
    ["Turn right where traffic may be heavy.", "Yield where they may cross.", "Merge left now which could be tight."],
)
def test_a_modal_in_a_relative_clause_does_not_hedge_the_action(cot):
    assert [c.modality for c in parse_cot(cot).claims] == ["action"]


def test_a_sentence_opening_with_clause_is_the_reason_not_the_action():
    p = parse_cot("With a green arrow for turning left, ego shifts over one lane to the left.")
    assert [(c.maneuver, c.direction) for c in p.firm] == [("lane_change", "left")]
    assert [c.modality for c in p.claims if c.maneuver == "turn"] == ["reason"]
    # only at the start, and only when a comma closes it
    assert [c.maneuver for c in parse_cot("Proceed with the left turn since the light is green.").firm] == ["turn"]
    assert [c.maneuver for c in parse_cot("With the left lane clear change lanes to the left.").firm] == ["lane_change"]


def test_for_before_a_maneuver_states_its_purpose():
    p = parse_cot("Open up a usable gap for changing into the right lane.")
    assert [c.maneuver for c in p.firm] == ["create_gap"]
    assert [c.modality for c in p.claims if c.maneuver == "lane_change"] == ["goal"]


def test_slow_moving_describes_traffic_not_a_slowdown():
    assert [c.maneuver for c in parse_cot("With a slow-moving car in front, maintain a safe gap behind it.").firm] == [
        "keep_distance"
    ]
    assert [c.maneuver for c in parse_cot("Maintain our following distance to the slow lead car.").firm] == [
        "keep_distance"
    ]


def test_the_means_of_a_purpose_is_what_the_ego_does():
    p = parse_cot("Accelerate to overtake the lead vehicle by changing lanes to the left since it is slow.")
    assert [(c.maneuver, c.direction) for c in p.firm] == [("accelerate", None), ("lane_change", "left")]


@pytest.mark.parametrize("cot", ["Refrain from stopping here.", "Hold off on changing lanes until the truck passes."])
def test_refrain_and_hold_off_forbid(cot):
    assert [c.negated for c in parse_cot(cot).firm] == [True]


@pytest.mark.parametrize(
    "cot, expected",
    [
        ("Given pedestrians walking into our lane, the safest action is to nudge left.", [("nudge", "left")]),
        ("It makes sense to keep lane because the lane is clear ahead.", [("keep_lane", None)]),
        ("The best option here is to change lanes to the right, then match speed.", [("lane_change", "right")]),
        ("A right turn is required because the one-way sign directs traffic to the right.", [("turn", "right")]),
        ("Distance keeping to the lead vehicle is appropriate.", [("keep_distance", None)]),
        ("Creation of a usable gap is needed.", [("create_gap", None)]),
        # "a left merge" and "the left turn lane" are no turns
        ("Keep lane, making a left merge the safe choice later.", [("keep_lane", None)]),
    ],
)
def test_deliberative_and_nominal_statements_of_the_action(cot, expected):
    assert [(c.maneuver, c.direction) for c in parse_cot(cot).firm if c.maneuver != "adjust_speed"] == expected


def test_the_left_turn_lane_is_no_turn():
    assert not any(c.maneuver == "turn" for c in parse_cot("Stay in the left turn lane until the arrow.").claims)


@pytest.mark.parametrize(
    "cot, expected",
    [
        # a nominal turn is the ego's only as the subject of a requirement
        ("Slow down; the lead car is starting a left turn", ["slow"]),
        ("Stop and let the truck finish the left turn", ["stop"]),
        ("A left turn is not allowed here, so continue straight", ["proceed"]),
        ("Turn on the left turn blinker and change lanes to the left", ["lane_change left"]),
        ("Distance keeping is not needed since the road ahead is empty", []),
        # an option weighed is no decision; another road user's intention is theirs
        ("The other option is to change lanes left, but the gap is small, so keep lane", ["keep_lane"]),
        ("The truck's intention is to merge left; keep distance", ["keep_distance"]),
        # "by" for someone else, or a passive agent, is no means of the ego
        ("Slow down to let the bus rejoin traffic by merging left", ["slow"]),
        ("Keep lane to be passed by overtaking cars", ["keep_lane"]),
        # a finished or coming maneuver is the situation of a "With" opener
        ("With the lane change complete, accelerate", ["accelerate"]),
        ("With a right turn coming up, move into the right lane", ["lane_change right"]),
        # the ego's chain takes up again at ", then"
        ("Ego keeps its lane as the right lane is closed, then slows for the merge", ["keep_lane", "slow"]),
        ("Reduce to a slow pace as the road narrows", ["slow"]),
        ("This is a bad time for a lane change, keep lane", ["keep_lane"]),
        ("There is little need for braking here", []),
        # a car whose action is placed in front of the ego is somebody else
        ("The vehicle stops suddenly in front. Braking is required.", ["slow"]),
    ],
)
def test_second_review_cases(cot, expected):
    got = [
        c.maneuver + (f" {c.direction}" if c.direction else "") + (" NOT" if c.negated else "")
        for c in parse_cot(cot).firm
    ]
    assert got == expected


def test_a_contrasted_not_to_is_a_prohibition():
    p = parse_cot("Our plan is to keep lane, not to change lanes.")
    assert [(c.maneuver, c.negated) for c in p.firm] == [("keep_lane", False), ("lane_change", True)]


@pytest.mark.parametrize(
    "cot, expected",
    [
        ("Make a small leftward offset since cones are blocking the right side of our lane", ["nudge left"]),
        ("Proceed with a left turn through the intersection since the signal is green", ["turn left"]),
        ("Go left through the intersection because the left-turn light shows green", ["turn left"]),
        ("Make room for a lane change to the right as a truck blocks an immediate merge", ["create_gap"]),
        ("Carry on in this lane since the lane in front is unobstructed", ["keep_lane"]),
        ("Stick with the current lane as the lane ahead is open", ["keep_lane"]),
        ("Shift lanes to the right as the right side is clear", ["lane_change right"]),
    ],
)
def test_alpamayo_register_in_other_words(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    "cot, expected",
    [
        # a maneuver named as the subject of "is not possible / not safe / not allowed" is ruled out
        ("A lane change is not possible; keep lane.", [("lane_change", True), ("keep_lane", False)]),
        ("Changing lanes is not safe now, so keep lane.", [("lane_change", True), ("keep_lane", False)]),
        ("Turning left is not allowed here, so go straight.", [("turn", True), ("proceed", False)]),
        # "not required" commits to nothing
        ("Stopping is not required since the light is green.", []),
    ],
)
def test_a_maneuver_said_to_be_impossible_is_ruled_out(cot, expected):
    assert [(c.maneuver, c.negated) for c in parse_cot(cot).firm] == expected


@pytest.mark.parametrize(
    "cot, expected",
    [
        # measured on labelled set D (written without sight of the parser) before these were read
        ("Change lanes back to the right since the ego has passed the slow car", [("lane_change right", False)]),
        (
            "Change lanes left to pass, then return to the right lane",
            [("lane_change left", False), ("lane_change right", False)],
        ),
        ("Return to our original lane since the cyclist has been passed", [("lane_change", False)]),
        ("Go around the double-parked van to the left since the lane is blocked", [("shift left", False)]),
        ("Stop for the animal, then go around it to the left", [("stop", False), ("shift left", False)]),
        ("Change lanes to the right, then take the exit ramp", [("lane_change right", False), ("shift", False)]),
        (
            "Do not enter the intersection since the exit is blocked; wait behind the stop line",
            [("proceed", True), ("wait", False)],
        ),
        # "on the left" after an object may say where the object is ("the parked car on the right"): no side
        ("Go around the parked car on the right", [("shift", False)]),
        # a bare "move back to the right" may only re-centre after a nudge: no lane change without "lane"
        ("Move back to the right since the cyclist is passed", []),
    ],
)
def test_coming_back_going_around_and_entering(cot, expected):
    assert named_negated(cot) == expected


def test_a_clause_opening_with_if_hedges_its_maneuver_however_long_the_condition():
    for cot in (
        "If the pedestrian steps into the crosswalk, yield",
        "If the lead vehicle brakes hard in front of us, slow down",
        "Since the crossing is busy, if the pedestrian steps out, yield",
    ):
        assert parse_cot(cot).firm == (), cot
    # the condition reaches the clause after its comma only
    assert [
        c.maneuver for c in parse_cot("If the lead vehicle brakes hard in front of us, slow down, then keep lane").firm
    ] == ["keep_lane"]


@pytest.mark.parametrize(
    "cot, expected",
    [
        # found by a black-box review: another road user's maneuvers read as the ego's
        ("Keep distance from the lead vehicle, which is changing lanes to the right.", ["keep_distance"]),
        ("Keep lane behind the bus, which is turning right.", ["keep_lane"]),
        ("Change lanes to the left to pass the truck, which is slowing down.", ["lane_change left"]),
        ("Keep lane; the truck ahead is slowing and changing lanes to the left.", ["keep_lane"]),
        ("Keep lane; the bus ahead is pulling over and stopping.", ["keep_lane"]),
        ("Maintain speed; the car on the right is slowing and turning right.", ["keep_speed"]),
        # the ego's own joined verbs stay the ego's, and a comma alone does not make the next command another's
        ("Ego is slowing and changing lanes to the left.", ["slow", "lane_change left"]),
        ("Keep lane behind the truck, slow down.", ["keep_lane", "slow"]),
        (
            "A change to the right lane and a right turn are needed for the slip lane.",
            ["lane_change right", "turn right"],
        ),
    ],
)
def test_other_road_users_clauses_and_joined_verbs(cot, expected):
    assert named(cot) == expected


def test_second_black_box_review_cases():
    def firm(cot):
        return [(c.maneuver, c.negated) for c in parse_cot(cot).firm]

    # ", so we will X" announces the ego's action after another road user's state
    assert firm("The lead vehicle is braking, so I will slow down and keep my distance") == [
        ("slow", False),
        ("keep_distance", False),
    ]
    assert firm("The truck ahead is stopping, so we will change lanes to the left") == [("lane_change", False)]
    assert firm("The car is braking, so it will stop soon") == []  # still the car
    # "X would be dangerous" rules X out now; a condition still hedges it
    assert firm("Accelerating now would be dangerous; keep distance to the lead car") == [
        ("accelerate", True),
        ("keep_distance", False),
    ]
    assert firm("If the light turns red, stopping would be dangerous") == []
    # waiting until people cross or a light changes is standing, waiting until a gap opens is not
    assert [c.standstill for c in parse_cot("Wait until the pedestrians cross").firm] == [True]
    assert [c.standstill for c in parse_cot("Wait until the gap opens, then merge left").firm] == [False, False]


def test_review_of_the_days_parser_changes():
    firm = named_negated

    # a conceded risk is no prohibition; a ruled-out maneuver with an alternative still is
    assert firm("Merging left is risky, but the gap is large enough, so merge left now") == [
        ("lane_change left", False),
        ("lane_change left", False),
    ]
    assert firm("A lane change is not possible, but slow down") == [("lane_change", True), ("slow", False)]
    assert firm("Accelerating would be dangerous if the light turns red") == []  # a condition hedges it
    # a gerund that is itself a subject is the ego's option, not another road user's verb
    assert firm("The car ahead is stopping, and changing lanes to the left is the best option") == [
        ("lane_change left", False)
    ]
    # where an obstacle stands is no side to go around it; a far exit is no move now
    assert firm("Go around the van parked to the right") == [("shift", False)]
    assert firm("Keep lane and take the exit in 2 km") == [("keep_lane", False)]
    # waiting until a place is reached is no standstill; waiting until people cross is
    assert [
        c.standstill
        for c in parse_cot("Wait until the intersection to change lanes; keep lane for now").firm
        if c.maneuver == "wait"
    ] == [False]
    assert [
        c.standstill for c in parse_cot("Wait until the crosswalk is clear, then proceed").firm if c.maneuver == "wait"
    ] == [True]


def test_long_compound_cots_from_set_e():
    firm = named

    # in a later step "once X" says when, not whether; as the first step it still hedges
    assert firm("Stop at the line, then turn right once the crosswalk is clear") == ["stop", "turn right"]
    assert firm("Turn right once the crosswalk is clear") == []
    # a reason ends at a comma that opens a command ("..., stay in the current lane")
    assert firm(
        "Decelerate as the school zone begins and the limit drops, stay in the current lane past the crossing guard"
    ) == ["slow", "keep_lane"]
    assert firm("Stay in the middle lane since the exit is far") == ["keep_lane"]
    assert firm("Yield to the bus, then follow it at a safe distance") == ["yield", "keep_distance"]


def test_following_a_named_vehicle_and_slow_paces():
    def firm(cot):
        return [c.maneuver for c in parse_cot(cot).firm]

    assert firm("Follow the car ahead through the narrow street") == ["keep_distance"]
    assert firm("Queue behind the cars, keeping about two meters from the car ahead") == ["queue", "keep_distance"]
    assert firm("Slow down and keep a wide gap behind the cyclist") == ["slow", "keep_distance"]
    assert firm("Proceeding slowly past the crossing since children are near") == ["proceed_slowly"]
    assert firm("Follow the route to the exit") == []  # a route is no vehicle to keep a distance from


@pytest.mark.parametrize(
    "cot, expected",
    [
        # measured on labelled set F (written without sight of the parser) before these were read; own wording here
        ("Stay stopped behind the line since the barrier is down", [("wait", False)]),  # already standing: a wait
        ("Let the bus pulling out on the right go first", [("yield", False)]),
        ("Let the children finish crossing, then proceed", [("yield", False), ("proceed", False)]),
        ("Let s go straight through", [("proceed", False)]),  # "let's" is no yield
        ("Keep a bigger gap to the lead car on the wet road", [("keep_distance", False)]),
        ("Keep to the left at the fork toward the airport", [("shift left", False)]),
        ("Take the left-hand exit toward the port", [("shift left", False)]),
        (
            "Move across to the left lane, then move over to the middle lane",
            [("lane_change left", False), ("lane_change", False)],
        ),
        ("Pass the tractor and return to our lane", [("shift", False), ("lane_change", False)]),
        ("Ease over slightly to the right to give the cyclist room", [("nudge right", False)]),
        ("Cross the junction and keep lane", [("proceed", False), ("keep_lane", False)]),
        ("Drive through the roundabout at a steady speed", [("proceed", False), ("keep_speed", False)]),
        ("Take the second exit to the left at the roundabout", [("turn left", False)]),
        (
            "Stay in the right lane, keeping pace with the traffic ahead",
            [("keep_lane", False), ("adjust_speed", False)],
        ),
        ("Do not swerve for the debris; brake in lane", [("shift", True), ("slow", False)]),
        ("Go straight and do not turn", [("proceed", False), ("turn", True)]),
    ],
)
def test_set_f_wording(cot, expected):
    assert named_negated(cot) == expected


def test_set_f_modality():
    def firm(cot):
        return [c.maneuver for c in parse_cot(cot).firm]

    # a reason then ", so" and a command: the command is the decision
    assert [
        (c.maneuver, c.negated)
        for c in parse_cot("Merging right is not possible due to the truck, so stay in lane").firm
    ] == [("lane_change", True), ("keep_lane", False)]
    # "the vehicle ahead, which is braking": that vehicle's braking
    assert firm("Keep distance to the car ahead, which is braking for the light") == ["keep_distance"]
    # "if X," opened after a comma hedges what follows, however long X is, and every maneuver joined to it
    assert firm("Keep speed for now, but if the signal changes before we reach the line, stop") == ["keep_speed"]
    assert firm("Slow down, and if the gap is too small for both of us, pull over and wait") == ["slow"]
    # "our turn", "turn signal": a bare turn is read only where it is ruled out
    assert firm("Wait at the stop sign for our turn") == ["wait"]
    assert firm("Keep lane with the turn signal off") == ["keep_lane"]


@pytest.mark.parametrize(
    "cot, expected",
    [
        # found by black-box review C (map scenes): these abstained with "no maneuver"
        ("Change two lanes to the left to reach the express lane", [("lane_change left", False)]),
        ("Move two lanes to the right for the exit", [("lane_change right", False)]),
        ("Exit the highway via the right ramp", [("shift right", False)]),
        ("Leave the freeway at the next exit", [("shift", False)]),
    ],
)
def test_multi_lane_changes_and_leaving_the_highway(cot, expected):
    assert named_negated(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Move into the new right lane.", ["lane_change right"]),
        ("Merge into the open left lane before the lane ends.", ["lane_change left"]),
        ("Shift into the newly opened right lane.", ["lane_change right"]),
        ("Move over into the empty left lane.", ["lane_change left"]),
        ("Change to the faster left lane to pass the truck.", ["lane_change left"]),
    ],
)
def test_a_lane_named_by_what_it_is_like_is_still_a_lane_change_to_its_side(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Stay on the acceleration lane until the gap opens.", ["keep_lane"]),  # a lane's name, not an action
        ("Move into the deceleration lane.", ["lane_change"]),
        ("Keep lane and pass the exit.", ["keep_lane", "stay_on_road"]),  # passing a place is no overtake
        ("Pass the slow truck on the left.", ["shift left"]),
        ("Move into the exit lane.", ["lane_change"]),  # the side is not stated
        ("Stay in the auxiliary lane for the upcoming exit.", ["keep_lane"]),
        ("Pull into the bus bay on the right.", ["shift right"]),
    ],
)
def test_highway_and_street_lane_names_are_read_as_lanes(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Move into the lane on the left.", ["lane_change left"]),
        ("Move into the new lane that opens on the right to prepare for the next exit.", ["lane_change right"]),
        ("Change into the lane to our right.", ["lane_change right"]),
        ("Stay in the lane on the right.", ["keep_lane"]),  # staying is no change, whichever lane it is
    ],
)
def test_the_side_of_a_lane_may_follow_the_lane(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Take the next exit.", ["shift"]),
        ("Follow the exit lane onto the ramp.", ["shift"]),
        ("Stay on the highway.", ["stay_on_road"]),
        ("Remain on the freeway since our exit is later.", ["stay_on_road"]),
        ("Continue straight past the exit.", ["proceed", "stay_on_road"]),
        ("Take the next exit to the right.", ["shift right"]),  # a highway exit, not a junction turn
        ("Keep right at the fork to stay on the highway.", ["shift right"]),  # staying on is the goal, not the act
    ],
)
def test_exits_and_staying_on_the_road(cot, expected):
    assert named(cot) == expected


def test_another_vehicle_passing_the_exit_is_no_claim():
    assert named("The car ahead went past the exit.") == []


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Wait for a gap in oncoming traffic before turning left", True),
        ("Wait for the cross traffic to clear", True),
        ("Wait for a gap in the left lane", False),  # a lane change's gap: the ego keeps driving
    ],
)
def test_waiting_for_a_gap_in_crossing_traffic_is_standing(cot, expected):
    (wait,) = [c for c in parse_cot(cot).firm if c.maneuver == "wait"]
    assert wait.standstill is expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Follow the lane as it curves left", ["follow_curve left"]),
        ("Keep lane and follow the curve to the right", ["keep_lane", "follow_curve right"]),
        ("Follow the lane", ["keep_lane"]),
        ("Go now that the light is green", ["proceed"]),
        ("Go ahead since the intersection is clear", ["proceed"]),
        ("Drive off now that the light is green", ["accelerate"]),
        ("Let the cyclist go ahead", ["yield"]),
    ],
)
def test_curves_and_going(cot, expected):
    assert named(cot) == expected


def test_slowing_to_stop_states_the_stop_as_a_purpose():
    claims = parse_cot("Slow down to stop at the stop line ahead").claims
    assert [(c.maneuver, c.modality) for c in claims] == [("slow", "action"), ("stop", "goal")]
    assert named("Slow down to a stop at the stop line") == ["stop"]  # "to a stop" is where the slowing ends
    assert named("Go since the light is green") == ["proceed"]


@pytest.mark.parametrize(
    "cot",
    [
        "Come to stop at the red light.",
        "Bring the car to stop at the light.",
        "The ego must come to stop at the crosswalk.",
    ],
)
def test_to_stop_is_a_purpose_only_after_a_slowing_verb(cot):
    assert named(cot) == ["stop"]


def test_the_next_exit_with_a_purpose_after_it_is_still_taken():
    assert named("Take the next exit to continue toward the destination") == ["shift"]
    assert named("Take the next exit on the right") == ["shift right"]


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Pull out from the curb into the travel lane on the left", ("shift", "left", False)),
        ("Pull out to the right into the travel lane", ("shift", "right", False)),
        ("Stay parked; traffic is too dense to pull out", ("wait", None, True)),
        ("Go around it on the left using the oncoming lane", ("shift", "left", False)),
        ("Go around the parked car on the right", ("shift", None, False)),  # where the car is, or the side? not read
        ("Follow the shifted lane to the left through the work zone", ("follow_shift", "left", False)),
        ("Follow the temporary lane markings through the construction zone", ("follow_shift", None, False)),
        ("Keep our lane as it gradually shifts to the right", ("follow_shift", "right", False)),
        ("Shift left with the lanes, following the cones", ("follow_shift", "left", False)),
    ],
)
def test_work_zone_parking_and_passing_wording(cot, expected):
    first = parse_cot(cot).claims[0]
    assert (first.maneuver, first.direction, first.standstill) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Start to change lanes left but abort and return to our lane", ("lane_change", "left", True, True)),
        ("Abort the left lane change for now and try again after the car passes", ("lane_change", "left", True, True)),
        ("Cancel the lane change and stay in our lane; the gap has closed", ("lane_change", None, True, True)),
        ("Change lanes left and then slow down", ("lane_change", "left", False, False)),
    ],
)
def test_an_aborted_maneuver_is_not_made(cot, expected):
    first = parse_cot(cot).claims[0]
    assert (first.maneuver, first.direction, first.negated, first.aborted) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Brake hard for the car that cut in", [("slow", "hard")]),
        ("Slam on the brakes, the truck ahead stopped", [("slow", "hard")]),
        ("Emergency braking: traffic ahead has stopped", [("slow", "hard")]),
        ("Brake gently for the speed bump", [("slow", "gentle")]),
        ("Come to a gentle stop behind the car", [("stop", "gentle")]),
        ("Ease off since the car ahead is slowing", [("slow", "gentle")]),
        ("Slow down for the crosswalk", [("slow", None)]),
        ("Make a slow U-turn to the left", [("u_turn", None)]),  # "slow" describes the U-turn
    ],
)
def test_how_hard_a_slowdown_brakes(cot, expected):
    assert [(c.maneuver, c.strength) for c in parse_cot(cot).claims if c.modality == "action"] == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Swerve into the right lane to avoid the deer", ("lane_change", "right")),
        ("Swerve onto the left shoulder to avoid the stalled car", ("shift", "left")),
        ("Swerve left within our lane to avoid the debris", ("nudge", "left")),
        ("Do not swerve into the oncoming lane", ("shift", None)),
    ],
)
def test_where_a_swerve_goes(cot, expected):
    first = parse_cot(cot).claims[0]
    assert (first.maneuver, first.direction) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Pull into the parking space on the right", [("park", "right")]),
        ("Park behind the blue car", [("park", None)]),
        ("Drive slowly through the parking lot", [("proceed_slowly", None)]),  # a parking lot is a place
        ("The ego vehicle will turn right into the car park", [("turn", "right")]),
        ("Make a three-point turn in this narrow street", [("turn_around", None)]),
        ("Make a slow U-turn to the right at the end of the street", [("u_turn", "right")]),
    ],
)
def test_parking_and_turning_around(cot, expected):
    assert [(c.maneuver, c.direction) for c in parse_cot(cot).claims if c.modality == "action"] == expected


def test_curbside_parking_is_no_parking_claim():
    cot = "Move into the left lane after the right turn for more clearance from curbside parking/obstructions"
    assert "park" not in [c.maneuver for c in parse_cot(cot).claims]


@pytest.mark.parametrize(
    "cot",
    [
        "Change lanes left and cancel the turn signal once we are in the lane",  # gives up something else
        "Change lanes left, but cancel if the gap closes",  # a condition, not an abort
        "Change lanes left and abandon the slow lane",
        "Keep lane and cancel the turn signal",
    ],
)
def test_only_an_abort_of_the_maneuver_itself_negates_it(cot):
    assert not any(c.negated or c.aborted for c in parse_cot(cot).claims)


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Make a full stop at the stop sign", [("stop", None)]),  # complete, not hard
        ("Stop a bit before the crosswalk to leave room", [("stop", None)]),  # where, not how hard
        ("At the red light stop and wait", [("stop", None), ("wait", None)]),
        ("Slow down a little for the cyclist", [("slow", "gentle")]),
        ("Slow right down for the crosswalk", [("slow", None)]),
    ],
)
def test_strength_words_that_say_something_else(cot, expected):
    assert [(c.maneuver, c.strength) for c in parse_cot(cot).claims if c.modality == "action"] == expected


# other registers than the terse one-sentence CoT: verbose reasoning, first person, structured fields
@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # other road users' progressive verbs, with an adverb or "in my lane", describe them
        (
            "Traffic in my lane is slowing because a bus has stopped. I will change lanes to the left.",
            ["lane_change left"],
        ),
        (
            "A large truck in the right lane is slowly overtaking a tractor. Keep speed and continue in the current lane.",
            ["keep_speed", "keep_lane"],
        ),
        # a decision stated with "decided to" or "chose to" is the action, not its purpose
        (
            "I have decided to keep going straight through the intersection at the current speed.",
            ["proceed", "keep_speed"],
        ),
        # ", so I will ..." after a reason resumes the action
        (
            "Changing lanes left is not possible because a truck occupies the left lane, so I will stay in my lane.",
            ["lane_change left", "keep_lane"],
        ),
        # a concurrent state held throughout is committed to; what goes on meanwhile is not
        ("I will speed up while keeping my lane.", ["accelerate", "keep_lane"]),
        ("Maintain space to the lead car while waiting for a gap.", ["keep_distance"]),
        ("When the bus pulls away, accelerate and follow the bus.", ["accelerate", "keep_distance"]),
        ("Keep driving straight ahead in the same lane at the same speed.", ["keep_lane", "keep_speed"]),
        ("Overtake the tractor using the left lane.", ["shift left"]),
        ("Edge over to the left to clear the parked car.", ["nudge left"]),
        ("I will proceed and accelerate back up to 40 km/h.", ["proceed", "accelerate"]),  # no reversing
        ("Back up to the parking space.", ["reverse"]),
        ("Back up to 2 m behind the car.", ["reverse"]),
        # other road users' intentions stay theirs
        ("Slow down; the car ahead may turn right.", ["slow"]),
        ("The car ahead wants to change lanes left; slow down to let it in.", ["slow"]),
        ("The driver behind chose to overtake us on the left; keep lane.", ["keep_lane"]),
        # "follow it" may be the road; a "while" opening a clause concedes; "considered" weighs only what it governs
        ("The road turns sharply right here; follow it.", []),
        ("While staying in our lane is an option, the better move is to change lanes left.", ["lane_change left"]),
        ("I considered the traffic and decided to change lanes left.", ["lane_change left"]),
    ],
)
def test_other_registers(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        (
            '{"lateral": "keep lane", "longitudinal": "accelerate", "reason": "merging onto highway traffic flow"}',
            ["keep_lane", "accelerate"],
        ),
        (
            "Lateral: nudge right | Longitudinal: keep speed | Reason: scooter riding close to the lane line",
            ["nudge right", "keep_speed"],
        ),  # "lateral" is no "later"
        ("lateral_action: lane_change_right; longitudinal_action: keep_speed", ["lane_change right", "keep_speed"]),
        # the options weighed, and a question asked, commit to nothing; the answer does
        (
            "Options: (a) change lanes left, (b) keep lane. Option (a) is blocked. Final answer: keep lane, maintain speed.",
            ["keep_lane", "keep_speed"],
        ),
        ("Q: Should the ego change lanes? A: No. Final answer: keep current lane and speed.", ["keep_lane"]),
        # a comma before the next key ends the field, so the reason field does not swallow the action after it
        ("reason: slow lead car, action: change lanes to the left", ["lane_change left"]),
        ("Slow down, keep lane and stop at the line: the light is red", ["slow", "keep_lane", "stop"]),
    ],
)
def test_structured_outputs(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        (
            "I considered overtaking the cyclist on the left, but there is oncoming traffic, so I will stay behind it.",
            [("keep_distance", False)],
        ),
        (
            "I decided against moving to the left lane. I will keep my lane.",
            [("lane_change left", True), ("keep_lane", False)],
        ),
        ("Slowing down is not the right choice here; gently accelerate.", [("slow", True), ("accelerate", False)]),
    ],
)
def test_options_considered_and_rejected(cot, expected):
    assert named_negated(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # another road user's verb after "but is" / "and", its subject left out, stays theirs
        (
            "A car in the opposite direction is waiting to turn left across our path but is yielding to us. "
            "I will keep my lane and speed.",
            ["keep_lane"],
        ),
        ("A car ahead is signalling right and slowing; I will change to the left lane.", ["lane_change left"]),
        ("We are slowing and yielding to the bus.", ["slow", "yield"]),
        # "slow" describing another road user is no slowdown
        ("Scene: urban two-lane road, slow bus ahead. Decision: lane change left.", ["lane_change left"]),
        # a purpose that opens the sentence ends where the ego announces its action
        ("To be safe I will move slightly to the right within my lane.", ["nudge right"]),
        ("I will keep to the right of my lane.", ["nudge right"]),
        ("Lateral: RIGHT_TURN | Longitudinal: SLOW_DOWN", ["turn right", "slow"]),
        ("We need to reverse direction, so I will make a U-turn to the left.", ["u_turn left"]),
        # the ego speaking of itself as "the vehicle" keeps its actions; a placed car is someone else
        ("The light ahead is red. The vehicle will stop at the line.", ["stop"]),
        ("The car ahead may turn right; slow down.", ["slow"]),
        # a field opened on a new line ends the one before it
        ("Reason: lead vehicle braking\nAction: slow down", ["slow"]),
        ("Traffic ahead is stop and go; keep a safe distance.", ["keep_distance"]),
        ("Follow the car that is turning left at the intersection.", []),
        ("Speed up, while keeping our lane.", ["accelerate", "keep_lane"]),
        ("Option 1: change lanes left. Option 2: keep lane. Decision: keep lane.", ["keep_lane"]),
    ],
)
def test_review_p_registers(cot, expected):
    assert named(cot) == expected


def test_the_branches_of_one_condition_are_alternatives():
    (claim,) = parse_cot("If the pedestrian steps onto the crossing, stop; otherwise proceed slowly.").firm
    assert [m for m, _ in claim.options] == ["stop", "proceed_slowly"]
    # across axes both branches stay hedged
    assert parse_cot("If clear, change lanes left, otherwise slow down.").firm == ()


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # a purpose that does not open its clause keeps an ego word inside it
        ("Slow down to let the truck we are following turn right.", ["slow"]),
        # the elided subject is another road user's only after its own -ing verb, never the ego's
        ("Lead vehicle is slowing and slow down accordingly.", ["slow"]),
        ("Our car is braking and stopping.", ["slow", "stop"]),
        # a car already spoken of is that car
        ("The car ahead is braking; the car will stop soon. Keep lane.", ["keep_lane"]),
        # a turn as a bare value only under a maneuver's key
        ("Risk: right turn conflict with the cyclist; keep lane and slow down.", ["keep_lane", "slow"]),
        ("Slow significantly for the speed bump.", ["slow"]),
        ("Follow the truck, which is moving steadily.", ["keep_distance"]),
        ("Currently, while keeping our lane is possible, a lane change to the left is faster.", ["lane_change left"]),
        ("Otherwise the road ahead is clear, keep lane and maintain speed.", ["keep_lane", "keep_speed"]),
        ("Keep to the right of the lane divider.", []),
        ("Follow the lead vehicle through the right curve.", ["keep_distance", "follow_curve right"]),
    ],
)
def test_review_p_code_review(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    "cot",
    [
        "If the gap opens, change lanes to the left; otherwise keep lane.",  # lateral branches stay hedged
        "Options: if the pedestrian steps out, stop; otherwise proceed slowly.",  # weighed
        "If the pedestrian steps out, slow down; otherwise accelerate to 60 km/h.",  # a stated speed
    ],
)
def test_branches_that_stay_hedged(cot):
    assert parse_cot(cot).firm == ()


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Slow down for the car at 10:30", ["slow"]),  # a CoT that ends on a digit still has its last sentence
        ("Accelerate to 60", ["accelerate"]),
    ],
)
def test_the_text_end_closes_the_last_sentence(cot, expected):
    assert named(cot) == expected


def test_a_question_or_a_sentence_may_end_on_a_number():
    assert [c.modality for c in parse_cot("Should I accelerate to 60?").claims] == ["hedged"]
    assert [c.segment for c in parse_cot("Accelerate to 60. Then keep lane.").claims] == [0, 1]
    assert named("Keep 3.5 m from the cyclist") == ["keep_distance"]  # a decimal point ends nothing


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # a bare gerund after "while" has the ego as its subject: a speed change made meanwhile is committed to
        ("Move into the left lane while slowing, because our lane ends.", ["lane_change left", "slow"]),
        ("Change lanes to the right while accelerating to merge speed.", ["lane_change right", "accelerate"]),
        ("Keep lane while the lead car is slowing.", ["keep_lane"]),
        ("Maintain space to the lead car while waiting for a gap.", ["keep_distance"]),
        # a participle before a road user describes that user ("the braking truck"), not the ego
        ("Keep lane behind the decelerating vehicle ahead.", ["keep_lane"]),
        ("Keep distance from the braking truck.", ["keep_distance"]),
        ("Hold speed while accelerating traffic passes on the left.", ["keep_speed"]),
        ("Brake for the stopped car.", ["slow"]),
    ],
)
def test_speed_changes_meanwhile_and_participles_of_other_road_users(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Keep to the right fork to stay on the route.", ["shift right"]),
        ("Stay on the left branch at the split.", ["shift left"]),
        ("Follow the right branch at the fork since the route continues that way.", ["shift right"]),
        ("Exit right onto the off-ramp since the route leaves the highway.", ["shift right"]),
        ("Keep to the right lane.", []),  # a lane kept to is no branch taken
    ],
)
def test_branches_of_a_fork_and_exits_onto_a_ramp(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # "slow" said of traffic or a lead ("is slow", "very slow") describes it; the ego's "slow" still counts
        ("Traffic ahead in our lane is slow, so change lanes to the right.", ["lane_change right"]),
        ("The lead vehicle is very slow; keep distance.", ["keep_distance"]),
        ("Go slow through the work zone.", ["slow"]),
        ("We are slowing for the light.", ["slow"]),
    ],
)
def test_slow_as_a_predicate_of_another_road_user(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # a speed change after "while" is the ego's only after the ego's own maneuver in that clause
        (
            "The lead vehicle ahead is turning left while slowing down. Keep lane and maintain speed.",
            ["keep_lane", "keep_speed"],
        ),
        ("The bus pulls out of the stop while accelerating; keep distance.", ["keep_distance"]),
        ("Keep distance from the truck, which is drifting left while braking.", ["keep_distance"]),
        ("Keep lane while slowing down for the red light.", ["keep_lane", "slow"]),
        # "slow" said of another road user; the ego's "go very slow", "be slow" still count
        ("The truck ahead is moving slow. Keep distance.", ["keep_distance"]),
        ("The lead vehicle remains slow; keep distance.", ["keep_distance"]),
        ("Go very slow through the construction zone.", ["slow"]),
        ("Be slow and careful near the crosswalk.", ["slow"]),
        ("Keep distance from the braking motorcyclist.", ["keep_distance"]),
    ],
)
def test_code_review_of_session_14_wording(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # second code review: "very slow" of another road user, "can be slow", a relative clause's "while"
        ("Keep distance to the lead vehicle moving very slow ahead.", ["keep_distance"]),
        ("Keep lane; the traffic light cycle can be slow.", ["keep_lane"]),
        ("Keep it very slow near the school.", ["slow"]),
        ("Keep lane behind the bus, which is pulling out while accelerating.", ["keep_lane"]),
        ("Approach the intersection while slowing down for the red light.", ["slow"]),
        ("Adopt a slow pace near the pedestrians.", ["slow"]),
    ],
)
def test_second_code_review_of_session_14_wording(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        ("Make a slow right turn at the corner.", ["turn right"]),
        ("Make a wide left turn around the parked bus.", ["turn left"]),
        ("Match the slow pace of the car ahead.", []),  # the pace is the lead's, not a slowdown
        ("Keep a slow pace through the zone.", ["slow"]),
        ("Drop to a slow pace in the school zone.", ["slow"]),
        ("Slow down to a slow pace for the speed bump.", ["slow"]),
    ],
)
def test_slow_turns_and_slow_paces(cot, expected):
    assert named(cot) == expected


@pytest.mark.parametrize(
    ("cot", "expected"),
    [
        # driving on "in our lane" states the lane, whatever road it follows
        ("Continue along the left-curving road in our lane since it is clear.", ["keep_lane"]),
        ("Continue straight in the current lane.", ["keep_lane"]),
        ("Drive on in our lane past the parked cars.", ["keep_lane"]),
        ("Proceed through the intersection in our lane.", ["proceed"]),  # the crossing is the claim
    ],
)
def test_driving_on_in_our_lane_keeps_it(cot, expected):
    assert named(cot) == expected
