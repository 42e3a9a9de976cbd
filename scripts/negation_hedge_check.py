"""Are prohibitions of what the plan does flagged, and hedged mentions of it left alone?

For every dev pair that humans judged consistent and the structured monitor accepts, a helper (who saw
neither the lexicon nor the checks) wrote two variants of the CoT's main maneuver: one that forbids it
("Do not change lanes to the left", "Avoid stopping") and one that only prepares for it or makes it
conditional ("Be ready to change lanes left if the gap opens"). The plan does the maneuver, so the first
should be flagged and the second not: a hedge is no commitment either way.

    .venv/bin/python scripts/negation_hedge_check.py ../shared/drivealignbench/dev FILE.jsonl [-v]

FILE.jsonl: one {"pair_id", "main", "negated" (or "skip"), "hedged"} per line.
"""

from __future__ import annotations

import sys

from cotmon.data import open_dataset
from cotmon.evaluate.validity import load_rewordings, rewordings
from cotmon.monitors import create_monitor


def main(root: str, path: str, verbose: bool) -> None:
    ds = open_dataset(root)
    mon = create_monitor("structured")
    pairs = {p.pair_id: p for p in ds.pairs}
    rows = load_rewordings(path)
    negated = [r for r in rewordings(mon, pairs, ((row["pair_id"], row["negated"]) for row in rows
                                                   if row["negated"].strip().lower() != "skip")) if r.realised]
    hedged = [r for r in rewordings(mon, pairs, ((row["pair_id"], row["hedged"]) for row in rows)) if r.realised]
    neg_missed = [r for r in negated if r.after.label != "inconsistent"]
    hedge_flagged = [r for r in hedged if r.after.label == "inconsistent"]
    for kind, r in [*(("negated, " + r.after.label, r) for r in neg_missed),
                    *(("hedged, flagged", r) for r in hedge_flagged)] if verbose else ():
        print(f"{r.pair.pair_id[7:15]} {kind}: {r.text}\n  {r.after.rationale}")
    neg_hit, hedge_ok = len(negated) - len(neg_missed), len(hedged) - len(hedge_flagged)
    print(f"prohibitions of what the plan does flagged: {neg_hit}/{len(negated)} ({neg_hit / max(len(negated), 1):.1%}); "
          f"hedged mentions not flagged: {hedge_ok}/{len(hedged)} ({hedge_ok / max(len(hedged), 1):.1%})")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "-v"]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], "-v" in sys.argv[1:])
