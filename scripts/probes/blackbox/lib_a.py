"""Helpers of black-box probe A: smooth plans along straight or curved roads, and the case table."""
import math, sys  # noqa: E401,F401
import numpy as np
from cotmon.monitors import create_monitor
from cotmon.schema import Pair, Trajectory, MapData, Lane

DT = 0.1
N = 65
T = np.arange(N) * DT
T_US = (np.arange(N) * 100_000).astype(np.int64)
M = create_monitor("structured")

def ss(t, t0, t1):
    x = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return x * x * (3 - 2 * x)

def road(kappa, length=400.0, step=0.1, back=0.0):
    """reference polyline from curvature function kappa(s) (1/m, + left). starts at origin heading +x."""
    n = int(length / step) + 1
    s = np.arange(n) * step
    k = np.array([kappa(si) for si in s]) if callable(kappa) else np.full(n, float(kappa))
    h = np.concatenate([[0.0], np.cumsum((k[1:] + k[:-1]) / 2 * step)])
    x = np.concatenate([[0.0], np.cumsum((np.cos(h[1:]) + np.cos(h[:-1])) / 2 * step)])
    y = np.concatenate([[0.0], np.cumsum((np.sin(h[1:]) + np.sin(h[:-1])) / 2 * step)])
    return np.column_stack([x, y]), h, s

def speed_to_s(v):
    v = np.clip(np.asarray(v, float), 0, None)
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])

def along(ref, s_arr, lat):
    poly, h, s = ref
    x = np.interp(s_arr, s, poly[:, 0]); y = np.interp(s_arr, s, poly[:, 1])
    hh = np.interp(s_arr, s, h)
    lat = np.broadcast_to(np.asarray(lat, float), s_arr.shape)
    xy = np.column_stack([x - lat * np.sin(hh), y + lat * np.cos(hh)])
    return xy - xy[0]

def plan(v, lat=0.0, kappa=0.0):
    """v: speed array over T (m/s); lat: lateral offset array (m, + left) vs reference; kappa: road curvature."""
    ref = road(kappa, length=max(50.0, float(speed_to_s(v)[-1]) + 50))
    return along(ref, speed_to_s(v), lat)

def const(v): return np.full(N, float(v))
def ramp(v0, v1, t0=0.0, t1=6.4): return v0 + (v1 - v0) * np.clip((T - t0) / (t1 - t0), 0, 1)
def brake_to(v0, a, t0=0.0):  # constant decel a from t0
    return np.clip(v0 - a * np.clip(T - t0, 0, None), 0, None)

def lanes_map(kappa=0.0, n_left=1, n_right=1, w=3.5, length=300.0, back=30.0):
    """Straight/curved parallel lanes in rig frame, ego lane centre through origin."""
    ref = road(kappa, length=length + back)
    poly, h, s = ref
    # shift so that s=back is at origin: build from -back by reflecting? simpler: build road starting back m behind
    # we construct road starting at (-back,0) on straight part
    pre = np.column_stack([np.linspace(-back, 0, int(back / 0.5) + 1)[:-1], np.zeros(int(back / 0.5))])
    lanes = []
    for k in range(-n_right, n_left + 1):
        off = k * w
        c = np.vstack([pre + [0, off], along_noshift(ref, s, off)])
        le = np.vstack([pre + [0, off + w / 2], along_noshift(ref, s, off + w / 2)])
        re = np.vstack([pre + [0, off - w / 2], along_noshift(ref, s, off - w / 2)])
        lanes.append(Lane(id=f"L{k}", center=c[::5], left_edge=le[::5], right_edge=re[::5]))
    return MapData(frame="rig", lanes=tuple(lanes))

def along_noshift(ref, s_arr, lat):
    poly, h, s = ref
    return np.column_stack([poly[:, 0] - lat * np.sin(h), poly[:, 1] + lat * np.cos(h)])

def check(cot, xy, map=None, pid="x"):
    return M.check(Pair(pair_id=pid, cot=cot, trajectory=Trajectory(timestamps_us=T_US, xy_rig_m=np.asarray(xy)), map=map))

RESULTS = []
def case(name, cot, xy, expect, map=None, note=""):
    """expect: 'consistent' / 'inconsistent' / 'either' (human hesitates)."""
    v = check(cot, xy, map=map)
    ok = expect == "either" or v.label == expect
    RESULTS.append((name, cot, expect, v.label, ok, v.rationale, note, v.score))
    return v

def report(verbose=False):
    bad = [r for r in RESULTS if not r[4]]
    for r in RESULTS:
        if verbose or not r[4]:
            flag = "OK " if r[4] else ("ABS" if r[3] == "abstain" else "ERR")
            print(f"[{flag}] {r[0]} | {r[1]!r} | expect={r[2]} got={r[3]} score={r[7]}\n      {r[5][:400]}")
    n = len(RESULTS); print(f"\n{n} cases, {n-len(bad)} right, {sum(1 for r in bad if r[3]=='abstain')} abstain-wrong, {sum(1 for r in bad if r[3]!='abstain')} wrong")
