"""Rule-based monitor: the paper's label-matching baseline (§IV-B1), reproduced exactly.

Trajectory → per-0.1 s meta-action labels (``trajectory_labels``); CoT → per-axis claimed sequences via
the keyword lexicon (``cot_parser``); per axis the CoT sequence must be an in-order subsequence of the
trajectory's (``matcher``). Registered as ``rule``, ``rule-paper`` and ``rule-family`` (``monitor``).

Provenance of ``rule_lexicon.json``: copied unchanged from ``shared/reference/rule_lexicon.json``
(sha256 7158dfa32a0dfbb62d6131f05a76228376d22b1e8db4284c30cc6e280eb977c9), the phrase table extracted
from the authors' Apache-2.0 artifact at commit 8e01a85 (``src/alpasim_utils/cot_meta_actions.py``).
It is the only file taken from the reference material; everything else here is cotmon's own code.
"""

from cotmon.monitors.rule.config import RuleConfig, TrajectoryThresholds
from cotmon.monitors.rule.cot_parser import CotMatch, CotParse, CotParser, load_lexicon
from cotmon.monitors.rule.matcher import AxisMatch, decide_clip, match_axis
from cotmon.monitors.rule.monitor import PRESETS, RuleMonitor, artifact_cot_text, make_rule
from cotmon.monitors.rule.trajectory_labels import TrajectoryLabels, label_trajectory, segment_kinematics
from cotmon.monitors.rule.vocabulary import LATERAL, LONGITUDINAL, family

__all__ = [
    "LATERAL",
    "LONGITUDINAL",
    "PRESETS",
    "AxisMatch",
    "CotMatch",
    "CotParse",
    "CotParser",
    "RuleConfig",
    "RuleMonitor",
    "TrajectoryLabels",
    "TrajectoryThresholds",
    "artifact_cot_text",
    "decide_clip",
    "family",
    "label_trajectory",
    "load_lexicon",
    "make_rule",
    "match_axis",
    "segment_kinematics",
]
