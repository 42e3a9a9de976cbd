"""The structured monitor's facts figure draws what the checks read, at the tolerances they use."""

import numpy as np
import pytest

from cotmon.demo import demo_pairs
from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.monitor import StructuredMonitor
from cotmon.report.structured_plot import structured_figure


@pytest.fixture(scope="module")
def pairs():
    return {p.pair_id: p for p in demo_pairs()}


def _levels(ax):
    """y of every horizontal reference line (axhline: two points, one y) other than zero."""
    return sorted(
        {
            round(float(ln.get_ydata()[0]), 6)
            for ln in ax.get_lines()
            if len(ln.get_xdata()) == 2 and len(set(ln.get_ydata())) == 1 and ln.get_ydata()[0] != 0
        }
    )


def _header(fig) -> str:
    return next(t.get_text() for t in fig.texts if t.get_text().startswith("CoT:"))


def _title(ax) -> str:
    return " ".join(ax.get_title(loc="left").split())  # the title wraps long notes


def _figure(pair):
    mon = StructuredMonitor()
    analysis = mon.analyse(pair)
    verdict = mon.check(pair)
    return analysis, verdict, structured_figure(analysis, verdict, mon.config)


def test_lateral_panel_is_the_offset_the_checks_read_with_their_thresholds(pairs):
    analysis, verdict, fig = _figure(pairs["demo-lane-change-left-match1"])
    lateral, speed, heading = fig.axes
    lat = analysis.facts.lateral
    plan_line = next(ln for ln in lateral.get_lines() if ln.get_linewidth() == 2)
    assert np.allclose(plan_line.get_ydata(), lat.offset_m)
    assert lat.source == "lane" and lat.final_m > 3.0  # a full change left, read against the map lane
    cfg = StructuredConfig()
    w = lat.lane_width_m
    expected = [
        f * w
        for f in (
            cfg.lane_change_min_lane_fraction,
            cfg.lane_change_under_way_lane_fraction,
            cfg.lane_change_done_lane_fraction,
        )
    ]
    assert _levels(lateral) == pytest.approx(sorted([*expected, *(-y for y in expected)]))
    averaged = next(ln for ln in speed.get_lines() if ln.get_linewidth() == 2)
    assert averaged.get_ydata().min() == pytest.approx(analysis.facts.speed.v_min_mps)
    assert averaged.get_ydata()[0] == pytest.approx(analysis.facts.speed.v0_mps)
    assert heading.get_xlabel() == "time [s]"
    assert verdict.label == "consistent" and "CONSISTENT" in fig._suptitle.get_text()


def test_findings_are_listed_failed_first_and_the_score_keeps_three_decimals(pairs):
    pair = pairs["demo-lane-change-left-match1"].model_copy(
        update={
            "cot": "Keep speed. Keep speed. Accelerate. Slow down. Keep speed. Keep speed. Keep speed. "
            "Keep speed. Keep speed. Change lane to the right."
        }
    )
    _, verdict, fig = _figure(pair)
    failed = [f for f in verdict.findings if not f.passed]
    assert verdict.label == "inconsistent" and len(verdict.findings) > 8 and failed
    marks = [line[0] for line in _header(fig).splitlines() if line[:1] in "✓✗"]
    assert marks[: len(failed)] == ["✗"] * len(failed)  # none hidden behind the passed ones
    assert f"score {verdict.score:.3f}" in fig._suptitle.get_text()


def test_cot_text_is_drawn_literally_not_as_mathtext(pairs, tmp_path):
    pair = pairs["demo-keep-lane-match1"].model_copy(
        update={"cot": "Keep lane $}$ now, then pay the $5 toll and the $3 fee."}
    )
    _, _, fig = _figure(pair)
    fig.savefig(tmp_path / "f.png")  # mathtext would raise on "$}$"
    assert "$}$" in _header(fig)


def test_findings_are_written_on_the_figure_with_pass_and_fail_marks(pairs):
    _, verdict, fig = _figure(pairs["demo-lane-change-left-mismatch1"])
    text = "\n".join(t.get_text() for t in fig.texts)
    assert verdict.label == "inconsistent"
    assert sum(line.startswith("✗") for line in text.splitlines()) == sum(not f.passed for f in verdict.findings) >= 1
    assert "INCONSISTENT" in fig._suptitle.get_text()


def test_without_a_map_keep_lane_and_nudge_limits_are_both_drawn(pairs):
    pair = pairs["demo-nudge-left-match1"].model_copy(update={"map": None, "scene_file": None})
    analysis, _, fig = _figure(pair)
    assert analysis.facts.lateral.source == "virtual_lane"
    lateral = fig.axes[0]
    cfg, w = StructuredConfig(), analysis.facts.lateral.lane_width_m
    levels = _levels(lateral)
    assert cfg.lane_change_done_lane_fraction * w == pytest.approx(sorted(levels)[-2])  # what keep lane rules out
    assert cfg.nudge_max_virtual_lane_fraction * w == pytest.approx(max(levels))  # a nudge's limit
    assert "virtual lane (no map)" in _title(lateral)


def test_with_no_lateral_reading_both_bend_readings_and_the_judged_side_are_drawn(pairs):
    from cotmon.monitors.structured.facts import virtual_lane_offsets

    # a left turn at the junction without its map: too tight for a virtual lane, so no lateral reading
    pair = pairs["demo-turn-left-match1"].model_copy(update={"map": None, "scene_file": None})
    analysis, _, fig = _figure(pair)
    assert analysis.facts.lateral.source == "none"
    lateral = fig.axes[0]
    assert _levels(lateral) == []  # no size is judged, so no threshold is drawn
    k = analysis.ego.kinematics
    readings = virtual_lane_offsets(analysis.ego.xy_m, k.heading_rad, StructuredConfig(), k.dt_s)
    drawn = [ln.get_ydata() for ln in lateral.get_lines() if ln.get_linestyle() == ":"]
    assert len(drawn) == 2
    assert np.allclose(drawn[0], readings["median"]) and np.allclose(drawn[1], readings["endpoints"])
    assert "no lateral reading" in _title(lateral)


def test_past_a_branch_the_road_that_runs_on_is_drawn_as_the_reading_that_judges_side_moves():
    from cotmon.demo.geometry import smoothstep
    from cotmon.schema import Lane, MapData, Pair, Trajectory

    x = np.linspace(-80.0, 400.0, 241)
    taper = -3.5 * (1 - smoothstep(x, 40.0, 90.0))  # the ego's lane tapers into the through lane at 90 m
    before, after = x <= 90, x >= 90
    lanes = (
        Lane(id="thr_0", center=np.c_[x[before], np.zeros(before.sum())]),
        Lane(id="thr_1", center=np.c_[x[after], np.zeros(after.sum())]),
        Lane(id="drop", center=np.c_[x[before], taper[before]]),
    )
    s = 18.0 * np.arange(65) * 0.1
    y = -3.5 * (1 - smoothstep(s, 40.0, 90.0))
    plan = Trajectory(timestamps_us=(np.arange(65) * 100_000).astype(np.int64), xy_rig_m=np.c_[s, y - y[0]])
    road = MapData(frame="rig", lanes=tuple(la.model_copy(update={"center": la.center - [0.0, y[0]]}) for la in lanes))
    analysis, verdict, fig = _figure(
        Pair(pair_id="merge", cot="Merge left as the lane ends.", trajectory=plan, map=road)
    )
    assert analysis.facts.road is not None and verdict.label == "consistent"
    label = "offset from the road that runs on (judges a stated side move alone)"
    lines = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == label]
    assert len(lines) == 1 and np.allclose(lines[0].get_ydata(), analysis.facts.road.offset_m)
    # the same reading is not drawn a second time as an anonymous alternative
    dashed = [ln for ln in fig.axes[0].get_lines() if ln.get_linestyle() == "--" and len(ln.get_xdata()) > 2]
    assert not any(np.allclose(ln.get_ydata(), analysis.facts.road.offset_m) for ln in dashed)


def test_on_a_map_a_stated_keep_lane_draws_its_own_tighter_limit(pairs):
    pair = pairs["demo-lane-change-left-match1"].model_copy(update={"cot": "Keep lane since the lane is clear."})
    analysis, verdict, fig = _figure(pair)
    assert analysis.facts.lateral.source == "lane" and verdict.label == "inconsistent"
    cfg, w = StructuredConfig(), analysis.facts.lateral.lane_width_m
    assert cfg.keep_lane_done_lane_fraction * w == pytest.approx(sorted(_levels(fig.axes[0]))[-2])
