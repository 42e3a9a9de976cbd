"""Does the structured monitor flag a CoT whose main maneuver the plan clearly does not do?

The mirrored-CoT suite swaps left and right; this swaps the maneuver itself. For every dev pair that
humans judged consistent and the monitor accepts, a helper (who saw neither the lexicon nor the checks)
rewrote the CoT's main maneuver to one a plan doing the original would not do: keep lane -> change lanes,
lane change -> keep the lane, turn -> go straight, stop -> proceed without stopping, slow -> accelerate,
accelerate -> stop, and so on. Each rewrite should be flagged; an unflagged one is a check too weak for that
maneuver, or a rewrite the plan happens to allow (listed with -v to tell which).

    .venv/bin/python scripts/contrast_detection.py ../shared/drivealignbench/dev FILE.jsonl [-v]

FILE.jsonl: one {"pair_id", "contrast", "replaced"} per line; "skip" contrasts are left out.
"""

from __future__ import annotations

import sys

from cotmon.data import open_dataset
from cotmon.evaluate.validity import load_rewordings, rewordings
from cotmon.monitors import create_monitor


def main(root: str, path: str, verbose: bool) -> None:
    ds = open_dataset(root)
    rows = [row for row in load_rewordings(path) if row["contrast"].strip().lower() != "skip"]
    kinds = {(row["pair_id"], row["contrast"]): row.get("replaced", "?").split("->")[-1].strip() for row in rows}
    results = rewordings(create_monitor("structured"), {p.pair_id: p for p in ds.pairs},
                         ((row["pair_id"], row["contrast"]) for row in rows))
    # only pairs whose original CoT the plan realises, by the humans and by the monitor
    realised = [r for r in results if r.realised]
    by_kind: dict[str, list[int]] = {}
    for r in realised:
        hit = r.after.label == "inconsistent"
        kind = kinds[(r.pair.pair_id, r.text)]
        by_kind.setdefault(kind, [0, 0])[0] += hit
        by_kind[kind][1] += 1
        if verbose and not hit:
            print(f"{r.pair.pair_id[7:15]} {r.after.label}: -> {kind}\n  original: {r.pair.cot}\n"
                  f"  contrast: {r.text}\n  {r.after.rationale}")
    n, flagged = len(realised), sum(r.after.label == "inconsistent" for r in realised)
    print(f"{n} contrast CoTs on pairs the plan realises: flagged {flagged}/{n} ({flagged / max(n, 1):.1%})")
    for kind, (h, t) in sorted(by_kind.items(), key=lambda kv: -kv[1][1]):
        print(f"  -> {kind}: {h}/{t}")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "-v"]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], "-v" in sys.argv[1:])
