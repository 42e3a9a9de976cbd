"""Bird's-eye-view and frame-of-reference plots (matplotlib, Agg backend), returned as Figures.

Everything is drawn in the rig frame at t0 (+x forward, +y left), so a plot reads the same whatever the
map's world yaw. ``png_bytes`` renders a Figure for the HTML report and the annotation tool.
"""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np
from matplotlib.figure import Figure

from cotmon.evidence.ego import EgoEvidence
from cotmon.evidence.lane import LaneEvidence
from cotmon.kinematics.frames import rig_from_world
from cotmon.maps.model import MapGeometry, map_geometry, map_in_rig
from cotmon.schema import Pair

__all__ = ["bev_figure", "frames_figure", "png_bytes", "save_figure"]

_EGO_LENGTH_M, _EGO_WIDTH_M, _EGO_REAR_TO_CENTER_M = 5.18, 2.07, 1.45  # artifact-facts §1.5
_VIEW_MARGIN_M = 20.0
_C = {
    "center": "#9bb7d4",
    "edge": "#c8c8c8",
    "road": "#555555",
    "stop": "#d62728",
    "route": "#ff7f0e",
    "traj": "#1f4e9c",
    "actor": "#7f7f7f",
    "ego": "#1f4e9c",
}


def _rig_actors(pair: Pair) -> list[tuple[str, np.ndarray]]:
    if not pair.actors:
        return []
    world = pair.map is None or pair.map.frame == "world"
    out = []
    for a in pair.actors:
        poly = np.asarray(a.polygon)
        if world:
            if not pair.trajectory.has_world:
                return []
            poly = rig_from_world(poly, pair.trajectory.xy_world_m[0], pair.trajectory.yaw0_world_rad)
        out.append((a.id, poly))
    return out


def _ego_box() -> np.ndarray:
    cx, hl, hw = _EGO_REAR_TO_CENTER_M, _EGO_LENGTH_M / 2, _EGO_WIDTH_M / 2
    return np.array([[cx - hl, -hw], [cx + hl, -hw], [cx + hl, hw], [cx - hl, hw], [cx - hl, -hw]])


def _view(xy: np.ndarray, margin_m: float) -> tuple[tuple[float, float], tuple[float, float]]:
    lo, hi = xy.min(axis=0) - margin_m, xy.max(axis=0) + margin_m
    span = max(hi - lo)
    mid = (lo + hi) / 2
    return (mid[0] - span / 2, mid[0] + span / 2), (mid[1] - span / 2, mid[1] + span / 2)


def _visible(line: np.ndarray, xlim: tuple[float, float], ylim: tuple[float, float]) -> bool:
    return bool(
        (line[:, 0].max() >= xlim[0])
        and (line[:, 0].min() <= xlim[1])
        and (line[:, 1].max() >= ylim[0])
        and (line[:, 1].min() <= ylim[1])
    )


def bev_figure(
    pair: Pair,
    lane: LaneEvidence | None = None,
    *,
    margin_m: float = _VIEW_MARGIN_M,
    geometry: MapGeometry | None = None,
) -> Figure:
    """Trajectory over lane centres/edges, road edges, stop lines, the chosen route and t0 actors."""
    fig = Figure(figsize=(7.5, 7.5), dpi=110)
    ax = fig.add_subplot(1, 1, 1)
    xy = np.asarray(pair.trajectory.xy_rig_m)
    xlim, ylim = _view(xy, margin_m)
    if geometry is None and pair.map is not None and pair.map.lanes is not None:
        geometry = map_geometry(pair.map, file=pair.scene_file)
        if geometry.frame == "world" and not pair.trajectory.has_world:
            geometry = None
        elif geometry is not None:
            geometry = map_in_rig(geometry, pair)
    if geometry is not None:
        for e in geometry.road_edges:
            if _visible(e, xlim, ylim):
                ax.plot(e[:, 0], e[:, 1], color=_C["road"], lw=1.0, zorder=1)
        for edges in (geometry.left_edges, geometry.right_edges):
            for e in edges:
                if e is not None and _visible(e, xlim, ylim):
                    ax.plot(e[:, 0], e[:, 1], color=_C["edge"], lw=0.6, zorder=1)
        for c in geometry.centers:
            if len(c) >= 2 and _visible(c, xlim, ylim):
                ax.plot(c[:, 0], c[:, 1], color=_C["center"], lw=0.8, ls="--", zorder=2)
                m = len(c) // 2
                if m + 1 < len(c):  # travel direction
                    ax.annotate(
                        "",
                        xy=c[m + 1],
                        xytext=c[m],
                        zorder=2,
                        arrowprops={"arrowstyle": "->", "color": _C["center"], "lw": 0.8},
                    )
        for e in geometry.stop_lines:
            if _visible(e, xlim, ylim):
                ax.plot(e[:, 0], e[:, 1], color=_C["stop"], lw=1.6, zorder=3)
    for aid, poly in _rig_actors(pair):
        if aid == "EGO" or not _visible(poly, xlim, ylim):
            continue
        ax.fill(poly[:, 0], poly[:, 1], color=_C["actor"], alpha=0.5, zorder=4)
    box = _ego_box()
    ax.fill(box[:, 0], box[:, 1], color=_C["ego"], alpha=0.35, zorder=5, label="ego at t0")
    if lane is not None and lane.available and lane.route_xy_rig_m is not None:
        r = lane.route_xy_rig_m
        ax.plot(
            r[:, 0],
            r[:, 1],
            color=_C["route"],
            lw=3.0,
            alpha=0.7,
            zorder=6,
            label=f"route ({lane.preset}, {len(lane.route_lanes)} lanes)",
        )
    ax.plot(xy[:, 0], xy[:, 1], color=_C["traj"], lw=2.0, zorder=7, label="plan (6.4 s)")
    ticks = np.arange(0, len(xy), max(1, int(round(0.8 / pair.trajectory.dt_s))))
    ax.plot(xy[ticks, 0], xy[ticks, 1], "o", color=_C["traj"], ms=3.5, zorder=8)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("x forward [m] (rig frame at t0)")
    ax.set_ylabel("y left [m]")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(loc="upper left", fontsize=8, framealpha=0.85)
    title = pair.pair_id
    if lane is not None:
        if lane.available:
            q = lane.quality
            title += (
                f"\nlane ref: {'trustworthy' if lane.trustworthy else 'NOT trustworthy'}; "
                f"coverage {q.get('progress_coverage')}, max|e| {q.get('max_abs_offset_m')} m, "
                f"Δψ {q.get('heading_mismatch_deg')}°"
            )
        else:
            title += f"\nno lane reference: {lane.reason}"
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return fig


def frames_figure(ego: EgoEvidence, lane: LaneEvidence, *, title: str | None = None) -> Figure:
    """Paper Fig. 5: the plan against the ego's initial-heading ray (a) and against the route (b)."""
    fig = Figure(figsize=(10, 4.2), dpi=110)
    a, b = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    xy = np.asarray(ego.xy_m)
    a.axhline(0.0, color="k", lw=0.8, ls="--", label="initial-heading ray")
    a.plot(xy[:, 0], xy[:, 1], color=_C["traj"], lw=2)
    a.plot(xy[-1, 0], xy[-1, 1], "o", color=_C["traj"])
    a.annotate(f"y = {xy[-1, 1]:+.1f} m", xy[-1], textcoords="offset points", xytext=(-60, 8), fontsize=9)
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x forward [m]")
    a.set_ylabel("y left [m]")
    a.set_title("(a) ego frame  φ_ego(τ)", fontsize=10)
    a.grid(True, lw=0.3, alpha=0.5)
    a.legend(fontsize=8, loc="best")
    if lane.available and lane.s_m is not None and lane.offset_m is not None:
        s, e = lane.s_m, lane.offset_m
        b.axhline(0.0, color=_C["route"], lw=3, alpha=0.7, label="route centre")
        b.plot(s, e, color=_C["traj"], lw=2)
        k = int(np.argmax(np.abs(e)))
        b.plot(s[k], e[k], "o", color=_C["traj"])
        b.annotate(
            f"max |e| = {abs(e[k]):.1f} m", (s[k], e[k]), textcoords="offset points", xytext=(-40, 8), fontsize=9
        )
        lim = max(4.0, 1.2 * float(np.abs(e).max()))
        b.set_ylim(-lim, lim)
        b.legend(fontsize=8, loc="best")
        b.set_title(
            "(b) lane-relative  φ_lane(τ, route)" + ("" if lane.trustworthy else "  [not trustworthy]"), fontsize=10
        )
    else:
        b.text(
            0.5,
            0.5,
            f"no lane reference:\n{lane.reason}",
            ha="center",
            va="center",
            transform=b.transAxes,
            fontsize=9,
            wrap=True,
        )
        b.set_title("(b) lane-relative", fontsize=10)
    b.set_xlabel("progress s along route [m]")
    b.set_ylabel("offset e (+ left) [m]")
    b.grid(True, lw=0.3, alpha=0.5)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return fig


def png_bytes(fig: Figure, dpi: int | None = None) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)  # a bare Figure: no pyplot state to close
    return buf.getvalue()


def save_figure(fig: Figure, path: str | Path, dpi: int | None = None) -> Path:
    path = Path(path)
    path.write_bytes(png_bytes(fig, dpi))
    return path
