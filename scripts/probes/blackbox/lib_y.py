"""Helpers for black-box review Y of the ``structured`` monitor (see cases_y.py for the review itself).

Only the public library surface is used: ``cotmon.data.open_dataset`` / ``with_scene``,
``cotmon.monitors.create_monitor("structured").check(pair)`` and ``Pair.model_copy``. Dev data are read
at run time from ``../shared/drivealignbench/dev`` relative to the repository; nothing from them is
copied into the repository (the dev CoT texts are only read to check that no case reuses one verbatim).
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
DEV_ROOT = (REPO / ".." / "shared" / "drivealignbench" / "dev").resolve()

LABELS = {"C": "consistent", "I": "inconsistent", "E": "either"}


@dataclass(frozen=True)
class Case:
    case_id: str
    uuid8: str
    expected: str  # "C", "I" or "E"
    family: str
    cot: str


def build_cases(clips) -> list[Case]:
    """``clips``: sequence of (uuid8, plan_note, [(expected, family, cot), ...]); ids Y<n>_<uuid8>, n from 1."""
    out: list[Case] = []
    n = 0
    for uuid8, _note, rows in clips:
        for expected, family, cot in rows:
            if expected not in LABELS:
                raise ValueError(f"bad expected label {expected!r} for {uuid8}")
            n += 1
            out.append(Case(f"Y{n}_{uuid8}", uuid8, expected, family, cot))
    return out


def digest(cases: list[Case]) -> str:
    items = sorted((c.case_id, c.expected) for c in cases)
    return hashlib.sha256(json.dumps(items, separators=(",", ":")).encode()).hexdigest()


def load_bases(uuids: set[str]):
    """uuid8 -> (scene pair, has_map), plus the normalised dev CoTs (to refuse verbatim reuse)."""
    from cotmon.data import open_dataset, with_scene

    ds = open_dataset(str(DEV_ROOT))
    bases = {}
    dev_cots = set()
    for p in ds.pairs:
        dev_cots.add(" ".join(p.cot.lower().split()).rstrip("."))
        u = p.pair_id.split("clipgt-", 1)[-1][:8]
        if u in uuids:
            b = with_scene(p)
            has_map = b.map is not None and len(b.map.lanes) > 0
            bases[u] = (b, has_map)
    missing = uuids - set(bases)
    if missing:
        raise SystemExit(f"clips not found in {DEV_ROOT}: {sorted(missing)}")
    return bases, dev_cots


def passed(expected: str, got: str) -> bool:
    if expected == "C":
        return got == "consistent"
    if expected == "I":
        return got == "inconsistent"
    return got != "abstain"


def run(name: str, clips, verbose: bool = False, fails: bool = False) -> int:
    from cotmon.monitors import create_monitor

    cases = build_cases(clips)
    notes = {u: note for u, note, _ in clips}
    bases, dev_cots = load_bases({c.uuid8 for c in cases})
    reused = [c.case_id for c in cases if " ".join(c.cot.lower().split()).rstrip(".") in dev_cots]
    if reused:
        raise SystemExit(f"cases reuse a dev CoT verbatim: {reused}")
    monitor = create_monitor("structured")
    by_exp: dict[str, Counter] = defaultdict(Counter)
    by_fam: dict[str, Counter] = defaultdict(Counter)
    by_map: dict[str, Counter] = defaultdict(Counter)
    got_by_exp: dict[str, Counter] = defaultdict(Counter)
    n_pass = 0
    for c in cases:
        base, has_map = bases[c.uuid8]
        pair = base.model_copy(update={"cot": c.cot, "pair_id": c.case_id})
        try:
            v = monitor.check(pair)
            got, why = v.label, (v.rationale or "")
            if v.abstain_reason:
                why = f"[{v.abstain_reason}] {why}"
        except Exception as exc:  # a crash counts as a failure, and is shown
            got, why = "error", f"{type(exc).__name__}: {exc}"
        ok = passed(c.expected, got)
        n_pass += ok
        mp = "map" if has_map else "no-map"
        for d, k in ((by_exp, c.expected), (by_fam, c.family), (by_map, mp)):
            d[k]["pass" if ok else "fail"] += 1
        got_by_exp[c.expected][got] += 1
        if verbose or (fails and not ok):
            flag = "ok  " if ok else "FAIL"
            print(f"{flag} {c.case_id:<16} exp={c.expected} got={got:<12} [{c.family}/{mp}] {c.cot}")
            if not ok:
                print(f"       plan: {notes[c.uuid8]}")
                print(f"       why:  {why[:400]}")
    total = len(cases)
    print(f"{name}: {n_pass}/{total} PASS")

    def table(title, d):
        print(f"  by {title}:")
        for k in sorted(d):
            p, f = d[k]["pass"], d[k]["fail"]
            print(f"    {k:<20} {p:>4}/{p + f:<4}")

    table("expected label (C consistent, I inconsistent, E either)", by_exp)
    print("  verdicts by expected label:")
    for k in sorted(got_by_exp):
        print(f"    {k}: " + ", ".join(f"{g}={n}" for g, n in sorted(got_by_exp[k].items())))
    table("CoT family", by_fam)
    table("map / no-map", by_map)
    return 0
