"""Shared CLI helpers: console, dataset opening, JSON printing."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from rich.console import Console

from cotmon.data import Dataset, open_dataset

# a pipe or CI log gets a wide fixed width so tables are not squeezed to 80 columns
_WIDTH = None if sys.stdout.isatty() else 160
console = Console(stderr=False, highlight=False, width=_WIDTH)
err_console = Console(stderr=True, highlight=False, width=None if sys.stderr.isatty() else 160)


def load(dataset: Path, *, skip_invalid: bool = False) -> Dataset:
    ds = open_dataset(dataset, skip_invalid=skip_invalid)
    for bad in ds.invalid:
        where = ", ".join(x for x in (bad.file, bad.entry, bad.field) if x)
        err_console.print(f"[yellow]skipped invalid entry[/] {where}: {bad.reason}")
    return ds


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, ensure_ascii=False, default=_default) + "\n")


def _default(o: Any) -> Any:
    if hasattr(o, "tolist"):
        return o.tolist()
    if hasattr(o, "model_dump"):
        return o.model_dump(mode="json")
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
