"""What the structured monitor measured on one plan, over time, against the tolerances its checks use.

Three panels share the time axis: the lateral offset the checks read (lane-relative or the virtual lane),
with the lines its lateral checks compare against; the speed (the window average the checks read, and the
raw step speed), with the standstill line; the heading, with the route's own heading where a lane
reference is used. The header carries the verdict and every finding, failed ones first, so the picture
stands on its own in a report or a ticket. Text from the CoT is drawn literally (no TeX: a "$" is a "$").
"""

from __future__ import annotations

import math
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np
from matplotlib.figure import Figure

from cotmon.monitors.structured.config import StructuredConfig
from cotmon.monitors.structured.facts import virtual_lane_offsets
from cotmon.monitors.structured.monitor import StructuredAnalysis
from cotmon.schema import Verdict

__all__ = ["structured_figure"]

_PLAN, _ALT, _RAW, _ROUTE = "#1f4e9c", "#7f7f7f", "#9bb7d4", "#ff7f0e"
_BEGUN, _UNDER_WAY, _FULL, _NUDGE = "#2ca02c", "#bcbd22", "#d62728", "#9467bd"
_BAD, _GOOD, _MUTED = "#d62728", "#2a7a2a", "#555555"
_SOURCE = {
    "lane": "offset from the routed lane centre",
    "virtual_lane": "offset from a virtual lane (no usable map lane)",
}
_LITERAL = {"parse_math": False}  # CoT and findings are plain text, not mathtext
_MAX_FINDINGS = 8


def _wrap(text: str, width: int, lines: int) -> list[str]:
    out = textwrap.wrap(text, width, subsequent_indent="   ")
    return [*out[: lines - 1], out[lines - 1] + " …"] if len(out) > lines else out


def _thresholds(ax, a: StructuredAnalysis, t: np.ndarray, cfg: StructuredConfig) -> None:
    """The lateral levels the checks compare with (checks.lane_change_happened, check_side_move), mirrored
    on both sides; labelled on the side the plan ends on."""
    lat = a.facts.lateral
    w = lat.lane_width_m
    levels = [
        (cfg.lane_change_min_lane_fraction * w, _BEGUN, "--", "a lane change has begun"),
        (
            cfg.lane_change_under_way_lane_fraction * w,
            _UNDER_WAY,
            "-.",
            f"a lane change if still moving out ≥ {cfg.lane_change_begun_mps:g} m/s",
        ),
        (
            cfg.lane_change_done_lane_fraction * w,
            _FULL,
            ":",
            "a lane change (what keep lane rules out)" + ("; a nudge's limit" if lat.source == "lane" else ""),
        ),
    ]
    if lat.source == "virtual_lane":  # without a map, a nudge may go further before it counts as a lane change
        levels.append((cfg.nudge_max_virtual_lane_fraction * w, _NUDGE, ":", "a nudge's limit without a map"))
    if lat.source == "lane" and any(c.maneuver == "keep_lane" for c in a.parsed.firm):  # checks.check_stay_in_lane
        levels.append((cfg.keep_lane_done_lane_fraction * w, _FULL, "--", "what the stated keep lane rules out"))
    side = 1.0 if lat.final_m >= 0 else -1.0
    for y, color, ls, text in levels:
        for sign in (1, -1):
            ax.axhline(sign * y, color=color, lw=0.9, ls=ls)
        ax.text(
            t[0],
            side * y,
            f"{text} (±{y:.1f} m)",
            va="bottom" if side > 0 else "top",
            ha="left",
            fontsize=6.5,
            color=color,
            **_LITERAL,
        )


def _lateral(ax, a: StructuredAnalysis, t: np.ndarray, cfg: StructuredConfig) -> None:
    lat = a.facts.lateral
    w = lat.lane_width_m
    ax.axhline(0.0, color="k", lw=0.5)
    if lat.source == "none":
        # no reading was trusted: show both readings of the road's bend, and the side they agree on if any
        k = a.ego.kinematics
        readings = virtual_lane_offsets(a.ego.xy_m, k.heading_rad, cfg, k.dt_s)
        drawn = [readings["median"], readings["endpoints"]]
        ax.plot(t, readings["median"], color=_PLAN, lw=1.5, ls=":", label="reading: road at the median curvature")
        ax.plot(
            t, readings["endpoints"], color=_ALT, lw=1.5, ls=":", label="reading: aligned with the road at both ends"
        )
        if lat.side_hint_m is not None:
            ax.plot(
                t[-1], lat.side_hint_m, "D", color=_BAD, label=f"side both agree on: {lat.side_hint_m:+.1f} m (judged)"
            )
        note = "no lateral reading: sizes are not judged"
    else:
        _thresholds(ax, a, t, cfg)
        drawn = [lat.offset_m, *(alt.offset_m for alt in a.facts.alternatives)]
        road = a.facts.road
        others = [alt for alt in a.facts.alternatives if alt is not road]
        for i, alt in enumerate(others):
            ax.plot(
                t,
                alt.offset_m,
                color=_ALT,
                lw=1.2,
                ls="--",
                label="other reading (a contradiction must hold under both)" if i == 0 else None,
            )
        if road is not None:  # the road that runs on past a branch (checks._judged_on_the_road)
            ax.plot(
                t,
                road.offset_m,
                color=_GOOD,
                lw=1.5,
                ls="-.",
                label="offset from the road that runs on (judges a stated side move alone)",
            )
        ax.plot(t, lat.offset_m, color=_PLAN, lw=2, label=_SOURCE[lat.source])
        ax.plot(t[-1], lat.final_m, "o", color=_PLAN)
        note = f"ends {lat.final_m:+.1f} m, moving {lat.end_lat_vel_mps:+.1f} m/s sideways at the end"
    lim = max(1.25 * w, 1.15 * max(float(np.abs(o).max()) for o in drawn))
    ax.set_ylim(-lim, lim)
    ax.set_ylabel("lateral [m]\n(+ left of start)")
    title = f"lane width {w:.1f} m · {note} · {a.facts.lane_note}"
    ax.set_title("\n".join(_wrap(title, 125, 2)), fontsize=8, loc="left", **_LITERAL)
    ax.legend(fontsize=7, loc="lower left" if lat.final_m >= 0 else "upper left")


def _speed(ax, a: StructuredAnalysis, t: np.ndarray, cfg: StructuredConfig) -> None:
    k = a.ego.kinematics
    mid = (t[1:] + t[:-1]) / 2
    ax.plot(mid, k.speed_mps, color=_RAW, lw=1.0, label="per step")
    n = max(1, int(round(cfg.speed_window_s / k.dt_s)))
    if len(k.speed_mps) >= n:  # the window average every speed fact is taken from (facts.trajectory_facts)
        box = np.ones(n) / n
        ax.plot(
            np.convolve(mid, box, mode="valid"),
            np.convolve(k.speed_mps, box, mode="valid"),
            color=_PLAN,
            lw=2,
            label=f"{cfg.speed_window_s:g} s average (what the checks read)",
        )
    ax.axhline(cfg.stop_speed_mps, color=_FULL, lw=0.8, ls=":")
    ax.text(
        mid[-1],
        cfg.stop_speed_mps,
        f"standstill ({cfg.stop_speed_mps:g} m/s)",
        va="bottom",
        ha="right",
        fontsize=7,
        color=_FULL,
    )
    sp = a.facts.speed
    ax.set_ylim(0.0, max(2.0, 1.15 * float(k.speed_mps.max())))
    ax.set_ylabel("speed [m/s]")
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title(
        f"{sp.v0_mps:.1f} → {sp.v_end_mps:.1f} m/s (min {sp.v_min_mps:.1f}, max {sp.v_max_mps:.1f}); "
        f"mean accel {sp.mean_accel_mps2:+.2f} m/s²; path {sp.path_m:.0f} m",
        fontsize=8,
        loc="left",
    )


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


def _header(a: StructuredAnalysis, verdict: Verdict) -> list[str]:
    lines = _wrap(f"CoT: {a.plan.cot}", 125, 2)
    ordered = sorted(verdict.findings, key=lambda f: f.passed)  # failed first (a stable sort keeps claim order)
    for f in ordered[:_MAX_FINDINGS]:
        mark = "✓" if f.passed else "✗"
        lines += _wrap(f"{mark} {f.claim}: expected {f.expected}; the plan {f.observed}", 130, 1 if f.passed else 3)
    if len(ordered) > _MAX_FINDINGS:
        lines.append(f"… and {len(ordered) - _MAX_FINDINGS} more passed findings")
    if not verdict.findings:
        lines += _wrap(verdict.rationale, 130, 3)
    return lines


def structured_figure(analysis: StructuredAnalysis, verdict: Verdict, cfg: StructuredConfig | None = None) -> Figure:
    """Lateral offset, speed and heading over the horizon, with the verdict, the claims and each finding."""
    cfg = cfg or StructuredConfig()
    t = np.asarray(analysis.plan.trajectory.t_s, dtype=np.float64)
    lines = _header(analysis, verdict)
    panels_in = 7.6
    header_in = 0.35 + 0.135 * len(lines)
    height = panels_in + header_in
    fig = Figure(figsize=(9.0, height), dpi=100)
    axes = fig.subplots(3, 1, sharex=True)
    _lateral(axes[0], analysis, t, cfg)
    _speed(axes[1], analysis, t, cfg)
    _heading(axes[2], analysis, t)
    for ax in axes:
        ax.grid(True, lw=0.3, alpha=0.5)
    score = "" if verdict.score is None else f" (score {verdict.score:.3f}; ≥ {cfg.threshold:g} is a contradiction)"
    why = f" [{verdict.abstain_reason}]" if verdict.abstain_reason else ""
    color = _BAD if verdict.label == "inconsistent" else (_MUTED if verdict.label == "abstain" else _GOOD)
    fig.suptitle(
        f"{verdict.pair_id}: {verdict.label.upper()}{score}{why}",
        fontsize=10,
        color=color,
        x=0.01,
        ha="left",
        y=1 - 0.08 / height,
        **_LITERAL,
    )
    fig.text(0.01, 1 - 0.3 / height, "\n".join(lines), fontsize=7.5, va="top", ha="left", linespacing=1.25, **_LITERAL)
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.55 / height, top=1 - (header_in + 0.3) / height, hspace=0.42)
    return fig
