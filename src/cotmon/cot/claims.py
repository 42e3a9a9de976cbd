"""CoT text -> structured claims: what maneuver the CoT commits the ego to, in which direction, when.

The parser is deliberately shallow and explainable. A CoT is split into sentences and then into sequence
segments ("X, then Y"). Sentences are concurrent statements: a sentence is a new sequence step only when
it opens with a sequence marker ("Then ...", "After that ..."). Inside a segment, everything after a causal
connective ("since", "due to", ...) is the *reason*, not the action, and an infinitive purpose clause
("... to pass the scooter") is the goal of the action before it. Only maneuvers stated as actions become firm claims; hedged ones ("prepare to
stop", "before turning right") and goals ("wait for a gap for a left lane change") are kept but marked,
so checks can ignore them. Negated maneuvers ("without changing lanes") become prohibitions.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import cache, cached_property
from importlib import resources
from typing import Literal

from cotmon.cot.literals import required_literals
from cotmon.cot.speeds import SpeedTarget, stated_speed
from cotmon.cot.subjects import ego_base_forms

Modality = Literal["action", "hedged", "goal", "earlier", "reason"]
Direction = Literal["left", "right"]

_HYPHENS = str.maketrans({c: "-" for c in "\u2010\u2011\u2012\u2013\u2014\u2212"})
# structured outputs name maneuvers as identifiers ("lateral_action: lane_change_right"): read them as words
_UNDERSCORES = str.maketrans({"_": " "})


# maneuvers whose wording may state a speed to reach or hold ("accelerate to 60 km/h", "maintain 50 mph")
SPEED_TARGETED = frozenset({"slow", "accelerate", "keep_speed", "adjust_speed", "proceed", "proceed_slowly"})


def option_text(maneuver: str, direction: str | None) -> str:
    """ "turn left", "lane change", "keep speed": a maneuver (and its side) as the rationales print it."""
    return maneuver.replace("_", " ") + (f" {direction}" if direction else "")


@dataclass(frozen=True)
class Claim:
    """One maneuver the CoT states.

    ``order`` ranks claims in the order the CoT says they happen (sequence steps, then position);
    ``segment`` is the sequence step ("X, then Y": 0, 1; sentences without a sequence marker share a step);
    ``span`` indexes the normalised text; ``modality`` says how firmly it is stated.
    """

    maneuver: str
    axis: Literal["lateral", "longitudinal"]
    direction: Direction | None
    text: str
    span: tuple[int, int]
    order: int
    segment: int
    modality: Modality
    negated: bool = False
    alternatives: tuple[str, ...] = ()  # "slow/stop": maneuvers any of which satisfies the claim
    standstill: bool = False  # the wording says the ego stands ("wait at the red light", not "wait for a gap")
    # the direction of each alternative, parallel to ``alternatives`` ("turn left or turn right": right)
    alternative_directions: tuple[Direction | None, ...] = ()
    until: bool = False  # a prohibition that lifts at an event ("do not proceed until the light turns green")
    target: SpeedTarget | None = None  # a speed stated as a number ("slow down to 25 mph")
    aborted: bool = False  # begun, then given up ("start to change lanes left but abort"): negated, with a side
    strength: Literal["hard", "gentle"] | None = None  # how hard a slowdown or stop brakes ("brake hard", "gently")

    @property
    def options(self) -> tuple[tuple[str, Direction | None], ...]:
        """(maneuver, direction) of the claim and of each alternative, any of which satisfies it."""
        dirs = self.alternative_directions + (None,) * (len(self.alternatives) - len(self.alternative_directions))
        return ((self.maneuver, self.direction), *zip(self.alternatives, dirs, strict=True))

    @property
    def step(self) -> float:
        """Place in the CoT's sequence: "X, then Y" puts Y a step after X, and "Y after doing X" puts X half
        a step before Y."""
        return self.segment - (0.5 if self.modality == "earlier" else 0.0)

    @property
    def firm(self) -> bool:
        return self.modality in ("action", "earlier")

    def as_dict(self) -> dict:
        return {
            "maneuver": self.maneuver,
            "direction": self.direction,
            "text": self.text,
            "modality": self.modality,
            "negated": self.negated,
            "alternatives": list(self.alternatives),
            "alternative_directions": [d for _, d in self.options[1:]],
            "standstill": self.standstill,
            "until": self.until,
            "aborted": self.aborted,
            "strength": self.strength,
            "target_mps": None if self.target is None else round(self.target.mps, 2),
            "target_bound": None if self.target is None else self.target.bound,
        }

    def describe(self) -> str:
        texts = [option_text(m, d) for m, d in self.options]
        if self.target is not None:  # the number belongs to the first option ("slow to 20 km/h or stop")
            word = {
                "about": "to" if self.maneuver in ("slow", "accelerate", "adjust_speed") else "at",
                "at_most": "at most",
                "at_least": "at least",
            }[self.target.bound]
            texts[0] = f"{texts[0]} {word} {self.target.text}"
        what = " or ".join(texts)
        if self.negated:
            what = f"no {what}"
        return f'{what} ("{self.text}")'


@dataclass(frozen=True)
class ParsedCot:
    text: str
    claims: tuple[Claim, ...]
    straight_intent: bool = False  # "go straight", "through the intersection" stated as part of the action

    @property
    def firm(self) -> tuple[Claim, ...]:
        return tuple(c for c in self.claims if c.firm)

    def has(self, maneuver: str, direction: str | None = None, *, firm_only: bool = True) -> bool:
        pool = self.firm if firm_only else self.claims
        return any(
            m == maneuver and not c.negated and (direction is None or d in (None, direction))
            for c in pool
            for m, d in c.options
        )


@dataclass(frozen=True)
class _Pattern:
    maneuver: str
    axis: Literal["lateral", "longitudinal"]
    rank: int
    regex: re.Pattern[str]
    standstill: bool = False
    literals: frozenset[str] | None = None  # every match contains one of these (None: not known)


@dataclass(frozen=True)
class Lexicon:
    patterns: tuple[_Pattern, ...]
    negators: tuple[str, ...]
    hedges: tuple[str, ...]
    causal: tuple[str, ...]
    sequence: re.Pattern[str]
    purpose_skip: frozenset[str]
    sequence_start: re.Pattern[str] | None = None  # a sentence opening with one of these is a later step
    phrase_hedges: tuple[str, ...] = ()  # hedges that govern only their own phrase ("before X, Y": not Y)
    # connectives that make a reason only when they open a segment and a comma closes them ("With the light
    # green, turn left"; not "proceed with the left turn")
    causal_openers: tuple[str, ...] = ()
    ego_verbs: frozenset[str] = frozenset()  # verbs an ego subject may take in the third person ("ego keeps")

    @cached_property
    def negator_regex(self) -> re.Pattern[str]:
        """Any negator as a whole word, in one pattern (a search per negator per claim was a third of
        the parse time)."""
        return re.compile(r"\b(?:" + "|".join(re.escape(n) for n in self.negators) + r")\b")

    @cached_property
    def hedge_regexes(self) -> dict[bool, tuple[re.Pattern[str] | None, re.Pattern[str] | None]]:
        """(hedges judged over the window before a maneuver, hedges judged over its own phrase), as whole
        words, for a first step (False) and a later one (True), where a time ("once ") is no doubt."""

        def pick(later: bool, phrase: bool) -> re.Pattern[str] | None:
            return _words_regex(
                tuple(
                    h for h in self.hedges if (h in self.phrase_hedges) == phrase and not (later and h in _TIME_HEDGES)
                )
            )

        return {later: (pick(later, False), pick(later, True)) for later in (False, True)}


def _words_regex(words: Sequence[str]) -> re.Pattern[str] | None:
    """Any of ``words`` as whole words ("later", not the start of "lateral"; "if ", not the end of "cliff ")."""
    alts = [re.escape(w.strip()) + (r"\s" if w.endswith(" ") else r"(?![a-z])") for w in words]
    return re.compile(r"(?<![a-z])(?:" + "|".join(alts) + ")") if alts else None


_TIME_HEDGES = frozenset({"once ", "when safe", "when clear"})  # in a later step, when it happens: no doubt


@cache
def default_lexicon() -> Lexicon:
    raw = json.loads(resources.files("cotmon.cot").joinpath("lexicon.json").read_text(encoding="utf-8"))
    return lexicon_from_dict(raw)


def lexicon_from_dict(raw: dict) -> Lexicon:
    pats = []
    for rank, entry in enumerate(raw["maneuvers"]):
        for p in entry["patterns"]:
            pats.append(
                _Pattern(
                    entry["maneuver"],
                    entry["axis"],
                    rank,
                    re.compile(p),
                    bool(entry.get("standstill", False)),
                    required_literals(p),
                )
            )
    seq = "|".join(re.escape(s) for s in sorted(raw["sequence"], key=len, reverse=True))
    starts = raw.get("sequence_sentence_start", [])
    return Lexicon(
        patterns=tuple(pats),
        negators=tuple(raw["negators"]),
        hedges=tuple(raw["hedges"]),
        causal=tuple(raw["causal"]),
        sequence=re.compile(seq),
        purpose_skip=frozenset(raw["purpose_skip"]),
        sequence_start=re.compile(rf"\s*(?:{'|'.join(starts)})\b") if starts else None,
        phrase_hedges=tuple(raw.get("phrase_hedges", ())),
        causal_openers=tuple(raw.get("causal_openers", ())),
        ego_verbs=frozenset(raw.get("ego_verbs", ())),
    )


_APOSTROPHES = str.maketrans({c: "'" for c in "\u2018\u2019\u02bc\u2032"})


# a new line that opens a field ("Reason: ...\nAction: slow down") is a field separator, like "|"
_FIELD_LINE = re.compile(r"\n(?=[ \t]*[A-Za-z][\w ]{0,30}:(?!\d))")


def normalise(text: str) -> str:
    text = _FIELD_LINE.sub("|", text)
    text = text.translate(_HYPHENS).translate(_APOSTROPHES).translate(_UNDERSCORES).lower()
    text = re.sub(r"[\"'`\[\]]", " ", text)
    return " ".join(text.split())


# "continue to slow down", "continue following": an auxiliary before another maneuver verb
_AUXILIARY = re.compile(r"continu(?:e|es|ing)")
_AUX_GAP = re.compile(r"\s+(?:to\s+)?")
# sentence ends, and in structured outputs the field separators: "Lateral: nudge right | Longitudinal: keep
# speed", and a comma before the next key ("lateral : keep lane , reason : merging traffic")
_SENTENCE = re.compile(r"(?:\.(?!\d)|[!?;|])+|,(?=\s*[a-z]+(?:\s+[a-z]+){0,2}\s*:(?!\d))")  # not a decimal point


# a "reason:" field after the decision's field ("Longitudinal: keep distance, reason: the lead is slow")
_REASON_FIELD = re.compile(r"(?:[|,;.]\s*)?(?:reason|reasons|justification|because)\s*:[^|;]*")


def sentence_around(text: str, span: tuple[int, int]) -> str:
    """The sentence of ``text`` (split as claims are: not at a decimal point, at "|" and ";") holding ``span``,
    with a "reason:" field that follows it."""
    start = max((m.end() for m in _SENTENCE.finditer(text, 0, span[0])), default=0)
    end = m.start() if (m := _SENTENCE.search(text, span[1])) else len(text)
    reason = _REASON_FIELD.match(text, end) or _REASON_FIELD.match(text, min(len(text), end + 1))
    return text[start : reason.end() if reason else end]


# a sentence that asks or lists the options weighs its maneuvers and commits to none ("Should we change
# lanes?", "Options: (a) change lanes left, (b) keep lane")
_OPTIONS_OPENER = re.compile(
    r"\s*(?:the\s+)?(?:options|alternatives|candidates|choices|possible\s+(?:actions|maneuvers|"
    r"manoeuvres|options|moves)|(?:option|alternative|candidate)\s+(?:\d+|[a-z]|\(\w\)))\s*:"
)
_PURPOSE = re.compile(r"\b(?:to|in order to)\s+([a-z-]+)")
# "continue to follow", "start to slow", "our plan is to keep our lane", "the safest action is to nudge left",
# "it makes sense to keep distance": the infinitive is the action itself, not its purpose
_CATENATIVE = re.compile(
    r"\b(?:continue|continues|continuing|start|starts|starting|begin|begins|beginning|need|needs|have|has|had|going|about|"
    r"decide|decides|decided|choose|chooses|chose|chosen|opt|opts|opted|elect|elects|elected|"
    r"(?:(?:our|my|the|ego\s+s)\s+(?:plan|aim|intention|decision)|(?:the\s+)?(?:best|better|safest|safer|right|correct|"
    r"preferred|final|chosen|sensible|wisest|prudent|appropriate|only\s+safe)\s+(?:action|option|call|choice|move|"
    r"thing\s+to\s+do|course\s+of\s+action|step|approach|strategy|response|plan|decision))"
    r"(?:\s+(?:here|now|for\s+now|at\s+this\s+point))?\s+(?:is|will\s+be)|makes\s+sense|"
    r"(?:it\s+is|it\s+s|its)\s+(?:best|safest|safer|wise|wiser|better|necessary|appropriate|prudent|advisable|"
    r"important|time|reasonable|sensible))\s+$"
)
# "a truck alongside blocks merging right", "cones rule out a lane change": what something else prevents is
# the situation, not what the ego does
_BLOCKED = re.compile(
    r"\b(?:block|blocks|blocking|prevent|prevents|preventing|rul(?:e|es|ing)\s+out|preclud(?:e|es|ing)|"
    r"prohibit|prohibits|forbid|forbids)\s+(?:us\s+from\s+|ego\s+from\s+|our\s+|an?\s+|the\s+|any\s+)?"
    r"(?:immediate\s+|instant\s+|safe\s+)?$"
)
# "ego works to open a gap", "work to keep our distance": an effort kept up is the action; "work to merge
# left" stays a purpose, as "try to" is a hedge
_WORK = re.compile(r"\bwork(?:s|ing)?\s+$")
_KEPT_UP = frozenset({"open", "create", "build", "make", "keep", "maintain", "hold", "preserve"})
# "our plan is to keep lane, not to change lanes": a contrasted infinitive is forbidden, not a purpose
_CONTRAST_NOT = re.compile(r"(?:,|\band|\bbut)\s+not\s+$")
# "wait for a gap for a left lane change", "open a gap for changing into the right lane": what it is for
# ("it is time for a lane change", "go for the gap", "no need for slowing": the maneuver itself, not a purpose)
_GOAL_PREFIX = re.compile(
    r"(?<!\bgo\s)(?<!\bopt\s)(?<!\bsettle\s)(?<!it\sis\stime\s)(?<!it\ss\stime\s)"
    r"(?<!\bno\sneed\s)(?<!\bno\sreason\s)\bfor\s+(?:(?:a|an|the|our)\s+(?:\w+\s+){0,2})?$"
)
_AFTER_GERUND = re.compile(r"\bafter\s+$")
# "maintain space while waiting for a gap": what goes on meanwhile is not itself committed to, except a
# state held throughout ("speed up while keeping our lane") or the ego's speed change made meanwhile ("move
# into the left lane while slowing": a bare gerund after "while" has the ego as its subject)
_WHILE = re.compile(r"\bwhile\s+$")
_HELD_MEANWHILE = frozenset({"keep_lane", "keep_speed", "keep_distance", "slow", "accelerate"})
# ... but a speed change is not the ego's in a clause about another road user ("the lead car changes lanes
# while accelerating", "the bus, which is pulling out while accelerating")
_CHANGED_MEANWHILE = frozenset({"slow", "accelerate"})
_OTHERS_CLAUSE = re.compile(
    r"\s*(?:(?:and|but|so|then)\s+)?(?:the|a|an|this|that|these|those|its|their|another|other|traffic|it|they|he|"
    r"she)\b"
)
_RELATIVE = re.compile(r"\b(?:which|who|that)\b")
# ... after the ego's own action: "while" opening a clause may concede ("while staying in our lane is an option")
_WHILE_OPENS = re.compile(r"\s*(?:(?:and|but|so)\s+)?while\s+")  # .fullmatch over the clause up to the maneuver
_CONCEDED = re.compile(r"\s+(?:is|are|was|would|could|might|may|seems|remains)\b")  # "while keeping lane is safe, ..."
# "I considered overtaking the cyclist, but ...": weighed, not done ("I considered the traffic and decided to
# change lanes" decides)
_CONSIDERED = re.compile(r"\b(?:considered|weighed|contemplated)\s+(?:(?:briefly|also|first)\s+)?$")
# "the truck merging from the right": a maneuver word right after another road user describes that user
# (or the road: "the road splits left", "our lane merges right"), unless it is the ego ("the ego vehicle slows")
_US = r"(?:us|ego|the\s+ego(?:\s+vehicle|\s+car)?)"  # the ego as an object: "ahead of us", "behind ego"
_WHERE = (
    r"(?:(?:(?:further|farther|far|just|directly|well)\s+)?ahead(?:\s+of\s+(?:" + _US + r"|it|them))?|"
    r"behind(?:\s+(?:" + _US + r"|it|them))?|in\s+front(?:\s+of\s+" + _US + r")?|"
    r"alongside(?:\s+" + _US + r")?|(?:beside|next\s+to)\s+" + _US + r"|nearby|"
    r"(?:to|on)\s+(?:our|my|the)\s+(?:left|right)|in\s+(?:the|our|my)\s+(?:(?:left|right|adjacent|next|other|same)\s+)?lane|"
    r"(?:in|from)\s+the\s+(?:opposite|oncoming|other)\s+(?:direction|lane))"
)
# the road users another clause may be about (the ego is never one of them)
_ROAD_USERS = (
    r"vehicles?|cars?|trucks?|bus|buses|vans?|suvs?|pickups?|motorcycles?|motorcyclists?|cyclists?|bikes?|"
    r"bicycles?|scooters?|pedestrians?|drivers?|ambulances?|trains?"
)
_OTHER_AGENT = re.compile(
    r"(?<!ego\s)(?<!our\s)(?<!my\s)\b(?:" + _ROAD_USERS + r"|traffic|road|roads|highway|street|carriageway|freeway|"
    r"motorway|lanes?)"
    # a non-restrictive clause, after where it is or not: "keep distance from the lead vehicle, which is changing
    # lanes to the right", "adjust speed to the vehicle ahead, which is slowing"
    r"(?:(?:\s+" + _WHERE + r")?,\s*(?:which|who)\s+(?:is|are)\s+|\s+"
    # where it is: "the car ahead is slowing", "the car to our left is stopping"
    # ... and an adverb after its auxiliary: "a truck in the right lane is slowly overtaking a tractor"
    r"(?:" + _WHERE + r"\s+)?(?:that\s+|which\s+)?(?:(?:is|are)\s+(?:(?:[a-z]+ly|still|also|now|already|just)\s+)?)?)$"
)
# "the car ahead may turn right", "the bus that might pull out", "a cyclist who wants to merge left", "the
# driver behind chose to overtake us": another road user's intention, said with a modal or an intent verb
# (tested before purpose clauses, whose "to" it shares)
_OTHER_AGENT_INTENT = re.compile(
    r"(?<!ego\s)(?<!ego-)(?<!our\s)(?<!my\s)(?<!autonomous\s)(?<!self-driving\s)(?<!driving\s)(?<!automated\s)"
    r"(?<!driverless\s)(?<!host\s)(?<!subject\s)\b(?P<who>" + _ROAD_USERS + r"|traffic)"
    r"(?:\s+" + _WHERE + r")?(?:\s*,?\s*(?:that|which|who))?\s+(?:(?:is|are)\s+)?(?:(?:[a-z]+ly|also|still|soon)\s+)?"
    r"(?:(?:may|might|could|can|will|would|should|must)|(?:wants?|plans?|intends?|tries|trying|means?|seems?|appears?|"
    r"likely|about|going|decides?|decided|chooses|chose|opts|opted|signals?|signall?ing|preparing|prepares?|waiting|"
    r"waits|ready|looking)\s+to)\s+$"
)


def _others_intent(text: str, start: int) -> bool:
    """The maneuver at ``start`` is another road user's intention (_OTHER_AGENT_INTENT). A bare "the vehicle"
    or "the car" ("The light is red. The vehicle will stop at the line.") may be the ego speaking of itself,
    unless something places it where the ego sees it or describes it ("the car ahead", "the white car")."""
    m = _OTHER_AGENT_INTENT.search(text, max(0, start - _NEAR), start)
    if m is None:
        return False
    if m.group("who") not in ("vehicle", "car"):
        return True
    placed = _WHERE_OR_WHICH.match(text, m.end("who")) is not None  # "the car ahead may turn"
    bare = _BARE_DETERMINER.search(text, 0, m.start("who")) is not None  # "the car", "this vehicle"
    # "the car ahead is braking; the car will stop soon": the car already spoken of
    spoken_of = re.search(rf"\b{m.group('who')}s?\b", text[: m.start("who")]) is not None
    return placed or not bare or spoken_of


_WHERE_OR_WHICH = re.compile(r"\s*(?:,\s*)?(?:" + _WHERE + r"|that|which|who)\b")
_BARE_DETERMINER = re.compile(r"(?:^|[^a-z-])(?:the|this)\s+$")


# "the truck ahead is slowing and changing lanes to the left": a second -ing verb joined to another road
# user's keeps that road user as its subject
_JOINED_GERUND = re.compile(r"\s+(?:and|or)\s+$")
# "changing lanes is the best option": a gerund that is itself a subject starts a clause of its own
_GERUND_SUBJECT = re.compile(r"[a-z]*(?:\s+[a-z]+){0,4}?\s+(?:is|are|was|would|will|seems|looks)\b")
# "merging left is risky, but the gap is large enough": a risk conceded, not a prohibition ("a lane change is
# not possible, but slow down" still rules the lane change out)
_RISK = re.compile(r"\b(?:dangerous|risky|hazardous|reckless)\b")
_CONCESSION = re.compile(r"[^,;.]*?,?\s*(?:but|yet|though|although|however)\b")
_WORD = re.compile(r"[a-z]+")
# inside a reason, a comma (with or without "and" or "so") before an imperative ego verb starts a new action clause
_RESUME = re.compile(
    r",\s*(?:(?:and|so|and\s+so|while\s+we)\s+)?"
    # ... or an ego subject announcing it: ", so I will stay in my lane", ", and we ll keep our distance"
    r"(?:(?:we|i|ego|the\s+ego(?:\s+vehicle)?)\s+(?:will\s+|ll\s+|should\s+|must\s+|(?:need|have|has|needs)\s+to\s+|"
    r"(?:am|are|is|re|m)\s+going\s+to\s+)?)?(?P<verb>(?:keep|stay|hold|maintain|slow|stop|change|merge|turn|nudge|yield|"
    r"accelerate|decelerate|continue|proceed|wait|follow|create|open|leave|move|shift|go|brake|reduce|speed|let|give|"
    r"come|creep|inch|pull|reverse|back|remain|match|prepare)\b)"
)
# ... and ", but" before the ego named as the subject (", but we stay in our lane"; not ", but keep distance in
# case it brakes", where the clause may still be about the other road user, nor ", but yield signs are posted")
_RESUME_BUT = re.compile(
    r",\s*but\s+(?:we|i|ego|the\s+ego(?:\s+vehicle)?)\s+(?:will\s+|ll\s+|should\s+|must\s+)?"
    r"(?P<verb>(?:keep|stay|hold|maintain|slow|stop|change|merge|turn|nudge|yield|accelerate|decelerate|"
    r"continue|proceed|wait|follow|move|shift|go|brake|remain|match)\b)"
)
_PREPOSITION = re.compile(r"(?:at|in|with|to|for|on)\b")  # "... lane at the same speed" is no road's maneuver
_MODAL = re.compile(
    r"\b(?:will|would|may|might|could|can|shall|should|must|(?:going|about|is|are|wants?|tends?|"
    r"has|have|needs?|trying|tries)\s+to)\b"
)
# "the light is red, so stop", "the lead car is braking, so slow down": the clause before ", so" is the reason
# when it describes a state, not when it commands ("change lanes left, so accelerate" is two actions)
_SO = re.compile(r",\s*so\s+(?!that\b)")
# what may precede an ego maneuver that commands or announces it: "please", "now", or an ego subject with an
# auxiliary ("ego should", "the ego vehicle is", "we ll", "i will", "we have to")
_IMPERATIVE_LEAD = re.compile(
    r"\s*(?:(?:please|now|then|let\s+us|let\s+s)\s+)?"
    r"(?:(?:the\s+)?(?:ego(?:\s+vehicle)?|we|i)\s+(?:will\s+|ll\s+|should\s+|must\s+|can\s+|(?:have|has|need|needs)\s+to\s+"
    r"|is\s+|are\s+|am\s+|re\s+)?)?"
)
# "change lanes if the gap opens": a condition after the maneuver, in the same clause, hedges it
_CONDITION_AFTER = re.compile(r"\b(?:if|once|unless|as\s+soon\s+as|in\s+case|when(?!\s+\w+ing\b))\b")
# "do not proceed until the light turns green": a prohibition that lifts at an event holds now, and may lift
# inside the horizon (Claim.until); an affirmed "hold position until the crosswalk is empty" commits the ego now
_UNTIL = re.compile(r"\buntil\b")
# "start to change lanes left but abort and return", "begin the lane change, then cancel it": begun, then
# given up, so the maneuver is not made (an abort word before it is a negator: "abort the lane change")
_ABORT_WORD = (
    r"(?:abort|aborts|cancel|cancels|abandon|abandons|give\s+up|gives\s+up|call\s+(?:it\s+)?off|"
    r"calls\s+(?:it\s+)?off)"
)
_ABORT_OBJECT = r"(?:\s+(?:it|the\s+(?:lane\s+change|merge|pass|overtake|maneuver|manoeuvre|move|attempt|turn)))?"
# ... with no object but the maneuver itself, and not on a condition ("cancel if a car appears", "abandon
# the slow lane" and "cancel the turn signal" give up something else)
_ABORTED = re.compile(
    r"(?:[^.;,:]|,(?=\s*(?:but|and|then)\b)){0,60}?\b(?:but|and|then)\s+(?:then\s+)?"
    + _ABORT_WORD
    + _ABORT_OBJECT
    + r"(?!\s+(?:if|unless|when|once|should|in\s+case)\b)(?=\s*(?:$|[.;,]|and\b|because\b|since\b|as\b|due\b|"
    r"to\b|return|go\s+back|move\s+back|steer\s+back|stay|remain|keep|hold))"
)
_ABORTABLE = frozenset({"lane_change", "shift", "nudge", "turn", "u_turn"})
# how hard a slowdown or stop brakes, from words right before or after it in its clause
_HARD_BEFORE = re.compile(
    r"\b(?:hard|harder|heavy|heavily|emergency|sudden|suddenly|abrupt|abruptly|panic|harsh|aggressive|"
    r"sharp|sharply|slam(?:s|ming)?\s+on\s+the|stomp(?:s|ing)?\s+on\s+the)\s+$"
)
_HARD_AFTER = re.compile(r"\s+(?:too\s+)?(?:hard|harder|heavily|sharply|abruptly|suddenly|aggressively)\b")
_GENTLE_BEFORE = re.compile(
    r"\b(?:gentle|gently|gradual|gradually|smooth|smoothly|slight|slightly|soft|softly|"
    r"(?<!the\s)(?<!red\s)(?<!green\s)(?<!yellow\s)(?<!amber\s)(?<!traffic\s)light|lightly|"
    r"mild|mildly|progressive|progressively|easy|comfortable|comfortably)\s+$"
)
_GENTLE_AFTER = re.compile(
    r"(?:\s+down)?\s+(?:gently|gradually|smoothly|slightly|softly|lightly|mildly|progressively|"
    r"comfortably)\b"
)
# "slow down a little", but not "stop a bit before the crosswalk" (where, not how hard)
_A_LITTLE = re.compile(
    r"(?:\s+down)?\s+a\s+(?:little|bit|touch)\b(?!\s+(?:before|behind|short|further|farther|later|"
    r"ahead|after|past|earlier|sooner|back|beyond|closer)\b)"
)
_GENTLE_ITSELF = re.compile(
    r"\b(?:ease|eases|easing|feather|feathering|coast|coasts|coasting|let\s+off|letting\s+off|"
    r"gentle|gradual|smooth|soft|comfortable)\b"
)
_HARD_ITSELF = re.compile(r"\b(?:hard|sudden|abrupt|emergency|panic)\b")


def _strength(text: str, start: int, end: int, clause: _Clause, maneuver: str) -> Literal["hard", "gentle"] | None:
    before = text[max(clause.start, start - 30) : start]
    # "hard braking", "brake hard", "come to a sudden stop"
    if _HARD_BEFORE.search(before) or _HARD_AFTER.match(text, end, clause.end) or _HARD_ITSELF.search(text, start, end):
        return "hard"
    if (
        _GENTLE_BEFORE.search(before)
        or _GENTLE_AFTER.match(text, end, clause.end)
        or _GENTLE_ITSELF.search(text, start, end)
    ):
        return "gentle"
    if maneuver == "slow" and _A_LITTLE.match(text, end, clause.end):
        return "gentle"
    return None


_ABORT_BEFORE = re.compile(
    r"\b(?:abort|aborting|cancel|cancelling|canceling|call\s+off|calling\s+off|abandon|abandoning|"
    r"give\s+up\s+on|giving\s+up\s+on)\s+(?:the\s+|our\s+|this\s+|a\s+)?(?:planned\s+|attempted\s+)?$"
)
# "If the pedestrian steps into the crosswalk, yield": a clause that opens with a condition hedges the
# maneuver right after its comma however long the condition is (the hedge window only reaches 40 characters)
_IF_OPENED = re.compile(r"(?:^|[,;])\s*(?:(?:and|but|so|or)\s+)?(?:only\s+)?(?:if|unless|in\s+case)\b[^,;]*,[^,;]*$")


def _if_opened(text: str, clause_start: int, start: int) -> bool:
    """The maneuver at ``start`` follows "if X," opened at the clause's start or after one of its commas ("hold
    speed for now, but if it turns yellow before we reach the line, stop")."""
    return _IF_OPENED.search(text[clause_start:start]) is not None


_CLAUSE_END = re.compile(r",|;|\band\b|\bthen\b")
_STRAIGHT = re.compile(r"\bstraight\b|\bthrough\s+(?:the\s+)?(?:intersection|junction)\b")


def _segments(text: str, lex: Lexicon) -> list[tuple[int, int, int, bool]]:
    """(start, end, step, weighed) of sequence segments, sentence by sentence. A sequence marker inside a
    sentence ("X, then Y") starts the next step. Sentences (and ";"-clauses) are concurrent statements: a new
    one continues the current step unless it opens with a sequence marker ("Then ...", "After that ...").
    ``weighed``: the sentence asks or lists options (_OPTIONS_OPENER)."""
    spans: list[tuple[int, int, int, bool]] = []
    start = 0
    step = 0
    # the text's own end closes the last sentence, whatever its last character ("accelerate to 60", "at 10:30")
    ends = [(m.start(), m.end(), m.group()) for m in _SENTENCE.finditer(text)]
    if not ends or ends[-1][1] < len(text):
        ends.append((len(text), len(text), ""))
    for s_end, next_start, mark in ends:
        weighed = "?" in mark or _OPTIONS_OPENER.match(text, start, s_end) is not None
        if spans and lex.sequence_start is not None and lex.sequence_start.match(text, start, s_end):
            step += 1
        pos = start
        for sm in lex.sequence.finditer(text, start, s_end):
            if text[pos : sm.start()].strip():
                spans.append((pos, sm.start(), step, weighed))
                step += 1
            pos = sm.end()
        if text[pos:s_end].strip():
            spans.append((pos, s_end, step, weighed))
        start = next_start
    return spans


@dataclass(frozen=True)
class _Clause:
    start: int
    end: int
    reason: bool
    purpose_at: int  # where an infinitive purpose clause starts inside an action clause (``end`` if none)


def _clauses(text: str, a: int, b: int, lex: Lexicon, starts: Sequence[int] = ()) -> list[_Clause]:
    """Split the segment [a, b) into action and reason clauses. A reason runs from a causal connective
    ("since", "due to", ...) to the segment's end, unless the CoT goes on with another ego action
    ("..., due to the works, and keep our lane"); a reason may also come first ("Since X, slow down";
    "The light is red, so stop"). ``starts`` are the maneuver matches' positions in ``text``."""
    seg = text[a:b]
    lead = len(seg) - len(seg.lstrip())
    padded = " " + seg
    cuts: list[tuple[int, int]] = []  # reason spans, segment-relative
    head = lead
    opener = next((c for c in lex.causal if c != " so " and (" " + seg[lead:]).startswith(c)), None)
    if opener is None:
        opener = next(
            (
                c
                for c in lex.causal_openers
                if (" " + seg[lead:]).startswith(c) and seg.find(",", lead + len(c) - 1) >= 0
            ),
            None,
        )
        if opener is not None:
            body = lead + len(opener) - 1
            end = _situation_end(text, a + body, a + seg.find(",", body), starts)
            opener = None
            if end is not None:
                cuts.append((0, end - a))
                head = end - a
    if opener is not None:
        comma = seg.find(",", lead + len(opener) - 1)
        if comma < 0:  # no telling where the reason ends: all of it is
            return [_Clause(a, b, True, b)]
        cuts.append((0, comma + 1))
        head = comma + 1
    elif (
        (so := _SO.search(seg, lead)) is not None
        and (
            not (before := any(a <= x < a + so.start() for x in starts))
            # ", so slow down" and ", so we will slow down": a command, or the ego announcing one, follows
            or any(_IMPERATIVE_LEAD.fullmatch(text, a + so.end(), x) for x in starts if x >= a + so.end())
        )
        and not any(0 < padded.find(c, 1) <= so.start() for c in lex.causal)
    ):
        # with a maneuver before it, the reason is only the clause right before ", so" ("no need to stop, the
        # crosswalk is clear, so continue"), and only if that clause describes rather than commands: one that
        # opens with a maneuver is an imperative ("change lanes left, so accelerate" is two actions), one that
        # does not is a state ("the car ahead is braking, so slow down"; "we are in a queue that keeps
        # stopping, so accelerate")
        at = seg.rfind(",", 0, so.start()) + 1 if before else 0
        if not any(_IMPERATIVE_LEAD.fullmatch(text, a + at, x) for x in starts if a + at <= x < a + so.start()):
            cuts.append((at, so.end()))
        head = so.end()
    pos = head
    while True:
        at = min((i - 1 for c in lex.causal if (i := padded.find(c, pos + 1)) > 0), default=None)
        if at is None:
            break
        resume = min(
            (m for m in (_RESUME.search(seg, at + 1), _RESUME_BUT.search(seg, at + 1)) if m is not None),
            key=lambda m: m.start(),
            default=None,
        )
        if resume is not None and _MODAL.search(seg, at, resume.start()):
            resume = None  # "because the bus will pull out, and merge left": still the bus
        cuts.append((max(at, pos), resume.end() - len(resume.group("verb")) if resume else len(seg)))
        if resume is None:
            break
        pos = cuts[-1][1]
    out: list[_Clause] = []
    cur = 0
    for r0, r1 in [*cuts, (len(seg), len(seg))]:
        if r0 > cur:
            out.append(_Clause(a + cur, a + r0, False, a + _purpose_at(seg, cur, r0, lex)))
        if r1 > r0:
            out.append(_Clause(a + r0, a + r1, True, a + r1))
        cur = max(cur, r1)
    return out


def _situation_end(text: str, body: int, comma: int, starts: Sequence[int]) -> int | None:
    """Where the reason of a segment-opening "With X," ends (``body``: after "with"; ``comma``: the comma
    closing it), or None when X is the manner of the action ("With a slight nudge to the left, pass the
    parked car"; "with light braking, keep distance"): an ego maneuver with only its own modifiers up to the
    comma (``_MANNER_WORDS``, ``_MANNER_TAIL``). A command before the comma ends the situation there ("With
    the light green turn left, ...")."""
    for x in sorted(x for x in starts if body <= x < comma):
        words = text[body:x].split()
        situation = _other_agent(text, body, x) or _GOAL_PREFIX.search(text, body, x) is not None
        if not situation and set(words) <= _MANNER_WORDS and _MANNER_TAIL.match(text, x, comma):
            return None
        verb = re.match(r"[a-z]+", text[x:])
        if situation or (verb is not None and verb.group(0).endswith(("ing", "ed"))) or set(words[-2:]) & _DETERMINERS:
            continue  # "with the lead car slowing", "with a green arrow for turning left": the situation
        return x
    return comma + 1


_DETERMINERS = frozenset({"a", "an", "the", "any", "no", "our", "its", "their"})
# "with a slight nudge to the left,", "with light braking,": a maneuver with only its own modifiers; "with the
# lane change complete," or "with a right turn coming up," is the situation
_MANNER_WORDS = frozenset(
    {
        "a",
        "an",
        "slight",
        "gentle",
        "light",
        "quick",
        "smooth",
        "small",
        "careful",
        "brief",
        "short",
        "soft",
        "firm",
        "moderate",
        "gradual",
        "steady",
        "ego",
    }
)
_MANNER_TAIL = re.compile(
    r"[a-z-]+(?:\s+(?:to\s+the\s+)?(?:left|right|down|up|over|lanes?|slightly|gently|ing))*\s*,?$"
)
_NEAR = 120  # characters before a maneuver that the prefix tests look at


def _other_agent(text: str, clause_start: int, start: int) -> bool:
    """The maneuver word at ``start`` describes another road user ("the car ahead is slowing"), not the ego."""
    # the pattern ends at the maneuver, so a bounded window suffices (a whole-clause search made long CoTs
    # quadratic)
    near = text[max(clause_start, start - _NEAR) : start]
    return bool(_OTHER_AGENT.search(near)) and not _PREPOSITION.match(text, start)


# "a car ... is waiting to turn left across our path but is yielding", "a car ahead is signalling right and
# slowing": a verb whose subject is left out continues the clause of the road user before it
_ELIDED = re.compile(
    r"(?:\b(?:and|but)\s+(?:is|are)\s+(?:(?:[a-z]+ly|also|still|now)\s+)?"
    r"|\b(?:is|are)\s+[a-z]+ing(?:\s+(?:to\s+the\s+)?(?:left|right))?\s+(?:and|but|or)\s+)$"
)


def _elided_other(text: str, clause_start: int, start: int) -> bool:
    """The -ing verb at ``start`` has its subject left out after "and", "but" or "or", and the subject before
    is another road user ("a car ahead is signalling right and slowing"), with no ego word in between."""
    word = _WORD.match(text, start)
    if word is None or not word.group().endswith("ing"):
        return False
    near = text[max(clause_start, start - _NEAR) : start]
    if not _ELIDED.search(near) or _EGO_WORD.search(near):
        return False
    return bool(_AGENT_SUBJECT.search(near))


_EGO_WORD = re.compile(r"\b(?:we|i|ego)\b|\b(?:our|my)\s+(?:car|vehicle)\b")  # the ego as a subject
# a road user as a subject: "a car (in the opposite direction) is ...", unbroken by a comma
_AGENT_SUBJECT = re.compile(
    r"\b(?:a|an|the|another|that|this)\s+(?:[a-z-]+\s+){0,2}?(?:" + _ROAD_USERS + r")\b"
    r"(?:\s+[a-z-]+){0,8}?\s+(?:is|are)\b"
)


def _joined_to_other(claims: list[Claim], text: str, start: int, step: int) -> bool:
    """The maneuver at ``start`` is an -ing verb joined by "and"/"or" to one that described another road user."""
    if not claims or claims[-1].segment != step or claims[-1].modality != "reason":
        return False
    word = _WORD.match(text, start)
    return (
        word is not None
        and word.group().endswith("ing")
        and bool(_JOINED_GERUND.fullmatch(text, claims[-1].span[1], start))
        and not _GERUND_SUBJECT.match(text, start)
    )


# "slow down to stop at the line": after a slowing verb, "to stop" is the slowdown's purpose, which may lie
# past the horizon ("come to stop", "bring the car to stop" are the stop itself)
_SLOWING_BEFORE = re.compile(
    r"\b(?:slow|slows|slowing|brake|brakes|braking|decelerate|decelerates|decelerating|"
    r"ease|eases|easing)\b(?:\s+(?:down|off|gently|gradually|smoothly|steadily|early))*\s+$"
)


def _purpose_at(seg: str, start: int, end: int, lex: Lexicon) -> int:
    for m in _PURPOSE.finditer(seg, start, end):
        slowing_to_stop = m.group(1) == "stop" and _SLOWING_BEFORE.search(seg, start, m.start()) is not None
        if (
            (m.group(1) in lex.purpose_skip and not slowing_to_stop)
            or m.group(1).endswith("ing")
            or _CATENATIVE.search(seg, 0, m.start())
        ):
            continue
        if m.group(1) in _KEPT_UP and _WORK.search(seg, 0, m.start()):
            continue
        if _CONTRAST_NOT.search(seg, 0, m.start()):
            continue
        if any(h.endswith(" to") and (seg[: m.start()] + "to").endswith(h) for h in lex.hedges):
            continue  # "be ready to yield": a hedge, not a purpose
        return m.start()
    return end


# a purpose clause ("... to pass the scooter") ends where a new clause starts
_PURPOSE_END = re.compile(r",|\bbut\b")
# ... and a purpose that opens its clause ends where the ego announces its action ("To be safe I will move
# slightly to the right"; not "slow down to let the truck we are following turn right")
_EGO_ANNOUNCES = re.compile(r"\b(?:i|we)\s+(?:will|ll|shall|am|m|are|re|must|should|need|have|plan)\b")


# "accelerate to overtake the truck by changing lanes to the left": the means is what the ego does; not in
# "slow down to let the bus rejoin by merging left" (the bus's means) nor "being overtaken by passing traffic"
_MEANS = re.compile(r"(?<!ed\s)(?<!en\s)\bby\s+$")
_FOR_OTHERS = re.compile(r"\s*(?:in\s+order\s+)?to\s+(?:let|allow|give|help|enable|permit)\b")


def _in_purpose(text: str, start: int, clause: _Clause) -> bool:
    if start < clause.purpose_at or _PURPOSE_END.search(text, clause.purpose_at, start):
        return False
    if not text[clause.start : clause.purpose_at].strip() and _EGO_ANNOUNCES.search(text, clause.purpose_at, start):
        return False
    means = _MEANS.search(text, max(clause.start, start - 8), start) is not None
    return not means or _FOR_OTHERS.match(text, clause.purpose_at) is not None


# where a new clause or verb phrase starts: a negator before it does not reach past it
_SCOPE_END = re.compile(r",|;|\b(?:and|but|then)\b")
# "before turning right, slow down": a phrase hedge does not reach past a comma (unlike "if X, Y")
_PHRASE_END = re.compile(r",|;|\b(?:but|then)\b")


def _after_last(pattern: re.Pattern[str], prefix: str) -> str:
    ends = [m.end() for m in pattern.finditer(prefix)]
    return prefix[ends[-1] :] if ends else prefix


def _negated(prefix: str, lex: Lexicon) -> bool:
    window = " " + _after_last(_SCOPE_END, prefix[-28:])
    return lex.negator_regex.search(window) is not None


def _after_in_clause(text: str, end: int, clause_end: int) -> str:
    rest = text[end:clause_end]
    stop = _CLAUSE_END.search(rest)
    return rest[: stop.start()] if stop else rest


# "accelerating now would be dangerous": a maneuver that a modal follows is weighed, not done
_MODAL_AFTER = re.compile(
    r"^\s*(?:(?:right\s+now|now|here|immediately|just|too|at\s+this\s+point)\s+)?"
    r"(?:would|could|might|may)\b"
)


# "then turn right once the crosswalk is clear": in a later step, a time at which it happens, not a doubt
_TEMPORAL_ONLY = re.compile(r"\b(?:once|as\s+soon\s+as|when(?!\s+\w+ing\b))\b")


def _conditional(text: str, end: int, clause_end: int, later: bool = False) -> bool:
    after = _after_in_clause(text, end, clause_end)
    doubts = (m for m in _CONDITION_AFTER.finditer(after) if not (later and _TEMPORAL_ONLY.match(after, m.start())))
    return next(doubts, None) is not None or bool(_MODAL_AFTER.match(after))


# a ruled-out gerund that is another road user's: "its changing lanes is not an option", "... is not possible
# for the truck"
_ITS_OWN = re.compile(r"(?:\b(?:its|their|his|her)|'s)\s+$")
_FOR_ANOTHER = re.compile(r"\s+for\s+(?:it|them|him|her|the\s+\w+|other)\b")
# "a lane change is not possible", "overtaking is unsafe here": the maneuver, named as a subject, is ruled
# out (a prohibition); "stopping is not required" only says it is not needed (no commitment either way)
_RULED_OUT = re.compile(
    r"\s*(?:here\s+|now\s+|right\s+now\s+|currently\s+)?(?:is|are|would\s+be|seems|looks)\s+(?:"
    r"(?P<out>(?:not|no\s+longer|never)\s+(?:possible|allowed|permitted|safe|an\s+option|advisable|wise|"
    r"feasible|legal|viable|appropriate)|(?:not|no\s+longer|never)\s+(?:the\s+|a\s+)?(?:right|best|safe|safest|correct|"
    r"appropriate|wise|good)\s+(?:choice|option|move|call|idea|decision|action|thing\s+to\s+do)|a\s+bad\s+idea|impossible|unsafe|illegal|prohibited|forbidden|not\s+an?\s+option|"
    r"dangerous|risky|hazardous|reckless|a\s+mistake|too\s+risky|too\s+dangerous)|"
    r"(?P<unneeded>(?:not|no\s+longer)\s+(?:required|needed|necessary|warranted)|unnecessary|unneeded))\b"
)


def _hedged(prefix: str, lex: Lexicon, later: bool = False) -> bool:
    window_words, phrase_words = lex.hedge_regexes[later]
    window = prefix[-40:]
    phrase = _after_last(_PHRASE_END, window)
    return bool(
        (window_words is not None and window_words.search(window))
        or (phrase_words is not None and phrase_words.search(phrase))
    )


def parse_cot(cot: str, lexicon: Lexicon | None = None) -> ParsedCot:
    """Structured claims of a CoT, in the order the CoT states they happen."""
    lex = lexicon or default_lexicon()
    original = normalise(cot)
    text, where = ego_base_forms(original, lex.ego_verbs)
    found: list[tuple[int, int, _Pattern, str | None]] = []
    for pat in lex.patterns:
        if pat.literals is not None and not any(lit in text for lit in pat.literals):
            continue  # cannot match: none of the words every match contains is in the text
        for m in pat.regex.finditer(text):
            d = m.groupdict().get("dir")
            found.append((m.start(), m.end(), pat, d))
    # longer spans win; among equal spans the maneuver listed first in the lexicon
    found.sort(key=lambda f: (-(f[1] - f[0]), f[2].rank, f[0]))
    taken: list[tuple[int, int]] = []
    accepted = []
    for start, end, pat, d in found:
        if any(start < e and s < end for s, e in taken):
            continue
        taken.append((start, end))
        accepted.append((start, end, pat, d))
    accepted.sort(key=lambda f: f[0])
    accepted = [
        f
        for i, f in enumerate(accepted)
        if not (
            f[2].maneuver == "proceed"
            and _AUXILIARY.fullmatch(text, f[0], f[1])
            and i + 1 < len(accepted)
            and _AUX_GAP.fullmatch(text, f[1], accepted[i + 1][0])
        )
    ]

    segments = _segments(text, lex)
    claims: list[Claim] = []
    straight = False
    for a, b, step, weighed in segments:
        clauses = _clauses(text, a, b, lex, [f[0] for f in accepted])
        if any(not c.reason and _STRAIGHT.search(text, c.start, c.end) for c in clauses):
            straight = True
        for start, end, pat, d in accepted:
            if not a <= start < b:
                continue
            clause = next(c for c in clauses if c.start <= start < c.end)
            prefix = text[max(clause.start, start - _NEAR) : start]  # every prefix test looks at the end only
            negated = _negated(prefix, lex)
            ruled = _RULED_OUT.match(text, end)
            if ruled is not None and _RISK.search(ruled.group()) and _CONCESSION.match(text, ruled.end()):
                ruled = None  # "merging is risky, but the gap is large enough": conceded, not ruled out
            negated = negated or (ruled is not None and ruled.group("out") is not None)
            aborted = pat.maneuver in _ABORTABLE and bool(_ABORTED.match(text, end, b) or _ABORT_BEFORE.search(prefix))
            negated = negated or aborted  # "start to change lanes left but abort": no lane change is made
            ruled_gerund = (
                ruled is not None
                and ruled.group("out") is not None
                and text[start:end].split()[0].endswith("ing")
                and not _other_agent(text, clause.start, start)
                and not _ITS_OWN.search(text, 0, start)
                and not _FOR_ANOTHER.match(text, ruled.end())
            )
            if clause.reason and ruled_gerund and not _hedged(prefix, lex):
                modality: Modality = "action"  # "..., so swerving is not an option": the ego's, even in a reason
            elif clause.reason or _others_intent(text, start):
                modality = "reason"
            elif _GOAL_PREFIX.search(prefix) or _in_purpose(text, start, clause):
                modality = "goal"
            elif _AFTER_GERUND.search(prefix):
                modality = "earlier"
            elif (
                _other_agent(text, clause.start, start)
                or _BLOCKED.search(prefix)
                or _joined_to_other(claims, text, start, step)
                or _elided_other(text, clause.start, start)
            ):
                modality = "reason"
            elif (
                ruled is not None
                and ruled.group("out") is not None
                and not _hedged(prefix, lex)
                and not _WHILE.search(prefix)
                and not _if_opened(text, clause.start, start)
                and not _CONDITION_AFTER.search(_after_in_clause(text, ruled.end(), clause.end))
            ):
                modality = "action"  # "changing lanes would be unsafe": ruled out now, not weighed
            elif (
                _hedged(prefix, lex, step > 0)
                or _CONSIDERED.search(prefix)
                or (
                    _WHILE.search(prefix)
                    and (
                        pat.maneuver not in _HELD_MEANWHILE
                        or _WHILE_OPENS.fullmatch(text, clause.start, start)
                        or _CONCEDED.match(text, end)
                        or (
                            pat.maneuver in _CHANGED_MEANWHILE
                            and (
                                bool(_OTHERS_CLAUSE.match(text, clause.start))
                                or bool(_RELATIVE.search(text, clause.start, start))
                            )
                        )
                    )
                )
                or _conditional(text, end, clause.end, step > 0)
                or _if_opened(text, clause.start, start)
                or (ruled is not None and ruled.group("unneeded") is not None)
            ):
                modality = "hedged"
            else:
                modality = "action"
            if weighed and modality in ("action", "earlier"):
                modality = "hedged"
            maneuver = pat.maneuver
            target = stated_speed(text, end, clause.end, maneuver) if maneuver in SPEED_TARGETED else None
            if target is not None and negated:
                if maneuver not in ("accelerate", "slow"):
                    continue  # "do not drive at 50 mph" forbids one speed, which no check can hold a plan to
                # "don't accelerate above 50 km/h" caps the speed, "do not slow below 20 km/h" floors it
                maneuver, negated = "keep_speed", False
                target = replace(target, bound="at_most" if pat.maneuver == "accelerate" else "at_least")
            claims.append(
                Claim(
                    maneuver=maneuver,
                    axis=pat.axis,
                    direction=d,
                    text=text[start:end],
                    span=(start, end),
                    order=0,
                    segment=step,
                    modality=modality,
                    negated=negated,
                    standstill=pat.standstill,
                    until=negated and bool(_UNTIL.search(_after_in_clause(text, end, clause.end))),
                    target=target,
                    aborted=aborted,
                    strength=_strength(text, start, end, clause, maneuver) if maneuver in ("slow", "stop") else None,
                )
            )
    claims = _merge_otherwise(_merge_alternatives(claims, text), text, [(a, b) for a, b, _, w in segments if w])
    ordered = sorted(claims, key=lambda c: (c.step, c.span[0]))
    # spans index the parsed text; quotes come from the CoT's own words ("keeps lane", not "keep lane")
    return ParsedCot(
        text=text,
        straight_intent=straight,
        claims=tuple(
            replace(c, order=i, text=original[where[c.span[0]] : where[c.span[1]]]) for i, c in enumerate(ordered)
        ),
    )


# "if the pedestrian steps out, stop; otherwise proceed slowly": the branches of one condition
_OTHERWISE = re.compile(r"[\s,;.]*(?:otherwise|or\s+else|else|if\s+not)\s*,?\s*$")


def _with_alternative(prev: Claim, c: Claim, text: str) -> Claim:
    """``prev`` with ``c``'s maneuver and side as one more alternative, quoted from ``prev`` through ``c``."""
    return replace(
        prev,
        alternatives=(*prev.alternatives, c.maneuver),
        alternative_directions=(*(d for _, d in prev.options[1:]), c.direction),
        text=text[prev.span[0] : c.span[1]],
        span=(prev.span[0], c.span[1]),
    )


def _merge_otherwise(claims: list[Claim], text: str, weighed: Sequence[tuple[int, int]]) -> list[Claim]:
    """ "If X, stop; otherwise proceed slowly" commits to one of two speed maneuvers, whichever the condition
    turns out: one firm claim with the second as its alternative. Lateral branches stay hedged (a firm "lane
    change left or keep lane" would excuse a lane change either way), as do branches across axes, in a
    sentence that weighs options, or with a speed stated as a number."""
    out: list[Claim] = []
    for c in claims:
        prev = out[-1] if out else None
        if (
            prev is not None
            and prev.modality == "hedged"
            and c.modality == "hedged"
            and prev.segment == c.segment
            and prev.axis == c.axis == "longitudinal"
            and not prev.negated
            and not c.negated
            and not c.alternatives
            and prev.target is None
            and c.target is None
            and not any(a <= prev.span[0] < b for a, b in weighed)
            and _OTHERWISE.search(text, prev.span[1], c.span[0])
            and "if " in text[max(0, prev.span[0] - 80) : prev.span[0]]
        ):
            out[-1] = replace(_with_alternative(prev, c, text), modality="action")
            continue
        out.append(c)
    return out


# "turn left or right", "change lanes left/right": the same maneuver toward the other side
_OTHER_SIDE = re.compile(
    r"\s*(?:/|or)\s*(?:to\s+the\s+)?(?P<dir>left|right)\b(?![\s-]*(?:lanes?|side|shoulder|edge)\b)"
)


def _merge_alternatives(claims: list[Claim], text: str) -> list[Claim]:
    """'slow/stop', 'slow or stop', 'turn left or turn right', 'turn left or right': one claim satisfied by
    any of its alternatives, each with its own direction."""
    out: list[Claim] = []
    for c in claims:
        if out:
            prev = out[-1]
            between = text[prev.span[1] : c.span[0]]
            if prev.target is not None and prev.target.text in between:  # "slow down to 20 km/h or stop"
                between = between[between.index(prev.target.text) + len(prev.target.text) :]
            if prev.axis == c.axis and prev.segment == c.segment and re.fullmatch(r"\s*(?:/|or)\s*", between):
                out[-1] = _with_alternative(prev, c, text)
                continue
        if c.direction is not None and (m := _OTHER_SIDE.match(text, c.span[1])) and m.group("dir") != c.direction:
            c = replace(
                c,
                alternatives=(c.maneuver,),
                alternative_directions=(m.group("dir"),),
                text=text[c.span[0] : m.end()],
                span=(c.span[0], m.end()),
            )
        out.append(c)
    return out
