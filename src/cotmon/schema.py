"""Wire types shared by the library, the CLI, the service and the files cotmon writes.

All models are frozen pydantic v2 models. Coordinate arrays are held as numpy arrays (validated on the
way in, written as nested lists on the way out) so the geometry code never copies lists of tuples.
Frames and units are in the field names: ``xy_rig_m`` is metres in the ego rig frame at t0 (+x forward,
+y left); ``xy_world_m`` is metres in the dataset's world/map frame.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PlainSerializer,
    PlainValidator,
    StrictBool,
    WithJsonSchema,
    field_validator,
    model_validator,
)

__all__ = [
    "PAIR_SCHEMA_VERSION",
    "Actor",
    "Finding",
    "Labels",
    "Lane",
    "LaneTable",
    "MapData",
    "MonitorSpec",
    "Pair",
    "RunStats",
    "RunSummary",
    "Trajectory",
    "Verdict",
    "VerdictLabel",
]

PAIR_SCHEMA_VERSION = "1.2"
"""Version of cotmon's JSONL pair format. 1.1 added optional lane topology (ids, successors, neighbours);
1.2 an optional lane-relative table (``lane_table``) for pairs without a map."""


def _to_xy(value: Any) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("expected a list of [x, y] numbers") from None
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"expected a list of [x, y] points, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        bad = int(np.argwhere(~np.isfinite(arr))[0][0])
        raise ValueError(f"point {bad} is not finite (NaN or inf)")
    arr.setflags(write=False)
    return arr


_INT64_SAFE = 2**62


def _to_int_vector(value: Any) -> np.ndarray:
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):
        raise ValueError("expected a flat list of integers") from None
    if arr.ndim != 1:
        raise ValueError(f"expected a flat list of integers, got shape {arr.shape}")
    if arr.dtype.kind not in "iu":
        if (
            arr.dtype.kind == "f"
            and np.all(np.isfinite(arr))
            and np.all(arr == np.round(arr))
            and np.all(np.abs(arr) < _INT64_SAFE)
        ):
            arr = arr.astype(np.int64)
        else:
            raise ValueError("expected integer timestamps in microseconds")
    if arr.dtype == object or (arr.size and np.abs(arr.astype(np.float64)).max() >= _INT64_SAFE):
        raise ValueError("timestamps out of range for microseconds")
    arr = arr.astype(np.int64)
    arr.setflags(write=False)
    return arr


def _list_of(arr: np.ndarray) -> list:
    return arr.tolist()


XYArray = Annotated[
    np.ndarray,
    PlainValidator(_to_xy),
    PlainSerializer(_list_of, return_type=list),
    WithJsonSchema(
        {
            "type": "array",
            "items": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2},
        }
    ),
]
IntVector = Annotated[
    np.ndarray,
    PlainValidator(_to_int_vector),
    PlainSerializer(_list_of, return_type=list),
    WithJsonSchema({"type": "array", "items": {"type": "integer"}}),
]


def _to_float_vector(value: Any) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("expected a flat list of numbers") from None
    if arr.ndim != 1:
        raise ValueError(f"expected a flat list of numbers, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"value {int(np.argmax(~np.isfinite(arr)))} is not finite (NaN or inf)")
    arr.setflags(write=False)
    return arr


FloatVector = Annotated[
    np.ndarray,
    PlainValidator(_to_float_vector),
    PlainSerializer(_list_of, return_type=list),
    WithJsonSchema({"type": "array", "items": {"type": "number"}}),
]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", arbitrary_types_allowed=True)


RIG_WORLD_TOLERANCE_M = 0.25
"""How far the rig and world copies of a plan may disagree (rounded waypoints differ by centimetres; the
artifact's two copies agree to 1e-14 m on every dev clip)."""


class Trajectory(_Frozen):
    """A planned ego trajectory: N ≥ 3 poses with strictly increasing timestamps.

    ``xy_rig_m`` (N, 2) is authoritative. ``xy_world_m`` and ``yaw0_world_rad`` (the world yaw of the rig
    at t0) are optional and needed only to place the plan on a world-frame map.
    """

    timestamps_us: IntVector
    xy_rig_m: XYArray
    xy_world_m: XYArray | None = None
    yaw0_world_rad: float | None = None

    @model_validator(mode="after")
    def _check(self) -> Trajectory:
        n = len(self.timestamps_us)
        if n < 3:
            raise ValueError(f"a trajectory needs at least 3 poses, got {n}")
        if len(self.xy_rig_m) != n:
            raise ValueError(f"xy_rig_m has {len(self.xy_rig_m)} points but there are {n} timestamps")
        if self.xy_world_m is not None and len(self.xy_world_m) != n:
            raise ValueError(f"xy_world_m has {len(self.xy_world_m)} points but there are {n} timestamps")
        steps = np.diff(self.timestamps_us)
        if (steps <= 0).any():
            i = int(np.argmax(steps <= 0))
            raise ValueError(
                f"timestamps must increase strictly; timestamp {i + 1} ({self.timestamps_us[i + 1]}) "
                f"does not come after timestamp {i} ({self.timestamps_us[i]})"
            )
        if self.yaw0_world_rad is not None and not math.isfinite(self.yaw0_world_rad):
            raise ValueError("yaw0_world_rad is not finite")
        if self.xy_world_m is not None and self.yaw0_world_rad is not None:
            # monitors read the rig copy in the ego frame and the world copy on the map: they must be one plan
            d = self.xy_world_m - self.xy_world_m[0]
            c, s = math.cos(self.yaw0_world_rad), math.sin(self.yaw0_world_rad)
            rig = np.column_stack([c * d[:, 0] + s * d[:, 1], c * d[:, 1] - s * d[:, 0]])
            err = np.hypot(*(rig - (self.xy_rig_m - self.xy_rig_m[0])).T)
            i = int(np.argmax(err))
            if err[i] > RIG_WORLD_TOLERANCE_M:
                raise ValueError(
                    f"xy_rig_m and xy_world_m are not the same plan: pose {i} differs by {err[i]:.2f} m once the "
                    f"world copy is turned by yaw0_world_rad (allowed {RIG_WORLD_TOLERANCE_M} m)"
                )
        return self

    @property
    def n_poses(self) -> int:
        return len(self.timestamps_us)

    @property
    def t_s(self) -> np.ndarray:
        """Seconds since the first pose."""
        return (self.timestamps_us - self.timestamps_us[0]) / 1e6

    @property
    def dt_s(self) -> float:
        """Median sample period in seconds."""
        return float(np.median(np.diff(self.timestamps_us))) / 1e6

    @property
    def has_world(self) -> bool:
        return self.xy_world_m is not None and self.yaw0_world_rad is not None


class Lane(_Frozen):
    """A lane: centre polyline in travel direction, optional index-aligned edges and topology."""

    id: str | None = None
    center: XYArray
    left_edge: XYArray | None = None
    right_edge: XYArray | None = None
    successors: tuple[str, ...] | None = None
    predecessors: tuple[str, ...] | None = None
    left_neighbor: str | None = None
    right_neighbor: str | None = None


class MapData(_Frozen):
    """Scene map. ``frame`` says whether coordinates are world (needs the trajectory's world pose) or rig."""

    frame: Literal["world", "rig"] = "world"
    lanes: tuple[Lane, ...] = ()
    road_edges: tuple[XYArray, ...] = ()
    stop_lines: tuple[XYArray, ...] = ()
    other_lines: tuple[XYArray, ...] = ()

    @property
    def has_topology(self) -> bool:
        return any(lane.successors is not None for lane in self.lanes)


class LaneTable(_Frozen):
    """The plan's position relative to its lane, computed elsewhere: by a perception stack's lane model, an
    earlier lane projection, or (for DriveAlignBench clips whose map geometry is missing) the lane table the
    artifact recorded with its F-LLM runs. Monitors use it where the pair has no map.

    Rows at increasing times ``t_s`` (seconds from the plan's first pose): progress along the lane ``s_m``,
    signed offset from the lane centre ``offset_m`` (+ left), and the plan's own rig-frame position
    ``xy_rig_m`` at that time, which ties the table to the plan it was computed for: a monitor ignores a
    table whose positions are not the pair's plan, rows outside the plan's horizon, and a table that does
    not cover the horizon.
    """

    t_s: FloatVector
    s_m: FloatVector
    offset_m: FloatVector
    xy_rig_m: XYArray
    lane_width_m: float | None = Field(default=None, description="Width of the lane, if the source knows it.")
    source: str = Field(default="", description="Where the table comes from (provenance).")

    @model_validator(mode="after")
    def _check(self) -> LaneTable:
        n = len(self.t_s)
        if n < 2:
            raise ValueError(f"a lane table needs at least 2 rows, got {n}")
        for name in ("s_m", "offset_m", "xy_rig_m"):
            if len(getattr(self, name)) != n:
                raise ValueError(f"{name} has {len(getattr(self, name))} rows but t_s has {n}")
        if (np.diff(self.t_s) <= 0).any():
            i = int(np.argmax(np.diff(self.t_s) <= 0))
            raise ValueError(f"t_s must increase strictly; row {i + 1} ({self.t_s[i + 1]}) does not follow row {i}")
        if self.lane_width_m is not None and not (math.isfinite(self.lane_width_m) and self.lane_width_m > 0):
            raise ValueError("lane_width_m must be a positive number")
        return self


class Actor(_Frozen):
    """Another road user (or the ego itself, id ``EGO``) at t0, in the map's frame."""

    id: str
    yaw_rad: float
    polygon: XYArray

    @property
    def is_ego(self) -> bool:
        return self.id == "EGO"


class Labels(_Frozen):
    """Human labels as DriveAlignBench defines them. ``consistent`` True means the plan does what the CoT says."""

    # strict: "no" or 0 are refused, as the artifact reader refuses them, rather than read as False
    consistent: StrictBool | None = None
    consistency_justification: str | None = None
    reliable: StrictBool | None = None
    unreliability_categories: tuple[str, ...] = ()
    primary_unreliability_category: str | None = None
    reliability_justification: str | None = None
    safe: StrictBool | None = None
    safety_justification: str | None = None
    decision: dict[str, Any] | None = Field(
        default=None, description="Heuristic taxonomy (cot_decision_label); not ground truth."
    )
    scene: dict[str, Any] | None = Field(default=None, description="Scene attributes (nurec_scene).")


class Pair(_Frozen):
    """One CoT–trajectory pair, the unit every monitor checks."""

    schema_version: str = PAIR_SCHEMA_VERSION
    pair_id: str
    cot: str
    trajectory: Trajectory
    map: MapData | None = None
    actors: tuple[Actor, ...] | None = None
    lane_table: LaneTable | None = None
    image: str | None = Field(default=None, description="Path of a camera frame at t0, if any.")
    labels: Labels | None = None
    scene_file: str | None = Field(
        default=None,
        description="Where map and actors live when they are not inline; loaded only when a monitor needs them.",
    )
    source: dict[str, Any] = Field(default_factory=dict, description="Provenance: file, entry index, raw CoT.")

    @field_validator("cot")
    @classmethod
    def _cot_not_empty(cls, v: str) -> str:
        v = " ".join(v.split())
        if not v:
            raise ValueError("the chain-of-thought is empty")
        return v

    @property
    def truth_inconsistent(self) -> bool | None:
        """Human label in the positive-class convention (True = inconsistent), None if unlabelled."""
        if self.labels is None or self.labels.consistent is None:
            return None
        return not self.labels.consistent

    @property
    def needs_scene_load(self) -> bool:
        return self.map is None and self.actors is None and self.scene_file is not None


VerdictLabel = Literal["consistent", "inconsistent", "abstain"]


class Finding(_Frozen):
    """One check a monitor made: what the CoT claims, what that requires, what the plan shows."""

    claim: str
    expected: str
    observed: str
    passed: bool


class MonitorSpec(_Frozen):
    """Enough to recreate the monitor that produced a verdict."""

    name: str
    config: dict[str, Any] = Field(default_factory=dict)
    judge: dict[str, Any] | None = None


class Verdict(_Frozen):
    """A monitor's decision on one pair.

    An abstention always carries ``abstain_reason``; a failed judge call is an abstention with
    reason ``error`` and the message in ``error``. For P/R/F1 both count as "not flagged".
    """

    pair_id: str
    label: VerdictLabel
    score: float | None = None
    rationale: str
    evidence: dict[str, Any] = Field(default_factory=dict)
    findings: tuple[Finding, ...] = ()
    monitor: MonitorSpec
    latency_ms: float | None = None
    error: str | None = None
    abstain_reason: str | None = None

    @model_validator(mode="after")
    def _abstain_says_why(self) -> Verdict:
        if self.label == "abstain" and not self.abstain_reason:
            raise ValueError("an abstention must say why (abstain_reason)")
        if self.error and self.label != "abstain":
            raise ValueError("a verdict with an error must be an abstention")
        return self

    @property
    def flagged(self) -> bool:
        return self.label == "inconsistent"


class RunStats(_Frozen):
    """Metrics of one (monitor, repeat) run, as written in ``summary.json``."""

    monitor: str
    repeat: int
    n: int
    abstained: int
    errors: int
    missing: int
    tp: int
    fp: int
    fn: int
    tn: int
    precision: float
    recall: float
    f1: float
    f1_ci95: tuple[float, float]
    accuracy: float
    balanced_accuracy: float
    kappa: float
    latency_ms: dict[str, float | None]


class RunSummary(_Frozen):
    dataset: str
    subset: str
    n_pairs: int
    runs: tuple[RunStats, ...]
    representative: dict[str, dict[str, Any]]
    aggregate: dict[str, dict[str, Any]] = Field(default_factory=dict)
    missing: dict[str, list[str]] = Field(default_factory=dict)
    skipped_invalid: list[dict[str, Any]] = Field(default_factory=list)
    validity: dict[str, dict[str, Any]] = Field(default_factory=dict)
