"""Shared fixtures. Dev-data tests read ../shared/drivealignbench/dev beside the repository."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DEV = REPO.parent / "shared" / "drivealignbench" / "dev"


@pytest.fixture(scope="session")
def dev_root() -> Path:
    if not (DEV / "data" / "benchmark" / "benchmark.json").exists():
        pytest.skip(f"DriveAlignBench dev split not found at {DEV}")
    return DEV


@pytest.fixture(scope="session")
def dev_dataset(dev_root):
    from cotmon.data import open_dataset

    return open_dataset(dev_root)
