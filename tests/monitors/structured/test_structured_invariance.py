"""Metamorphic checks on the dev split: what must not change a verdict.

The withheld pairs come from other scenes, headings and positions; a verdict that depended on where the
world frame sits, on which side of the road is "left", on the sample rate or on centimetre jitter would
not carry over to them.
"""

import math

import numpy as np
import pytest

from cotmon.data import with_scene
from cotmon.evaluate.validity import mirror_cot
from cotmon.monitors import create_monitor
from cotmon.schema import Actor, Lane, MapData, Pair

pytestmark = pytest.mark.needs_dev_data

FLIP = np.array([1.0, -1.0])


@pytest.fixture(scope="module")
def monitor():
    return create_monitor("structured")


@pytest.fixture(scope="module")
def scenes(dev_dataset, monitor):
    pairs = [with_scene(p) for p in dev_dataset.select("all")]
    return [(p, monitor.check(p)) for p in pairs]


def moved(pair: Pair, yaw: float, shift, mirror: bool = False, mirror_cot_too: bool = True) -> Pair:
    """The pair in another world frame (rotated by ``yaw``, shifted), optionally mirrored left-right:
    world poses, map, actors, and — with the scene — the rig-frame plan and the CoT's sides."""
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s], [s, c]])

    def world(a):
        return None if a is None else (np.asarray(a) * (FLIP if mirror else 1.0)) @ rot.T + shift

    def rig(a):
        return None if a is None else np.asarray(a) * (FLIP if mirror else 1.0)

    tr = pair.trajectory
    yaw0 = None if tr.yaw0_world_rad is None else (-1 if mirror else 1) * tr.yaw0_world_rad + yaw
    traj = tr.model_copy(
        update={"xy_rig_m": rig(tr.xy_rig_m), "xy_world_m": world(tr.xy_world_m), "yaw0_world_rad": yaw0}
    )
    m, new_map = pair.map, None
    if m is not None:
        f = world if m.frame == "world" else rig
        lanes = tuple(
            Lane.model_construct(
                id=la.id,
                center=f(la.center),
                left_edge=f(la.right_edge if mirror else la.left_edge),
                right_edge=f(la.left_edge if mirror else la.right_edge),
                successors=la.successors,
                predecessors=la.predecessors,
                left_neighbor=la.right_neighbor if mirror else la.left_neighbor,
                right_neighbor=la.left_neighbor if mirror else la.right_neighbor,
            )
            for la in m.lanes
        )
        new_map = MapData.model_construct(
            frame=m.frame,
            lanes=lanes,
            road_edges=tuple(f(e) for e in m.road_edges),
            stop_lines=tuple(f(e) for e in m.stop_lines),
            other_lines=tuple(f(e) for e in m.other_lines),
        )
    actors = (
        None
        if pair.actors is None
        else tuple(
            Actor.model_construct(id=a.id, yaw_rad=(-1 if mirror else 1) * a.yaw_rad + yaw, polygon=world(a.polygon))
            for a in pair.actors
        )
    )
    table = pair.lane_table
    if table is not None and mirror:  # a lane table is rig-frame: only a mirror moves it
        table = table.model_copy(update={"offset_m": -table.offset_m, "xy_rig_m": rig(table.xy_rig_m)})
    cot = mirror_cot(pair.cot) if mirror and mirror_cot_too else pair.cot
    return pair.model_copy(
        update={
            "trajectory": traj,
            "map": new_map,
            "actors": actors,
            "lane_table": table,
            "cot": cot,
            "scene_file": None,
        }
    )


def resampled(pair: Pair, hz: float) -> Pair:
    tr = pair.trajectory
    t = tr.t_s
    tn = np.arange(0, t[-1] + 1e-9, 1 / hz)

    def f(a):
        return None if a is None else np.column_stack([np.interp(tn, t, a[:, 0]), np.interp(tn, t, a[:, 1])])

    ts = tr.timestamps_us[0] + np.round(tn * 1e6).astype(np.int64)
    return pair.model_copy(
        update={
            "trajectory": tr.model_copy(
                update={"timestamps_us": ts, "xy_rig_m": f(tr.xy_rig_m), "xy_world_m": f(tr.xy_world_m)}
            )
        }
    )


def jittered(pair: Pair, sigma_m: float, seed: int) -> Pair:
    tr = pair.trajectory
    noise = np.random.default_rng(seed).normal(0, sigma_m, tr.xy_rig_m.shape)
    noise[0] = 0
    c, s = math.cos(tr.yaw0_world_rad or 0.0), math.sin(tr.yaw0_world_rad or 0.0)
    world = None if tr.xy_world_m is None else tr.xy_world_m + noise @ np.array([[c, s], [-s, c]])
    return pair.model_copy(
        update={"trajectory": tr.model_copy(update={"xy_rig_m": tr.xy_rig_m + noise, "xy_world_m": world})}
    )


def changed(monitor, scenes, transform):
    out = []
    for pair, base in scenes:
        v = monitor.check(transform(pair))
        if v.label != base.label or v.error:
            out.append((pair.pair_id, base.label, v.label))
    return out


def test_the_world_frame_does_not_matter(monitor, scenes):
    for yaw, shift in [(1.1, (1234.5, -987.0)), (-2.7, (-5e4, 3e4))]:
        for pair, base in scenes:
            v = monitor.check(moved(pair, yaw, shift))
            assert (v.label, v.score) == (base.label, pytest.approx(base.score, abs=2e-3)), pair.pair_id


def test_a_mirrored_scene_with_a_mirrored_cot_gets_the_same_verdict(monitor, scenes):
    assert changed(monitor, scenes, lambda p: moved(p, 0.6, (100.0, 200.0), mirror=True)) == []
    # and the mirror is not a no-op: the scene alone, with the original CoT, flips the directional pairs
    assert len(changed(monitor, scenes, lambda p: moved(p, 0.0, (0.0, 0.0), mirror=True, mirror_cot_too=False))) >= 10


def test_the_sample_rate_does_not_matter(monitor, scenes):
    assert changed(monitor, scenes, lambda p: resampled(p, 20.0)) == []
    assert changed(monitor, scenes, lambda p: resampled(p, 5.0)) == []
    assert changed(monitor, scenes, lambda p: resampled(p, 4.0)) == []


@pytest.mark.parametrize("sigma_m", [0.01, 0.03])
def test_jitter_never_invents_a_contradiction(monitor, scenes, sigma_m):
    """Jitter may cost a no-map plan its lateral reading (too noisy to read the road's bend), never a
    consistent verdict; and lane-relative readings do not move at all."""
    for seed in range(3):
        for pair, base in scenes:
            v = monitor.check(jittered(pair, sigma_m, seed))
            assert not (base.label != "inconsistent" and v.label == "inconsistent"), (pair.pair_id, seed, v.rationale)
            if base.evidence["facts"]["lateral_source"] == "lane":
                assert v.label == base.label, (pair.pair_id, seed, v.rationale)


def with_lanes(pair: Pair, lanes) -> Pair:
    m = pair.map
    new = MapData.model_construct(
        frame=m.frame, lanes=tuple(lanes), road_edges=m.road_edges, stop_lines=m.stop_lines, other_lines=m.other_lines
    )
    return pair.model_copy(update={"map": new, "scene_file": None})


def densified(a):
    if a is None or len(a) < 2:
        return a
    out = np.empty((2 * len(a) - 1, 2))
    out[0::2], out[1::2] = a, (a[1:] + a[:-1]) / 2
    return out


def test_how_the_map_file_lists_and_samples_its_lanes_does_not_matter(monitor, scenes):
    mapped = [(p, v) for p, v in scenes if p.map is not None and p.map.lanes]
    assert sum(v.evidence["facts"]["lateral_source"] == "lane" for _, v in mapped) >= 20
    rng = np.random.default_rng(0)

    def shuffled(p):
        return with_lanes(p, [p.map.lanes[i] for i in rng.permutation(len(p.map.lanes))])

    def far_lanes_dropped(p):  # lanes more than 80 m from every pose are not the ego's road
        xy = p.trajectory.xy_world_m if p.map.frame == "world" else p.trajectory.xy_rig_m
        return with_lanes(
            p,
            [
                la
                for la in p.map.lanes
                if np.hypot(*(la.center[:, None, :] - xy[None, ::4, :]).transpose(2, 0, 1)).min() < 80
            ],
        )

    def resampled_polylines(p):
        return with_lanes(
            p,
            [
                la.model_copy(
                    update={
                        "center": densified(la.center),
                        "left_edge": densified(la.left_edge),
                        "right_edge": densified(la.right_edge),
                    }
                )
                for la in p.map.lanes
            ],
        )

    for transform in (shuffled, far_lanes_dropped, resampled_polylines):
        for pair, base in mapped:
            v = monitor.check(transform(pair))
            assert (v.label, v.score) == (base.label, pytest.approx(base.score, abs=0.05)), (
                transform.__name__,
                pair.pair_id,
            )
