"""What a monitor looks at: ego-frame evidence (and, with the maps issue, lane-relative evidence)."""

from cotmon.evidence.ego import EgoEvidence, EgoEvidenceConfig, ego_evidence

__all__ = ["EgoEvidence", "EgoEvidenceConfig", "ego_evidence"]
