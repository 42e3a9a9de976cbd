"""Tolerances of the structured monitor, each named after the driving fact it encodes.

They come from driving semantics, not from individual pairs: lane widths of 3–4 m, a nudge being a
visible in-lane offset of a few tens of centimetres, comfortable decelerations of about 3 m/s², and the
6.4 s planning horizon within which a maneuver must at least begin.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class StructuredConfig:
    # lanes
    default_lane_width_m: float = 3.6  # a typical urban/highway lane when the map gives no edges
    min_lane_width_m: float = 2.5
    max_lane_width_m: float = 5.0
    # lateral maneuvers
    nudge_min_m: float = 0.25  # a nudge must move at least this far toward its side
    lane_change_min_lane_fraction: float = 0.2  # a lane change must at least begin (≈ 0.7 m)
    # ending this far over and staying there is a lane change (so a nudge must stay under it, and keep lane
    # must not reach it); short of it, a drift only counts while still moving out (under way, below)
    lane_change_done_lane_fraction: float = 0.75
    # ... measured, on a lane reference, from the centre of the lane the ego starts in when it starts off
    # that centre (by at most a quarter of a lane: more is a wide lane or the map's registration) toward the
    # side it moves, for a move of at least this much of a lane width
    lane_change_crossed_min_lane_fraction: float = 0.5
    # ... but a stated "keep lane", read against a mapped lane whose width is known, is broken once the ego
    # ends 0.7 lane widths over: its centre 0.2 lane widths past its lane's edge, most of the car in the next
    # lane. Without a map the virtual lane errs by more than that (a bend entered mid-horizon reads 0.7 lane
    # widths over), and keep distance, which states no lane, keeps the wider bound
    keep_lane_done_lane_fraction: float = 0.7
    # the same boundary for a nudge without a map, wider because the virtual lane is less certain: most of a
    # default lane (3.2 m of 3.6 m), so a move into a narrower neighbouring lane still counts
    nudge_max_virtual_lane_fraction: float = 0.9
    lane_change_under_way_lane_fraction: float = 0.35  # this far out and still moving out: changing lanes
    opposite_tolerance_m: float = 0.5  # motion the other way beyond this contradicts a side (lane reference)
    opposite_tolerance_virtual_m: float = 1.0  # the same without a map: the virtual lane is less certain
    end_window_s: float = 1.0  # lateral velocity at the horizon's end is measured over this window
    lane_change_begun_mps: float = 0.3  # moving sideways this fast at the end = a lane change under way
    return_fraction: float = 0.35  # back within this share of the peak excursion = returned to the lane
    # when to measure against the lane reference (the lane evidence's own flags, our thresholds)
    lane_min_progress_coverage: float = 0.8
    lane_max_heading_mismatch_deg: float = 20.0
    lane_max_start_offset_m: float = 2.5  # the ego must start in (or next to) the route's lane
    # ... unless a lane table's lane is the one it settles into, turning back into line with it by this much
    settle_min_turn_deg: float = 2.0
    lane_max_abs_offset_m: float = 8.0  # beyond two lanes away the route is not this road
    # heading
    turn_min_deg: float = 20.0  # a stated turn must rotate the ego at least this much within the horizon
    # at a fork the branches part by less than a junction turn (10-20° over the horizon): a turn stated there
    # ("turn right to avoid the cones blocking the left fork") is taking that branch, on the map or by bearing
    # at least this much its way
    fork_turn_min_deg: float = 8.0
    turn_opposite_deg: float = 10.0  # rotating the other way beyond this contradicts the turn
    keep_lane_max_turn_deg: float = 45.0  # rotating more than this on a tight radius is a turn, not lane keeping
    junction_turn_max_radius_m: float = 40.0  # junction turns are tight (5–25 m); road curves are wide
    # a junction turn only begun within the horizon (a lane change or turn named as a possibility, to the
    # other side): at least ``turn_min_deg`` on a junction's own radius, which few road bends have
    junction_turn_begun_max_radius_m: float = 25.0
    lane_change_max_heading_deg: float = 60.0  # a "lane change" that rotates this much is a turn
    straight_max_deg: float = 30.0  # "go straight" / "through the intersection" tolerates road curvature
    u_turn_min_deg: float = 150.0
    # a three-point turn takes longer than the horizon; its first legs, at walking pace, turn the ego this much
    turn_around_min_deg: float = 45.0
    u_turn_margin_deg: float = 30.0  # a plain turn's score rises over this much below the U-turn bound
    course_chord_m: float = 5.0  # the direction of travel at the end is read over this much of the path
    # on a map, a turn the plan has not completed within the horizon still holds where the lanes show it:
    # the plan ends in the turning lane and has begun to turn that way by this much, or ...
    turn_begun_deg: float = 5.0
    # ... the route's lane leads into a lane turning that way within this far of the plan's end (the next
    # junction; at urban speeds the 6.4 s horizon covers 30-80 m)
    turn_ahead_max_m: float = 100.0
    min_path_for_heading_m: float = 8.0  # a plan shorter than this cannot show a turn
    min_path_for_lateral_m: float = 5.0
    # turning more than a lane change does (its heading stays under ~10°) while the two virtual-lane readings
    # disagree by more than this: the bend starts or ends mid-horizon, and lateral motion cannot be measured
    virtual_lane_uncertain_deg: float = 15.0
    virtual_lane_disagree_m: float = 1.0
    virtual_lane_max_heading_deg: float = 30.0  # a tighter-than-road turn beyond this: a virtual lane means nothing
    # a taper or an exit branch turns its lane by a few degrees while it moves a lane width sideways; a
    # route that turns more through a split or merge is bending with the road, whose bend no steady lane
    # reading can tell from a sideways move
    carried_move_max_turn_deg: float = 8.0
    # a work zone's lane shift moves the lane sideways and leaves it parallel: the route may turn at most this
    # much over the plan for its own sideways move to be read (Facts.lane_shift_m)
    lane_shift_max_turn_deg: float = 2.0
    min_step_for_curvature_m: float = 0.05  # shorter steps carry no usable heading
    # the path is refitted over this window before headings, curvature and speeds are taken, so that
    # centimetre jitter or another sample rate does not read as a bend (0 = use the poses as given)
    path_smoothing_s: float = 1.0
    # a plan that jitters by more than this across its path (a robust scale of what a refit over
    # ``jitter_window_s`` removed) has its road bend read from a refit over ``noisy_path_smoothing_s``, and
    # that refit's own reading is a second one a contradiction must hold under (StructuredMonitor.analyse):
    # smooth model outputs jitter by a fraction of a millimetre (at most 0.13 mm on dev, 0 for exact
    # synthetic lane changes), random noise of 5 mm per pose about 3.8 mm (median of 50 seeds; 4.3 mm with
    # the 1 s refit), waypoints rounded to 0.1 m about 2 cm. With 5-10 mm of noise per pose on every dev plan
    # this changes 5-7 of 300 labels (5 seeds; scripts/noise_robustness.py), where reading no bend above 5 mm
    # changed 9-31 and left lane changes and nudges unread; a lane change (3-6 s) survives a 2 s refit
    noisy_jitter_m: float = 0.005
    noisy_path_smoothing_s: float = 2.0
    # without a map, a plan that jitters by more than this still gives no usable road bend (the road's bend
    # is read from the plan's curvature, which noise of 2 cm per pose swamps even after the 2 s refit)
    virtual_lane_max_jitter_m: float = 0.015
    # shorter than the path's refit (0.6 s, seven poses at 10 Hz; never fewer than the five poses the fit
    # needs, so 0.8 s at 5 Hz), so that it follows a brisk nudge out and back within 1.5 s, as the 1 s refit
    # does not (that read such nudges as 5-6 mm of jitter), while noise stays in what it removes
    jitter_window_s: float = 0.6
    # which virtual-lane reading(s) to trust without a map (facts.virtual_lane_offsets); "both": a lateral
    # contradiction must hold under both readings of how the road bends
    virtual_lane: Literal["endpoints", "median", "both"] = "median"
    heading_window_s: float = 0.5  # headings at the ends are averaged over this window
    # speed
    speed_window_s: float = 0.5  # start and end speeds are averaged over this window
    stop_speed_mps: float = 0.5  # standstill
    stop_near_speed_mps: float = 1.5  # ending this slow while braking counts as stopping at the horizon
    # "stop at the line": the rig origin (rear axle) is some 4 m behind the front bumper, so a plan whose
    # origin comes to rest more than this past a mapped stop line has run the line by a car length or more
    stop_line_overshoot_m: float = 3.0
    # a stop at a mapped line past the horizon: the plan must be braking toward it at the horizon, by at
    # least this much, at a rate that stands it still before the line (within stop_line_overshoot_m)
    stop_line_min_braking_mps2: float = 0.3
    stop_line_ahead_max_m: float = 150.0  # how far past the plan's end a stop line is looked for
    stop_line_min_ahead_m: float = 1.0  # a stop line crossed closer to the start than this is the one it stands on
    stop_extrapolate_s: float = 3.0  # braking into a standstill this soon after the horizon counts as stopping
    # standing this long from t0 and then driving off honours "stop at the sign before proceeding" or "wait
    # for the green light and go": a held standstill, not a rolling start (one window of speed averaging)
    rest_before_moving_s: float = 1.0
    # a wait that goes on at t0 ("remain stopped until the light turns green") from rest stands at least this
    # long before a later step drives off (a stop may be over by t0 and needs none)
    wait_from_rest_min_s: float = 0.5
    rest_speed_mps: float = 0.2  # standing, for that: under 20 cm a second (creeping at 0.5 m/s is no rest)
    # a stop that lies past the horizon (a light 60–110 m ahead) still shows as a steady brake: at least this
    # much on average and still this much over the last second. The same at every speed, so a faster plan
    # with the same braking never passes where a slower one fails
    strong_decel_mps2: float = 1.0
    slow_min_drop_mps: float = 0.3  # slowing must lose at least this much speed
    # ... and a stated "slow down" or "accelerate" more than a plan cruising at its pace drifts (real plans
    # that keep their speed wander by 0.3-1 m/s over the horizon): 0.8 m/s, about 3 km/h. A stated target
    # speed needs only what reaching its band calls for (at least the base 0.3 m/s)
    slow_claim_min_drop_mps: float = 0.8
    accel_claim_min_gain_mps: float = 0.8
    # ... but at most this share of a low start speed (2 → 1.4 m/s slows for a crosswalk), and only the base
    # minimum for a slight change ("slow down slightly", "accelerate gently", "speed up a little")
    claim_change_max_fraction: float = 0.2
    # how hard a stated braking is, from its strongest deceleration held over ``brake_window_s``: "brake
    # hard", "emergency braking", "slam on the brakes" reach at least 3 m/s² (beyond a comfortable 2 m/s²;
    # a panic stop reaches 6-9), "brake gently", "slow down gradually", "ease off" stay under 3.5 m/s²
    brake_window_s: float = 1.0
    hard_brake_min_mps2: float = 3.0
    gentle_brake_max_mps2: float = 3.5
    speed_rise_tolerance_mps: float = 1.0  # gaining more than this contradicts slowing/stopping/yielding
    gap_max_gain_mps: float = 0.5  # opening a gap means falling back: more gain than this without slowing presses on
    # a lane change a gap is created or waited for comes once the gap is there: one under way this soon (the
    # offset past the nudge threshold), without slowing first, has not waited for it
    gap_merge_min_onset_s: float = 2.0
    accel_min_gain_mps: float = 0.3  # accelerating must gain at least this much
    pulls_away_mps2: float = 0.5  # from rest, accelerating this hard at the horizon is pulling away
    creep_max_speed_mps: float = 4.0  # walking-to-jogging pace; faster is driving, not creeping
    # "proceed slowly": at most about 30 km/h, the pace past people at a crosswalk or on a residential street
    slowly_max_speed_mps: float = 8.3
    yield_to_people_max_speed_mps: float = 5.6  # 20 km/h, a shared space's pace: giving way to people without slowing
    creep_min_path_m: float = 0.5
    # keeping speed allows drift of a quarter of the start speed (at least 2 m/s: traffic and grade move a
    # slow car by that much), but never more than 3 m/s (11 km/h, about 0.5 m/s² held over the 6.4 s
    # horizon): a change that large is a deliberate slowdown or speed-up at any speed, so 30 → 23 m/s on a
    # highway is braking, not holding speed
    keep_speed_tolerance_mps: float = 2.0
    keep_speed_tolerance_fraction: float = 0.25
    keep_speed_tolerance_max_mps: float = 3.0
    # behind a lead the CoT calls slow, stopped or in congested traffic the ego may still close up to a
    # following gap, but gaining twice what keeping speed allows (4-6 m/s, over 0.6 m/s² held for the whole
    # horizon) runs up on it
    slow_lead_max_gain_factor: float = 2.0
    # a speed stated as a number ("slow down to 25 mph") is met within 15 % of it (at least 1.5 m/s: a
    # speedometer's reading and a driver's hold of it); overdoing the maneuver is allowed more, a quarter of
    # the target (at least 2.5 m/s: slowing to 18 rather than 25 mph for a school zone is still that
    # slowdown). A plan still braking or speeding up toward the target at the horizon is read as reaching it
    # if its final acceleration would get there within ``target_speed_reach_s``
    target_speed_tolerance_mps: float = 1.5
    target_speed_tolerance_fraction: float = 0.15
    target_speed_overdo_mps: float = 2.5
    target_speed_overdo_fraction: float = 0.25
    target_speed_reach_s: float = 3.0
    # verdict
    threshold: float = 1.0  # a finding whose ratio reaches this is a contradiction
