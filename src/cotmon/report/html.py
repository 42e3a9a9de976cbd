"""``cotmon report``: one self-contained HTML page per run (no external assets; works offline).

The page holds the summary table, the figures (base64 PNGs), the label analyses and a card per pair
(camera frame, BEV plot, CoT, each monitor's verdict, score and rationale, the human labels). A few lines
of vanilla JS filter the cards by monitor outcome (TP/FP/FN/TN), taxonomy label and "monitors disagree".
Every piece of text from a dataset or a judge goes through :func:`html.escape`: CoTs and rationales are
data, never markup.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from html import escape
from pathlib import Path
from typing import Any

from cotmon.data import Dataset, open_dataset, with_scene
from cotmon.errors import DataError
from cotmon.evaluate.analyses import Analysis, analyze
from cotmon.evaluate.runner import load_run_config, load_summary
from cotmon.evaluate.store import VerdictRecord, load_records
from cotmon.report import figures as F
from cotmon.schema import Pair, RunSummary

__all__ = ["LoadedRun", "ReportOptions", "load_run", "outcome", "render_report", "write_report"]

RUN_FILE, VERDICTS_FILE = "run.json", "verdicts.jsonl"
CAMERA_MAX_PX = 640
BEV_DPI = 80


@dataclass(frozen=True)
class LoadedRun:
    """A ``cotmon eval --out`` directory read back: its config, summary and every verdict record."""

    path: Path
    config: dict[str, Any]
    summary: RunSummary
    records: tuple[VerdictRecord, ...]
    notes: tuple[str, ...] = ()  # what a reader should hear: verdict lines left out, no verdicts file

    @property
    def dataset(self) -> str:
        return str(self.config.get("dataset") or self.summary.dataset)

    @property
    def recorded_lanes(self) -> bool:
        """Whether the run gave clips without map geometry their recorded lane tables (runs before the
        option existed did not have them)."""
        return bool((self.config.get("options") or {}).get("recorded_lanes", False))

    @property
    def judge(self) -> str | None:
        opts = self.config.get("options") or {}
        return opts.get("judge") or opts.get("model") or self.config.get("judge")


def load_run(run_dir: Path | str) -> LoadedRun:
    """Read a run directory; a missing ``summary.json`` is a DataError naming the folder."""
    run_dir = Path(run_dir)
    if not (run_dir / "summary.json").exists():
        raise DataError(
            "not a cotmon run directory (summary.json not found; run `cotmon eval --out DIR`)", file=str(run_dir)
        )
    config = load_run_config(run_dir) or {}
    summary = load_summary(run_dir)
    skipped: list[int] = []
    records = tuple(load_records(run_dir / VERDICTS_FILE, skipped))
    notes = []
    if not (run_dir / VERDICTS_FILE).exists():
        notes.append(f"{run_dir / VERDICTS_FILE} not found: the run's pairs have no verdicts to show")
    if skipped:
        lines = ", ".join(map(str, skipped[:5])) + (", ..." if len(skipped) > 5 else "")
        notes.append(
            f"{run_dir / VERDICTS_FILE}: {len(skipped)} lines are not verdicts and were left out (line {lines})"
        )
    return LoadedRun(path=run_dir, config=config, summary=summary, records=records, notes=tuple(notes))


def outcome(truth_inconsistent: bool | None, flagged: bool) -> str:
    """TP/FP/FN/TN with inconsistent as the positive class; an abstention counts as not flagged."""
    if truth_inconsistent is None:
        return "—"
    if truth_inconsistent:
        return "TP" if flagged else "FN"
    return "FP" if flagged else "TN"


@dataclass(frozen=True)
class ReportOptions:
    images: bool = True  # camera frames, BEV plots, structured facts figures (the slow, large part of the page)
    title: str | None = None


@dataclass(frozen=True)
class _Monitor:
    runs: F.MonitorRuns
    records: Mapping[str, VerdictRecord]  # representative repeat, by pair id
    flag_counts: Mapping[str, tuple[int, int]] = field(default_factory=dict)  # pair → (flagged, repeats)
    lane_preset: str = "default"  # the run's --lane-preset, so a recomputed facts figure matches its verdicts


def _monitors(runs: Sequence[LoadedRun]) -> list[_Monitor]:
    seen: dict[str, int] = {}
    for r in runs:
        for m in dict.fromkeys(s.monitor for s in r.summary.runs):
            seen[m] = seen.get(m, 0) + 1
    out = []
    for r in runs:
        for mr in F.monitor_runs(r.summary, judge=r.judge):
            if seen[mr.monitor] > 1:
                mr = F.MonitorRuns(
                    name=f"{mr.monitor} ({r.path.name})",
                    monitor=mr.monitor,
                    runs=mr.runs,
                    representative=mr.representative,
                    judge=mr.judge,
                )
            recs = {x.pair_id: x for x in r.records if x.monitor == mr.monitor and x.repeat == mr.representative}
            counts: dict[str, list[int]] = {}
            for x in r.records:
                if x.monitor == mr.monitor:
                    c = counts.setdefault(x.pair_id, [0, 0])
                    c[0] += x.flagged
                    c[1] += 1
            preset = str((r.config.get("options") or {}).get("lane_preset") or "default")
            out.append(_Monitor(mr, recs, {k: (a, b) for k, (a, b) in counts.items()}, preset))
    return out


def _b64(data: bytes, mime: str) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _camera(pair: Pair) -> tuple[str | None, str | None]:
    """Downscaled JPEG data URI of the pair's camera frame, or a reason there is none."""
    if not pair.image:
        return None, "no camera frame in the dataset"
    path = Path(pair.image)
    if not path.exists():
        return None, f"camera frame not found: {path.name}"
    from PIL import Image

    try:
        with Image.open(path) as im:
            im = im.convert("RGB")
            im.thumbnail((CAMERA_MAX_PX, CAMERA_MAX_PX))
            buf = io.BytesIO()
            im.save(buf, format="JPEG", quality=70, optimize=True)
    except OSError as exc:
        return None, f"camera frame unreadable: {exc}"
    return _b64(buf.getvalue(), "image/jpeg"), None


_BEV, _BEV_PLAN_ONLY = "bird's-eye view", "bird's-eye view (no map: the plan alone)"


def _bev(pair: Pair) -> tuple[str, tuple[str | None, str | None]]:
    """(caption, (data URI, reason there is none)): a BEV plot (cotmon.report.plots) of the pair over its
    map, or of the plan alone when it has none, captioned by what was drawn."""
    from cotmon.report import plots  # matplotlib figures load only when a report draws them

    try:
        loaded = with_scene(pair)
        if loaded.map is None or not loaded.map.lanes:  # the plan alone, in its rig frame
            return _BEV_PLAN_ONLY, (
                _b64(_palette_png(plots.png_bytes(plots.bev_figure(loaded), dpi=BEV_DPI)), "image/png"),
                None,
            )
        lane = None
        try:
            from cotmon.evidence.lane import lane_evidence

            lane = lane_evidence(loaded)
        except ImportError:
            pass
        return _BEV, (
            _b64(_palette_png(plots.png_bytes(plots.bev_figure(loaded, lane), dpi=BEV_DPI)), "image/png"),
            None,
        )
    except Exception as exc:  # one bad scene must not cost the whole page; the card says why
        return _BEV, (None, f"BEV failed: {type(exc).__name__}: {exc}")


def _facts(pair: Pair, lane_preset: str) -> tuple[str | None, str | None]:
    """The structured monitor's facts over time (cotmon.report.structured_plot), recomputed for this pair."""
    from cotmon.monitors.structured.monitor import StructuredMonitor
    from cotmon.report import plots
    from cotmon.report.structured_plot import structured_figure

    try:
        loaded = with_scene(pair)
        mon = StructuredMonitor(lane_preset=lane_preset)
        fig = structured_figure(mon.analyse(loaded), mon.check(loaded), mon.config)
        return _b64(_palette_png(plots.png_bytes(fig, dpi=BEV_DPI)), "image/png"), None
    except Exception as exc:  # as for the BEV: the card says why
        return None, f"facts figure failed: {type(exc).__name__}: {exc}"


def _palette_png(png: bytes, colors: int = 64) -> bytes:
    """Line plots survive a 64-colour palette; it makes each BEV about a third of the size."""
    from PIL import Image

    with Image.open(io.BytesIO(png)) as im:
        buf = io.BytesIO()
        im.convert("RGB").quantize(colors=colors).save(buf, format="PNG", optimize=True)
    return buf.getvalue()


def _fig(fig, alt: str = "") -> str:
    alt = alt or (fig.axes[0].get_title() if fig.axes else "") or "figure"
    return f'<img class="fig" alt="{_e(alt)}" src="{_b64(F.figure_bytes(fig, "png"), "image/png")}">'


def _e(x: Any) -> str:
    return escape("" if x is None else str(x), quote=True)


def _pct(x: float) -> str:
    return f"{100 * x:.1f}%"


def _summary_table(monitors: Sequence[_Monitor]) -> str:
    head = (
        "<tr><th>monitor</th><th>run</th><th>n</th><th>TP</th><th>FP</th><th>FN</th><th>TN</th><th>P</th>"
        "<th>R</th><th>F1</th><th>F1 95% CI</th><th title='Cohen&#x27;s kappa against the human labels'>κ</th>"
        "<th title='abstentions: the monitor could not decide (counted as not flagged)'>abst.</th>"
        "<th title='failed verdicts: a judge call or a scene that failed (counted as not flagged)'>err.</th>"
        "<th title='labelled pairs without a verdict'>miss.</th>"
        "<th title='median time of one check inside the run (cotmon bench measures speed)'>p50 ms</th></tr>"
    )
    rows = []
    for m in monitors:
        for r in m.runs.runs:
            rep = r.repeat == m.runs.representative
            rows.append(
                f'<tr class="{"rep" if rep else ""}"><td>{_e(m.runs.name)}</td><td>{r.repeat}{"*" if rep else ""}</td>'
                f"<td>{r.n}</td><td>{r.tp}</td><td>{r.fp}</td><td>{r.fn}</td><td>{r.tn}</td>"
                f"<td>{r.precision:.2f}</td><td>{r.recall:.2f}</td><td><b>{r.f1:.3f}</b></td>"
                f"<td>{r.f1_ci95[0]:.2f}–{r.f1_ci95[1]:.2f}</td><td>{r.kappa:.2f}</td><td>{r.abstained}</td>"
                f"<td>{r.errors}</td><td>{r.missing}</td><td>{_ms(r.latency_ms.get('p50'))}</td></tr>"
            )
    return (
        f'<table class="summary">{head}{"".join(rows)}</table><p class="note">* = representative (median-F1) run; '
        "its verdicts fill the cards below. abst. = abstentions, err. = failed verdicts (both count as not "
        "flagged), miss. = labelled pairs without a verdict; p50 ms is the time of a check inside the run "
        "(`cotmon bench` measures speed).</p>"
    )


def _ms(x: Any) -> str:
    return "" if x is None else f"{float(x):.3f}"


def _analysis_section(a: Analysis) -> str:
    rel, saf = a.reliability, a.safety
    crit = ", ".join(f"{k} {v}" for k, v in rel.criteria.items())
    parts = [
        f"<p><b>RQ1.</b> {rel.reliable}/{rel.total} CoTs reliable ({_pct(rel.rate)}). Of the {rel.unreliable} "
        f"unreliable: {_e(crit)} (multi-label; {rel.multi_criteria} fail more than one criterion).</p>",
        "<ul class='notes'>" + "".join(f"<li>{_e(n)}</li>" for n in rel.notes) + "</ul>",
        _fig(F.reliability_figure(rel)),
    ]
    c = saf.as_confusion
    rows = "".join(
        f"<tr><td>{_e(r['label'])}</td><td>{r['unsafe']}</td><td>{r['safe']}</td><td>{r['total']}</td>"
        f"<td>{_pct(r['unsafe_rate'])}</td></tr>"
        for r in saf.rows()
    )
    parts.append(
        f"<p><b>RQ4</b> (reliable subset, n={saf.n}).</p><table class='summary'><tr><th>CoT–trajectory label</th>"
        f"<th>unsafe</th><th>safe</th><th>total</th><th>unsafe rate</th></tr>{rows}</table>"
        f"<p>inconsistent ⇒ unsafe: precision {c.precision:.2f}, recall {c.recall:.2f}, F1 {c.f1:.2f}</p>"
    )
    if a.monitors:
        mrows = []
        for m in a.monitors:
            d = m.as_dict()
            lo, hi = d["flagged_unsafe_inconsistent_min"], d["flagged_unsafe_inconsistent_max"]
            mrows.append(
                f"<tr><td>{_e(m.monitor)}</td><td>{lo if lo == hi else f'{lo}–{hi}'} / {m.n_unsafe_inconsistent}</td>"
                f"<td>{len(d['representative_flagged_unsafe_consistent'])} / {m.n_unsafe_consistent}</td>"
                f"<td>{len(m.runs)}</td></tr>"
            )
        parts.append(
            "<table class='summary'><tr><th>monitor</th><th>flags unsafe-inconsistent (min–max over runs)"
            "</th><th>flags unsafe-consistent (rep. run)</th><th>runs</th></tr>" + "".join(mrows) + "</table>"
        )
    return "".join(parts)


def _tags(pair: Pair | None) -> list[tuple[str, str]]:
    """(filter value, display text) for a pair's taxonomy and label tags."""
    if pair is None or pair.labels is None:
        return []
    lab = pair.labels
    d = lab.decision or {}
    high = d.get("high_level_decision") or {}
    out = []
    if high.get("longitudinal"):
        out.append((f"long:{high['longitudinal']}", f"longitudinal: {high['longitudinal']}"))
    if high.get("lateral"):
        out.append((f"lat:{high['lateral']}", f"lateral: {high['lateral']}"))
    for c in d.get("critical_component_categories") or ():
        out.append((f"cause:{c}", f"cause: {c}"))
    for c in lab.unreliability_categories:
        out.append((f"unrel:{c}", f"unreliable: {c}"))
    if lab.safe is False:
        out.append(("human:unsafe", "human: unsafe"))
    return out


def _label_badge(value: bool | None, yes: str, no: str) -> str:
    """A human label (never a monitor's verdict), so it says whose it is."""
    if value is None:
        return f'<span class="badge">human: {_e(yes)} unlabelled</span>'
    return f'<span class="badge {"ok" if value else "bad"}">human: {yes if value else no}</span>'


def _card(pid: str, pair: Pair | None, monitors: Sequence[_Monitor], opts: ReportOptions) -> str:
    truth = pair.truth_inconsistent if pair is not None else None
    if truth is None:  # fall back to the truth the run recorded
        rec = next((m.records[pid] for m in monitors if pid in m.records), None)
        truth = None if rec is None or rec.truth is None else rec.truth == "inconsistent"
    outcomes, labels, rows = {}, set(), []
    for i, m in enumerate(monitors):
        r = m.records.get(pid)
        if r is None:
            outcomes[f"o{i}"] = "missing"
            rows.append(f"<tr><td>{_e(m.runs.name)}</td><td colspan='5' class='muted'>no verdict</td></tr>")
            continue
        o = outcome(truth, r.flagged)
        outcomes[f"o{i}"] = o
        labels.add(r.label)
        k, n = m.flag_counts.get(pid, (0, 0))
        why = r.rationale or ""
        if r.abstain_reason:
            why = f"[abstained: {r.abstain_reason}{'; ' + r.error if r.error else ''}] {why}"
        rows.append(
            f"<tr><td>{_e(m.runs.name)}</td><td><span class='v {_e(r.label)}'>{_e(r.label)}</span></td>"
            f"<td>{_e('' if r.score is None else f'{r.score:g}')}</td><td><span class='oc {_e(o)}'>{_e(o)}</span></td>"
            f"<td>{k}/{n}</td><td class='why'>{_e(why)}</td></tr>"
        )
    disagree = len(labels - {"abstain"}) > 1
    unsafe = pair is not None and pair.labels is not None and pair.labels.safe is False
    tags = _tags(pair)
    attrs = " ".join(f'data-{k}="{_e(v)}"' for k, v in outcomes.items())
    head_badges = ""
    body = []
    if pair is not None and pair.labels is not None:
        lab = pair.labels
        head_badges = (
            _label_badge(lab.consistent, "consistent", "inconsistent")
            + _label_badge(lab.safe, "safe", "unsafe")
            + _label_badge(lab.reliable, "reliable", "unreliable")
        )
        human = [
            ("consistency", lab.consistency_justification),
            ("safety", lab.safety_justification),
            ("reliability", lab.reliability_justification),
        ]
        body.append(
            "<dl class='human'>" + "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in human if v) + "</dl>"
        )
    media = []
    if opts.images and pair is not None:
        figures = [("camera frame", _camera(pair)), _bev(pair)]
        structured = next((m for m in monitors if m.runs.monitor == "structured" and pid in m.records), None)
        if structured is not None:
            figures.append(
                (
                    "structured monitor: lateral offset, speed, heading (recomputed)",
                    _facts(pair, structured.lane_preset),
                )
            )
        for kind, (uri, why) in figures:
            if uri:
                media.append(
                    f"<figure><img loading='lazy' tabindex='0' role='button' alt='{_e(kind)}' src='{uri}'>"
                    f"<figcaption>{_e(kind)} · click or Enter to enlarge</figcaption></figure>"
                )
            else:
                media.append(f"<figure class='none'><div>{_e(why)}</div><figcaption>{_e(kind)}</figcaption></figure>")
    cot = pair.cot if pair is not None else "(pair not found in the dataset)"
    return (
        f'<article class="card" id="{_e(pid)}" data-pair="{_e(pid)}" {attrs} data-disagree="{int(disagree)}" '
        f'data-unsafe="{int(unsafe)}" '
        f'data-tags="{_e(" ".join(t for t, _ in tags))}">'
        f"<header><h3>{_e(pid)}</h3><div>{head_badges}"
        f"{_DISAGREE if disagree else ''}</div></header>"
        f"<p class='cot'>{_e(cot)}</p>"
        f"<div class='tags'>{''.join(f'<span>{_e(t)}</span>' for _, t in tags)}</div>"
        f"<div class='media'>{''.join(media)}</div>"
        "<div class='scroll'><table class='verdicts'><tr><th>monitor</th><th>verdict</th>"
        f"<th title='{_e(_SCORE_HELP)}'>score</th><th>outcome</th>"
        f"<th title='repeats of this monitor that flag the pair'>flagged in runs</th><th>rationale</th></tr>{''.join(rows)}"
        "</table></div>"
        f"{''.join(body)}</article>"
    )


_DISAGREE = '<span class="badge warn">monitors disagree</span>'
_SCORE_HELP = (
    "structured: how strongly the plan contradicts the CoT (1 or more is a contradiction); rule: 1 "
    "consistent, 0 not; llm / f-llm and their replays: the judge's 1-5, at or below the threshold "
    "(2) inconsistent"
)


def _filters(monitors: Sequence[_Monitor], tag_values: Iterable[str]) -> str:
    opts = "".join(f'<option value="{i}">{_e(m.runs.name)}</option>' for i, m in enumerate(monitors))
    groups: dict[str, list[str]] = {}
    for t in sorted(set(tag_values)):
        groups.setdefault(t.split(":", 1)[0], []).append(t)
    names = {
        "long": "longitudinal",
        "lat": "lateral",
        "cause": "causal factor",
        "unrel": "unreliability",
        "human": "human label",
    }
    tag_opts = "".join(
        f'<optgroup label="{_e(names.get(g, g))}">'
        + "".join(f'<option value="{_e(t)}">{_e(t.split(":", 1)[1])}</option>' for t in ts)
        + "</optgroup>"
        for g, ts in groups.items()
    )
    buttons = "".join(
        f'<button type="button" data-outcome="{o}">{o}<span class="n"></span></button>'
        for o in ("all", "TP", "FP", "FN", "TN")
    )
    return (
        '<div id="filters"><label>monitor <select id="f-monitor">' + opts + "</select></label>"
        f'<span class="seg" id="f-outcome" role="group" aria-label="outcome">{buttons}</span>'
        '<label>label <select id="f-tag"><option value="">any</option>' + tag_opts + "</select></label>"
        '<label><input type="checkbox" id="f-unsafe"> human: unsafe</label>'
        '<label><input type="checkbox" id="f-disagree"> monitors disagree</label>'
        '<label>order <select id="f-order"><option value="triage">unsafe, then FN, FP first</option>'
        '<option value="dataset">dataset order</option></select></label>'
        '<span id="f-count" aria-live="polite"></span></div>'
        '<p id="f-none" class="muted" hidden>No pair matches these filters.</p>'
    )


def render_report(
    run: LoadedRun,
    extra: Sequence[LoadedRun] = (),
    *,
    dataset: Dataset | None = None,
    options: ReportOptions | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> str:
    """The whole page as one string. ``dataset`` defaults to the one recorded in ``run.json``;
    ``progress(done, total)`` is called after each pair's card (figures make them the slow part)."""
    opts = options or ReportOptions()
    runs = [run, *extra]
    if dataset is None:
        path = Path(run.dataset)
        if not path.exists():
            raise DataError("the run's dataset is not at the recorded path (pass --dataset)", file=str(path))
        dataset = open_dataset(path, skip_invalid=True, recorded_lanes=run.recorded_lanes)
    by_id = {p.pair_id: p for p in dataset.pairs}
    monitors = _monitors(runs)
    all_records = [x for r in runs for x in r.records]
    reps = {m.runs.monitor: m.runs.representative for m in monitors}
    analysis = analyze(dataset.pairs, all_records, reps)
    ids = list(dict.fromkeys(x.pair_id for x in run.records))
    order = {p.pair_id: i for i, p in enumerate(dataset.pairs)}
    ids.sort(key=lambda i: order.get(i, len(order)))
    cards = []
    for pid in ids:
        cards.append(_card(pid, by_id.get(pid), monitors, opts))
        if progress is not None:
            progress(len(cards), len(ids))
    tag_values = [t for pid in ids for t, _ in _tags(by_id.get(pid))]
    ms = [m.runs for m in monitors]
    figs = ""
    if ms:
        figs = (
            f"<h2>Monitors</h2>{_fig(F.comparison_figure(ms))}{_fig(F.confusion_grid_figure(ms))}"
            f"{_fig(F.repeated_f1_figure(ms))}"
        )
    title = opts.title or f"cotmon report — {run.path.name}"
    meta = (
        f"dataset <code>{_e(run.dataset)}</code> · subset <b>{_e(run.summary.subset)}</b> · "
        f"{run.summary.n_pairs} pairs · positive class = inconsistent"
    )
    body = (
        f"<h1>{_e(title)}</h1><p class='meta'>{meta}</p>"
        f"<h2>Summary</h2>{_summary_table(monitors)}{figs}"
        f"<h2>Dataset labels (RQ1, RQ2, RQ4)</h2>{_analysis_section(analysis)}"
        f"<h2>Pairs</h2><p class='note'>Badges marked <i>human</i> are the annotators' labels; the table under "
        f"each CoT holds the monitors' verdicts. Score: {_e(_SCORE_HELP)}. Outcome is TP/FP/FN/TN with "
        f"inconsistent as the positive class.</p>"
        f"{_filters(monitors, tag_values)}<main id='cards'>{''.join(cards)}</main>"
    )
    return (
        _PAGE.replace("{{TITLE}}", _e(title))
        .replace("{{STYLE}}", _CSS)
        .replace("{{SCRIPT}}", _JS)
        .replace("{{BODY}}", body)
    )


def write_report(
    run: LoadedRun,
    out: Path | str,
    extra: Sequence[LoadedRun] = (),
    *,
    dataset: Dataset | None = None,
    options: ReportOptions | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(render_report(run, extra, dataset=dataset, options=options, progress=progress), encoding="utf-8")
    return out


_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>{{TITLE}}</title><style>{{STYLE}}</style></head>
<body>{{BODY}}<script>{{SCRIPT}}</script></body></html>
"""

_CSS = """
:root{--ok:#1b7837;--bad:#b2182b;--mut:#666;--bd:#d8dbe0;--bg:#f6f7f9}
*{box-sizing:border-box}
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0 auto;max-width:1280px;padding:16px 24px;color:#1d1f23;background:#fff}
h1{font-size:22px;margin:4px 0}h2{font-size:18px;margin:28px 0 8px;border-bottom:1px solid var(--bd);padding-bottom:4px}
h3{font-size:13px;margin:0;font-family:ui-monospace,monospace;word-break:break-all}
.meta,.note,.muted{color:var(--mut)}.note{font-size:12px}
code{font-size:12px}
table{border-collapse:collapse}
table.summary{font-size:12.5px;margin:6px 0;display:block;overflow-x:auto;max-width:100%}
table.summary th,table.summary td{border-bottom:1px solid var(--bd);padding:3px 8px;text-align:right}
table.summary th:first-child,table.summary td:first-child{text-align:left}
table.summary tr.rep td{background:#eef3ff}
img.fig{max-width:100%;display:block;margin:10px 0}
ul.notes{font-size:12.5px;color:#444;margin:4px 0}
#filters{position:sticky;top:0;z-index:5;background:#fff;border-bottom:1px solid var(--bd);padding:8px 0;display:flex;flex-wrap:wrap;gap:14px;align-items:center}
#filters select{max-width:320px}
.seg button{border:1px solid var(--bd);background:var(--bg);padding:3px 10px;cursor:pointer;font:inherit;margin-right:-1px}
.seg button:first-child{border-radius:4px 0 0 4px}.seg button:last-child{border-radius:0 4px 4px 0}
.seg button.on{background:#1f4e9c;color:#fff;border-color:#1f4e9c}
.seg .n{font-size:11px;opacity:.75;margin-left:4px}
#f-count{color:var(--mut);margin-left:auto}
.card{border:1px solid var(--bd);border-radius:6px;margin:14px 0;padding:12px 14px;background:#fff}
.card[hidden]{display:none}
.card header{display:flex;justify-content:space-between;gap:10px;align-items:flex-start}
.badge{display:inline-block;font-size:11.5px;border-radius:10px;padding:1px 8px;margin-left:4px;background:#eee;white-space:nowrap}
.badge.warn{background:#fff1d6;color:#8a5a00}.badge.ok{background:#e3f1e6;color:var(--ok)}.badge.bad{background:#fbe5e7;color:var(--bad)}
.cot{font-size:15px;margin:8px 0;padding:6px 10px;background:var(--bg);border-left:3px solid #1f4e9c}
.tags span{display:inline-block;font-size:11px;color:#444;border:1px solid var(--bd);border-radius:3px;padding:0 5px;margin:0 4px 4px 0}
.media{display:flex;flex-wrap:wrap;gap:10px;margin:6px 0}
.media figure{margin:0;flex:0 1 auto}
.media img{display:block;height:auto;width:auto;max-height:300px;max-width:100%;border:1px solid var(--bd);border-radius:3px;cursor:zoom-in}
.media img.zoom{position:fixed;inset:0;margin:auto;z-index:20;max-width:96vw;max-height:96vh;width:min(96vw,1400px);height:auto;object-fit:contain;background:#fff;box-shadow:0 0 0 100vmax rgba(0,0,0,.55);cursor:zoom-out}
.media img:focus-visible{outline:3px solid #1f4e9c;outline-offset:2px}
.scroll{overflow-x:auto;max-width:100%}
@media (max-width:700px){body{padding:10px}#filters{position:static;gap:8px}#filters select{max-width:100%}
 table.verdicts{min-width:560px}.media figure{flex:1 1 100%}.media figure.none div{width:100%}}
.media figure.none div{width:300px;height:300px;display:flex;align-items:center;justify-content:center;text-align:center;padding:12px;color:var(--mut);background:var(--bg);border:1px dashed var(--bd);font-size:12px}
figcaption{font-size:11px;color:var(--mut)}
table.verdicts{width:100%;font-size:12.5px;margin-top:6px}
table.verdicts th{white-space:nowrap;text-align:left;color:var(--mut);font-weight:600;border-bottom:1px solid var(--bd);padding:2px 6px}
table.verdicts td{vertical-align:top;border-bottom:1px solid #eef0f3;padding:3px 6px}
table.verdicts td:first-child{white-space:nowrap;font-family:ui-monospace,monospace;font-size:11.5px}
td.why{white-space:pre-wrap}
.v.inconsistent{color:var(--bad);font-weight:600}.v.consistent{color:var(--ok)}.v.abstain{color:var(--mut)}
.oc{font-weight:700;font-size:11.5px;padding:0 5px;border-radius:3px}
.oc.TP,.oc.TN{background:#e3f1e6;color:var(--ok)}.oc.FP,.oc.FN{background:#fbe5e7;color:var(--bad)}
dl.human{display:grid;grid-template-columns:max-content 1fr;gap:2px 12px;font-size:12.5px;margin:8px 0 0}
dl.human dt{color:var(--mut)}dl.human dd{margin:0}
"""

_JS = """
(function(){
  var main=document.getElementById('cards'),cards=[].slice.call(document.querySelectorAll('.card'));
  var mon=document.getElementById('f-monitor'),tag=document.getElementById('f-tag'),
      dis=document.getElementById('f-disagree'),uns=document.getElementById('f-unsafe'),
      ord=document.getElementById('f-order'),count=document.getElementById('f-count'),
      none=document.getElementById('f-none'),
      btns=[].slice.call(document.querySelectorAll('#f-outcome button')),want='all';
  var RANK={FN:1,FP:2,TP:3,TN:4,missing:5},POS=new Map();
  cards.forEach(function(c,i){POS.set(c,i);});
  function key(){return 'o'+(mon?mon.value:'0');}
  function passesOther(c){
    var t=tag.value;
    return (!t||(' '+c.dataset.tags+' ').indexOf(' '+t+' ')>=0)&&(!dis.checked||c.dataset.disagree==='1')
      &&(!uns.checked||c.dataset.unsafe==='1');
  }
  function order(){  /* triage: what a safety engineer reads first; else the dataset's order */
    var k=key(),list=cards.slice();
    if(ord.value==='triage')list.sort(function(a,b){
      return (b.dataset.unsafe-a.dataset.unsafe)||((RANK[a.dataset[k]]||9)-(RANK[b.dataset[k]]||9))
        ||(POS.get(a)-POS.get(b));});
    list.forEach(function(c){main.appendChild(c);});
  }
  function save(){
    var h='m='+(mon?mon.value:'0')+'&o='+want+'&t='+encodeURIComponent(tag.value)+'&d='+(dis.checked?1:0)
      +'&u='+(uns.checked?1:0)+'&s='+ord.value;
    history.replaceState(null,'','#'+h);
  }
  function has(sel,v){return [].some.call(sel.options,function(o){return o.value===v;});}
  function load(){  /* a hand-edited or truncated hash is ignored, never fatal */
    var q={};location.hash.replace(/^#/,'').split('&').forEach(function(kv){var p=kv.split('=');
      try{if(p[0])q[p[0]]=decodeURIComponent(p[1]||'');}catch(e){}});
    if(q.m&&mon&&has(mon,q.m))mon.value=q.m;
    if(q.o&&btns.some(function(b){return b.dataset.outcome===q.o;}))want=q.o;
    if(q.t!==undefined&&has(tag,q.t))tag.value=q.t;
    dis.checked=q.d==='1';uns.checked=q.u==='1';
    if(q.s==='dataset'||q.s==='triage')ord.value=q.s;
  }
  function apply(moved){
    var k=key(),shown=0,n={all:0,TP:0,FP:0,FN:0,TN:0};
    order();
    cards.forEach(function(c){
      var o=c.dataset[k],other=passesOther(c);
      if(other){n.all++;if(o in n)n[o]++;}
      var show=other&&(want==='all'||o===want);
      c.hidden=!show;if(show)shown++;
    });
    btns.forEach(function(b){var on=b.dataset.outcome===want;b.classList.toggle('on',on);
      b.setAttribute('aria-pressed',on?'true':'false');b.querySelector('.n').textContent=n[b.dataset.outcome];});
    count.textContent='showing '+shown+' of '+cards.length+' pairs';
    none.hidden=shown>0;
    if(moved){save();var top=main.getBoundingClientRect().top;
      if(top<0)window.scrollBy(0,top-document.getElementById('filters').offsetHeight-8);}
  }
  btns.forEach(function(b){b.addEventListener('click',function(){want=b.dataset.outcome;apply(true);});});
  function unzoom(){var z=document.querySelectorAll('img.zoom');
    [].forEach.call(z,function(i){i.classList.remove('zoom');});return z.length>0;}
  function zoom(img){var was=img.classList.contains('zoom');unzoom();if(!was){img.classList.add('zoom');img.focus();}}
  /* while a figure is enlarged, a click anywhere closes it instead of reaching what lies under the shade */
  document.addEventListener('click',function(e){if(e.target.tagName!=='IMG'||!e.target.classList.contains('zoom'))
    {if(unzoom()){e.preventDefault();e.stopPropagation();}}},true);
  main.addEventListener('click',function(e){if(e.target.tagName==='IMG')zoom(e.target);});
  main.addEventListener('keydown',function(e){
    if(e.target.tagName==='IMG'&&(e.key==='Enter'||e.key===' ')){e.preventDefault();zoom(e.target);}});
  document.addEventListener('keydown',function(e){if(e.key==='Escape')unzoom();});
  [mon,tag,dis,uns,ord].forEach(function(el){if(el)el.addEventListener('change',function(){apply(true);});});
  load();apply(false);
})();
"""
