"""Map geometry as plain numpy arrays, validated once and optionally moved into the pair's rig frame.

``MapData`` (the wire type) may have been built with ``model_construct`` by a fast reader, so nothing
about its arrays is trusted here: :func:`map_geometry` checks shapes and finiteness and raises a
:class:`~cotmon.errors.MapError` naming the file and the element.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cotmon.errors import MapError
from cotmon.kinematics.frames import rig_from_world
from cotmon.schema import MapData, Pair

__all__ = ["MapGeometry", "map_geometry", "map_in_rig"]


@dataclass(frozen=True)
class MapGeometry:
    """Lane centres (+ index-aligned edges), road edges and stop lines in one frame, metres.

    ``centers[i]`` is (N_i, 2) in travel direction when the source says so; ``lane_ids[i]`` is the
    source id (or the index as a string). ``topology`` is None unless the input gave successors.
    """

    frame: str
    lane_ids: tuple[str, ...]
    centers: tuple[np.ndarray, ...]
    left_edges: tuple[np.ndarray | None, ...]
    right_edges: tuple[np.ndarray | None, ...]
    road_edges: tuple[np.ndarray, ...]
    stop_lines: tuple[np.ndarray, ...]
    successors: tuple[tuple[str, ...], ...] | None = None
    predecessors: tuple[tuple[str, ...] | None, ...] | None = None
    left_neighbor: tuple[str | None, ...] | None = None
    right_neighbor: tuple[str | None, ...] | None = None

    @property
    def has_topology(self) -> bool:
        return self.successors is not None

    def transformed(self, origin_m: np.ndarray, yaw_rad: float, frame: str) -> MapGeometry:
        def tf(a: np.ndarray | None) -> np.ndarray | None:
            return None if a is None else rig_from_world(a, origin_m, yaw_rad)

        return MapGeometry(
            frame=frame,
            lane_ids=self.lane_ids,
            centers=tuple(tf(c) for c in self.centers),  # type: ignore[misc]
            left_edges=tuple(tf(e) for e in self.left_edges),
            right_edges=tuple(tf(e) for e in self.right_edges),
            road_edges=tuple(tf(e) for e in self.road_edges),  # type: ignore[misc]
            stop_lines=tuple(tf(e) for e in self.stop_lines),  # type: ignore[misc]
            successors=self.successors,
            predecessors=self.predecessors,
            left_neighbor=self.left_neighbor,
            right_neighbor=self.right_neighbor,
        )


def _checked(arr: object, file: str | None, element: str, optional: bool = False) -> np.ndarray | None:
    if arr is None and optional:
        return None
    try:
        a = np.asarray(arr, dtype=np.float64)
    except (TypeError, ValueError):
        raise MapError("coordinates are not numbers", file=file, field=element) from None
    if a.ndim != 2 or a.shape[1] != 2 or len(a) < 1:
        raise MapError(f"expected a list of [x, y] points, got shape {a.shape}", file=file, field=element)
    if not np.isfinite(a).all():
        raise MapError("coordinates are not finite (NaN or inf)", file=file, field=element)
    return a


def map_geometry(map_data: MapData, file: str | None = None) -> MapGeometry:
    """Validate ``map_data`` and return its geometry as arrays, in the map's own frame."""
    lanes = map_data.lanes
    ids = tuple(lane.id if lane.id is not None else str(i) for i, lane in enumerate(lanes))
    if len(set(ids)) != len(ids):
        dup = next(i for i in ids if ids.count(i) > 1)
        raise MapError(f"lane id {dup!r} is used more than once", file=file, field="lanes")
    centers = tuple(_checked(lane.center, file, f"lanes[{i}].center") for i, lane in enumerate(lanes))
    lefts = tuple(_checked(lane.left_edge, file, f"lanes[{i}].left_edge", True) for i, lane in enumerate(lanes))
    rights = tuple(_checked(lane.right_edge, file, f"lanes[{i}].right_edge", True) for i, lane in enumerate(lanes))
    topo = map_data.has_topology
    if topo:
        known = set(ids)
        for i, lane in enumerate(lanes):
            for attr in ("successors", "predecessors"):
                for ref in getattr(lane, attr) or ():
                    if ref not in known:
                        raise MapError(f"unknown lane id {ref!r}", file=file, field=f"lanes[{i}].{attr}")
    return MapGeometry(
        frame=map_data.frame,
        lane_ids=ids,
        centers=centers,  # type: ignore[arg-type]
        left_edges=lefts,
        right_edges=rights,
        road_edges=tuple(_checked(e, file, f"road_edges[{k}]") for k, e in enumerate(map_data.road_edges)),  # type: ignore[misc]
        stop_lines=tuple(_checked(e, file, f"stop_lines[{k}]") for k, e in enumerate(map_data.stop_lines)),  # type: ignore[misc]
        successors=tuple(tuple(lane.successors or ()) for lane in lanes) if topo else None,
        predecessors=tuple(lane.predecessors for lane in lanes) if topo else None,
        left_neighbor=tuple(lane.left_neighbor for lane in lanes) if topo else None,
        right_neighbor=tuple(lane.right_neighbor for lane in lanes) if topo else None,
    )


def pair_origin(pair: Pair) -> tuple[np.ndarray, float]:
    """World origin and yaw of the pair's rig frame; raises MapError when a world map cannot be placed."""
    traj = pair.trajectory
    if traj.xy_world_m is None or traj.yaw0_world_rad is None:
        raise MapError("a world-frame map needs the trajectory's world poses and yaw", entry=pair.pair_id)
    return np.asarray(traj.xy_world_m[0]), float(traj.yaw0_world_rad)


def map_in_rig(geometry: MapGeometry, pair: Pair) -> MapGeometry:
    """The geometry in the pair's rig frame at t0 (+x forward, +y left); rig maps are returned as is."""
    if geometry.frame == "rig":
        return geometry
    origin, yaw = pair_origin(pair)
    return geometry.transformed(origin, yaw, "rig")
