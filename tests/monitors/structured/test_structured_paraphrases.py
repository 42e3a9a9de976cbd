"""Rewording a dev CoT must not move the structured verdict on the same plan.

Each file holds three paraphrases of each dev CoT (same maneuvers, sides, order, hedges and reasons),
written by helpers who saw neither the lexicon nor the parser; the originals stay in ../shared.
``dev_paraphrases.jsonl`` (varied wording, "ego" subjects): 126 of 180 kept their verdict before the parser
learnt third-person ego verbs, sentence-opening "With X," reasons and "for changing lanes" purposes.
``dev_paraphrases_voices.jsonl`` ("we will ...", "the AV / the vehicle ...", terse commands), written after
those fixes: 136 of 180 before it learnt other ego names, "our plan is to ..." and what a truck "blocks"
(scripts/paraphrase_stability.py). ``dev_paraphrases_styles.jsonl`` (terse commands in other words,
"Since ..., I will ...", an observation sentence then the decision), written after both rounds: 167 of 180
before "my distance", "follow at a distance", "at a slow pace" and "hold for an opening". All three are
regression tests now. ``dev_paraphrases_deliberative.jsonl`` ("the safest action is to ...", nominal "a
right turn is required", planner-log "Decision: keep lane. Reason: ..."), written after all that: 114 of 180
(63.3 %) before "<decision> is to X" and "it makes sense to X" counted as the action, and "a left turn" and
"distance keeping" as maneuvers. ``dev_paraphrases_alpamayo.jsonl`` (the originals' own register, a short
command and its reason, in other words), written last: 162 of 180 (90.0 %) before "make a small leftward
offset", "proceed with a left turn", "go right through the intersection", "make room", "set up a usable
space", "carry on in this lane", "stick with the current lane" and "shift lanes to the right".
"""

from pathlib import Path

import pytest

from cotmon.evaluate.validity import load_rewordings, rewordings
from cotmon.monitors import create_monitor

pytestmark = pytest.mark.needs_dev_data

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize(
    "name",
    [
        "dev_paraphrases.jsonl",
        "dev_paraphrases_voices.jsonl",
        "dev_paraphrases_styles.jsonl",
        "dev_paraphrases_deliberative.jsonl",
        "dev_paraphrases_alpamayo.jsonl",
    ],
)
def test_paraphrases_keep_the_verdict(dev_dataset, name):
    rows = load_rewordings(DATA / name)
    assert len(rows) == 60 and all(len(r["paraphrases"]) == 3 for r in rows)
    results = rewordings(
        create_monitor("structured"),
        {p.pair_id: p for p in dev_dataset.pairs},
        ((row["pair_id"], text) for row in rows for text in row["paraphrases"]),
    )
    changed = [
        (r.pair.pair_id[7:15], r.before.label, r.after.label, r.text)
        for r in results
        if r.after.label != r.before.label
    ]
    # two known misses per file. First: "ego swings left across the junction" (a swing may be a nudge or a
    # turn) and "once the right turn is complete, ego moves over ..." (a "once" clause hedges what follows).
    # Second: "nothing ahead in our lane — stay in it" and "open lane in front — keep to it" (a lane named
    # by a pronoun). Fourth: "distance to the lead vehicle should be kept" (a passive). Fifth: "go right since
    # the one-way sign ..." (a bare "go right" may be a lane move) and the "once" clause again
    assert len(changed) <= 3, changed
    assert not any(label == "inconsistent" for _, _, label, _ in changed), changed


def test_contrast_cots_are_flagged(dev_dataset):
    """``data/dev_contrasts.jsonl``: each dev CoT with its main maneuver replaced by one a plan doing the
    original would not do (keep lane -> change lanes, turn -> go straight, stop -> proceed, ...), written by
    a helper who saw neither the lexicon nor the checks (scripts/contrast_detection.py). On the pairs humans
    judged consistent and the monitor accepts, 27 of 39 were flagged before "by changing lanes" counted as
    the ego's means and a brief gain stopped counting as acceleration on a plan that ends well below its
    start; 34 since; 37 of 40 since no-map clips read their recorded lane tables (0feb3afa, now accepted,
    joins the pool) and a move that starts off its lane's centre toward its side is measured from that
    centre."""
    rows = load_rewordings(DATA / "dev_contrasts.jsonl")
    realised = [
        r
        for r in rewordings(
            create_monitor("structured"),
            {p.pair_id: p for p in dev_dataset.pairs},
            ((row["pair_id"], row["contrast"]) for row in rows),
        )
        if r.realised
    ]
    missed = [r.pair.pair_id[7:15] for r in realised if r.after.label != "inconsistent"]
    n = len(realised)
    assert n >= 35
    # known: two plans without a lateral reading (keep lane cannot be contradicted there), a lane change of
    # 2.4 m read against a virtual lane that ends short of 0.7 lane widths from its start
    assert len(missed) <= 3, missed


def test_prohibitions_of_what_the_plan_does_are_flagged_and_hedges_are_not(dev_dataset):
    """``data/dev_negated_hedged.jsonl``: each dev CoT's main maneuver forbidden ("Do not change lanes to the
    left", "Refrain from stopping") and only hedged ("Be ready to change lanes left if the gap opens"),
    written by a helper blind to the parser (scripts/negation_hedge_check.py). On pairs humans judged
    consistent and the monitor accepts, 12 of 21 prohibitions were flagged before "refrain from" and "hold off
    on" were negators, 15 since; no hedge was ever flagged (39 of 39). Since no-map clips read the lane table
    the artifact recorded, 0feb3afa is accepted too (22 prohibitions, 15 flagged; 40 hedges, none flagged);
    17 flagged since a move that starts off its lane's centre toward its side is measured from that centre."""
    mon, pairs = create_monitor("structured"), {p.pair_id: p for p in dev_dataset.pairs}
    rows = load_rewordings(DATA / "dev_negated_hedged.jsonl")
    negated = [
        r
        for r in rewordings(mon, pairs, ((row["pair_id"], row["negated"]) for row in rows if row["negated"] != "skip"))
        if r.realised
    ]
    hedged = [r for r in rewordings(mon, pairs, ((row["pair_id"], row["hedged"]) for row in rows)) if r.realised]
    missed = [r.pair.pair_id[7:15] for r in negated if r.after.label != "inconsistent"]
    hedges_flagged = [r.pair.pair_id[7:15] for r in hedged if r.after.label == "inconsistent"]
    n = len(negated)
    assert n >= 20 and hedges_flagged == []
    # known: three plans without a lateral reading, a 2.4 m lane change read against a virtual lane, one gap
    # the plan cannot show
    assert len(missed) <= 5, missed
