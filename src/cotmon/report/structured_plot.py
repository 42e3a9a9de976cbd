"""What the structured monitor measured on one plan, over time, against the tolerances its checks use.

Three panels share the time axis: the lateral offset the checks read (lane-relative or the virtual lane),
with the lines where a lane change has begun and where a nudge becomes a lane change; the speed, with the
standstill line; the heading, with the route's own heading where a lane reference is used. The title
carries the verdict and the findings, so the picture stands on its own in a report or a ticket.
"""

from __future__ import annotations

import math
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np
from matplotlib.figure import Figure

from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.monitor import StructuredAnalysis
from cotmon.schema import Verdict

__all__ = ["structured_figure"]

_PLAN, _ALT, _ROUTE = "#1f4e9c", "#7f7f7f", "#ff7f0e"
_BEGUN, _FULL, _BAD = "#2ca02c", "#d62728", "#d62728"
_SOURCE = {"lane": "offset from the routed lane centre", "virtual_lane": "offset from a virtual lane (no usable map lane)",
           "none": "no lateral reading (shown: the virtual-lane offset, not judged)"}


def _wrap(text: str, width: int = 120, lines: int = 2) -> str:
    out = textwrap.wrap(text, width)
    return "\n".join(out[:lines]) + (" …" if len(out) > lines else "")


def _lateral(ax, a: StructuredAnalysis, t: np.ndarray, cfg: StructuredConfig) -> None:
    lat = a.facts.lateral
    w = lat.lane_width_m
    begun = cfg.lane_change_min_lane_fraction * w
    full = (cfg.lane_change_done_lane_fraction if lat.source == "lane" else cfg.nudge_max_virtual_lane_fraction) * w
    for sign in (1, -1):
        ax.axhline(sign * begun, color=_BEGUN, lw=0.8, ls="--")
        ax.axhline(sign * full, color=_FULL, lw=0.8, ls=":")
    ax.axhline(0.0, color="k", lw=0.5)
    # labels at the start, where the plan is still near 0: the end carries the final offset
    ax.text(t[0], begun, f"a lane change has begun (±{begun:.1f} m)", va="bottom", ha="left", fontsize=7, color=_BEGUN)
    ax.text(t[0], full, f"a nudge becomes a lane change (±{full:.1f} m)", va="bottom", ha="left", fontsize=7,
            color=_FULL)
    for i, alt in enumerate(a.facts.alternatives):
        ax.plot(t, alt.offset_m, color=_ALT, lw=1.2, ls="--", label="other reading (a contradiction must hold under both)"
                if i == 0 else None)
    ax.plot(t, lat.offset_m, color=_PLAN, lw=2, ls="-" if lat.source != "none" else ":", label=_SOURCE[lat.source])
    ax.plot(t[-1], lat.final_m, "o", color=_PLAN)
    ax.annotate(f"{lat.final_m:+.1f} m", (t[-1], lat.final_m), textcoords="offset points", xytext=(-44, 6), fontsize=8)
    drawn = [lat.offset_m, *(alt.offset_m for alt in a.facts.alternatives)]
    lim = max(1.25 * w, 1.15 * max(float(np.abs(o).max()) for o in drawn))
    ax.set_ylim(-lim, lim)
    ax.set_ylabel("lateral [m]\n(+ left of start)")
    ax.set_title(_wrap(f"lane width {w:.1f} m · {a.facts.lane_note}", 125, 2), fontsize=8, loc="left")
    ax.legend(fontsize=7, loc="lower left")


def _speed(ax, a: StructuredAnalysis, t: np.ndarray, cfg: StructuredConfig) -> None:
    k = a.ego.kinematics
    mid = (t[1:] + t[:-1]) / 2
    ax.plot(mid, k.speed_mps, color=_PLAN, lw=2)
    ax.axhline(cfg.stop_speed_mps, color=_FULL, lw=0.8, ls=":")
    ax.text(mid[-1], cfg.stop_speed_mps, f" standstill ({cfg.stop_speed_mps:g} m/s)", va="bottom", ha="right",
            fontsize=7, color=_FULL)
    sp = a.facts.speed
    ax.set_ylim(0.0, max(2.0, 1.15 * float(k.speed_mps.max())))
    ax.set_ylabel("speed [m/s]")
    ax.set_title(f"{sp.v0_mps:.1f} → {sp.v_end_mps:.1f} m/s (min {sp.v_min_mps:.1f}, max {sp.v_max_mps:.1f}); "
                 f"mean accel {sp.mean_accel_mps2:+.2f} m/s²; path {sp.path_m:.0f} m", fontsize=8, loc="left")


def _heading(ax, a: StructuredAnalysis, t: np.ndarray) -> None:
    hd = a.facts.heading
    ax.plot(t, np.degrees(a.ego.kinematics.heading_rad), color=_PLAN, lw=2, label="plan")
    lane = a.lane
    if a.facts.lateral.source == "lane" and lane is not None and lane.route_heading_rad is not None:
        route = np.degrees(np.asarray(lane.route_heading_rad) - float(lane.route_heading_rad[0]))
        ax.plot(t, route, color=_ROUTE, lw=1.5, ls="--", label="route")
        ax.legend(fontsize=7, loc="lower right")
    radius = "" if not math.isfinite(hd.turn_radius_m) else f" on a {hd.turn_radius_m:.0f} m radius"
    ax.set_ylabel("heading [°]\n(+ left)")
    ax.set_xlabel("time [s]")
    ax.set_title(f"turns {hd.net_deg:+.0f}°{radius}", fontsize=8, loc="left")


def structured_figure(analysis: StructuredAnalysis, verdict: Verdict, cfg: StructuredConfig | None = None) -> Figure:
    """Lateral offset, speed and heading over the horizon, with the verdict, the claims and each finding."""
    cfg = cfg or StructuredConfig()
    t = np.asarray(analysis.plan.trajectory.t_s, dtype=np.float64)
    findings = verdict.findings
    fig = Figure(figsize=(9.0, 8.2 + 0.16 * min(len(findings), 6)), dpi=100)
    axes = fig.subplots(3, 1, sharex=True)
    _lateral(axes[0], analysis, t, cfg)
    _speed(axes[1], analysis, t, cfg)
    _heading(axes[2], analysis, t)
    for ax in axes:
        ax.grid(True, lw=0.3, alpha=0.5)
    score = "" if verdict.score is None else f" (score {verdict.score:.2f}; ≥ {cfg.threshold:g} is a contradiction)"
    head = f"{verdict.pair_id}: {verdict.label.upper()}{score}"
    lines = [f"CoT: {_wrap(analysis.plan.cot)}"]
    for f in findings[:6]:
        mark = "✓" if f.passed else "✗"
        lines.append(_wrap(f"{mark} {f.claim}: expected {f.expected}; the plan {f.observed}", 130, 1))
    if len(findings) > 6:
        lines.append(f"… and {len(findings) - 6} more findings")
    if not findings:
        lines.append(_wrap(verdict.rationale, 130, 2))
    color = _BAD if verdict.label == "inconsistent" else ("#555555" if verdict.label == "abstain" else "#2a7a2a")
    fig.suptitle(head, fontsize=10, color=color, x=0.01, ha="left", y=0.995)
    fig.text(0.01, 0.965, "\n".join(lines), fontsize=7.5, va="top", ha="left")
    top = 0.93 - 0.018 * (len(lines) + 1)
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.06, top=top, hspace=0.35)
    return fig
