"""Agreement math against hand-computed values (pure, no database)."""

import math

import pytest

from cotmon.annotate.agreement import (
    agreement_table,
    base_rate,
    cohen_kappa,
    disagreements,
    label_agreement,
    percent_agreement,
)


def ratings(both_yes: int, a_only: int, b_only: int, both_no: int) -> tuple[list[bool], list[bool]]:
    a = [True] * both_yes + [True] * a_only + [False] * b_only + [False] * both_no
    b = [True] * both_yes + [False] * a_only + [True] * b_only + [False] * both_no
    return a, b


def test_textbook_example_gives_kappa_0_4():
    # 50 items: 20 both yes, 15 both no, A yes/B no 5, A no/B yes 10 -> p_o = .7, p_e = .5, kappa = .4
    a, b = ratings(20, 5, 10, 15)
    assert percent_agreement(a, b) == pytest.approx(70.0)
    assert cohen_kappa(a, b) == pytest.approx(0.4)
    assert base_rate(a, b) == pytest.approx((25 + 30) / 100)


def test_one_differing_label_in_five():
    a = [True, True, True, True, False]
    b = [True, True, False, True, False]
    # p_o = 4/5; p_e = .8*.6 + .2*.4 = .56; kappa = .24/.44
    assert percent_agreement(a, b) == pytest.approx(80.0)
    assert cohen_kappa(a, b) == pytest.approx(0.24 / 0.44)
    assert base_rate(a, b) == pytest.approx(0.7)


def test_perfect_agreement_on_two_classes_is_kappa_1():
    a = [True, False, True, False]
    assert cohen_kappa(a, list(a)) == pytest.approx(1.0)


def test_single_shared_class_has_undefined_kappa():
    a = [True] * 6
    assert percent_agreement(a, list(a)) == 100.0
    assert cohen_kappa(a, list(a)) is None


def test_systematic_disagreement_is_negative():
    a = [True, False, True, False]
    b = [False, True, False, True]
    assert cohen_kappa(a, b) == pytest.approx(-1.0)
    assert percent_agreement(a, b) == 0.0


def test_empty_and_mismatched_inputs():
    assert cohen_kappa([], []) is None and percent_agreement([], []) is None and base_rate([], []) is None
    with pytest.raises(ValueError):
        cohen_kappa([True], [True, False])


def test_table_uses_only_items_both_labelled_and_skips_unset_labels():
    latest = {
        "alice": {
            "p1": {"consistent": True},
            "p2": {"consistent": False},
            "p3": {"consistent": True},
            "p4": {"consistent": None},
        },
        "bob": {
            "p1": {"consistent": True},
            "p2": {"consistent": True},
            "p4": {"consistent": False},
            "p9": {"consistent": True},
        },
    }
    (row,) = agreement_table(latest, ["consistent"])
    assert (row.annotator_a, row.annotator_b, row.n, row.agree) == ("alice", "bob", 2, 1)
    assert row.percent == 50.0
    # alice rate .5, bob rate 1 -> p_e = .5, p_o = .5 -> kappa 0
    assert row.kappa == pytest.approx(0.0)
    (d,) = disagreements(latest, ["consistent"])
    assert (d.pair_id, d.labels) == ("p2", ("consistent",))


def test_label_agreement_rates():
    r = label_agreement("x", "a", "b", [True, True, False], [True, False, False])
    assert math.isclose(r.rate_a, 2 / 3) and math.isclose(r.rate_b, 1 / 3) and r.agree == 2
