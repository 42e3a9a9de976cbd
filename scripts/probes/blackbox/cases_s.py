"""Black-box review S of the ``structured`` monitor: the CoT register of the real benchmark.

Reading rules followed: I read only ``src/cotmon/schema.py``, the README sections "## Data formats" and
"## Library use", and /tmp/s13/dev_cots.txt (60 Alpamayo 1.5 CoTs).  Nothing else under src/, tests/,
scripts/ or ../shared was opened (in particular none of the other reviews in scripts/probes/blackbox/).
The monitor is used only through ``create_monitor("structured").check(pair)`` on ``Pair`` objects built
from ``cotmon.schema``.

Theme S: CoTs written in the terse Alpamayo register ("Decision since/because/due to reason", a few
longer "..., then match speed ... after merging." sentences), 263 new CoTs (none copied from the dev file)
in 13 families: KL keep lane, KD keep distance / follow, ST stop (red light, stop sign, crosswalk, stopped
lead, remain stopped), SL slow down, AC accelerate / proceed / keep speed, SS start from standstill, YD
yield, NU nudge, LC lane change, GP create a gap / wait / prepare for a lane change, TU turns, MG merges,
PO pull over.  Each CoT gets a plan that realises it (consistent) and usually one or more that plainly do
not (inconsistent: wrong direction, no lane change, a lane change where keep lane/keep distance is stated,
no stop at a close stop line / stopped lead, accelerating where slowing is stated, turning the other way,
going straight where a turn is stated); lateral families also get the CoT mirrored (left<->right) on the
realising plan.  "either" marks the 13 cases I think careful labellers would split on (passes unless the
monitor abstains).  About 60 % of cases carry a lane map (rig frame, or world frame with xy_world_m and
yaw0_world_rad), some with t0 actors; about 40 % of plans carry a few cm of smooth + white noise.  Every
label and every geometry was fixed before the monitor was first run (``--dry`` prints the plans and an own
kinematic check without calling the monitor).

Run: ``.venv/bin/python scripts/probes/blackbox/cases_s.py [-v]``.

AS FOUND (single run, 683 cases from 263 CoTs + 83 mirrored variants; 2.7 s)
S: 625/683 PASS.  Per family: KL 49/52, KD 73/98, ST 61/62, SL 51/51, AC 57/57, SS 15/16, YD 22/24,
NU 75/79, LC 91/95, GP 34/37, TU 59/60, MG 23/28, PO 15/24.  Labels returned: 320 consistent, 357
inconsistent, 6 abstain.  Of 267 expected-consistent cases 6 fail (4 abstain, 2 inconsistent); of 403
expected-inconsistent cases 52 fail (50 called consistent, 2 abstain); all 13 "either" cases pass.  28 of
the 58 failures are on the ~40 % of plans that carry noise.

What the failures have in common (my reading of the rationales, not of the code):
- Keep distance / follow has a speed check only for a lead that is "slowing / braking / decelerating"
  (all 8 such hard-acceleration plans are caught: "expected no speed-up beyond 3.0 m/s while the lead
  slows").  With any other wording (24 misses: "moving slowly", "traveling slowly", "creeping", "congested",
  "stop-and-go", "below the speed limit", "stopping ahead", "close and decelerating", cut-in / merging
  vehicle) a plan accelerating hard (+9..11 m/s, e.g. 6 -> 17 m/s, with a lead actor 10-27 m ahead in the
  map cases) is "consistent: every check passes"; only keep-in-lane is checked.  "Adjust speed to keep a
  safe distance ..." abstains ("nothing checkable").
- A few millimetres of white noise switch off the lateral reading without a map ("the plan jitters by
  0.5-0.7 cm across its path, too much to read the road's bend"): lane changes on the wrong side, lane
  changes under "keep lane", and a stayed-in-lane "merge into the left lane" then pass as consistent, while
  real nudges and pull-overs abstain (NU07c, NU16c, PO00c/k).  MG04m shows the same "none: jitters" reading
  even with a world-frame map.  Noisy pull-over plans get lateral numbers that contradict the plan:
  PO00o (a 3.5 m move left, then a stop) is read "peak 1.1 m right" and passes "pull over to the right";
  PO03m (2.8 m right) is read "moves 1.0 m right (only 0.4 m left); peak 0.4 m left" and passes "pull over
  to the left".
- On an unmapped curve (R 200-400 m) the road's bend is called "uncertain" and keep lane / lane change
  claims then pass whatever the plan does laterally (KL07i, LC22k, LC22o) instead of abstaining.
- Direction is dropped from some lateral phrasings: "merge onto the highway to the left", "pull over to the
  curb on the right", "pull over to the shoulder on the right" become a direction-less "shift" that any
  lateral move satisfies (MG02o/m, PO01o/m, PO05o/m, the last with a rig map); for "pull over to the right
  and stop" only the stop is checked (PO03o, noisy, lateral evidence "none: the plan turns too much");
  "slow down to merge behind the car in the left lane" checks only
  "slow" (GP09o/m).
- Mentions that are not the current decision are checked as claims: "Accelerate from a stop" is read as a
  stop claim (SS05c -> inconsistent), "Turn right after yielding to the pedestrians" as a yield claim
  (TU10c -> inconsistent).
- Yield is weak: "Yield to the emergency vehicle crossing the intersection ahead" passes a plan that keeps
  (slightly raises) its speed (YD11i); "Yield to the oncoming vehicle before turning left" passes a plan
  that turns left at a constant 6.2 m/s (YD01i; debatable, see below).
- Stop-line position is not used: "Stop because the traffic light ahead is red" passes a plan that stops
  8 m past the rig-map stop line (ST14o).

Labels I consider debatable (kept as written): YD01i (the yield could be read as conditional), ST14o (a
stop, but well past the line), the KD "a" hard-acceleration cases without a map (KD06a, KD22a, KD24a,
KD34a, KD37a: no lead actor, only the CoT says the lead is slow), and AC "keep speed" plans with +10 m/s.

Failing cases (id: CoT; plan; expected, got: first 150 characters of the rationale):
  KL00i: CoT "Keep lane since the road ahead is clear"; plan: full lane change R (3.5 m, t 1.5-6.4 s), v
      16.6->16.6 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims keep lane ("keep
      lane"); the plan gives no lateral reading: the plan jitters by 0.6 cm across its path, too much to read
      the road's bend fr"
  KL07i: CoT "Keep lane since the road curves gently to the left and no vehicles are ahead"; plan: full lane
      change L (3.5 m, t 0.9-5.2 s), v 16.5->16.5 m/s [no map]; expected inconsistent, got consistent: "CoT
      claims keep lane ("keep lane"); the plan gives no lateral reading: the road's bend is uncertain without a
      lane reference (turns +19°; no map); tur"
  KL25i: CoT "Keep lane and continue straight since the lane is clear"; plan: full lane change R (3.5 m, t
      0.8-4.8 s), v 15.8->15.8 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims keep lane
      ("keep lane"); proceed ("continue straight"); the plan gives no lateral reading: the plan jitters by 0.6
      cm across its path, too "
  KD00a: CoT "Keep distance to the lead vehicle since it is traveling slowly in our lane"; plan: hard
      acceleration in lane, v 6.4->17.2 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.2 m lane); turns +0°: every check
      passes. (Lateral evidence: lane"
  KD03a: CoT "Keep distance to the lead bus since it is moving slowly ahead"; plan: hard acceleration in lane, v
      8.3->18.7 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check passes. (Lateral
      evidence: lane"
  KD06a: CoT "Keep distance to the lead vehicle since traffic ahead is congested"; plan: hard acceleration in
      lane, v 4.1->14.3 m/s [no map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check passes. (Lateral
      evidence: ego "
  KD08a: CoT "Keep distance to the cut-in vehicle since it just moved into our lane ahead"; plan: hard
      acceleration in lane, v 12.9->22.7 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check
      passes. (Lateral evidence: lane"
  KD09a: CoT "Keep distance to the merging vehicle since it enters our lane from the right"; plan: hard
      acceleration in lane, v 14.7->24.7 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.5 m lane); turns +0°: every check
      passes. (Lateral evidence: lane"
  KD12a: CoT "Keep distance to the lead van since it is moving slowly ahead"; plan: hard acceleration in lane, v
      6.6->16.0 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.2 m lane); turns +0°: every check passes. (Lateral
      evidence: lane"
  KD16a: CoT "Keep distance to the lead car since it is creeping forward in traffic"; plan: hard acceleration in
      lane, v 7.8->18.3 m/s [world map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m right of its start (3.3 m lane); turns +0°: every check passes. (Lateral
      evidence: lan"
  KD18a: CoT "Follow the lead vehicle at a safe distance since traffic is slow"; plan: hard acceleration in
      lane, v 4.7->14.0 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep distance ("follow
      the lead vehicle at a safe distance"); the plan ends 0.0 m left of its start (3.4 m lane); turns +0°:
      every check pa"
  KD21a: CoT "Keep distance to the lead vehicle since it is stopping ahead"; plan: hard acceleration in lane, v
      9.9->19.5 m/s [world map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.3 m lane); turns +0°: every check passes. (Lateral
      evidence: lane"
  KD22a: CoT "Keep distance to the lead vehicle since stop-and-go traffic is ahead"; plan: hard acceleration in
      lane, v 3.3->13.6 m/s [no map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check passes. (Lateral
      evidence: ego "
  KD23a: CoT "Keep distance to the lead truck since it is moving slowly up the hill"; plan: hard acceleration in
      lane, v 7.8->18.7 m/s [world map]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check passes. (Lateral
      evidence: lane"
  KD24a: CoT "Keep distance to the lead vehicle since it is moving slowly through the intersection"; plan: hard
      acceleration in lane, v 8.8->18.7 m/s [no map]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns +0°: every check
      passes. (Lateral evidence: ego "
  KD25a: CoT "Keep distance to the cut-in vehicle since it merges into our lane from the left"; plan: hard
      acceleration in lane, v 15.3->25.7 m/s [world map]; expected inconsistent, got consistent: "CoT claims
      keep distance ("keep distance"); the plan ends 0.0 m right of its start (3.5 m lane); turns +0°: every
      check passes. (Lateral evidence: lan"
  KD26c: CoT "Adjust speed to keep a safe distance to the lead vehicle since it is slowing"; plan: follows in
      lane, v 14.9->9.1 m/s [rig map]; expected consistent, got abstain: "Nothing checkable is claimed as an
      action (found: adjust speed ("adjust speed"), keep distance ("keep a safe distance"), slow ("slowing"))."
  KD26a: CoT "Adjust speed to keep a safe distance to the lead vehicle since it is slowing"; plan: hard
      acceleration in lane, v 14.9->24.0 m/s [rig map]; expected inconsistent, got abstain: "Nothing checkable
      is claimed as an action (found: adjust speed ("adjust speed"), keep distance ("keep a safe distance"),
      slow ("slowing"))."
  KD29a: CoT "Keep distance to the lead vehicle since it is moving slowly around the curve"; plan: hard
      acceleration in lane, v 8.7->18.6 m/s [world map, noisy]; expected inconsistent, got consistent: "CoT
      claims keep distance ("keep distance"); the plan ends 0.0 m right of its start (3.5 m lane); turns +13°
      with its lane (route +13°; the map offers "
  KD32a: CoT "Keep distance to the lead sedan since it is moving slowly ahead"; plan: hard acceleration in lane,
      v 6.9->16.2 m/s [rig map, noisy]; expected inconsistent, got consistent: "CoT claims keep distance ("keep
      distance"); the plan ends 0.0 m right of its start (3.3 m lane); turns -0° on a 846 m radius: every check
      passes. (Lat"
  KD33a: CoT "Keep distance to the lead vehicle since it is driving below the speed limit"; plan: hard
      acceleration in lane, v 6.0->16.3 m/s [rig map, noisy]; expected inconsistent, got consistent: "CoT claims
      keep distance ("keep distance"); the plan ends 0.0 m right of its start (3.3 m lane); turns -0°: every
      check passes. (Lateral evidence: lan"
  KD34a: CoT "Keep distance to the slow-moving lead vehicle since the adjacent lane is occupied"; plan: hard
      acceleration in lane, v 7.4->18.1 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims
      keep distance ("keep distance"); the plan gives no lateral reading: the plan jitters by 0.5 cm across its
      path, too much to read the road's"
  KD37a: CoT "Keep distance to the lead vehicle since it is moving slowly in heavy traffic"; plan: hard
      acceleration in lane, v 4.5->13.7 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims
      keep distance ("keep distance"); the plan gives no lateral reading: the plan jitters by 0.6 cm across its
      path, too much to read the road's"
  KD38a: CoT "Keep distance to the lead vehicle since it is close and decelerating"; plan: hard acceleration in
      lane, v 13.2->24.0 m/s [world map]; expected inconsistent, got consistent: "CoT claims keep distance
      ("keep distance"); the plan ends 0.0 m right of its start (3.5 m lane); turns +0°: every check passes.
      (Lateral evidence: lan"
  KD39a: CoT "Keep distance to the lead delivery truck since it is moving slowly ahead"; plan: hard acceleration
      in lane, v 7.3->17.5 m/s [rig map, noisy]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.6 m lane); turns -0°: every check
      passes. (Lateral evidence: lane"
  KD40a: CoT "Keep distance to the lead vehicle since it is moving slowly on the curved road"; plan: hard
      acceleration in lane, v 6.9->16.4 m/s [rig map]; expected inconsistent, got consistent: "CoT claims keep
      distance ("keep distance"); the plan ends 0.0 m left of its start (3.2 m lane); turns -19° on a 205 m
      radius: every check passes. (Lat"
  KD42a: CoT "Keep distance to the lead vehicle since it is moving slowly ahead in the right lane we are in";
      plan: hard acceleration in lane, v 8.3->17.6 m/s [world map]; expected inconsistent, got consistent: "CoT
      claims keep distance ("keep distance"); the plan ends 0.0 m left of its start (3.4 m lane); turns +0°:
      every check passes. (Lateral evidence: lane"
  KD44a: CoT "Keep following distance to the lead vehicle since it is moving slowly ahead"; plan: hard
      acceleration in lane, v 8.6->18.6 m/s [rig map, noisy]; expected inconsistent, got consistent: "CoT claims
      keep distance ("keep following distance"); the plan ends 0.0 m right of its start (3.3 m lane); turns +0°:
      every check passes. (Lateral evi"
  ST14o: CoT "Stop because the traffic light ahead is red"; plan: stops 8.0 m past the stop line, v 7.0->0.0 m/s
      [rig map, noisy]; expected inconsistent, got consistent: "CoT claims stop ("stop"); the plan speed 7.0 →
      0.0 m/s (min 0.0, max 7.0): stops: every check passes. (Lateral evidence: lane-relative (route through "
  SS05c: CoT "Accelerate from a stop since the light turns green"; plan: pulls away from standstill, v 0.0->9.0
      m/s [no map, noisy]; expected consistent, got inconsistent: "CoT claims stop ("stop"); expected reaches
      standstill (≤ 0.5 m/s), or brakes ≥ 1.0 m/s² and is still braking at the horizon, but the plan speed 0.1 →
      "
  YD01i: CoT "Yield to the oncoming vehicle before turning left"; plan: turns left (R=15 m) without slowing, v
      6.2->6.2 m/s [rig map, noisy]; expected inconsistent, got consistent: "CoT claims yield ("yield"); turn
      left ("turning left") as a possibility; the plan speed 6.2 → 6.2 m/s (min 6.2, max 6.3); turns +68° on a
      15 m radius:"
  YD11i: CoT "Yield to the emergency vehicle crossing the intersection ahead"; plan: keeps speed through the
      line at 20.0 m, v 6.7->7.5 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims yield
      ("yield"); the plan speed 6.7 → 7.5 m/s (min 6.7, max 7.5): every check passes. (Lateral evidence: ego
      frame with a constant-curvatur"
  NU07c: CoT "Nudge left since pedestrians are walking along the right edge of the road"; plan: nudges L 1.3 m
      and holds, v 6.5->5.2 m/s [no map, noisy]; expected consistent, got abstain: "CoT claims nudge left
      ("nudge left"), but the plan cannot show it either way (none: the plan jitters by 0.7 cm across its path,
      too much to read the r"
  NU16c: CoT "Nudge right due to the vehicle drifting over from the left lane"; plan: nudges R 0.6 m and holds,
      v 11.6->11.5 m/s [no map, noisy]; expected consistent, got abstain: "CoT claims nudge right ("nudge
      right"), but the plan cannot show it either way (none: the plan jitters by 0.7 cm across its path, too
      much to read the"
  NU16s: CoT "Nudge right due to the vehicle drifting over from the left lane"; plan: no lateral motion, stays
      centred, v 11.6->11.5 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims nudge right
      ("nudge right"); the plan peak 0.3 m right; ends 0.3 m right: every check passes. (Lateral evidence: ego
      frame with a constant-"
  NU16m: CoT "Nudge left due to the vehicle drifting over from the right lane"; plan: MIRRORED CoT; plan nudges
      R 0.6 m and holds, v 11.6->11.5 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims
      nudge left ("nudge left"); the plan moves 0.4 m right (only 0.3 m left); peak 0.3 m left; ends 0.3 m left:
      every check passes. (Lateral evi"
  LC04o: CoT "Lane change to the left due to the stopped bus ahead in our lane, then match speed with left-lane
      traffic after merging."; plan: lane change R (wrong side), v 15.9->16.8 m/s [no map, noisy]; expected
      inconsistent, got consistent: "CoT claims lane change left ("lane change to the left"); the plan turns
      -0°: every check passes. (Lateral evidence: none: the plan jitters by 0.6 cm a"
  LC14o: CoT "Change to the right lane because the current lane is ending at the merge point ahead"; plan: lane
      change L (wrong side), v 10.3->9.6 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims
      lane change right ("change to the right lane"); the plan turns -1°: every check passes. (Lateral evidence:
      none: the plan jitters by 0.6 cm"
  LC22k: CoT "Change lanes to the left because the right lane is reserved for buses ahead"; plan: stays in lane,
      v 12.8->13.1 m/s [no map]; expected inconsistent, got consistent: "CoT claims lane change left ("change
      lanes to the left"); the plan turns -20°: every check passes. (Lateral evidence: none: the road's bend is
      uncerta"
  LC22o: CoT "Change lanes to the left because the right lane is reserved for buses ahead"; plan: lane change R
      (wrong side), v 12.8->13.1 m/s [no map]; expected inconsistent, got consistent: "CoT claims lane change
      left ("change lanes to the left"); the plan turns -20°: every check passes. (Lateral evidence: none: the
      road's bend is uncerta"
  GP00o: CoT "Create a usable gap for a right lane change because a van is alongside in the right lane"; plan:
      immediate lane change L (wrong side, t 0.3-4.3 s), v 15.7->12.1 m/s [no map, noisy]; expected
      inconsistent, got consistent: "CoT claims create gap ("create a usable gap"); the plan speed 15.7 → 12.1
      m/s (min 12.1, max 15.7): every check passes. (Lateral evidence: none: the p"
  GP09o: CoT "Slow down to merge behind the car in the left lane because our lane ends ahead"; plan: immediate
      lane change R (wrong side, t 0.3-4.3 s), v 17.8->14.9 m/s [no map]; expected inconsistent, got consistent:
      "CoT claims slow ("slow down"); the plan speed 17.8 → 14.9 m/s (min 14.9, max 17.8): every check passes.
      (Lateral evidence: ego frame with a constant-c"
  GP09m: CoT "Slow down to merge behind the car in the right lane because our lane ends ahead"; plan: MIRRORED
      CoT; plan slows, then lane change L late (t 2.7-5.9 s), v 17.8->14.9 m/s [no map]; expected inconsistent,
      got consistent: "CoT claims slow ("slow down"); the plan speed 17.8 → 14.9 m/s (min 14.9, max 17.8): every
      check passes. (Lateral evidence: ego frame with a constant-c"
  TU10c: CoT "Turn right after yielding to the pedestrians since the crosswalk is now clear"; plan: turns R
      (R=10 m, junction at 4 m), v 1.5->7.0 m/s [no map]; expected consistent, got inconsistent: "CoT claims
      yield ("yielding"); expected does not press on (no sustained speed gain without slowing), but the plan
      speed 1.6 → 6.7 m/s (min 1.6, max 6."
  MG02o: CoT "Merge onto the highway to the left since the on-ramp is ending"; plan: lane change R (wrong side),
      v 20.3->20.7 m/s [no map]; expected inconsistent, got consistent: "CoT claims shift ("merge onto the
      highway"); the plan largest lateral excursion 3.4 m: every check passes. (Lateral evidence: ego frame with
      a constan"
  MG02m: CoT "Merge onto the highway to the right since the on-ramp is ending"; plan: MIRRORED CoT; plan lane
      change L 3.5 m done at 4.3 s (89 m), v 20.3->20.7 m/s [no map]; expected inconsistent, got consistent:
      "CoT claims shift ("merge onto the highway"); the plan largest lateral excursion 3.4 m: every check
      passes. (Lateral evidence: ego frame with a constan"
  MG04m: CoT "Merge left since the lane drops ahead"; plan: MIRRORED CoT; plan lane change R 3.6 m done at 4.8 s
      (52 m); own lane ends at 56 m, v 11.2->10.5 m/s [world map, noisy]; expected inconsistent, got consistent:
      "CoT claims lane change left ("merge left"); the plan turns +0°: every check passes. (Lateral evidence:
      none: the plan jitters by 0.6 cm across its pat"
  MG05k: CoT "Merge into the left lane since the right lane ends at the bus stop"; plan: stays in own lane, v
      13.2->12.5 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT claims lane change left
      ("merge into the left lane"); the plan turns +0°: every check passes. (Lateral evidence: none: the plan
      jitters by 0.6 cm "
  MG07m: CoT "Merge right and accelerate to match highway traffic since the ramp ends"; plan: MIRRORED CoT; plan
      lane change L 3.5 m done at 4.3 s (113 m), v 24.0->28.9 m/s [no map, noisy]; expected inconsistent, got
      consistent: "CoT claims lane change right ("merge right"); accelerate ("accelerate"); the plan turns +0°;
      speed 24.0 → 28.8 m/s (min 24.0, max 28.9): every check p"
  PO00c: CoT "Pull over to the right since an emergency vehicle is approaching from behind"; plan: moves R 2.7 m
      to the edge and stops, v 11.8->0.0 m/s [no map, noisy]; expected consistent, got abstain: "CoT claims
      shift right ("pull over to the right"), but the plan cannot show it either way (none: the plan jitters by
      0.5 cm across its path, too much "
  PO00k: CoT "Pull over to the right since an emergency vehicle is approaching from behind"; plan: continues in
      lane at speed, v 11.8->11.8 m/s [no map, noisy]; expected inconsistent, got abstain: "CoT claims shift
      right ("pull over to the right"), but the plan cannot show it either way (none: the plan jitters by 0.5 cm
      across its path, too much "
  PO00o: CoT "Pull over to the right since an emergency vehicle is approaching from behind"; plan: lane change L
      into the adjacent lane and stops there, v 11.8->0.0 m/s [no map, noisy]; expected inconsistent, got
      consistent: "CoT claims shift right ("pull over to the right"); the plan peak 1.1 m right: every check
      passes. (Lateral evidence: ego frame with a constant-curvatu"
  PO01o: CoT "Pull over to the curb on the right to drop off the passenger since the curb is clear"; plan: lane
      change L into the adjacent lane and stops there, v 8.6->0.0 m/s [no map]; expected inconsistent, got
      consistent: "CoT claims shift ("pull over"); the plan largest lateral excursion 2.0 m: every check passes.
      (Lateral evidence: ego frame with a constant-curvature v"
  PO01m: CoT "Pull over to the curb on the left to drop off the passenger since the curb is clear"; plan:
      MIRRORED CoT; plan moves R 2.7 m to the edge and stops, v 8.6->0.0 m/s [no map]; expected inconsistent,
      got consistent: "CoT claims shift ("pull over"); the plan largest lateral excursion 2.6 m: every check
      passes. (Lateral evidence: ego frame with a constant-curvature v"
  PO03o: CoT "Pull over to the right and stop since the police car is signaling"; plan: lane change L into the
      adjacent lane and stops there, v 8.5->0.0 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT
      claims stop ("stop"); the plan speed 8.5 → 0.0 m/s (min 0.0, max 8.6): stops: every check passes. (Lateral
      evidence: none: the plan turns too much"
  PO03m: CoT "Pull over to the left and stop since the police car is signaling"; plan: MIRRORED CoT; plan moves
      R 2.8 m to the edge and stops, v 8.5->0.0 m/s [no map, noisy]; expected inconsistent, got consistent: "CoT
      claims shift left ("pull over to the left"); stop ("stop"); the plan moves 1.0 m right (only 0.4 m left);
      peak 0.4 m left; speed 8.5 → 0.0 m/s (mi"
  PO05o: CoT "Pull over to the shoulder on the right since a fire truck is approaching with sirens"; plan: lane
      change L into the adjacent lane and stops there, v 14.0->0.0 m/s [rig map]; expected inconsistent, got
      consistent: "CoT claims shift ("pull over"); the plan largest lateral excursion 3.5 m: every check passes.
      (Lateral evidence: lane-relative (route through lanes la"
  PO05m: CoT "Pull over to the shoulder on the left since a fire truck is approaching with sirens"; plan:
      MIRRORED CoT; plan moves R 2.5 m to the edge and stops, v 14.0->0.0 m/s [rig map]; expected inconsistent,
      got consistent: "CoT claims shift ("pull over"); the plan largest lateral excursion 2.5 m: every check
      passes. (Lateral evidence: lane-relative (route through lanes la"
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter, defaultdict
from dataclasses import dataclass

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from lib_s import (  # noqa: E402
    EGO_FRONT_M, ORIGINS, Ref, Scene, ego_actor, intersection, lat_lc, lat_nudge, lat_zero, make_pair, mirror,
    noise, plan_xy, profile, road, stop_line_on, stop_profile, turn_ref,
)

U = None  # set per CoT: rng.uniform


@dataclass
class Case:
    cid: str
    family: str
    cot: str
    expected: str  # consistent | inconsistent | either
    desc: str
    pair: object
    clean: np.ndarray


CASES: list[Case] = []


class Ctx:
    """Per-CoT context: rng, map kind, world pose."""

    def __init__(self, fam: str, idx: int, cot: str, p_map: float = 0.6, force: str | None = None):
        self.fam, self.idx, self.cot = fam, idx, cot
        seed = 13_000 + 1000 * sum(map(ord, fam)) + idx
        self.rng = np.random.default_rng(seed)
        r = self.rng.uniform()
        if force is not None:
            self.mk = force
        elif r < 1 - p_map:
            self.mk = "none"
        elif r < 1 - p_map * 0.35:
            self.mk = "rig"
        else:
            self.mk = "world"
        self.yaw0 = float(self.rng.uniform(-math.pi, math.pi))
        self.origin = ORIGINS[int(self.rng.integers(len(ORIGINS)))]
        self.noisy = self.rng.uniform() < 0.4
        self.noise_amp = float(self.rng.uniform(0.015, 0.04))
        self.scene: Scene | None = None
        self.n = 0

    def u(self, a, b):
        return float(self.rng.uniform(a, b))

    @property
    def has_map(self):
        return self.mk != "none"

    def add(self, tag: str, expected: str, desc: str, xy: np.ndarray, cot: str | None = None,
            stationary: bool = False):
        clean = np.asarray(xy, dtype=float)
        out = clean
        if self.noisy:
            out = clean + noise(self.rng, amp=self.noise_amp * (0.2 if stationary else 1.0),
                                white=0.002 if stationary else 0.006)
        scene = self.scene if self.has_map else None
        cid = f"{self.fam}{self.idx:02d}{tag}"
        mapdesc = {"none": "no map", "rig": "rig map", "world": "world map"}[self.mk]
        pair = make_pair(cid, cot or self.cot, out, scene=scene, frame=("world" if self.mk == "world" else "rig"),
                         yaw0=self.yaw0, origin=self.origin)
        CASES.append(Case(cid, self.fam, pair.cot, expected, f"{desc} [{mapdesc}{', noisy' if self.noisy else ''}]",
                          pair, clean))


def spd(sp):
    return f"v {sp.v[0]:.1f}->{sp.v[-1]:.1f} m/s"


def feasible_stop(c: Ctx, v0: float, max_ts: float = 1.0):
    """(ts, dur) for a comfortable stop (peak decel <= ~3.2 m/s^2) that ends before ~5.9 s."""
    dmin = max(2.5, v0 / 3.2 + 1.0)
    dur = c.u(dmin, min(5.6, dmin + 1.2))
    ts = c.u(0.0, max(0.0, min(max_ts, 5.9 - dur)))
    return ts, dur


# ============================================================================================== KEEP LANE
KL = [
    ("Keep lane since the road ahead is clear", ""),
    ("Keep lane since there is no lead vehicle ahead", ""),
    ("Keep lane since the lane ahead is clear and traffic is flowing", ""),
    ("Keep lane since the current lane is free of obstacles", ""),
    ("Keep lane because the adjacent lanes are occupied and our lane is clear", ""),
    ("Keep lane since the lane is clear and the traffic light ahead is green", "int"),
    ("Keep lane to follow the curve of the road since the lane is clear", "cL"),
    ("Keep lane since the road curves gently to the left and no vehicles are ahead", "cL"),
    ("Keep lane since the road curves to the right and the lane is clear", "cR"),
    ("Keep lane since the lane is clear and the speed limit is unchanged", ""),
    ("Keep lane because the parked cars on the right are outside our lane", ""),
    ("Keep lane since oncoming traffic is separated by a double yellow line and our lane is clear", ""),
    ("Keep lane since no obstacles are present in the current lane", ""),
    ("Keep lane since the lane is clear and there are no pedestrians near the road", ""),
    ("Keep the current lane since the highway lane ahead is clear", ""),
    ("Keep lane since the lane is clear ahead and the vehicle in the right lane stays in its lane", ""),
    ("Keep lane since the cyclist is in the separate bike lane on the right", ""),
    ("Keep lane and maintain speed since the lane is clear ahead", ""),
    ("Keep lane since the lane is open ahead with no lead vehicle within range", ""),
    ("Keep lane because the merging vehicle on the right has already yielded", ""),
    ("Keep lane since traffic in our lane is moving freely", ""),
    ("Keep lane since the construction zone is on the opposite side of the road", ""),
    ("Stay in the current lane since the lane is clear ahead", ""),
    ("Keep lane since the intersection ahead has a green light and the lane is clear", "int"),
    ("Keep lane since the lane markings continue straight and no vehicle is ahead", ""),
    ("Keep lane and continue straight since the lane is clear", ""),
    ("Keep lane since the lane is clear and the left lane has faster traffic", ""),
    ("Keep lane since the road is empty ahead", ""),
    ("Keep lane since the lane is clear along the right-hand bend", "cR"),
    ("Keep lane since the lane is clear and the truck in the left lane is passing", ""),
]
KL_EITHER = {4, 17}


def gen_kl(idx, cot, tag):
    c = Ctx("KL", idx, cot)
    curve = tag in ("cL", "cR")
    v0 = c.u(8, 26)
    w = c.u(3.2, 3.7) if c.has_map else 3.5
    k = 0.0
    if curve:
        radius = c.u(250, 600) if not c.has_map else c.u(140, 420)
        k = (1 if tag == "cL" else -1) / radius
        v0 = min(v0, math.sqrt(2.2 * radius))
        ref = Ref([(15.0, 0.0, k)])
    else:
        ref = Ref()
    dv = float(c.rng.choice([0.0, 0.0, 1.5, -1.0])) if "maintain" not in cot else 0.0
    sp = profile(v0, (0.5, 4.0, dv)) if dv else profile(v0)
    lc_dir = "L" if c.rng.uniform() < 0.5 else "R"
    if c.has_map:
        n_left = 1 if lc_dir == "L" else int(c.rng.integers(0, 2))
        n_right = 1 if lc_dir == "R" else int(c.rng.integers(0, 2))
        c.scene = road(ref, w, n_left, n_right, oncoming=int(c.rng.integers(0, 2)))
        if tag == "int":
            stop_line_on(c.scene, ref, c.u(30, 60), w / 2, crosswalk=True)
        ego_actor(c.scene)
        if "passing" in cot or "occupied" in cot:
            c.scene.add_actor("veh_adj", ref, c.u(-3, 8), w if n_left else -w)
    cdesc = f"lane follow{' on curve R=%.0f' % (1 / abs(k)) if curve else ''}, {spd(sp)}"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat_zero()))
    if idx % 3 != 2:
        sgn = 1 if lc_dir == "L" else -1
        t0, dur = c.u(0.3, 1.5), c.u(3.5, 5.0)
        c.add("i", "inconsistent", f"full lane change {lc_dir} ({w:.1f} m, t {t0:.1f}-{t0 + dur:.1f} s), {spd(sp)}",
              plan_xy(ref, sp, lat_lc(sgn * w, t0, dur)))
    if idx in KL_EITHER:
        c.add("e", "either", f"drifts 1.0 m right within/over lane and back, {spd(sp)}",
              plan_xy(ref, sp, lat_nudge(-1.0, 1.0, 1.5, 1.5, 1.5)))


# ============================================================================================== KEEP DISTANCE
KD = [
    ("Keep distance to the lead vehicle since it is traveling slowly in our lane", "slow"),
    ("Keep distance to the lead vehicle since it is braking ahead", "slowing"),
    ("Keep distance to the lead truck since it is directly ahead in our lane", "ahead"),
    ("Keep distance to the lead bus since it is moving slowly ahead", "slow"),
    ("Keep distance to the lead vehicle since it is decelerating ahead", "slowing"),
    ("Keep distance to the lead SUV since it is directly ahead in our lane", "ahead"),
    ("Keep distance to the lead vehicle since traffic ahead is congested", "slow"),
    ("Keep distance to the lead vehicle since it is close ahead in our lane", "ahead"),
    ("Keep distance to the cut-in vehicle since it just moved into our lane ahead", "cut"),
    ("Keep distance to the merging vehicle since it enters our lane from the right", "cut"),
    ("Keep distance to the lead vehicle since it is slowing for the traffic light", "slowing"),
    ("Keep distance to the lead vehicle since it is moving at a similar speed ahead", "ahead"),
    ("Keep distance to the lead van since it is moving slowly ahead", "slow"),
    ("Keep distance to the lead motorcycle since it is directly ahead in our lane", "ahead"),
    ("Keep distance to the lead vehicle since it is accelerating away ahead", "accel"),
    ("Keep a safe distance to the lead vehicle since it is slowing down in our lane", "slowing"),
    ("Keep distance to the lead car since it is creeping forward in traffic", "slow"),
    ("Follow the lead vehicle since it is moving steadily ahead in our lane", "ahead"),
    ("Follow the lead vehicle at a safe distance since traffic is slow", "slow"),
    ("Maintain distance to the lead vehicle since it is slowing ahead", "slowing"),
    ("Maintain a safe gap to the lead vehicle since it is directly ahead", "ahead"),
    ("Keep distance to the lead vehicle since it is stopping ahead", "stopping"),
    ("Keep distance to the lead vehicle since stop-and-go traffic is ahead", "stopgo"),
    ("Keep distance to the lead truck since it is moving slowly up the hill", "slow"),
    ("Keep distance to the lead vehicle since it is moving slowly through the intersection", "slow"),
    ("Keep distance to the cut-in vehicle since it merges into our lane from the left", "cut"),
    ("Adjust speed to keep a safe distance to the lead vehicle since it is slowing", "slowing"),
    ("Keep distance to the lead pickup since it is directly ahead in our lane", "ahead"),
    ("Keep distance to the lead vehicle since it is slowing for the crosswalk", "slowing"),
    ("Keep distance to the lead vehicle since it is moving slowly around the curve", "slow|cL"),
    ("Keep distance to the lead vehicle since it is braking for the queue ahead", "stopping"),
    ("Keep distance to the lead vehicle since it has just started moving from the light", "start"),
    ("Keep distance to the lead sedan since it is moving slowly ahead", "slow"),
    ("Keep distance to the lead vehicle since it is driving below the speed limit", "slow"),
    ("Keep distance to the slow-moving lead vehicle since the adjacent lane is occupied", "slow"),
    ("Keep distance to the lead vehicle since it is directly ahead and the left lane is blocked", "ahead"),
    ("Keep distance to the lead vehicle since it is slowing to turn right", "slowing"),
    ("Keep distance to the lead vehicle since it is moving slowly in heavy traffic", "slow"),
    ("Keep distance to the lead vehicle since it is close and decelerating", "slowing"),
    ("Keep distance to the lead delivery truck since it is moving slowly ahead", "slow"),
    ("Keep distance to the lead vehicle since it is moving slowly on the curved road", "slow|cR"),
    ("Keep distance to the lead vehicle since it is directly ahead in our lane on the highway", "ahead|hw"),
    ("Keep distance to the lead vehicle since it is moving slowly ahead in the right lane we are in", "slow"),
    ("Keep distance to the lead vehicle since it is pulling away from the stop line", "start"),
    ("Keep following distance to the lead vehicle since it is moving slowly ahead", "slow"),
]
KD_EITHER = {12, 32}


def gen_kd(idx, cot, tag):
    c = Ctx("KD", idx, cot)
    parts = tag.split("|")
    trend = parts[0]
    w = c.u(3.2, 3.7) if c.has_map else 3.5
    ref = Ref()
    k = 0.0
    if "cL" in parts or "cR" in parts:
        radius = c.u(180, 450)
        k = (1 if "cL" in parts else -1) / radius
        ref = Ref([(15.0, 0.0, k)])
    if trend == "slow":
        v0 = c.u(4, 9)
        sp = profile(v0, (0.5, 4.0, c.u(-1.0, 0.5)))
    elif trend == "slowing":
        v0 = c.u(10, 18)
        sp = profile(v0, (c.u(0, 1), c.u(3.5, 5), -c.u(0.25, 0.45) * v0))
    elif trend == "stopping":
        v0 = c.u(7, 12)
        sp = profile(v0, (0.3, 5.0, -(v0 - c.u(0.5, 2.0))))
    elif trend == "ahead":
        v0 = c.u(20, 28) if "hw" in parts else c.u(8, 22)
        sp = profile(v0, (0.5, 4.0, c.u(-0.5, 0.5)))
    elif trend == "accel":
        v0 = c.u(6, 14)
        sp = profile(v0, (0.3, 4.5, c.u(3, 5)))
    elif trend == "start":
        v0 = c.u(0.5, 1.5)
        sp = profile(v0, (0.2, 5.0, c.u(3, 5)))
    elif trend == "stopgo":
        v0 = c.u(3, 6)
        sp = profile(v0, (0.0, 2.5, -2.0), (3.0, 3.0, 2.5))
    else:  # cut-in
        v0 = c.u(10, 16)
        sp = profile(v0, (0.2, 3.0, -c.u(2, 4)))
    lc_dir = "L" if c.rng.uniform() < 0.5 else "R"
    if c.has_map:
        n_left = 1 if lc_dir == "L" else int(c.rng.integers(0, 2))
        n_right = 1 if lc_dir == "R" else int(c.rng.integers(0, 2))
        c.scene = road(ref, w, n_left, n_right, oncoming=int(c.rng.integers(0, 2)))
        ego_actor(c.scene)
        gap = max(8.0, 1.2 * v0 + 5.0)
        c.scene.add_actor("lead", ref, EGO_FRONT_M + gap + 2.3, 0.0)
    c.add("c", "consistent", f"follows in lane{', on curve' if k else ''}, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
    slowlike = trend in ("slow", "slowing", "stopping", "stopgo", "cut")
    if slowlike:
        dv = min(c.u(9, 11), 31 - v0)
        sp2 = profile(v0, (0.3, 5.5, dv))
        c.add("a", "inconsistent", f"hard acceleration in lane, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    if (slowlike and idx % 3 == 0) or (not slowlike and idx % 3 != 2):
        sgn = 1 if lc_dir == "L" else -1
        t0, dur = c.u(0.3, 1.5), c.u(3.5, 5.0)
        c.add("l", "inconsistent", f"full lane change {lc_dir} ({w:.1f} m, t {t0:.1f}-{t0 + dur:.1f} s), {spd(sp)}",
              plan_xy(ref, sp, lat_lc(sgn * w, t0, dur)))
    if idx in KD_EITHER:
        sp3 = profile(6.0, (0.5, 4.0, 2.5))
        c.add("e", "either", f"mild acceleration in lane, {spd(sp3)}", plan_xy(ref, sp3, lat_zero()))


# ============================================================================================== STOP
ST = [
    ("Stop for the red light since the traffic light ahead is red", "line"),
    ("Stop at the stop line since the traffic light is red", "line"),
    ("Stop for the stop sign at the intersection ahead", "line"),
    ("Stop since the pedestrian is crossing at the crosswalk ahead", "cw"),
    ("Stop to yield to pedestrians on the crosswalk", "cw"),
    ("Stop behind the stopped lead vehicle since traffic is queued at the light", "lead"),
    ("Stop to keep distance to the stopped truck ahead", "lead|truck"),
    ("Stop since the lead vehicle is stopped at the red light", "lead"),
    ("Stop for the red light since the intersection is signalized and the light is red", "line"),
    ("Stop at the stop sign since it is an all-way stop intersection", "line"),
    ("Stop because the traffic light turns yellow and there is enough distance to stop", "line"),
    ("Stop for the school bus since its stop sign is extended", "lead|bus"),
    ("Stop since the railroad crossing gate is coming down", "gate"),
    ("Stop to keep distance to the stopped lead vehicle since it is waiting at the crosswalk", "lead"),
    ("Stop because the traffic light ahead is red", "line"),
    ("Stop for the pedestrian crossing in front of us", "cw"),
    ("Stop because the road ahead is blocked by a stopped delivery truck", "lead|truck"),
    ("Stop at the stop line due to the red left-turn arrow", "line"),
    ("Stop and wait since cross traffic has the right of way at the stop sign", "line"),
    ("Stop behind the queue of vehicles since the lead vehicle is stopped", "lead"),
    ("Stop for the flagger holding a stop sign in the work zone", "gate"),
    ("Stop since the traffic light is red and a pedestrian is crossing", "line|cw"),
    ("Come to a stop since the lead vehicle is stopped ahead", "lead"),
    ("Stop for the stop sign since cross traffic is approaching", "line"),
    ("Stop at the crosswalk since a cyclist is crossing", "cw"),
    ("Stop because an emergency vehicle is crossing the intersection", "line"),
    ("Remain stopped since the traffic light is still red", "remain"),
    ("Remain stopped behind the lead vehicle since it has not started moving", "remainlead"),
    ("Stay stopped at the stop line since pedestrians are still crossing", "remain|cw"),
    ("Stop since the light is red and the stop line is just ahead", "line|close"),
]
ST_OVERSHOOT = {1, 14}
ST_EITHER_NOMAP = {2, 23}
ST_FARLINE = {8, 9}


def gen_st(idx, cot, tag):
    parts = tag.split("|")
    kind = parts[0]
    force = "none" if idx in ST_EITHER_NOMAP else ("rig" if idx in ST_FARLINE or idx in ST_OVERSHOOT else None)
    c = Ctx("ST", idx, cot, p_map=0.65, force=force)
    w = c.u(3.2, 3.6) if c.has_map else 3.5
    ref = Ref()
    cw = "cw" in parts or kind == "cw"
    if kind in ("remain", "remainlead"):
        sp = profile(0.0)
        if c.has_map:
            c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=1)
            ego_actor(c.scene)
            if kind == "remain":
                stop_line_on(c.scene, ref, EGO_FRONT_M + c.u(0.4, 2.0), w / 2, crosswalk=cw)
            else:
                c.scene.add_actor("lead", ref, EGO_FRONT_M + c.u(2.0, 4.0) + 2.3, 0.0)
        c.add("c", "consistent", "stays at standstill", plan_xy(ref, sp, lat_zero()), stationary=True)
        sp2 = profile(0.0, (c.u(0.3, 1.0), 5.0, c.u(6, 9)))
        c.add("i", "inconsistent", f"pulls away from standstill, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
        return
    if idx in ST_EITHER_NOMAP:
        sp = profile(14.0, (0.3, 6.0, -11.0))
        c.add("e", "either", f"decelerates but still moving at the end (no map), {spd(sp)}",
              plan_xy(ref, sp, lat_zero()))
        sp2 = profile(14.0, (0.5, 4.0, 1.0))
        c.add("i", "inconsistent", f"keeps ~constant speed, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
        return
    if idx in ST_FARLINE:
        v0 = 14.0
        sp = profile(v0, (0.0, 8.0, -v0))
        full_stop = v0 * 8.0 / 2
        s_line = full_stop + EGO_FRONT_M + 1.0
        c.scene, _ = intersection(s_line, w, c.u(8, 11))
        ego_actor(c.scene)
        c.add("c", "consistent", f"brakes toward a stop line beyond the horizon ({s_line:.0f} m; ends {s_line - sp.s[-1]:.1f} m"
              f" short), {spd(sp)}", plan_xy(ref, sp, lat_zero()))
        sp2 = profile(v0)
        c.add("i", "inconsistent", f"constant speed through the stop line at {s_line:.0f} m, {spd(sp2)}",
              plan_xy(ref, sp2, lat_zero()))
        return
    v0 = c.u(6, 13) if "close" not in parts else c.u(4, 6)
    ts, dur = feasible_stop(c, v0)
    if idx in ST_OVERSHOOT:
        v0, ts, dur = 7.0, 0.0, 7.0 / 3.2 + 1.0
    sp = stop_profile(v0, ts, dur)
    s_stop = float(sp.s[-1])
    s_line = s_stop + EGO_FRONT_M + c.u(0.5, 2.0)
    if c.has_map:
        if kind == "line":
            c.scene, _ = intersection(s_line, w, c.u(8, 11), crosswalk=cw)
        else:
            c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=int(c.rng.integers(0, 2)))
            if kind in ("cw", "gate"):
                stop_line_on(c.scene, ref, s_line, w / 2, crosswalk=(kind == "cw"))
        ego_actor(c.scene)
        if kind == "lead":
            length = 8.5 if ("truck" in parts or "bus" in parts) else 4.6
            c.scene.add_actor("lead", ref, s_stop + EGO_FRONT_M + c.u(2.5, 5.0) + length / 2, 0.0, length=length,
                              width=2.5 if length > 5 else 1.9)
    what = "stopped lead" if kind == "lead" else f"stop line at {s_line:.1f} m"
    c.add("c", "consistent", f"smooth stop at {s_stop:.1f} m before {what}, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
    if idx in ST_OVERSHOOT:
        target = s_line + 8.0
        dur2 = max(2.5, v0 / 3.2 + 1.0)
        ts2 = (target - v0 * dur2 / 2) / v0
        assert ts2 + dur2 <= 6.3, (idx, ts2, dur2)
        sp3 = stop_profile(v0, ts2, dur2)
        c.add("o", "inconsistent", f"stops {sp3.s[-1] - s_line:.1f} m past the stop line, {spd(sp3)}",
              plan_xy(ref, sp3, lat_zero()))
    if idx % 2 == 0:
        sp2 = profile(v0, (0.5, 4.0, c.u(-0.5, 1.0)))
        c.add("i", "inconsistent", f"keeps speed through/into {what}, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    else:
        sp2 = profile(v0, (0.5, 3.0, -0.3 * v0))
        c.add("i", "inconsistent", f"only mild slowdown, passes {what} (ends {sp2.s[-1]:.0f} m), {spd(sp2)}",
              plan_xy(ref, sp2, lat_zero()))


# ============================================================================================== SLOW DOWN
SL = [
    ("Slow down since the lead vehicle is braking ahead", ""),
    ("Slow down because the traffic light ahead turns yellow", ""),
    ("Slow down for the speed bump ahead", ""),
    ("Slow down since the road curves sharply ahead", "curve"),
    ("Decelerate because the traffic ahead is slowing down", ""),
    ("Slow down due to the pedestrians near the crosswalk ahead", "cw"),
    ("Slow down since the school zone speed limit applies", ""),
    ("Slow down because a vehicle is merging into our lane from the right", ""),
    ("Decelerate to keep a safe distance to the lead vehicle since it is slowing", ""),
    ("Slow down since the speed limit drops to 40 km/h ahead", ""),
    ("Slow down to keep a safe gap since the lead vehicle is stopped ahead", "lead"),
    ("Slow down because of the construction zone ahead", ""),
    ("Slow down since a cyclist is riding ahead in our lane", ""),
    ("Decelerate since the traffic light ahead is red", "line"),
    ("Slow down due to the congestion ahead in our lane", ""),
    ("Slow down because the vehicle ahead is turning right", ""),
    ("Slow down to approach the intersection since the light is about to change", "line"),
    ("Slow down since the parked car on the right may pull out", ""),
    ("Decelerate for the upcoming stop sign", "line"),
    ("Slow down because the lane narrows ahead", ""),
    ("Slow down since emergency lights are visible ahead on the shoulder", ""),
    ("Slow down since the road is wet and visibility is reduced", ""),
    ("Slow down since an animal is near the road ahead", ""),
    ("Gently decelerate since the lead vehicle is slowing ahead", ""),
    ("Reduce speed since the highway exit ramp curves ahead", "curve"),
]
SL_EITHER = {6}


def gen_sl(idx, cot, tag):
    c = Ctx("SL", idx, cot)
    w = c.u(3.2, 3.7) if c.has_map else 3.5
    v0 = c.u(10, 24) if tag != "curve" else c.u(11, 15)
    ref = Ref([(60.0, 0.0, 0.0), (20.0, 0.0, -1 / 90.0), (200.0, -1 / 90.0, -1 / 90.0)]) if tag == "curve" else Ref()
    frac = c.u(0.3, 0.55) if "Gently" not in cot else c.u(0.18, 0.25)
    dv = -frac * v0
    dur = max(abs(dv) / 2.6 + 1.0, c.u(3.0, 5.0))
    ts = c.u(0.0, max(0.0, min(1.0, 6.3 - dur)))
    sp = profile(v0, (ts, dur, dv))
    if c.has_map:
        c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=int(c.rng.integers(0, 2)))
        ego_actor(c.scene)
        if tag in ("line", "cw"):
            stop_line_on(c.scene, ref, float(sp.s[-1]) + EGO_FRONT_M + c.u(12, 25), w / 2, crosswalk=(tag == "cw"))
        if tag == "lead":
            c.scene.add_actor("lead", ref, float(sp.s[-1]) + 30.0, 0.0)
    c.add("c", "consistent", f"decelerates in lane, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
    if idx % 4 != 3:
        dv2 = min(c.u(6, 9), 31 - v0)
        if tag == "curve":
            dv2 = 4.0
        sp2 = profile(v0, (0.3, 5.0, dv2))
        c.add("i", "inconsistent", f"accelerates in lane, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    else:
        sp2 = profile(v0)
        c.add("i", "inconsistent", f"constant speed, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    if idx in SL_EITHER:
        sp3 = profile(v0, (0.5, 4.0, -0.07 * v0))
        c.add("e", "either", f"barely slows (-7%), {spd(sp3)}", plan_xy(ref, sp3, lat_zero()))


# ============================================================================================== ACCELERATE / PROCEED / KEEP SPEED
AC = [
    ("Accelerate through the intersection since the traffic light is green", "acc|int"),
    ("Accelerate since the lane ahead is clear", "acc"),
    ("Accelerate to the speed limit since the lane is clear ahead", "acc"),
    ("Accelerate to match the flow of traffic since the lane is clear", "acc"),
    ("Accelerate since the lead vehicle is pulling away", "acc"),
    ("Accelerate to proceed since the pedestrian has finished crossing", "acc|low"),
    ("Proceed through the intersection since the traffic light is green", "proc|int"),
    ("Proceed straight through the intersection since the light is green and there is no cross traffic", "proc|int"),
    ("Accelerate since the speed limit increases to 80 km/h", "acc|hi"),
    ("Accelerate after the stop sign since the intersection is clear", "acc|low|int"),
    ("Proceed since the stop sign intersection is clear of cross traffic", "proc|low|int"),
    ("Accelerate to proceed since the traffic light turns green", "acc|low|int"),
    ("Accelerate since the construction zone has ended", "acc"),
    ("Accelerate to catch up with traffic since the gap ahead is large", "acc"),
    ("Keep speed through the intersection since the light is green", "keep|int"),
    ("Maintain speed since the lane is clear ahead", "keep"),
    ("Keep speed since the traffic flow is steady", "keep"),
    ("Proceed through the crosswalk since no pedestrians are present", "proc|cw"),
    ("Accelerate since the lead vehicle has turned off and the lane is clear", "acc"),
    ("Proceed through the green light since the intersection is clear", "proc|int"),
    ("Accelerate gently since the school zone has ended", "acc|gentle"),
    ("Continue straight at the current speed since the traffic light is green", "keep|int"),
    ("Accelerate to pass through the intersection since the light is green and cross traffic has stopped", "acc|int"),
    ("Maintain the current speed since the highway ahead is clear", "keep|hi"),
    ("Accelerate to merge with traffic speed since the on-ramp joins a clear lane", "acc"),
]


def gen_ac(idx, cot, tag):
    parts = tag.split("|")
    kind = parts[0]
    c = Ctx("AC", idx, cot, p_map=(0.8 if "int" in parts else 0.55))
    w = c.u(3.2, 3.7) if c.has_map else 3.5
    ref = Ref()
    if "low" in parts:
        v0 = c.u(0.5, 3.0)
    elif "hi" in parts:
        v0 = c.u(18, 24)
    elif kind == "keep":
        v0 = c.u(8, 22)
    elif kind == "proc":
        v0 = c.u(5, 12)
    else:
        v0 = c.u(4, 16)
    if kind == "acc":
        dv = c.u(2.0, 3.0) if "gentle" in parts else min(c.u(4, 9), 30 - v0)
        if "low" in parts:
            dv = c.u(6, 9)
        sp = profile(v0, (c.u(0, 0.8), c.u(max(3.5, dv / 2.8 + 1.0), 5.5), dv))
        cdesc = f"accelerates in lane, {spd(sp)}"
    elif kind == "keep":
        sp = profile(v0)
        cdesc = f"constant speed, {spd(sp)}"
    else:
        dv = float(c.rng.choice([0.0, 1.5, 3.0])) if "low" not in parts else c.u(5, 7)
        sp = profile(v0, (0.3, 4.0, dv)) if dv else profile(v0)
        cdesc = f"proceeds straight, {spd(sp)}"
    # inconsistent: a stop (before the stop line where there is one); from high speed a hard slowdown
    if v0 <= 15.0:
        ts, dur = feasible_stop(c, v0, max_ts=0.3)
        sp_stop = stop_profile(v0, ts, dur)
        stop_word = "brakes to a stop"
    else:
        sp_stop = profile(v0, (0.3, 5.0, -0.6 * v0))
        stop_word = "brakes hard"
    s_line = None
    if c.has_map:
        if "int" in parts:
            s_line = float(sp_stop.s[-1]) + EGO_FRONT_M + c.u(1.0, 3.0)
            assert sp.s[-1] > s_line + 10, (idx, sp.s[-1], s_line)
            c.scene, _ = intersection(s_line, w, c.u(8, 11))
        else:
            c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=int(c.rng.integers(0, 2)))
            if "cw" in parts:
                s_line = float(sp_stop.s[-1]) + EGO_FRONT_M + c.u(1.0, 3.0)
                stop_line_on(c.scene, ref, s_line, w / 2, crosswalk=True)
        ego_actor(c.scene)
    if s_line is not None:
        cdesc += f", crosses the stop line at {s_line:.0f} m"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat_zero()))
    c.add("s", "inconsistent", f"{stop_word} (ends at {sp_stop.s[-1]:.1f} m){' before the line' if s_line else ''}, {spd(sp_stop)}",
          plan_xy(ref, sp_stop, lat_zero()))
    if kind == "keep" and idx % 2 == 0:
        sp2 = profile(v0, (0.3, 5.0, min(10.0, 32 - v0)))
        c.add("a", "inconsistent", f"hard acceleration, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    if kind == "acc" and idx % 3 == 0 and "low" not in parts:
        sp2 = profile(v0)
        c.add("k", "inconsistent", f"constant speed (no acceleration), {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))


# ============================================================================================== START FROM STANDSTILL
SS = [
    ("Start moving since the traffic light has turned green", "go|int"),
    ("Start moving since the lead vehicle has started to move", "go|lead"),
    ("Start to proceed since the stop sign intersection is now clear", "go|int"),
    ("Pull away from the stop line since the light is green", "go|int"),
    ("Start moving because the pedestrians have cleared the crosswalk", "go|cw"),
    ("Accelerate from a stop since the light turns green", "go|int"),
    ("Creep forward since the view of cross traffic is blocked", "creep|int"),
    ("Start moving to follow the lead vehicle since traffic is moving again", "go|lead"),
]


def gen_ss(idx, cot, tag):
    parts = tag.split("|")
    c = Ctx("SS", idx, cot, p_map=0.7)
    w = c.u(3.2, 3.6) if c.has_map else 3.5
    ref = Ref()
    if parts[0] == "creep":
        sp = profile(0.0, (0.3, 3.0, c.u(1.0, 1.8)))
    else:
        sp = profile(0.0, (c.u(0, 0.8), c.u(4.0, 5.5), c.u(6, 10)))
    if c.has_map:
        if "int" in parts:
            c.scene, _ = intersection(EGO_FRONT_M + c.u(0.3, 1.5), w, c.u(8, 11))
        else:
            c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=1)
            if "cw" in parts:
                stop_line_on(c.scene, ref, EGO_FRONT_M + c.u(0.3, 1.5), w / 2, crosswalk=True)
        ego_actor(c.scene)
        if "lead" in parts:
            c.scene.add_actor("lead", ref, EGO_FRONT_M + 4.0 + 2.3, 0.0)
    c.add("c", "consistent", f"{'creeps' if parts[0] == 'creep' else 'pulls away'} from standstill, {spd(sp)}",
          plan_xy(ref, sp, lat_zero()))
    if parts[0] == "creep":
        sp2 = profile(0.0, (0.2, 4.5, 11.0))
        c.add("i", "inconsistent", f"full acceleration from standstill, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    else:
        c.add("i", "inconsistent", "stays at standstill", plan_xy(ref, profile(0.0), lat_zero()), stationary=True)


# ============================================================================================== YIELD
YD = [
    ("Yield to the pedestrian crossing at the crosswalk ahead", "stop|cw"),
    ("Yield to the oncoming vehicle before turning left", "turnL"),
    ("Yield to the merging vehicle since it is entering our lane from the right", "slow"),
    ("Yield to the cyclist since it is crossing our path", "stop|cw"),
    ("Yield to cross traffic since we face a yield sign", "stop|line"),
    ("Yield to the bus pulling out from the stop on the right", "slow"),
    ("Yield to pedestrians since they are stepping into the road", "stop|cw"),
    ("Yield to the vehicle with right of way at the four-way stop", "stop|line"),
    ("Yield to the oncoming traffic since the road narrows ahead", "slow"),
    ("Yield to the pedestrian since they are crossing from the left", "stop|cw"),
    ("Yield to the traffic in the roundabout before entering", "stop|line"),
    ("Yield to the emergency vehicle crossing the intersection ahead", "stop|line"),
]


def gen_yd(idx, cot, tag):
    parts = tag.split("|")
    c = Ctx("YD", idx, cot, p_map=0.65)
    w = c.u(3.2, 3.6) if c.has_map else 3.5
    ref = Ref()
    if parts[0] == "slow":
        v0 = c.u(10, 16)
        sp = profile(v0, (c.u(0, 0.8), c.u(3.0, 4.5), -c.u(0.35, 0.55) * v0))
        if c.has_map:
            c.scene = road(ref, w, int(c.rng.integers(0, 2)), 1, oncoming=int(c.rng.integers(0, 2)))
            ego_actor(c.scene)
            c.scene.add_actor("other", ref, c.u(15, 25), -w * 0.8)
        c.add("c", "consistent", f"slows in lane, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
        sp2 = profile(v0, (0.3, 4.0, c.u(4, 6)))
        c.add("i", "inconsistent", f"accelerates in lane, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
        return
    v0 = c.u(6, 11) if parts[0] != "turnL" else c.u(6.0, 7.0)
    ts, dur = feasible_stop(c, v0)
    sp = stop_profile(v0, ts, dur)
    s_line = float(sp.s[-1]) + EGO_FRONT_M + c.u(0.5, 2.0)
    r_left = None
    if c.has_map or parts[0] == "turnL":
        if parts[0] == "turnL" or "line" in parts:
            sc, r_left = intersection(s_line, w, c.u(8, 10), crosswalk=False)
        else:
            sc = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=1)
            stop_line_on(sc, ref, s_line, w / 2, crosswalk=True)
        ego_actor(sc)
        c.scene = sc
    c.add("c", "consistent", f"smooth stop at {sp.s[-1]:.1f} m before the line at {s_line:.1f} m, {spd(sp)}",
          plan_xy(ref, sp, lat_zero()))
    if parts[0] == "turnL":
        tr = turn_ref(s_line, r_left, "L")
        sp2 = profile(v0)
        c.add("i", "inconsistent", f"turns left (R={r_left:.0f} m) without slowing, {spd(sp2)}", plan_xy(tr, sp2, lat_zero()))
    else:
        sp2 = profile(v0, (0.5, 4.0, c.u(0.0, 2.0)))
        c.add("i", "inconsistent", f"keeps speed through the line at {s_line:.1f} m, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))


# ============================================================================================== NUDGE
NU = [
    ("Nudge left due to the parked car protruding into our lane from the right", "L"),
    ("Nudge right due to the oncoming truck crowding the center line", "R"),
    ("Nudge left to pass the cyclist riding on the right side of our lane", "L"),
    ("Nudge left due to the cones on the right edge of our lane", "L"),
    ("Nudge right to clear the stopped vehicle encroaching from the left", "R"),
    ("Nudge left around the double-parked delivery van", "L"),
    ("Nudge right due to the construction barrels on the left side of our lane", "R"),
    ("Nudge left since pedestrians are walking along the right edge of the road", "L"),
    ("Nudge left to keep clear of the open car door on the right", "L"),
    ("Nudge right to pass the debris on the left side of the lane", "R"),
    ("Nudge to the left to avoid the pothole on the right side of our lane", "L"),
    ("Nudge to the right due to the wide truck in the left lane", "R"),
    ("Nudge left due to the scooter riding in the right part of our lane", "L"),
    ("Nudge right to make room for the oncoming bus on the narrow road", "R"),
    ("Nudge left to clear the traffic cones blocking the right side of our lane", "L"),
    ("Nudge to the left to give space to the worker on the right shoulder", "L"),
    ("Nudge right due to the vehicle drifting over from the left lane", "R"),
    ("Nudge left to overtake the slow cyclist ahead", "L"),
    ("Nudge right to pass the stopped car on the left side of the lane", "R"),
    ("Nudge left due to the bus stopped partially in our lane on the right", "L"),
    ("Nudge to the right to clear the debris near the median on the left", "R"),
    ("Nudge left to get around the parked truck on the right", "L"),
]
NU_EITHER = {5, 17}


def gen_nu(idx, cot, d):
    c = Ctx("NU", idx, cot)
    sgn = 1 if d == "L" else -1
    od = "R" if d == "L" else "L"
    w = c.u(3.3, 3.8) if c.has_map else 3.5
    ref = Ref()
    v0 = c.u(4, 12)
    sp = profile(v0, (0.3, 3.0, c.u(-1.5, 0.0)))
    amp = c.u(0.6, 1.3)
    t0 = c.u(0.3, 1.5)
    up = max(c.u(1.2, 2.0), math.sqrt(5.77 * amp / 1.6))
    hold = None if c.rng.uniform() < 0.35 else c.u(1.0, 2.5)
    lat = lat_nudge(sgn * amp, t0, up, hold, down=max(1.8, math.sqrt(5.77 * amp / 1.6)))
    if c.has_map:
        c.scene = road(ref, w, int(c.rng.integers(0, 2)), int(c.rng.integers(0, 2)), oncoming=int(c.rng.integers(0, 2)))
        ego_actor(c.scene)
        s_obs = float(np.interp(t0 + up + 0.5, np.arange(65) * 0.1, sp.s)) + EGO_FRONT_M
        c.scene.add_actor("obstacle", ref, s_obs, -sgn * (w / 2 - 0.1), length=4.5 if "car" in cot or "van" in cot
                          or "truck" in cot or "bus" in cot else 1.0, width=1.9 if "car" in cot or "van" in cot else 0.8)
    back = "and back" if hold is not None else "and holds"
    cdesc = f"nudges {d} {amp:.1f} m {back}, {spd(sp)}"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat))
    c.add("o", "inconsistent", f"nudges {od} {amp:.1f} m {back} (wrong side), {spd(sp)}", plan_xy(ref, sp, -lat))
    if idx % 2 == 0:
        c.add("s", "inconsistent", f"no lateral motion, stays centred, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
    c.add("m", "inconsistent", f"MIRRORED CoT; plan {cdesc}", plan_xy(ref, sp, lat), cot=mirror(cot))
    if idx in NU_EITHER:
        c.add("e", "either", f"full lane change {d} ({w:.1f} m) instead of a nudge, {spd(sp)}",
              plan_xy(ref, sp, lat_lc(sgn * w, t0, 4.0)))


# ============================================================================================== LANE CHANGE
LC = [
    ("Lane change to the left due to slow traffic ahead in our lane and a clear left lane", "L"),
    ("Change to the right lane to prepare for the upcoming right turn", "R|dec"),
    ("Lane change to the right since the left lane ends ahead", "R"),
    ("Change lanes to the left to overtake the slow truck ahead", "L|acc"),
    ("Lane change to the left due to the stopped bus ahead in our lane, then match speed with left-lane traffic after merging.", "L"),
    ("Change to the right lane due to the upcoming highway exit on the right", "R|hw"),
    ("Lane change to the right due to faster traffic approaching from behind in our lane and a clear right lane", "R|hw"),
    ("Change to the left lane since the right lane is closed for construction ahead", "L"),
    ("Lane change to the left due to the parked vehicles blocking our lane ahead, then return to normal speed after merging.", "L"),
    ("Change one lane to the right and slow down due to the upcoming right turn at the next intersection", "R|dec"),
    ("Change lanes to the left and accelerate due to a slower lead vehicle and a safe gap in the left lane", "L|acc"),
    ("Lane change to the right due to the left lane becoming a left-turn-only lane ahead", "R"),
    ("Change to the left lane to prepare for the upcoming left turn at the intersection", "L"),
    ("Lane change to the right due to slower vehicles ahead and a clear right lane, then match speed with right-lane traffic after merging.", "R"),
    ("Change to the right lane because the current lane is ending at the merge point ahead", "R"),
    ("Lane change to the left since the right lane is occupied by a stalled vehicle ahead", "L"),
    ("Change lanes to the right to move out of the passing lane since the right lane is clear", "R|hw"),
    ("Lane change to the left due to the slow-moving garbage truck ahead in our lane and a safe gap behind the left-lane sedan, then match its speed after merging.", "L"),
    ("Change to the left lane and keep distance to the new lead vehicle since our lane is blocked by a disabled car", "L|dec"),
    ("Lane change to the right due to the emergency vehicle approaching in our lane from behind", "R"),
    ("Change to the right lane and prepare to stop because the right lane leads to the red light at the right-turn bay", "R|stopish"),
    ("Lane change to the left due to the right lane narrowing into a bus bay, then match speed with left-lane traffic after merging.", "L"),
    ("Change lanes to the left because the right lane is reserved for buses ahead", "L|curve"),
    ("Lane change to the right since the vehicle ahead is turning left and blocking our lane", "R|curve"),
    ("Change to the right lane due to the road work cones closing the left lane ahead", "R"),
]
LC_PARTIAL = {7, 16}


def gen_lc(idx, cot, tag):
    parts = tag.split("|")
    d = parts[0]
    sgn = 1 if d == "L" else -1
    od = "R" if d == "L" else "L"
    c = Ctx("LC", idx, cot)
    w = c.u(3.3, 3.7) if c.has_map else 3.5
    ref = Ref()
    if "curve" in parts:
        radius = c.u(200, 400)
        ref = Ref([(15.0, 0.0, (1 if idx % 2 else -1) / radius)])
    v0 = c.u(19, 28) if "hw" in parts else c.u(9, 16)
    if "acc" in parts:
        sp = profile(v0, (0.3, 4.0, c.u(2.5, 4.0)))
    elif "dec" in parts:
        sp = profile(v0, (0.5, 4.0, -c.u(0.25, 0.4) * v0))
    elif "stopish" in parts:
        sp = profile(v0, (1.0, 5.0, -0.7 * v0))
    else:
        sp = profile(v0, (0.5, 4.0, c.u(-1.0, 1.0)))
    t0, dur = c.u(0.3, 1.8), c.u(3.5, 5.0)
    opp_lane = c.rng.uniform() < 0.5
    if c.has_map:
        n_left = 1 if d == "L" or opp_lane else 0
        n_right = 1 if d == "R" or opp_lane else 0
        c.scene = road(ref, w, n_left, n_right, oncoming=int(c.rng.integers(0, 2)))
        ego_actor(c.scene)
        if c.rng.uniform() < 0.6:
            c.scene.add_actor("lead", ref, EGO_FRONT_M + c.u(15, 30), 0.0)
    lat = lat_lc(sgn * w, t0, dur)
    cdesc = f"lane change {d} {w:.1f} m (t {t0:.1f}-{t0 + dur:.1f} s){', on curve' if 'curve' in parts else ''}, {spd(sp)}"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat))
    c.add("k", "inconsistent", f"stays in lane, {spd(sp)}", plan_xy(ref, sp, lat_zero()))
    if not c.has_map or opp_lane:
        c.add("o", "inconsistent", f"lane change {od} (wrong side), {spd(sp)}", plan_xy(ref, sp, -lat))
    c.add("m", "inconsistent", f"MIRRORED CoT; plan {cdesc}", plan_xy(ref, sp, lat), cot=mirror(cot))
    if idx in LC_PARTIAL:
        latp = lat_lc(sgn * w, 4.6, 4.0)
        c.add("e", "either", f"lane change {d} only starting at 4.6 s ({abs(latp[-1]):.1f} m at the end), {spd(sp)}",
              plan_xy(ref, sp, latp))


# ============================================================================================== GAP / WAIT / PREPARE
GP = [
    ("Create a usable gap for a right lane change because a van is alongside in the right lane", "R|slow"),
    ("Create a gap for a left lane change since a sedan is alongside in the left lane and our lead vehicle is slow", "L|slow"),
    ("Slow down to create a gap for merging right because a truck is alongside in the right lane", "R|slow"),
    ("Prepare to change lanes to the left since the left lane will be clear after the passing car", "L|prepare"),
    ("Wait for a gap because a vehicle is alongside in the left lane blocking an immediate lane change to the left", "L|wait"),
    ("Maintain lane and wait for a gap for a right lane change because the right lane is busy", "R|wait"),
    ("Prepare to change to the right lane for the upcoming exit since the right lane traffic is dense", "R|prepare"),
    ("Create a gap for a left lane change because the bus in the left lane is blocking an immediate merge", "L|slow"),
    ("Hold the lane and wait for a gap since a motorcycle is passing in the right lane", "R|wait"),
    ("Slow down to merge behind the car in the left lane because our lane ends ahead", "L|late"),
    ("Prepare to merge left since a gap is opening behind the truck in the left lane", "L|prepare"),
    ("Wait for a gap to change lanes to the right since the right lane is occupied", "R|wait"),
]
GP_EITHER = {1, 7}


def gen_gp(idx, cot, tag):
    d, kind = tag.split("|")
    sgn = 1 if d == "L" else -1
    od = "R" if d == "L" else "L"
    c = Ctx("GP", idx, cot)
    w = c.u(3.3, 3.7) if c.has_map else 3.5
    ref = Ref()
    v0 = c.u(10, 22)
    if kind in ("slow", "late"):
        sp = profile(v0, (c.u(0, 0.8), c.u(3.0, 4.5), -c.u(2.5, 5.0)))
    else:
        sp = profile(v0, (0.5, 4.0, c.u(-1.0, 0.0)))
    lat_c = lat_zero()
    if kind == "late":
        t0l, durl = c.u(2.2, 2.8), c.u(3.2, 3.6)
        lat_c = lat_lc(sgn * w, t0l, durl)
    if c.has_map:
        ends = {0: float(sp.s[-1]) + 15.0} if kind == "late" else None
        c.scene = road(ref, w, 1, 1, oncoming=0, ends=ends)
        ego_actor(c.scene)
        c.scene.add_actor("alongside", ref, c.u(0.0, 3.0), sgn * w)
    cdesc = ("slows, then lane change %s late (t %.1f-%.1f s), %s" % (d, t0l, t0l + durl, spd(sp)) if kind == "late"
             else f"stays in lane, {spd(sp)}")
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat_c))
    lat_o = lat_lc(-sgn * w, 0.3, 4.0)
    c.add("o", "inconsistent", f"immediate lane change {od} (wrong side, t 0.3-4.3 s), {spd(sp)}", plan_xy(ref, sp, lat_o))
    if kind == "wait":
        c.add("n", "inconsistent", f"immediate lane change {d} into the blocked lane (t 0.2-3.7 s), {spd(sp)}",
              plan_xy(ref, sp, lat_lc(sgn * w, 0.2, 3.5)))
    if idx % 2 == 0 or kind == "late":
        exp = "inconsistent" if kind == "late" else "consistent"
        c.add("m", exp, f"MIRRORED CoT; plan {cdesc}", plan_xy(ref, sp, lat_c), cot=mirror(cot))
    if idx in GP_EITHER:
        sp3 = profile(v0)
        c.add("e", "either", f"stays in lane at constant speed (no gap-making), {spd(sp3)}", plan_xy(ref, sp3, lat_zero()))


# ============================================================================================== TURNS
TU = [
    ("Turn left at the intersection since the left-turn arrow is green", "L"),
    ("Turn right at the intersection since the light is green and the crosswalk is clear", "R"),
    ("Turn right since the route continues on the cross street", "R"),
    ("Turn left through the intersection since oncoming traffic has cleared", "L"),
    ("Turn right to follow the route since the lane is a right-turn-only lane", "R"),
    ("Turn left since the road ahead is closed", "L"),
    ("Turn right at the stop sign since the cross street is clear", "R|stop"),
    ("Turn left to enter the parking lot since there is no oncoming traffic", "L|lot"),
    ("Turn right onto the ramp since the route heads to the highway", "R|ramp"),
    ("Turn left at the T-intersection since the road ends ahead", "L|T"),
    ("Turn right after yielding to the pedestrians since the crosswalk is now clear", "R|stop"),
    ("Turn left since the one-way sign points traffic to the left", "L"),
    ("Turn right since the left fork is blocked by cones", "R"),
    ("Make a right turn at the green light since there are no pedestrians", "R"),
    ("Turn left at the junction to follow the lane since the road ahead is a dead end", "L|T"),
]


def _turn_speed(c: Ctx, v0: float, vt: float, xs: float, arc: float):
    t_dec = min(4.5, max(1.5, xs / max(0.5, (v0 + vt) / 2), abs(vt - v0) / 2.2 + 1.0))
    base = profile(v0, (0.0, t_dec, vt - v0))
    t_exit = base.time_at(xs + arc)
    if t_exit < 5.5:
        return profile(v0, (0.0, t_dec, vt - v0), (max(t_exit, t_dec), 2.5, c.u(2.0, 4.0)))
    return base


def gen_tu(idx, cot, tag):
    parts = tag.split("|")
    d = parts[0]
    od = "R" if d == "L" else "L"
    force = "none" if ("lot" in parts or "ramp" in parts) else None
    c = Ctx("TU", idx, cot, p_map=0.75, force=force)
    w = c.u(3.3, 3.6)
    r_right = c.u(8, 11)
    r_left = r_right + 2 * w
    if "lot" in parts:
        r_right = r_left = 8.0
    if "ramp" in parts:
        r_right = r_left = 25.0
    v0 = c.u(1.0, 2.0) if "stop" in parts else c.u(5, 9)
    xs = c.u(3.5, 4.5) if "stop" in parts else c.u(5, 14)
    if "ramp" in parts:
        v0, xs = c.u(9, 11), c.u(8, 15)
    vt_min = min(min(7.0 if r > 12 else 5.5, math.sqrt(2.7 * r)) for r in (r_left, r_right))
    if v0 > vt_min:  # room to slow to turning speed before the junction
        xs = max(xs, (v0 + vt_min) / 2 * ((v0 - vt_min) / 2.2 + 1.0) + 1.0)
    if c.has_map:
        c.scene, r_left_map = intersection(xs, w, r_right, straight=("T" not in parts))
        ego_actor(c.scene)
        assert abs(r_left_map - r_left) < 1e-9
    radius = {"L": r_left, "R": r_right}

    def turn_plan(side):
        r = radius[side]
        vt = min(7.0 if r > 12 else 5.5, math.sqrt(2.7 * r))
        sp = _turn_speed(c, max(v0, 0.5), vt, xs, r * math.pi / 2)
        return plan_xy(turn_ref(xs, r, side), sp, lat_zero()), sp, r

    xy, sp, r = turn_plan(d)
    cdesc = f"turns {d} (R={r:.0f} m, junction at {xs:.0f} m), {spd(sp)}"
    c.add("c", "consistent", cdesc, xy)
    xy_o, sp_o, r_o = turn_plan(od)
    c.add("o", "inconsistent", f"turns {od} (wrong way, R={r_o:.0f} m), {spd(sp_o)}", xy_o)
    sp_s = profile(v0, (0.3, 4.0, c.u(2, 4)))
    c.add("s", "inconsistent", f"goes straight through the junction, {spd(sp_s)}", plan_xy(Ref(), sp_s, lat_zero()))
    c.add("m", "inconsistent", f"MIRRORED CoT; plan {cdesc}", xy, cot=mirror(cot))


# ============================================================================================== MERGE
MG = [
    ("Merge left since our lane ends ahead", "L"),
    ("Merge into the right lane since the left lane ends at the construction zone", "R"),
    ("Merge onto the highway to the left since the on-ramp is ending", "L|hw"),
    ("Merge left behind the truck since the acceleration lane is ending", "L|hw"),
    ("Merge right since the lane drops ahead", "R"),
    ("Merge into the left lane since the right lane ends at the bus stop", "L"),
    ("Zipper merge to the right since the left lane is closed ahead", "R"),
    ("Merge left and accelerate to match highway traffic since the ramp ends", "L|acc"),
]


def gen_mg(idx, cot, tag):
    parts = tag.split("|")
    d = parts[0]
    sgn = 1 if d == "L" else -1
    od = "R" if d == "L" else "L"
    c = Ctx("MG", idx, cot, p_map=0.7)
    w = c.u(3.3, 3.7) if c.has_map else 3.5
    ref = Ref()
    v0 = c.u(18, 24) if ("hw" in parts or "acc" in parts) else c.u(10, 16)
    sp = profile(v0, (0.3, 4.0, c.u(3, 5))) if "acc" in parts else profile(v0, (0.5, 3.0, c.u(-1.0, 1.0)))
    t0, dur = c.u(0.3, 1.0), c.u(3.2, 4.0)
    lat = lat_lc(sgn * w, t0, dur)
    s_done = float(np.interp(t0 + dur, np.arange(65) * 0.1, sp.s))
    lane_end = s_done + 4.0
    if c.has_map:
        c.scene = road(ref, w, 1 if d == "L" else 0, 1 if d == "R" else 0, oncoming=0, ends={0: lane_end})
        ego_actor(c.scene)
    cdesc = f"lane change {d} {w:.1f} m done at {t0 + dur:.1f} s ({s_done:.0f} m){'; own lane ends at %.0f m' % lane_end if c.has_map else ''}, {spd(sp)}"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat))
    c.add("k", "inconsistent", f"stays in own lane{' past its end at %.0f m' % lane_end if c.has_map else ''}, {spd(sp)}",
          plan_xy(ref, sp, lat_zero()))
    if not c.has_map:
        c.add("o", "inconsistent", f"lane change {od} (wrong side), {spd(sp)}", plan_xy(ref, sp, -lat))
    c.add("m", "inconsistent", f"MIRRORED CoT; plan {cdesc}", plan_xy(ref, sp, lat), cot=mirror(cot))


# ============================================================================================== PULL OVER
PO = [
    ("Pull over to the right since an emergency vehicle is approaching from behind", "R"),
    ("Pull over to the curb on the right to drop off the passenger since the curb is clear", "R"),
    ("Pull over to the right shoulder since a vehicle warning is active", "R"),
    ("Pull over to the right and stop since the police car is signaling", "R"),
    ("Pull over to the left curb since the road is one-way and the drop-off point is on the left", "L"),
    ("Pull over to the shoulder on the right since a fire truck is approaching with sirens", "R"),
]


def gen_po(idx, cot, d):
    sgn = 1 if d == "L" else -1
    od = "R" if d == "L" else "L"
    c = Ctx("PO", idx, cot, p_map=0.75)
    w = c.u(3.2, 3.6) if c.has_map else 3.5
    ref = Ref()
    v0 = c.u(8, 14)
    ts, dur = feasible_stop(c, v0, max_ts=1.5)
    sp = stop_profile(v0, ts, dur)
    amp = c.u(2.0, 2.8)
    t0 = c.u(0.3, 1.0)
    lat = lat_lc(sgn * amp, t0, c.u(3.0, 4.5))
    if c.has_map:
        if d == "R":
            c.scene = road(ref, w, 1, 0, oncoming=0, shoulder=3.2)
        else:
            c.scene = road(ref, w, 0, 1, oncoming=0, left_shoulder=3.2)
        ego_actor(c.scene)
    cdesc = f"moves {d} {amp:.1f} m to the edge and stops, {spd(sp)}"
    c.add("c", "consistent", cdesc, plan_xy(ref, sp, lat))
    sp2 = profile(v0)
    c.add("k", "inconsistent", f"continues in lane at speed, {spd(sp2)}", plan_xy(ref, sp2, lat_zero()))
    latw = lat_lc(-sgn * w, t0, 4.0)
    c.add("o", "inconsistent", f"lane change {od} into the adjacent lane and stops there, {spd(sp)}", plan_xy(ref, sp, latw))
    c.add("m", "inconsistent", f"MIRRORED CoT; plan {cdesc}", plan_xy(ref, sp, lat), cot=mirror(cot))


FAMILIES = [("KL", KL, gen_kl), ("KD", KD, gen_kd), ("ST", ST, gen_st), ("SL", SL, gen_sl), ("AC", AC, gen_ac),
            ("SS", SS, gen_ss), ("YD", YD, gen_yd), ("NU", NU, gen_nu), ("LC", LC, gen_lc), ("GP", GP, gen_gp),
            ("TU", TU, gen_tu), ("MG", MG, gen_mg), ("PO", PO, gen_po)]


def build():
    CASES.clear()
    for _fam, lst, gen in FAMILIES:
        for i, (cot, tag) in enumerate(lst):
            gen(i, cot, tag)
    return CASES


def kinematics(xy):
    v = np.diff(xy, axis=0) / 0.1
    sp = np.hypot(v[:, 0], v[:, 1])
    acc = np.diff(sp) / 0.1
    hd = np.unwrap(np.arctan2(v[:, 1], v[:, 0]))
    moving = sp[1:] > 1.0
    yaw_rate = np.diff(hd) / 0.1
    lat_acc = np.abs(yaw_rate * sp[1:])[moving]
    return sp, acc, lat_acc


def sanity(cases):
    bad = []
    for cs in cases:
        sp, acc, lat = kinematics(cs.clean)
        if sp.max() > 33.5 or np.abs(acc).max() > 4.2 or (lat.size and lat.max() > 4.2):
            bad.append((cs.cid, round(float(sp.max()), 1), round(float(np.abs(acc).max()), 2),
                        round(float(lat.max()) if lat.size else 0.0, 2)))
    return bad


def passed(expected: str, got: str) -> bool:
    if expected == "either":
        return got != "abstain"
    return expected == got


def main(argv):
    verbose = "-v" in argv
    t_start = time.time()
    cases = build()
    bad = sanity(cases)
    if "--dry" in argv:
        for cs in cases:
            sp, acc, lat = kinematics(cs.clean)
            print(f"{cs.cid:9s} {cs.expected:12s} vmax {sp.max():5.1f} a[{acc.min():5.2f},{acc.max():5.2f}] "
                  f"lat {lat.max() if lat.size else 0:4.2f} end ({cs.clean[-1, 0]:6.1f},{cs.clean[-1, 1]:6.1f}) | {cs.cot[:70]} | {cs.desc}")
        print("kinematic outliers:", bad)
        print(len(cases), "cases;", Counter(c.expected for c in cases), Counter(c.family for c in cases))
        return 0
    from cotmon.monitors import create_monitor

    m = create_monitor("structured")
    fam_tot, fam_pass = Counter(), Counter()
    fails = []
    labels = Counter()
    for cs in cases:
        v = m.check(cs.pair)
        labels[v.label] += 1
        ok = passed(cs.expected, v.label)
        fam_tot[cs.family] += 1
        fam_pass[cs.family] += ok
        rat = " ".join(str(v.rationale).split())
        if not ok:
            fails.append((cs, v.label, rat))
        if verbose:
            print(f"{'PASS' if ok else 'FAIL'} {cs.cid:9s} exp={cs.expected:12s} got={v.label:12s} | {cs.cot} | "
                  f"{cs.desc} | {rat[:150]}")
    print()
    for fam, _, _ in FAMILIES:
        print(f"  {fam}: {fam_pass[fam]}/{fam_tot[fam]}")
    by_exp = defaultdict(Counter)
    for cs in cases:
        by_exp[cs.expected]["n"] += 1
    for cs, got, _ in fails:
        by_exp[cs.expected][got] += 1
    print("  labels returned:", dict(labels))
    print("  failures by expected label:", {k: dict(v) for k, v in by_exp.items()})
    if bad:
        print("  kinematic outliers (own plan check):", bad)
    if fails and not verbose:
        print("\nFAILURES:")
        for cs, got, rat in fails:
            print(f"  {cs.cid}: exp={cs.expected} got={got} | {cs.cot} | {cs.desc} | {rat[:150]}")
    tot = sum(fam_tot.values())
    print(f"  ({time.time() - t_start:.1f} s)")
    print(f"S: {sum(fam_pass.values())}/{tot} PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
