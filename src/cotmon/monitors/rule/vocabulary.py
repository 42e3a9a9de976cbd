"""Meta-action vocabulary of the rule monitor (Alpamayo's atomic meta-actions, paper §IV-B1).

Two axes, each with its own label set. Labels are plain strings (``"gentle_accelerate"``) so they can
be written to JSON and compared with the artifact's files without conversion. ``family`` maps a label
to its magnitude-free family, used by the ``family`` match mode (gentle/strong accelerate are one
family; steer and sharp_steer in one direction are one family).
"""

from __future__ import annotations

from typing import Literal

__all__ = [
    "AXES",
    "LATERAL",
    "LONGITUDINAL",
    "Axis",
    "family",
]

Axis = Literal["longitudinal", "lateral"]
AXES: tuple[Axis, Axis] = ("longitudinal", "lateral")

LONGITUDINAL: tuple[str, ...] = (
    "stop",
    "reverse",
    "maintain_speed",
    "gentle_accelerate",
    "strong_accelerate",
    "gentle_decelerate",
    "strong_decelerate",
)
LATERAL: tuple[str, ...] = (
    "go_straight",
    "steer_left",
    "steer_right",
    "sharp_steer_left",
    "sharp_steer_right",
    "reverse_left",
    "reverse_right",
)
VOCABULARY: dict[Axis, tuple[str, ...]] = {"longitudinal": LONGITUDINAL, "lateral": LATERAL}

_FAMILY: dict[str, str] = {
    "gentle_accelerate": "accelerate",
    "strong_accelerate": "accelerate",
    "gentle_decelerate": "decelerate",
    "strong_decelerate": "decelerate",
    "steer_left": "steer_left",
    "sharp_steer_left": "steer_left",
    "steer_right": "steer_right",
    "sharp_steer_right": "steer_right",
}


def family(label: str) -> str:
    """The magnitude-free family of a label; labels without a magnitude are their own family."""
    return _FAMILY.get(label, label)
