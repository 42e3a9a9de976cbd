"""The claim parser on labelled CoT sets written without sight of its lexicon (see data/README.md)."""

import json
from pathlib import Path

import pytest

from cotmon.cli.main import main
from cotmon.cot.coverage import coverage, load_labelled
from cotmon.errors import DataError

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize(
    ("name", "min_recall", "min_precision"),
    [
        # measured: A 0.969 / 0.984, B 1.000 / 0.982, C 0.973 / 0.973 (all since used to extend the lexicon);
        # D 0.986 / 0.993 before its fixes, 0.993 / 1.000 after; E (long compound CoTs) 0.803 / 0.929 before,
        # 0.912 / 0.937 now; F (short to long) 0.838 / 0.962 before its fixes, 0.942 / 1.000 after
        ("paraphrases_a.jsonl", 0.88, 0.94),
        ("paraphrases_b.jsonl", 0.97, 0.97),
        ("paraphrases_c.jsonl", 0.93, 0.94),
        ("paraphrases_d.jsonl", 0.97, 0.98),
        ("paraphrases_e.jsonl", 0.88, 0.90),
        ("paraphrases_f.jsonl", 0.91, 0.96),
    ],
)
def test_parser_reads_the_labelled_sets(name, min_recall, min_precision):
    cov = coverage(load_labelled(DATA / name))
    assert cov.sentences >= 80
    assert cov.recall >= min_recall, cov.missed
    assert cov.precision >= min_precision, cov.wrong
    assert cov.prohibitions_found >= cov.prohibitions - 1


def test_coverage_counts_misses_and_wrong_claims():
    rows = [
        {"cot": "Nudge left due to the cones", "firm": [("nudge", "right")], "prohibited": []},
        {"cot": "Hover menacingly", "firm": [("stop", None)], "prohibited": [("lane_change", None)]},
    ]
    cov = coverage(rows)
    assert (cov.labelled, cov.found, cov.found_with_direction, cov.reported, cov.correct) == (2, 1, 0, 1, 0)
    assert (cov.prohibitions, cov.prohibitions_found) == (1, 0)
    assert len(cov.missed) == 2 and len(cov.wrong) == 1


def test_a_bad_line_names_the_file_and_line(tmp_path):
    f = tmp_path / "bad.jsonl"
    f.write_text('{"cot": "Stop", "firm": [["stop", null]]}\n{"cot": "Go", "firm": "x"}\n')
    with pytest.raises(DataError, match=r"bad.jsonl.*line 2"):
        load_labelled(f)


def test_claims_command_parses_texts_and_scores_files(capsys):
    assert main(["claims", "Since the light is red, come to a stop", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [(c["maneuver"], c["modality"]) for c in out[0]["claims"]] == [("stop", "action")]
    assert main(["claims", "--labelled", str(DATA / "paraphrases_b.jsonl"), "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)[0]
    assert scored["sentences"] == 100 and scored["recall"] >= 0.97
    assert main(["claims"]) == 2


@pytest.mark.parametrize(
    ("line", "field"),
    [
        ('{"firm": []}', "cot"),
        ('{"cot": 3, "firm": []}', "cot"),
        ('{"cot": "Stop", "firm": [["stop", ["left"]]]}', "firm"),
        ('{"cot": "Stop", "firm": [], "prohibited": "stop"}', "prohibited"),
        ('{"cot": "Stop"}', "firm"),  # an unlabelled line would score as recall 0
    ],
)
def test_a_malformed_entry_names_its_field(tmp_path, line, field):
    f = tmp_path / "bad.jsonl"
    f.write_text(line + "\n")
    with pytest.raises(DataError, match=field):
        load_labelled(f)


def test_an_empty_labelled_file_is_bad_input(tmp_path):
    f = tmp_path / "empty.jsonl"
    f.write_text("")
    with pytest.raises(DataError, match="no labelled CoTs"):
        load_labelled(f)


def test_claims_command_prints_brackets_literally(capsys):
    assert main(["claims", "Stop [/red] now", "Keep lane [bold]here"]) == 0
    out = capsys.readouterr().out
    assert "[/red]" in out and "[bold]" in out
