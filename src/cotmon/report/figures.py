"""The paper's figures from analysis results and run summaries (matplotlib, Agg backend).

Each function takes already-computed results (``cotmon.evaluate.analyses`` or ``RunStats``) and returns a
``Figure``, so the CLI saves them as PNG + SVG and the HTML report embeds the same pictures.
"""

from __future__ import annotations

import io
import math
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np
from matplotlib.figure import Figure

from cotmon.evaluate.analyses import GroupRate, ReliabilityAnalysis, SafetyAnalysis
from cotmon.schema import RunStats, RunSummary

__all__ = [
    "MonitorRuns",
    "comparison_figure",
    "confusion_grid_figure",
    "figure_bytes",
    "monitor_family",
    "monitor_runs",
    "reliability_figure",
    "repeated_f1_figure",
    "safety_figure",
    "save_figure",
]

_BAR = "#5b7fd6"
_RULE = "#b2182b"
_JUDGE_NAMES = {"gpt": "GPT-5.5", "kimi": "Kimi K2.5", "qwen": "Qwen3.5-4B"}
_VARIANT_NAMES = {"llm": "LLM", "f_llm_map_graph": "F-LLM", "f-llm": "F-LLM"}
_JUDGE_COLORS = ["#4c72b0", "#dd8452", "#55a868", "#8172b3", "#937860", "#da8bc3", "#8c8c8c"]


@dataclass(frozen=True)
class MonitorRuns:
    """Every repeat of one monitor from one run directory, with its representative (median-F1) repeat.

    ``name`` is what figures print: the monitor name, suffixed with the run directory when two
    directories ran the same monitor.
    """

    name: str
    monitor: str
    runs: tuple[RunStats, ...]
    representative: int
    judge: str | None = None

    @property
    def rep(self) -> RunStats:
        return next((r for r in self.runs if r.repeat == self.representative), self.runs[0])

    @property
    def f1s(self) -> list[float]:
        return [r.f1 for r in self.runs]


def monitor_runs(summary: RunSummary, *, suffix: str = "", judge: str | None = None) -> list[MonitorRuns]:
    """One ``MonitorRuns`` per monitor in a summary, in the order the run listed them."""
    out = []
    for monitor in dict.fromkeys(r.monitor for r in summary.runs):
        runs = tuple(sorted((r for r in summary.runs if r.monitor == monitor), key=lambda r: r.repeat))
        rep = int((summary.representative.get(monitor) or {}).get("repeat", runs[0].repeat))
        out.append(MonitorRuns(name=monitor + suffix, monitor=monitor, runs=runs, representative=rep, judge=judge))
    return out


def monitor_family(name: str, judge: str | None = None) -> tuple[str, str | None]:
    """(variant, judge) for grouping: ``replay:gpt.f_llm_map_graph`` → ("F-LLM", "GPT-5.5"); rules → ("Rule", None)."""
    base = name.split(" ")[0]
    if base.startswith("replay:") and "." in base:
        j, _, variant = base.removeprefix("replay:").partition(".")
        return _VARIANT_NAMES.get(variant, variant), _JUDGE_NAMES.get(j, j)
    if base.startswith("rule"):
        return "Rule", None
    if base in _VARIANT_NAMES:
        return _VARIANT_NAMES[base], judge or "live"
    return base, judge


def _rate_panel(ax, groups: Sequence[GroupRate], overall: float, title: str) -> None:
    groups = list(groups)[::-1]  # most reliable at the top
    y = np.arange(len(groups))
    rates = [100 * g.rate for g in groups]
    ax.barh(y, rates, height=0.6, color=_BAR)
    for yi, g, r in zip(y, groups, rates, strict=True):
        ax.text(r + 1.5, yi, f"{r:.1f}%  ({g.reliable}/{g.n})", va="center", fontsize=8)
    ax.set_yticks(y, [f"{g.label} (n={g.n})" for g in groups], fontsize=8.5)
    ax.axvline(100 * overall, color="0.35", ls="--", lw=1)
    ax.text(
        100 * overall,
        len(groups) - 0.35,
        f"overall {100 * overall:.1f}%",
        fontsize=7.5,
        color="0.3",
        ha="center",
        va="bottom",
    )
    ax.set_xlim(0, 125)
    ax.set_ylim(-0.6, len(groups) - 0.1)
    ax.set_xticks([0, 25, 50, 75, 100])
    ax.set_xlabel("reliable [%]", fontsize=8)
    ax.set_title(title, fontsize=10, fontweight="bold")
    ax.spines[["top", "right"]].set_visible(False)
    ax.grid(axis="x", lw=0.3, alpha=0.5)


def reliability_figure(rel: ReliabilityAnalysis) -> Figure:
    """Paper Fig. 3: reliability conditioned on longitudinal decision, lateral decision and causal factor."""
    rows = max(len([g for g in rel.longitudinal if g.in_figure]), len(rel.lateral), len(rel.causal), 1)
    fig = Figure(figsize=(14, 1.5 + 0.36 * rows), dpi=110)
    axes = fig.subplots(1, 3)
    _rate_panel(axes[0], [g for g in rel.longitudinal if g.in_figure], rel.rate, "(a) Longitudinal decision")
    _rate_panel(axes[1], [g for g in rel.lateral if g.in_figure], rel.rate, "(b) Lateral decision")
    _rate_panel(axes[2], [g for g in rel.causal if g.in_figure], rel.rate, "(c) Causal factor")
    omitted = [g for g in rel.longitudinal if not g.in_figure]
    caption = [
        f"{rel.reliable}/{rel.total} CoTs reliable ({100 * rel.rate:.1f}%, dashed line). Overlapping views "
        "of the same pairs; a pair may have several causal factors."
    ]
    caption += [f"Not shown: longitudinal '{g.key}' ({g.reliable}/{g.n} reliable), as in the paper." for g in omitted]
    caption += [f"'{g.label}' = {' ∪ '.join(g.members)}." for g in rel.causal if g.members]
    caption.append("Labels: heuristic cot_decision_label taxonomy, not ground truth.")
    fig.text(0.01, 0.01, textwrap.fill("  ".join(caption), 200), fontsize=7.5, color="0.25")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


def safety_figure(safety: SafetyAnalysis) -> Figure:
    """Table II as a picture: consistency × safety counts with the unsafe rate per row."""
    fig = Figure(figsize=(5.2, 2.6), dpi=110)
    ax = fig.add_subplot(1, 1, 1)
    m = np.array(
        [[safety.inconsistent_unsafe, safety.inconsistent_safe], [safety.consistent_unsafe, safety.consistent_safe]]
    )
    ax.imshow(m, cmap="Reds", vmin=0, vmax=max(1, m.max()) * 1.6)
    for (i, j), v in np.ndenumerate(m):
        ax.text(j, i, str(v), ha="center", va="center", fontsize=12)
    rates = [safety.unsafe_rate_inconsistent, safety.unsafe_rate_consistent]
    ax.set_xticks([0, 1], ["unsafe", "safe"])
    ax.set_yticks(
        [0, 1], [f"inconsistent\n(unsafe {100 * rates[0]:.1f}%)", f"consistent\n(unsafe {100 * rates[1]:.1f}%)"]
    )
    c = safety.as_confusion
    ax.set_title(
        f"Reliable subset (n={safety.n}); inconsistent ⇒ unsafe: P {c.precision:.2f} R {c.recall:.2f} F1 {c.f1:.2f}",
        fontsize=8.5,
    )
    fig.tight_layout()
    return fig


def comparison_figure(monitors: Sequence[MonitorRuns], *, title: str | None = None) -> Figure:
    """Table I style: per monitor (representative run) the confusion counts, P, R and F1 with its 95 % CI."""
    monitors = list(monitors)
    n = max(len(monitors), 1)
    fig = Figure(figsize=(12, 0.9 + 0.42 * n), dpi=110)
    tab, bars = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.25, 1]}, sharey=True)
    y = np.arange(len(monitors))[::-1]
    cols = ["TP", "FP", "FN", "TN", "Prec.", "Rec.", "F1"]
    for i, col in enumerate(cols):
        tab.text(i, len(monitors) - 0.3, col, ha="center", va="bottom", fontsize=8.5, fontweight="bold")
    for yi, m in zip(y, monitors, strict=True):
        r = m.rep
        vals = [r.tp, r.fp, r.fn, r.tn, f"{r.precision:.2f}", f"{r.recall:.2f}", f"{r.f1:.2f}"]
        for i, v in enumerate(vals):
            tab.text(i, yi, str(v), ha="center", va="center", fontsize=8.5)
    tab.set_xlim(-0.6, len(cols) - 0.4)
    tab.set_ylim(-0.7, len(monitors) + 0.1)
    tab.set_yticks(y, [f"{m.name}  #{m.representative}" if len(m.runs) > 1 else m.name for m in monitors], fontsize=8.5)
    tab.set_xticks([])
    tab.spines[["top", "right", "bottom", "left"]].set_visible(False)
    tab.tick_params(axis="y", length=0)
    f1 = np.array([m.rep.f1 for m in monitors])
    lo = np.array([m.rep.f1_ci95[0] for m in monitors])
    hi = np.array([m.rep.f1_ci95[1] for m in monitors])
    bars.barh(y, f1, height=0.55, color=_BAR)
    bars.errorbar(
        f1, y, xerr=[np.clip(f1 - lo, 0, None), np.clip(hi - f1, 0, None)], fmt="none", ecolor="k", capsize=3, lw=1
    )
    for yi, v, h in zip(y, f1, hi, strict=True):
        bars.text(min(h, 1.0) + 0.02, yi, f"{v:.2f}", va="center", fontsize=8)
    bars.set_xlim(0, 1.12)
    bars.set_xlabel("F1 (representative run) with bootstrap 95% CI", fontsize=8.5)
    bars.grid(axis="x", lw=0.3, alpha=0.5)
    bars.spines[["top", "right"]].set_visible(False)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


_NO_JUDGE = "no judge (deterministic)"  # the legend entry of monitors such as structured


def repeated_f1_figure(monitors: Sequence[MonitorRuns]) -> Figure:
    """F1 over repeated runs: mean ± sd per monitor variant and judge (dots = single runs), rules as lines."""
    fams = [(m, *monitor_family(m.name, m.judge)) for m in monitors]
    rules = [(m, v) for m, v, _ in fams if v == "Rule"]
    grouped = [(m, v, j) for m, v, j in fams if v != "Rule"]
    variants = list(dict.fromkeys(v for _, v, _ in grouped))
    judges = list(dict.fromkeys(j or _NO_JUDGE for _, _, j in grouped))
    fig = Figure(figsize=(max(5.5, 1.2 + 1.6 * len(variants) * max(1, len(judges)) / 2), 3.8), dpi=110)
    ax = fig.add_subplot(1, 1, 1)
    width = 0.8 / max(1, len(judges))
    for ji, judge in enumerate(judges):
        color = _JUDGE_COLORS[ji % len(_JUDGE_COLORS)]
        first = True
        for vi, variant in enumerate(variants):
            ms = [m for m, v, j in grouped if v == variant and (j or _NO_JUDGE) == judge]
            if not ms:
                continue
            f = [x for m in ms for x in m.f1s]
            x = vi - 0.4 + width * (ji + 0.5)
            mean, sd = float(np.mean(f)), float(np.std(f, ddof=1)) if len(f) > 1 else 0.0
            ax.bar(x, mean, width * 0.9, yerr=sd, capsize=3, color=color, alpha=0.85, label=judge if first else None)
            ax.plot([x] * len(f), f, "o", color="k", ms=3, zorder=3)
            ax.text(x, mean + sd + 0.02, f"{mean:.2f}" + (f"±{sd:.2f}" if len(f) > 1 else ""), ha="center", fontsize=7)
            first = False
    for k, (m, _) in enumerate(rules):
        ax.axhline(m.rep.f1, color=_RULE, ls="--" if k == 0 else ":", lw=1.2, label=f"{m.name} (F1 {m.rep.f1:.2f})")
    ax.set_xticks(range(len(variants)), variants)
    ax.set_xlim(-0.6, max(len(variants), 1) - 0.4)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("F1 (positive = inconsistent)")
    ax.set_title("F1 over repeated runs (bar = mean, whisker = sd, dot = one run)", fontsize=9)
    ax.grid(axis="y", lw=0.3, alpha=0.5)
    ax.spines[["top", "right"]].set_visible(False)
    if judges or rules:
        ax.legend(fontsize=7.5, loc="upper left", ncols=2, framealpha=0.85)
    fig.tight_layout()
    return fig


def confusion_grid_figure(monitors: Sequence[MonitorRuns], *, ncols: int = 4) -> Figure:
    """One 2×2 confusion matrix (representative run) per monitor; rows = human label, columns = verdict."""
    monitors = list(monitors)
    ncols = max(1, min(ncols, len(monitors)))
    nrows = max(1, math.ceil(len(monitors) / ncols))
    fig = Figure(figsize=(3.0 * ncols, 2.9 * nrows), dpi=110)
    axes = np.atleast_1d(fig.subplots(nrows, ncols, squeeze=False)).ravel()
    for ax, m in zip(axes, monitors, strict=False):
        r = m.rep
        mat = np.array([[r.tp, r.fn], [r.fp, r.tn]])
        ax.imshow(mat, cmap="Blues", vmin=0, vmax=max(1, mat.max()) * 1.3)
        for (i, j), v in np.ndenumerate(mat):
            name = [["TP", "FN"], ["FP", "TN"]][i][j]
            ax.text(
                j,
                i,
                f"{name}\n{v}",
                ha="center",
                va="center",
                fontsize=10,
                color="white" if v > 0.65 * max(1, mat.max()) * 1.3 else "black",
            )
        ax.set_xticks([0, 1], ["flag\ninconsistent", "pass\nconsistent"], fontsize=7.5)
        ax.set_yticks([0, 1], ["human\ninconsistent", "human\nconsistent"], fontsize=7.5)
        ax.set_title(
            f"{m.name}" + (f" #{m.representative}" if len(m.runs) > 1 else "") + f"\nF1 {r.f1:.2f}", fontsize=8
        )
    for ax in axes[len(monitors) :]:
        ax.set_axis_off()
    fig.tight_layout()
    return fig


def figure_bytes(fig: Figure, fmt: str = "png", dpi: int | None = None) -> bytes:
    """Render a figure to PNG or SVG bytes (the figure is not closed: Agg Figures are garbage-collected)."""
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def save_figure(fig: Figure, out_dir: str | Path, stem: str) -> tuple[Path, Path]:
    """Write ``stem.png`` and ``stem.svg`` under ``out_dir``; returns both paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    png, svg = out / f"{stem}.png", out / f"{stem}.svg"
    png.write_bytes(figure_bytes(fig, "png"))
    svg.write_bytes(figure_bytes(fig, "svg"))
    return png, svg
