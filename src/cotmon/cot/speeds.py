"""Speeds a CoT states as numbers: "slow down to 25 mph", "accelerate to about 60 km/h", "stay below 30 km/h".

A number is read only right after the maneuver, in the same clause, so that "accelerate since a 60 km/h
sign is posted" or "slow down, the car ahead is at 20 mph" state no target: a sign or another car's speed is
the situation, not what the ego is to reach.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

Bound = Literal["about", "at_most", "at_least"]

_UNITS = {"mph": 0.44704, "km/h": 1 / 3.6, "kph": 1 / 3.6, "kmh": 1 / 3.6, "kmph": 1 / 3.6, "m/s": 1.0}
# a speed's unit, not an acceleration's ("2 m/s^2", "3 m/s/s", "3 meters per second squared")
_UNIT = (
    r"(?P<unit>mph|miles\s+(?:per|an)\s+hour|km/h|kph|kmh|kmph|km\s+per\s+hour|kilomet(?:er|re)s\s+(?:per|an)\s+hour"
    r"|m/s|met(?:er|re)s\s+per\s+second)\b(?!\s*(?:\^|²|/\s*s\b|squared|per\s+second))"
)
_AT_MOST = r"below|under|no\s+more\s+than|not\s+more\s+than|at\s+most|less\s+than|no\s+faster\s+than"
_AT_LEAST = r"at\s+least|no\s+less\s+than|above|over"
_ARTICLES = (
    r"(?:(?:a|an|the|about|around|roughly|approximately|approx|near|nearly|some|posted|new|legal|steady|constant)\s+)*"
)
_NUMBER = r"(?P<num>\d+(?:\.\d+)?)\s*" + _UNIT
# only manner words may stand between the maneuver and its preposition ("accelerate smoothly to 100 km/h"):
# "slow down for the cyclist riding at 15 km/h" and "behind the truck at 40 km/h" give another's speed.
# "from 50 km/h to 30 km/h" names the start, then the target
_TARGET = re.compile(
    r"(?:\s+(?:smoothly|gently|gradually|steadily|progressively|quickly|slightly|briefly|moderately|firmly|further|"
    r"back|up|down|off))*"
    r"(?:\s+from\s+(?:(?:"
    + _AT_MOST
    + "|"
    + _AT_LEAST
    + r")\s+)?"
    + _ARTICLES
    + r"\d+(?:\.\d+)?\s*"
    + _UNIT.replace("?P<unit>", "?:")
    + ")?"
    r"\s+(?:(?:(?:to|at|of)\s+)?(?P<most>" + _AT_MOST + r")\s+|(?:(?:to|at|of)\s+)?(?P<least>" + _AT_LEAST + r")\s+"
    r"|(?:to|at|of)\s+)" + _ARTICLES + _NUMBER
)
# "maintain 50 mph", "hold a steady 40 km/h", "do not exceed the 30 mph limit": the number right after the verb
_BARE = re.compile(r"\s+" + _ARTICLES + _NUMBER)
# "30 km/h or less", "50 mph or more": the bound follows the number
_OR_BOUND = re.compile(
    r"\s+or\s+(?:(?P<most>less|lower|below|slower|under)|(?P<least>more|higher|above|faster|over))\b"
)
# "10 mph below the limit", "5 km/h faster than traffic": a difference, not a speed
_RELATIVE = re.compile(r"\s+(?:below|under|over|above|faster|slower|less|more|than|lower|higher)\b")
_BARE_MANEUVERS = frozenset({"keep_speed", "proceed", "proceed_slowly", "adjust_speed"})


@dataclass(frozen=True)
class SpeedTarget:
    """A speed the CoT says the ego is to reach, hold or stay within; ``text`` quotes the number."""

    mps: float
    bound: Bound
    text: str

    def describe(self) -> str:
        word = {"about": "", "at_most": "at most ", "at_least": "at least "}[self.bound]
        return f"{word}{self.mps:.1f} m/s ({self.text})"


def _unit_factor(unit: str) -> float:
    u = " ".join(unit.split())
    if u.startswith("mile"):
        return _UNITS["mph"]
    if u.startswith("kilomet") or u.startswith("km "):
        return _UNITS["km/h"]
    if u.startswith("met"):
        return 1.0
    return _UNITS[u]


# "do not exceed 30 mph", "never go faster than 50 km/h": the maneuver's own words make the number a cap
_CAP_WORDS = re.compile(r"\b(?:exceed|exceeding|above|over|faster|faster\s+than)\s*$")


def stated_speed(text: str, end: int, clause_end: int, maneuver: str = "keep_speed") -> SpeedTarget | None:
    """The speed stated right after a maneuver ending at ``end``, within its clause, or None."""
    cap = bool(_CAP_WORDS.search(text, 0, end))
    window = text[end:clause_end]
    m = (_BARE.match(window) if maneuver in _BARE_MANEUVERS else None) or _TARGET.match(window)
    if m is None or "," in window[: m.start("num")] or _RELATIVE.match(window, m.end()):
        return None
    groups = m.groupdict()
    after = _OR_BOUND.match(window, m.end())
    most = bool(groups.get("most")) or cap or bool(after and after.group("most"))
    least = bool(groups.get("least")) or bool(after and after.group("least"))
    bound: Bound = "at_most" if most else "at_least" if least else "about"
    value = float(m.group("num")) * _unit_factor(m.group("unit"))
    return SpeedTarget(mps=value, bound=bound, text=window[m.start("num") : (after or m).end()].strip())
