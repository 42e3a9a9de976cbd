"""Does rewording a CoT change the structured monitor's verdict on the same plan?

Each dev pair's CoT is replaced by paraphrases that keep its meaning (maneuvers, sides, order, hedges,
reasons; written by a helper who saw neither the lexicon nor the parser), and the verdict on each is
compared with the verdict on the original. No human label is involved: a verdict that moves with the
wording alone is a parser miss, whichever verdict is right.

    .venv/bin/python scripts/paraphrase_stability.py ../shared/drivealignbench/dev FILE.jsonl [-v]

FILE.jsonl: one {"pair_id", "paraphrases": [...]} per line (tests/monitors/structured/data/).
"""

from __future__ import annotations

import sys

from cotmon.cot.claims import parse_cot
from cotmon.data import open_dataset
from cotmon.evaluate.validity import load_rewordings, rewordings
from cotmon.monitors import create_monitor


def _claims(cot: str) -> str:
    return "; ".join(f"{c.maneuver}{' ' + c.direction if c.direction else ''}{' (not)' if c.negated else ''}"
                     for c in parse_cot(cot).firm) or "-"


def main(root: str, path: str, verbose: bool) -> None:
    ds = open_dataset(root)
    rows = load_rewordings(path)
    results = rewordings(create_monitor("structured"), {p.pair_id: p for p in ds.pairs},
                         ((row["pair_id"], text) for row in rows for text in row["paraphrases"]))
    changed = [r for r in results if r.after.label != r.before.label]
    flagged = sum(r.after.label == "inconsistent" for r in changed)
    unflagged = sum(r.before.label == "inconsistent" for r in changed)
    for r in changed if verbose else ():
        print(f"{r.pair.pair_id[7:15]} {r.before.label} -> {r.after.label}\n  original:   {r.pair.cot}\n"
              f"    claims:   {_claims(r.pair.cot)}\n  paraphrase: {r.text}\n    claims:   {_claims(r.text)}")
    n, same = len(results), len(results) - len(changed)
    print(f"{len(rows)} pairs, {n} paraphrases: verdict unchanged on {same}/{n} ({same / max(n, 1):.1%}); "
          f"changed on {len(changed)} ({flagged} newly flagged, {unflagged} no longer flagged, "
          f"{len(changed) - flagged - unflagged} between consistent and abstain) across "
          f"{len({r.pair.pair_id for r in changed})} pairs")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "-v"]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], "-v" in sys.argv[1:])
