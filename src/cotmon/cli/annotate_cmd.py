"""``cotmon annotate``: the annotation web app and its store commands.

``cotmon annotate DATASET --db FILE`` serves (the group routes a first argument that is not a subcommand
to ``serve``); ``add-annotator``, ``assign``, ``agreement``, ``export`` and ``import`` work on the SQLite
file alone, so they can run while the server is up (WAL lets readers and one writer proceed together).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from typer.core import TyperGroup

from cotmon.cli.common import console, err_console, print_json
from cotmon.data.dataset import AmbiguousIdError, match_id
from cotmon.errors import ConfigError

DEFAULT_DB = Path("annotations.sqlite")
DbOpt = Annotated[Path, typer.Option("--db", help="The annotation database (SQLite, created if absent)")]


class _ServeByDefault(TyperGroup):
    """Lets ``cotmon annotate DATASET ...`` mean ``cotmon annotate serve DATASET ...``."""

    def parse_args(self, ctx, args):
        if args and args[0] not in self.commands and not args[0].startswith("-"):
            args = ["serve", *args]
        return super().parse_args(ctx, args)


annotate_app = typer.Typer(
    cls=_ServeByDefault,
    no_args_is_help=True,
    add_completion=False,
    help="Label CoT–trajectory pairs with the paper's rubric (several annotators, agreement, export). "
    "`cotmon annotate DATASET --db FILE` starts the web app.",
)


def _store(db: Path, *, existing: bool = False):
    """The annotation database; ``existing``: a command that only reads labels refuses a path with no
    database (a typo would otherwise create an empty one and report nothing)."""
    from cotmon.annotate.db import Store

    if existing and not Path(db).is_file():
        raise ConfigError(
            f"no annotation database at {db} (create one with `cotmon annotate DATASET --db {db}` "
            "or `cotmon annotate import BENCHMARK --db ...`)"
        )
    return Store(db)


@annotate_app.command("serve")
def serve(
    dataset: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl to annotate")],
    db: DbOpt = DEFAULT_DB,
    host: Annotated[str, typer.Option(help="Interface to bind; keep 127.0.0.1 unless behind a proxy")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=1, max=65535, help="TCP port")] = 8001,
    suggestions: Annotated[
        Path | None,
        typer.Option("--suggestions", help="Show the verdicts of this `cotmon eval` run folder (default: blind)"),
    ] = None,
) -> None:
    """Serve the annotation pages (blind to monitor verdicts unless --suggestions is given)."""
    import uvicorn

    from cotmon.annotate.app import create_app
    from cotmon.annotate.export import load_suggestions, sync_dataset

    store = _store(db)
    added, total = sync_dataset(store, dataset)
    sugg = load_suggestions(suggestions) if suggestions is not None else None
    if not store.annotators():
        err_console.print(
            f"[yellow]no annotators yet:[/] run `cotmon annotate add-annotator NAME --db {db}` to get a login token"
        )
    console.print(
        f"{db}: {total} pairs ({added} new), {'suggestions from ' + str(suggestions) if sugg else 'blind'}"
        f"; open http://{host}:{port}/"
    )
    uvicorn.run(create_app(store, suggestions=sugg), host=host, port=port, log_level="warning")


@annotate_app.command("add-annotator")
def add_annotator(
    name: Annotated[str, typer.Argument(help="Annotator name, shown on every label")],
    db: DbOpt = DEFAULT_DB,
    rotate: Annotated[bool, typer.Option(help="Issue a new token for an existing annotator")] = False,
) -> None:
    """Create an annotator and print their login token (shown once; only its hash is stored)."""
    token = _store(db).add_annotator(name, rotate=rotate)
    err_console.print(f"annotator {name!r}: token (shown once, keep it secret):")
    print(token)


def _item_id(part: str, known: list[str]) -> str:
    """A pair id, or any part of one that names a single item (as ``--clip`` takes elsewhere)."""
    try:
        pid = match_id(part, known)
    except AmbiguousIdError as exc:
        raise ConfigError(str(exc)) from None
    if pid is None:
        raise ConfigError(f"not in the annotation database: {part.strip()}")
    return pid


@annotate_app.command("assign")
def assign(
    annotator: Annotated[str, typer.Option("--annotator", help="Who gets the items")],
    db: DbOpt = DEFAULT_DB,
    items: Annotated[
        str | None, typer.Option("--items", help="Comma-separated pair ids (or any part of one that names one item)")
    ] = None,
    double: Annotated[
        int | None,
        typer.Option(
            "--double",
            min=1,
            help="Assign the N-item double-annotation subset (same N and seed → same items for everyone)",
        ),
    ] = None,
    seed: Annotated[int, typer.Option(help="Seed of the double-annotation subset")] = 0,
    dataset: Annotated[Path | None, typer.Option(help="Add this dataset's pairs to the database first")] = None,
) -> None:
    """Assign items to an annotator; an annotator with assignments sees only those, others see everything."""
    from cotmon.annotate.export import sync_dataset

    store = _store(db)
    if dataset is not None:
        sync_dataset(store, dataset)
    if (items is None) == (double is None):
        raise ConfigError("give exactly one of --items ID,ID,... or --double N")
    known = [it.pair_id for it in store.items()]
    if not known:
        raise ConfigError(f"{db} holds no items yet: pass --dataset DATASET or start `cotmon annotate DATASET`")
    if items is not None:
        ids, kind = [_item_id(i, known) for i in items.split(",") if i.strip()], "items"
    else:
        assert double is not None
        ids, kind = store.double_subset(double, seed), "double"
    n = store.assign(annotator, ids, kind)
    console.print(f"assigned {n} new items to {annotator} ({len(ids)} asked)")


@annotate_app.command("agreement")
def agreement(
    db: DbOpt = DEFAULT_DB, json_: Annotated[bool, typer.Option("--json", help="Print JSON")] = False
) -> None:
    """Percent agreement, Cohen's κ and base rate per label on the doubly annotated items."""
    from rich.table import Table

    from cotmon.annotate.agreement import agreement_table, disagreements
    from cotmon.annotate.rubric import AGREEMENT_LABELS, LABEL_TITLES

    latest = _store(db, existing=True).latest_by_annotator()
    rows = agreement_table(latest, AGREEMENT_LABELS)
    dis = disagreements(latest, AGREEMENT_LABELS)
    if json_:
        print_json(
            {
                "agreement": [r.as_dict() for r in rows],
                "disagreements": [
                    {"pair_id": d.pair_id, "annotators": [d.annotator_a, d.annotator_b], "labels": list(d.labels)}
                    for d in dis
                ],
            }
        )
        return
    if not rows:
        console.print("no doubly annotated items yet")
        return
    table = Table(title="Agreement (latest revision per annotator)", title_justify="left")
    for col in ("annotators", "label", "n", "agree", "% agreement", "κ", "base rate (yes)"):
        table.add_column(col, justify="left" if col in ("annotators", "label") else "right")

    def f(v, nd):
        return "n/a" if v is None else f"{v:.{nd}f}"

    for r in rows:
        table.add_row(
            f"{r.annotator_a} · {r.annotator_b}",
            LABEL_TITLES[r.label],
            str(r.n),
            str(r.agree),
            f(r.percent, 1),
            f(r.kappa, 3),
            f(r.base_rate, 2),
        )
    console.print(table)
    console.print(f"{len(dis)} disagreements to adjudicate")
    for d in dis:
        console.print(f"  {d.pair_id}: {d.annotator_a} vs {d.annotator_b} on {', '.join(d.labels)}")


@annotate_app.command("export")
def export(
    out: Annotated[Path, typer.Option("--out", help="The benchmark.json to write")],
    db: DbOpt = DEFAULT_DB,
    prefer: Annotated[
        list[str] | None,
        typer.Option("--prefer", help="Whose label wins where annotators disagree (repeatable, in order)"),
    ] = None,
) -> None:
    """Write the labelled items as a benchmark.json that `cotmon eval` reads (absolute scene paths)."""
    from cotmon.annotate.export import export_benchmark

    res = export_benchmark(_store(db, existing=True), out, prefer=prefer or [])
    console.print(
        f"wrote {res.out}: {len(res.exported)} entries"
        + (f", {res.written_scenes} generated scene folders" if res.written_scenes else "")
    )
    if res.incomplete:
        err_console.print(
            f"[yellow]left out {len(res.incomplete)} items with an unfinished label[/]: "
            + ", ".join(res.incomplete[:5])
            + (" ..." if len(res.incomplete) > 5 else "")
        )
    if res.unlabelled:
        err_console.print(f"left out {len(res.unlabelled)} unlabelled items")


@annotate_app.command("import")
def import_(
    benchmark: Annotated[Path, typer.Argument(help="Artifact root, benchmark.json or cotmon .jsonl with labels")],
    db: DbOpt = DEFAULT_DB,
    as_: Annotated[str, typer.Option("--as", help="Annotator name the imported labels are stored under")] = "benchmark",
) -> None:
    """Import an existing benchmark's labels (as one annotator) for review and agreement."""
    from cotmon.annotate.export import import_benchmark

    added, written = import_benchmark(_store(db), benchmark, as_)
    console.print(f"{added} new items, {written} label revisions written as {as_!r}")


def register(app: typer.Typer) -> None:
    app.add_typer(annotate_app, name="annotate")
