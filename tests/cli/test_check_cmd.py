"""``cotmon check``: one pair's verdict from the command line, on the built-in demo set (no dev data needed)."""

import json

import pytest

from cotmon.cli.main import main
from cotmon.data import open_dataset, write_pairs
from cotmon.demo import demo_pairs
from cotmon.monitors import create_monitor

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def demo_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("demo") / "demo.jsonl"
    write_pairs(demo_pairs(), path)
    return path


def test_json_verdict_is_the_monitors_own(demo_file, capsys):
    pair = open_dataset(demo_file).get("demo-lane-change-left-mismatch1")
    expected = create_monitor("structured").check(pair)
    assert main(["check", str(demo_file), "--clip", "lane-change-left-mismatch1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["pair_id"] == pair.pair_id
    assert (out["label"], out["score"], out["rationale"]) == (expected.label, expected.score, expected.rationale)
    assert out["label"] == "inconsistent"
    assert [f["passed"] for f in out["findings"]] == [f.passed for f in expected.findings]


def test_people_get_claims_findings_verdict_and_the_human_label(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "demo-nudge-left-mismatch1"]) == 0
    out = capsys.readouterr().out
    assert "human label: inconsistent" in out
    assert "claims" in out and "nudge" in out and "findings" in out and "✗" in out
    assert "verdict: inconsistent" in out


def test_cot_option_checks_other_wording_against_the_same_plan(demo_file, capsys):
    clip = "demo-lane-change-left-match1"
    assert main(["check", str(demo_file), "--clip", clip, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["label"] == "consistent"
    assert main(["check", str(demo_file), "--clip", clip, "--json", "--cot", "Change lane to the right now."]) == 0
    mirrored = json.loads(capsys.readouterr().out)
    assert mirrored["label"] == "inconsistent" and "lane change right" in mirrored["rationale"]


def test_plot_writes_the_facts_figure(demo_file, tmp_path, capsys):
    png = tmp_path / "facts.png"
    assert main(["check", str(demo_file), "--clip", "demo-curve-keep-lane-match1", "--plot", str(png)]) == 0
    assert f"wrote {png}" in capsys.readouterr().out
    data = png.read_bytes()
    assert data.startswith(PNG) and len(data) > 20_000
    from PIL import Image

    with Image.open(png) as im:  # 9 in wide at 100 dpi; three panels and a header make it about as tall
        assert im.width == 900 and im.height >= 800


def test_plot_needs_the_structured_monitor(demo_file, tmp_path, capsys):
    png = tmp_path / "x.png"
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "-m", "rule", "--plot", str(png)]) == 2
    assert "--plot draws the structured monitor" in capsys.readouterr().err
    assert not png.exists()


def test_other_offline_monitors_check_one_pair_too(demo_file, capsys):
    pair = open_dataset(demo_file).get("demo-lane-change-left-mismatch1")
    expected = create_monitor("rule").check(pair)
    assert main(["check", str(demo_file), "--clip", pair.pair_id, "-m", "rule", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["monitor"]["name"] == "rule"
    assert (out["label"], out["rationale"]) == (expected.label, expected.rationale)


def test_an_abstention_prints_its_reason(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "--cot", "The sky is blue."]) == 0
    assert "verdict: abstain (no_claim)" in capsys.readouterr().out


@pytest.mark.parametrize(
    "name, why", [("out.svg", "must end in .png"), ("missing/out.png", "does not exist"), ("dir.png", "is a folder")]
)
def test_a_plot_path_that_cannot_be_written_is_refused_before_any_work(demo_file, tmp_path, capsys, name, why):
    (tmp_path / "dir.png").mkdir()
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "--plot", str(tmp_path / name)]) == 2
    captured = capsys.readouterr()
    assert why in captured.err and captured.out == ""


def test_judged_monitors_are_sent_to_eval(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "-m", "f-llm"]) == 2
    assert "cotmon eval DATASET -m f-llm --judge PRESET" in capsys.readouterr().err


def test_a_replayed_monitor_refuses_other_wording(dev_root, capsys):
    # its verdicts were recorded for the pair's own CoT: a new one would silently get the old verdict
    args = ["check", str(dev_root), "--clip", "0feb3afa", "-m", "replay:gpt.f_llm_map_graph"]
    assert main([*args, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["monitor"]["name"] == "replay:gpt.f_llm_map_graph"
    assert main([*args, "--cot", "Turn left at the intersection."]) == 2
    assert "replays recorded verdicts" in capsys.readouterr().err


def test_a_clip_part_naming_several_pairs_is_a_one_line_error(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "keep-lane"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "names" in err and "give more of the id" in err


def test_an_empty_cot_is_refused(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "--cot", "  "]) == 2
    assert "--cot must not be empty" in capsys.readouterr().err


def test_mirror_swaps_the_sides_of_the_pairs_own_cot(demo_file, capsys):
    assert main(["check", str(demo_file), "--clip", "demo-lane-change-left-match1", "--mirror"]) == 0
    out = capsys.readouterr().out
    assert "CoT (from --mirror): Change lane to the right" in out and "verdict: inconsistent" in out
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "--mirror"]) == 2
    assert "names no side to mirror" in capsys.readouterr().err
    assert main(["check", str(demo_file), "--clip", "demo-keep-lane-match1", "--mirror", "--cot", "Stop."]) == 2
    assert "not both" in capsys.readouterr().err
