"""``cotmon evidence``: the numbers a monitor looks at for one pair."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from cotmon.cli.common import EgoCompat, LanePreset, RecordedLanes, console, load, print_json
from cotmon.data import with_scene
from cotmon.errors import ConfigError
from cotmon.evidence.ego import ego_evidence
from cotmon.evidence.lane import lane_evidence
from cotmon.schema import Pair


class Frame(str, Enum):
    ego = "ego"
    lane = "lane"
    both = "both"


def ego_section(pair: Pair, compat: str) -> dict[str, Any]:
    if compat == "paper" and pair.trajectory.xy_world_m is None:
        raise ConfigError("--compat paper needs world poses, which this pair does not have")
    return ego_evidence(pair.trajectory, compat).as_dict()


def render_table(title: str, rows: list[dict[str, Any]], columns: list[str]) -> Table:
    table = Table(title=title, title_justify="left")
    for c in columns:
        table.add_column(c, justify="right")
    for row in rows:
        table.add_row(*("" if row.get(c) is None else str(row.get(c)) for c in columns))
    return table


def render_summary(title: str, summary: dict[str, Any]) -> Table:
    table = Table(title=title, title_justify="left", show_header=False)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for k, v in summary.items():
        table.add_row(k, str(v))
    return table


EGO_COLUMNS = ["t", "x", "y", "speed", "lat_vel", "accel", "heading_deg"]
LANE_COLUMNS = ["t", "s_lane", "offset_m", "delta_offset_m", "speed", "lat_vel", "accel", "heading_deg"]


def lane_section(pair: Pair, preset: str) -> dict[str, Any]:
    """Lane-relative evidence (owned by the maps issue); ``available`` false says why there is none."""
    return lane_evidence(with_scene(pair), preset).as_dict()  # type: ignore[arg-type]


def print_lane(lane: dict[str, Any]) -> None:
    if not lane["available"]:
        console.print(f"[yellow]no lane reference[/]: {lane['reason']}")
        return
    q = lane["quality"]
    verdict = "[green]trustworthy[/]" if lane["trustworthy"] else "[red]not trustworthy[/]"
    console.print(render_table(f"Lane evidence ({lane['preset']} preset)", lane["table_rows"], LANE_COLUMNS))
    console.print(render_summary("Lane summary", lane["summary"]))
    flags = {k: v for k, v in q.items() if k != "thresholds"}
    console.print(render_summary(f"Lane reference quality: {verdict}", flags))


def evidence(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl")],
    clip: Annotated[str, typer.Option("--clip", help="Pair id (clip_id), or any part of it that names one pair")],
    frame: Annotated[Frame, typer.Option(help="ego, lane or both")] = Frame.ego,
    compat: Annotated[
        EgoCompat, typer.Option(help="rig: true rig frame; paper: the artifact's translated world")
    ] = EgoCompat.rig,
    preset: Annotated[
        LanePreset | None,
        typer.Option(help="Lane reference: default (cotmon) or paper (the artifact's); --compat paper implies paper"),
    ] = None,
    recorded_lanes: RecordedLanes = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object")] = False,
) -> None:
    """Print the evidence table and summary for one pair."""
    pair = load(dataset, recorded_lanes=recorded_lanes).find(clip)
    out: dict[str, Any] = {"pair_id": pair.pair_id, "cot": pair.cot}
    if frame in (Frame.ego, Frame.both):
        out["ego"] = ego_section(pair, compat.value)
    if frame in (Frame.lane, Frame.both):
        chosen = preset.value if preset else ("paper" if compat == EgoCompat.paper else "default")
        out["lane"] = lane_section(pair, chosen)
    if as_json:
        print_json(out)
        return
    console.print(f"[bold]{pair.pair_id}[/]\nCoT: {pair.cot}")
    if "ego" in out:
        frame_name = "translated world (paper compat)" if compat == EgoCompat.paper else "rig frame at t0"
        console.print(render_table(f"Ego evidence, {frame_name}", out["ego"]["table_rows"], EGO_COLUMNS))
        console.print(render_summary("Ego summary", out["ego"]["summary"]))
    if "lane" in out:
        print_lane(out["lane"])


def register(app: typer.Typer) -> None:
    app.command()(evidence)
