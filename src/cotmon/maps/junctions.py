"""Where a route turns, did the map offer a way straight on?

"Keep lane" through a 60° turn means two different things. In a turn-only lane the lane itself turns and
the ego that follows it keeps its lane; in a lane that also continues straight, turning is a choice the
CoT did not state. The lane graph tells them apart: find the route lane where the heading leaves the
direction of the lane before it, and ask whether any lane before that turn had another continuation
(a successor, or a lane forking off it) that heads on straight.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from cotmon.maps.graph import LaneGraph
from cotmon.maps.projection import project_point

__all__ = ["TurnChoice", "route_branches", "turn_choice"]


@dataclass(frozen=True)
class TurnChoice:
    turn_lane: str  # the route lane in which the heading leaves the approach direction
    route_turn_deg: float  # heading of that lane's end relative to the lane before it, + left
    through_option: bool  # a lane before the turn also went on straight
    alternatives: tuple[tuple[str, float], ...]  # (lane id, end heading relative to the lane it leaves, deg)


def _deg(t: np.ndarray) -> float:
    return math.degrees(math.atan2(float(t[1]), float(t[0])))


def _wrap(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


def turn_choice(
    graph: LaneGraph,
    route_nodes: Sequence[int],
    *,
    turn_deg: float = 30.0,
    straight_deg: float = 20.0,
    min_alternative_m: float = 3.0,
) -> TurnChoice | None:
    """The choice at the route's first turn: the first route lane whose end leaves, by ``turn_deg``, the
    direction of the lane before it (or its own start, for the first lane); failing that, the approach
    direction (the end of the last lane that runs straight, or the route's start), for a turn drawn as
    several short arcs. Every lane before it is a place where the ego could have gone on straight: a
    successor or fork of it that ends within ``straight_deg`` of that lane's own end direction, or the lane
    itself going on past the fork the route takes. A route that starts in the turning lane with nothing
    known before it has no way straight on. None when the route does not turn that much."""
    if not route_nodes:
        return None

    def before(i: int) -> float:
        return _deg(graph.end_tan[route_nodes[i - 1]]) if i > 0 else _deg(graph.start_tan[route_nodes[0]])

    def find_turn(first: int) -> tuple[int, float] | None:
        """(index, reference direction) of the first route lane from ``first`` that turns: one whose end
        leaves the lane before it by ``turn_deg``, or, failing that, a run of short arcs measured from the
        end of the last lane before it that runs straight."""
        for i in range(first, len(route_nodes)):
            if abs(_wrap(_deg(graph.end_tan[route_nodes[i]]) - before(i))) >= turn_deg:
                return i, before(i)
        reference = before(first)
        for i in range(first, len(route_nodes)):
            n = route_nodes[i]
            end = _deg(graph.end_tan[n])
            if abs(_wrap(end - reference)) >= turn_deg:
                return i, reference
            if abs(_wrap(end - _deg(graph.start_tan[n]))) < straight_deg / 2:
                reference = end
        return None

    found = find_turn(0)
    if found is None:
        return None
    j, reference = found
    if j == 0 and not graph.predecessors(route_nodes[0]):
        # nothing known before the first lane: a turn later on the route is the choice to judge (a first lane
        # whose first segment is merely kinked also lands here), with the first lane's own forks and
        # successors still counted; failing one, the ego is in a lane that turns, with no way on
        later = find_turn(1) if len(route_nodes) > 1 else None
        if later is None:
            turn = round(_wrap(_deg(graph.end_tan[route_nodes[0]]) - reference), 1)
            return TurnChoice(
                turn_lane=graph.lane_id(route_nodes[0]), route_turn_deg=turn, through_option=False, alternatives=()
            )
        j, reference = later
    turn_node = route_nodes[j]
    route_turn = round(_wrap(_deg(graph.end_tan[turn_node]) - reference), 1)
    if j > 0:
        steps = [(route_nodes[i], route_nodes[i + 1]) for i in range(j)]
    else:  # the ego starts in the turning lane: the other ways out of its predecessors
        steps = [(b, turn_node) for b in graph.predecessors(turn_node)]
    on_route = set(route_nodes)
    alternatives: dict[int, float] = {}
    through = False
    for b, nxt in steps:
        b_dir = _deg(graph.end_tan[b])
        forks = graph.forks(b)
        for other, segment, _ in forks:
            if other == nxt:  # the route leaves b through a pocket or split: does b itself go on straight?
                at_fork = _deg(graph.reference(b).seg_unit[segment])
                through |= abs(_wrap(b_dir - at_fork)) <= straight_deg
        for a in (*graph.successors(b), *(f[0] for f in forks)):
            if a in on_route or a in alternatives or graph.reference(a).length_m < min_alternative_m:
                continue
            rel = _wrap(_deg(graph.end_tan[a]) - b_dir)
            alternatives[a] = rel
            through |= abs(rel) <= straight_deg
    return TurnChoice(
        turn_lane=graph.lane_id(turn_node),
        route_turn_deg=route_turn,
        through_option=through,
        alternatives=tuple((graph.lane_id(a), round(r, 1)) for a, r in alternatives.items()),
    )


def route_branches(graph: LaneGraph, route_nodes: Sequence[int], *, max_angle_deg: float = 20.0) -> bool:
    """Does the route pass a split, a merge or a fork, where a lane itself moves sideways across the road?

    At a split (another successor, or a lane forking off, that starts and ends within ``max_angle_deg`` of
    the one taken) or a merge (another predecessor arriving that way), the routed lane drifts a lane width
    sideways with the plan, so offsets from it hide the move: following a taper into the next lane (a lane
    that ends inside another, LaneGraph.joins) is merging, and following an exit branch is leaving the
    through lane. Junction connectors start along the approach too, but end across it: they are turns,
    which turn_choice judges.
    """

    def alike(x: int, y: int) -> bool:
        return (
            abs(_wrap(_deg(graph.start_tan[x]) - _deg(graph.start_tan[y]))) <= max_angle_deg
            and abs(_wrap(_deg(graph.end_tan[x]) - _deg(graph.end_tan[y]))) <= max_angle_deg
        )

    if any(graph.joins(n) for n in route_nodes):  # a taper that ends inside the next lane
        return True
    for a, b in pairwise(route_nodes):
        forks = [f[0] for f in graph.forks(a)]
        if b in forks or any(alike(o, b) for o in (*graph.successors(a), *forks) if o != b):
            return True
        if any(p != a and alike(p, a) for p in graph.predecessors(b)):
            return True
    return False


def _turn_side(rel_deg: float, turn_deg: float, u_turn_deg: float) -> str | None:
    """ "left", "right" or "u" for a lane ending ``rel_deg`` from a direction (+ left); None under ``turn_deg``."""
    if abs(rel_deg) >= u_turn_deg:
        return "u"
    return None if abs(rel_deg) < turn_deg else ("left" if rel_deg > 0 else "right")


def _tight(graph: LaneGraph, node: int, max_radius_m: float) -> bool:
    """A lane that turns on a junction's radius (a connector), not a road's bend: its length per radian of
    turning is at most ``max_radius_m``."""
    turned = abs(math.radians(_wrap(_deg(graph.end_tan[node]) - _deg(graph.start_tan[node]))))
    return turned > 0 and graph.reference(node).length_m / turned <= max_radius_m


def _a_choice(graph: LaneGraph, node: int) -> bool:
    """A junction or split at the end of ``node``: more than one way on from it."""
    return len(graph.successors(node)) + len(graph.forks(node)) > 1


def turns_ahead(
    graph: LaneGraph,
    route_nodes: Sequence[int],
    end_m: np.ndarray,
    *,
    reach_m: float = 150.0,
    turn_deg: float = 30.0,
    u_turn_deg: float = 150.0,
    junction_radius_m: float = 40.0,
) -> tuple[tuple[str, float], ...]:
    """The junction turns the lanes offer where the plan ends: (side, metres from the plan's end ``end_m``
    (map frame) to the start of the lane that turns), side "left", "right" or "u"; 0 where the route's last
    lane (one the plan has entered) is such a turn. Lanes are followed from the route's last lane up to
    ``reach_m``, nearest first. A lane turns when its end leaves the direction at the plan's end by
    ``turn_deg`` (a turn drawn as several short arcs is found at the arc that completes it), and it is a
    junction's turn, not a bend of the road, where it turns on a junction's radius (``junction_radius_m``)
    or the lanes offered another way on before it."""
    if not route_nodes:
        return ()
    last = route_nodes[-1]

    def side(rel: float) -> str | None:
        return _turn_side(rel, turn_deg, u_turn_deg)

    if len(route_nodes) > 1:
        prev = route_nodes[-2]
        own = side(_wrap(_deg(graph.end_tan[last]) - _deg(graph.end_tan[prev])))
        if own is not None and (_tight(graph, last, junction_radius_m) or _a_choice(graph, prev)):
            return ((own, 0.0),)
    approach = _deg(graph.end_tan[last])
    ref = graph.reference(last)
    left_m = max(0.0, ref.length_m - project_point(ref, end_m).s_m)
    found: dict[str, float] = {}
    choice0 = _a_choice(graph, last)
    frontier = [(left_m, n, choice0) for n in graph.successors(last)]
    heapq.heapify(frontier)
    seen = {last}
    while frontier:
        dist, n, choice = heapq.heappop(frontier)
        if n in seen or dist > reach_m:
            continue
        seen.add(n)
        turned = side(_wrap(_deg(graph.end_tan[n]) - approach))
        if turned is not None:
            if choice or _tight(graph, n, junction_radius_m):
                found[turned] = min(found.get(turned, math.inf), dist)
            continue
        onward = choice or _a_choice(graph, n)
        for m in graph.successors(n):
            heapq.heappush(frontier, (dist + graph.reference(n).length_m, m, onward))
    return tuple(found.items())


def turns_passed(
    graph: LaneGraph, route_nodes: Sequence[int], *, turn_deg: float = 30.0, u_turn_deg: float = 150.0
) -> tuple[str, ...]:
    """The sides ("left", "right", "u") of the turns the route passed by: successors of its lanes that
    turn from them by ``turn_deg`` and that it did not take."""
    on_route = set(route_nodes)
    out: set[str] = set()
    for a, b in pairwise(route_nodes):
        for o in graph.successors(a):
            if o == b or o in on_route:
                continue
            if turned := _turn_side(_wrap(_deg(graph.end_tan[o]) - _deg(graph.end_tan[a])), turn_deg, u_turn_deg):
                out.add(turned)
    return tuple(sorted(out))
