"""``cotmon claims``: what the structured monitor reads in a CoT, and how well it reads a labelled set."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from cotmon.cli.common import console
from cotmon.cot.claims import parse_cot
from cotmon.cot.coverage import coverage, load_labelled


def claims(
    cots: Annotated[list[str] | None, typer.Argument(help="CoT texts to parse")] = None,
    labelled: Annotated[
        list[Path] | None,
        typer.Option(
            "--labelled", help="JSON Lines of {cot, firm, prohibited}: print recall and precision of the parser"
        ),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of a table")] = False,
    verbose: Annotated[
        bool, typer.Option("--verbose", "-v", help="With --labelled: list misses and wrong claims")
    ] = False,
) -> None:
    """Parse CoTs into claims (maneuver, direction, modality, negation, sequence step)."""
    if not cots and not labelled:
        raise typer.BadParameter("give CoT texts or --labelled FILE")
    out: list[dict] = []
    for text in cots or ():
        p = parse_cot(text)
        rows = [{**c.as_dict(), "step": c.segment} for c in p.claims]
        out.append({"cot": text, "straight_intent": p.straight_intent, "claims": rows})
        if not as_json:
            t = Table(title=escape(text), title_justify="left")
            for col in ("step", "maneuver", "direction", "modality", "negated", "text"):
                t.add_column(col)
            for r in rows:
                t.add_row(
                    str(r["step"]),
                    " / ".join([r["maneuver"], *r["alternatives"]]),
                    r["direction"] or "",
                    r["modality"],
                    "yes" if r["negated"] else "",
                    escape(r["text"]),
                )
            console.print(t if rows else f"{escape(text)}\n  (no maneuver found)")
    for path in labelled or ():
        cov = coverage(load_labelled(path))
        row = {
            "file": str(path),
            "sentences": cov.sentences,
            "labelled_claims": cov.labelled,
            "recall": round(cov.recall, 3),
            "recall_with_direction": round(cov.recall_with_direction, 3),
            "precision": round(cov.precision, 3),
            "prohibitions_found": f"{cov.prohibitions_found}/{cov.prohibitions}",
        }
        if verbose:
            row |= {"missed": list(cov.missed), "wrong": list(cov.wrong)}
        out.append(row)
        if not as_json:
            console.print(
                f"{escape(str(path))}: {cov.sentences} CoTs, {cov.labelled} labelled firm claims; recall {cov.recall:.3f} "
                f"({cov.recall_with_direction:.3f} with direction), precision {cov.precision:.3f}, "
                f"prohibitions {cov.prohibitions_found}/{cov.prohibitions}"
            )
            for m in cov.missed if verbose else ():
                console.print(f"  missed {m}", markup=False)
            for w in cov.wrong if verbose else ():
                console.print(f"  wrong  {w}", markup=False)
    if as_json:
        print(json.dumps(out, indent=1))


def register(app: typer.Typer) -> None:
    app.command()(claims)
