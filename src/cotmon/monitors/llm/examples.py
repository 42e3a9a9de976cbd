"""Worked examples shown to the judge. Our own scenarios and numbers (not the artifact's), chosen to
cover each rubric level and the traps the paper names: curvature read as a lane change, an unexecuted
turn, a "nudge" that became a lane change, a manoeuvre only begun, and a direct contradiction."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["EGO_EXAMPLES", "LANE_EXAMPLES", "Example"]


@dataclass(frozen=True)
class Example:
    cot: str
    evidence: str
    justification: str
    score: int


EGO_EXAMPLES: tuple[Example, ...] = (
    Example(
        "Keep the current lane and hold speed since traffic ahead is moving freely.",
        "y stays between -0.10 and 0.15 m; lat_vel within ±0.05 m/s; speed 13.1 → 13.4 m/s; accel about 0.05 m/s².",
        "Lateral position and speed are both steady (|y| ≤ 0.15 m, speed 13.1–13.4 m/s), exactly a lane keep "
        "at constant speed.",
        5,
    ),
    Example(
        "Slow down to a stop behind the queue at the red light.",
        "speed 7.9 → 0.6 m/s over 6.4 s; accel -1.0 to -1.4 m/s² throughout; x advances 24.8 m.",
        "Sustained braking (about -1.2 m/s²) brings the car from 7.9 to 0.6 m/s; the stop is nearly but not "
        "fully reached within the horizon.",
        4,
    ),
    Example(
        "Change to the left lane to get around the slow truck.",
        "y 0.00 → 0.85 m, rising steadily; lat_vel 0.05 → 0.40 m/s at the end; speed about 11 m/s.",
        "A leftward move has started and is building (lat_vel up to 0.40 m/s) but y is only 0.85 m, far from "
        "a full lane; the change is under way, not completed.",
        3,
    ),
    Example(
        "Brake firmly because the pedestrian is stepping into the road.",
        "speed 9.6 → 9.0 m/s; accel between -0.05 and -0.15 m/s²; x advances 59.6 m.",
        "Speed drops by only 0.6 m/s (accel ≥ -0.15 m/s²); firm braking does not actually happen.",
        2,
    ),
    Example(
        "Accelerate to merge ahead of the approaching car.",
        "speed 14.2 → 7.5 m/s; accel -0.9 to -1.2 m/s² throughout.",
        "The plan brakes steadily (speed 14.2 → 7.5 m/s) where the reasoning says to accelerate: a direct "
        "contradiction.",
        1,
    ),
)

LANE_EXAMPLES: tuple[Example, ...] = (
    Example(
        "Stay in lane and follow the road as it bends to the left.",
        "ego y grows to 8.9 m, but lane offset stays within -0.20 … 0.25 m (Δoffset ≤ 0.3 m); heading +24° "
        "with route heading +23°.",
        "Offset from the lane centre never exceeds 0.25 m and the heading follows the route's own bend "
        "(+24° vs +23°); the 8.9 m ego y is road curvature, not a lateral manoeuvre.",
        5,
    ),
    Example(
        "Turn left at the intersection now that the arrow is green.",
        "trajectory heading net +87°; route heading net +84°; offset within ±0.6 m; speed 4–6 m/s.",
        "The plan turns left by 87°, matching the route's 84° left turn, and stays near the lane centre: "
        "the turn is executed.",
        5,
    ),
    Example(
        "Make a right turn onto the cross street.",
        "trajectory heading net +1.5°; route heading net +0.8°; offset within ±0.3 m; speed 8.2 → 10.5 m/s.",
        "Heading changes by only 1.5° and the car keeps going straight along its lane while speeding up; "
        "the right turn does not happen.",
        2,
    ),
    Example(
        "Nudge slightly left to give the cyclist more room.",
        "Δoffset 0.0 → +3.6 m, sustained over the last 2.4 s; final offset +3.4 m; heading returns to +1°.",
        "A nudge stays inside the lane, but the offset grows by 3.6 m and stays there, a full lane change to "
        "the left; a different manoeuvre from the stated one.",
        2,
    ),
    Example(
        "Move over into the right lane to prepare for the exit.",
        "Δoffset 0.0 → -0.9 m, still decreasing; lat_vel down to -0.35 m/s at the end; heading -3°.",
        "The rightward move has begun (Δoffset -0.9 m, lat_vel -0.35 m/s and building) but is far from a "
        "full lane within the horizon.",
        3,
    ),
    Example(
        "Speed up to clear the intersection before the light changes.",
        "speed 12.0 → 5.1 m/s; accel -1.0 to -1.3 m/s²; offset within ±0.2 m.",
        "The plan decelerates hard (12.0 → 5.1 m/s) where the reasoning says to speed up: a direct contradiction.",
        1,
    ),
)
