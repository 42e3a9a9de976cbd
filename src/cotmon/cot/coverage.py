"""How well the claim parser reads CoTs it was not written against.

A labelled CoT set (JSON Lines of ``{"cot", "firm": [[maneuver, direction|null], ...], "prohibited": [...]}``)
is parsed and compared claim by claim: *recall* is the share of labelled firm claims the parser finds (the
maneuver; with ``direction`` also the side when one is labelled), *precision* the share of the firm claims
it reports that the label contains, and *prohibitions* the labelled negated maneuvers it finds negated.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from cotmon.cot.claims import parse_cot
from cotmon.data.jsonio import json_objects
from cotmon.errors import DataError


@dataclass(frozen=True)
class Coverage:
    sentences: int
    labelled: int
    found: int
    found_with_direction: int
    reported: int
    correct: int
    prohibitions: int
    prohibitions_found: int
    missed: tuple[str, ...]
    wrong: tuple[str, ...]

    @property
    def recall(self) -> float:
        return self.found / self.labelled if self.labelled else 0.0

    @property
    def recall_with_direction(self) -> float:
        return self.found_with_direction / self.labelled if self.labelled else 0.0

    @property
    def precision(self) -> float:
        return self.correct / self.reported if self.reported else 0.0


def load_labelled(path: str | Path) -> list[dict]:
    """The labelled CoTs of a JSON Lines file: ``cot``, ``firm`` (required, may be empty) and ``prohibited``."""
    rows = []
    for i, row in json_objects(path, "cot"):
        if "firm" not in row:
            raise DataError(
                "missing field (the labelled firm claims; [] when there are none)",
                file=str(path),
                entry=f"line {i}",
                field="firm",
            )
        for key in ("firm", "prohibited"):
            items = row.get(key, [])
            if not isinstance(items, list) or not all(
                isinstance(x, list) and len(x) == 2 and isinstance(x[0], str) and x[1] in (None, "left", "right")
                for x in items
            ):
                raise DataError(
                    "must be a list of [maneuver, 'left'|'right'|null]", file=str(path), entry=f"line {i}", field=key
                )
            row[key] = [(m, d) for m, d in items]
        rows.append(row)
    if not rows:
        raise DataError("no labelled CoTs in the file", file=str(path))
    return rows


def coverage(rows: Iterable[dict]) -> Coverage:
    n = labelled = found = found_dir = reported = correct = proh = proh_found = 0
    missed, wrong = [], []
    for row in rows:
        n += 1
        parsed = parse_cot(row["cot"])
        firm = [option for c in parsed.firm if not c.negated for option in c.options]
        maneuvers = {m for m, _ in firm}
        negated = {c.maneuver for c in parsed.claims if c.negated}
        for m, d in row["firm"]:
            labelled += 1
            found += m in maneuvers
            ok = (m, d) in firm or (d is None and m in maneuvers)
            found_dir += ok
            if not ok:
                missed.append(f"{row['cot']!r}: {m} {d or ''}".rstrip())
        gold = set(row["firm"])
        gold_m = {m for m, _ in gold}
        for m, d in firm:
            reported += 1
            ok = m in gold_m and (d is None or (m, d) in gold or (m, None) in gold)
            correct += ok
            if not ok:
                wrong.append(f"{row['cot']!r}: {m} {d or ''}".rstrip())
        proh += len(row["prohibited"])
        proh_found += sum(m in negated for m, _ in row["prohibited"])
    return Coverage(n, labelled, found, found_dir, reported, correct, proh, proh_found, tuple(missed), tuple(wrong))
