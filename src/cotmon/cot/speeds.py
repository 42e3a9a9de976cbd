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
_UNIT = (r"(?P<unit>mph|miles\s+(?:per|an)\s+hour|km/h|kph|kmh|kmph|km\s+per\s+hour|kilomet(?:er|re)s\s+(?:per|an)\s+hour"
         r"|m/s|met(?:er|re)s\s+per\s+second)\b")
_AT_MOST = r"below|under|no\s+more\s+than|not\s+more\s+than|at\s+most|less\s+than|no\s+faster\s+than|within"
_AT_LEAST = r"at\s+least|no\s+less\s+than|above|over"
# up to four short words between the maneuver and the number ("slow down to the posted 40 km/h",
# "accelerate smoothly to about 100 km/h"); a comma, "since" or "because" ends the search
_TARGET = re.compile(
    r"(?P<gap>(?:\s+(?!since\b|because\b|as\b|due\b|while\b|when\b|if\b|and\b|but\b|then\b)[a-z-]+){0,4}?)\s+"
    r"(?:(?P<most>" + _AT_MOST + r")\s+|(?P<least>" + _AT_LEAST + r")\s+|(?:to|at|of)\s+)"
    r"(?:(?:a|an|the|about|around|roughly|approximately|approx|near|nearly|some|posted|new|legal|steady|constant)\s+)*"
    r"(?P<num>\d+(?:\.\d+)?)\s*" + _UNIT
)
# "maintain 50 mph", "hold a steady 40 km/h": the number right after the verb, with no preposition
_BARE = re.compile(r"\s+(?:(?:a|an|about|around|roughly|approximately|steady|constant)\s+)*(?P<num>\d+(?:\.\d+)?)\s*"
                   + _UNIT)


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


# "do not exceed 30 mph", "never go above 50 km/h": the maneuver's own words make the number a cap
_CAP_WORDS = re.compile(r"\b(?:exceed|exceeding|above|over|faster)\s*$")


def stated_speed(text: str, end: int, clause_end: int) -> SpeedTarget | None:
    """The speed stated right after a maneuver ending at ``end``, within its clause, or None."""
    cap = bool(_CAP_WORDS.search(text, 0, end))
    window = text[end:clause_end]
    m = _BARE.match(window) or _TARGET.match(window)
    if m is None or "," in window[:m.start("num")]:
        return None
    groups = m.groupdict()
    bound: Bound = "at_most" if groups.get("most") or cap else "at_least" if groups.get("least") else "about"
    value = float(m.group("num")) * _unit_factor(m.group("unit"))
    return SpeedTarget(mps=value, bound=bound, text=window[m.start("num"):m.end()].strip())
