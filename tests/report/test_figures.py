"""Figures build from analysis results and run summaries, and save as PNG + SVG."""

from __future__ import annotations

import pytest

from cotmon.evaluate.analyses import analyze
from cotmon.report import figures as F
from cotmon.schema import RunStats, RunSummary


def _stats(monitor: str, repeat: int, tp: int, fp: int, fn: int, tn: int) -> RunStats:
    p, r = tp / max(1, tp + fp), tp / max(1, tp + fn)
    f1 = 2 * tp / max(1, 2 * tp + fp + fn)
    return RunStats(
        monitor=monitor,
        repeat=repeat,
        n=tp + fp + fn + tn,
        abstained=0,
        errors=0,
        missing=0,
        tp=tp,
        fp=fp,
        fn=fn,
        tn=tn,
        precision=p,
        recall=r,
        f1=f1,
        f1_ci95=(max(0, f1 - 0.2), min(1, f1 + 0.2)),
        accuracy=0.0,
        balanced_accuracy=0.0,
        kappa=0.0,
        latency_ms={"p50": 1.0, "p99": 2.0},
    )


@pytest.fixture()
def monitors():
    summary = RunSummary(
        dataset="x",
        subset="reliable",
        n_pairs=40,
        runs=(
            _stats("replay:gpt.f_llm_map_graph", 1, 8, 3, 2, 27),
            _stats("replay:gpt.f_llm_map_graph", 2, 9, 4, 1, 26),
            _stats("replay:kimi.llm", 1, 6, 10, 4, 20),
            _stats("rule-paper", 1, 1, 4, 9, 26),
        ),
        representative={
            "replay:gpt.f_llm_map_graph": {"repeat": 2, "f1": 0.78},
            "replay:kimi.llm": {"repeat": 1},
            "rule-paper": {"repeat": 1},
        },
    )
    return F.monitor_runs(summary)


def test_monitor_runs_pick_the_representative(monitors):
    fllm = monitors[0]
    assert fllm.rep.repeat == 2 and fllm.rep.tp == 9 and len(fllm.runs) == 2


@pytest.mark.parametrize(
    ("name", "family"),
    [
        ("replay:gpt.f_llm_map_graph", ("F-LLM", "GPT-5.5")),
        ("replay:kimi.llm", ("LLM", "Kimi K2.5")),
        ("rule-paper", ("Rule", None)),
        ("f-llm", ("F-LLM", "live")),
    ],
)
def test_monitor_family(name, family):
    assert F.monitor_family(name) == family


def test_reliability_figure_has_three_panels_without_the_none_group(dev_dataset):
    rel = analyze(dev_dataset.pairs).reliability
    fig = F.reliability_figure(rel)
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert len(panels) == 3
    n_bars = [len(ax.patches) for ax in panels]
    assert n_bars == [sum(g.in_figure for g in rel.longitudinal), len(rel.lateral), len(rel.causal)]
    labels = [t.get_text() for t in panels[0].get_yticklabels()]
    assert not any("None" in x for x in labels)
    assert any(t.get_text() == "Routing intent (n=10)" for t in panels[2].get_yticklabels())


def test_monitor_figures_save_png_and_svg(monitors, tmp_path):
    for stem, fig in [
        ("cmp", F.comparison_figure(monitors)),
        ("rep", F.repeated_f1_figure(monitors)),
        ("cm", F.confusion_grid_figure(monitors)),
    ]:
        png, svg = F.save_figure(fig, tmp_path, stem)
        assert png.read_bytes()[:4] == b"\x89PNG"
        assert b"<svg" in svg.read_bytes()[:2000]


def test_repeated_f1_draws_the_rule_as_a_line(monitors):
    fig = F.repeated_f1_figure(monitors)
    ax = fig.axes[0]
    flat = [ln for ln in ax.get_lines() if len(set(ln.get_ydata())) == 1 and ln.get_label().startswith("rule-paper")]
    assert flat and flat[0].get_ydata()[0] == pytest.approx(monitors[2].rep.f1)
    assert [t.get_text() for t in ax.get_xticklabels()] == ["F-LLM", "LLM"]


def test_confusion_grid_one_panel_per_monitor(monitors):
    fig = F.confusion_grid_figure(monitors, ncols=2)
    assert len([ax for ax in fig.axes if ax.axison]) == len(monitors)
