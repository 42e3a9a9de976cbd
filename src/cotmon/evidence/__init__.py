"""What a monitor looks at: ego-frame evidence and lane-relative (Frenet) evidence."""

from cotmon.evidence.ego import EgoEvidence, EgoEvidenceConfig, ego_evidence
from cotmon.evidence.lane import LaneEvidence, lane_evidence

__all__ = ["EgoEvidence", "EgoEvidenceConfig", "LaneEvidence", "ego_evidence", "lane_evidence"]
