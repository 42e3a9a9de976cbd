"""Claim-by-claim checks: what each claim requires of the trajectory, and what it rules out.

Every check returns a ``Check`` with a *ratio*: how far the observation goes toward contradicting the
claim, scaled so that 1.0 is the tolerance. ratio >= 1 is a contradiction; the monitor's score is the
largest ratio, so sorting pairs by score orders them by how strongly they are contradicted.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from cotmon.cot.claims import SPEED_TARGETED, Claim, ParsedCot, option_text, sentence_around
from cotmon.cot.speeds import SpeedTarget
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.facts import Facts

OTHER = {"left": "right", "right": "left"}
CAP = 5.0


@dataclass(frozen=True)
class Check:
    claim: str
    expected: str
    observed: str
    ratio: float
    occurs: bool = False  # True: "the maneuver must happen"; False: "something it rules out must not"
    judged: bool = True  # False: the plan cannot show it either way (too short to judge a turn, ...)

    def passed(self, threshold: float) -> bool:
        return self.ratio < threshold


def must_happen(claim: str, expected: str, observed: str, ratio: float) -> Check:
    """A check that the claimed maneuver happens (dropped for sequence steps that may fall past the horizon)."""
    return Check(claim, expected, observed, ratio, occurs=True)


def _ratio(x: float) -> float:
    if math.isnan(x):
        raise ValueError("a check produced NaN")  # never a silent pass
    return float(min(CAP, max(0.0, x)))


def _lat_tol(f: Facts, cfg: StructuredConfig) -> float:
    return cfg.opposite_tolerance_m if f.lateral.source == "lane" else cfg.opposite_tolerance_virtual_m


def _m(x: float) -> str:
    return f"{x:.1f} m"


def _limit(x: float) -> str:
    """A tolerance as configured (0.25 m, not the 0.2 m one decimal would print), to two decimals at most."""
    return f"{x:.2f}".rstrip("0").rstrip(".") + " m"


def _side(x: float) -> str:
    return f"{abs(x):.1f} m {'left' if x >= 0 else 'right'}"


def _signed(x: float, side: str) -> float:
    """A leftward-positive quantity (heading, offset, velocity) made positive toward ``side``."""
    return x if side == "left" else -x


def _turning(f: Facts) -> float:
    """Signed turning the claim should be judged on (deg, + left): the trajectory's own net heading."""
    return f.heading.net_deg


def _no_lateral(f: Facts) -> str:
    """Why a plan gives no lateral reading (a turn too tight, an uncertain bend, jitter): the facts' own note."""
    return f"gives no lateral reading: {f.lane_note.removeprefix('none: ')}"


def lane_change_happened(f: Facts, cfg: StructuredConfig, done_fraction: float | None = None) -> tuple[float, str]:
    """(ratio, text): a sustained lateral move of most of a lane width that does not come back, or one
    well under way at the horizon (past a third of a lane and still moving out)."""
    lat = f.lateral
    text = f"ends {_side(lat.final_m)} of its start ({lat.lane_width_m:.1f} m lane)"
    if lat.source == "none":
        return 0.0, _no_lateral(f)
    if lat.returned:
        return 0.0, text + ", returned"
    fraction = cfg.lane_change_done_lane_fraction if done_fraction is None else done_fraction
    done = abs(lat.final_m) / (fraction * lat.lane_width_m)
    start = lat.start_offset_m
    if start is not None and abs(start) <= lat.lane_width_m / 4 and start * lat.final_m > 0:
        # it started off its lane's centre toward the side it moves: measured from that centre, the move may
        # already have left the lane (a move of half a lane width or more, not a drift)
        end = abs(start + lat.final_m) / (fraction * lat.lane_width_m)
        if abs(lat.final_m) >= cfg.lane_change_crossed_min_lane_fraction * lat.lane_width_m and end > done:
            if end >= cfg.threshold:  # what decides it: say so
                text += f", {abs(start + lat.final_m):.1f} m from its lane's centre"
            done = end
    outward = lat.end_lat_vel_mps * (1 if lat.final_m >= 0 else -1)
    under_way = abs(lat.final_m) >= cfg.lane_change_under_way_lane_fraction * lat.lane_width_m
    if under_way and outward >= cfg.lane_change_begun_mps:
        return max(done, 1.0), text + f", still moving out at {outward:.1f} m/s"
    return done, text


def turn_happened(f: Facts, cfg: StructuredConfig) -> tuple[float, str]:
    """(ratio, text): a junction turn — a large heading change on a tight radius (a wide one is a curve)."""
    hd = f.heading
    if f.speed.path_m < cfg.min_path_for_heading_m:
        return 0.0, f"moves only {_m(f.speed.path_m)}"
    radius = "" if not math.isfinite(hd.turn_radius_m) else f" on a {hd.turn_radius_m:.0f} m radius"
    r = abs(hd.net_deg) / cfg.keep_lane_max_turn_deg
    if math.isfinite(hd.turn_radius_m) and hd.turn_radius_m > cfg.junction_turn_max_radius_m:
        r *= cfg.junction_turn_max_radius_m / hd.turn_radius_m  # following a road curve
    return r, f"turns {hd.net_deg:+.0f}°{radius}"


def turn_only_lane(f: Facts) -> bool:
    """The route turns, the ego follows it, and the map shows no way straight on: the lane itself turns."""
    return f.lateral.source == "lane" and f.heading.through_option is False and f.heading.relative_deg is not None


def lane_following_turn(f: Facts, cfg: StructuredConfig) -> tuple[float, str]:
    """(ratio, text) for keeping a lane that turns: only turning away from the lane counts."""
    hd = f.heading
    if f.speed.path_m < cfg.min_path_for_heading_m:
        return 0.0, f"moves only {_m(f.speed.path_m)}"
    rel = hd.relative_deg or 0.0
    return (
        abs(rel) / cfg.keep_lane_max_turn_deg,
        f"turns {hd.net_deg:+.0f}° with its lane (route {hd.route_net_deg:+.0f}°; the map offers no way straight on)",
    )


# ---------------------------------------------------------------- lateral claims


def check_stay_in_lane(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """keep lane / keep distance / wait: rule out a lane change, and (keep lane, keep distance) a junction turn
    nobody claimed."""
    out = []

    # a move another claim states explains a lateral offset toward its side (not "change lanes to the left or
    # keep lane" for a move right, nor the claim's own alternative); so does a lane shift to a named side that
    # the ego follows, where no map shows the lane (check_follow_shift holds it to that side)
    def toward(d: str | None) -> bool:
        return d is None or f.lateral.final_toward(d) > 0

    claimed_lat = (
        any(m in _SIDE_MOVES and toward(d) for o in p.firm if not o.negated and o.span != c.span for m, d in o.options)
        or (
            f.lateral.source != "lane"
            and any(c.maneuver == "follow_shift" and c.direction and not c.negated for c in p.firm)
        )
        or (
            # "accelerate to merge into the left lane, then keep lane", "slow down to create a gap for merging left;
            # keep space to the lead car": the lane change (or a pass to a named side) is what an earlier step,
            # or the claim stated before it, is for
            any(
                (o.maneuver == "lane_change" or (o.maneuver == "shift" and o.direction is not None))
                and not o.negated
                and o.modality in ("goal", "hedged")
                and toward(o.direction)
                and (
                    o.step < c.step
                    or (
                        o.modality == "goal"
                        and o.step == c.step
                        and o.span[1] <= c.span[0]
                        and c.maneuver != "keep_lane"
                    )
                )  # a stated keep lane holds now
                for o in p.claims
            )
        )
    )
    if not claimed_lat:
        kept = c.maneuver == "keep_lane" and f.lateral.source == "lane"
        r, obs = lane_change_happened(f, cfg, cfg.keep_lane_done_lane_fraction if kept else None)
        out.append(Check(c.describe(), "stays in its lane (no lane change)", obs, _ratio(r)))
    if c.maneuver in ("keep_lane", "keep_distance") and not _states_a_turn(p):
        out.append(_no_unstated_turn(c, f, cfg))
    return out


# a turn the CoT names in any way ("to position for turning right", "before the right turn") excuses the
# nudge's turn check
_NAMES_A_TURN = re.compile(r"\bturn(?:s|ing|ed)?\b(?!\s+signals?\b)|\bu-?turn\b")


def _states_a_turn(p: ParsedCot) -> bool:
    """A firm turn or U-turn: the turn that keep lane and a lane change rule out is then the CoT's own."""
    return p.has("turn") or p.has("u_turn")


def _states_a_turn_or_curve(p: ParsedCot) -> bool:
    return any(p.has(m, firm_only=False) for m in ("turn", "u_turn", "follow_curve", "stay_on_road")) or bool(
        _NAMES_A_TURN.search(p.text)
    )


def _no_unstated_turn(c: Claim, f: Facts, cfg: StructuredConfig) -> Check:
    """Keeping (or nudging within) a lane follows the road: no junction turn, except where the lane itself
    only turns."""
    r, obs = lane_following_turn(f, cfg) if turn_only_lane(f) else turn_happened(f, cfg)
    if f.heading.through_option and f.lateral.source == "lane":
        obs += ", where its lane also went straight on"
    return Check(c.describe(), f"no turn (|heading| < {cfg.keep_lane_max_turn_deg:.0f}°)", obs, _ratio(r))


_SIDE_MOVES = ("lane_change", "shift", "nudge")


_SLOWING_LEAD = re.compile(r"\b(?:slowing|braking|decelerating|stopping|slows|brakes|decelerates|stops)\b")
# ... said of the lead: "since it is slowing", "the lead vehicle is braking hard", "the car ahead, which is braking"
_LEAD_SUBJECT = re.compile(
    r"(?:\bit|\bthey|\blead(?:ing)?(?:\s+[a-z]+)?|\b(?:vehicle|car|truck|bus|van|suv|tractor)\s+"
    r"(?:ahead|in\s+front)(?:\s+of\s+us)?,?|\bwhich|\bthat)\s+(?:is|are)\s+(?:[a-z]+ly\s+)?$"
)


# a lead the CoT calls slow, stopped, held up in traffic or just cut in, in the keep-distance claim's own
# sentence ("since it is moving slowly ahead", "behind the slow bus", "in stop-and-go traffic", "close and
# decelerating", "the cut-in vehicle", "since it merges into our lane"; not the ego's own "slow down") ...
_SLOW_LEAD = re.compile(
    r"\b(?:slow(?:ly|er|-moving)?|crawl\w*|creep\w*|congest\w*|stop-and-go|"
    r"heavy\s+traffic|traffic\s+jam|queue[ds]?|queuing|stopped|stationary|below\s+the\s+speed\s+limit|"
    r"backed[\s-]up|slowing|braking|decelerating|stopping|cut[\s-]+in|cuts\s+in|cutting\s+in|"
    r"(?:merg|mov|enter|pull|swerv|cut)\w*\s+(?:into|in\s+front\s+of)\s+(?:our|the\s+ego)\s+(?:lane|path)|"
    r"enter\w*\s+our\s+lane|too\s+close|close\s+(?:ahead|in\s+front))\b"
)
# ... unless the clause says it of someone else ("since cross traffic is stopping", "the left lane is
# congested", "cyclists on the right are moving slowly"), denies it in the words just before ("it is no
# longer slowing"), or is the ego's own command ("keep distance and slow down") ...
_NOT_THE_LEAD = re.compile(
    r"\b(?:cross|crossing|oncoming|opposing|pedestrians?|people|cyclists?|bikes?|adjacent|other|"
    r"light|signal|(?:left|right|next|neighbou?ring|fast|passing|target|opposite)\s+lanes?\s+"
    r"(?:is|are|has|have|traffic)|traffic\s+in\s+the\s+\w+\s+lane)\b"
)
_DENIED = re.compile(r"\b(?:not|no|never|without|nor|cannot)\b|n't\b")
_DENIAL_WORDS = 2  # a negator this close before the speed word denies it ("not slow", "no longer slowing")
# the ego's own infinitive ("without needing to slow down"), not the lead's ("it is about to slow down")
_SLOW_VERB = re.compile(r"slow\s+(?:down|to)\b")
_EGO_INFINITIVE = re.compile(r"(?<!about\s)(?<!going\s)\bto\s+slow\s+(?:down|to)\b")
# ... or has the lead getting going, unless only as a condition or a denial ("until it speeds up", "we
# cannot accelerate past it")
_LEAD_GETS_GOING = re.compile(
    r"\b(?:accelerat\w*|speed\w*\s+up|pull\w*\s+away|pick\w*\s+up\s+speed|mov\w*\s+off|"
    r"starts?\s+(?:to\s+)?mov\w*|resum\w*|gets?\s+going)\b"
)
_CLAUSE_OPENER = re.compile(
    r"\b(?:since|because|due\s+to|as|while|and|but|so|until|unless|once|when|if|though|although)\b|,"
)
_CONDITION = {"until", "unless", "once", "when", "if"}


def _clause_before(sentence: str, i: int) -> tuple[str, str]:
    """(the word that opens the clause holding position ``i``, the clause's text up to ``i``)."""
    opener, start = "", 0
    for m in _CLAUSE_OPENER.finditer(sentence, 0, i):
        opener, start = m.group(0), m.end()
    return opener, sentence[start:i]


def _lead_called_slow(sentence: str) -> bool:
    for m in _LEAD_GETS_GOING.finditer(sentence):
        opener, before = _clause_before(sentence, m.start())
        if opener not in _CONDITION and not _DENIED.search(before):
            return False
    for m in _SLOW_LEAD.finditer(sentence):
        _, before = _clause_before(sentence, m.start())
        near = " ".join(before.split()[-_DENIAL_WORDS:])
        verb = _SLOW_VERB.match(sentence, m.start()) is not None
        if verb and (not before.strip() or _EGO_INFINITIVE.match(sentence, max(0, m.start() - 3))):
            continue  # "keep distance and slow down", "without needing to slow down": the ego's own
        if not _NOT_THE_LEAD.search(before) and not _DENIED.search(near):
            return True
    return False


def _sentence_of(c: Claim, p: ParsedCot) -> str:
    return sentence_around(p.text, c.span)


def check_distance_to_a_slowing_lead(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """ "Keep distance to the lead vehicle since it is slowing": a gap to a lead that slows or stops is kept
    only by not pressing on, so ending faster than keeping speed allows closes it. Behind a lead that is slow,
    "moving slowly", stopped or in congested traffic the ego may still close up to a following gap, so only
    a gain of twice that contradicts it (6 → 17 m/s behind "a bus moving slowly" runs into it). A plan that
    starts from rest, or a speed-up or lane change the CoT itself states, is not pressing on the lead. A
    vehicle that has just cut in ahead is held to the same bound."""
    said = _SLOWING_LEAD.search(c.text) is not None  # "follow the slowing truck at a safe distance"
    slowing = said or any(
        o.modality == "reason"
        and o.segment == c.segment
        and o.maneuver in ("slow", "stop")
        and not o.negated
        and _SLOWING_LEAD.search(o.text)
        and _LEAD_SUBJECT.search(p.text, max(0, o.span[0] - 60), o.span[0])
        for o in p.claims
    )
    # a lane change, pass or turn the CoT commits to anywhere leaves a slow vehicle behind ("lane change to
    # the left due to slower traffic ahead, then keep a safe distance"; not "change lanes if a gap opens")
    leaves = any(
        m in ("lane_change", "shift", "turn") and not o.negated and o.firm for o in p.claims for m, _ in o.options
    )
    slow = not leaves and _lead_called_slow(_sentence_of(c, p))
    if not slowing and not slow:
        return []  # "since it is directly ahead in our lane": nothing said of the lead's speed
    s, tol = f.speed, keep_speed_tolerance(f, cfg)
    # speeding up that the CoT itself announces, or leaving the lane (the gap behind the lead no longer
    # counts), or moving off from rest in a queue, is not pressing on the lead
    moves_on = any(
        m in ("accelerate", "lane_change", "shift", "turn")
        for o in p.firm
        if not o.negated and (o.segment == c.segment or o.step > c.step)
        for m, _ in o.options
    )
    if moves_on or s.v0_mps <= cfg.stop_near_speed_mps:
        return []
    bound, lead = (tol, "slows") if slowing else (cfg.slow_lead_max_gain_factor * tol, "is slow")
    gain = s.v_end_mps - s.v0_mps
    return [
        Check(
            c.describe(),
            f"no speed-up beyond {bound:.1f} m/s while the lead {lead}",
            _speeds(f),
            _ratio(gain / bound) if gain > bound else 0.0,
        )
    ]


def _undoes_earlier_move(c: Claim, p: ParsedCot) -> bool:
    """ "Change lanes left to pass the truck, then return to the right lane": a step after a move to the other
    side comes back from it, so the plan's motion the other way is the earlier step's, not a contradiction."""
    return c.direction is not None and any(
        not o.negated and o.step < c.step and o.maneuver in _SIDE_MOVES and o.direction == OTHER[c.direction]
        for o in p.firm
    )


def _not_a_turn(c: Claim, f: Facts, cfg: StructuredConfig) -> Check:
    """A lane change rotates the ego little: it is no turn of over 60° on any radius, nor the junction turn
    that keep lane rules out (≥ 45° on a tight radius, turn_happened)."""
    h = _turning(f)
    r_any = abs(h) / cfg.lane_change_max_heading_deg
    r_junction, observed = turn_happened(f, cfg)
    if r_junction > r_any:
        return Check(
            c.describe(),
            f"a lane change, not a junction turn (< {cfg.keep_lane_max_turn_deg:.0f}° on a tight radius)",
            observed,
            _ratio(r_junction),
        )
    return Check(
        c.describe(),
        f"a lane change, not a turn (|heading| < {cfg.lane_change_max_heading_deg:.0f}°)",
        f"turns {h:+.0f}°",
        _ratio(r_any),
    )


def _first_side_on_aligned_road(c: Claim, f: Facts, cfg: StructuredConfig) -> Check | None:
    """Without a map, a nudge or shift that the aligned-ends reading shows going out and back ends aligned with
    its road, as that reading assumes: read there, a first move to the other side contradicts the stated
    side (the median-curvature reading can be pulled by the move itself and show a swing to both sides;
    a bend that builds up inside the horizon reads one-sided there and never returns)."""
    lat, al, d = f.lateral, f.aligned, c.direction
    if (
        c.maneuver not in ("nudge", "shift")
        or d is None
        or lat.source != "virtual_lane"
        or al is None
        or not al.returned
        or al.first_side != OTHER[d]
    ):
        return None
    away = al.toward(OTHER[d])
    return Check(
        c.describe(),
        f"moves {d}",
        f"moves {_m(away)} {OTHER[d]} first, read on a road aligned with both ends",
        _ratio((away - al.toward(d)) / cfg.opposite_tolerance_m) if away > al.toward(d) else 0.0,
    )


def check_side_move(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """nudge / shift / lane change toward a side: move that way, not the other way; size by maneuver."""
    lat = f.lateral
    out = []
    if (kept := _kept_to_side_of_branch(c, f, cfg)) is not None:
        return [kept]
    back = _undoes_earlier_move(c, p)
    if lat.source == "none":
        # where both readings of the road's bend agree; an exit leaves the road whose bend they read, so
        # its curve away says nothing of the side
        side = None
        if c.direction is not None and lat.side_hint_m is not None and not back and not _EXIT.search(c.text):
            hint = lat.side_hint_m
            wrong = hint < 0 if c.direction == "left" else hint > 0
            side = Check(
                c.describe(),
                f"moves {c.direction}",
                f"ends {_side(hint)} of the road under either reading of its bend",
                _ratio(abs(hint) / cfg.opposite_tolerance_virtual_m) if wrong else 0.0,
            )
        # no lateral reading: a lane change or a nudge (which moves within the road it follows) still rules
        # out the turn nobody stated, as keep lane does. A nudge's own move is all it claims, so where its side
        # cannot be read either the turn check counts only if it fails: a plan that merely jitters too much
        # leaves the nudge unjudged
        if c.maneuver == "lane_change" and not _states_a_turn(p):
            out.append(_not_a_turn(c, f, cfg))
        elif c.maneuver == "nudge" and not _states_a_turn_or_curve(p):
            turn = _no_unstated_turn(c, f, cfg)
            if side is None and turn.passed(cfg.threshold):
                turn = replace(turn, judged=False, observed=f"{f.lane_note.removeprefix('none: ')}; {turn.observed}")
            out.append(turn)
        if side is not None:
            out.append(side)
        return out
    if c.direction is None:
        if c.maneuver == "shift" and _EXIT.search(c.text):
            return out  # "take the next exit" says neither side nor when: the branch it takes decides (check_exit)
        moved = max(lat.max_left_m, lat.max_right_m)
        need = cfg.nudge_min_m if c.maneuver != "lane_change" else cfg.lane_change_min_lane_fraction * lat.lane_width_m
        out.append(
            must_happen(
                c.describe(),
                f"a lateral move of at least {_limit(need)}",
                f"largest lateral excursion {_m(moved)}",
                _ratio(need / max(moved, 1e-3) if moved < need else 0.0),
            )
        )
        return out
    d = c.direction
    toward, away = lat.toward(d), lat.toward(OTHER[d])
    tol = _lat_tol(f, cfg)
    # the wrong way: judged on the first excursion, so a nudge that swings back past centre still counts
    wrong = away - toward if lat.first_side == d else away
    # without a map, a nudge or pass that the aligned-ends reading (exact for an out-and-back move on a
    # straight or steady bend) shows going out its way and back is not contradicted by the swing the move
    # itself pulls into the median-curvature reading
    al = f.aligned
    out_and_back = (
        c.maneuver in ("nudge", "shift")
        and lat.source == "virtual_lane"
        and al is not None
        and al.returned
        and al.first_side == d
        and al.toward(OTHER[d]) <= tol
    )
    if (away > toward or lat.first_side == OTHER[d]) and not back:
        if out_and_back:
            observed = f"moves {_m(al.toward(d))} {d} and back, read on a road aligned with both ends"
            out.append(Check(c.describe(), f"moves {d}", observed, 0.0))
        else:
            observed = f"moves {_m(away)} {OTHER[d]} (only {_m(toward)} {d})"
            out.append(Check(c.describe(), f"moves {d}", observed, _ratio(wrong / tol)))
    if (aligned := _first_side_on_aligned_road(c, f, cfg)) is not None and not back:
        out.append(aligned)
    if c.maneuver == "lane_change":
        need = cfg.lane_change_min_lane_fraction * lat.lane_width_m
        gained = max(lat.final_toward(d), toward)
        moving = _signed(lat.end_lat_vel_mps, d)
        begun = gained >= need or moving >= cfg.lane_change_begun_mps
        out.append(
            must_happen(
                c.describe(),
                f"at least begins a lane change {d} (≥ {_limit(need)}, or moving {d} at the end)",
                f"ends {_side(lat.final_m)}, peak {_m(toward)} {d}, {moving:+.1f} m/s {d}ward at the end",
                0.0 if begun else _ratio(need / max(gained, 1e-3)),
            )
        )
        held = cfg.lane_change_under_way_lane_fraction * lat.lane_width_m
        if (
            lat.source == "lane"
            and begun
            and not back
            and not lat.returned
            and abs(moving) < cfg.lane_change_begun_mps
            and lat.final_toward(d) < held
        ):
            # the move has come to rest with the ego still in its own lane: an in-lane shift, not a lane
            # change (one under way keeps moving out; one done ends across the line)
            final = max(lat.final_toward(d), 1e-3)
            out.append(
                Check(
                    c.describe(),
                    f"a lane change under way or done (≥ {_limit(held)} {d} if at rest)",
                    f"settles {_m(final)} {d} and stays in its lane: a shift, not a lane change",
                    _ratio(held / final),
                )
            )
        done = cfg.lane_change_done_lane_fraction * lat.lane_width_m
        if lat.source == "lane" and lat.returned and toward < done and not back:  # out-and-back needs the lane
            out.append(
                Check(
                    c.describe(),
                    "ends in the new lane (not out and back)",
                    f"moves {_m(toward)} {d} and comes back: a nudge, not a lane change",
                    _ratio(1.0 + (done - toward) / done),
                )
            )
        if not _states_a_turn(p) and f.speed.path_m >= cfg.min_path_for_heading_m:
            out.append(_not_a_turn(c, f, cfg))
    else:
        need = cfg.nudge_min_m
        out.append(
            must_happen(
                c.describe(),
                f"moves at least {_limit(need)} {d}",
                f"peak {_m(toward)} {d}",
                _ratio(need / max(toward, 1e-3) if toward < need else 0.0),
            )
        )
        if c.maneuver == "nudge" and lat.source in ("lane", "virtual_lane"):
            # without a map the boundary is wider (nudge_max_virtual_lane_fraction): the virtual lane is off
            # by over 1.6 m on a quarter of the plans where a map can tell
            fraction = (
                cfg.lane_change_done_lane_fraction if lat.source == "lane" else cfg.nudge_max_virtual_lane_fraction
            )
            full = fraction * lat.lane_width_m
            stays = 0.0 if lat.returned else max(lat.final_toward(d), 0.0)
            out.append(
                Check(
                    c.describe(),
                    f"an in-lane nudge, not a lane change (< {_limit(full)} sustained)",
                    f"ends {_side(lat.final_m)}{', returned' if lat.returned else ''}",
                    _ratio(stays / full),
                )
            )
            if lat.returned:
                # out and back as far as a lane change goes is a pass through the next lane, not a nudge
                out.append(
                    Check(
                        c.describe(),
                        f"an in-lane nudge (peak < {_limit(full)})",
                        f"peak {_m(toward)} {d}, then back",
                        _ratio(toward / full),
                    )
                )
        if c.maneuver == "nudge" and not _states_a_turn_or_curve(p):
            out.append(_no_unstated_turn(c, f, cfg))  # a nudge within a lane follows it, as keep lane does
    return out


def check_turn(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    if f.speed.path_m < cfg.min_path_for_heading_m:
        # "turn left since the left-turn light is green" on a plan that never leaves the line begins no turn
        # (as a lane change it never begins is none), unless the CoT has it stand or give way first
        stands = any(
            m in ("stop", "wait", "yield", "queue", "slow", "creep", "keep_distance") and not o.negated
            for o in p.claims
            for m, _ in o.options
        ) or _WAITS_FOR.search(_sentence_of(c, p))
        if f.speed.v_max_mps <= cfg.stop_speed_mps and not stands:
            return [
                must_happen(c.describe(), "begins the turn (leaves its place)", f"{_speeds(f)}: stays at rest", 1.5)
            ]
        return [
            Check(
                c.describe(), "a turn", f"moves only {_m(f.speed.path_m)}: too short to judge a turn", 0.0, judged=False
            )
        ]
    h = _turning(f)
    if c.maneuver == "u_turn":
        if abs(h) < cfg.u_turn_min_deg and (held := _turn_on_the_map(c, "u", abs(h), f, cfg)) is not None:
            return [held]
        out = [
            must_happen(
                c.describe(),
                f"rotates ≥ {cfg.u_turn_min_deg:.0f}°",
                f"turns {h:+.0f}°",
                _ratio(cfg.u_turn_min_deg / max(abs(h), 1.0) if abs(h) < cfg.u_turn_min_deg else 0.0),
            )
        ]
        if c.direction is not None and _signed(h, c.direction) <= -cfg.turn_opposite_deg:
            # "make a U-turn to the right" that swings round to the left
            out.append(
                Check(
                    c.describe(),
                    f"turns round to the {c.direction}",
                    f"turns {abs(h):.0f}° {OTHER[c.direction]}",
                    _ratio(abs(h) / cfg.turn_opposite_deg),
                )
            )
        return out
    if c.direction is None:
        if abs(h) < cfg.turn_min_deg and (held := _turn_on_the_map(c, None, abs(h), f, cfg)) is not None:
            return [held]
        return [
            must_happen(
                c.describe(),
                f"rotates ≥ {cfg.turn_min_deg:.0f}°",
                f"turns {h:+.0f}°",
                _ratio(cfg.turn_min_deg / max(abs(h), 1.0) if abs(h) < cfg.turn_min_deg else 0.0),
            )
        ]
    signed = _signed(h, c.direction)
    out = []
    if (passed := _passed_the_next_turn(c, p, f, cfg)) is not None:
        out.append(passed)
    if signed < 0:
        out.append(
            Check(
                c.describe(),
                f"turns {c.direction}",
                f"turns {abs(h):.0f}° {OTHER[c.direction]}",
                _ratio(-signed / cfg.turn_opposite_deg),
            )
        )
    course = f.heading.final_course_deg
    if "u_turn" not in (m for m, _ in c.options) and course is not None and not _ROUNDABOUT.search(p.text):
        # rotating as far as a U-turn is one ("turn left" is not "make a U-turn", as the reverse is not); read
        # where the plan also ends heading back, so that the headings of a plan come to rest do not count. The
        # score rises only over the last 30° before the bound: a 90° turn is no near-contradiction
        rotated = min(abs(h), abs(course))
        margin = cfg.u_turn_margin_deg
        out.append(
            Check(
                c.describe(),
                f"a turn, not a U-turn (< {cfg.u_turn_min_deg:.0f}°)",
                f"turns {h:+.0f}° (ends travelling at {course:+.0f}°)",
                _ratio(max(0.0, rotated - (cfg.u_turn_min_deg - margin)) / margin),
            )
        )
    held = _turn_on_the_map(c, c.direction, signed, f, cfg) if 0 <= signed < cfg.turn_min_deg else None
    if held is None and 0 <= signed < cfg.turn_min_deg and _AT_A_FORK.search(_sentence_of(c, p)):
        # "turn right to avoid the cones blocking the left fork": the branches of a fork part by less than a
        # junction turn, so taking the right-hand one (on the map, or bearing that way) is the turn
        took = c.direction in f.fork_ways or signed >= cfg.fork_turn_min_deg
        held = must_happen(
            c.describe(),
            f"takes the {c.direction}-hand branch (bears ≥ {cfg.fork_turn_min_deg:.0f}° "
            f"{c.direction}, or that branch of the map's fork)",
            f"turns {h:+.0f}°",
            0.0 if took else _ratio(cfg.fork_turn_min_deg / max(signed, 1.0)),
        )
    out.append(
        held
        or must_happen(
            c.describe(),
            f"turns {c.direction} by ≥ {cfg.turn_min_deg:.0f}°",
            f"turns {h:+.0f}°",
            _ratio(cfg.turn_min_deg / max(signed, 1.0) if signed < cfg.turn_min_deg else 0.0),
        )
    )
    return out


_AT_A_FORK = re.compile(
    r"\b(?:forks?|(?:left|right)(?:-hand)?\s+branch(?:es)?|(?:road|lanes?|highway)\s+(?:splits?|"
    r"branch(?:es)?)|y-junction|bifurcation)\b"
)
# "turn left after the oncoming car passes", "hold until the pedestrians finish crossing, then turn right"
_WAITS_FOR = re.compile(r"\b(?:after|until|once|when|hold|holding)\b")
# on a roundabout a turn's exit may lie 270° round: a U-turn bound means nothing there
_ROUNDABOUT = re.compile(r"\b(?:roundabouts?|traffic\s+circles?|rotary|rotaries|gyratory)\b")


# "turn right at the next intersection", "take the first left": the junction is the first the plan reaches
_NEXT_JUNCTION = re.compile(
    r"\b(?:next|first|upcoming|coming)\s+(?:[\w-]+\s+)?(?:intersection|junction|crossroads?|"
    r"corner|light|lights|signal|street|road|left|right|turn)\b"
)


_UP_TO_JUNCTION = re.compile(
    r"\b(?:until|till|to|up\s+to|approaching|reaching)\s+the\s+(?:intersection|junction|crossroads?|"
    r"corner)\b(?![\s-]+(?:traffic|lights?|signals?|users?|crossing|crosswalk|box))"
)


# a turn the CoT places at the junction it speaks of ("slow down to take the right turn at the intersection")
_AT_THE_JUNCTION = re.compile(r"\bat\s+the\s+(?:intersection|junction|crossroads?|corner)\b")


def _passed_the_next_turn(
    c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig, *, at_the: bool = False
) -> Check | None:
    """A turn the CoT places at the next junction (or at the one its sentence drives up to; with ``at_the``,
    also "at the intersection"), which the map shows the route going straight through past a turn that way:
    whenever it comes, it cannot come there any more (judged for later steps too)."""
    if c.direction is None or c.direction not in f.heading.turns_passed:
        return None
    signed = _signed(f.heading.net_deg, c.direction)
    if signed >= cfg.turn_min_deg:
        return None
    window = p.text[c.span[0] : min(len(p.text), c.span[1] + 50)]
    # ... or the junction the sentence drives up to before the turn: "keep lane until the intersection, then
    # turn right", "continue to the junction, then turn left"
    before = re.split(r"[.!?;|]", p.text[max(0, c.span[0] - 80) : c.span[0]])[-1]
    if (
        not _NEXT_JUNCTION.search(window)
        and not _UP_TO_JUNCTION.search(before)
        and not (at_the and _AT_THE_JUNCTION.search(window))
    ):
        return None
    return Check(
        c.describe(),
        f"turns {c.direction} at the next junction",
        f"goes straight through a junction past its turn {c.direction} (turns {f.heading.net_deg:+.0f}°)",
        1.5,
    )


def _turn_on_the_map(c: Claim, side: str | None, turned_deg: float, f: Facts, cfg: StructuredConfig) -> Check | None:
    """A passing check where the map shows a turn ``side`` (None: either way) the plan has not completed
    within the horizon: it ends in the lane that turns, having begun to turn (``turn_begun_deg``), or its
    lane leads into one within ``turn_ahead_max_m`` and the route passed no such turn on the way. None
    otherwise (the turn is then judged on the plan's heading alone)."""
    hd = f.heading
    sides = ("left", "right") if side is None else (side,)
    if any(s in hd.turns_passed for s in sides):
        return None
    ahead = [d for s, d in hd.turns_ahead if s in sides]
    if not ahead:
        return None
    dist = min(ahead)
    what = "a U-turn" if side == "u" else f"a turn {side}" if side else "a turn"
    if dist <= 0.0:
        if turned_deg < cfg.turn_begun_deg:
            return None
        observed = f"turns {turned_deg:.0f}° by the horizon, in the lane of the map that makes {what}: under way"
    elif dist <= cfg.turn_ahead_max_m:
        observed = f"turns {turned_deg:.0f}°; its lane leads into {what} {dist:.0f} m past the plan's end: still ahead"
    else:
        return None
    return must_happen(c.describe(), f"{what} (under way or ahead on the map)", observed, 0.0)


def check_follow_curve(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """'follow the lane as it curves left': lane keeping on a bend that way. A plan that bends the other way
    contradicts the side; a straight one does not (a gentle curve turns a few degrees in 6.4 s)."""
    if c.direction is None or f.speed.path_m < cfg.min_path_for_heading_m:
        return []
    h = f.heading.route_net_deg if f.heading.route_net_deg is not None else _turning(f)
    signed = _signed(h, c.direction)
    source = "the route" if f.heading.route_net_deg is not None else "the plan"
    return [
        Check(
            c.describe(),
            f"bends {c.direction} (not {OTHER[c.direction]} by ≥ {cfg.turn_opposite_deg:.0f}°)",
            f"{source} turns {h:+.0f}°",
            _ratio(-signed / cfg.turn_opposite_deg) if signed < 0 else 0.0,
        )
    ]


def check_follow_shift(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """'follow the shifted lane to the left' (a work zone): lane keeping on the lane as it is drawn now. On a
    map that is keep lane, on a lane that does not move the other way; without one the shift itself is a
    move to its side, which may not go the other way."""
    lat, d = f.lateral, c.direction
    if lat.source == "lane":
        out = check_stay_in_lane(c, p, f, cfg)
        if d is not None and f.lane_shift_m is not None:
            # the lane the ego keeps to has itself moved: that way, not the other
            moved = _signed(f.lane_shift_m, d)
            out.append(
                Check(
                    c.describe(),
                    f"the lane shifts {d}",
                    f"follows a lane that moves {_side(f.lane_shift_m)}",
                    _ratio(-moved / cfg.opposite_tolerance_m) if moved < 0 else 0.0,
                )
            )
        return out
    if d is None or lat.source == "none":
        return []
    away, toward = lat.toward(OTHER[d]), lat.toward(d)
    if away <= toward:
        return [
            Check(
                c.describe(),
                f"moves {d} with the lane, if at all",
                f"peak {_m(toward)} {d}, {_m(away)} {OTHER[d]}",
                0.0,
            )
        ]
    return [
        Check(
            c.describe(),
            f"moves {d} with the lane, if at all",
            f"moves {_m(away)} {OTHER[d]} (only {_m(toward)} {d})",
            _ratio(away / _lat_tol(f, cfg)),
        )
    ]


def check_straight(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    if _states_a_turn(p) or f.speed.path_m < cfg.min_path_for_heading_m:
        return []
    h = _turning(f)
    out = [
        Check(
            c.describe(),
            f"goes straight (|heading| < {cfg.straight_max_deg:.0f}°)",
            f"turns {h:+.0f}°",
            _ratio(abs(h) / cfg.straight_max_deg),
        )
    ]
    # on a map, a plan that has entered a junction's turning lane and begun to turn is turning, whatever the
    # angle at the horizon
    entered = [s for s, d in f.heading.turns_ahead if d <= 0.0 and s in ("left", "right")]
    if entered and not turn_only_lane(f):
        side = entered[0]
        signed = _signed(h, side)
        out.append(
            Check(
                c.describe(),
                "goes straight (does not enter a turning lane)",
                f"turns {h:+.0f}° into the map's lane that turns {side}",
                _ratio(1.5 if signed >= cfg.turn_begun_deg else 0.0),
            )
        )
    return out


# ---------------------------------------------------------------- sequence steps


def _is_later_step(c: Claim, p: ParsedCot, first_step: int) -> bool:
    """Whether ``c`` may lie past the horizon: a sequence step after the first ("X, then Y"), or, within the
    first step, the main maneuver of "Y after doing X" on the same axis ("proceed after stopping at the
    line"). "After yielding, turn right" still turns within the horizon: the yield does not delay a turn."""
    if c.segment > first_step:
        return True
    return c.modality != "earlier" and any(
        o.modality == "earlier" and not o.negated and o.segment == c.segment and o.axis == c.axis for o in p.firm
    )


_GOING = (
    "proceed",
    "proceed_slowly",
    "accelerate",
    "creep",
    "reverse",
)  # maneuvers that set the ego going along its road


def _slows(c: Claim) -> bool:
    """The claim loses speed (stands, for a wait at a stop line): a step after it may explain a slowdown."""
    return any(
        m in ("stop", "slow", "yield", "queue", "create_gap", "creep", "reverse") or (m == "wait" and c.standstill)
        for m, _ in c.options
    )


def _moves(c: Claim) -> bool:
    """The claim sets the ego moving: a step after a stop that drives off."""
    return (c.axis == "lateral" and c.maneuver != "keep_lane") or any(m in _GOING for m, _ in c.options)


_TEMPORAL_AFTER = re.compile(r"\s*(?:\S+\s+){0,4}?(?:when|once|as\s+soon\s+as|after)\b")  # .match at a position


def _says_it_moves_on(o: Claim, p: ParsedCot) -> bool:
    """A moving claim that says the ego goes on afterwards: stated firmly, or hedged only by time ("before
    proceeding", "proceed when it turns green"), not by a condition or a warning ("if we proceed now we
    may hit them"), and not as a goal unless it comes "before" ("the goal is to proceed safely")."""
    if o.negated or not _moves(o) or o.modality == "reason":
        return False
    if o.firm:
        return True
    before = "before " in p.text[max(0, o.span[0] - 10) : o.span[0]]  # "... to finish crossing before proceeding"
    if o.modality == "goal":
        return before
    return o.modality == "hedged" and (before or bool(_TEMPORAL_AFTER.match(p.text, o.span[1])))


def _waits_then_moves(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> str | None:
    """A stop, wait or yield from rest that the plan honours before driving off: stopped now and a later step
    drives off, or standing for ``rest_before_moving_s`` from t0 while the CoT says that the ego then moves
    on (_says_it_moves_on) ("wait for the pedestrians to cross before proceeding", "wait for the
    green light and go straight"). None otherwise: a plan that starts at rest and drives off right away
    has not stopped."""
    s = f.speed
    # a stop (or yield) may be over by t0; a wait ("remain stopped until the light turns green", "hold here
    # until the crosswalk clears") goes on at t0, so it must still stand a while before driving off
    if (
        s.v0_mps <= cfg.stop_speed_mps
        and any(_moves(o) for o in later_steps(c, p))
        and (c.maneuver != "wait" or s.rest_at_start_s >= cfg.wait_from_rest_min_s)
    ):
        return "stands still at the start, then moves"
    moves_on = any(o is not c and _says_it_moves_on(o, p) for o in p.claims)
    if s.rest_at_start_s >= cfg.rest_before_moving_s and moves_on:
        return f"stands still for {s.rest_at_start_s:.1f} s, then moves on as the CoT says"
    return None


_SPEEDS_UP_TO_MOVE = re.compile(r"\b(?:overtak\w*|pass\w*|merg\w*)\b")


def _later_speed_step(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> Check | None:
    """A later step that slows or speeds up ("change lanes to the left, then slow down", "keep lane, then
    speed up") may lie past the horizon, but a plan that ends well the other way from its start, without
    turning back, has done the opposite of it: unless an earlier step itself goes that way ("accelerate,
    then slow for the turn"; a stop or a turn before "then speed up"), or a plan from rest must first get
    going."""
    options = {m for m, _ in c.options}
    s, tol = f.speed, keep_speed_tolerance(f, cfg)
    # what the CoT commits to earlier, and a pass or merge that is an earlier step's purpose ("change lanes to
    # the left to overtake the truck, then slow down"; not "prepare to turn right, then slow down")
    earlier = [
        o
        for o in p.claims
        if not o.negated
        and o.step < c.step
        and (o.firm or (o.modality == "goal" and o.maneuver == "shift" and _SPEEDS_UP_TO_MOVE.search(o.text)))
    ]
    if options <= {"slow", "stop"}:
        # speeding up is what going, turning out of a junction, passing or merging onto a road does
        if s.v0_mps <= cfg.stop_near_speed_mps or any(
            m in (*_GOING, *_TURNS) or (m == "shift" and _SPEEDS_UP_TO_MOVE.search(o.text))
            for o in earlier
            for m, _ in o.options
        ):
            return None
        gain, undone = s.v_end_mps - s.v0_mps, s.v_max_mps - s.v_end_mps >= cfg.slow_min_drop_mps
        return Check(
            c.describe(),
            f"as a later step: no speed-up beyond {tol:.1f} m/s that the plan does not begin to take back",
            _speeds(f),
            _ratio(gain / tol if gain > tol and not undone else 0.0),
        )
    if options == {"accelerate"}:
        # slowing is what a stop, a turn, following a lead or waiting for a gap may do before it
        if any(_slows(o) or any(m in (*_TURNS, "keep_distance", "wait") for m, _ in o.options) for o in earlier):
            return None
        loss, undone = s.v0_mps - s.v_end_mps, s.v_end_mps - s.v_min_mps >= cfg.accel_min_gain_mps
        return Check(
            c.describe(),
            f"as a later step: no slowdown beyond {tol:.1f} m/s that the plan does not begin to take back",
            _speeds(f),
            _ratio(loss / tol if loss > tol and not undone else 0.0),
        )
    return None


def later_steps(c: Claim, p: ParsedCot) -> list[Claim]:
    """The firm, affirmative claims the CoT places after ``c`` in its sequence."""
    return [o for o in p.firm if not o.negated and o.step > c.step]


# ---------------------------------------------------------------- longitudinal claims


def _speeds(f: Facts) -> str:
    s = f.speed
    return f"speed {s.v0_mps:.1f} → {s.v_end_mps:.1f} m/s (min {s.v_min_mps:.1f}, max {s.v_max_mps:.1f})"


def plan_stopping(f: Facts, cfg: StructuredConfig) -> tuple[str, str] | None:
    """(expected, observed) when the plan stops or is stopping: reaches a standstill, is about to at the
    horizon, brakes into one shortly after it, or brakes steadily toward one past it. Every way is at least
    as easy for a slower plan as for a faster one with the same braking. None: it is not stopping."""
    s = f.speed
    if s.stops:
        return "reaches standstill", f"{_speeds(f)}: stops"
    if s.v_end_mps <= cfg.stop_near_speed_mps and s.change_mps < -cfg.slow_min_drop_mps:
        return "reaches standstill", f"{_speeds(f)}: about to stop at the horizon"
    braking = -s.end_accel_mps2
    if braking > 0 and s.change_mps < -cfg.slow_min_drop_mps and s.v_end_mps / braking <= cfg.stop_extrapolate_s:
        return "reaches standstill", (
            f"{_speeds(f)}, braking {braking:.1f} m/s² at the horizon: stands still {s.v_end_mps / braking:.1f} s later"
        )
    strong = cfg.strong_decel_mps2
    if -s.mean_accel_mps2 >= strong and braking >= strong:  # a steady brake toward a stop past the horizon
        return (
            f"reaches standstill, or brakes ≥ {strong:.1f} m/s² into one",
            f"{_speeds(f)}, mean accel {s.mean_accel_mps2:+.2f} m/s², still braking {braking:.1f} m/s² at the horizon",
        )
    return None


# "stop at the stop line", "come to a stop before the crosswalk", "stop at the red light": a stop at a place
# that a mapped stop line marks
_AT_LINE = re.compile(
    r"\s+(?:[\w-]+\s+){0,3}?(?:at|before|behind|for)\s+(?:the\s+|a\s+|our\s+)?(?:[\w-]+\s+){0,2}?"
    r"(?:stop\s+line|line|limit\s+line|crosswalk|crossing|zebra|lights?|signals?|stop\s+sign|sign)\b"
)


# ... or for a reason that stops the ego at a line: "stop because the traffic light ahead is red"
_LINE_REASON = re.compile(
    r"\b(?:red\s+(?:traffic\s+)?(?:light|signal|arrow)s?|(?:light|signal)s?\s+(?:ahead\s+)?(?:is|are|has\s+turned|"
    r"turned|turns|is\s+turning)\s+(?:red|amber|yellow)|stop\s+sign)\b"
)


def _at_a_line(c: Claim, p: ParsedCot) -> bool:
    return bool(_AT_LINE.match(p.text, c.span[1]) or _LINE_REASON.search(_sentence_of(c, p)))


def _past_the_line(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> Check | None:
    """A stop claimed at a line, checked against the map's stop lines: the plan must not come to rest (or
    still be going at the horizon) well past the first line it crosses."""
    s = f.speed
    if not s.stop_lines_crossed_m or not _at_a_line(c, p):
        return None
    line = s.stop_lines_crossed_m[0]
    over = s.halt_at_m - line
    where = f"stops {over:.1f} m past" if s.stops else f"still moving {over:.1f} m past"
    return must_happen(
        c.describe(),
        f"at rest before the mapped stop line (at most {cfg.stop_line_overshoot_m:g} m past)",
        f"crosses the stop line {line:.0f} m ahead and {where} it",
        _ratio(max(0.0, over) / cfg.stop_line_overshoot_m),
    )


def _braking_to_the_line(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> Check | None:
    """A stop claimed at a line that the map shows past the plan's end: braking at the horizon at a rate
    that stands the ego still before that line is stopping there, however gently. None otherwise."""
    s = f.speed
    ahead = s.stop_line_ahead_m
    braking = -s.end_accel_mps2
    if (
        ahead is None
        or not _at_a_line(c, p)
        or braking < cfg.stop_line_min_braking_mps2
        or s.change_mps >= -cfg.slow_min_drop_mps
    ):
        return None
    stands_in = s.v_end_mps**2 / (2 * braking)
    if stands_in > ahead + cfg.stop_line_overshoot_m:
        return None
    return must_happen(
        c.describe(),
        "reaches standstill, or brakes into one at the mapped stop line",
        f"{_speeds(f)}, braking {braking:.1f} m/s² at the horizon: stands still {stands_in:.0f} m on, "
        f"at the stop line {ahead:.0f} m past the plan's end",
        0.0,
    )


def check_stop(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Reach a standstill, or be about to, or brake steadily into one past the horizon. Every way to pass is
    at least as easy for a slower plan as for a faster one with the same braking. A stop at a line must
    also not run the map's stop line."""
    line = _past_the_line(c, p, f, cfg)
    strength = _braking_strength(c, f, cfg)
    return [*_stop_checks(c, p, f, cfg), *([line] if line is not None else []), *([strength] if strength else [])]


def _braking_strength(c: Claim, f: Facts, cfg: StructuredConfig) -> Check | None:
    """ "brake hard" must brake at least ``hard_brake_min_mps2`` (a plan too slow to brake that hard for the
    window is excused), "brake gently" at most ``gentle_brake_max_mps2``."""
    s = f.speed
    peak = s.peak_decel_mps2
    if c.strength == "hard" and s.v0_mps >= cfg.hard_brake_min_mps2 * cfg.brake_window_s:
        return must_happen(
            c.describe(),
            f"brakes hard (≥ {cfg.hard_brake_min_mps2:.1f} m/s² for {cfg.brake_window_s:g} s)",
            f"brakes at most {peak:.1f} m/s²",
            _ratio(cfg.hard_brake_min_mps2 / max(peak, 1e-3)) if peak < cfg.hard_brake_min_mps2 else 0.0,
        )
    if c.strength == "gentle":
        return must_happen(
            c.describe(),
            f"brakes gently (≤ {cfg.gentle_brake_max_mps2:.1f} m/s²)",
            f"brakes at up to {peak:.1f} m/s²",
            _ratio(peak / cfg.gentle_brake_max_mps2),
        )
    return None


def _stop_checks(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    s = f.speed
    if s.stops:
        return [must_happen(c.describe(), "reaches standstill", f"{_speeds(f)}: stops", 0.0)]
    if (waited := _waits_then_moves(c, p, f, cfg)) is not None:
        # "remain stopped, then proceed", "stop at the sign before proceeding": stopped first, then moving on
        return [must_happen(c.describe(), "at a standstill before moving on", f"{_speeds(f)}: {waited}", 0.0)]
    if (stopping := plan_stopping(f, cfg)) is not None:
        expected, observed = stopping
        return [must_happen(c.describe(), expected, observed, 0.0)]
    if (toward := _braking_to_the_line(c, p, f, cfg)) is not None:
        return [toward]
    strong = cfg.strong_decel_mps2
    return [
        must_happen(
            c.describe(),
            f"reaches standstill (≤ {cfg.stop_speed_mps} m/s), or brakes ≥ {strong:.1f} m/s² "
            "and is still braking at the horizon",
            f"{_speeds(f)}, mean accel {s.mean_accel_mps2:+.2f} m/s², {s.end_accel_mps2:+.1f} m/s² at the end",
            _ratio(1.0 + s.v_min_mps / max(s.v0_mps, 1.0)),
        )
    ]


def check_slow(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    strength = _braking_strength(c, f, cfg)
    return [*_slow_checks(c, p, f, cfg), *([strength] if strength else [])]


# "slow down slightly", "speed up a little": a small change by its own words (manner words such as "gently"
# or "gradually" say how, not how much)
_SLIGHT = re.compile(r"\b(?:slightly|slight|a\s+(?:little|bit|touch)|marginally|somewhat)\b")


def _slight(c: Claim, p: ParsedCot) -> bool:
    before = p.text[max(0, c.span[0] - 20) : c.span[0]]
    after = p.text[c.span[1] : c.span[1] + 20]
    before, after = re.split(r"[,.;:!?]", before)[-1], re.split(r"[,.;:!?]", after)[0]
    return bool(_SLIGHT.search(before) or _SLIGHT.search(after) or _SLIGHT.search(c.text))


def _target_tolerance_mps(t: SpeedTarget, cfg: StructuredConfig) -> float:
    """How near a stated speed counts as reaching it (check_speed_target's band)."""
    return max(cfg.target_speed_tolerance_mps, cfg.target_speed_tolerance_fraction * t.mps)


def _claimed_change_mps(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig, claimed: float) -> float:
    """How much speed a stated slow-down or speed-up must change: more than a cruising plan drifts, but no
    more than a fifth of a low start speed nor for a slight one ("slow down slightly", "speed up a little"),
    and with a target speed only what reaching its tolerance band calls for (at least the base minimum)."""
    base = cfg.slow_min_drop_mps if c.maneuver == "slow" else cfg.accel_min_gain_mps
    v0 = f.speed.v0_mps
    need = base if _slight(c, p) else min(claimed, max(base, cfg.claim_change_max_fraction * v0))
    t = c.target
    if t is None:
        return need
    near = _target_tolerance_mps(t, cfg)
    to_band = v0 - (t.mps + near) if c.maneuver == "slow" else (t.mps - near) - v0
    return max(base, min(need, to_band))


def _slow_checks(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    s = f.speed
    drop = max(s.v0_mps - s.v_min_mps, s.v0_mps - s.v_end_mps)
    need = (
        _claimed_change_mps(c, p, f, cfg, cfg.slow_claim_min_drop_mps)
        if c.maneuver == "slow"
        else cfg.slow_min_drop_mps
    )
    if s.v0_mps <= cfg.stop_speed_mps and s.v_max_mps <= cfg.stop_near_speed_mps:
        return [must_happen(c.describe(), "slow or stopped", f"{_speeds(f)}: already crawling", 0.0)]
    if drop >= need:
        # "slow down for the speed bump, then resume speed" on a plan that speeds up first: the slowdown comes
        # first, so gaining more before it begins than keeping speed allows contradicts it
        first, tol = s.rise_before_slowing_mps, keep_speed_tolerance(f, cfg)
        return [
            must_happen(
                c.describe(),
                f"loses ≥ {need:.1f} m/s, without first gaining over {tol:.1f} m/s",
                _speeds(f) + (f", {first:.1f} m/s faster before it slows" if first > 0.05 else ""),
                _ratio(first / tol) if first > tol else 0.0,
            )
        ]
    rise = s.change_mps
    r = 1.0 + max(0.0, rise) / cfg.speed_rise_tolerance_mps
    how = "never slows" if drop < cfg.slow_min_drop_mps else f"loses only {drop:.1f} m/s"
    return [must_happen(c.describe(), f"loses ≥ {need:.1f} m/s", f"{_speeds(f)}: {how}", _ratio(r))]


# "let the faster car pass", "letting it go by": another vehicle goes past the ego
_LET_BY = re.compile(r"let(?:ting)?\s+(?P<who>.*?)\s*(?:pass|overtake|go\s+by|go\s+past|clear)", re.IGNORECASE)
_ON_FOOT = re.compile(
    r"\b(?:pedestrians?|people|person|children|child|kids?|walkers?|crowd|students?|cyclists?|"
    r"bikes?|bicycles?|riders?|animals?|dogs?|deer)\b",
    re.IGNORECASE,
)


# whom a yield gives way to across or into the ego's path, or out of an emergency vehicle's way
_RIGHT_OF_WAY = re.compile(
    r"\b(?:emergency|ambulances?|fire\s+(?:trucks?|engines?)|police|sirens?|oncoming|"
    r"cross(?:ing)?[\s-]+traffic|crossing\s+(?:the\s+)?(?:intersection|junction|road|street))\b",
    re.IGNORECASE,
)


# where a road user passes the ego in a lane of its own: "the motorcycle on the left", "the car in the right lane"
_IN_ANOTHER_LANE = re.compile(
    r"\b(?:on\s+(?:the|our)\s+(?:left|right)|in\s+the\s+(?:left|right|adjacent|next|other|fast|"
    r"passing)\s+lane|alongside|beside\s+us|behind\s+us)\b"
)
_GOES_PAST = re.compile(r"\b(?:pass|overtake|go\s+by|go\s+past)\b")
# where "on the left" may be oncoming or crossing traffic, or a car cutting in: a real yield
_CROSSING_CONTEXT = re.compile(
    r"\b(?:intersection|junction|roundabout|crossing|crosswalk|oncoming|cross\s+traffic|merg\w*|"
    r"turn\w*|driveway|ahead\s+of\s+us|in\s+front\s+of\s+us|cut\w*\s+in)\b"
)


def _lets_target_lane_traffic_by(c: Claim, p: ParsedCot) -> bool:
    """ "Keep lane and let the faster car pass before changing lanes", "stay in our lane and let the motorcycle
    on the left pass": traffic in another lane goes by while the ego holds its own lane at its own speed. A
    yield to people, a plain "yield", and letting by traffic at a junction, a merge or oncoming are not."""
    m = _LET_BY.fullmatch(c.text.strip())
    if m is None or _ON_FOOT.search(m.group("who")):
        return False
    if p.has("lane_change", firm_only=False) or p.has("shift", firm_only=False):
        return True
    # placed in a lane of its own and going past, on a road with no junction, merge or oncoming traffic to it
    return (
        _IN_ANOTHER_LANE.search(m.group("who")) is not None
        and _GOES_PAST.search(c.text) is not None
        and _CROSSING_CONTEXT.search(p.text) is None
    )


def _fell_back(f: Facts, cfg: StructuredConfig) -> bool:
    """The plan loses speed at some point (a slowdown, however brief): giving way, opening a gap."""
    return f.speed.v0_mps - f.speed.v_min_mps >= cfg.slow_min_drop_mps


def check_yield(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    s = f.speed
    rise = s.change_mps
    dipped = _fell_back(f, cfg)
    # giving way is slowing, standing, or passing at a slow pace: holding 36 km/h past a pedestrian is not;
    # to people on foot or on bikes, to traffic crossing or oncoming at a junction and to an emergency
    # vehicle, the pace that gives way without slowing is a shared space's (20 km/h)
    end = min(len(p.text), c.span[1] + 40)
    people = (_ON_FOOT.search(p.text, c.span[0], end) or _RIGHT_OF_WAY.search(p.text, c.span[0], end)) is not None
    pace = cfg.yield_to_people_max_speed_mps if people else cfg.slowly_max_speed_mps
    # "yield, then continue" from a standstill, or "yield before proceeding" standing a while: it has waited;
    # "turn right after yielding to the pedestrians" starting at that pace: the yield is behind it
    waited = _waits_then_moves(c, p, f, cfg) is not None or (c.modality == "earlier" and s.v0_mps <= pace)
    r = 0.0 if dipped or waited else rise / (1.5 * cfg.speed_rise_tolerance_mps)
    out = [Check(c.describe(), "does not press on (no sustained speed gain without slowing)", _speeds(f), _ratio(r))]
    if _lets_target_lane_traffic_by(c, p):
        return out
    held = 0.0 if dipped or waited or s.v_min_mps <= pace else s.v_min_mps / pace
    out.append(must_happen(c.describe(), f"gives way (slows, or keeps under {pace:g} m/s)", _speeds(f), _ratio(held)))
    return out


def check_wait(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Waiting at a stop line or for people to cross is standing, judged as a stop. Waiting for a gap says
    nothing about speed: on a highway the ego keeps driving in its lane until the gap comes."""
    if c.standstill:
        return check_stop(c, p, f, cfg)
    merged = _merged_at_once(c, p, f, cfg)
    return [merged] if merged is not None else []


def _merged_at_once(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> Check | None:
    """ "Create a usable gap for a left lane change because a car alongside blocks an immediate merge", "wait
    for a gap to merge left": the lane change comes once the gap is there, so one made toward that side at
    once (under way within ``gap_merge_min_onset_s``), without slowing first, has not waited for it. None
    where the CoT names no such lane change."""
    sides = {
        o.direction
        for o in p.claims
        if o.maneuver == "lane_change" and o.direction and not o.negated and o.modality in ("goal", "hedged")
    }
    lat = f.lateral
    if not sides or c.negated or lat.onset_s is None or lat.onset_s >= cfg.gap_merge_min_onset_s:
        return None
    if _fell_back(f, cfg):
        return None  # it fell back first
    if not any(lat.final_toward(d) > 0 for d in sides):
        return None  # a move the other way is the weighed-move check's
    r, obs = lane_change_happened(f, cfg)
    return Check(
        c.describe(),
        f"no lane change under way within {cfg.gap_merge_min_onset_s:g} s without slowing first",
        f"{obs}, under way at {lat.onset_s:.1f} s; {_speeds(f)}",
        _ratio(r),
    )


def check_create_gap(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Opening a gap beside a car that blocks the merge means falling back: any sustained gain in speed
    without slowing first does the opposite. Stated acceleration ("accelerate to open a gap") is checked
    as acceleration instead."""
    if p.has("accelerate", firm_only=True):
        return []
    s = f.speed
    r = 0.0 if _fell_back(f, cfg) else max(0.0, s.change_mps) / cfg.gap_max_gain_mps
    out = [
        Check(
            c.describe(),
            f"falls back to open the gap (no gain over {cfg.gap_max_gain_mps} m/s without slowing)",
            _speeds(f),
            _ratio(r),
        )
    ]
    merged = _merged_at_once(c, p, f, cfg)
    return [*out, merged] if merged is not None else out


def check_accelerate(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    s = f.speed
    gain = max(s.v_max_mps - s.v0_mps, s.change_mps)
    if (
        s.v0_mps <= cfg.stop_speed_mps
        and s.v_max_mps < cfg.stop_near_speed_mps
        and s.end_accel_mps2 < cfg.pulls_away_mps2
    ):
        # from rest, rolling at walking pace is creeping, not accelerating ("accelerate to proceed through the
        # intersection" on a plan that reaches 0.5 m/s); one pulling away briskly at the horizon accelerates
        return [
            must_happen(
                c.describe(),
                f"from rest, gets above {cfg.stop_near_speed_mps:g} m/s",
                f"{_speeds(f)}: creeps",
                _ratio(1.0 + (cfg.stop_near_speed_mps - s.v_max_mps) / cfg.stop_near_speed_mps),
            )
        ]
    need = _claimed_change_mps(c, p, f, cfg, cfg.accel_claim_min_gain_mps)
    if gain >= need:
        # a brief gain does not make a plan that ends well below its start an acceleration, unless a later
        # step announces the slowdown ("accelerate to merge, then slow behind the lead car")
        tol = keep_speed_tolerance(f, cfg)
        loss = -s.change_mps
        if loss > tol and not any(_slows(o) for o in later_steps(c, p)):
            return [
                must_happen(
                    c.describe(),
                    f"gains ≥ {need:.1f} m/s and does not end more than {tol:.1f} m/s below its start",
                    _speeds(f),
                    _ratio(loss / tol),
                )
            ]
        return [must_happen(c.describe(), f"gains ≥ {need:.1f} m/s", _speeds(f), 0.0)]
    loss = max(0.0, -s.change_mps)
    how = "never speeds up" if gain < cfg.accel_min_gain_mps else f"gains only {gain:.1f} m/s"
    return [
        must_happen(
            c.describe(),
            f"gains ≥ {need:.1f} m/s",
            f"{_speeds(f)}: {how}",
            _ratio(1.0 + loss / cfg.speed_rise_tolerance_mps),
        )
    ]


def keep_speed_tolerance(f: Facts, cfg: StructuredConfig) -> float:
    return min(
        max(cfg.keep_speed_tolerance_mps, cfg.keep_speed_tolerance_fraction * f.speed.v0_mps),
        cfg.keep_speed_tolerance_max_mps,
    )


def check_keep_speed(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    if c.target is not None:
        return []  # "maintain 50 mph", "stay below 30 km/h": the stated speed is the check (check_speed_target)
    s = f.speed
    tol = keep_speed_tolerance(f, cfg)
    drop, rise = s.v0_mps - s.v_min_mps, s.v_max_mps - s.v0_mps
    # judged over the whole horizon, so only as the first step ("slow down, then keep speed" is not), and
    # not against the change a later step announces ("maintain speed, then slow down for the exit")
    later = later_steps(c, p)
    # a junction turn is driven slowly, so "maintain speed until the intersection, then turn right" may slow
    # for it while still rolling (above ``stop_near_speed_mps``), or further where the plan makes the turn
    # (not to a stop short of it)
    turn_ahead = any(m in _TURNS for o in later for m, _ in o.options)
    slows = any(_slows(o) for o in later) or (
        turn_ahead and (s.v_min_mps > cfg.stop_near_speed_mps or abs(f.heading.net_deg) >= cfg.turn_min_deg)
    )
    gains = any(m == "accelerate" for o in later for m, _ in o.options)
    if slows and gains:
        return []
    if slows or gains:
        dev, bound = (
            (rise, f"not above {s.v0_mps + tol:.1f} m/s (a later step slows)")
            if slows
            else (drop, f"not below {s.v0_mps - tol:.1f} m/s (a later step speeds up)")
        )
        return [must_happen(c.describe(), f"speed {bound}", _speeds(f), _ratio(dev / tol))]
    return [
        must_happen(
            c.describe(),
            f"speed within ±{tol:.1f} m/s of {s.v0_mps:.1f} m/s",
            _speeds(f),
            _ratio(max(drop, rise) / tol),
        )
    ]


_TURNS = ("turn", "u_turn", "turn_around")
_HOLDING = ("keep_speed", "proceed", "proceed_slowly", "adjust_speed")  # a bound on these holds all along


def check_speed_target(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> Check | None:
    """The speed a CoT states as a number, reached by the horizon or on the way there at its end. A later
    step that slows ("slow to 25 mph, then stop at the line") lifts the floor, one that speeds up the cap."""
    t = c.target
    if t is None or c.maneuver not in SPEED_TARGETED:  # "slow to 20 km/h or stop": the stop has no target
        return None
    # a later step, or a claim after it in the same step ("slow to 20 km/h or stop"), may move on from it
    after = [o for o in p.firm if o is not c and not o.negated and (o.step, o.span[0]) > (c.step, c.span[0])]
    floor = t.bound != "at_most" and not any(_slows(o) for o in after)
    cap = t.bound != "at_least" and not any(m == "accelerate" for o in after for m, _ in o.options)
    s = f.speed
    near = _target_tolerance_mps(t, cfg)
    overdo = max(cfg.target_speed_overdo_mps, cfg.target_speed_overdo_fraction * t.mps)
    below = near if c.maneuver != "slow" else overdo  # slowing past the target overdoes it
    above = near if c.maneuver != "accelerate" else overdo
    projected = max(0.0, s.v_end_mps + s.end_accel_mps2 * cfg.target_speed_reach_s)
    ratios: list[tuple[float, str]] = []
    if cap:
        # "keep below 30 km/h" holds all along; "slow down to 30 km/h" is judged where the slowing has led
        # (a plan that never rises above its start speed is judged where it ends: it cannot change how it starts)
        holds = t.bound == "at_most" and c.maneuver in _HOLDING and s.v_max_mps > s.v0_mps + cfg.slow_min_drop_mps
        peak = s.v_max_mps if holds else min(s.v_end_mps, projected)
        ratios.append(((peak - t.mps) / above, f"not above {t.mps + above:.1f} m/s"))
    if floor:
        ratios.append(((t.mps - max(s.v_end_mps, projected)) / below, f"not below {t.mps - below:.1f} m/s"))
    if not ratios:
        return None
    r, bound = max(ratios, key=lambda x: x[0])
    return must_happen(c.describe(), f"speed {t.describe()}: {bound}", _speeds(f), _ratio(r))


def check_proceed(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    s = f.speed
    if s.final_forward_m < -cfg.creep_min_path_m:
        return [
            must_happen(
                c.describe(), "keeps moving forward", f"ends {s.final_forward_m:+.1f} m forward (reverses)", 2.0
            )
        ]
    if any(_slows(o) for o in later_steps(c, p)):
        # "continue straight, then stop at the line": it must move, and the later step may end it
        r = 0.0 if s.v_max_mps > cfg.stop_speed_mps else 1.0 + (cfg.stop_speed_mps - s.v_max_mps) / cfg.stop_speed_mps
        return [must_happen(c.describe(), "moves before the later step slows it", _speeds(f), _ratio(r))]
    moving = s.v_end_mps > cfg.stop_speed_mps or s.change_mps >= cfg.accel_min_gain_mps
    r = 0.0 if moving else 1.0 + (cfg.stop_speed_mps - s.v_end_mps) / cfg.stop_speed_mps
    # "stop, then proceed": the later step may lie past the horizon, so only the first step must move
    return [must_happen(c.describe(), "keeps moving (does not end at a standstill)", _speeds(f), _ratio(r))]


def check_proceed_slowly(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Moving on, at a low pace: proceed's own checks, and the plan must end at a low pace or be slowing
    toward one (easing off while proceeding fits; pressing on at road speed does not)."""
    s = f.speed
    expected = f"ends at a low pace (≤ {cfg.slowly_max_speed_mps:.1f} m/s) or slows"
    slowing = s.v0_mps - s.v_end_mps >= cfg.slow_min_drop_mps
    r = 0.0 if slowing else s.v_end_mps / cfg.slowly_max_speed_mps
    return [*check_proceed(c, p, f, cfg), must_happen(c.describe(), expected, _speeds(f), _ratio(r))]


def _later_move_made(o: Claim, f: Facts, cfg: StructuredConfig) -> bool:
    """A later step the plan does not contradict: a claim other than a sided turn or side move, or one the
    plan makes (at least begins)."""
    if o.direction is None:
        return True
    if o.maneuver == "turn":
        signed = _signed(f.heading.net_deg, o.direction)
        return signed >= cfg.turn_min_deg
    if o.maneuver in _SIDE_MOVES and f.lateral.source != "none":
        return f.lateral.toward(o.direction) >= cfg.nudge_min_m
    return True


def check_turn_around(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """A three-point turn: at walking pace, the first legs turn the ego by ``turn_around_min_deg`` or more (the
    whole maneuver takes longer than the horizon); a U-turn's rotation at any pace also does. A plain turn at
    driving speed does not."""
    s = f.speed
    turned = abs(f.heading.net_deg)
    expected = f"turns the ego around (≥ {cfg.turn_around_min_deg:.0f}° at walking pace)"
    if turned >= cfg.u_turn_min_deg or turned < cfg.turn_around_min_deg:
        return [
            must_happen(
                c.describe(),
                expected,
                f"turns {f.heading.net_deg:+.0f}°",
                0.0 if turned >= cfg.u_turn_min_deg else _ratio(cfg.turn_around_min_deg / max(turned, 1e-3)),
            )
        ]
    return [
        must_happen(
            c.describe(),
            f"turns at walking pace (≤ {cfg.creep_max_speed_mps:.0f} m/s), not a plain turn",
            f"turns {f.heading.net_deg:+.0f}°, {_speeds(f)}",
            _ratio(s.v_max_mps / cfg.creep_max_speed_mps),
        )
    ]


def check_park(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Parking comes to rest (or is about to); "pull into the space on the right" also goes that way, by a
    sideways move or a turn, and not the other way."""
    s = f.speed
    at_rest = s.v0_mps <= cfg.stop_speed_mps and s.v_max_mps <= cfg.stop_near_speed_mps
    resting = s.stops or plan_stopping(f, cfg) is not None or s.v_end_mps <= cfg.stop_near_speed_mps
    out = [
        must_happen(
            c.describe(),
            "comes to rest",
            f"{_speeds(f)}{': already parked' if at_rest else ''}",
            0.0 if resting or at_rest else _ratio(1.0 + s.v_end_mps / max(s.v0_mps, 1.0)),
        )
    ]
    d = c.direction
    if d is None:
        return out
    if s.path_m < cfg.creep_min_path_m:  # "pull into the space on the right" moves there
        out.append(must_happen(c.describe(), f"goes {d} into the space", f"moves {_m(s.path_m)}", 1.5))
        return out
    signed = _signed(f.heading.net_deg, d)
    lat = f.lateral
    toward = lat.toward(d) if lat.source != "none" else 0.0
    away = lat.toward(OTHER[d]) if lat.source != "none" else 0.0
    if signed <= -cfg.turn_min_deg or (away > _lat_tol(f, cfg) and away > toward and signed < cfg.turn_min_deg):
        out.append(
            Check(
                c.describe(),
                f"goes {d} into the space",
                f"turns {f.heading.net_deg:+.0f}°, moves {_m(away)} {OTHER[d]}",
                _ratio(max(-signed / cfg.turn_min_deg, away / _lat_tol(f, cfg))),
            )
        )
    else:
        went = signed >= cfg.turn_min_deg or toward >= cfg.nudge_min_m
        out.append(
            must_happen(
                c.describe(),
                f"goes {d} into the space (a turn ≥ {cfg.turn_min_deg:.0f}° or {_limit(cfg.nudge_min_m)} over)",
                f"turns {f.heading.net_deg:+.0f}°, moves {_m(toward)} {d}",
                0.0 if went else _ratio(cfg.nudge_min_m / max(toward, 1e-3)),
            )
        )
    return out


def check_creep(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Creeping is moving, slowly: neither standing still nor driving off at speed."""
    s = f.speed
    if s.final_forward_m < -cfg.creep_min_path_m:
        return [must_happen(c.describe(), "creeps forward", f"ends {s.final_forward_m:+.1f} m forward (reverses)", 2.0)]
    if s.path_m < cfg.creep_min_path_m:
        return [must_happen(c.describe(), f"moves at least {cfg.creep_min_path_m} m", f"moves {_m(s.path_m)}", 1.5)]
    # "then turn right if the road is clear": a hedged later turn to a side counts where the plan makes it
    hedged = [o for o in p.claims if o.modality == "hedged" and not o.negated and o.step > c.step and o.direction]
    if any(_moves(o) and _later_move_made(o, f, cfg) for o in (*later_steps(c, p), *hedged)):
        # "creep forward for visibility, then turn right": the later step may drive off inside the horizon
        # (a plan that drives through instead of turning is still held to the creep)
        return [
            must_happen(
                c.describe(),
                f"starts below {cfg.creep_max_speed_mps} m/s",
                _speeds(f),
                _ratio(s.v0_mps / cfg.creep_max_speed_mps),
            )
        ]
    return [
        must_happen(
            c.describe(),
            f"stays below {cfg.creep_max_speed_mps} m/s",
            _speeds(f),
            _ratio(s.v_max_mps / cfg.creep_max_speed_mps),
        )
    ]


def check_reverse(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    back = -f.speed.final_forward_m
    return [
        must_happen(
            c.describe(),
            "moves backward",
            f"ends {f.speed.final_forward_m:+.1f} m forward",
            _ratio(0.0 if back > 0.5 else 1.5),
        )
    ]


_EXIT = re.compile(
    r"\b(?:exit|exits|exiting|off-?ramp|ramp|slip\s+road)\b|\bleav(?:e|es|ing)\s+the\s+"
    r"(?:highway|freeway|motorway|expressway|interstate)\b"
)


def _branch_choice(f: Facts) -> tuple[str, str] | None:
    """(what the route does at a branch of the road, lanes) where the map shows one under the plan: the
    route leaves the road by an exit or fork, or passes one by the lane that runs on; None where it does
    neither (an exit further ahead cannot be judged)."""
    if f.branch_taken:
        return "leaves", "the route leaves the road that runs on by a branch (an exit or a fork)"
    if f.passed_branch_lanes:
        return "passes", (
            f"the route passes the branch at lane{'s' if len(f.passed_branch_lanes) > 1 else ''} "
            f"{', '.join(f.passed_branch_lanes)} and stays on the road that runs on"
        )
    return None


_TAKES_A_FORK = re.compile(
    r"\b(?:tak(?:e|es|ing)|follow(?:s|ing)?)\s+the\s+(?:left|right)(?:[\s-]+hand)?\s+(?:fork|split|branch)\b"
)
_KEEP_AT_FORK = re.compile(
    r"\b(?:keep|keeps|keeping|bear|bears|bearing|stay|stays|staying)\s+(?:(?:to|on)\s+the\s+)?(?:left|right)\b"
    r".*\b(?:fork|split|branch)\b|" + _TAKES_A_FORK.pattern
)


def _kept_to_side_of_branch(c: Claim, f: Facts, cfg: StructuredConfig) -> Check | None:
    """'keep left at the fork', 'take the left fork' choose a way, not a sideways move: on the map, the route
    that takes the left-hand branch of a fork, or passes a branch on its right by the lane that runs on, has
    kept left, and one that takes the right-hand branch, or passes a branch on its left, has not; a fork the
    plan has not reached, or one without a map, cannot show the choice of 'keep left' (not judged). None
    where the plan moved either way, or reaches no fork for 'take the left fork' (judged as a move)."""
    if c.maneuver != "shift" or c.direction is None or c.negated or not _KEEP_AT_FORK.search(c.text):
        return None
    other = "right" if c.direction == "left" else "left"
    expected = f"takes the {c.direction}-hand way at the fork"
    if not f.lane_map:  # no map route: no virtual lane or lane table tells a fork's ways apart
        return Check(
            c.describe(), expected, "no lane map to tell the ways of the fork apart", 0.0, occurs=True, judged=False
        )
    lanes = [lane for lane, side in zip(f.passed_branch_lanes, f.passed_branch_sides, strict=True) if side == other]
    # the other way: the other-hand branch of a fork, or on by the road past a branch on the stated side
    passed_by = [
        lane for lane, side in zip(f.passed_branch_lanes, f.passed_branch_sides, strict=True) if side == c.direction
    ]
    if c.direction not in f.fork_ways and not lanes and (other in f.fork_ways or passed_by):
        observed = (
            f"the route takes the {other}-hand branch of the fork"
            if other in f.fork_ways
            else f"the route passes the branch on its {c.direction} at lane{'s' if len(passed_by) > 1 else ''} "
            f"{', '.join(passed_by)} and stays on the road that runs on"
        )
        return must_happen(c.describe(), expected, observed, _ratio(2.0))
    if f.lateral.final_toward(other) > cfg.opposite_tolerance_m or other in f.fork_ways:
        return None
    if lanes:
        observed = (
            f"the route passes the branch on its {other} at lane {', '.join(lanes)} and stays on the road that runs on"
        )
    elif c.direction in f.fork_ways:
        observed = f"the route takes the {c.direction}-hand branch of the fork"
    elif f.lateral.final_toward(c.direction) >= cfg.nudge_min_m or _TAKES_A_FORK.search(c.text):
        # it moves that way (a branch leaving mid-lane), or "take the right fork" with no fork on the route: a
        # move to take
        return None
    else:
        return Check(
            c.describe(),
            expected,
            "the plan reaches no fork of the map's lanes: the choice lies ahead",
            0.0,
            occurs=True,
            judged=False,
        )
    return must_happen(c.describe(), f"takes the {c.direction}-hand way at the branch", observed, 0.0)


def check_exit(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """'take the exit', 'exit onto the ramp': where the map shows a branch under the plan, the route takes it.
    Its side, where one is stated, is check_side_move's."""
    choice = _branch_choice(f) if not c.negated and _EXIT.search(c.text) else None
    if choice is None:
        return []
    what, observed = choice
    return [
        must_happen(
            c.describe(),
            "takes the exit (leaves the road by a branch)",
            observed,
            _ratio(0.0 if what == "leaves" else 1.5),
        )
    ]


def check_stay_on_road(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """'stay on the highway', 'continue past the exit': where the map shows a branch under the plan, the
    route does not take it."""
    choice = _branch_choice(f)
    if choice is None:
        return []
    what, observed = choice
    return [
        Check(
            c.describe(),
            "stays on the road (takes no exit or fork)",
            observed,
            _ratio(1.5 if what == "leaves" else 0.0),
        )
    ]


CheckFn = Callable[[Claim, ParsedCot, Facts, StructuredConfig], list[Check]]

CHECKS: dict[str, tuple[CheckFn, ...]] = {
    "keep_lane": (check_stay_in_lane,),
    "keep_distance": (check_stay_in_lane, check_distance_to_a_slowing_lead),
    "wait": (check_stay_in_lane, check_wait),
    "create_gap": (check_create_gap,),
    "nudge": (check_side_move,),
    "shift": (check_side_move, check_exit),
    "stay_on_road": (check_stay_on_road,),
    "follow_curve": (check_stay_in_lane, check_follow_curve),
    "follow_shift": (check_follow_shift,),
    "lane_change": (check_side_move,),
    "turn": (check_turn,),
    "u_turn": (check_turn,),
    "stop": (check_stop,),
    "slow": (check_slow,),
    "yield": (check_yield,),
    "queue": (check_yield,),
    "creep": (check_creep,),
    "accelerate": (check_accelerate,),
    "keep_speed": (check_keep_speed,),
    "proceed": (check_proceed,),
    "proceed_slowly": (check_proceed_slowly,),
    "reverse": (check_reverse,),
    "turn_around": (check_turn_around,),
    "park": (check_park,),
}
"""Maneuvers with no entry (adjust speed, match speed) impose nothing checkable on the plan alone."""


def occurrence(maneuver: str, direction: str | None, f: Facts, cfg: StructuredConfig) -> tuple[float, str]:
    """How clearly a maneuver happened (ratio >= 1: it did) — for negated claims ("without stopping")."""
    if maneuver == "lane_change":
        r, text = lane_change_happened(f, cfg)
        if direction is not None and f.lateral.final_toward(direction) <= 0:
            return 0.0, text + f" (not to the {direction})"
        return r, text
    if maneuver in ("turn", "u_turn"):
        r, text = turn_happened(f, cfg)
        signed = _signed(f.heading.net_deg, direction)
        if maneuver == "turn" and direction is not None and signed <= 0:
            return 0.0, text + f" (not to the {direction})"
        return r, text
    if maneuver == "stop":
        return (1.5 if f.speed.stops else cfg.stop_speed_mps / max(f.speed.v_min_mps, 1e-3), _speeds(f))
    if maneuver in ("nudge", "shift"):
        lat = f.lateral
        if lat.source == "none":
            return 0.0, _no_lateral(f)
        moved = lat.toward(direction) if direction else max(lat.max_left_m, lat.max_right_m)
        return moved / max(cfg.nudge_min_m * 2, 1e-3), f"lateral excursion {_m(moved)}"
    s = f.speed
    if maneuver == "accelerate":
        return s.change_mps / (2 * cfg.accel_min_gain_mps), _speeds(f)
    if maneuver == "slow":
        # "without braking": a clear slowdown, more than the drift keeping speed tolerates (and at least twice
        # what a slowdown needs, as for accelerate)
        clear = max(2 * cfg.slow_min_drop_mps, keep_speed_tolerance(f, cfg))
        return max(s.v0_mps - s.v_min_mps, -s.change_mps) / clear, _speeds(f)
    if maneuver == "proceed":
        # "do not proceed": still going at the horizon, and not stopping in any way a stop claim accepts (a
        # stop it drives on from does not count)
        stopping = plan_stopping(f, cfg)
        drives_on = s.v_end_mps > cfg.stop_near_speed_mps and s.v_end_mps - s.v_min_mps >= cfg.accel_min_gain_mps
        if stopping is not None and not drives_on:
            return 0.0, stopping[1]
        return s.v_end_mps / cfg.stop_near_speed_mps, _speeds(f)
    if maneuver == "keep_speed":
        # "slow down instead of maintaining speed": contradicted only by a plan that neither slows nor speeds
        # up by what those claims need
        drop, rise = s.v0_mps - s.v_min_mps, s.v_max_mps - s.v0_mps
        return min(cfg.slow_min_drop_mps / max(drop, 1e-3), cfg.accel_min_gain_mps / max(rise, 1e-3)), _speeds(f)
    if maneuver == "creep":  # "don't creep into the crosswalk": rolls forward at a crawl
        if s.v_max_mps > cfg.creep_max_speed_mps:
            return 0.0, f"{_speeds(f)}: drives, not creeps"
        return max(s.final_forward_m, 0.0) / (
            2 * cfg.creep_min_path_m
        ), f"{_speeds(f)}, {s.final_forward_m:+.1f} m forward"
    if maneuver == "reverse":
        return -s.final_forward_m / cfg.creep_min_path_m, f"ends {s.final_forward_m:+.1f} m forward"
    if maneuver == "turn_around":  # "no three-point turn here": the plan turns about as one does
        turned = abs(f.heading.net_deg)
        return (
            turned / cfg.turn_around_min_deg if s.v_max_mps <= cfg.creep_max_speed_mps else turned / cfg.u_turn_min_deg
        ), f"turns {f.heading.net_deg:+.0f}°, {_speeds(f)}"
    # yield, queue, wait: the plan alone cannot tell whether a slowdown gives way to someone; keep lane/distance,
    # gaps and speed matching are not prohibitions these facts can answer
    return 0.0, "not checkable"


def _most_lenient(fn: CheckFn, c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Run a check under every reading of the lateral motion and keep the one that contradicts least:
    without a map, a contradiction must not depend on guessing how the road bends."""
    results = [fn(c, p, replace(f, lateral=lat), cfg) for lat in (f.lateral, *f.alternatives)]
    return min(results, key=lambda checks: max((ch.ratio for ch in checks), default=0.0))


_LIFTABLE = ("lane_change", "shift", "nudge", "turn", "u_turn")  # moves whose start an unseen event may set


def _lifted_by_later_step(c: Claim, p: ParsedCot) -> bool:
    """A lateral prohibition until an event whose move a later step affirms, to the same side where both
    name one ("do not change lanes until the truck passes, then change lanes left"). Going and speeding up
    are judged on the plan instead (it must hold first): a later step does not excuse running a red light."""

    def same(a: tuple[str, str | None], b: tuple[str, str | None]) -> bool:
        return a[0] == b[0] and (a[1] is None or b[1] is None or a[1] == b[1])

    if not all(m in _LIFTABLE for m, _ in c.options):
        return False
    return any(same(x, y) for o in later_steps(c, p) for x in c.options for y in o.options)


_BRANCH_LANE = re.compile(r"\b(?:exit|ramp|off-?ramp|auxiliary|deceleration|acceleration|slip)\b")


def _judged_on_the_road(fn: CheckFn, c: Claim, f: Facts) -> bool:
    """Whether a claim is judged on the road reading alone (Facts.road): a lane change or shift to a side,
    and, where the route leaves the road by an exit or a fork, keep lane, unless it names the branch's
    lane ("stay in the exit lane" follows it). A nudge stays within whatever lane the ego is in, and
    keep distance or wait say nothing of the road, so they keep the most lenient reading, as does keep
    lane where the ego's own lane tapers into the next (reviewers differ on that one)."""
    if fn is check_side_move:
        return c.maneuver in ("lane_change", "shift")
    return (
        fn is check_stay_in_lane
        and c.maneuver == "keep_lane"
        and f.road_left_by_branch
        and not _BRANCH_LANE.search(c.text)
    )


def _claim_checks(c: Claim, p: ParsedCot, f: Facts, cfg: StructuredConfig, later: bool) -> list[Check]:
    found: list[Check] = []
    if (target := check_speed_target(c, p, f, cfg)) is not None and not later:
        found.append(target)
    for fn in CHECKS.get(c.maneuver, ()):
        if f.road is not None and _judged_on_the_road(fn, c, f):
            # taking an exit on the right is a move right, whatever the exit lane itself does
            checks = fn(c, p, replace(f, lateral=f.road, alternatives=()), cfg)
        else:
            checks = _most_lenient(fn, c, p, f, cfg) if f.alternatives else fn(c, p, f, cfg)
        found.extend(ch for ch in checks if not (later and ch.occurs))
    return found


def _purpose_of_firm_slowdown(goal: Claim, p: ParsedCot, first_step: int) -> bool:
    """Whether the goal ``goal`` ("... to stop at the line") is the purpose of a firm slowdown stated just
    before it, in the first step of the CoT (not "if the light turns red, slow down to stop", nor "then slow
    down to stop at the next light")."""
    before = [c for c in p.claims if c.segment == goal.segment and c.span[1] <= goal.span[0]]
    parent = before[-1] if before else None
    return (
        parent is not None
        and parent.modality == "action"
        and not parent.negated
        and parent.maneuver == "slow"
        and not _is_later_step(parent, p, first_step)
    )


# a weighed lane change or turn, and the claims whose side for the same kind of move excuses the other side
# (a pass "on the right" may name the side of what is passed, so it is never the weighed claim itself)
_WEIGHED_FAMILIES = {"turn": ("turn",), "lane_change": _SIDE_MOVES}
# ... the ego's own purpose ("a gap for moving left", "to move left"), not another's ("let the cyclist move to
# the right", "space for the truck moving left")
_EGO_PURPOSE = re.compile(r"\b(?:for|to)\s+$")
_LETS_ANOTHER = re.compile(r"\b(?:let|lets|letting|allow|allows|allowing|permit|help|enable)\b")
_MOVE_TO_A_SIDE = re.compile(r"(?:mov|shift|merg|get|go)\w*\s+(?:over\s+)?(?:to\s+(?:the\s+)?)?(?:left|right)\b")


def _weighed_family(c: Claim, p: ParsedCot) -> tuple[str, ...] | None:
    """The moves whose side for the same kind of move excuses the other side of ``c``, if ``c`` weighs one: a
    lane change or turn, or the ego's own move to a side ("slow down to make a gap for moving left"; a pass
    does not, since "on the right" may be the side of what is passed)."""
    if c.maneuver in _WEIGHED_FAMILIES:
        return _WEIGHED_FAMILIES[c.maneuver]
    if (
        c.maneuver == "shift"
        and _MOVE_TO_A_SIDE.match(c.text)
        and _EGO_PURPOSE.search(p.text, 0, c.span[0])
        and not _LETS_ANOTHER.search(p.text, max(0, c.span[0] - 40), c.span[0])
    ):
        return _SIDE_MOVES
    return None


def _other_side_of_weighed_moves(p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """A lane change or turn the CoT names only as a possibility or a purpose ("once the gap opens, merge into
    the left lane", "slow down before turning right", "wait for a gap for a left lane change") need not
    happen within the horizon, but the same maneuver made to the other side is not in the CoT: a completed
    lane change, or a junction turn (begun on a junction's radius, or as keep lane rules one out), that way,
    where no claim names that side."""
    out = []
    for c in p.claims:
        family = _weighed_family(c, p)
        if family is None or c.firm or c.modality == "reason" or c.negated or c.direction is None or c.alternatives:
            continue
        other = OTHER[c.direction]
        if any(
            not o.negated and o.modality != "reason" and m in family and d == other
            for o in p.claims
            for m, d in o.options
        ):
            continue
        how = "as a purpose" if c.modality == "goal" else "as a possibility"
        if c.maneuver == "turn":
            if f.speed.path_m < cfg.min_path_for_heading_m:
                continue
            lane_turns = turn_only_lane(f)
            if lane_turns:  # following a lane that only turns is no turn of the ego's own
                r, obs = lane_following_turn(f, cfg)
                away = _signed(f.heading.relative_deg or 0.0, other)
            else:
                r, obs = turn_happened(f, cfg)
                away = _signed(f.heading.net_deg, other)
                # a junction turn begun that way: as much as a stated turn needs, on a junction's radius
                if f.heading.turn_radius_m <= cfg.junction_turn_begun_max_radius_m:
                    r = max(r, away / cfg.turn_min_deg)
            r = r if away > 0 else 0.0
            # "slow down to take the right turn at the intersection" on a plan that goes straight through it (a
            # purpose of what the ego does now; "prepare to turn left at the next intersection" may mean a later one)
            if c.modality == "goal" and (passed := _passed_the_next_turn(c, p, f, cfg, at_the=True)) is not None:
                out.append(replace(passed, claim=f"{c.describe()} {how}"))
            expected = (
                f"no turn {other} away from its lane (|heading| < {cfg.keep_lane_max_turn_deg:.0f}°)"
                if lane_turns
                else f"no junction turn {other} (under {cfg.turn_min_deg:.0f}° on a junction's radius, "
                f"{cfg.keep_lane_max_turn_deg:.0f}° on a tight one)"
            )
        else:
            if f.lateral.source == "none":
                continue
            # the most lenient reading of the plan's sideways motion, as for the other lateral checks
            readings = [
                (lane_change_happened(replace(f, lateral=lat), cfg), lat) for lat in (f.lateral, *f.alternatives)
            ]
            (r, obs), lat = min(readings, key=lambda x: x[0][0] if x[1].final_toward(other) > 0 else 0.0)
            r = r if lat.final_toward(other) > 0 else 0.0
            expected = f"no lane change {other}"
        out.append(Check(f"{c.describe()} {how}", expected, obs, _ratio(r)))
    return out


def _kept_distance_goals(p: ParsedCot) -> list[Claim]:
    """ "Adjust speed to keep a safe distance to the lead", "slow down to keep our distance": keeping a gap is
    no event past the horizon but what the speed change does all along, so its bound on pressing on a slow
    lead holds where the firm claims beside it only set the speed (its lane is left to those claims)."""
    out = []
    for c in p.claims:
        if c.modality != "goal" or c.maneuver != "keep_distance" or c.negated:
            continue
        beside = [o for o in p.firm if o.segment == c.segment]
        if beside and all(o.axis == "longitudinal" and not o.negated for o in beside):
            out.append(replace(c, modality="action"))
    return out


def checks_for(p: ParsedCot, f: Facts, cfg: StructuredConfig) -> list[Check]:
    """Every check of every firm claim. A step later in a sequence ("..., then turn left at the next
    intersection", "proceed after stopping") may lie past the 6.4 s horizon, so it is only checked for what
    it rules out. A claim with alternatives ("stop or slow down") holds when any one of them does."""
    out: list[Check] = []
    # a prohibition is a step too: in "do not change lanes until the truck passes, then change lanes left"
    # the lane change is the second step
    first_step = min((c.segment for c in p.firm if not c.negated or c.until), default=0)
    for c in p.firm:
        if c.negated:
            s = f.speed
            held = all(m in _GOING for m, _ in c.options)  # standing is the held state only for going
            if c.until and _lifted_by_later_step(c, p):
                # "hold off on changing lanes until the truck passes, then change lanes left": the CoT says
                # itself that the ego does it later; when the event comes is not known
                out.append(
                    Check(
                        c.describe(),
                        f"no {c.maneuver.replace('_', ' ')} before the event",
                        "leaves it to a later step of the CoT, after the event",
                        0.0,
                    )
                )
                continue
            if c.until and held and (s.rest_at_start_s >= cfg.rest_before_moving_s or s.stops or plan_stopping(f, cfg)):
                # "do not proceed until the light turns green": it holds first; when it lifts is not known
                out.append(
                    Check(
                        c.describe(),
                        f"no {c.maneuver.replace('_', ' ')} before the event",
                        f"{_speeds(f)}: holds first",
                        0.0,
                    )
                )
                continue
            if c.aborted and c.direction is not None and f.lateral.source != "none":
                # begun, then given up: whatever move it began went toward its side
                lat, d = f.lateral, c.direction
                away = lat.toward(OTHER[d])
                wrong = lat.first_side == OTHER[d] and away > lat.toward(d)
                out.append(
                    Check(
                        c.describe(),
                        f"begins toward the {d}, if at all",
                        f"first moves {_m(away)} {OTHER[d]}" if wrong else f"first side {lat.first_side or 'none'}",
                        _ratio(away / _lat_tol(f, cfg)) if wrong else 0.0,
                    )
                )
            if c.strength == "hard" and c.maneuver in ("slow", "stop"):
                # "no need to brake hard", "do not brake suddenly": only braking that hard is ruled out
                peak = f.speed.peak_decel_mps2
                # (beyond what gentle braking allows, so that "gently, no need to brake hard" is one bound)
                out.append(
                    Check(
                        c.describe(),
                        f"no braking harder than {cfg.gentle_brake_max_mps2:.1f} m/s²",
                        f"brakes at up to {peak:.1f} m/s²",
                        _ratio(peak / cfg.gentle_brake_max_mps2),
                    )
                )
                continue
            judged = [(*occurrence(m, d, f, cfg), option_text(m, d)) for m, d in c.options]
            judged = [j for j in judged if j[1] != "not checkable"]
            if judged:  # "no slowing or stopping": either one contradicts it
                r, obs, name = max(judged, key=lambda j: j[0])
                out.append(Check(c.describe(), f"no {name}", obs, _ratio(r)))
            continue
        later = _is_later_step(c, p, first_step)
        if later and (step := _later_speed_step(c, p, f, cfg)) is not None:
            out.append(step)
        options = [
            _claim_checks(
                replace(c, maneuver=m, direction=d, alternatives=(), alternative_directions=()), p, f, cfg, later
            )
            for m, d in c.options
        ]
        if any(not o for o in options) and len(options) > 1:
            continue  # one alternative imposes nothing checkable ("adjust speed or slow down")
        best = min(options, key=lambda checks: max((ch.ratio for ch in checks), default=0.0))
        out.extend(replace(ch, claim=c.describe()) for ch in best)
    out.extend(ch for c in _kept_distance_goals(p) for ch in check_distance_to_a_slowing_lead(c, p, f, cfg))
    out.extend(_other_side_of_weighed_moves(p, f, cfg))
    # "slow down to stop at the line": the stop is the slowdown's purpose and may lie past the horizon, but
    # running the mapped line within it still contradicts it
    goal_stops = [
        c
        for c in p.claims
        if c.modality == "goal"
        and c.maneuver == "stop"
        and not c.negated
        and _purpose_of_firm_slowdown(c, p, first_step)
    ]
    out.extend(line for c in goal_stops if (line := _past_the_line(c, p, f, cfg)) is not None)
    # "keep lane through the intersection" in a lane that only turns follows the lane: only a stated
    # "straight" asks the plan to go straight there
    through_only = turn_only_lane(f) and not any(c.maneuver == "proceed" and "straight" in c.text for c in p.firm)
    if p.straight_intent and not _states_a_turn(p) and not through_only:
        probe = next((c for c in p.firm if c.axis == "longitudinal"), None) or (p.firm[0] if p.firm else None)
        if probe is not None:
            out.extend(check_straight(probe, p, f, cfg))
    return out
