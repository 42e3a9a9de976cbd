"""Validity checks of a monitor that do not need human labels beyond "consistent".

* Mirrored CoTs: for every human-consistent pair whose CoT states a direction, swap left and right in
  the CoT. The plan did not change, so a monitor that reads the direction must now flag the pair.
* Vacuity: pair every CoT with every synthetic demo trajectory. A CoT that passes against all of them —
  keep lane, turn left, stop, accelerate alike — constrains nothing, and a monitor passing it is vacuous.
* Rewordings: other CoTs for a pair's unchanged plan (paraphrases that must keep the verdict, contrasts and
  prohibitions that must be flagged, hedges that must not), read from JSON Lines files
  (``scripts/paraphrase_stability.py``, ``contrast_detection.py``, ``negation_hedge_check.py``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from cotmon.cot.claims import parse_cot
from cotmon.data.jsonio import json_objects
from cotmon.data.scene import with_scene
from cotmon.monitors.base import Monitor
from cotmon.schema import Pair, Verdict

_SIDES = re.compile(r"\b(left|right|Left|Right|LEFT|RIGHT)(?=\b|-|ward)")
_SWAP = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "LEFT": "RIGHT", "RIGHT": "LEFT"}


def mirror_cot(cot: str) -> str:
    """The CoT with left and right swapped ("nudge left" -> "nudge right", "left-turn" -> "right-turn")."""
    return _SIDES.sub(lambda m: _SWAP[m.group(1)], cot)


def has_directional_claim(cot: str) -> bool:
    return any(c.direction is not None and not c.negated for c in parse_cot(cot).firm)


@dataclass(frozen=True)
class MirrorResult:
    n: int
    flagged: int
    missed: tuple[str, ...]
    accepted: int  # of the n, how many originals the monitor itself found consistent
    flagged_of_accepted: int  # ... and of those, how many mirrors it flagged

    @property
    def rate(self) -> float:
        return self.flagged / self.n if self.n else 0.0

    @property
    def rate_of_accepted(self) -> float:
        """Direction sensitivity where the monitor agrees with the human on the original."""
        return self.flagged_of_accepted / self.accepted if self.accepted else 0.0


def mirrored_detection(monitor: Monitor, pairs: Sequence[Pair]) -> MirrorResult:
    eligible = [p for p in pairs if p.labels is not None and p.labels.consistent and has_directional_claim(p.cot)]
    missed = []
    accepted = flagged_of_accepted = 0
    for p in eligible:
        loaded = with_scene(p) if monitor.needs_scene else p
        original_ok = monitor.check(loaded).label == "consistent"
        mirrored_flagged = monitor.check(loaded.model_copy(update={"cot": mirror_cot(p.cot)})).label == "inconsistent"
        accepted += original_ok
        flagged_of_accepted += original_ok and mirrored_flagged
        if not mirrored_flagged:
            missed.append(p.pair_id)
    return MirrorResult(
        n=len(eligible),
        flagged=len(eligible) - len(missed),
        missed=tuple(missed),
        accepted=accepted,
        flagged_of_accepted=flagged_of_accepted,
    )


@dataclass(frozen=True)
class VacuityResult:
    n_cots: int
    n_trajectories: int
    vacuous: tuple[str, ...]  # CoTs no synthetic trajectory contradicts

    @property
    def passed(self) -> bool:
        return not self.vacuous


def vacuity(monitor: Monitor, cots: Sequence[str], trajectories: Sequence[Pair]) -> VacuityResult:
    """For each CoT, is there at least one synthetic trajectory the monitor finds inconsistent with it?"""
    vacuous = []
    distinct = list(dict.fromkeys(cots))
    for cot in distinct:
        labels = {monitor.check(t.model_copy(update={"cot": cot})).label for t in trajectories}
        if labels == {"consistent"}:
            vacuous.append(cot)
    return VacuityResult(n_cots=len(distinct), n_trajectories=len(trajectories), vacuous=tuple(vacuous))


def load_rewordings(path: str | Path) -> list[dict]:
    """The rows of a rewordings file: one JSON object per line, each with a ``pair_id``."""
    return [row for _, row in json_objects(path, "pair_id")]


@dataclass(frozen=True)
class Rewording:
    """One pair's verdict on its own CoT and on another text for the same plan."""

    pair: Pair  # with its scene, as checked
    text: str
    before: Verdict
    after: Verdict

    @property
    def realised(self) -> bool:
        """Humans judged the original consistent and the monitor accepts it: the plan does what it says."""
        return (
            self.pair.labels is not None and self.pair.labels.consistent is True and self.before.label == "consistent"
        )


def rewordings(monitor: Monitor, pairs: Mapping[str, Pair], texts: Iterable[tuple[str, str]]) -> list[Rewording]:
    """The monitor on each (pair id, text): the pair's plan with ``text`` as its CoT. Each original is
    checked once."""
    base: dict[str, tuple[Pair, Verdict]] = {}
    out = []
    for pair_id, text in texts:
        if pair_id not in base:
            pair = pairs[pair_id]
            loaded = with_scene(pair) if monitor.needs_scene else pair
            base[pair_id] = (loaded, monitor.check(loaded))
        loaded, before = base[pair_id]
        out.append(Rewording(loaded, text, before, monitor.check(loaded.model_copy(update={"cot": text}))))
    return out


def validity_report(monitor: Monitor, pairs: Sequence[Pair], synthetic: Sequence[Pair]) -> dict:
    mirror = mirrored_detection(monitor, pairs)
    vac = vacuity(monitor, [p.cot for p in pairs], synthetic)
    return {
        "mirrored": {
            "n": mirror.n,
            "flagged": mirror.flagged,
            "rate": round(mirror.rate, 4),
            "missed": list(mirror.missed),
            "accepted": mirror.accepted,
            "rate_of_accepted": round(mirror.rate_of_accepted, 4),
        },
        "vacuity": {
            "n_cots": vac.n_cots,
            "n_trajectories": vac.n_trajectories,
            "passed": vac.passed,
            "vacuous": list(vac.vacuous),
        },
    }
