"""Rewordings: other CoTs for a pair's unchanged plan, read from JSON Lines and checked by a monitor."""

import json

import pytest

from cotmon.demo import demo_pairs
from cotmon.errors import DataError
from cotmon.evaluate.validity import load_rewordings, rewordings
from cotmon.monitors import create_monitor


class Counting:
    """The structured monitor, counting its checks."""

    def __init__(self):
        self.inner = create_monitor("structured")
        self.needs_scene = self.inner.needs_scene
        self.calls = 0

    def check(self, pair):
        self.calls += 1
        return self.inner.check(pair)


def test_each_original_is_checked_once_and_each_text_against_the_same_plan():
    pairs = {p.pair_id: p for p in demo_pairs()}
    mon = Counting()
    texts = [
        ("demo-lane-change-left-match1", "Change lane to the right now."),
        ("demo-lane-change-left-match1", "Move over into the left lane."),
        ("demo-keep-lane-match1", "Keep lane since the road is clear."),
    ]
    out = rewordings(mon, pairs, texts)
    assert mon.calls == 2 + 3
    assert [r.after.label for r in out] == ["inconsistent", "consistent", "consistent"]
    assert all(r.realised for r in out)  # human-consistent demo pairs the monitor accepts
    assert out[0].pair.trajectory == pairs["demo-lane-change-left-match1"].trajectory and out[0].text == texts[0][1]
    mismatch = rewordings(mon, pairs, [("demo-keep-lane-mismatch1", "Keep lane.")])
    assert not mismatch[0].realised  # its human label is inconsistent


def test_a_bad_line_names_the_file_and_line(tmp_path):
    good = tmp_path / "ok.jsonl"
    good.write_text(json.dumps({"pair_id": "a", "paraphrases": ["x"]}) + "\n\n")
    assert load_rewordings(good) == [{"pair_id": "a", "paraphrases": ["x"]}]
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps({"pair_id": "a"}) + "\n{not json\n")
    with pytest.raises(DataError, match="line 2"):
        load_rewordings(bad)
    bad.write_text(json.dumps({"contrast": "x"}) + "\n")
    with pytest.raises(DataError, match="pair_id"):
        load_rewordings(bad)
