"""Maps: lane polylines, a lane graph, route candidates and Frenet (lane-relative) projection.

Pure numpy, no I/O. The graph is built once per scene in the map's own frame (world for the artifact)
and reused for every pair of that scene through :class:`LaneGraphCache`.
"""

from cotmon.maps.cache import DEFAULT_GRAPH_CACHE, LaneGraphCache
from cotmon.maps.graph import GraphConfig, LaneGraph
from cotmon.maps.model import MapGeometry, map_geometry, map_in_rig
from cotmon.maps.projection import Projection, Reference, project, project_monotone
from cotmon.maps.routes import Route, RouteConfig, RouteSearch, find_routes

__all__ = [
    "DEFAULT_GRAPH_CACHE",
    "GraphConfig",
    "LaneGraph",
    "LaneGraphCache",
    "MapGeometry",
    "Projection",
    "Reference",
    "Route",
    "RouteConfig",
    "RouteSearch",
    "find_routes",
    "map_geometry",
    "map_in_rig",
    "project",
    "project_monotone",
]
