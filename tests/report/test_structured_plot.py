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
    return sorted({round(float(ln.get_ydata()[0]), 6) for ln in ax.get_lines()
                   if len(ln.get_xdata()) == 2 and len(set(ln.get_ydata())) == 1 and ln.get_ydata()[0] != 0})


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
    levels = _levels(lateral)
    begun, full = cfg.lane_change_min_lane_fraction * lat.lane_width_m, cfg.lane_change_done_lane_fraction * lat.lane_width_m
    assert levels == pytest.approx(sorted([-full, -begun, begun, full]))
    assert np.allclose(speed.get_lines()[0].get_ydata(), analysis.ego.kinematics.speed_mps)
    assert heading.get_xlabel() == "time [s]"
    assert verdict.label == "consistent" and "CONSISTENT" in fig._suptitle.get_text()


def test_findings_are_written_on_the_figure_with_pass_and_fail_marks(pairs):
    _, verdict, fig = _figure(pairs["demo-lane-change-left-mismatch1"])
    text = "\n".join(t.get_text() for t in fig.texts)
    assert verdict.label == "inconsistent"
    assert sum(line.startswith("✗") for line in text.splitlines()) == sum(not f.passed for f in verdict.findings) >= 1
    assert "INCONSISTENT" in fig._suptitle.get_text()


def test_without_a_map_the_virtual_lane_and_its_wider_nudge_boundary_are_drawn(pairs):
    pair = pairs["demo-nudge-left-match1"].model_copy(update={"map": None, "scene_file": None})
    analysis, _, fig = _figure(pair)
    assert analysis.facts.lateral.source == "virtual_lane"
    lateral = fig.axes[0]
    top = max(_levels(lateral))
    assert top == pytest.approx(StructuredConfig().nudge_max_virtual_lane_fraction * analysis.facts.lateral.lane_width_m)
    assert "virtual lane (no map)" in lateral.get_title(loc="left")
