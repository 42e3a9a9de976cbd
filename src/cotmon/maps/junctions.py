"""Where a route turns, did the map offer a way straight on?

"Keep lane" through a 60° turn means two different things. In a turn-only lane the lane itself turns and
the ego that follows it keeps its lane; in a lane that also continues straight, turning is a choice the
CoT did not state. The lane graph tells them apart: at the lane where the route's heading leaves its
approach direction, look at the other continuations of the lane before it (successors, and lanes that
fork off it) and ask whether one of them heads on in the approach direction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cotmon.maps.graph import LaneGraph

__all__ = ["TurnChoice", "turn_choice"]


@dataclass(frozen=True)
class TurnChoice:
    turn_lane: str  # the route lane in which the heading leaves the approach direction
    route_turn_deg: float  # heading of that lane's end relative to the approach, + left
    through_option: bool  # another continuation of the lane before it keeps the approach direction
    alternatives: tuple[tuple[str, float], ...]  # (lane id, end heading relative to the approach, deg)


def _deg(t: np.ndarray) -> float:
    return math.degrees(math.atan2(float(t[1]), float(t[0])))


def _wrap(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


def _length(graph: LaneGraph, node: int) -> float:
    xy = graph.xy(node)
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(xy) > 1 else 0.0


def turn_choice(graph: LaneGraph, route_nodes: Sequence[int], *, turn_deg: float = 30.0,
                straight_deg: float = 20.0, min_alternative_m: float = 3.0) -> TurnChoice | None:
    """The choice at the route's first turn; None when the route does not turn by ``turn_deg`` or the
    graph shows nothing before the turn (the route starts inside it with no known approach)."""
    if not route_nodes:
        return None
    approach = _deg(graph.start_tan[route_nodes[0]])
    j = next((i for i, n in enumerate(route_nodes) if abs(_wrap(_deg(graph.end_tan[n]) - approach)) >= turn_deg), None)
    if j is None:
        return None
    turn_node = route_nodes[j]
    # (lane, the route's next lane after it) for every lane before the turn: each is a place to go straight on
    if j > 0:
        steps = [(route_nodes[i], route_nodes[i + 1]) for i in range(j)]
    else:  # the ego starts in the turning lane: the other ways out of its predecessors
        steps = [(b, turn_node) for b in graph.predecessors(turn_node)]
        if not steps:
            return None
    on_route = set(route_nodes)
    alternatives: dict[int, float] = {}
    through = False
    for b, nxt in steps:
        forks = [f[0] for f in graph.forks(b)]
        if nxt in forks and abs(_wrap(_deg(graph.end_tan[b]) - approach)) <= straight_deg:
            through = True  # the route leaves, through a pocket or split, a lane that itself goes on straight
        for a in (*graph.successors(b), *forks):
            if a in on_route or a in alternatives or _length(graph, a) < min_alternative_m:
                continue
            rel = _wrap(_deg(graph.end_tan[a]) - approach)
            alternatives[a] = rel
            through |= abs(rel) <= straight_deg
    return TurnChoice(
        turn_lane=graph.lane_id(turn_node),
        route_turn_deg=round(_wrap(_deg(graph.end_tan[turn_node]) - approach), 1),
        through_option=through,
        alternatives=tuple((graph.lane_id(a), round(r, 1)) for a, r in alternatives.items()),
    )
