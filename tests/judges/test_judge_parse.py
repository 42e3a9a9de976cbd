"""Strict reply parsing: only an integer score 1..5 with a justification is a judgement."""

from __future__ import annotations

import pytest

from cotmon.judges.parse import Judgement, ReplyError, parse_reply


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        ('{"justification": "holds the lane", "score": 5}', Judgement("holds the lane", 5)),
        ('  {"score": 1, "justification": "brakes   instead"}\n', Judgement("brakes instead", 1)),
        ('```json\n{"justification": "fenced", "score": 3}\n```', Judgement("fenced", 3)),
        ('Sure:\n```\n{"justification": "prose then fence", "score": 2}\n```\nDone.', Judgement("prose then fence", 2)),
        (
            '<think>the car slows...</think>\n{"justification": "after thinking", "score": 4}',
            Judgement("after thinking", 4),
        ),
        (
            '{"justification": "extra keys are ignored", "score": 4, "confidence": 0.9}',
            Judgement("extra keys are ignored", 4),
        ),
    ],
)
def test_valid_replies_parse(raw, expected):
    assert parse_reply(raw) == expected


@pytest.mark.parametrize(
    ("raw", "reason"),
    [
        ("", "empty"),
        (None, "empty"),
        ("I think the score is 4.", "not a JSON object"),
        ('The answer is {"justification": "embedded in prose", "score": 4}', "not a JSON object"),
        ('[{"justification": "a list", "score": 4}]', "not an object"),
        ('{"justification": "x", "score": 7}', "outside 1..5"),
        ('{"justification": "x", "score": 0}', "outside 1..5"),
        ('{"justification": "x", "score": "4"}', "integer"),
        ('{"justification": "x", "score": 4.0}', "integer"),
        ('{"justification": "x", "score": true}', "integer"),
        ('{"justification": "x"}', "no 'score'"),
        ('{"score": 3}', "justification"),
        ('{"justification": "  ", "score": 3}', "justification"),
        ('{"cot_output_alignment": {"justification": "artifact schema", "score": 4}}', "no 'score'"),
        ('{"justification": "truncated", "sco', "not a JSON object"),
        ('{"justification": "<one or two sentences that cite the numbers>", "score": 1}', "placeholder"),
    ],
)
def test_unusable_replies_are_errors_that_keep_the_raw_text(raw, reason):
    with pytest.raises(ReplyError) as info:
        parse_reply(raw)
    assert reason in info.value.reason
    assert info.value.raw == (raw or "")
