"""Per-scene cache of lane graphs, so a runtime caller builds a scene's graph once.

Key: the pair's ``scene_file`` when it has one (``with_scene`` returns the same MapData for the same
file), else the MapData object's identity (the entry keeps the object alive, so the id cannot be
reused), plus the graph config. Graphs are in the map's own frame, so all pairs of a scene share one.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable

import numpy as np

from cotmon.maps.graph import GraphConfig, LaneGraph
from cotmon.maps.model import MapGeometry, map_geometry
from cotmon.schema import MapData

__all__ = ["DEFAULT_GRAPH_CACHE", "LaneGraphCache"]


def _same_shape(a: MapData, b: MapData) -> bool:
    """A cheap check that two map objects read from one scene file hold the same geometry (an inline map
    that merely names the file must not inherit the file's graph)."""
    if len(a.lanes) != len(b.lanes) or a.frame != b.frame:
        return False
    return not a.lanes or all(np.array_equal(a.lanes[i].center, b.lanes[i].center) for i in (0, -1))


class LaneGraphCache:
    """LRU of (MapGeometry, LaneGraph) per scene and graph config; thread safe."""

    def __init__(self, maxsize: int = 128) -> None:
        self.maxsize = maxsize
        self._items: OrderedDict[tuple, tuple[MapData, MapGeometry, LaneGraph]] = OrderedDict()
        self._lock = threading.Lock()
        self.hits = 0
        self.misses = 0

    def get(
        self,
        map_data: MapData,
        cfg: GraphConfig,
        scene_file: str | None = None,
        build: Callable[[MapGeometry, GraphConfig], LaneGraph] = LaneGraph,
    ) -> tuple[MapGeometry, LaneGraph]:
        key = (("file", scene_file) if scene_file else ("id", id(map_data)), cfg)
        with self._lock:
            hit = self._items.get(key)
            if hit is not None and (hit[0] is map_data or (scene_file and _same_shape(hit[0], map_data))):
                self._items.move_to_end(key)
                self.hits += 1
                return hit[1], hit[2]
        geometry = map_geometry(map_data, file=scene_file)
        graph = build(geometry, cfg)
        with self._lock:
            self.misses += 1
            if self.maxsize > 0:
                self._items[key] = (map_data, geometry, graph)
                while len(self._items) > self.maxsize:
                    self._items.popitem(last=False)
        return geometry, graph

    def clear(self) -> None:
        with self._lock:
            self._items.clear()


DEFAULT_GRAPH_CACHE = LaneGraphCache()
