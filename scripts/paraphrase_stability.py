"""Does rewording a CoT change the structured monitor's verdict on the same plan?

Each dev pair's CoT is replaced by paraphrases that keep its meaning (maneuvers, sides, order, hedges,
reasons; written by a helper who saw neither the lexicon nor the parser), and the verdict on each is
compared with the verdict on the original. No human label is involved: a verdict that moves with the
wording alone is a parser miss, whichever verdict is right.

    .venv/bin/python scripts/paraphrase_stability.py ../shared/drivealignbench/dev FILE.jsonl [-v]

FILE.jsonl: one {"pair_id", "paraphrases": [...]} per line (tests/monitors/structured/data/).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from cotmon.cot.claims import parse_cot
from cotmon.data import open_dataset, with_scene
from cotmon.monitors import create_monitor


def _claims(cot: str) -> str:
    return "; ".join(f"{c.maneuver}{' ' + c.direction if c.direction else ''}{' (not)' if c.negated else ''}"
                     for c in parse_cot(cot).firm) or "-"


def main(root: str, path: str, verbose: bool) -> None:
    ds = open_dataset(root)
    mon = create_monitor("structured")
    rows = [json.loads(line) for line in Path(path).read_text(encoding="utf-8").splitlines() if line.strip()]
    n = same = flips_to_flag = flips_to_pass = abstain_moves = 0
    pairs_hit: set[str] = set()
    for row in rows:
        pair = with_scene(ds.get(row["pair_id"]))
        base = mon.check(pair)
        for text in row["paraphrases"]:
            v = mon.check(pair.model_copy(update={"cot": text}))
            n += 1
            if v.label == base.label:
                same += 1
                continue
            pairs_hit.add(pair.pair_id)
            if v.label == "inconsistent":
                flips_to_flag += 1
            elif base.label == "inconsistent":
                flips_to_pass += 1
            else:
                abstain_moves += 1
            if verbose:
                print(f"{pair.pair_id[7:15]} {base.label} -> {v.label}\n  original:   {pair.cot}\n"
                      f"    claims:   {_claims(pair.cot)}\n  paraphrase: {text}\n    claims:   {_claims(text)}")
    print(f"{len(rows)} pairs, {n} paraphrases: verdict unchanged on {same}/{n} ({same / max(n, 1):.1%}); "
          f"changed on {n - same} ({flips_to_flag} newly flagged, {flips_to_pass} no longer flagged, "
          f"{abstain_moves} between consistent and abstain) across {len(pairs_hit)} pairs")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "-v"]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], "-v" in sys.argv[1:])
