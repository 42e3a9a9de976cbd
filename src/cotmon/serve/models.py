"""Wire models of the runtime service, shared by the library, the FastAPI app and the client.

They wrap the library's own types (``Pair``, ``MapData``, ``Actor``, ``Verdict``) instead of restating
them, so the service accepts exactly a line of cotmon's JSONL format and answers with exactly a Verdict.
No web imports here: the client and ``RuntimeMonitor`` use these models without FastAPI installed.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from cotmon.schema import Actor, MapData, Pair, Verdict

__all__ = [
    "MAX_CANDIDATES",
    "CandidatePair",
    "CheckRequest",
    "ErrorBody",
    "Health",
    "MonitorInfo",
    "MonitorList",
    "SceneInfo",
    "SceneUpload",
    "SelectRequest",
    "Selection",
]

MAX_CANDIDATES = 16
"""Upper bound on candidates per ``select`` (the artifact resamples at most 3 per step)."""


class CandidatePair(Pair):
    """A ``Pair`` whose ``pair_id`` may be left out: a simulator's per-cycle request need not name itself."""

    pair_id: str | None = None  # type: ignore[assignment]

    def to_pair(self, default_id: str, **update: Any) -> Pair:
        """The plain ``Pair`` (fields are already validated, so nothing is re-parsed)."""
        fields = {name: getattr(self, name) for name in Pair.model_fields}
        fields["pair_id"] = self.pair_id or default_id
        fields.update(update)
        return Pair.model_construct(**fields)


class CheckRequest(CandidatePair):
    """Body of ``POST /v1/check``: one pair, optionally naming the monitor and an uploaded scene."""

    monitor: str | None = Field(default=None, description="Monitor name; default: the service's --monitor.")
    scene_id: str | None = Field(default=None, description="A scene uploaded with POST /v1/scenes.")


class SelectRequest(BaseModel):
    """Body of ``POST /v1/select``: the sampled candidates of one planning cycle."""

    model_config = ConfigDict(frozen=True, extra="forbid", arbitrary_types_allowed=True)

    candidates: list[CandidatePair] = Field(min_length=1, max_length=MAX_CANDIDATES)
    monitor: str | None = None
    scene_id: str | None = None


class SceneUpload(BaseModel):
    """Body of ``POST /v1/scenes``: a scene map (and optional t0 actors) sent once per rollout."""

    model_config = ConfigDict(frozen=True, extra="forbid", arbitrary_types_allowed=True)

    map: MapData
    actors: tuple[Actor, ...] | None = None


class SceneInfo(BaseModel):
    scene_id: str
    frame: Literal["world", "rig"]
    n_lanes: int
    has_topology: bool
    n_actors: int | None


class Selection(BaseModel):
    """Best-of-N choice among sampled candidates (artifact §2h). Never an alarm: it only picks one."""

    model_config = ConfigDict(frozen=True)

    index: int = Field(description="0-based index of the chosen candidate.")
    verdict: Verdict
    verdicts: tuple[Verdict, ...] = Field(description="Every candidate's verdict, in request order.")
    reason: str


class MonitorInfo(BaseModel):
    name: str = Field(description="Registered name; a prefix entry such as 'replay:' takes a suffix.")
    summary: str
    offline: bool
    allowed: bool
    default: bool


class MonitorList(BaseModel):
    default: str
    monitors: list[MonitorInfo]


class Health(BaseModel):
    status: Literal["ok"] = "ok"
    version: str
    default_monitor: str
    budget_ms: float | None
    scenes: int


class ErrorBody(BaseModel):
    detail: str
    errors: list[dict[str, Any]] | None = None
