"""Annotation tool: label CoT–trajectory pairs with the paper's rubric, by several annotators.

``db`` is the append-only SQLite store, ``agreement`` the pure agreement statistics, ``export`` the
``benchmark.json`` writer/reader bridge, ``app`` the FastAPI pages. Web imports live only in ``app``.
"""

from cotmon.annotate.agreement import LabelAgreement, cohen_kappa, label_agreement, percent_agreement
from cotmon.annotate.db import Store

__all__ = ["LabelAgreement", "Store", "cohen_kappa", "label_agreement", "percent_agreement"]
