"""CoT text -> normalised sentences -> structured claims (maneuver, direction, sequence, modality)."""

from cotmon.cot.claims import Claim, ParsedCot, default_lexicon, normalise, parse_cot

__all__ = ["Claim", "ParsedCot", "default_lexicon", "normalise", "parse_cot"]
