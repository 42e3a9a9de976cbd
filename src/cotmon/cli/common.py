"""Shared CLI helpers: console, dataset opening, JSON printing."""

from __future__ import annotations

import json
import sys
from enum import Enum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console

from cotmon.data import Dataset, open_dataset
from cotmon.errors import ConfigError


class EgoCompat(str, Enum):
    """Ego evidence frame: ``rig`` (true rig frame at t0) or ``paper`` (the artifact's translated world)."""

    rig = "rig"
    paper = "paper"


class LanePreset(str, Enum):
    """Lane evidence preset: cotmon's ``default`` or the artifact's ``paper`` reference."""

    default = "default"
    paper = "paper"


# a pipe or CI log gets a wide fixed width so tables are not squeezed to 80 columns
_WIDTH = None if sys.stdout.isatty() else 160
console = Console(stderr=False, highlight=False, width=_WIDTH)
err_console = Console(stderr=True, highlight=False, width=None if sys.stderr.isatty() else 160)


RecordedLanes = Annotated[
    bool,
    typer.Option(
        help="Give artifact clips without map geometry the lane table the artifact's F-LLM runs recorded for "
        "them (--no-recorded-lanes: judge them without a lane reference)"
    ),
]


def load(dataset: Path, *, skip_invalid: bool = False, recorded_lanes: bool = True) -> Dataset:
    ds = open_dataset(dataset, skip_invalid=skip_invalid, recorded_lanes=recorded_lanes)
    for bad in ds.invalid:
        where = ", ".join(x for x in (bad.file, bad.entry, bad.field) if x)
        err_console.print(f"[yellow]skipped invalid entry[/] {where}: {bad.reason}")
    return ds


def output_file(path: Path, option: str, suffix: str = ".png") -> Path:
    """``path`` if a file can be written there: its folder exists, it is not a folder, it has ``suffix``
    (checked before any work, so that a typo does not cost the result)."""
    if path.suffix.lower() != suffix:
        raise ConfigError(f"{option} {path}: the file name must end in {suffix} (that is the format written)")
    if path.is_dir():
        raise ConfigError(f"{option} {path}: is a folder, not a file")
    if not path.parent.is_dir():
        raise ConfigError(f"{option} {path}: folder {path.parent} does not exist")
    return path


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, ensure_ascii=False, default=_default) + "\n")


def _default(o: Any) -> Any:
    if hasattr(o, "tolist"):
        return o.tolist()
    if hasattr(o, "model_dump"):
        return o.model_dump(mode="json")
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
