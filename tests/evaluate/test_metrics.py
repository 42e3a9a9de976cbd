import pytest

from cotmon.evaluate.metrics import Confusion, bootstrap_f1_ci, confusion
from cotmon.evaluate.summary import representative_repeat


def test_paper_table_one_row_reproduces():
    c = Confusion(tp=20, fp=7, fn=6, tn=67)  # GPT-5.5 F-LLM, run_001
    assert round(c.precision, 3) == 0.741 and round(c.recall, 3) == 0.769 and round(c.f1, 3) == 0.755
    assert c.accuracy == 0.87 and round(c.balanced_accuracy, 3) == 0.837 and round(c.kappa, 3) == 0.666


def test_rule_row_reproduces():
    c = Confusion(tp=9, fp=13, fn=17, tn=61)
    assert round(c.f1, 3) == 0.375 and round(c.kappa, 3) == 0.179


def test_confusion_counts_inconsistent_as_positive():
    truth = [True, True, False, False, True]
    flagged = [True, False, True, False, True]
    assert confusion(truth, flagged) == Confusion(tp=2, fp=1, fn=1, tn=1)


def test_empty_denominators_give_zero():
    c = Confusion(0, 0, 0, 10)
    assert c.precision == c.recall == c.f1 == 0.0 and c.kappa == 0.0


def test_bootstrap_ci_brackets_the_point_estimate_and_is_reproducible():
    truth = [True] * 10 + [False] * 30
    flagged = [True] * 8 + [False] * 2 + [True] * 3 + [False] * 27
    f1 = confusion(truth, flagged).f1
    lo, hi = bootstrap_f1_ci(truth, flagged)
    assert lo < f1 < hi and lo >= 0 and hi <= 1
    assert bootstrap_f1_ci(truth, flagged) == (lo, hi)


@pytest.mark.parametrize(
    ("f1s", "expected"),
    [
        ({1: 0.76, 2: 0.78, 3: 0.78}, 2),  # tie on the median value: lowest repeat
        ({1: 0.7547, 2: 0.7586, 3: 0.75}, 1),  # the paper's GPT F-LLM: run_001 is the median
        ({1: 0.5}, 1),
        ({1: 0.2, 2: 0.4, 3: 0.6, 4: 0.8}, 2),  # even count: lower middle
    ],
)
def test_representative_is_the_median_f1_run(f1s, expected):
    assert representative_repeat(f1s) == expected


def test_threshold_sweep_is_a_precision_recall_curve():
    from cotmon.evaluate.metrics import threshold_sweep

    truth = [True, True, False, False, True, False]
    scores = [3.0, 1.2, 0.4, 1.0, None, 0.0]
    curve = threshold_sweep(truth, scores)
    assert [p["threshold"] for p in curve] == [0.0, 0.4, 1.0, 1.2, 3.0]
    recalls = [p["recall"] for p in curve]
    assert recalls == sorted(recalls, reverse=True)  # a higher threshold never flags more
    at_one = next(p for p in curve if p["threshold"] == 1.0)
    assert (at_one["tp"], at_one["fp"], at_one["fn"], at_one["tn"]) == (2, 1, 1, 2)
    judge = threshold_sweep([True, False], [1, 5], higher_is_inconsistent=False)
    assert judge[-1]["threshold"] == 1 and judge[-1]["tp"] == 1 and judge[-1]["fp"] == 0


def test_threshold_sweep_reads_the_truth_column_of_verdicts():
    from cotmon.evaluate.metrics import threshold_sweep

    as_bools = threshold_sweep([True, False, True], [2.0, 0.5, 0.1])
    assert threshold_sweep(["inconsistent", "consistent", "inconsistent"], [2.0, 0.5, 0.1]) == as_bools
    with pytest.raises(ValueError, match="truth must be"):
        threshold_sweep(["yes"], [1.0])
