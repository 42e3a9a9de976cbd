"""Open any dataset cotmon understands: an artifact root, a ``benchmark.json``, or a cotmon ``.jsonl``."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from cotmon.data.artifact import BENCHMARK_REL, pair_from_entry, read_benchmark
from cotmon.data.jsonl import iter_pair_lines, pair_from_line
from cotmon.data.lane_tables import RECORDED_SOURCE, recorded_lane_records
from cotmon.errors import DataError
from cotmon.schema import Pair

Subset = Literal["reliable", "all"]


@dataclass(frozen=True)
class InvalidEntry:
    """An entry that failed validation and was skipped because the user asked for it."""

    file: str | None
    entry: str | None
    field: str | None
    reason: str

    def as_dict(self) -> dict:
        return {"file": self.file, "entry": self.entry, "field": self.field, "reason": self.reason}


@dataclass(frozen=True)
class Dataset:
    path: Path
    kind: Literal["artifact", "jsonl"]
    root: Path | None
    pairs: tuple[Pair, ...]
    invalid: tuple[InvalidEntry, ...] = field(default=())

    def select(self, subset: Subset = "reliable") -> list[Pair]:
        if subset == "all":
            return list(self.pairs)
        return [p for p in self.pairs if p.labels is not None and p.labels.reliable is True]

    def get(self, pair_id: str) -> Pair:
        for p in self.pairs:
            if p.pair_id == pair_id:
                return p
        hint = ", ".join(p.pair_id for p in self.pairs[:3])
        raise DataError(f"no pair with id {pair_id!r} (ids look like: {hint}, ...)", file=str(self.path))

    def find(self, part: str) -> Pair:
        """The pair whose id is ``part``, or else the only one whose id contains it (a clip's short hash,
        ``0d76134f``, is enough to name it on the command line)."""
        try:
            pid = match_id(part, [p.pair_id for p in self.pairs])
        except AmbiguousIdError as exc:
            raise DataError(str(exc), file=str(self.path)) from None
        return self.get(pid if pid is not None else part.strip())


class AmbiguousIdError(ValueError):
    pass


def match_id(part: str, ids: Sequence[str]) -> str | None:
    """``part`` if it is one of ``ids``, else the only id that contains it; None when none does.
    Raises AmbiguousIdError naming the candidates when several do."""
    part = part.strip()
    if part in ids:
        return part
    hits = [i for i in ids if part and part in i]
    if len(hits) > 1:
        names = ", ".join(hits[:5]) + (", ..." if len(hits) > 5 else "")
        raise AmbiguousIdError(f"{part!r} names {len(hits)} pairs ({names}); give more of the id")
    return hits[0] if hits else None


def resolve_dataset_path(path: Path) -> tuple[Literal["artifact", "jsonl"], Path]:
    path = Path(path)
    if path.is_dir():
        bench = path / BENCHMARK_REL
        if bench.exists():
            return "artifact", bench
        raise DataError(f"not a dataset folder: {BENCHMARK_REL} not found", file=str(path))
    if not path.exists():
        raise DataError("no such file or folder", file=str(path))
    if path.suffix == ".jsonl":
        return "jsonl", path
    if path.suffix == ".json":
        return "artifact", path
    raise DataError("expected an artifact folder, a benchmark .json or a cotmon .jsonl", file=str(path))


def open_dataset(path: Path | str, *, skip_invalid: bool = False, recorded_lanes: bool = True) -> Dataset:
    """Read and validate every pair. Bad entries raise DataError unless ``skip_invalid``, in which case
    they are listed in ``Dataset.invalid`` and left out. ``recorded_lanes``: an artifact clip without map
    geometry gets the lane table the artifact's F-LLM runs recorded for it (data.lane_tables); False leaves
    such tables out, also those a .jsonl converted from an artifact carries."""
    kind, file = resolve_dataset_path(Path(path))
    pairs: list[Pair] = []
    invalid: list[InvalidEntry] = []
    seen: set[str] = set()

    def take(build) -> None:
        try:
            pair = build()
        except DataError as exc:
            if not skip_invalid:
                raise
            invalid.append(InvalidEntry(exc.file, exc.entry, exc.field, exc.reason))
            return
        if pair.pair_id in seen:
            exc = DataError("duplicate pair id", file=str(file), entry=pair.pair_id, field="pair_id")
            if not skip_invalid:
                raise exc
            invalid.append(InvalidEntry(exc.file, exc.entry, exc.field, exc.reason))
            return
        seen.add(pair.pair_id)
        pairs.append(pair)

    if kind == "artifact":
        root, entries = read_benchmark(file)
        records = recorded_lane_records(root) if recorded_lanes else {}
        for i, entry in enumerate(entries):
            take(lambda e=entry, i=i: pair_from_entry(e, i, root, file, records))
    else:
        for lineno, line in iter_pair_lines(file):
            take(lambda ln=line, no=lineno: pair_from_line(ln, no, file))
        if not recorded_lanes:  # pairs converted from an artifact keep its recorded tables: leave those out
            pairs = [
                p.model_copy(update={"lane_table": None})
                if p.lane_table is not None and p.lane_table.source.startswith(RECORDED_SOURCE)
                else p
                for p in pairs
            ]
        # pairs converted from an artifact remember its root, so recorded results stay reachable
        roots = {p.source.get("artifact_root") for p in pairs}
        root = Path(roots.pop()) if len(roots) == 1 and None not in roots else None
    return Dataset(path=Path(path), kind=kind, root=root, pairs=tuple(pairs), invalid=tuple(invalid))
