"""Scene files: map geometry and t0 actors, read only when a monitor needs them and cached per file.

Two formats are understood: the artifact's ``trajectory_plot_geometry.json`` (``map_linestrings`` +
``actors``, world frame, no topology) and cotmon's scene JSON (``{"map": MapData, "actors": [Actor]}``).
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from cotmon.data.jsonio import read_json
from cotmon.errors import MapError
from cotmon.schema import Actor, Lane, MapData, Pair

_LANE_TYPES = ("road_lane_center", "road_lane_left_edge", "road_lane_right_edge")


def _polyline(coords: Any, file: str, element: str, min_points: int = 1) -> np.ndarray:
    try:
        arr = np.asarray(coords, dtype=np.float64)
    except (TypeError, ValueError):
        raise MapError("coordinates are not a list of [x, y] numbers", file=file, field=element) from None
    if arr.ndim != 2 or arr.shape[1] < 2 or len(arr) < min_points:
        raise MapError(f"expected a list of [x, y] points, got shape {arr.shape}", file=file, field=element)
    arr = np.ascontiguousarray(arr[:, :2])
    if not np.isfinite(arr).all():
        raise MapError("coordinates are not finite (NaN or inf)", file=file, field=element)
    arr.setflags(write=False)
    return arr


def _all_polylines(lines: list[dict], file: str) -> list[np.ndarray]:
    """Every linestring as a read-only (N, 2) array, converted in one numpy call (a scene holds thousands;
    one call each would dominate loading). Falls back to one at a time to name a malformed element."""
    coords = [item["coords"] for item in lines]
    try:
        lengths = np.fromiter((len(c) for c in coords), dtype=np.int64, count=len(coords))
        flat = np.array([pt for c in coords for pt in c], dtype=np.float64)
        ok = (
            flat.ndim == 2
            and flat.shape[1] >= 2
            and bool(np.isfinite(flat[:, :2]).all())
            and lengths.min(initial=1) >= 1
        )
    except (TypeError, ValueError):
        ok = False
    if not ok:
        return [
            _polyline(item["coords"], file, f"map_linestrings[{k}] ({item['type']})") for k, item in enumerate(lines)
        ]
    flat = np.ascontiguousarray(flat[:, :2])
    flat.setflags(write=False)
    return np.split(flat, np.cumsum(lengths)[:-1]) if len(lengths) else []


def parse_artifact_geometry(doc: Any, file: str) -> tuple[MapData, tuple[Actor, ...]]:
    if not isinstance(doc, dict):
        raise MapError("expected an object with map_linestrings and actors", file=file)
    lines = doc.get("map_linestrings", [])
    if not isinstance(lines, list):
        raise MapError("expected a list", file=file, field="map_linestrings")
    by_type: dict[str, list[np.ndarray]] = {}
    for k, item in enumerate(lines):
        if not isinstance(item, dict) or "coords" not in item or "type" not in item:
            raise MapError("expected an object with type and coords", file=file, field=f"map_linestrings[{k}]")
    polylines = _all_polylines(lines, file)
    for item, poly in zip(lines, polylines, strict=True):
        by_type.setdefault(str(item["type"]), []).append(poly)
    centers = by_type.get("road_lane_center", [])
    lefts = by_type.get("road_lane_left_edge", [])
    rights = by_type.get("road_lane_right_edge", [])
    aligned = len(lefts) == len(centers) == len(rights)
    lanes = tuple(
        Lane.model_construct(
            id=str(i),
            center=c,
            left_edge=lefts[i] if aligned else None,
            right_edge=rights[i] if aligned else None,
            successors=None,
            predecessors=None,
            left_neighbor=None,
            right_neighbor=None,
        )
        for i, c in enumerate(centers)
    )
    map_data = MapData.model_construct(
        frame="world",
        lanes=lanes,
        road_edges=tuple(by_type.get("road_edge", [])),
        stop_lines=tuple(by_type.get("stop_line", [])),
        other_lines=tuple(by_type.get("other_line", [])),
    )
    actors_raw = doc.get("actors", [])
    if not isinstance(actors_raw, list):
        raise MapError("expected a list", file=file, field="actors")
    actors = []
    for k, a in enumerate(actors_raw):
        if not isinstance(a, dict) or not isinstance(a.get("yaw"), int | float):
            raise MapError("expected an object with id, yaw and polygon_coords", file=file, field=f"actors[{k}]")
        actors.append(
            Actor.model_construct(
                id=str(a.get("id")),
                yaw_rad=float(a["yaw"]),
                polygon=_polyline(a.get("polygon_coords"), file, f"actors[{k}].polygon_coords"),
            )
        )
    return map_data, tuple(actors)


def parse_cotmon_scene(doc: dict, file: str) -> tuple[MapData | None, tuple[Actor, ...] | None]:
    try:
        map_data = MapData.model_validate(doc["map"]) if doc.get("map") is not None else None
        actors = tuple(Actor.model_validate(a) for a in doc["actors"]) if doc.get("actors") is not None else None
    except ValidationError as exc:
        err = exc.errors()[0]
        raise MapError(err["msg"], file=file, field=".".join(str(p) for p in err["loc"])) from None
    return map_data, actors


class SceneCache:
    """LRU of parsed scene files, shared by threads; a runtime caller pays for a scene once."""

    def __init__(self, maxsize: int = 64) -> None:
        self.maxsize = maxsize
        self._items: OrderedDict[str, tuple[MapData | None, tuple[Actor, ...] | None]] = OrderedDict()
        self._lock = threading.Lock()

    def load(self, path: str) -> tuple[MapData | None, tuple[Actor, ...] | None]:
        with self._lock:
            if path in self._items:
                self._items.move_to_end(path)
                return self._items[path]
        doc = read_json(Path(path), fast=True)
        if isinstance(doc, dict) and "map_linestrings" in doc:
            value: tuple[MapData | None, tuple[Actor, ...] | None] = parse_artifact_geometry(doc, path)
        elif isinstance(doc, dict) and ("map" in doc or "actors" in doc):
            value = parse_cotmon_scene(doc, path)
        else:
            raise MapError("not a scene file (expected map_linestrings, or map/actors)", file=path)
        with self._lock:
            self._items[path] = value
            while len(self._items) > self.maxsize:
                self._items.popitem(last=False)
        return value


DEFAULT_SCENES = SceneCache()


def with_scene(pair: Pair, cache: SceneCache = DEFAULT_SCENES) -> Pair:
    """The pair with its map and actors loaded (a no-op when they are inline or there is no scene file)."""
    if not pair.needs_scene_load:
        return pair
    assert pair.scene_file is not None
    map_data, actors = cache.load(pair.scene_file)
    update: dict = {"map": map_data, "actors": actors}
    traj = pair.trajectory
    if traj.yaw0_world_rad is None and traj.xy_world_m is not None and actors:
        # a plan that never moves has no recoverable yaw; the scene's EGO actor carries it
        ego = next((a for a in actors if a.is_ego), None)
        if ego is not None:
            update["trajectory"] = traj.model_copy(update={"yaw0_world_rad": ego.yaw_rad})
            update["source"] = {**pair.source, "yaw_source": "EGO actor"}
    return pair.model_copy(update=update)
