"""Who does what in a CoT: the ego named in the third person ("the AV keeps its lane", "ego slows and then
stops") is brought into the command form the lexicon is written in, before the claims are read.

The text is rewritten (the subject named "ego", its verbs in command form) and an index map kept, so that
a claim's quote can still be cut from the CoT's own words. Other road users keep their verbs: ego as an
object ("the car behind ego slows") is nobody's subject, and the ego's verbs stop at a subordinate clause
or a new subject.
"""

from __future__ import annotations

import re

__all__ = ["ego_base_forms"]

# the ego as a subject, with up to two adverbs before its verb ("ego gently slows", "the ego car then turns")
_ADVERBS = r"(?:(?:[a-z]+ly|then|now|also|first|still|further|immediately|again|never|no\s+longer|neither)\s+){0,2}"
# names that only the ego goes by: "ego", "the ego vehicle", "our car", "the AV", "the autonomous car"
_EGO_SUBJECT = re.compile(
    r"\b(?P<subject>(?:the\s+)?ego(?:\s+(?:vehicle|car))?|our\s+(?:vehicle|car)|the\s+av|the\s+host\s+vehicle|"
    r"the\s+(?:autonomous|self-driving|automated|driverless)\s+(?:vehicle|car))\s+" + _ADVERBS + r"(?P<verb>[a-z]+)\b"
)
# "The vehicle keeps to its lane as ...": a CoT that opens a sentence on a bare "the vehicle" or "the car"
# may mean itself, but only where it neither speaks of the ego in the first person nor gives it commands
# (then "the vehicle" is somebody else: "the vehicle merges into our lane"; "the vehicle merges from the
# right; yield to it")
_BARE_SUBJECT = re.compile(
    r"\s*(?:[a-z-]+(?:\s+[a-z-]+){0,5}\s*,\s*)?(?P<subject>the\s+(?:vehicle|car))\s+" + _ADVERBS + r"(?P<verb>[a-z]+)\b"
)
# "the vehicle stops suddenly in front": a car whose action is placed where the ego sees it is somebody else
_AHEAD = re.compile(r"\s+(?:[a-z]+\s+)?(?:in\s+front|ahead|across|in\s+our\s+lane|into\s+our\s+lane)\b")
_FIRST_PERSON = re.compile(r"\b(?:we|us|our|ours|ego|i|my)\b")
_COMMAND = re.compile(r"\s*(?:then\s+|now\s+|please\s+|so\s+)?(?P<verb>[a-z]+)\b")
# a later verb of the same subject in the same sentence: "ego switches lanes and gives way, then matches ..."
_EGO_NEXT_VERB = re.compile(
    r"(?:,\s*|\s)(?:and|then|or|nor|and\s+then|before|after\s+which)\s+(?:[a-z]+ly\s+)?(?P<verb>[a-z]+)\b"
)
# "the car behind ego slows", "a motorcycle passes ego": here ego is an object, not the subject
_OBJECT_BEFORE = re.compile(
    r"\b(?:of|behind|beside|around|past|near|to|than|from|with|by|toward|towards|alongside|"
    r"passes|overtakes|passing|overtaking|follows|following|cuts|approaches)\s+$"
)
_THEN_VERB = re.compile(r"(?:,\s*(?:and\s+)?then|\s+and\s+then|,\s*after\s+which)\s+(?:[a-z]+ly\s+)?(?P<verb>[a-z]+)\b")
# a subordinate clause or a new subject ends the ego's chain of verbs ("ego keeps its lane while the truck
# merges left and slows"; "ego holds its lane and the bus then pulls over")
_CHAIN_END = re.compile(
    r"\b(?:while|whereas|as|since|because|due\s+to|given|which|who|that|when|whenever|until|"
    r"although|though|unless|if)\b|(?:,\s*|\b)(?:and|then|or|but)\s+(?:then\s+)?"
    r"(?:the|a|an|it|its|they|another|traffic)\b"
)


def _base_form(word: str, verbs: frozenset[str]) -> str | None:
    """The command form of a third-person verb ("switches" -> "switch", "carries" -> "carry"), if it is one
    of ``verbs``."""
    if not word.endswith("s"):
        return None
    for base in (word[:-1], word[:-2], word[:-3] + "y"):
        if base in verbs:
            return base
    return None


def ego_base_forms(text: str, verbs: frozenset[str]) -> tuple[str, list[int]]:
    """``text`` with an ego subject named "ego" and its third-person verbs ("the AV keeps its lane", "ego
    slows and stops") in the command form the lexicon is written in, and for each index of the result (and
    its end) the index in ``text``, so that quotes can be cut from the CoT's own words. ``verbs``: the
    lexicon's ``ego_verbs``."""
    edits: dict[int, tuple[int, str]] = {}  # start -> (end, base form)
    self_named = _FIRST_PERSON.search(text) is not None or any(
        (c := _COMMAND.match(text, *m.span())) is not None and c.group("verb") in verbs
        for m in _CLAUSE_SPAN.finditer(text)
    )
    for sentence in _SENTENCE_SPAN.finditer(text):
        a, b = sentence.span()
        subjects = list(_EGO_SUBJECT.finditer(text, a, b))
        bare = _BARE_SUBJECT.match(text, a, b) if a == 0 and not self_named else None
        if bare is not None and not _AHEAD.match(text, bare.end(), b):
            subjects.append(bare)
        for m in subjects:
            if _OBJECT_BEFORE.search(text, a, m.start()):
                continue
            base = _base_form(m.group("verb"), verbs)
            if base is None:
                continue
            # the subject is named "ego" from here on, so that no later test takes it for another road user
            edits[m.start("subject")] = (m.end("subject"), "ego")
            edits[m.start("verb")] = (m.end("verb"), base)
            for start, end, later in _later_verbs(text, m.end("verb"), b, verbs):
                edits[start] = (end, later)
    if not edits:
        return text, list(range(len(text) + 1))
    out: list[str] = []
    where: list[int] = []
    i = 0
    for start in sorted(edits):
        end, base = edits[start]
        out.append(text[i:start])
        where.extend(range(i, start))
        out.append(base)
        where.extend(range(start, start + len(base)))
        i = end
    out.append(text[i:])
    where.extend(range(i, len(text) + 1))
    return "".join(out), where


def _later_verbs(text: str, pos: int, b: int, verbs: frozenset[str]) -> list[tuple[int, int, str]]:
    """(start, end, command form) of the ego's later verbs in [pos, b): "and gives way", ", then stops". The
    chain ends at a subordinate clause or a new subject, and is taken up again by a sequence marker followed
    by an ego verb ("ego keeps its lane as the right lane is closed, then slows")."""
    out = []
    while True:
        stop = _CHAIN_END.search(text, pos, b)
        for n in _EGO_NEXT_VERB.finditer(text, pos, stop.start() if stop else b):
            if (base := _base_form(n.group("verb"), verbs)) is not None:
                out.append((n.start("verb"), n.end("verb"), base))
        if stop is None:
            return out
        again = next(
            (
                (r, base)
                for r in _THEN_VERB.finditer(text, stop.end(), b)
                if (base := _base_form(r.group("verb"), verbs)) is not None
            ),
            None,
        )
        if again is None:
            return out
        r, base = again
        out.append((r.start("verb"), r.end("verb"), base))
        pos = r.end("verb")


_SENTENCE_SPAN = re.compile(r"[^.!?;|]+")
_CLAUSE_SPAN = re.compile(r"[^.!?;,]+")  # where a command may start
