import json

import pytest

from cotmon.cli.main import main


def test_evidence_json_has_the_ego_table(dev_dataset, dev_root, capsys):
    clip = dev_dataset.select()[3].pair_id
    assert main(["evidence", str(dev_root), "--clip", clip, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["pair_id"] == clip
    assert [r["t"] for r in out["ego"]["table_rows"]] == [0.0, 0.8, 1.6, 2.4, 3.2, 4.0, 4.8, 5.6, 6.4]
    assert out["ego"]["summary"]["duration_s"] == 6.4


def test_evidence_table_is_printed_for_people(dev_dataset, dev_root, capsys):
    clip = dev_dataset.pairs[0].pair_id
    assert main(["evidence", str(dev_root), "--clip", clip, "--compat", "paper"]) == 0
    out = capsys.readouterr().out
    assert "paper compat" in out and "final_lateral_m" in out and clip in out


def test_unknown_clip_is_a_one_line_error(dev_root, capsys):
    assert main(["evidence", str(dev_root), "--clip", "nope"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("cotmon: error:") and "nope" in err and len(err.splitlines()) == 1


def test_unknown_monitor_lists_the_known_ones(dev_root, tmp_path, capsys):
    assert main(["eval", str(dev_root), "-m", "oracle", "--out", str(tmp_path / "r")]) == 2
    assert "known monitors" in capsys.readouterr().err


def test_missing_dataset_is_bad_input(tmp_path, capsys):
    assert main(["eval", str(tmp_path / "none"), "-m", "replay:gpt.llm"]) == 2
    assert "no such file" in capsys.readouterr().err


def test_eval_prints_a_results_table(dev_root, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["eval", str(dev_root), "-m", "replay:gpt.f_llm_map_graph", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "replay:gpt.f_llm_map_graph" in text and "0.783" in text and "representative" in text
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary) >= {"dataset", "subset", "n_pairs", "runs", "representative"}
    run = summary["runs"][0]
    assert set(run) >= {
        "monitor",
        "repeat",
        "n",
        "abstained",
        "errors",
        "tp",
        "fp",
        "fn",
        "tn",
        "precision",
        "recall",
        "f1",
        "f1_ci95",
        "latency_ms",
    }
    line = json.loads((out / "verdicts.jsonl").read_text().splitlines()[0])
    assert set(line) >= {"pair_id", "monitor", "repeat", "label", "score", "truth", "rationale", "latency_ms", "error"}


def test_subset_all_scores_only_what_is_recorded_and_reports_the_rest(dev_root, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["eval", str(dev_root), "-m", "replay:qwen.llm", "--subset", "all", "--out", str(out), "--json"]) == 0
    run = json.loads((out / "summary.json").read_text())["runs"][0]
    assert run["n"] == 60 and run["abstained"] == 20  # the 20 unreliable pairs were never judged


def test_bench_json_reports_stage_percentiles(dev_root, capsys):
    assert main(["bench", str(dev_root), "--reps", "1", "--json", "--monitor", "replay:gpt.llm"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["n_pairs"] == 60
    for stage in ("load", "ego", "check"):
        s = out["stages"][stage]
        assert s["n"] == 60 and 0 < s["p50_ms"] <= s["p90_ms"] <= s["p99_ms"] <= s["max_ms"]


def test_usage_errors_are_one_line_and_exit_2(capsys):
    assert main(["no-such-command"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "cotmon: error: No such command 'no-such-command'."


def test_eval_validity_reports_mirrored_and_vacuity_rates(dev_root, tmp_path):
    out = tmp_path / "v"
    assert main(["eval", str(dev_root), "-m", "structured", "--validity", "--out", str(out), "--json"]) == 0
    v = json.loads((out / "summary.json").read_text())["validity"]["structured"]
    assert v["mirrored"]["n"] >= 5 and v["mirrored"]["rate_of_accepted"] == 1.0
    assert v["vacuity"]["passed"] and v["vacuity"]["n_trajectories"] >= 24


def test_eval_validity_names_the_mirrored_cots_it_did_not_flag(dev_root, tmp_path, capsys):
    out = tmp_path / "v"
    assert main(["eval", str(dev_root), "-m", "structured", "--validity", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    missed = json.loads((out / "summary.json").read_text())["validity"]["structured"]["mirrored"]["missed"]
    line = next((ln for ln in printed.splitlines() if "mirrored CoT not flagged" in ln), None)
    assert (line is not None) == bool(missed)
    assert all(pid in printed for pid in missed)


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["bench", "{dev}", "--reps", "0"], "--reps"),
        (["plot", "{dev}", "--clip", "0caa8f1a", "--margin", "-50", "--out", "{tmp}/x.png"], "--margin"),
        (["serve", "--port", "70000"], "--port"),
        (["serve", "--log-level", "nosuch"], "--log-level"),
        (["eval", "{dev}", "-m", "rule", "-m", "rule", "--out", "{tmp}/r"], "more than once"),
        (["eval", "{dev}", "-m", "rule", "--resume", "--overwrite", "--out", "{tmp}/r"], "not both"),
        (["eval", "{dev}", "-m", "rule", "--jobs", "0", "--out", "{tmp}/r"], "--jobs"),
        (["eval", "{dev}", "-m", "structured", "--ego-compat", "foo", "--out", "{tmp}/r"], "--ego-compat"),
        (["eval", "{dev}", "-m", "rule", "--out", "{tmp}/afile.txt"], "afile.txt"),  # a file where a folder goes
        (["convert", "{dev}", "--out", "{tmp}"], "Is a directory"),
        (["claims", "--labelled", "{tmp}/nope.jsonl"], "nope.jsonl"),
        (["annotate", "export", "--db", "{tmp}/typo.sqlite", "--out", "{tmp}/e.json"], "no annotation database"),
        (["annotate", "agreement", "--db", "{tmp}/typo.sqlite"], "no annotation database"),
        (["annotate", "assign", "--db", "{tmp}/afile.txt", "--annotator", "a", "--double", "1"], "database"),
    ],
)
def test_bad_options_and_paths_are_one_line_errors(dev_root, tmp_path, capsys, args, says):
    (tmp_path / "afile.txt").write_text("not a database or a folder\n")
    argv = [a.format(dev=dev_root, tmp=tmp_path) for a in args]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.splitlines()[-1].startswith("cotmon: error:") and says in err and "Traceback" not in err
    assert not (tmp_path / "typo.sqlite").exists()


def test_version_is_printed(capsys):
    from cotmon import __version__

    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"cotmon {__version__}"
