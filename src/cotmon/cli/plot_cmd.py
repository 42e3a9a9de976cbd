"""``cotmon plot``: bird's-eye view of one pair (and, with ``--frames``, the paper's Fig. 5 panels)."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from cotmon.cli.common import RecordedLanes, console, load, output_file
from cotmon.data import with_scene
from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence


class PlotPreset(str, Enum):
    default = "default"
    paper = "paper"


def plot(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    clip: Annotated[str, typer.Option("--clip", help="Pair id (clip_id), or any part of it that names one pair")],
    out: Annotated[Path, typer.Option("--out", help="PNG file to write")],
    preset: Annotated[PlotPreset, typer.Option(help="Lane reference preset for the drawn route")] = PlotPreset.default,
    frames: Annotated[
        Path | None,
        typer.Option("--frames", help="Also write the ego-frame vs lane-relative panels (paper Fig. 5) to this PNG"),
    ] = None,
    margin: Annotated[float, typer.Option(min=1.0, max=1000.0, help="View margin around the plan, metres")] = 20.0,
    recorded_lanes: RecordedLanes = True,
) -> None:
    """Bird's-eye view (rig frame) of the plan over the lanes, with the chosen route and t0 actors."""
    from cotmon.report.plots import bev_figure, frames_figure, save_figure  # matplotlib only when plotting

    output_file(out, "--out")
    if frames is not None:
        output_file(frames, "--frames")
    pair = with_scene(load(dataset, recorded_lanes=recorded_lanes).find(clip))
    lane = lane_evidence(pair, preset.value)
    save_figure(bev_figure(pair, lane, margin_m=margin), out)
    console.print(f"wrote {out}")
    if frames is not None:
        save_figure(frames_figure(ego_evidence(pair.trajectory), lane, title=pair.pair_id), frames)
        console.print(f"wrote {frames}")


def register(app: typer.Typer) -> None:
    app.command()(plot)
