"""Readers and writers; the only package that opens dataset files."""

from cotmon.data.cot_text import normalise_cot
from cotmon.data.dataset import Dataset, InvalidEntry, open_dataset
from cotmon.data.jsonl import pair_json_schema, write_pairs
from cotmon.data.scene import DEFAULT_SCENES, SceneCache, with_scene

__all__ = [
    "DEFAULT_SCENES",
    "Dataset",
    "InvalidEntry",
    "SceneCache",
    "normalise_cot",
    "open_dataset",
    "pair_json_schema",
    "with_scene",
    "write_pairs",
]
