"""The lexicon's literal prefilter: what it proves about a pattern, and that it never changes a parse."""

from __future__ import annotations

import json
import re
from dataclasses import replace
from pathlib import Path

import pytest

from cotmon.cot.claims import default_lexicon, normalise, parse_cot
from cotmon.cot.literals import required_literals

DATA = Path(__file__).parent / "data"


def corpus() -> list[str]:
    texts = []
    for f in sorted(DATA.glob("paraphrases_*.jsonl")):
        texts += [json.loads(line)["cot"] for line in f.read_text(encoding="utf-8").splitlines() if line.strip()]
    return texts


@pytest.mark.parametrize(
    ("pattern", "expected"),
    [
        (r"\bturn(?:s|ing)?\b", {"turn"}),  # the optional suffix adds nothing required
        (r"\b(?:change|switch)\s+lanes?\b", {"change", "switch"}),  # one of the alternatives
        (r"\b(?:slow|brake)\s+(?:down|hard)\b", {"slow", "brake"}),  # strongest part: both sets are length 4
        (r"(?:abc)+x", {"abc"}),  # a repeat needed at least once
        (r"keep(?:ing)?\s+(?:the\s+)?lane", {"keep"}),
    ],
)
def test_required_literals_proves_what_every_match_contains(pattern: str, expected: set[str]) -> None:
    assert required_literals(pattern) == frozenset(expected)


@pytest.mark.parametrize(
    "pattern",
    [
        r"(?i)stop",  # case folding: "STOP" matches without containing "stop"
        r"(?:stop)?\s*",  # nothing required
        r"[a-z]+",  # a class, not a literal
        r"\b(?:stop|)\b",  # an empty alternative needs no literal
        r"(?:stop)*",
    ],
)
def test_required_literals_gives_none_when_nothing_is_provable(pattern: str) -> None:
    assert required_literals(pattern) is None


def test_an_empty_alternative_leaves_the_other_parts_required() -> None:
    assert required_literals(r"ab(?:x|)cde") == frozenset({"cde"})


def test_every_lexicon_pattern_has_a_prefilter_and_every_match_contains_it() -> None:
    lex = default_lexicon()
    assert all(p.literals for p in lex.patterns)  # the analysis covers the whole shipped lexicon
    seen = 0
    for cot in corpus():
        text = normalise(cot)
        for pat in lex.patterns:
            for m in pat.regex.finditer(text):
                assert any(lit in m.group() for lit in pat.literals), (pat.regex.pattern, m.group())
                seen += 1
    assert seen > 500  # the corpus exercises the patterns, so the check above is not vacuous


def test_parse_is_identical_with_the_prefilter_off() -> None:
    lex = default_lexicon()
    unfiltered = replace(lex, patterns=tuple(replace(p, literals=None) for p in lex.patterns))
    texts = corpus()
    assert len(texts) > 400
    for cot in texts:
        assert parse_cot(cot, lex) == parse_cot(cot, unfiltered), cot


def test_prefilter_skips_patterns_whose_words_are_absent() -> None:
    lex = default_lexicon()
    text = normalise("Keep lane and follow the lead vehicle")
    runnable = [p for p in lex.patterns if any(lit in text for lit in p.literals)]
    assert 0 < len(runnable) < len(lex.patterns) // 2
    assert all(not re.search(p.regex, text) for p in lex.patterns if p not in runnable)
