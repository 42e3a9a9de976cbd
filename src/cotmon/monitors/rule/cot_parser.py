"""CoT parser: the paper's keyword lexicon turned into ordered meta-action sequences per axis.

Procedure (artifact-facts §2c, reproduced exactly): lowercase and collapse whitespace (punctuation kept);
for each phrase in table order find every whole-word occurrence; drop an occurrence that lies entirely
inside a span already accepted on the same axis (so "come to a full stop" is one claim, not three); mark
an occurrence negated if a negation token appears in the 24 characters before it. The causal cut-off is
the earliest connective (" because ", " due to ", ...): the *action* matches of an axis are its
non-negated matches that end before the cut-off, or all its non-negated matches if none does (so
"change lanes left due to ..., then slow down" still claims the slow-down). The sequence is the action
labels by position with consecutive duplicates removed.

Regexes are compiled once per parser; a substring pre-filter skips the phrases that cannot match, which
keeps a parse to a few microseconds per phrase actually present.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import cache
from importlib import resources

from cotmon.monitors.rule.config import RuleConfig
from cotmon.monitors.rule.vocabulary import AXES, VOCABULARY, Axis

__all__ = ["CotMatch", "CotParse", "CotParser", "Phrase", "load_lexicon", "normalise_for_rules"]


@dataclass(frozen=True)
class Phrase:
    """One lexicon entry: a surface phrase and the meta-action it claims on one axis."""

    phrase: str
    axis: Axis
    label: str
    order: int


@dataclass(frozen=True)
class CotMatch:
    """One phrase occurrence. Offsets index the normalised text; ``action`` says it counts as a claim."""

    phrase: str
    axis: Axis
    label: str
    start: int
    end: int
    negated: bool
    action: bool

    def as_dict(self) -> dict:
        return {
            "phrase": self.phrase,
            "axis": self.axis,
            "label": self.label,
            "start": self.start,
            "end": self.end,
            "negated": self.negated,
            "action": self.action,
        }


@dataclass(frozen=True)
class CotParse:
    """The parse of one CoT: normalised text, every match, the cut-off and the claimed sequences."""

    text: str
    matches: tuple[CotMatch, ...]
    cutoff: int | None
    longitudinal: tuple[str, ...]
    lateral: tuple[str, ...]
    longitudinal_claims: tuple[CotMatch, ...]
    lateral_claims: tuple[CotMatch, ...]

    def sequence(self, axis: str) -> tuple[str, ...]:
        return self.longitudinal if axis == "longitudinal" else self.lateral

    def claims(self, axis: str) -> tuple[CotMatch, ...]:
        """Action matches of the axis in text order, one per sequence element (first occurrence)."""
        return self.longitudinal_claims if axis == "longitudinal" else self.lateral_claims

    @property
    def has_intent(self) -> bool:
        return bool(self.longitudinal or self.lateral)


@cache
def load_lexicon() -> tuple[Phrase, ...]:
    """The packaged phrase table (``rule_lexicon.json``), longitudinal phrases first, each in table order."""
    raw = json.loads(resources.files("cotmon.monitors.rule").joinpath("rule_lexicon.json").read_text("utf-8"))
    phrases: list[Phrase] = []
    for axis in AXES:
        for entry in sorted(raw[f"{axis}_patterns"], key=lambda e: e["order"]):
            if entry["action"] not in VOCABULARY[axis]:
                raise ValueError(f"lexicon phrase {entry['phrase']!r} maps to unknown {axis} label {entry['action']!r}")
            phrases.append(Phrase(entry["phrase"], axis, entry["action"], int(entry["order"])))
    return tuple(phrases)


def normalise_for_rules(text: str) -> str:
    """Lowercase and collapse whitespace runs; punctuation is kept (offsets then match the artifact's)."""
    return " ".join(text.lower().split())


class CotParser:
    """Parses CoT text with a fixed lexicon and config; build once, call ``parse`` per pair."""

    def __init__(self, config: RuleConfig | None = None, lexicon: tuple[Phrase, ...] | None = None) -> None:
        self.config = config or RuleConfig()
        self.lexicon = lexicon if lexicon is not None else load_lexicon()
        self._compiled = {
            axis: tuple((p, re.compile(r"\b" + re.escape(p.phrase) + r"\b")) for p in self.lexicon if p.axis == axis)
            for axis in AXES
        }
        self._neg_token = re.compile(self.config.negation_token_pattern)
        self._neg_words = self.config.negation_tokens
        self._window = self.config.negation_window_chars
        self._connectives = self.config.causal_connectives

    def _negated(self, text: str, start: int) -> bool:
        window = text[max(0, start - self._window) : start]
        return any(tok in self._neg_words for tok in self._neg_token.findall(window))

    def parse(self, text: str) -> CotParse:
        norm = normalise_for_rules(text)
        positions = [i for i in (norm.find(c) for c in self._connectives) if i >= 0]
        cutoff = min(positions) if positions else None
        all_matches: list[CotMatch] = []
        seqs: dict[str, tuple[str, ...]] = {}
        claims: dict[str, tuple[CotMatch, ...]] = {}
        for axis in AXES:
            found: list[tuple[int, int, Phrase, bool]] = []
            for phrase, rx in self._compiled[axis]:
                if phrase.phrase not in norm:
                    continue
                for m in rx.finditer(norm):
                    s, e = m.span()
                    if any(a <= s and e <= b for a, b, _, _ in found):
                        continue
                    found.append((s, e, phrase, self._negated(norm, s)))
            found.sort(key=lambda f: (f[0], f[2].order))
            live = [f for f in found if not f[3]]
            before = [f for f in live if cutoff is not None and f[1] <= cutoff]
            used = before if before else live
            used_ids = {id(f) for f in used}
            axis_matches: list[CotMatch] = []
            for f in found:
                s, e, ph, neg = f
                axis_matches.append(CotMatch(ph.phrase, axis, ph.label, s, e, neg, id(f) in used_ids))
            all_matches.extend(axis_matches)
            seq: list[str] = []
            first: list[CotMatch] = []
            for m in axis_matches:
                if m.action and (not seq or seq[-1] != m.label):
                    seq.append(m.label)
                    first.append(m)
            seqs[axis] = tuple(seq)
            claims[axis] = tuple(first)
        all_matches.sort(key=lambda m: m.start)
        return CotParse(
            text=norm,
            matches=tuple(all_matches),
            cutoff=cutoff,
            longitudinal=seqs["longitudinal"],
            lateral=seqs["lateral"],
            longitudinal_claims=claims["longitudinal"],
            lateral_claims=claims["lateral"],
        )
