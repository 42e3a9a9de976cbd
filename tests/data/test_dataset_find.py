"""Naming a pair on the command line: the exact id, or any part of it that only one id contains."""

import pytest

from cotmon.data import open_dataset, write_pairs
from cotmon.demo import demo_pairs
from cotmon.errors import DataError


@pytest.fixture(scope="module")
def ds(tmp_path_factory):
    path = tmp_path_factory.mktemp("find") / "demo.jsonl"
    pairs = demo_pairs()[:3]
    # an id that is also a part of another id: the exact one must still win
    pairs.append(pairs[0].model_copy(update={"pair_id": pairs[0].pair_id + "-b"}))
    write_pairs(pairs, path)
    return open_dataset(path)


def test_exact_id_wins_over_ids_that_contain_it(ds):
    assert ds.find("demo-keep-lane-match1").pair_id == "demo-keep-lane-match1"
    assert ds.find("match1-b").pair_id == "demo-keep-lane-match1-b"


def test_a_unique_part_names_its_pair(ds):
    assert ds.find("keep-lane-mismatch").pair_id == "demo-keep-lane-mismatch1"


def test_ambiguous_and_unknown_parts_are_errors_naming_the_file(ds):
    with pytest.raises(DataError, match="names 4 pairs"):
        ds.find("demo-")
    with pytest.raises(DataError, match="no pair with id 'nope'"):
        ds.find("nope")
    with pytest.raises(DataError):
        ds.find("")
