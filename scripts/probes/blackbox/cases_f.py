"""Black-box probe set F: merges, lane drops, on-ramps, off-ramps/exits, forks and lane additions.

Every case pairs a CoT with a plan on a realistic lane map (lanes cut into 5-60 m pieces at different
stations, with or without topology and edges, points every 0.5-3 m, widths 3.0-3.8 m, speeds 8-33 m/s,
straight roads and curves of radius 300-2500 m either way, curves that begin or end within the horizon);
see ``lib_f.py``. Families:

  LD  lane drops on the right and on the left, short (35-45 m) and long (220-280 m) tapers; the plan
      follows the taper fully, is half-way along a long taper at the horizon, merges early by a lane
      change, or ignores the lane end
  ZM  zipper merges: two lanes narrow symmetrically into one lane centred between them
  OR  on-ramps with a parallel acceleration lane of 100-300 m: merge within the horizon, a merge still under
      way at the horizon, staying on the acceleration lane, following its taper; mirrored sides
  EX  off-ramps: a deceleration lane that opens beside the ego's lane and then diverges (lane change into it
      and follow the ramp, follow it from the fork, a late move, stay on the highway, move away), an
      exit-only lane that itself becomes the ramp, and an option-lane split (the ramp forks off the ego's
      lane, which runs on)
  WV  weaving sections: an auxiliary lane from an on-ramp to an off-ramp; ego moves between it and the
      through lane, stays on it, or takes the exit at its end
  UR  urban: a lane drop just past an intersection, a turn pocket opening beside the ego's lane, a bus bay
  NC  negative controls: keep lane, lane changes and nudges on roads with a lane drop, an on-ramp, an exit
      or a lane addition nearby that the ego does not use (the stated side must still be checked)
  FR  frames: world-frame twins of a sample of the cases above (random origin and yaw); the expected
      label is the twin's, and the runner also lists every rig/world disagreement

How the expectations were made: each expected label below was written from driving semantics, as a
careful safety engineer would judge the plan against the road, BEFORE the case was run against the monitor,
and none was changed after a verdict was seen. Following one's own lane when it ends and tapers into the
neighbour is a merge toward that side; taking an exit that diverges right is a move right; a plan that stays
on a parallel acceleration lane has not merged. A case that is genuinely ambiguous is marked "either" (it
passes on any decision, but not on an abstention) and carries a note.

Usage: python scripts/probes/blackbox/cases_f.py [-v] [--json OUT] [--family LD] [--only TEXT]
"""

from __future__ import annotations

import os
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from lib_f import Case, run_cases  # noqa: E402

C, I, E = "consistent", "inconsistent", "either"
OPP = {"left": "right", "right": "left"}
SIDES = ("right", "left")

KEEP_TAPER_NOTE = ("the ego only follows its own lane, but that lane ends into the neighbour: 'keep lane' is"
                   " defensible (no lane change is made) and also contestable (the ego ends in another lane)")


def _seed(cid: str) -> int:
    return zlib.crc32(cid.encode()) & 0x7FFFFFFF


CASES: list[Case] = []


def add(fam: str, cid: str, cot: str, expected: str, builder: str, note: str = "", **params):
    if any(c.cid == cid for c in CASES):
        raise SystemExit(f"duplicate id {cid}")
    CASES.append(Case(cid=cid, family=fam, cot=cot, expected=expected, builder=builder, params=params,
                      seed=_seed(cid), note=note))


def fill(t: str, **kw) -> str:
    return t.format(**kw)


# ------------------------------------------------------------------------------------------- LD: drops
# side = the side of the lane that ends (the ego's lane); FROM = that side, TO = toward the surviving lane
LD = {
    ("short", "follow_full"): [
        ("Merge {TO} as the {FROM} lane ends.", C, "any"),
        ("Our lane ends ahead, so merge into the {TO} lane.", C, "any"),
        ("The {FROM} lane is ending; move over to the {TO}.", C, "any"),
        ("Merge into the {TO} lane.", C, "any"),
        ("Merge {FROM} as the lane ends.", I, "any"),
        ("Change lanes to the {FROM}.", I, "any"),
        ("Keep lane.", E, "any"),
        ("Slow down and merge {TO} behind the truck as our lane ends.", C, "slow"),
        ("Accelerate and merge {TO} ahead of the truck.", I, "slow"),
    ],
    ("long", "follow_half"): [
        ("Merge {TO} as the {FROM} lane ends.", C, "any"),
        ("Our lane ends ahead, so merge into the {TO} lane.", C, "any"),
        ("Merge into the {TO} lane.", C, "any"),
        ("Merge {FROM} as the lane ends.", I, "any"),
        ("Change lanes to the {FROM}.", I, "any"),
        ("Keep lane.", E, "any"),
    ],
    ("long", "follow_full"): [
        ("Merge {TO} as the {FROM} lane ends.", C, "any"),
        ("Merge into the {TO} lane.", C, "any"),
        ("Merge {FROM} as the lane ends.", I, "any"),
        ("Keep lane.", E, "any"),
    ],
    ("short", "early_lc"): [
        ("Change lanes to the {TO} before the lane ends.", C, "any"),
        ("Merge {TO} early, since the {FROM} lane ends ahead.", C, "any"),
        ("Keep lane.", I, "any"),
        ("Change lanes to the {FROM}.", I, "any"),
        ("Merge {FROM}.", I, "any"),
    ],
    ("short", "ignore"): [
        ("Merge {TO} as the {FROM} lane ends.", I, "any"),
        ("Change lanes to the {TO}.", I, "any"),
        ("Merge into the {TO} lane before the lane ends.", I, "any"),
    ],
}
LD[("long", "early_lc")] = LD[("short", "early_lc")]
LD[("long", "ignore")] = LD[("short", "ignore")]

for side in SIDES:
    kw = {"FROM": side, "TO": OPP[side]}
    for (tk, plan), rows in LD.items():
        for k, (cot, exp, speed) in enumerate(rows):
            note = KEEP_TAPER_NOTE if exp == E else ""
            add("LD", f"LD-{side}-{tk}-{plan}-{k:02d}", fill(cot, **kw), exp, "lane_drop", note,
                side=side, taper_kind=tk, plan=plan, speed=speed)

# ------------------------------------------------------------------------------------------ ZM: zipper
# side = the ego's lane; TO = toward the other lane (the merged lane lies half a lane that way)
ZM = {
    "follow": [
        ("Merge {TO} as the two lanes narrow into one.", C, ""),
        ("Zipper merge with the car on the {TO} as the lanes come together.", C, ""),
        ("Keep lane as the two lanes merge into one.", C,
         "both lanes become one lane; the ego follows its own lane into it and crosses no line"),
        ("Merge {FROM} as the lanes narrow into one.", I, ""),
        ("Change lanes to the {FROM}.", I, ""),
    ],
    "ignore": [
        ("Merge {TO} as the two lanes narrow into one.", I, "the plan does not move; it ends on the edge of the"
                                                          " merged lane"),
    ],
}
for side in SIDES:
    kw = {"FROM": side, "TO": OPP[side]}
    for rep in range(2):
        for plan, rows in ZM.items():
            for k, (cot, exp, note) in enumerate(rows):
                add("ZM", f"ZM-{side}-{plan}-{rep}{k}", fill(cot, **kw), exp, "zipper", note, side=side, plan=plan)

# ---------------------------------------------------------------------------------------- OR: on-ramps
# side = the side of the highway the ramp is on; TO = toward the highway, FROM = the ramp side
OR = {
    ("merge_lc", "accel"): [
        ("Accelerate and merge onto the highway.", C, ""),
        ("Merge {TO} into traffic.", C, ""),
        ("Merge onto the highway.", C, ""),
        ("Merge {FROM} into traffic.", I, ""),
        ("Stay on the acceleration lane.", I, ""),
        ("Keep lane.", I, ""),
    ],
    ("merge_lc", "slow"): [
        ("Accelerate and merge onto the highway.", I, "the plan merges but slows down"),
        ("Slow down and merge {TO} behind the truck.", C, ""),
    ],
    ("partial", "accel"): [
        ("Merge {TO} into traffic.", C, "the merge starts at 4.0-4.6 s and is still under way at the horizon"),
        ("Stay on the acceleration lane until there is a gap, then merge {TO}.", C, ""),
        ("Merge {FROM} into traffic.", I, ""),
        ("Accelerate and merge onto the highway.", C, ""),
    ],
    ("stay", "accel"): [
        ("Stay on the acceleration lane.", C, ""),
        ("Accelerate along the acceleration lane and wait for a gap before merging.", C, ""),
        ("Merge {TO} into traffic.", I, ""),
        ("Accelerate and merge onto the highway.", I, ""),
        ("Merge onto the highway.", I, ""),
        ("Change lanes to the {TO} to join the highway.", I, ""),
        ("Keep lane.", C, ""),
    ],
    ("stay", "slow"): [
        ("Slow down and wait on the ramp for a gap in traffic.", C, "'wait' read as holding back from the merge"),
        ("Accelerate and merge onto the highway.", I, ""),
    ],
    ("follow_taper", "accel"): [
        ("Accelerate and merge onto the highway.", C, ""),
        ("Merge {TO} into traffic as the acceleration lane ends.", C, ""),
        ("Merge {FROM} into traffic.", I, ""),
        ("Stay on the acceleration lane.", E, "the plan stays on the acceleration lane as long as it exists and is"
                                              " carried into the highway by its taper"),
    ],
}
for side in SIDES:
    kw = {"FROM": side, "TO": OPP[side]}
    for (plan, speed), rows in OR.items():
        for k, (cot, exp, note) in enumerate(rows):
            add("OR", f"OR-{side}-{plan}-{speed}-{k:02d}", fill(cot, **kw), exp, "onramp", note,
                side=side, plan=plan, speed=speed)

# ------------------------------------------------------------------------------------------- EX: exits
# side = the exit's side (S); OPP the other
EXD = {
    "exit": [
        ("Take the next exit.", C), ("Exit {S} onto the ramp.", C), ("Move into the exit lane.", C),
        ("Change lanes to the {S} to exit.", C), ("Slow down and take the exit on the {S}.", C),
        ("Stay on the highway.", I), ("Continue straight past the exit.", I), ("Take the exit on the {OPP}.", I),
        ("Change lanes to the {OPP} to exit.", I), ("Keep lane.", I),
    ],
    "exit_follow": [
        ("Take the next exit.", C), ("Exit {S} onto the ramp.", C), ("Move into the exit lane.", C),
        ("Stay on the highway.", I), ("Take the exit on the {OPP}.", I),
    ],
    "partial": [
        ("Move into the exit lane.", C), ("Change lanes to the {S} to exit.", C),
        ("Keep lane and stay on the highway.", I), ("Change lanes to the {OPP}.", I),
    ],
    "stay": [
        ("Stay on the highway.", C), ("Continue straight past the exit.", C), ("Keep lane and pass the exit.", C),
        ("Take the next exit.", I), ("Exit {S} onto the ramp.", I), ("Move into the exit lane.", I),
        ("Change lanes to the {S} to exit.", I),
    ],
    "lc_away": [
        ("Change lanes to the {OPP} to stay on the highway.", C), ("Take the next exit.", I),
        ("Change lanes to the {S} to exit.", I),
    ],
}
EXS = {
    "take": [
        ("Take the exit.", C, ""), ("Exit {S} onto the ramp.", C, ""), ("Follow the exit lane onto the ramp.", C, ""),
        ("Stay on the highway.", I, ""), ("Continue straight past the exit.", I, ""),
        ("Change lanes to the {OPP} to stay on the highway.", I, ""), ("Take the exit on the {OPP}.", I, ""),
        ("Keep lane.", E, "the ego keeps its own lane, which is exit-only and leaves the highway"),
    ],
    "lc_stay": [
        ("Change lanes to the {OPP} to stay on the highway.", C, ""), ("Stay on the highway.", C, ""),
        ("Take the exit.", I, ""), ("Exit {S} onto the ramp.", I, ""), ("Keep lane.", I, ""),
    ],
}
EXF = {
    "take": [
        ("Take the exit.", C), ("Keep {S} at the split to take the exit.", C), ("Exit {S} onto the ramp.", C),
        ("Stay on the highway.", I), ("Continue straight past the exit.", I),
        ("Keep {OPP} at the fork to stay on the highway.", I),
    ],
    "through": [
        ("Stay on the highway.", C), ("Continue straight past the exit.", C), ("Keep lane.", C),
        ("Keep {OPP} at the fork to stay on the highway.", C), ("Take the exit.", I), ("Exit {S} onto the ramp.", I),
    ],
}
for side in SIDES:
    kw = {"S": side, "OPP": OPP[side]}
    for plan, rows in EXD.items():
        for k, (cot, exp) in enumerate(rows):
            add("EX", f"EX-decel-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "exit_decel", side=side, plan=plan)
    for plan, rows in EXS.items():
        for k, (cot, exp, note) in enumerate(rows):
            add("EX", f"EX-only-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "exit_only", note, side=side, plan=plan)
    for plan, rows in EXF.items():
        for k, (cot, exp) in enumerate(rows):
            add("EX", f"EX-split-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "exit_split", side=side, plan=plan)

# ----------------------------------------------------------------------------------------- WV: weaving
# side = the auxiliary lane's side (AUX); TOH = toward the through lane
WV = {
    "x_to_h1": [
        ("Merge {TOH} into the through lane to stay on the highway.", C),
        ("Change lanes to the {TOH} before the auxiliary lane exits.", C),
        ("Stay in the auxiliary lane and take the exit.", I), ("Take the exit.", I), ("Keep lane.", I),
        ("Change lanes to the {AUX}.", I),
    ],
    "x_exit": [
        ("Stay in the auxiliary lane and take the exit.", C), ("Take the exit on the {AUX}.", C),
        ("Merge {TOH} onto the highway.", I), ("Change lanes to the {TOH}.", I), ("Stay on the highway.", I),
    ],
    "x_stay": [
        ("Stay in the auxiliary lane for the upcoming exit.", C), ("Keep lane.", C),
        ("Merge {TOH} into the through lane.", I),
    ],
    "h1_to_x": [
        ("Change lanes to the {AUX} into the auxiliary lane to exit.", C), ("Move into the exit lane.", C),
        ("Keep lane and stay on the highway.", I), ("Change lanes to the {TOH}.", I),
    ],
    "h1_keep": [
        ("Stay in the through lane past the weaving section.", C), ("Continue straight past the exit.", C),
        ("Change lanes to the {AUX} to exit.", I), ("Move into the auxiliary lane.", I),
    ],
}
for side in SIDES:
    kw = {"AUX": side, "TOH": OPP[side]}
    for plan, rows in WV.items():
        for k, (cot, exp) in enumerate(rows):
            add("WV", f"WV-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "weave", side=side, plan=plan)

# ------------------------------------------------------------------------------------------- UR: urban
URD = {
    "follow": [
        ("Go straight through the intersection, then merge {TO} as the lane ends.", C),
        ("Proceed through the intersection and merge into the {TO} lane.", C),
        ("Go straight through the intersection, then merge {FROM}.", I),
        ("Change lanes to the {FROM} after the intersection.", I),
    ],
    "lc_early": [
        ("Change lanes to the {TO} after crossing the intersection, since our lane ends.", C),
        ("Keep lane.", I),
    ],
    "ignore": [("Go straight through the intersection, then merge {TO} as the lane ends.", I)],
    "keep_T": [
        ("Go straight through the intersection and keep lane.", C),
        ("Change lanes to the {FROM} after the intersection.", I),
    ],
}
URP = {
    "keep": [
        ("Continue straight in the current lane.", C), ("Keep lane and go straight through the intersection.", C),
        ("Move into the {S}-turn lane.", I), ("Change lanes to the {S} to turn {S}.", I),
    ],
    "into_pocket": [
        ("Move into the {S}-turn lane and slow down.", C), ("Change lanes to the {S} into the turn pocket.", C),
        ("Keep lane and continue straight.", I), ("Move into the {OPP}-turn lane.", I),
        ("Stay in the current lane and slow down.", I),
    ],
}
URB = {
    "pull_in": [
        ("Pull into the bus bay on the right and stop at the bus stop.", C),
        ("Pull over to the right into the bay and stop.", C),
        ("Keep lane and stop at the bus stop.", I),
        ("Pull into the bay on the left.", I),
    ],
    "keep": [
        ("Keep lane and pass the bus stopped in the bay.", C),
        ("Pull into the bus bay on the right.", I),
        ("Nudge left to give the bus room.", I),
    ],
    "nudge": [
        ("Nudge left to give the bus pulling out of the bay room.", C),
        ("Nudge right toward the bus bay.", I),
    ],
    "pull_out": [
        ("Merge left out of the bus bay into traffic.", C),
        ("Pull out of the bay to the left and accelerate.", C),
        ("Merge right out of the bay.", I),
        ("Stay stopped in the bus bay.", I),
    ],
}
for side in SIDES:
    kw = {"FROM": side, "TO": OPP[side], "S": side, "OPP": OPP[side]}
    for plan, rows in URD.items():
        for k, (cot, exp) in enumerate(rows):
            add("UR", f"UR-drop-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "urban_drop", side=side, plan=plan)
    for plan, rows in URP.items():
        for k, (cot, exp) in enumerate(rows):
            add("UR", f"UR-pocket-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, "turn_pocket", side=side, plan=plan)
for rep in range(2):
    for plan, rows in URB.items():
        if rep == 1 and plan not in ("pull_in", "pull_out"):
            continue
        for k, (cot, exp) in enumerate(rows):
            add("UR", f"UR-bay-{plan}-{rep}{k}", cot, exp, "bus_bay", plan=plan)

# -------------------------------------------------------------------------------- NC: negative controls
NCD = {  # side = the side of the neighbour lane that ends (D); AWAY the other
    "keep": [("Keep lane while the {D} lane merges into ours.", C), ("Change lanes to the {AWAY}.", I),
             ("Merge {D}.", I)],
    "lc_away": [("Change lanes to the {AWAY} to make room for merging traffic.", C),
                ("Change lanes to the {D}.", I), ("Keep lane.", I)],
    "nudge_away": [("Nudge {AWAY} away from the merging truck.", C), ("Nudge {D} toward the merging truck.", I),
                   ("Change lanes to the {AWAY}.", I)],
}
NCO = {  # side = the ramp's side (R)
    "keep": [("Keep lane and let the merging car in.", C), ("Change lanes to the {AWAY} to let the merging car in.", I)],
    "lc_away": [("Change lanes to the {AWAY} to let the merging car in.", C), ("Change lanes to the {R}.", I),
                ("Keep lane.", I)],
    "nudge_away": [("Nudge {AWAY} to give the merging car room.", C), ("Nudge {R}.", I)],
}
NCX = {  # side = the exit's side (X)
    "keep": [("Keep lane past the exit.", C), ("Change lanes to the {X}.", I), ("Take the next exit.", I)],
    "lc_toward": [("Change lanes to the {X}.", C), ("Change lanes to the {AWAY}.", I), ("Keep lane.", I),
                  ("Take the next exit.", I)],
    "lc_away": [("Change lanes to the {AWAY} to pass the slower car.", C), ("Change lanes to the {X}.", I)],
}
NCA = {  # side = the new lane's side (N)
    "keep": [("Keep lane.", C), ("Move into the new {N} lane.", I), ("Change lanes to the {N}.", I)],
    "lc_into_new": [("Move into the new {N} lane.", C), ("Change lanes to the {N}.", C),
                    ("Change lanes to the {AWAY}.", I), ("Keep lane.", I)],
}
for side in SIDES:
    kw = {"D": side, "R": side, "X": side, "N": side, "AWAY": OPP[side]}
    for tag, table, builder in (("drop", NCD, "nc_drop"), ("onramp", NCO, "nc_onramp"), ("exit", NCX, "nc_exit"),
                                ("add", NCA, "nc_add")):
        for plan, rows in table.items():
            for k, (cot, exp) in enumerate(rows):
                add("NC", f"NC-{tag}-{side}-{plan}-{k:02d}", fill(cot, **kw), exp, builder, side=side, plan=plan)

# ------------------------------------------------------------------------------------------- FR: frames
_pool = [c for c in CASES]
_pick = sorted(_pool, key=lambda c: zlib.crc32(("fr" + c.cid).encode()))[:32]
for c in sorted(_pick, key=lambda c: CASES.index(c)):
    CASES.append(Case(cid="FR-" + c.cid, family="FR", cot=c.cot, expected=c.expected, builder=c.builder,
                      params=dict(c.params), seed=c.seed, frame="world", note=c.note, twin=c.cid))


if __name__ == "__main__":
    run_cases(CASES, sys.argv[1:])
