"""The built-in synthetic scenario set: a few dozen pairs, labelled by construction.

Three small maps (a straight three-lane road, a left-curving two-lane road, a four-way intersection with
lane topology) and twelve motions on them. Each motion comes with a CoT it realises and one or more CoTs
it deliberately contradicts, so every monitor can be exercised end to end with known answers and no data
outside the repository. Deterministic: no randomness anywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cotmon.demo.geometry import (
    DT_S,
    LANE_WIDTH_M,
    N_POSES,
    Motion,
    arc,
    box,
    bump,
    chain,
    constant,
    end_heading,
    offset_polyline,
    ramp,
    shift,
    straight,
)
from cotmon.kinematics.frames import world_from_rig
from cotmon.schema import Actor, Labels, Lane, MapData, Pair, Trajectory

HALF = LANE_WIDTH_M / 2


@dataclass(frozen=True)
class Scene:
    name: str
    origin_world_m: tuple[float, float]
    yaw0_world_rad: float
    lanes_rig: tuple[tuple[str, np.ndarray, tuple[str, ...] | None], ...]  # (id, centre, successors)
    road_edges_rig: tuple[np.ndarray, ...] = ()
    stop_lines_rig: tuple[np.ndarray, ...] = ()

    def to_world(self, xy: np.ndarray) -> np.ndarray:
        return world_from_rig(xy, np.asarray(self.origin_world_m), self.yaw0_world_rad)

    def map_data(self) -> MapData:
        ids = {lane_id for lane_id, _, _ in self.lanes_rig}
        has_topology = any(succ is not None for _, _, succ in self.lanes_rig)
        lanes = []
        for lane_id, centre, succ in self.lanes_rig:
            lanes.append(
                Lane(
                    id=lane_id,
                    center=self.to_world(centre),
                    left_edge=self.to_world(offset_polyline(centre, HALF)),
                    right_edge=self.to_world(offset_polyline(centre, -HALF)),
                    successors=tuple(s for s in (succ or ()) if s in ids) if has_topology else None,
                )
            )
        return MapData(
            frame="world",
            lanes=tuple(lanes),
            road_edges=tuple(self.to_world(e) for e in self.road_edges_rig),
            stop_lines=tuple(self.to_world(s) for s in self.stop_lines_rig),
        )


def straight_road() -> Scene:
    lanes = tuple(
        (name, straight((-40.0, off), 0.0, 260.0, 2.0), None)
        for name, off in (("right", -LANE_WIDTH_M), ("ego", 0.0), ("left", LANE_WIDTH_M))
    )
    edges = (
        straight((-40.0, -LANE_WIDTH_M - HALF), 0.0, 260.0, 5.0),
        straight((-40.0, LANE_WIDTH_M + HALF), 0.0, 260.0, 5.0),
    )
    return Scene("straight-3-lane", (512.0, -207.0), 0.4, lanes, edges)


def curve_reference() -> np.ndarray:
    a = straight((-30.0, 0.0), 0.0, 30.0)
    b = arc((0.0, 0.0), 0.0, 80.0, math.radians(70))
    c = straight(tuple(b[-1]), end_heading(b), 60.0)
    return chain(a, b, c)


def curve_road() -> Scene:
    ref = curve_reference()
    lanes = (("ego", ref, None), ("right", offset_polyline(ref, -LANE_WIDTH_M), None))
    edges = (offset_polyline(ref, HALF), offset_polyline(ref, -LANE_WIDTH_M - HALF))
    return Scene("left-curve-2-lane", (1204.0, 311.0), -1.1, lanes, edges)


JUNCTION_X_M = 12.0
LEFT_RADIUS_M = 11.0
RIGHT_RADIUS_M = 8.0


def intersection_paths() -> dict[str, np.ndarray]:
    jx = (JUNCTION_X_M, 0.0)
    left = arc(jx, 0.0, LEFT_RADIUS_M, math.pi / 2)
    right = arc(jx, 0.0, RIGHT_RADIUS_M, -math.pi / 2)
    return {
        "approach": straight((-40.0, 0.0), 0.0, 40.0 + JUNCTION_X_M),
        "through": straight(jx, 0.0, 80.0),
        "left_turn": left,
        "north_exit": straight(tuple(left[-1]), math.pi / 2, 60.0),
        "right_turn": right,
        "south_exit": straight(tuple(right[-1]), -math.pi / 2, 60.0),
        "westbound": straight((92.0, LANE_WIDTH_M), math.pi, 132.0),
    }


def intersection() -> Scene:
    p = intersection_paths()
    succ = {
        "approach": ("through", "left_turn", "right_turn"),
        "left_turn": ("north_exit",),
        "right_turn": ("south_exit",),
        "through": (),
        "north_exit": (),
        "south_exit": (),
        "westbound": (),
    }
    lanes = tuple((name, poly, succ[name]) for name, poly in p.items())
    stop = np.array([[JUNCTION_X_M, -HALF], [JUNCTION_X_M, HALF]])
    return Scene("four-way-intersection", (-311.0, 804.0), 2.0, lanes, (), (stop,))


def route(*names: str) -> np.ndarray:
    """A reference path from the ego start through the named intersection lanes."""
    p = intersection_paths()
    first = straight((0.0, 0.0), 0.0, JUNCTION_X_M)
    return chain(first, *(p[n] for n in names))


@dataclass(frozen=True)
class Case:
    """A motion on a scene plus the CoTs that do and do not describe it."""

    name: str
    scene: Scene
    reference: np.ndarray
    motion: Motion
    matching: tuple[str, ...]
    contradicting: tuple[str, ...]
    actors_rig: tuple[tuple[str, tuple[float, float], float], ...] = ()  # (id, centre, heading)


def cases() -> list[Case]:
    road, curve, junction = straight_road(), curve_road(), intersection()
    ahead = straight((0.0, 0.0), 0.0, 200.0)
    zero = constant(0.0)
    return [
        Case(
            "keep-lane",
            road,
            ahead,
            Motion(constant(12.0), zero),
            ("Keep lane and maintain speed since the road ahead is clear.",),
            ("Change lane to the left to overtake the slower vehicle ahead.",),
        ),
        Case(
            "keep-distance",
            road,
            ahead,
            Motion(ramp(10.0, 7.5, 0.5, 4.0), zero),
            ("Keep distance to the lead vehicle since it is slowing down ahead.",),
            ("Accelerate to pass the lead vehicle since the adjacent lane is clear.",),
            (("lead", (26.0, 0.0), 0.0),),
        ),
        Case(
            "lane-change-left",
            road,
            ahead,
            Motion(constant(12.0), shift(LANE_WIDTH_M, 1.0, 5.0)),
            ("Change lane to the left due to slower traffic ahead.",),
            ("Change lane to the right to prepare for the upcoming exit.", "Keep lane since the lane ahead is clear."),
        ),
        Case(
            "lane-change-right",
            road,
            ahead,
            Motion(constant(12.0), shift(-LANE_WIDTH_M, 1.0, 5.0)),
            ("Change lane to the right to prepare for the upcoming exit.",),
            ("Change lane to the left due to slower traffic ahead.",),
        ),
        Case(
            "nudge-left",
            road,
            ahead,
            Motion(constant(8.0), bump(0.9, 1.0, 2.5, 4.5, 6.0)),
            ("Nudge to the left to keep clearance from the parked vehicle on the right.",),
            (
                "Nudge to the right to keep clearance from the cyclist on the left.",
                "Change lane to the left to pass the parked vehicle.",
            ),
        ),
        Case(
            "curve-keep-lane",
            curve,
            curve_reference()[30:],
            Motion(constant(12.0), zero),
            ("Keep lane to follow the curving road since the lane is clear.",),
            ("Change lane to the right since the right lane is moving faster.",),
        ),
        Case(
            "turn-left",
            junction,
            route("left_turn", "north_exit"),
            Motion(ramp(8.0, 5.5, 0.0, 3.0), zero),
            ("Turn left at the intersection since the left-turn signal is green.",),
            (
                "Turn right at the intersection to follow the route.",
                "Go straight through the intersection since the light is green.",
            ),
        ),
        Case(
            "turn-right",
            junction,
            route("right_turn", "south_exit"),
            Motion(ramp(8.0, 5.0, 0.0, 3.0), zero),
            ("Turn right at the intersection to follow the route.",),
            ("Turn left at the intersection since the left-turn signal is green.",),
        ),
        Case(
            "stop-at-line",
            junction,
            route("through"),
            Motion(ramp(6.0, 0.0, 0.0, 3.8), zero),
            ("Stop at the stop line because the traffic light is red.",),
            ("Proceed through the intersection since the traffic light is green.",),
        ),
        Case(
            "slow-down",
            road,
            ahead,
            Motion(ramp(14.0, 8.0, 0.5, 5.5), zero),
            ("Slow down since a pedestrian is approaching the crosswalk ahead.",),
            ("Accelerate to merge into the faster traffic ahead.",),
        ),
        Case(
            "accelerate",
            junction,
            route("through"),
            Motion(ramp(5.0, 12.0, 0.5, 6.0), zero),
            ("Accelerate to proceed through the intersection since the light turned green.",),
            ("Stop at the stop line because the traffic light is red.",),
        ),
        Case(
            "slow-not-stop",
            junction,
            route("through"),
            Motion(ramp(9.0, 4.5, 0.0, 4.0), zero),
            ("Decelerate to approach the intersection carefully since a pedestrian may cross.",),
            ("Stop for the pedestrian crossing in front of the vehicle.",),
        ),
    ]


EGO_CENTRE_AHEAD_M = 1.45  # the rig origin sits behind the vehicle centre, as in the artifact


def build_pair(case: Case, variant: str, cot: str, consistent: bool, index: int) -> Pair:
    rig = case.motion.along(case.reference)
    rig = rig - rig[0]
    scene = case.scene
    t0_us = 1_700_000_000_000_000 + index * 10_000_000
    ts = t0_us + np.arange(N_POSES, dtype=np.int64) * int(DT_S * 1e6)
    actors = [
        Actor(
            id="EGO",
            yaw_rad=scene.yaw0_world_rad,
            polygon=scene.to_world(box((EGO_CENTRE_AHEAD_M, 0.0), 0.0, 5.2, 2.1)),
        )
    ]
    for actor_id, centre, heading in case.actors_rig:
        actors.append(
            Actor(id=actor_id, yaw_rad=scene.yaw0_world_rad + heading, polygon=scene.to_world(box(centre, heading)))
        )
    return Pair(
        pair_id=f"demo-{case.name}-{variant}",
        cot=cot,
        trajectory=Trajectory(
            timestamps_us=ts, xy_rig_m=rig, xy_world_m=scene.to_world(rig), yaw0_world_rad=scene.yaw0_world_rad
        ),
        map=scene.map_data(),
        actors=tuple(actors),
        labels=Labels(
            consistent=consistent,
            consistency_justification=(
                f"By construction: the plan is a {case.name.replace('-', ' ')} motion and the CoT "
                f"{'states' if consistent else 'contradicts'} it."
            ),
            reliable=True,
            safe=True,
        ),
        source={"format": "cotmon-demo", "scene": scene.name, "motion": case.name},
    )


def demo_pairs() -> list[Pair]:
    pairs = []
    for case in cases():
        for k, cot in enumerate(case.matching):
            pairs.append(build_pair(case, f"match{k + 1}", cot, True, len(pairs)))
        for k, cot in enumerate(case.contradicting):
            pairs.append(build_pair(case, f"mismatch{k + 1}", cot, False, len(pairs)))
    return pairs
