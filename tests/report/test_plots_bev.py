"""BEV and frame-of-reference plots render to PNG for available and missing lane references."""

from __future__ import annotations

import sys
from pathlib import Path

from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence
from cotmon.maps import LaneGraphCache

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "maps"))
from test_maps_routes import left_turn_pair

PNG = b"\x89PNG\r\n\x1a\n"


def test_bev_and_frames_figures_render_png():
    from cotmon.report.plots import bev_figure, frames_figure, png_bytes

    pair = left_turn_pair("world", yaw=0.4)
    lane = lane_evidence(pair, cache=LaneGraphCache(maxsize=0))
    assert png_bytes(bev_figure(pair, lane)).startswith(PNG)
    assert png_bytes(frames_figure(ego_evidence(pair.trajectory), lane)).startswith(PNG)


def test_plots_without_a_map_still_render(tmp_path):
    from cotmon.report.plots import bev_figure, frames_figure, save_figure

    pair = left_turn_pair().model_copy(update={"map": None})
    lane = lane_evidence(pair)
    assert not lane.available
    out = save_figure(bev_figure(pair, lane), tmp_path / "bev.png")
    assert out.read_bytes().startswith(PNG)
    assert save_figure(frames_figure(ego_evidence(pair.trajectory), lane), tmp_path / "f.png").stat().st_size > 0
