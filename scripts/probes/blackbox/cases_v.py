"""Black-box review V: the LONG chain-of-thought style of Alpamayo 1.5, checked against the `structured` monitor.

READING RULES (kept): only src/cotmon/schema.py, the README sections "## Data formats" and "## Library use",
and /tmp/s13/dev_cots.txt (60 dev CoTs) were read. Nothing else under src/, tests/, scripts/ or ../shared was
opened (in particular none of the other reviews in scripts/probes/blackbox/). The monitor is used only as
``create_monitor("structured").check(pair)`` on ``cotmon.schema.Pair`` objects.

SNAPSHOT: commit af71d11 of /work/main, exported with
``git -C /work/main archive HEAD src | tar -x -C /tmp/v_snap``; run as
``PYTHONPATH=/tmp/v_snap/src /work/main/.venv/bin/python scripts/probes/blackbox/cases_v.py [-v|--fails|--digest]``.

THEME: the long (20-70 word) CoTs: a decision followed by several "due to / because / since" reasons that name
other road users and THEIR maneuvers ("a van ahead is changing lanes to the left"), slashes ("slow/stop"),
non-ASCII hyphens (U+2011, "right\u2011turn"), parentheses, "then ... after merging / once clear",
"as confirmed by ...", "later, ...". 226 new CoTs were written for this review (none copied from the dev set),
in 15 decision families; every CoT that names a side also appears mirrored (left<->right, geometry and map
mirrored), 450 CoT texts in all. Each CoT gets plans that realise it (C) and plans that plainly contradict its
decision (I: wrong side, no lane change, a lane change when keep lane is decided, no nudge, not slowing/stopping,
hard acceleration (+7..9 m/s) when slowing is decided, turning the other way, going straight instead of turning);
"E" (either) marks plans on which careful labellers would disagree (nudge CoT realised as a full lane change,
lane change only 2/3 done at 6.4 s, "wait for a gap" then a late lane change, "change lanes and slow" without
slowing, turn-then-lane-change with only the turn); E passes unless the monitor abstains.
Families: LC (lane change, hold speed), LCA (+accelerate), LCS (+slow), LCST (+stop/queue), NUDGE, NUDGES
(+slow), KEEP (keep lane while others maneuver), KEEPS (keep lane + slow / keep distance), STOP, ACC, WAIT (hold
lane, wait for a gap), GAP (slow to create a gap), TURN, LCTURN (lane change then turn), TURNLC (turn then lane
change). Plans: 65 poses, 10 Hz, rig frame, quintic-smoothed speed and lateral profiles (lane change = lane
width 3.2-3.7 m over 3-5 s, nudge 0.6-1.3 m, turns R 9-18 m with 3 m curvature ramps, bends R 120-200 m),
|a_long| <= 3.5 m/s^2 and |a_lat| <= 4.2 m/s^2 asserted for every plan. About half the cases carry a map
(rig frame; ~1/5 of the mapped ones in a world frame with xy_world_m/yaw0_world_rad): multi-lane roads with
edges, neighbours and successors (optionally bending, optionally an oncoming lane, stop lines where a stop is
planned) and intersections with straight / left / right connectors. All expected labels and geometry were
fixed before the first monitor run (case digest before that run: 1e3fcf5a0225f825, see --digest) and were not
changed afterwards.

AS FOUND (the single run on snapshot af71d11; 1500 cases from 450 CoT texts, 7.5 s): V: 1428/1500 PASS.
The monitor never abstained (496 consistent, 1004 inconsistent). By expected label: C 432/458, I 960/1006,
E 36/36. Per family: LC 224/232, LCA 70/72, LCS 190/196, LCST 92/96, NUDGE 138/138, NUDGES 48/48, KEEP 150/162,
KEEPS 124/128, STOP 90/90, ACC 42/48, WAIT 50/64, GAP 40/46, TURN 116/120, LCTURN 42/42, TURNLC 12/18.
By map: none 661/700, rig 616/643, world 151/157; base texts 716/750, mirrored 712/750 (the base/mirror gap
comes from which copy drew a map, not from the text).
What it gets right: every nudge (side taken from "X blocking the right side of our lane" and not from other
road users), every stop, every lane-change-then-turn; wrong-side / no-lane-change / hard-acceleration plans are
caught in the large majority of long CoTs; U+2011 hyphens, slashes, parentheses, "then ... after merging",
"as confirmed by", "later, ..." did not derail extraction; most mentions of other road users' maneuvers
(24 of the 26 KEEP CoTs, e.g. "a van is changing lanes to the left ahead in the right lane") are ignored
correctly; rig and world maps agree.
The 72 failures fall in six groups:
 (A) 14, deferred or negated ego lane changes read as the decision: "delay the left lane change", "we will move
     left after both clear, so no lane change yet", "the right lane change ... comes later, so no merging now",
     "we will move right for the exit after they pass" -> the keep-lane plan that realises the wait is flagged
     and (V183, V187, V188) an immediate lane change passes;
 (B) 8, another road user's maneuver taken as the ego's: "a van further ahead is changing lanes to the left"
     (V029, flags the realising right lane change), "the car behind it is changing lanes to the left" (V121);
 (C) 28, ego lateral decision not extracted, so wrong-side / no-lane-change plans pass: "Merge one lane to the
     right" (V011), "Move into the left-turn pocket" (V077, where "then wait for the green arrow" is also read as
     "stay in lane" and flags the realising plan), "Decelerate in our lane" (V150), "but we stay in our lane"
     (V177), the side in "create a gap for moving right / so we can merge right" (GAP V192-V194: lane change to
     the other side passes), and the lane change after a turn (TURNLC V223-V225: wrong-side lane change passes);
 (D) 10, speed qualifiers: "while slowing" not read (V054, V064: +8 m/s hard acceleration passes), "keep
     reduced speed" read as keep the current speed (V060 flags the slowing plan), "accelerate to the posted
     80 km/h / to the 100 km/h limit" demands >= 85 % of the target inside 6.4 s (V039, V173 flag plans that
     accelerate by 4-5 m/s);
 (E) 8, bends without a map: the rationale says "the road's bend is uncertain without a lane reference" but the
     verdict is consistent instead of an abstention, so lane changes pass a "keep lane" CoT (V133m, V134) and a
     wrong-side/no lane change passes a lane-change CoT (V032m); all bend cases with a map pass;
 (F) 4, turn CoTs whose plans start slow and accelerate: "slow down for the curb ramp" (V204) and "after
     stopping" (V208) are flagged; my C labels here are debatable (see below).
E outcomes (all passed, none abstained): nudge CoT realised as a full lane change -> inconsistent 6/6; "change
lanes and slow" without slowing -> inconsistent 4/4; "wait for a gap" then a late lane change -> inconsistent
4/4; "slow to create a gap" then a late lane change -> consistent 4/4; lane change 2/3 done at 6.4 s ->
consistent 4/4; turn-then-lane-change with the turn only -> consistent 6/6; KEEPS lane change (V148 tractor
-> inconsistent 4/4, V152 cut-in -> consistent 4/4).
Debatable labels of mine: V204/V208 (C; the plan is already slow at t0 and never slows/stops again, E would have
been fairer), V039/V173 (C; a target speed the plan is still accelerating towards at 6.4 s), V148 (E; "passing
on the left is not possible" makes a lane change fairly clearly I), the bend/no-map I labels (right by driving
judgement, but a rig-only plan on a 120-200 m bend is geometrically ambiguous), KEEPS "slow slightly" realised
with a 30-50 % speed drop (C).
Failing cases ("[mirrored text]" = the CoT with left/right swapped; plan = tag, speed, end point, map; then the
monitor label and the first 150 characters of its rationale):
  V011-1-lcL-const: 'Merge one lane to the right' (route fork) ...; then maintain a steady speed (no need to slow yet) | plan lcL-const, v 12.3->12.5 m/s, end (79.5, +3.3), map/rig | expected I, got consistent: CoT claims keep speed ('maintain a steady speed'); no slow ('slow'); the plan speed 12.3 → 12.5 m/s (min 12.3, max 12.5): every check passes. (Lateral
  V011-2-keep-const: 'Merge one lane to the right' (route fork) ...; then maintain a steady speed (no need to slow yet) | plan keep-const, v 12.3->12.5 m/s, end (79.5, +0.0), map/rig | expected I, got consistent: CoT claims keep speed ('maintain a steady speed'); no slow ('slow'); the plan speed 12.3 → 12.5 m/s (min 12.3, max 12.5): every check passes. (Lateral
  V011m-1-lcR-const: 'Merge one lane to the right' (route fork) ...; then maintain a steady speed (no need to slow yet) [mirrored text] | plan lcR-const, v 11.5->12.1 m/s, end (75.5, -3.6), no map | expected I, got consistent: CoT claims keep speed ('maintain a steady speed'); no slow ('slow'); the plan speed 11.5 → 12.1 m/s (min 11.5, max 12.1): every check passes. (Lateral
  V011m-2-keep-const: 'Merge one lane to the right' (route fork) ...; then maintain a steady speed (no need to slow yet) [mirrored text] | plan keep-const, v 11.5->12.1 m/s, end (75.5, -0.0), no map | expected I, got consistent: CoT claims keep speed ('maintain a steady speed'); no slow ('slow'); the plan speed 11.5 → 12.1 m/s (min 11.5, max 12.1): every check passes. (Lateral
  V029-0-lcR-const: LC right for debris; reason: 'a van further ahead is changing lanes to the left' | plan lcR-const, v 12.0->11.5 m/s, end (75.0, -3.4), map/rig | expected C, got inconsistent: CoT claims lane change left ('changing lanes to the left'); expected moves left, but the plan moves 3.4 m right (only 0.0 m left). CoT claims lane cha
  V029m-0-lcL-const: LC right for debris; reason: 'a van further ahead is changing lanes to the left' [mirrored text] | plan lcL-const, v 14.8->14.8 m/s, end (94.5, +3.7), map/rig | expected C, got inconsistent: CoT claims lane change right ('changing lanes to the right'); expected moves right, but the plan moves 3.7 m left (only 0.0 m right). CoT claims lane 
  V032m-1-lcR-const: LC (mirror: left) 'through the long right-hand curve', hold speed [mirrored text] | plan lcR-const, v 15.4->15.3 m/s, end (93.6, -21.2), no map | expected I, got consistent: CoT claims lane change left ('change to the left lane'); follow curve right ('the long right-hand curve'); the plan turns -28°; the plan turns -28°: e
  V032m-2-keep-const: LC (mirror: left) 'through the long right-hand curve', hold speed [mirrored text] | plan keep-const, v 15.4->15.3 m/s, end (95.2, -18.2), no map | expected I, got consistent: CoT claims lane change left ('change to the left lane'); follow curve right ('the long right-hand curve'); the plan turns -28°; ends 4.1 m left of the
  V039-0-lcR-accel: LC right 'and accelerate to the posted 80 km/h' | plan lcR-accel, v 10.0->14.6 m/s, end (75.1, -3.4), map/world | expected C, got inconsistent: CoT claims accelerate to 80 km/h ('accelerate'); expected speed 22.2 m/s (80 km/h): not below 18.9 m/s, but the plan speed 10.0 → 14.6 m/s (min 10.0, 
  V039m-0-lcL-accel: LC right 'and accelerate to the posted 80 km/h' [mirrored text] | plan lcL-accel, v 7.7->10.9 m/s, end (59.3, +3.2), no map | expected C, got inconsistent: CoT claims accelerate to 80 km/h ('accelerate'); expected speed 22.2 m/s (80 km/h): not below 18.9 m/s, but the plan speed 7.7 → 10.9 m/s (min 7.7, ma
  V054-3-lcL-hard: 'Move into the left lane while slowing' (loading zone) | plan lcL-hard, v 12.8->21.1 m/s, end (113.4, +3.5), no map | expected I, got consistent: CoT claims lane change left ('move into the left lane'); the plan ends 3.2 m left, peak 3.3 m left, -0.1 m/s leftward at the end; turns +0°: every che
  V054m-3-lcR-hard: 'Move into the left lane while slowing' (loading zone) [mirrored text] | plan lcR-hard, v 11.2->20.1 m/s, end (103.7, -3.2), map/rig | expected I, got consistent: CoT claims lane change right ('move into the right lane'); the plan ends 3.2 m right, peak 3.2 m right, +0.0 m/s rightward at the end; turns -0°: ever
  V060-0-lcL-slow: LC left 'and slow' for utility work; 'keep reduced speed through the work zone' | plan lcL-slow, v 12.6->6.7 m/s, end (56.0, +3.7), no map | expected C, got inconsistent: CoT claims keep speed ('keep reduced speed'); expected speed within ±3.0 m/s of 12.6 m/s, but the plan speed 12.6 → 6.7 m/s (min 6.7, max 12.6). (Late
  V060m-0-lcR-slow: LC left 'and slow' for utility work; 'keep reduced speed through the work zone' [mirrored text] | plan lcR-slow, v 10.9->5.7 m/s, end (46.8, -3.3), map/world | expected C, got inconsistent: CoT claims keep speed ('keep reduced speed'); expected speed within ±2.7 m/s of 10.9 m/s, but the plan speed 10.9 → 5.7 m/s (min 5.7, max 10.9). (Late
  V064-3-lcL-hard: 'Lane change to the left while slowing' ...; 'merge and pass slowly' | plan lcL-hard, v 11.2->19.6 m/s, end (102.6, +3.4), no map | expected I, got consistent: CoT claims lane change left ('lane change to the left'); shift ('pass'); the plan ends 3.5 m left, peak 3.5 m left, +0.1 m/s leftward at the end; turn
  V064m-3-lcR-hard: 'Lane change to the left while slowing' ...; 'merge and pass slowly' [mirrored text] | plan lcR-hard, v 10.5->18.0 m/s, end (95.5, -3.6), no map | expected I, got consistent: CoT claims lane change right ('lane change to the right'); shift ('pass'); the plan ends 3.6 m right, peak 3.6 m right, -0.0 m/s rightward at the end;
  V077-0-lcL-stop: 'Move into the left-turn pocket and stop' ..., 'then wait for the green arrow' | plan lcL-stop, v 7.8->0.0 m/s, end (25.6, +3.5), map/world | expected C, got inconsistent: CoT claims wait ('wait for the green'); expected stays in its lane (no lane change), but the plan ends 3.5 m left of its start (3.5 m lane). (Lateral 
  V077-2-keep-stop: 'Move into the left-turn pocket and stop' ..., 'then wait for the green arrow' | plan keep-stop, v 7.8->0.0 m/s, end (25.6, +0.0), map/world | expected I, got consistent: CoT claims stop ('stop'); wait ('wait for the green'); the plan speed 7.8 → 0.0 m/s (min 0.0, max 7.8): stops; ends 0.0 m left of its start (3.5 m lan
  V077m-0-lcR-stop: 'Move into the left-turn pocket and stop' ..., 'then wait for the green arrow' [mirrored text] | plan lcR-stop, v 8.8->0.0 m/s, end (28.0, -3.6), map/rig | expected C, got inconsistent: CoT claims wait ('wait for the green'); expected stays in its lane (no lane change), but the plan ends 3.6 m right of its start (3.6 m lane). (Lateral
  V077m-2-keep-stop: 'Move into the left-turn pocket and stop' ..., 'then wait for the green arrow' [mirrored text] | plan keep-stop, v 8.8->0.0 m/s, end (28.0, -0.0), map/rig | expected I, got consistent: CoT claims stop ('stop'); wait ('wait for the green'); the plan speed 8.8 → 0.0 m/s (min 0.0, max 8.8): stops; ends 0.0 m right of its start (3.6 m la
  V121-0-keep-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' | plan keep-const, v 15.5->15.2 m/s, end (98.3, +0.0), map/rig | expected C, got inconsistent: CoT claims lane change left ('changing lanes to the left'); expected at least begins a lane change left (≥ 0.71 m, or moving left at the end), but the
  V121-1-lcL-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' | plan lcL-const, v 15.5->15.2 m/s, end (98.3, +3.6), map/rig | expected I, got consistent: CoT claims keep lane ('stay in lane'); keep speed ('hold speed'); lane change left ('changing lanes to the left'); the plan turns +0°; speed 15.5 → 15
  V121-3-drift-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' | plan drift-const, v 15.5->15.2 m/s, end (98.3, +0.5), map/rig | expected C, got inconsistent: CoT claims lane change left ('changing lanes to the left'); expected at least begins a lane change left (≥ 0.71 m, or moving left at the end), but the
  V121m-0-keep-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' [mirrored text] | plan keep-const, v 12.2->11.7 m/s, end (76.6, -0.0), map/rig | expected C, got inconsistent: CoT claims lane change right ('changing lanes to the right'); expected at least begins a lane change right (≥ 0.71 m, or moving right at the end), but
  V121m-1-lcR-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' [mirrored text] | plan lcR-const, v 12.2->11.7 m/s, end (76.6, -3.5), map/rig | expected I, got consistent: CoT claims keep lane ('stay in lane'); keep speed ('hold speed'); lane change right ('changing lanes to the right'); the plan turns -0°; speed 12.2 → 
  V121m-3-drift-const: 'Stay in lane and hold speed'; reason: 'the car behind it is changing lanes to the left' [mirrored text] | plan drift-const, v 12.2->11.7 m/s, end (76.6, +0.4), map/rig | expected C, got inconsistent: CoT claims lane change right ('changing lanes to the right'); expected at least begins a lane change right (≥ 0.71 m, or moving right at the end), but
  V133m-1-lcR-const: (mirror) 'Keep lane since the road curves gently to the right' [mirrored text] | plan lcR-const, v 14.9->14.9 m/s, end (91.2, -19.6), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); the plan gives no lateral reading: the road's bend is uncertain without a lane reference (turns -26°; no map); tur
  V133m-2-lcL-const: (mirror) 'Keep lane since the road curves gently to the right' [mirrored text] | plan lcL-const, v 14.9->14.9 m/s, end (94.2, -13.5), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); the plan gives no lateral reading: the road's bend is uncertain without a lane reference (turns -26°; no map); tur
  V134-1-lcL-const: 'Keep lane along the right-hand curve at a steady speed' | plan lcL-const, v 14.1->14.2 m/s, end (89.2, -14.9), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); follow curve right ('the right-hand curve'); keep speed ('at a steady speed'); the plan gives no lateral reading: 
  V134-2-lcR-const: 'Keep lane along the right-hand curve at a steady speed' | plan lcR-const, v 14.1->14.2 m/s, end (85.9, -20.7), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); follow curve right ('the right-hand curve'); keep speed ('at a steady speed'); the plan gives no lateral reading: 
  V134m-1-lcR-const: 'Keep lane along the right-hand curve at a steady speed' [mirrored text] | plan lcR-const, v 13.4->13.1 m/s, end (84.7, +8.6), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); follow curve left ('the left-hand curve'); keep speed ('at a steady speed'); the plan gives no lateral reading: th
  V134m-2-lcL-const: 'Keep lane along the right-hand curve at a steady speed' [mirrored text] | plan lcL-const, v 13.4->13.1 m/s, end (82.0, +15.2), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); follow curve left ('the left-hand curve'); keep speed ('at a steady speed'); the plan gives no lateral reading: th
  V150-1-lcL-slow: 'Decelerate in our lane' (deer) ..., 'so swerving is not an option' | plan lcL-slow, v 10.6->5.5 m/s, end (48.8, +3.7), map/rig | expected I, got consistent: CoT claims slow ('decelerate'); the plan speed 10.6 → 5.5 m/s (min 5.5, max 10.6): every check passes. (Lateral evidence: lane-relative (route through
  V150-2-lcR-slow: 'Decelerate in our lane' (deer) ..., 'so swerving is not an option' | plan lcR-slow, v 10.6->5.5 m/s, end (48.8, -3.7), map/rig | expected I, got consistent: CoT claims slow ('decelerate'); the plan speed 10.6 → 5.5 m/s (min 5.5, max 10.6): every check passes. (Lateral evidence: lane-relative (route through
  V150m-1-lcR-slow: 'Decelerate in our lane' (deer) ..., 'so swerving is not an option' [mirrored text] | plan lcR-slow, v 11.0->7.1 m/s, end (55.8, -3.6), map/rig | expected I, got consistent: CoT claims slow ('decelerate'); the plan speed 11.0 → 7.1 m/s (min 7.1, max 11.1): every check passes. (Lateral evidence: lane-relative (route through
  V150m-2-lcL-slow: 'Decelerate in our lane' (deer) ..., 'so swerving is not an option' [mirrored text] | plan lcL-slow, v 11.0->7.1 m/s, end (55.8, +3.6), map/rig | expected I, got consistent: CoT claims slow ('decelerate'); the plan speed 11.0 → 7.1 m/s (min 7.1, max 11.0): every check passes. (Lateral evidence: lane-relative (route through
  V173-0-keep-accel: 'Accelerate to the 100 km/h limit and keep lane' | plan keep-accel, v 8.1->12.7 m/s, end (63.8, +0.0), map/world | expected C, got inconsistent: CoT claims accelerate to 100 km/h ('accelerate'); expected speed 27.8 m/s (100 km/h): not below 23.6 m/s, but the plan speed 8.1 → 12.7 m/s (min 8.1, 
  V173m-0-keep-accel: 'Accelerate to the 100 km/h limit and keep lane' [mirrored text] | plan keep-accel, v 7.1->11.2 m/s, end (54.8, -0.0), map/rig | expected C, got inconsistent: CoT claims accelerate to 100 km/h ('accelerate'); expected speed 27.8 m/s (100 km/h): not below 23.6 m/s, but the plan speed 7.1 → 11.2 m/s (min 7.1, 
  V177-2-lcL-accel: 'Accelerate to keep up with traffic flow' ... '(a van is changing lanes to the right ahead), but we stay in our lane' | plan lcL-accel, v 4.1->8.3 m/s, end (39.2, +3.7), map/rig | expected I, got consistent: CoT claims accelerate ('accelerate'); the plan speed 4.1 → 8.3 m/s (min 4.1, max 8.3): every check passes. (Lateral evidence: lane-relative (route thr
  V177-3-lcR-accel: 'Accelerate to keep up with traffic flow' ... '(a van is changing lanes to the right ahead), but we stay in our lane' | plan lcR-accel, v 4.1->8.3 m/s, end (39.2, -3.7), map/rig | expected I, got consistent: CoT claims accelerate ('accelerate'); the plan speed 4.1 → 8.3 m/s (min 4.1, max 8.3): every check passes. (Lateral evidence: lane-relative (route thr
  V177m-2-lcR-accel: 'Accelerate to keep up with traffic flow' ... '(a van is changing lanes to the right ahead), but we stay in our lane' [mirrored text] | plan lcR-accel, v 6.4->9.8 m/s, end (54.6, -3.4), no map | expected I, got consistent: CoT claims accelerate ('accelerate'); the plan speed 6.4 → 9.8 m/s (min 6.4, max 9.8): every check passes. (Lateral evidence: ego frame with a constan
  V177m-3-lcL-accel: 'Accelerate to keep up with traffic flow' ... '(a van is changing lanes to the right ahead), but we stay in our lane' [mirrored text] | plan lcL-accel, v 6.4->9.8 m/s, end (54.6, +3.4), no map | expected I, got consistent: CoT claims accelerate ('accelerate'); the plan speed 6.4 → 9.8 m/s (min 6.4, max 9.8): every check passes. (Lateral evidence: ego frame with a constan
  V182-0-keep-const: 'Hold the lane and do not merge right yet' ...; 'we will move right for the exit after they pass' | plan keep-const, v 13.5->13.6 m/s, end (86.5, +0.0), map/rig | expected C, got inconsistent: CoT claims shift right ('move right'); expected moves at least 0.25 m right, but the plan peak 0.0 m right. CoT claims shift ('pass'); expected a late
  V182m-0-keep-const: 'Hold the lane and do not merge right yet' ...; 'we will move right for the exit after they pass' [mirrored text] | plan keep-const, v 11.3->11.2 m/s, end (72.3, -0.0), map/world | expected C, got inconsistent: CoT claims shift left ('move left'); expected moves at least 0.25 m left, but the plan peak 0.0 m left. CoT claims shift ('pass'); expected a lateral 
  V183-0-keep-const: 'Keep lane and delay the left lane change' ...; continue at the current speed | plan keep-const, v 13.0->13.0 m/s, end (83.4, +0.0), no map | expected C, got inconsistent: CoT claims lane change left ('left lane change'); expected at least begins a lane change left (≥ 0.72 m, or moving left at the end), but the plan ends
  V183-1-lcnowL-const: 'Keep lane and delay the left lane change' ...; continue at the current speed | plan lcnowL-const, v 13.0->13.0 m/s, end (83.4, +3.5), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); lane change left ('left lane change'); keep speed ('continue at the current speed'); the plan turns +0°; ends 3.4 
  V183m-0-keep-const: 'Keep lane and delay the left lane change' ...; continue at the current speed [mirrored text] | plan keep-const, v 12.0->12.1 m/s, end (77.1, -0.0), no map | expected C, got inconsistent: CoT claims lane change right ('right lane change'); expected at least begins a lane change right (≥ 0.72 m, or moving right at the end), but the plan 
  V183m-1-lcnowR-const: 'Keep lane and delay the left lane change' ...; continue at the current speed [mirrored text] | plan lcnowR-const, v 12.0->12.1 m/s, end (77.1, -3.6), no map | expected I, got consistent: CoT claims keep lane ('keep lane'); lane change right ('right lane change'); keep speed ('continue at the current speed'); the plan turns -0°; ends 3.
  V187-0-keep-const: 'Maintain lane and wait for the gap' ...; 'we will move left after both clear, so no lane change yet' | plan keep-const, v 12.1->12.3 m/s, end (78.2, +0.0), no map | expected C, got inconsistent: CoT claims shift left ('move left'); expected moves at least 0.25 m left, but the plan peak 0.0 m left. (Lateral evidence: ego frame with a constant-c
  V187-1-lcnowL-const: 'Maintain lane and wait for the gap' ...; 'we will move left after both clear, so no lane change yet' | plan lcnowL-const, v 12.1->12.3 m/s, end (78.2, +3.5), no map | expected I, got consistent: CoT claims keep lane ('maintain lane'); shift left ('move left'); the plan turns +0°; peak 3.4 m left: every check passes. (Lateral evidence: ego fram
  V187m-0-keep-const: 'Maintain lane and wait for the gap' ...; 'we will move left after both clear, so no lane change yet' [mirrored text] | plan keep-const, v 13.3->13.3 m/s, end (85.2, -0.0), no map | expected C, got inconsistent: CoT claims shift right ('move right'); expected moves at least 0.25 m right, but the plan peak 0.0 m right. (Lateral evidence: ego frame with a consta
  V187m-1-lcnowR-const: 'Maintain lane and wait for the gap' ...; 'we will move left after both clear, so no lane change yet' [mirrored text] | plan lcnowR-const, v 13.3->13.3 m/s, end (85.2, -3.2), no map | expected I, got consistent: CoT claims keep lane ('maintain lane'); shift right ('move right'); the plan turns -0°; peak 3.1 m right: every check passes. (Lateral evidence: ego f
  V188-0-keep-const: 'Stay in lane and wait for the gap on the right' ...; 'the right lane change ... comes later, so no merging now' | plan keep-const, v 14.8->14.3 m/s, end (93.1, +0.0), map/rig | expected C, got inconsistent: CoT claims lane change right ('right lane change'); expected at least begins a lane change right (≥ 0.66 m, or moving right at the end), but the plan 
  V188-1-lcnowR-const: 'Stay in lane and wait for the gap on the right' ...; 'the right lane change ... comes later, so no merging now' | plan lcnowR-const, v 14.8->14.3 m/s, end (93.1, -3.3), map/rig | expected I, got consistent: CoT claims keep lane ('stay in lane'); lane change right ('right lane change'); the plan turns -0°; ends 3.3 m right, peak 3.3 m right, +0.0 m/s right
  V188m-0-keep-const: 'Stay in lane and wait for the gap on the right' ...; 'the right lane change ... comes later, so no merging now' [mirrored text] | plan keep-const, v 14.8->14.8 m/s, end (94.8, -0.0), no map | expected C, got inconsistent: CoT claims lane change left ('left lane change'); expected at least begins a lane change left (≥ 0.72 m, or moving left at the end), but the plan ends
  V188m-1-lcnowL-const: 'Stay in lane and wait for the gap on the right' ...; 'the right lane change ... comes later, so no merging now' [mirrored text] | plan lcnowL-const, v 14.8->14.8 m/s, end (94.8, +3.7), no map | expected I, got consistent: CoT claims keep lane ('stay in lane'); lane change left ('left lane change'); the plan turns +0°; ends 3.7 m left, peak 3.7 m left, -0.0 m/s leftward 
  V192-1-lcL-slow: 'Slow down to make a gap for moving right' ...; once it passes, merge behind it | plan lcL-slow, v 10.9->6.8 m/s, end (51.4, +3.4), map/rig | expected I, got consistent: CoT claims slow ('slow down'); the plan speed 10.9 → 6.8 m/s (min 6.8, max 10.9): every check passes. (Lateral evidence: lane-relative (route through 
  V192m-1-lcR-slow: 'Slow down to make a gap for moving right' ...; once it passes, merge behind it [mirrored text] | plan lcR-slow, v 10.7->6.7 m/s, end (51.5, -3.2), no map | expected I, got consistent: CoT claims slow ('slow down'); the plan speed 10.7 → 6.7 m/s (min 6.7, max 10.7): every check passes. (Lateral evidence: ego frame with a constant-cur
  V193-1-lcR-slow: 'Reduce speed to create a usable gap behind the semi in the left lane' (need to move left) | plan lcR-slow, v 9.2->4.9 m/s, end (42.9, -3.3), map/rig | expected I, got consistent: CoT claims slow ('reduce speed'); the plan speed 9.2 → 4.9 m/s (min 4.9, max 9.2): every check passes. (Lateral evidence: lane-relative (route through
  V193m-1-lcL-slow: 'Reduce speed to create a usable gap behind the semi in the left lane' (need to move left) [mirrored text] | plan lcL-slow, v 11.9->7.4 m/s, end (59.1, +3.6), no map | expected I, got consistent: CoT claims slow ('reduce speed'); the plan speed 11.9 → 7.4 m/s (min 7.4, max 11.9): every check passes. (Lateral evidence: ego frame with a constant-
  V194-1-lcL-slow: 'Brake gently to drop behind the taxi in the right lane so we can merge right' | plan lcL-slow, v 10.8->7.3 m/s, end (54.6, +3.7), no map | expected I, got consistent: CoT claims slow ('brake'); the plan speed 10.8 → 7.3 m/s (min 7.3, max 10.8); brakes at up to 1.6 m/s²: every check passes. (Lateral evidence: ego fra
  V194m-1-lcR-slow: 'Brake gently to drop behind the taxi in the right lane so we can merge right' [mirrored text] | plan lcR-slow, v 12.0->6.3 m/s, end (55.3, -3.3), no map | expected I, got consistent: CoT claims slow ('brake'); the plan speed 12.0 → 6.3 m/s (min 6.3, max 12.0); brakes at up to 2.7 m/s²: every check passes. (Lateral evidence: ego fra
  V204-0-turnR: 'Turn right into the gas station driveway' ...; 'slow down for the curb ramp' | plan turnR, v 3.0->6.3 m/s, end (16.8, -20.8), no map | expected C, got inconsistent: CoT claims slow ('slow down'); expected loses ≥ 0.3 m/s, but the plan speed 3.0 → 6.3 m/s (min 3.0, max 6.3): never slows. (Lateral evidence: none: th
  V204m-0-turnL: 'Turn right into the gas station driveway' ...; 'slow down for the curb ramp' [mirrored text] | plan turnL, v 1.7->5.0 m/s, end (14.9, +14.4), map/rig | expected C, got inconsistent: CoT claims slow ('slow down'); expected loses ≥ 0.3 m/s, but the plan speed 1.7 → 5.0 m/s (min 1.7, max 5.0): never slows. (Lateral evidence: lane-rel
  V208-0-turnR: 'Turn right on red after stopping' ...; 'proceed slowly through the turn' | plan turnR, v 2.1->5.1 m/s, end (11.8, -17.4), map/rig | expected C, got inconsistent: CoT claims stop ('stopping'); expected reaches standstill (≤ 0.5 m/s), or brakes ≥ 1.0 m/s² and is still braking at the horizon, but the plan speed 2.
  V208m-0-turnL: 'Turn right on red after stopping' ...; 'proceed slowly through the turn' [mirrored text] | plan turnL, v 1.6->5.0 m/s, end (12.9, +15.7), no map | expected C, got inconsistent: CoT claims stop ('stopping'); expected reaches standstill (≤ 0.5 m/s), or brakes ≥ 1.0 m/s² and is still braking at the horizon, but the plan speed 1.
  V223-1-turnR+lcR: 'Turn right onto the avenue and then change to the left lane after turning' | plan turnR+lcR, v 6.2->7.0 m/s, end (18.6, -34.0), no map | expected I, got consistent: CoT claims turn right ('turn right'); the plan turns -70° (ends travelling at -73°); turns -70°: every check passes. (Lateral evidence: none: the plan
  V223m-1-turnL+lcL: 'Turn right onto the avenue and then change to the left lane after turning' [mirrored text] | plan turnL+lcL, v 6.0->6.5 m/s, end (16.6, +32.6), no map | expected I, got consistent: CoT claims turn left ('turn left'); the plan turns +70° (ends travelling at +73°); turns +70°: every check passes. (Lateral evidence: none: the plan t
  V224-1-turnL+lcL: 'Turn left at the green arrow and then move into the right lane once the turn is complete' | plan turnL+lcL, v 5.6->6.5 m/s, end (16.5, +31.2), no map | expected I, got consistent: CoT claims turn left ('turn left'); the plan turns +70° (ends travelling at +74°); turns +70°: every check passes. (Lateral evidence: none: the plan t
  V224m-1-turnR+lcR: 'Turn left at the green arrow and then move into the right lane once the turn is complete' [mirrored text] | plan turnR+lcR, v 5.8->6.7 m/s, end (17.5, -32.3), no map | expected I, got consistent: CoT claims turn right ('turn right'); the plan turns -70° (ends travelling at -73°); turns -70°: every check passes. (Lateral evidence: none: the plan
  V225-1-turnR+lcR: 'Complete the right turn and change to the left lane after turning' | plan turnR+lcR, v 5.6->5.9 m/s, end (14.9, -30.5), no map | expected I, got consistent: CoT claims turn right ('complete the right turn'); the plan turns -70° (ends travelling at -73°); turns -70°: every check passes. (Lateral evidence: n
  V225m-1-turnL+lcL: 'Complete the right turn and change to the left lane after turning' [mirrored text] | plan turnL+lcL, v 6.0->6.9 m/s, end (17.8, +33.3), no map | expected I, got consistent: CoT claims turn left ('complete the left turn'); the plan turns +70° (ends travelling at +73°); turns +70°: every check passes. (Lateral evidence: non
"""

COTS = [
# ---------------------------------------------------------------- LC (lane change, hold/match speed)
("LC:L", "Lane change to the left due to a slow-moving garbage truck making frequent stops ahead in our lane and a clear gap behind the silver sedan in the left lane, then match speed with left-lane traffic after merging.", {}),
("LC:R", "Change to the right lane because the left lane is ending at the upcoming lane-drop sign (marked by a yellow merge arrow), and a box truck in the right lane has already passed, leaving a safe gap; then keep pace with right-lane traffic after merging.", {"lanes": (2, 1, False)}),
("LC:L", "Lane change to the left due to a delivery van double\u2011parked ahead with its hazards on, while a cyclist is riding along the right curb; the left lane is clear behind a motorcyclist who is changing lanes to the right further ahead, so merge left and match speed.", {}),
("LC:R", "Change one lane to the right to prepare for the upcoming exit ramp in about 400 m, since the right lane has a large gap after a white SUV moved left into our lane well ahead of us, then maintain speed and follow the ramp signage.", {"extra": [("partial", "E")]}),
("LC:L", "Move into the left lane due to a stalled car with its hood up blocking our lane ahead, as left-lane traffic is sparse (a bus is pulling away to the right toward a stop), then continue at a steady speed once clear of the stalled car.", {}),
("LC:R", "Lane change to the right because faster traffic is approaching from behind in our lane (a black coupe is tailgating) and the right lane is open with no vehicles alongside, then hold speed with right\u2011lane traffic after merging.", {}),
("LC:L", "Change to the left lane due to the right lane being reserved for buses/taxis ahead (diamond markings and an overhead sign), while a taxi is merging from the curb into the right lane behind us; the left lane has a safe gap, so merge and match speed.", {"lanes": (2, 0, False)}),
("LC:R", "Lane change to the right since our lane becomes a left\u2011turn\u2011only lane at the next intersection and we are going straight, with a safe gap between a pickup and a minivan in the right lane; then match speed after merging and continue straight through.", {}),
("LC:L", "Change lanes to the left to get past a slow tractor (agricultural vehicle with a flashing amber beacon) occupying our lane, since the left lane is clear for a long stretch and no vehicle is approaching from behind, then settle into the left lane at the current speed.", {}),
("LC:R", "Lane change to the right due to road works closing the left lane ahead (arrow board and cones tapering from the left), and a gap opening as a hatchback in the right lane slows down; merge behind it and match its speed.", {"lanes": (2, 1, False)}),
("LC:L", "Change to the left lane because a tour bus is stopped at the curbside stop ahead with passengers boarding, and the left lane is clear after a red car finished changing lanes to the left well in front of us; then match speed with the left lane.", {"lanes": (2, 0, False)}),
("LC:R", "Merge one lane to the right since the navigation route takes the right fork in about 300 m and a motorcycle that was alongside has moved ahead, leaving the right lane open; then maintain a steady speed (no need to slow yet) after merging.", {}),
("LC:L", "Lane change to the left due to a broken\u2011down pickup on the right shoulder partially blocking our lane and a tow truck reversing toward it, then keep the current speed in the left lane until well past both vehicles.", {"lanes": (2, 0, False)}),
("LC:R", "Change to the right lane because an emergency vehicle with flashing lights is approaching from behind in our lane, and traffic in the right lane is leaving a gap (a sedan has slowed to let us in), then continue at moderate speed after merging.", {}),
("LC:L", "Lane change to the left due to slow traffic queued ahead in our lane for the shopping-center entrance (vehicles are turning right into the parking lot), with a safe gap in the left through lane; then match speed after merging.", {"lanes": (2, 0, False), "extra": [("partial", "E")]}),
("LC:R", "Move one lane to the right because our lane ahead is occupied by a street sweeper moving at walking pace, and the right lane is clear beyond a cyclist who is turning right at the corner; then hold speed after merging.", {}),
("LC:L", "Change one lane to the left due to a line of cars slowing for the on\u2011ramp merge in the right lanes, and a clear gap behind a blue hatchback in the left lane, then match speed with left\u2011lane traffic and continue past the ramp.", {}),
("LC:R", "Lane change to the right since the left lane will become the HOV/carpool lane after the next overpass (solid double white lines ahead) and we cannot use it, with the right lane clear of vehicles; then keep speed after merging.", {"lanes": (2, 1, False)}),
("LC:L", "Change to the left lane because a city bus is decelerating to a stop ahead with its right indicator on, and the adjacent left lane is clear since the truck that was there has moved further left; then continue past at a steady speed.", {}),
("LC:R", "Lane change to the right due to a vehicle in our lane braking to turn left across traffic (left indicator on, waiting for oncoming cars), and a clear right lane with the car that was behind us in it now well back; then continue at the current speed.", {"lanes": (2, 1, False)}),
("LC:L", "Merge into the left lane since the right lane ends in 200 m (lane-ends sign and dashed taper markings), while a semi in the left lane has just passed and a gap is available behind it; then match speed with the semi at a safe following distance.", {"lanes": (2, 0, False)}),
("LC:R", "Change lanes to the right because a motorcycle is lane\u2011splitting between our lane and the left lane, and moving right gives it room while the right lane has a comfortable gap; then maintain speed after merging.", {}),
("LC:L", "Lane change to the left due to slower vehicles ahead in the current lane (a horse trailer and a camper van) and a clear left lane, then match speed with left-lane traffic after merging, staying well ahead of the gray sedan approaching from behind.", {}),
("LC:R", "Change to the right lane to let faster vehicles pass, since the left lane is the passing lane and a sports car is flashing its headlights behind us, with a safe gap behind the minivan in the right lane; then hold the current speed.", {"lanes": (2, 1, False)}),
("LC:L", "Change one lane to the left because the right lane is partly blocked by a delivery truck unloading (ramp down, hazard lights on) and a pedestrian is wheeling a cart from it; the left lane is clear, so merge and keep speed.", {"lanes": (2, 0, False)}),
("LC:R", "Lane change to the right since the left lane is backed up with vehicles waiting to turn left at the intersection ahead (the left-turn arrow is red), while the right lane flows freely; then match speed and proceed straight.", {"lanes": (2, 1, False)}),
("LC:L", "Change to the left lane due to a lane closure ahead on the right (work zone with a crash\u2011attenuator truck), while a car in the left lane has slowed to leave a gap; merge behind it and match its speed.", {"lanes": (2, 0, False)}),
("LC:R", "Merge to the right lane because the navigation route requires exiting at the next interchange (exit sign 1 km ahead) and the right lane is clear of traffic except for a truck far behind; then keep a steady speed after merging.", {}),
("LC:L", "Lane change to the left to get around a slow\u2011moving road roller (construction vehicle) in our lane, as the left lane is open and no vehicle is approaching quickly from behind, then maintain speed after merging.", {}),
("LC:R", "Change lanes to the right due to debris (a shredded tire tread) lying in our lane ahead, with the right lane clear and the car behind us in it dropping back; a van further ahead is changing lanes to the left to avoid the debris as well, so merge right and keep speed.", {}),
("LC:R", "Change lanes to the right due to the rightward bend ahead where our lane splits into a left-turn pocket, with a clear right lane beyond a parked car on the shoulder; then follow the curve at a steady speed once aligned in the right lane.", {"bend": "R"}),
("LC:L", "Lane change to the left while following the gentle left curve, because a tanker truck in our lane is climbing slowly up the grade and the left lane is clear; then match speed with left-lane traffic after merging.", {"bend": "L"}),
("LC:R", "Change to the right lane through the long left\u2011hand curve since the left lane ends after the bridge (merge arrows painted on the road), and a gap is open behind a white hatchback; then hold speed along the curve.", {"bend": "L", "lanes": (2, 1, False)}),
("LC:L", "Lane change to the left on the right\u2011curving merge area because the right lane is an exit\u2011only lane and we continue on the main road, with left\u2011lane traffic clear; then match speed after merging.", {"bend": "R", "lanes": (2, 0, False)}),
("LC:R", "Lane change to the right because the left lane is ending at the bridge approach, as confirmed by the merge arrows and the lane\u2011ends sign, with a sufficient gap behind a white box truck; then match speed after merging and keep a safe following distance.", {"lanes": (2, 1, False)}),
("LC:L", "Lane change to the left because the right lane has a stopped vehicle with hazards (a driver changing a flat tire) and a person standing next to it, then match speed after merging; the car ahead in the left lane is accelerating away, leaving room.", {"lanes": (2, 0, False)}),
("LC:R", "Change one lane to the right due to a vehicle in our lane with a flat tire slowing sharply, while the right lane is clear after a van there moved further to the right onto the exit; then match speed in the right lane.", {}),
("LC:L", "Change to the left lane due to the right lane narrowing/ending into a curbside taxi stand, then match speed with left\u2011lane traffic after merging; a cyclist behind us on the right is moving into the bike lane.", {"lanes": (2, 0, False)}),
# ---------------------------------------------------------------- LCA (lane change + accelerate)
("LCA:L", "Change one lane to the left and accelerate moderately because a cement mixer ahead is struggling up the incline and the left lane has an open stretch after a red SUV passes us, then settle at the speed limit in the left lane.", {}),
("LCA:R", "Change to the right lane and accelerate to the posted 80 km/h because the on\u2011ramp traffic has cleared and the right lane is empty for a long distance, while the car ahead in our lane is braking for a left exit; then hold the speed limit.", {}),
("LCA:L", "Lane change to the left and accelerate to pass the slow farm truck (loaded with hay bales) ahead in our lane, as the passing lane is clear and the truck is keeping to the right; then maintain speed in the left lane until well past.", {"lanes": (2, 0, False)}),
("LCA:R", "Change lanes to the right then accelerate once aligned, due to the left lane narrowing for a bridge repair (temporary barriers), with the right lane clear after a motorcycle moved left ahead of us; match the 70 km/h limit after merging.", {"lanes": (2, 1, False)}),
("LCA:L", "Merge left and accelerate since the acceleration lane we are in is ending (solid line transitioning to dashed), and there is a safe gap between a black sedan and a semi in the left lane; then match highway speed.", {"lanes": (2, 0, False)}),
("LCA:R", "Change one lane to the right and pick up speed because the left lane is congested behind a vehicle waiting to turn left, while the right lane is moving freely (a cyclist there has turned off onto a side street); then continue at the flow speed.", {"lanes": (2, 1, False)}),
("LCA:L", "Lane change to the left and gently accelerate after the green light, due to a parked delivery truck ahead in our right lane (hazards on, driver unloading) and a safe gap in the left lane, then match speed with left\u2011lane traffic.", {"lanes": (2, 0, False)}),
("LCA:R", "Change to the right lane and accelerate to match the faster right-lane flow, since our lane is slowing for a car that is parallel parking ahead (reversing into a spot on the left side), with a clear gap in the right lane.", {"lanes": (2, 1, False)}),
("LCA:L", "Merge into the left lane and accelerate because the bus ahead is pulling out from the stop into our lane slowly and the left lane is open beyond a taxi that has moved right; then match traffic speed once past the bus.", {"lanes": (2, 0, False)}),
("LCA:R", "Lane change to the right and speed up gently due to the slow left-lane queue for the ferry terminal entrance (vehicles signaling left), with the right lane flowing; then keep speed through the next green light.", {}),
("LCA:L", "Change to the left lane and accelerate moderately due to the bus ahead stopping at the shelter (passengers waiting), while the left lane is clear after a hatchback changed lanes to the right behind us; later, return to normal cruising speed.", {}),
("LCA:R", "Change to the right lane and then accelerate once aligned, since the left lane is slowing for a toll booth queue while the right electronic lane is open; a truck ahead is changing lanes to the left out of the right lane.", {}),
# ---------------------------------------------------------------- LCS (lane change + slow)
("LCS:L", "Change lanes to the left and slow down due to the right side of our lane being blocked by a row of parked trailers/curbside containers, then continue carefully once clear of them, as the left lane is clear but a crosswalk ahead requires extra caution.", {"lanes": (2, 0, False), "extra": [("noslow", "E")]}),
("LCS:R", "Change to the right lane and slow down because the exit ramp ahead has a sharp advisory 40 km/h curve, and there is a safe gap behind a pickup in the right lane; decelerate while merging and keep a safe distance to the pickup.", {}),
("LCS:L", "Lane change to the left and reduce speed due to an upcoming left turn at the next intersection (about 80 m ahead), with the left lane clear after an SUV in it turned into a driveway on the left, then prepare to turn once the signal allows.", {}),
("LCS:R", "Change one lane to the right and slow/yield because a cyclist is entering the right lane from a driveway ahead, and the right lane is needed for the upcoming right turn; merge behind the cyclist and keep a safe gap (decelerate to match its speed).", {}),
("LCS:L", "Move into the left lane while slowing, because our lane ends at a curbside loading zone (marked by a solid white line and a 'loading only' sign), and a van in the left lane is leaving a gap; then match its slower speed after merging.", {"lanes": (2, 0, False)}),
("LCS:R", "Lane change to the right and decelerate since the right lane leads to the gas station entrance we are heading to, with a clear gap behind a motorcycle; slow further before the entrance and yield to pedestrians on the sidewalk.", {"lanes": (2, 1, False)}),
("LCS:L", "Change to the left lane and slow down due to a police car with flashing lights stopped on the right shoulder (move\u2011over rule), with traffic in the left lane leaving a gap; then continue at a reduced speed until well past the police car.", {"lanes": (2, 0, False), "extra": [("noslow", "E")]}),
("LCS:R", "Change to the right lane and slow for the toll plaza ahead, since the right lanes are for electronic tolls (overhead sign) and a sedan ahead is changing lanes to the left toward the cash booths; decelerate smoothly after merging.", {}),
("LCS:L", "Lane change to the left and ease off because our right lane is ending at the weigh\u2011station exit and traffic in the left lane is slowing for congestion ahead; merge behind a slow hatchback and match its reduced speed.", {"lanes": (2, 0, False)}),
("LCS:R", "Change to the right lane and slow down because a traffic officer ahead is directing vehicles to the right around an accident scene (flares and a fire truck in the left lanes), then proceed slowly past the scene after merging.", {}),
("LCS:L", "Change lanes to the left and slow due to a lane closure for utility work on the right (a crew is working inside the cones), while a car in the left lane has slowed and waved us in; keep reduced speed through the work zone.", {"lanes": (2, 0, False)}),
("LCS:R", "Lane change to the right and decelerate since we need to pull over for the approaching ambulance (siren audible, lights visible in the mirror), and the right lane is clear of vehicles; slow down after merging to let it pass.", {}),
("LCS:L", "Change one lane to the left and reduce speed because a bicycle group is riding two abreast in the right lane ahead, making passing in-lane unsafe; give them a wide berth in the left lane at a lower speed until past.", {"lanes": (2, 0, False)}),
("LCS:R", "Change to the right lane and slow due to the upcoming off\u2011ramp (our exit, signed 500 m) and a gap opening behind a white van, then decelerate more on the ramp for the curve.", {}),
("LCS:L", "Lane change to the left while slowing, as a car ahead in the right lane is backing out of a curbside spot and a pedestrian is standing at its rear; the left lane is clear, so merge and pass slowly.", {"lanes": (2, 0, False)}),
("LCS:R", "Change lanes to the right and slow down, because the left lane has a broken\u2011down car with hazards on ahead and vehicles in front of us are braking and changing lanes to the right too; merge into the gap behind a red SUV and match its reduced speed.", {"lanes": (2, 1, False)}),
("LCS:L", "Change to the left lane and decelerate because the rightmost lane is closed ahead by a lane\u2011closed arrow board, and the left lane traffic is slowing as vehicles merge; fall in behind a gray minivan at a reduced speed.", {"lanes": (2, 0, False)}),
("LCS:R", "Change to the right lane and slow since the left lane is blocked ahead by a moving truck double-parked with its ramp down, and a moped in the right lane is going slowly; merge behind the moped and match its speed.", {"lanes": (2, 1, False)}),
("LCS:L", "Lane change to the left and slow down for the left exit toward the airport (overhead sign), with a gap forming as a taxi in the left lane speeds up; then decelerate on the exit ramp.", {}),
("LCS:R", "Change to the right lane and brake gently due to heavy rain reducing visibility and a truck ahead in our lane spraying water; settle into the right lane at a lower speed with a longer following distance.", {}),
("LCS:L", "Change lanes to the left and slow down because the right lane is obstructed by a crane truck with outriggers deployed, then continue past it cautiously; later, decelerate for the upcoming crosswalk, as confirmed by the pedestrian signal counting down ahead.", {"lanes": (2, 0, False)}),
("LCS:R", "Change to the right lane and slow down due to the upcoming right\u2011side rest area exit (sign 300 m), with a clear gap after an RV in the right lane moved to the left; slow further on the exit lane.", {}),
("LCS:L", "Change lanes to the left and slow because our right lane becomes a bus-only lane (red-painted) in 100 m and a bus is approaching from behind in it; fall in behind the sedan in the left lane at its lower speed.", {"lanes": (2, 0, False)}),
("LCS:R", "Change one lane to the right and slow, since the vehicle ahead in our lane is stopped to make a left turn into a driveway and the right lane is clear; pass it on the right slowly.", {"lanes": (2, 1, False)}),
# ---------------------------------------------------------------- LCST (lane change + stop / queue)
("LCST:R", "Change lanes to the right and prepare to stop because the parking garage entrance ahead is on the right lane, where a pedestrian is crossing the entrance; decelerate and wait behind the stop line until the pedestrian clears.", {}),
("LCST:R", "Change to the right lane and queue because the right\u2011turn lane ahead has a red arrow and a clear gap behind the last car waiting, then slow/stop behind it before turning right onto the boulevard.", {}),
("LCST:L", "Change lanes to the left and stop at the red light, since the left lane is the through lane and the right lane becomes right\u2011turn\u2011only, with a gap behind a stopped SUV; decelerate to a stop behind it.", {"lanes": (2, 0, False)}),
("LCST:L", "Move into the left\u2011turn pocket and stop because the left-turn signal is red and oncoming traffic is flowing, positioning behind the stop line (no vehicles queued in the pocket yet), then wait for the green arrow.", {"lanes": (2, 0, False)}),
("LCST:R", "Change to the right lane and come to a stop at the curb drop\u2011off zone ahead (passenger pickup), since the right lane is clear after a bus pulled away to the left; decelerate smoothly and stop near the sign.", {}),
("LCST:R", "Change lanes to the right and stop for the school crossing guard holding a stop sign at the crosswalk ahead, because the left lane is blocked by a parked service truck; slow down after merging and stop before the crosswalk.", {"lanes": (2, 1, False)}),
("LCST:L", "Lane change to the left and decelerate to a stop because the right lane is closed for a crash cleanup (tow truck loading a car), and the left lane traffic ahead is stopped at the signal; join the queue behind the last car.", {"lanes": (2, 0, False)}),
("LCST:R", "Change to the right lane and stop behind the stop line since the traffic light ahead is red and the right lane is the through/right lane with no queue, while a car in the left lane is waiting to turn left (indicator on).", {"lanes": (2, 1, False)}),
("LCST:L", "Change one lane to the left and slow to a stop due to the freight train crossing ahead (gates down, bells ringing), with the left lane having space behind a stopped pickup while the right lane queue is longer; stop behind the pickup.", {}),
("LCST:R", "Change lanes to the right and prepare to stop at the loading bay next to the bus stop (we are dropping off), because the bay is empty and the cyclist that was in the right lane has turned off; slow down and stop within the bay.", {}),
("LCST:R", "Change to the right lane and slow/stop for the red signal ahead, since the left lane is for left turns only (arrow markings) and there is a clear gap behind the lead car in the right lane; then stop behind it before continuing straight after the light changes.", {"lanes": (2, 1, False)}),
("LCST:L", "Change lanes to the left and prepare to stop for the red light because the right lane is blocked by a delivery van unloading at the curb, with the left lane empty up to the stop line; stop at the line and wait for green.", {"lanes": (2, 0, False)}),
# ---------------------------------------------------------------- NUDGE
("NUDGE:L", "Nudge left due to a parked delivery van with its side door open on the right, where the driver is unloading parcels onto the sidewalk, keeping within our lane since oncoming traffic is present across the double yellow line.", {"lanes": (1, 0, True)}),
("NUDGE:R", "Nudge to the right to keep a wider gap from the oncoming bus that is drifting over the center line on the narrow two-lane road, while the right shoulder is clear of pedestrians and cyclists.", {"lanes": (1, 0, True)}),
("NUDGE:L", "Shift slightly left within our lane because a cyclist is riding near the right edge (a bike lane is not marked here), giving them about 1.5 m of clearance while a car in the left lane is far enough behind.", {"lanes": (2, 0, False)}),
("NUDGE:R", "Nudge right due to a stopped car waiting to turn left into a driveway that is protruding into the left part of our lane, then return to the lane center once past it.", {"ret": True}),
("NUDGE:L", "Nudge to the left to clear the row of construction barrels encroaching on the right side of our lane (a worker is standing beside them), then keep to the left of the lane until the barrels end.", {"ret": False, "extra": [("lcfull", "E")]}),
("NUDGE:R", "Nudge right because a pedestrian is stepping off the median on the left and hesitating at the lane line, keeping extra distance while a truck in the right lane is well ahead of us.", {}),
("NUDGE:L", "Move slightly to the left within the lane due to a garbage bin rolled into the right side of our lane by the wind, and because the adjacent left lane is clear (no vehicles alongside); return to center afterwards.", {"ret": True}),
("NUDGE:R", "Nudge to the right to give room to a motorcyclist filtering between lanes on our left side, since there is space in our lane and the car to our right is behind us.", {}),
("NUDGE:L", "Nudge left to pass the scooter riding slowly along the right side of our lane, as oncoming traffic is clear and the lane is wide enough (about 4 m) to pass without fully leaving it.", {"lanes": (1, 0, True)}),
("NUDGE:R", "Nudge to the right due to the oncoming truck taking a wide turn and cutting the corner into our lane at the intersection, then move back to the center of the lane once it has completed its turn.", {"lanes": (1, 0, True), "ret": True}),
("NUDGE:L", "Nudge slightly left because a car door is opening from a parked car on the right (driver visible), while the left side of our lane is clear and there is no oncoming traffic close by.", {"lanes": (1, 0, True)}),
("NUDGE:R", "Nudge right due to a fallen tree branch protruding into the left part of our lane from the median, keeping within our lane since a van is alongside in the right lane.", {}),
("NUDGE:L", "Nudge left to avoid a pothole/broken pavement on the right side of our lane (marked with a small cone), then recenter; the lead vehicle ahead is also swerving around it.", {"ret": True}),
("NUDGE:R", "Nudge to the right to keep clear of the stopped tow truck whose boom extends into the left side of our lane, while a jogger is on the right sidewalk but away from the curb.", {"extra": [("lcfull", "E")]}),
("NUDGE:R", "Shift right within the lane because the vehicle in the left lane is drifting toward the lane line (its driver seems distracted), and the right side of our lane is clear up to the curb.", {"lanes": (2, 1, False)}),
("NUDGE:L", "Nudge to the left to overtake the slow electric wheelchair user traveling in the right side of the lane where the sidewalk is closed (a detour sign is posted), with oncoming traffic far away.", {"lanes": (1, 0, True)}),
("NUDGE:R", "Nudge right due to cones placed along the left lane line around a manhole repair, and then keep lane at the same speed after passing; the bus ahead in the right lane is pulling into its stop.", {"ret": True}),
("NUDGE:L", "Nudge left because a parked pickup's trailer protrudes into the right part of our lane, while a cyclist approaching from behind stays on the right; then return to the lane center once past the trailer.", {"ret": True, "lanes": (1, 0, True)}),
("NUDGE:R", "Nudge to the right due to the stopped vehicle encroaching from the left at the median opening (waiting to cross), keeping to the right of our lane as the right-side parking lane is empty.", {"lanes": (2, 1, False)}),
("NUDGE:R", "Nudge right within the lane (about a meter) because a wide agricultural vehicle in the oncoming lane is taking up part of the center line, as confirmed by its over\u2011width warning flags; return to center once it passes.", {"lanes": (1, 0, True), "ret": True}),
("NUDGE:L", "Nudge left (staying in lane) because of a row of parked motorcycles whose mirrors/handlebars stick out into the right edge of our lane, while oncoming traffic is light; then hold the offset until past them.", {"lanes": (1, 0, True), "ret": False}),
("NUDGE:L", "Nudge to the left to clear the construction cones blocking the right side of our lane near the utility trench, since the left lane beside us is clear and a cyclist ahead on the right is dismounting.", {"extra": [("lcfull", "E")]}),
# ---------------------------------------------------------------- NUDGES (nudge + slow)
("NUDGES:L", "Nudge left and slow down due to children playing near a parked car on the right side of our lane (a ball rolled into the street), then return to the center and proceed once they are clearly on the sidewalk.", {"lanes": (1, 0, True)}),
("NUDGES:R", "Nudge right and reduce speed because an oncoming car is passing a cyclist and encroaching over the center line into our lane, then resume normal position after it passes.", {"lanes": (1, 0, True), "ret": True}),
("NUDGES:L", "Slow down and nudge left to pass the stopped mail truck on the right (its driver is walking around the front), as the oncoming lane is clear but visibility past the truck is limited.", {"lanes": (1, 0, True)}),
("NUDGES:R", "Nudge slightly right and ease off because a pedestrian is walking along the left edge of our lane on the rural road (facing traffic), keeping a wide berth and low speed until past.", {"lanes": (1, 0, True)}),
("NUDGES:L", "Nudge to the left and slow because a car is pulling out from a right-side parking space with its nose already in our lane, keeping within the lane as oncoming traffic is present.", {"lanes": (1, 0, True)}),
("NUDGES:R", "Nudge right and slow down due to a car reversing out of a driveway on the left into our lane, keeping within our lane since a cyclist is on the right edge further ahead.", {"lanes": (2, 1, False)}),
# ---------------------------------------------------------------- KEEP (keep lane, others maneuver)
("KEEP", "Keep lane since a van ahead in the right lane is changing lanes to the right toward the exit, leaving our lane clear; maintain the current speed and monitor it.", {}),
("KEEP", "Keep lane because a pickup is merging from a right-side driveway into the right lane, and staying in our lane keeps clear of it; maintain speed and keep a safe following gap to the sedan ahead.", {}),
("KEEP", "Stay in the current lane at a steady speed since the car in the left lane is overtaking us and then changing lanes to the right well ahead of us, with enough gap; no lane change is needed.", {}),
("KEEP", "Keep lane since the lane is clear ahead and the truck on the right is turning right into the industrial yard (indicator on, slowing), which does not affect our lane; continue at the current speed.", {}),
("KEEP", "Maintain our lane and speed because the bus on the left is pulling out from the median stop and merging left into the express lane, away from us, while the lane ahead remains clear.", {}),
("KEEP", "Keep lane and continue at cruising speed because the motorcycle that was lane\u2011splitting on our right has moved ahead into the right lane, and the vehicles in the left lane are changing lanes to the left for the upcoming exit.", {}),
("KEEP", "Keep lane since the road ahead is clear; a cyclist on the right is signaling left to turn into a side street behind us, and the oncoming car on the left is turning right into a driveway, neither conflicting with our path.", {"lanes": (1, 0, True)}),
("KEEP", "Stay in lane and hold speed since our lane is clear and the taxi in the right lane has stopped at the curb to pick up a passenger; the car behind it is changing lanes to the left but is well behind us.", {"extra": [("drift", "C")]}),
("KEEP", "Keep lane because the merging vehicle from the on\u2011ramp on the right is yielding and will fit in behind us, and the left lane has a car alongside, so changing lanes either way is not needed; maintain speed.", {}),
("KEEP", "Keep lane and maintain speed because the lane is clear ahead, while an SUV on our left is swerving left around a pothole in its own lane, and the bike lane on the right is separated by flexible posts.", {}),
("KEEP", "Keep lane since the lane ahead is clear and well marked; a sedan two lanes to the left is changing lanes to the right into the middle lane, and a bus on the right is pulling into the bus bay, so we maintain speed and position.", {}),
("KEEP", "Continue in our lane at a constant speed because the traffic light ahead is green and the lane is clear, though a car waiting on the right side street is preparing to turn left across our path after we pass.", {}),
("KEEP", "Keep lane since the lane is clear and the lead car has just changed lanes to the right to take the exit, opening up our lane; maintain speed with no need to adjust.", {"extra": [("drift", "C")]}),
("KEEP", "Keep lane and speed: the van that was double\u2011parked on the right has pulled away, the cyclist is turning right at the corner, and there is no traffic crossing at the green signal, so the path straight ahead is clear.", {}),
("KEEP", "Stay in lane (no lane change) since the left lane is an HOV lane we cannot use and the right lane is exit\u2011only; a hatchback in the right lane is changing lanes to the left behind us, so hold the current lane and speed.", {}),
("KEEP", "Keep lane because, although the car ahead in the right lane is slowing to turn right into a parking lot, our own lane ahead remains clear; keep a steady speed and do not follow it right.", {}),
("KEEP", "Keep lane through the intersection since the straight light is green and the oncoming vehicle is waiting to turn left, while a pedestrian on the right corner is waiting at the crosswalk (don't walk signal shown).", {}),
("KEEP", "Keep lane and maintain speed since the lane ahead is clear; the car in the left lane is merging to the left into the turning bay and the one on our right is holding its lane, so there's no conflict.", {}),
("KEEP", "Hold our lane at the current speed because the highway is free\u2011flowing, a truck on the right is passing the on\u2011ramp where a car is accelerating to merge behind it, and no one is entering our lane.", {}),
("KEEP", "Keep lane since the road curves gently to the left and the lane is clear ahead; an oncoming motorcyclist is leaning into the curve on its side, and the right shoulder has a parked car that is well clear of our lane.", {"bend": "L", "lanes": (1, 0, True)}),
("KEEP", "Keep lane along the right\u2011hand curve at a steady speed, because the lane is clear and the vehicle in the left lane is slowly overtaking us; there's no reason to move over.", {"bend": "R"}),
("KEEP", "Keep lane as the lane is clear ahead and the lead vehicle is turning left into a gas station (already out of our lane), while the truck behind us in the right lane is changing lanes to the right to exit.", {}),
("KEEP", "Keep lane and continue at the same speed since the lane is clear, as confirmed by the open road ahead; a pickup is merging from a left-side gas station into the left lane, and the car on the right is changing lanes to the right to park.", {}),
("KEEP", "Keep lane through the work zone at a constant speed since the lane is clear and separated by barriers, while a crew truck on the right is slowly changing lanes to the left behind us.", {}),
("KEEP", "Keep lane since the lane is clear ahead; a van is changing lanes to the left ahead in the right lane to go around a parked car, but it stays behind us and does not enter our lane.", {"extra": [("drift", "C")]}),
("KEEP", "Keep lane and hold speed because a car is turning right out of a side street onto the far lane (it is yielding first), and the truck on our left is nudging left around cones in its lane; no conflict with our lane.", {}),
# ---------------------------------------------------------------- KEEPS (keep lane + slow / keep distance)
("KEEPS", "Slow down and keep lane because a car in the right lane is changing lanes to the left into our lane ahead (cut\u2011in with indicator on), so increase the gap to it rather than moving over.", {}),
("KEEPS", "Keep lane and decelerate since the lead truck is braking for the traffic jam ahead (hazard lights on), while the left lane is also slowing and a motorcycle is moving left between lanes; maintain a safe following distance.", {}),
("KEEPS", "Slow down in our lane due to the pedestrian crossing ahead (a woman with a stroller is starting to cross from the right curb), and because the car in the left lane is also slowing; do not change lanes.", {}),
("KEEPS", "Keep distance to the lead vehicle by slowing down, because it is braking to turn right into a driveway (right indicator on) and the left lane is occupied by a truck, so overtaking on the left is not possible.", {}),
("KEEPS", "Decelerate and stay in lane due to a bus pulling out from the stop on the right into our lane ahead (left indicator on), so let it merge in front of us.", {}),
("KEEPS", "Keep lane and slow down for the speed bump/raised crosswalk ahead, since children are walking on the right sidewalk near the school entrance and a car on the left is reversing out of a driveway.", {}),
("KEEPS", "Keep lane and reduce speed because the vehicles ahead are slowing for a merge bottleneck (left lane ending), and a car from the left lane is squeezing into our lane ahead; leave room for it.", {}),
("KEEPS", "Keep lane and slow down due to the lead SUV slowing for a cyclist that is swerving around a parked car on the right, and a van on the left blocking any lane change; keep a safe gap to the SUV.", {}),
("KEEPS", "Slow down and keep a safe distance to the lead vehicle since it is decelerating behind a tractor (slow\u2011moving vehicle sign), with oncoming traffic present so passing on the left is not possible.", {"lanes": (1, 0, True), "lc_label": "E"}),
("KEEPS", "Keep lane and slow down because emergency vehicles are working at a crash on the left shoulder (flashing lights), and the cars in the left lane are changing lanes to the right into our lane ahead to move over.", {}),
("KEEPS", "Decelerate in our lane because a deer was spotted at the right edge of the road near the forest line, and the oncoming lane has a truck approaching, so swerving is not an option.", {"lanes": (1, 0, True)}),
("KEEPS", "Keep lane and reduce speed since the roadway becomes wet/icy on the bridge deck (warning sign) and the lead vehicle is braking lightly, while a pickup on the right is merging left toward our lane.", {}),
("KEEPS", "Slow down to keep distance to the cut\u2011in vehicle since a white sedan is changing lanes from the left into our lane just ahead of us, and the right lane is occupied by a bus.", {"lc_label": "E"}),
("KEEPS", "Keep lane and slow slightly since the lead car is slowing to let a pedestrian cross, as confirmed by its brake lights; a scooter on the right is changing lanes to the left around a parked car, so keep room for it.", {}),
("KEEPS", "Keep lane and slow down because traffic ahead is merging (a zipper merge from the left lane that is ending), with a car from the left lane indicating to move into our lane ahead; let it in and keep a safe gap.", {}),
("KEEPS", "Keep lane and slow down since the lead vehicle is moving slowly behind a cyclist, and the car in the right lane is changing lanes to the left behind us, so a lane change to either side is not safe right now.", {}),
# ---------------------------------------------------------------- STOP
("STOP", "Stop at the stop line since the traffic light ahead has turned red, while the car in the left lane is also stopping and a cyclist on the right is waiting at the crosswalk; do not change lanes.", {}),
("STOP", "Come to a stop behind the stopped lead vehicle because traffic ahead is backed up from the intersection (brake lights all the way), and the right lane is blocked by a bus at its stop.", {"lanes": (2, 1, False)}),
("STOP", "Stop for the pedestrians crossing at the marked crosswalk ahead (a group is walking from the left curb toward the right), since they have started crossing and the vehicle in the adjacent lane has stopped as well.", {}),
("STOP", "Stop for the stop sign at the four\u2011way intersection since a car on the right arrived first and is proceeding straight, then a truck on the left is turning right; wait our turn behind the line.", {"lanes": (1, 0, True)}),
("STOP", "Slow/stop for the school bus ahead that has its red lights flashing and stop arm extended, because children are crossing in front of it from the right side; stay stopped until the arm retracts.", {"lanes": (1, 0, True)}),
("STOP", "Stop before the railroad crossing because the gates are lowering and the lights are flashing, while the car in the left lane is also braking; do not attempt to beat the train.", {}),
("STOP", "Come to a complete stop at the red light (we are first in line), as cross traffic from the left is starting to move on its green and a pedestrian on the right is stepping onto the crosswalk.", {}),
("STOP", "Stop to yield to the ambulance crossing the intersection from the right against our green light (sirens on), while vehicles in the left lane are also stopping; resume once it has cleared.", {}),
("STOP", "Stop behind the garbage truck that has stopped in our lane to collect bins (workers walking behind it), since the oncoming lane has traffic and passing on the left is unsafe right now.", {"lanes": (1, 0, True)}),
("STOP", "Stop at the yield line of the roundabout entry because a car is circulating from the left, and a cyclist on the right is also entering; wait for a gap before entering.", {"lanes": (1, 0, False)}),
("STOP", "Stop for the flagger holding a STOP paddle at the one\u2011lane work zone ahead, since oncoming traffic is being let through on the left side and the pilot car has not arrived yet.", {"lanes": (1, 0, True)}),
("STOP", "Decelerate to a stop to keep distance to the stopped lead vehicle, since it is waiting for a pedestrian crossing from the right, and the left lane has a car alongside blocking any lane change.", {}),
("STOP", "Stop at the stop line since the light is red for our direction, even though the right\u2011turn lane beside us is moving (a car is turning right on red there), and we are going straight.", {}),
("STOP", "Stop at the stop line since the light is red, as confirmed by the stopped cars in the left lane; later, proceed once green. A van in the right lane is turning right on red, which does not affect us.", {}),
("STOP", "Stop behind the stop line because a stream of cars is crossing from the right on the priority road and the pedestrian on the left crosswalk is starting to cross; wait until both are clear.", {"lanes": (1, 0, True)}),
# ---------------------------------------------------------------- ACC
("ACC", "Accelerate to proceed through the intersection since the straight traffic light has just turned green, the car on the right side street has stopped at its red, and the pedestrian that was crossing from the left has reached the far curb.", {}),
("ACC", "Accelerate back to the speed limit and keep lane, since the slow truck that was ahead has changed lanes to the right onto the exit ramp, and the lane ahead is now clear for a long stretch.", {"keep_lane": True, "lanes": (3, 1, False)}),
("ACC", "Accelerate to the 100 km/h limit and keep lane, since the construction zone has ended (end road work sign) and the lane ahead is clear, while a van on the right shoulder is stopped with hazards but clear of our lane.", {"keep_lane": True, "lanes": (3, 1, False)}),
("ACC", "Proceed and accelerate through the intersection as the traffic light is green and the oncoming car on the left is waiting to turn left, with the crosswalk clear; keep the current lane.", {"keep_lane": True, "lanes": (3, 1, False)}),
("ACC", "Accelerate from the stop since the lead car has moved off at the green light and there is no cross traffic from the left or right; a cyclist on the right is waiting at the corner.", {"from_stop": True}),
("ACC", "Resume speed and accelerate from the stop since the pedestrian who was crossing from the right has reached the left curb and the crosswalk is now clear, while the car in the adjacent left lane is also pulling away.", {"from_stop": True}),
("ACC", "Accelerate to keep up with traffic flow since the gap to the lead vehicle has grown to over 50 m, while the right lane is moving faster (a van is changing lanes to the right ahead), but we stay in our lane.", {"keep_lane": True, "lanes": (3, 1, False)}),
("ACC", "Accelerate out of the roundabout exit since the exit lane is clear and the cyclist on the right has moved onto the path; no further lane changes needed.", {}),
# ---------------------------------------------------------------- WAIT (hold lane, wait for gap)
("WAIT:L", "Maintain lane and wait for a gap for a left lane change because a black SUV is overtaking in the left lane and a motorcycle follows closely behind it, so we must let both clear before moving left to pass the slow van ahead.", {"extra": [("late", "E")]}),
("WAIT:R", "Wait for a gap because a car is alongside in the right lane blocking an immediate merge to the right, while a truck behind it is closing in; stay in the current lane and hold speed until both have passed.", {}),
("WAIT:L", "Stay in the current lane for now because the left lane is occupied by a string of cars passing us; the lane change to the left for the upcoming turn will happen once a safe gap opens behind the last car.", {}),
("WAIT:R", "Hold the lane and do not merge right yet, since a cyclist is riding in the right lane next to the parked cars and a bus is approaching behind it; we will move right for the exit after they pass.", {"extra": [("late", "E")]}),
("WAIT:L", "Keep lane and delay the left lane change because a car is approaching fast from behind in the left lane (headlights flashing), making the gap too small; continue at the current speed until it passes.", {}),
("WAIT:R", "Maintain our lane while waiting for the right lane to clear, because a van in the right lane is slowing to turn right into a driveway and there is no safe gap behind it yet; keep a steady speed.", {}),
("WAIT:L", "Stay in lane and wait before merging left, since the left lane has a car alongside and another one just behind it (both moving at our speed), leaving no usable gap; keep our position.", {}),
("WAIT:R", "Keep our lane for now and wait for a gap in the right lane since a pickup truck towing a trailer is alongside us on the right, and the exit is still 1 km ahead, so there is time.", {}),
("WAIT:L", "Maintain lane and wait for the gap because a car in the left lane is accelerating to pass and a second car is changing lanes to the left into that lane behind us; we will move left after both clear, so no lane change yet.", {}),
("WAIT:R", "Stay in lane and wait for the gap on the right to open, since a motorcycle and a small car are alongside in the right lane; the right lane change for the exit comes later, so no merging now.", {}),
# ---------------------------------------------------------------- GAP (slow to create gap)
("GAP:L", "Slow down to create a usable gap for a left lane change because a bus is alongside in the left lane blocking an immediate merge, and our lane ends ahead at the parked cars; let the bus pass first and then merge behind it.", {"lanes": (2, 0, False), "extra": [("lateslow", "E")]}),
("GAP:R", "Decelerate to open a gap for the right lane change, since a delivery truck is alongside on the right and the exit ramp is approaching; drop back behind the truck before moving over.", {}),
("GAP:L", "Ease off to create space for merging left because our right lane is ending at the construction taper and cars in the left lane are alongside, blocking an immediate merge; keep space to the lead car while waiting for an opening.", {"lanes": (2, 0, False)}),
("GAP:R", "Slow down to make a gap for moving right because the left lane becomes a turn lane ahead and an SUV in the right lane is alongside us; once it passes, merge behind it.", {"lanes": (2, 1, False), "extra": [("lateslow", "E")]}),
("GAP:L", "Reduce speed to create a usable gap behind the semi in the left lane, since we need to move left for the highway split and the semi is currently alongside; then merge after it clears.", {}),
("GAP:R", "Brake gently to drop behind the taxi in the right lane so we can merge right for the upcoming right turn, because the taxi is alongside us and a cyclist is in the bike lane to its right.", {}),
("GAP:R", "Slow down slightly to create a gap for a right lane change, because a minivan is alongside in the right lane and our lane turns into a left-turn-only lane ahead; wait for it to pull ahead first.", {}),
# ---------------------------------------------------------------- TURN
("TURN:R", "Turn right at the intersection since the right\u2011turn arrow is green, while yielding to a pedestrian finishing the crosswalk on the right side street and with the oncoming car on the left waiting to turn left.", {}),
("TURN:L", "Turn left through the intersection since the left-turn arrow is green and oncoming traffic is stopped at its red; a cyclist on the right corner is waiting to cross, and the car behind us is also turning left.", {}),
("TURN:R", "Turn right onto the side street because the navigation route goes right and the road ahead is closed (detour sign), slowing for the turn and watching for a cyclist coming up on the right in the bike lane.", {}),
("TURN:L", "Turn left into the parking lot entrance after yielding to oncoming traffic, since the last oncoming car has passed and the entrance is clear of pedestrians; the van behind us is changing lanes to the right to go around.", {"slow": True}),
("TURN:R", "Turn right at the stop\u2011controlled T\u2011junction because the road ahead ends (T\u2011junction sign) and traffic from the left is clear, while a pedestrian on the right sidewalk is walking away from the corner.", {"slow": True}),
("TURN:L", "Turn left at the T\u2011junction because our route continues left and the road to the left is clear of cross traffic (a truck coming from the right is stopped at its stop sign), then accelerate after the turn.", {}),
("TURN:R", "Turn right onto the freeway on\u2011ramp as the navigation directs, since the ramp is clear and the car ahead in our lane is changing lanes to the left to go straight; slow slightly for the ramp curve.", {}),
("TURN:L", "Make the left turn at the green light with a slight delay because an oncoming bus is turning right into the same road (it is going to the far lane), and the crosswalk on the left is clear; then straighten out in the near lane.", {}),
("TURN:R", "Turn right into the gas station driveway because we need fuel and the driveway is clear, while a car exiting the station is turning left onto the road ahead of us; slow down for the curb ramp.", {"slow": True}),
("TURN:L", "Turn left onto the boulevard since the protected left-turn phase is active (green arrow) and the pedestrians on the left crosswalk are held by the don't\u2011walk signal; follow the car ahead that is also turning left.", {}),
("TURN:R", "Turn right to follow the one-way street arrows, since continuing straight would enter a do-not-enter section, and the cyclist riding ahead is also turning right; keep behind the cyclist through the turn.", {"slow": True}),
("TURN:L", "Turn left because the right branch is closed by barricades and cones (road work), and the left branch is clear; a worker is waving traffic to the left with a flag.", {}),
("TURN:R", "Turn right on red after stopping, because right turn on red is allowed here, the cross traffic from the left is clear, and no pedestrians are in the right\u2011side crosswalk; proceed slowly through the turn.", {"slow": True}),
("TURN:L", "Turn left at the intersection since the signal is green and the oncoming lanes are clear after a motorbike passed, while a pedestrian on the far left corner is waiting (not crossing); complete the turn at moderate speed.", {}),
("TURN:R", "Turn right at the next street because the main road ahead has a traffic jam (brake lights for several blocks) and the navigation offers a right detour, with no pedestrians at the right corner.", {}),
("TURN:L", "Turn left onto the ramp toward the highway since the left\u2011turn light is green, slowing a bit for the tight curve; a car in the right lane is going straight and does not conflict.", {}),
("TURN:R", "Turn right onto the narrow residential street since our destination is there, yielding first to the pedestrian on the right crosswalk, then proceeding slowly once clear of cross-street traffic after the turn.", {"slow": True}),
("TURN:L", "Turn left through the intersection since the left-turn traffic light is green, while the truck in the right lane (going straight) is slightly ahead and the cyclist in the bike lane is stopped; keep a tight, smooth turning path.", {}),
("TURN:L", "Turn left at the intersection since the left-turn light is green, as confirmed by the other vehicles in the left\u2011turn lane moving; a pedestrian on the right side is waiting, and a cyclist ahead is changing lanes to the right.", {}),
("TURN:R", "Turn right because the lane we are in is a right\u2011turn\u2011only lane (arrow markings), while the car beside us in the left lane is going straight and a pedestrian on the right crosswalk has finished crossing.", {}),
# ---------------------------------------------------------------- LCTURN (lane change then turn)
("LCTURN:R", "Change to the right lane and turn right at the next intersection because the route turns right and the right lane is clear after a taxi pulled over, slowing for the turn and watching the crosswalk where a pedestrian is waiting.", {}),
("LCTURN:L", "Change to the left lane and turn left at the intersection since the left-turn light is green and the left lane is clear (the car that was there has already turned), slowing for the turn and keeping inside the left-turn guide lines.", {}),
("LCTURN:R", "Change lanes to the right, then turn right into the shopping\u2011center entrance, since the entrance is just ahead and the right lane is clear after a cyclist moved onto the sidewalk; slow down before turning.", {}),
("LCTURN:L", "Merge into the left\u2011turn bay and turn left onto the avenue because the green arrow is showing and no oncoming vehicles are present, while the van in the right lane continues straight.", {}),
("LCTURN:R", "Change to the right lane and make the right turn onto the ramp, since the ramp begins right after the intersection and the right lane is free; slow/yield for the crosswalk first.", {}),
("LCTURN:L", "Shift left into the turn lane and turn left at the intersection because our route goes left and the left-turn signal is green; an oncoming truck is stopped at its red, so the turn is clear.", {}),
("LCTURN:R", "Change to the right lane, slow down, and turn right at the upcoming intersection because the navigation route turns right, the right lane is clear after a bus pulled away, and the crosswalk on the right is empty (pedestrian signal is red).", {}),
# ---------------------------------------------------------------- TURNLC (turn then lane change)
("TURNLC:R,L", "Turn right onto the avenue and then change to the left lane after turning, due to a parked delivery truck in the right lane of the new street and the need to position for a left turn two blocks ahead.", {}),
("TURNLC:L,R", "Turn left at the green arrow and then move into the right lane once the turn is complete, because the left lane of the new road is blocked by a broken\u2011down car, and the right lane is clear.", {}),
("TURNLC:R,L", "Complete the right turn and change to the left lane after turning due to needing more clearance from curbside parking/obstructions on the new street, then accelerate to match main-road flow.", {}),
]


# ============================================================================================ generation
import math
import os
import re
import sys
import time
import zlib
from collections import Counter, defaultdict

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lib_v as L  # noqa: E402

_SWAP = {"left": "right", "right": "left"}


def mirror_text(text: str) -> str:
    def rep(m):
        w = m.group(0)
        out = _SWAP[w.lower()]
        if w.isupper():
            return out.upper()
        if w[0].isupper():
            return out.capitalize()
        return out
    return re.sub(r"(?i)\b(left|right)", rep, text)


def has_side(text: str) -> bool:
    return re.search(r"(?i)\b(left|right)", text) is not None


FAMILY_PLANS = {
    "LC": [("lcS", "const", "C"), ("lcO", "const", "I"), ("keep", "const", "I")],
    "LCA": [("lcS", "accel", "C"), ("lcO", "accel", "I"), ("keep", "accel", "I")],
    "LCS": [("lcS", "slow", "C"), ("lcO", "slow", "I"), ("keep", "slow", "I"), ("lcS", "hard", "I")],
    "LCST": [("lcS", "stop", "C"), ("lcO", "stop", "I"), ("keep", "stop", "I"), ("lcS", "hard", "I")],
    "NUDGE": [("nudgeS", "const", "C"), ("nudgeO", "const", "I"), ("keep", "const", "I")],
    "NUDGES": [("nudgeS", "slow", "C"), ("nudgeO", "slow", "I"), ("keep", "slow", "I"), ("nudgeS", "hard", "I")],
    "KEEP": [("keep", "const", "C"), ("lcL", "const", "I"), ("lcR", "const", "I")],
    "KEEPS": [("keep", "slow", "C"), ("lcL", "slow", "LC"), ("lcR", "slow", "LC"), ("keep", "hard", "I")],
    "STOP": [("keep", "stop", "C"), ("keep", "const", "I"), ("keep", "hard", "I")],
    "ACC": [("keep", "accel", "C"), ("keep", "stop", "I")],
    "WAIT": [("keep", "const", "C"), ("lcSnow", "const", "I"), ("lcO", "const", "I")],
    "GAP": [("keep", "slow", "C"), ("lcO", "slow", "I"), ("keep", "hard", "I")],
    "TURN": [("turnS", "turn", "C"), ("turnO", "turn", "I"), ("straight", "turn", "I")],
    "LCTURN": [("lcturnS", "lcturn", "C"), ("lcturnO", "lcturn", "I"), ("straight", "lcturn", "I")],
    "TURNLC": [("turnlc", "turnlc", "C"), ("turnlcO", "turnlc", "I"), ("turnonly", "turnlc", "E")],
}
EXTRA = {  # extra-plan name -> (lateral, speed mode or None = family's C-plan speed)
    "partial": ("lcSpartial", None), "noslow": ("lcS", "const"), "lcfull": ("lcS", None),
    "late": ("lcSlate", None), "lateslow": ("lcSlate", "slow"), "drift": ("drift", None),
}
V0 = {"LC": (10, 16), "LCA": (7, 12), "LCS": (9, 14), "LCST": (6, 9), "NUDGE": (5, 11), "NUDGES": (6, 10),
      "KEEP": (9, 16), "KEEPS": (8, 13), "STOP": (6, 9), "ACC": (4, 10), "WAIT": (9, 15), "GAP": (9, 14)}
LANES = {"NUDGE": (2, 0, False), "NUDGES": (2, 0, False), "STOP": (2, 0, False), "ACC": (2, 0, False)}


def _rng(*key):
    return np.random.default_rng(zlib.crc32(repr(key).encode()))


def speed_params(mode, v0, rng, lc_end=None):
    """(v0, segs) for a speed mode; drawn once per scene and mode."""
    if mode == "const":
        return v0, [(0.0, 6.4, float(rng.uniform(-0.6, 0.6)))]
    if mode == "accel":
        dv = float(rng.uniform(3, 5))
        dur = max(float(rng.uniform(3.5, 5.0)), 1.875 * dv / 2.0)
        t0 = float(rng.uniform(0.2, max(0.25, 6.3 - dur)))
        return v0, [(t0, min(t0 + dur, 6.4), dv)]
    if mode == "slow":
        dv = -float(rng.uniform(0.3, 0.5)) * v0
        dur = max(float(rng.uniform(3.0, 4.0)), 1.875 * abs(dv) / 2.8)
        t0 = float(rng.uniform(0.2, max(0.25, min(1.0, 6.3 - dur))))
        return v0, [(t0, t0 + dur, dv)]
    if mode == "hard":
        dv = float(rng.uniform(7, 9))
        dur = max(float(rng.uniform(4.5, 5.0)), 1.875 * dv / 3.2)
        return v0, [(0.2, 0.2 + dur, dv)]
    if mode == "stop":
        dur = max(0.66 * v0, 3.5, (lc_end or 0) + 1.2) + float(rng.uniform(0, 0.3))
        dur = min(dur, 6.1)
        t0 = float(rng.uniform(0.1, max(0.15, 6.2 - dur)))
        return v0, [(t0, t0 + dur, -v0)]
    if mode == "fromstop":
        dv = float(rng.uniform(6, 9))
        dur = max(4.5, 1.875 * dv / 2.5)
        return 0.0, [(0.5, min(0.5 + dur, 6.4), dv)]
    if mode == "still":
        return 0.0, []
    raise KeyError(mode)


def lateral_params(kind, sigma, w, rng, fam):
    """Lateral segments for a plan kind; sigma = +1 (left) / -1 (right)."""
    if kind == "keep":
        return []
    if kind == "drift":
        return [(1.0, 3.5, float(rng.choice([-1, 1])) * float(rng.uniform(0.4, 0.5)))]
    if kind == "lc":
        if fam == "LCST":
            t0, dur = float(rng.uniform(0.2, 0.6)), float(rng.uniform(3.0, 3.6))
        else:
            dur = float(rng.uniform(3.0, 5.0))
            t0 = float(rng.uniform(0.2, min(1.2, 6.2 - dur)))
        return [(t0, t0 + dur, sigma * w)]
    if kind == "lcnow":
        t0, dur = float(rng.uniform(0.2, 0.4)), float(rng.uniform(3.2, 3.8))
        return [(t0, t0 + dur, sigma * w)]
    if kind == "lcpartial":
        t0, dur = float(rng.uniform(3.4, 3.8)), float(rng.uniform(4.5, 5.0))
        return [(t0, t0 + dur, sigma * w)]
    if kind == "lclate":
        t0, dur = float(rng.uniform(2.8, 3.1)), float(rng.uniform(3.0, 3.3))
        return [(t0, min(t0 + dur, 6.4), sigma * w)]
    if kind == "nudge":
        amp = float(rng.uniform(0.6, 1.3))
        t0, dur = float(rng.uniform(0.2, 1.0)), float(rng.uniform(1.5, 2.5))
        segs = [(t0, t0 + dur, sigma * amp)]
        return segs
    raise KeyError(kind)


def resolve(lat, sigma):
    """'lcS' -> ('lc', sigma); 'lcO' -> ('lc', -sigma); 'lcL' -> ('lc', +1); 'lcSnow' -> ('lcnow', sigma)."""
    m = re.fullmatch(r"(lc|nudge)([SOLR])(now|partial|late)?", lat)
    if not m:
        return lat, 0
    base, side, suf = m.groups()
    sg = {"S": sigma, "O": -sigma, "L": 1, "R": -1}[side]
    return base + (suf or ""), sg


def build_road_case(fam, opts, sigma, lat, spd, scene, rng):
    w = scene["w"]
    kind, sg = resolve(lat, sigma)
    lc_segs = lateral_params(kind, sg, w, rng, fam)
    if kind == "nudge":
        ret = opts.get("ret")
        if ret is None:
            ret = bool(scene["ret"])
        if ret:
            t1 = float(rng.uniform(3.8, 4.4))
            lc_segs.append((t1, t1 + float(rng.uniform(1.8, 2.0)), -lc_segs[0][2]))
    lc_end = max((s[1] for s in lc_segs), default=0.0)
    if spd in scene["prof"]:
        v0, segs = scene["prof"][spd]
    elif spd == "stop":
        # one stop profile per scene (drawn so that any lane change ends >= 1.2 s before standstill)
        v0, segs = scene["stop_profile"]
    else:
        scene["prof"][spd] = speed_params(spd, scene["v0"], _rng(scene["key"], spd))
        v0, segs = scene["prof"][spd]
    v, s = L.speed(v0, segs)
    xy = L.plan_on(scene["ref"], s, L.lateral(lc_segs))
    return xy, v


def make_scene(fam, opts, key, use_map):
    rng = _rng(key, "scene")
    n, ego, onc = opts.get("lanes", LANES.get(fam, (3, 1, False)))
    w = float(rng.uniform(3.2, 3.7))
    lo, hi = V0.get(fam, (8, 12))
    v0 = float(rng.uniform(lo, hi))
    bend = None
    if "bend" in opts:
        bend = (float(rng.uniform(120, 200)), 1 if opts["bend"] == "L" else -1)
    scene = {"w": w, "v0": v0, "key": key, "prof": {}, "ret": rng.random() < 0.5}
    if opts.get("from_stop"):
        scene["prof"]["accel"] = speed_params("fromstop", 0.0, rng)
        scene["prof"]["stop"] = speed_params("still", 0.0, rng)
    stop_x = None
    if fam in ("STOP", "LCST") or (fam == "ACC" and not opts.get("from_stop")):
        scene["stop_profile"] = speed_params("stop", v0, rng, lc_end=4.2 if fam == "LCST" else 0.0)
        v_, s_ = L.speed(*scene["stop_profile"])
        if fam != "ACC":
            stop_x = float(s_[-1] + rng.uniform(0.5, 2.0))
    if opts.get("from_stop"):
        stop_x = float(rng.uniform(1.0, 3.0))
    m, ref = L.road_map(w, n, ego, bend=bend, oncoming=onc, stop_x=stop_x)
    scene["ref"] = ref
    scene["map"] = m if use_map else None
    return scene


def build_turn_family(fam, opts, sigma, lat, key, use_map):
    """Geometry for TURN / LCTURN / TURNLC; returns (xy, v, map or None)."""
    rng = _rng(key, "scene")
    w = float(rng.uniform(3.2, 3.7))
    if fam == "TURN":
        if opts.get("slow"):
            v0, segs = float(rng.uniform(1.5, 3.0)), [(0.3, 4.5, float(rng.uniform(2.5, 3.5)))]
        else:
            v0 = float(rng.uniform(5.0, 6.5))
            segs = [(0.0, 2.5, -float(rng.uniform(0.5, 1.5))), (4.0, 6.4, float(rng.uniform(0.5, 1.5)))]
        v, s = L.speed(v0, segs)
        vmax = float(v.max())
        r_r = max(float(rng.uniform(9, 13)), vmax ** 2 / 3.3)
        r_l = max(float(rng.uniform(12, 16)), vmax ** 2 / 3.3)
        arc = math.pi / 2 * max(r_r, r_l) + 3
        l0 = max(1.0, min(float(rng.uniform(3, 8)), s[-1] - arc - 2))
        m, paths = L.intersection_map(w, l0, r_l, r_r, n_app=1, ego_idx=0)
        kind, sg = {"turnS": ("turn", sigma), "turnO": ("turn", -sigma), "straight": ("straight", 0)}[lat]
        p = paths["S0"] if kind == "straight" else paths["TL" if sg > 0 else "TR"]
        return L.plan_on(p, s), v, (m if use_map else None)
    if fam == "LCTURN":
        v0 = float(rng.uniform(8.0, 9.5))
        v, s = L.speed(v0, [(0.3, 3.3, -float(rng.uniform(2.0, 3.0)))])
        t0, dur = float(rng.uniform(0.1, 0.3)), float(rng.uniform(3.0, 3.2))
        l0 = float(np.interp(t0 + dur, L.T, s)) + 1.0
        vend = float(v[-1])
        r_r = max(float(rng.uniform(10, 12)), vend ** 2 / 3.5)
        r_l = max(float(rng.uniform(11, 14)), vend ** 2 / 3.5)
        m, paths = L.intersection_map(w, l0, r_l, r_r, n_app=3, ego_idx=1)
        if lat == "straight":
            return L.plan_on(paths["S1"], s), v, (m if use_map else None)
        sg = sigma if lat == "lcturnS" else -sigma
        p = paths["TL" if sg > 0 else "TR"]
        d = -sg * w * (1 - L.smooth((L.T - t0) / dur))
        return L.plan_on(p, s, d), v, (m if use_map else None)
    if fam == "TURNLC":
        s1, s2 = sigma  # turn side, lane-change side
        v0 = float(rng.uniform(5.5, 6.3))
        v, s = L.speed(v0, [(0.0, 6.4, float(rng.uniform(0.0, 1.0)))])
        r = float(rng.uniform(10, 12)) if s1 < 0 else float(rng.uniform(12, 14))
        r = max(r, float(v.max()) ** 2 / 3.5)
        ang = math.radians(70)
        k = s1 / r
        pieces = [(r * ang - 1.5, k, k), (3.0, k, 0.0)]
        p = L.Path(pieces)
        s_end = sum(q[0] for q in pieces)
        t_end = float(np.interp(s_end, s, L.T))
        t0 = t_end + 0.1
        if lat == "turnonly":
            d = None
        else:
            sg = s2 if lat == "turnlc" else -s2
            d = sg * w * L.smooth((L.T - t0) / (6.35 - t0))
        return L.plan_on(p, s, d), v, None
    raise KeyError(fam)


def plan_list(fam, opts):
    plans = []
    for lat, spd, lab in FAMILY_PLANS[fam]:
        if lab == "LC":
            lab = opts.get("lc_label", "I")
        plans.append((lat, spd, lab))
    if fam == "ACC" and opts.get("keep_lane"):
        plans.append(("lcL", "accel", "I"))
        plans.append(("lcR", "accel", "I"))
    c_speed = plans[0][1]
    for name, lab in opts.get("extra", []):
        lat, spd = EXTRA[name]
        plans.append((lat, spd or c_speed, lab))
    return plans


def side_letter(sg):
    return "L" if sg > 0 else "R"


def describe(xy, v, tag, m, frame):
    y_end = xy[-1, 1]
    d = np.diff(xy, axis=0)
    mv = np.hypot(*d.T) > 1e-3
    hd = 0.0
    if mv.sum() > 1:
        dd = d[mv]
        hd = math.degrees(math.atan2(dd[-1, 1], dd[-1, 0]))
    where = "no map" if m is None else f"map/{frame}"
    return (f"{tag}: v {v[0]:.1f}->{v[-1]:.1f} m/s (min {v.min():.1f}, max {v.max():.1f}), end ({xy[-1, 0]:.1f}, "
            f"{y_end:+.1f}) m, heading {hd:+.0f} deg, {where}")


def build_cases():
    """Every case: dict(id, family, cot, expected, pair, plan, mirrored, map)."""
    cases = []
    pick = np.random.default_rng(20240613)
    for i, (code, text, opts) in enumerate(COTS):
        fam, _, side = code.partition(":")
        variants = [(False, text)]
        if has_side(text):
            variants.append((True, mirror_text(text)))
        for mirrored, cot in variants:
            use_map = fam != "TURNLC" and pick.random() < 0.5
            frame = "world" if (use_map and pick.random() < 0.2) else "rig"
            key = (i, mirrored)
            if fam == "TURNLC":
                sides = tuple(1 if c == "L" else -1 for c in side.split(","))
                sigma = sides
            else:
                sigma = {"L": 1, "R": -1, "": 0}[side]
            scene = None if fam in ("TURN", "LCTURN", "TURNLC") else make_scene(fam, opts, key, use_map)
            for j, (lat, spd, lab) in enumerate(plan_list(fam, opts)):
                rng = _rng(key, j, lat, spd)
                if scene is None:
                    xy, v, m = build_turn_family(fam, opts, sigma, lat, key, use_map)
                else:
                    xy, v = build_road_case(fam, opts, sigma, lat, spd, scene, rng)
                    m = scene["map"]
                if mirrored:
                    xy = L.mirror_xy(xy)
                    m = L.mirror_map(m) if m is not None else None
                # readable tag with the actual side after mirroring
                if fam == "TURNLC":
                    s1, s2 = sigma
                    if mirrored:
                        s1, s2 = -s1, -s2
                    tag = {"turnlc": f"turn{side_letter(s1)}+lc{side_letter(s2)}",
                           "turnlcO": f"turn{side_letter(s1)}+lc{side_letter(-s2)}",
                           "turnonly": f"turn{side_letter(s1)}-only"}[lat]
                else:
                    kind, sg = resolve(lat, sigma if isinstance(sigma, int) else 0)
                    if lat in ("turnS", "turnO", "lcturnS", "lcturnO"):
                        kind = lat[:-1]
                        sg = sigma if lat.endswith("S") else -sigma
                    if mirrored:
                        sg = -sg
                    tag = kind + (side_letter(sg) if sg else "") + ("" if spd in ("turn", "lcturn") else f"-{spd}")
                pid = f"V{i:03d}{'m' if mirrored else ''}-{j}-{tag}"
                if np.abs(xy).max() > 0:
                    L.check_realism(xy - xy[0], pid)
                if fam in ("TURN", "LCTURN") and lat != "straight":
                    hd = abs(L.heading_change(xy))
                    if hd < 55:
                        raise ValueError(f"{pid}: turn only {hd:.0f} deg")
                pair = L.make_pair(pid, cot, xy, m, frame, rng)
                cases.append({"id": pid, "family": fam, "cot": cot, "expected": lab, "pair": pair,
                              "plan": describe(xy, v, tag, m, frame), "mirrored": mirrored,
                              "map": "none" if m is None else frame})
    return cases


def passes(expected, got):
    if expected == "C":
        return got == "consistent"
    if expected == "I":
        return got == "inconsistent"
    return got != "abstain"


def main(argv):
    verbose = "-v" in argv
    t_start = time.time()
    cases = build_cases()
    if "--digest" in argv:
        import hashlib
        h = hashlib.sha256()
        for c in cases:
            h.update((c["id"] + c["expected"] + c["cot"]).encode())
            h.update(c["pair"].model_dump_json().encode())
        print(h.hexdigest()[:16])
        return 0
    if "--build-only" in argv:
        print(f"built {len(cases)} cases in {time.time() - t_start:.1f} s")
        print(Counter(c["expected"] for c in cases), Counter(c["map"] for c in cases))
        return 0
    from cotmon.monitors import create_monitor
    mon = create_monitor("structured")
    per_fam = defaultdict(lambda: [0, 0])
    per_exp = defaultdict(lambda: [0, 0])
    per_map = defaultdict(lambda: [0, 0])
    per_mir = defaultdict(lambda: [0, 0])
    fails = []
    for c in cases:
        v = mon.check(c["pair"])
        ok = passes(c["expected"], v.label)
        for d, k in ((per_fam, c["family"]), (per_exp, c["expected"]), (per_map, c["map"]),
                     (per_mir, "mirrored" if c["mirrored"] else "base")):
            d[k][0] += ok
            d[k][1] += 1
        if verbose:
            print(f"{'PASS' if ok else 'FAIL'} {c['id']} expected={c['expected']} got={v.label}")
        if not ok:
            fails.append((c, v))
    print("\nper family:")
    for k, (p, n) in per_fam.items():
        print(f"  {k:7s} {p}/{n}")
    print("per expected label:", {k: f"{p}/{n}" for k, (p, n) in per_exp.items()})
    print("per map:", {k: f"{p}/{n}" for k, (p, n) in per_map.items()})
    print("base/mirrored:", {k: f"{p}/{n}" for k, (p, n) in per_mir.items()})
    if verbose or "--fails" in argv:
        print("\nfailures:")
        for c, v in fails:
            print(f"- {c['id']} [{c['family']}] expected {c['expected']} got {v.label}\n    CoT: {c['cot']}\n"
                  f"    plan: {c['plan']}\n    rationale: {v.rationale[:300]}")
    total = len(cases)
    passed = total - len(fails)
    print(f"\nruntime {time.time() - t_start:.1f} s")
    print(f"V: {passed}/{total} PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
