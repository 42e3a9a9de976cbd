import json

import numpy as np

from cotmon.cli.main import main
from cotmon.demo import cases, demo_pairs
from cotmon.evidence.ego import ego_evidence


def test_demo_is_deterministic_and_labelled_by_construction():
    a, b = demo_pairs(), demo_pairs()
    assert [p.model_dump_json() for p in a] == [p.model_dump_json() for p in b]
    assert 24 <= len(a) <= 60
    names = {c.name for c in cases()}
    assert {
        "keep-lane",
        "keep-distance",
        "lane-change-left",
        "lane-change-right",
        "nudge-left",
        "turn-left",
        "turn-right",
        "stop-at-line",
        "slow-down",
        "accelerate",
    } <= names
    for c in cases():
        assert c.matching and c.contradicting, c.name
    assert {p.labels.consistent for p in a} == {True, False}


def test_demo_motions_do_what_their_names_say():
    by_motion = {p.source["motion"]: ego_evidence(p.trajectory).summary for p in demo_pairs()}
    assert abs(by_motion["keep-lane"]["final_lateral_m"]) < 0.1
    assert by_motion["lane-change-left"]["final_lateral_m"] > 3.0
    assert by_motion["lane-change-right"]["final_lateral_m"] < -3.0
    assert 80 < by_motion["turn-left"]["traj_net_heading_change_deg"] < 100
    assert -100 < by_motion["turn-right"]["traj_net_heading_change_deg"] < -80
    assert by_motion["stop-at-line"]["min_speed_ms"] < 0.2
    assert by_motion["slow-not-stop"]["min_speed_ms"] > 3.0
    assert by_motion["accelerate"]["mean_accel_ms2"] > 0.5
    assert by_motion["slow-down"]["mean_accel_ms2"] < -0.5


def test_demo_maps_sit_under_the_plan_in_the_world_frame():
    for p in demo_pairs():
        world = p.trajectory.xy_world_m
        centres = np.vstack([lane.center for lane in p.map.lanes])
        d = np.min(np.hypot(*(centres[None, :, :] - world[:, None, :]).transpose(2, 0, 1)), axis=1)
        assert d[0] < 0.5, p.pair_id  # the plan starts on a lane centre


def test_demo_command_runs_end_to_end(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "synthetic pairs" in out and "Ego evidence" in out and str(tmp_path) in out
    lines = (tmp_path / "demo_pairs.jsonl").read_text().splitlines()
    assert len(lines) == len(demo_pairs()) and json.loads(lines[0])["schema_version"]


def test_the_demo_ends_with_a_check_command_that_works(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path / "d")]) == 0
    hint = next(line for line in capsys.readouterr().out.splitlines() if "cotmon check" in line)
    args = hint.split("cotmon ", 1)[1].split()
    png = tmp_path / "check.png"
    args[args.index("--plot") + 1] = str(png)
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "verdict: inconsistent" in out and png.read_bytes().startswith(b"\x89PNG")
