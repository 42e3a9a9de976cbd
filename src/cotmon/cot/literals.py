"""Literal prefilter for the lexicon's regular expressions.

Most of a CoT parse went to running some 160 maneuver patterns over every CoT, though a typical CoT can
match only a handful. ``required_literals`` reads a pattern's syntax tree and returns strings of which
every match must contain at least one ("change", "changing", ...); a pattern none of whose strings occur
in the text cannot match it and is skipped. The analysis is conservative: where it cannot prove a
literal is required (optional parts, character classes, case folding) it gives ``None``, and the pattern
always runs, so the prefilter never changes a parse.
"""

from __future__ import annotations

import re

try:  # the stdlib's own regex parser; private, so any change in it just turns the prefilter off
    from re import _constants as _c
    from re import _parser as _sre
except ImportError:  # pragma: no cover - a future Python without these modules
    _sre = None  # type: ignore[assignment]

__all__ = ["required_literals"]

Literals = frozenset[str]


def _strength(lits: Literals) -> tuple[int, int]:
    return (min(len(s) for s in lits), -len(lits))


def _sequence(items) -> Literals | None:  # type: ignore[no-untyped-def]
    """The strongest required set among a sequence's parts (each part is required, so any one will do)."""
    found: list[Literals] = []
    run: list[str] = []
    for op, av in items:
        if op is _c.LITERAL:
            run.append(chr(av))
            continue
        if run:
            found.append(frozenset({"".join(run)}))
            run = []
        part = _part(op, av)
        if part:
            found.append(part)
    if run:
        found.append(frozenset({"".join(run)}))
    return max(found, key=_strength) if found else None


def _part(op, av) -> Literals | None:  # type: ignore[no-untyped-def]
    if op is _c.SUBPATTERN:
        _group, add_flags, _del_flags, sub = av
        return None if add_flags & re.IGNORECASE else _sequence(sub.data)
    if op is _c.BRANCH:
        union: set[str] = set()
        for alt in av[1]:
            lits = _sequence(alt.data)
            if lits is None:
                return None  # one alternative needs no literal, so the whole choice needs none
            union |= lits
        return frozenset(union)
    if op in (_c.MAX_REPEAT, _c.MIN_REPEAT, _c.POSSESSIVE_REPEAT):
        low, _high, sub = av
        return _sequence(sub.data) if low >= 1 else None
    if op is _c.ATOMIC_GROUP:
        return _sequence(av.data)
    return None  # character classes, anchors, look-arounds, back-references: nothing provable


def required_literals(pattern: str) -> Literals | None:
    """Strings of which every match of ``pattern`` contains one, or None when that cannot be shown."""
    if _sre is None:
        return None
    try:
        tree = _sre.parse(pattern)
    except re.error:  # an unparsable pattern fails later, in re.compile, with its own message
        return None
    if tree.state.flags & re.IGNORECASE:
        return None
    lits = _sequence(tree.data)
    return lits if lits and all(lits) else None
