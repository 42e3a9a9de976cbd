"""The built-in synthetic scenario set used by ``cotmon demo`` and by tests."""

from cotmon.demo.scenarios import cases, demo_pairs

__all__ = ["cases", "demo_pairs"]
