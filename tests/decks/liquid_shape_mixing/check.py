#!/usr/bin/env python3
"""CI-sized run of the liquid shape-mixing study (examples/liquid-shape-mixing/study.py --ci; thesis Ch. 6).

The pipeline: ../gas-shape-mixing/in.pour-binary pours 400 particles of the Table 6-1 material (200
spheres + 200 spheroids): AR(1,1) with random types ("mixed") and AR(1,0.5) spheres below / spheroids on
top ("segregated", thesis Fig. 6-1a); in.fluidize fluidizes them with water at U0 = 0.13 m/s for 0.2 s (in
two resumed chunks) with the modified drag model (Eq. 5-3); study.py reduces the last 0.1 s, averages the
sphere-fraction profile, runs the sample-size scan and writes CSVs and plots.
Checks, against references independent of the code:
  * the poured beds are complete, 50/50, at rest (wall force = weight), the segregated one layered;
  * the mixing index of the initial beds equals the loop-by-loop Lacey/Feng reference over the first dump;
    the randomly assigned bed lies within 3 sd of random relabellings (M ~ 1), the segregated start far below;
  * once fluidized (U0 ~ 2.7 U_mf) the beds carry their buoyant weight: dp/W = 1 within 10 %, and the mean
    vertical forces per species sum to ~1 (Newton's second law, Sec. 6.4.3);
  * AR(1,1): the identical components feel the same mean particle-fluid force (ratio 1 within 10 %);
  * the sphere-fraction profile of the segregated bed (Fig. 6-4): spheres dominate the lowest layers and are
    a minority in the highest populated ones; the profile of the mixed bed averages to the bed's 0.5;
  * regression guard (not proof): the reduced numbers equal the reference log of this rank count
    (examples/liquid-shape-mixing/reference/) within tolerances set by the 1 vs 2 rank spread;
  * restartability: a second study.py call finds every run finished and runs nothing.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args  # noqa: E402
import shape_mixing_checks as smc  # noqa: E402

args = deck_args(__doc__)
checks = Checks("liquid_shape_mixing.np%d" % args.np)
out, cmd, env, p = smc.run_study(args, "liquid-shape-mixing")
checks.true(p.returncode == 0, "study.py --ci exits 0 (got %d)" % p.returncode)
smc.check_pours(checks, out, [("mixed", "1.0"), ("segregated", "0.5")], 400)

rows = smc.read_rows(out)
keys = [(1.0, 0.13, "mns", "mixed"), (0.5, 0.13, "mns", "segregated")]
smc.check_rows(checks, rows, keys, keys, 0.10, "buoyant weight")
if keys[0] in rows:
    checks.close(rows[keys[0]]["pf_ratio"], 1.0, "AR(1,1): identical components, particle-fluid force ratio", rtol=0.10)
smc.check_initial_mixing(checks, out, keys[0], 0.0105, rows.get(keys[0], {}).get("M_start", float("nan")), True)
smc.check_initial_mixing(checks, out, keys[1], 0.0105, rows.get(keys[1], {}).get("M_start", float("nan")), False)

prof = {}
if os.path.exists(os.path.join(out, "profiles.csv")):
    for r in csv.DictReader(open(os.path.join(out, "profiles.csv"))):
        if float(r["solids_fraction"]) > 0.1:
            prof.setdefault(r["config"], []).append((float(r["z"]), float(r["sphere_fraction"]),
                                                     float(r["solids_fraction"])))
seg = sorted(prof.get("segregated", []))
checks.true(len(seg) >= 4, "segregated bed: profile with >= 4 populated layers (%d)" % len(seg))
if len(seg) >= 4:
    checks.true(seg[0][1] > 0.7 and seg[-1][1] < 0.3, "segregated AR(1,0.5): sphere fraction %.2f at the bottom, "
                "%.2f at the top" % (seg[0][1], seg[-1][1]))
mix = prof.get("mixed", [])
if mix:
    avg = sum(x * phi for _, x, phi in mix) / sum(phi for _, _, phi in mix)
    checks.close(avg, 0.5, "mixed AR(1,1): solids-weighted mean sphere fraction of the profile", atol=0.05)

ref = os.path.join(smc.repo, "examples", "liquid-shape-mixing", "reference",
                   "log.22Dec26.liquid-shape-mixing-ci.g++.%d" % args.np)
smc.check_reference(checks, rows, ref, {"M": 0.15, "M_start": 1e-3, "dpW": 0.05, "z1": 0.01, "z2": 0.01,
                                        "pf1": 0.1, "pf2": 0.1})
for f in ("runs.csv", "mixing_vs_u.csv", "mixing_vs_ar.csv", "profiles.csv", "sample_scan.csv",
          "mixing_vs_time.png", "profiles.png", "snapshots.png"):
    checks.true(os.path.exists(os.path.join(out, f)), "%s written" % f)
smc.check_resume(checks, cmd, env)
sys.exit(checks.report())
