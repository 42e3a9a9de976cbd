"""cotmon's own pair format: JSON Lines, one ``Pair`` per line (see ``cotmon schema``)."""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from pathlib import Path

from pydantic import ValidationError

from cotmon.errors import DataError
from cotmon.schema import PAIR_SCHEMA_VERSION, Pair

SUPPORTED_MAJOR = PAIR_SCHEMA_VERSION.split(".")[0]


def pair_json_schema() -> dict:
    schema = Pair.model_json_schema(mode="validation")
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://cotmon.dev/schema/pair/{PAIR_SCHEMA_VERSION}.json"
    schema["title"] = f"cotmon pair (format {PAIR_SCHEMA_VERSION})"
    return schema


def pair_to_json(pair: Pair, *, relative_to: Path | None = None) -> str:
    data = pair.model_dump(mode="json", exclude_none=True)
    data["schema_version"] = PAIR_SCHEMA_VERSION
    data.setdefault("source", {}).pop("cot_raw", None)
    return json.dumps(data, ensure_ascii=False, allow_nan=False)


def write_pairs(pairs: Iterable[Pair], path: Path) -> int:
    n = 0
    with path.open("w", encoding="utf-8") as fh:
        for pair in pairs:
            fh.write(pair_to_json(pair) + "\n")
            n += 1
    return n


def iter_pair_lines(path: Path) -> Iterator[tuple[int, str]]:
    try:
        fh = path.open(encoding="utf-8")
    except FileNotFoundError:
        raise DataError("file not found", file=str(path)) from None
    with fh:
        for lineno, line in enumerate(fh, start=1):
            if line.strip():
                yield lineno, line


def pair_from_line(line: str, lineno: int, path: Path) -> Pair:
    f, entry = str(path), f"line {lineno}"
    try:
        obj = json.loads(line)
    except json.JSONDecodeError as exc:
        raise DataError(f"malformed JSON ({exc.msg} at column {exc.colno})", file=f, entry=entry) from None
    if not isinstance(obj, dict):
        raise DataError(f"expected an object, got {type(obj).__name__}", file=f, entry=entry)
    if isinstance(obj.get("pair_id"), str):
        entry = f"line {lineno} ({obj['pair_id']})"
    version = str(obj.get("schema_version", PAIR_SCHEMA_VERSION))
    if version.split(".")[0] != SUPPORTED_MAJOR:
        raise DataError(
            f"schema_version {version} is not supported (this cotmon reads {SUPPORTED_MAJOR}.x)",
            file=f,
            entry=entry,
            field="schema_version",
        )
    obj["schema_version"] = PAIR_SCHEMA_VERSION
    scene = obj.get("scene_file")
    if isinstance(scene, str) and not Path(scene).is_absolute():
        obj["scene_file"] = str((path.parent / scene).resolve())
    image = obj.get("image")
    if isinstance(image, str) and not Path(image).is_absolute():
        obj["image"] = str((path.parent / image).resolve())
    src = obj.setdefault("source", {})
    if isinstance(src, dict):
        src.update({"file": f, "line": lineno})
    try:
        return Pair.model_validate(obj)
    except ValidationError as exc:
        err = exc.errors()[0]
        field = ".".join(str(p) for p in err["loc"])
        raise DataError(err["msg"].removeprefix("Value error, "), file=f, entry=entry, field=field) from None
