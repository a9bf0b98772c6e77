#!/usr/bin/env python3
"""CI-sized run of the gas shape-mixing study (examples/gas-shape-mixing/study.py --ci; thesis Ch. 5).

The pipeline: in.pour-binary pours 400 particles of the Table 5-1 material (200 spheres + 200 spheroids)
twice: AR(1,1) with random types ("mixed") and AR(1,0.5) spheres below / spheroids on top
("segregated"); in.fluidize fluidizes them with air at U = 2.4 m/s for 0.2 s (in two resumed chunks):
AR(1,1) with the modified drag model (multi-nonspherical, Eq. 5-3) and with the mono-sized model
(holzer-sommerfeld with the Rong 2013 exponent, which Eq. 5-3 reduces to for identical spheres), AR(1,0.5)
with Eq. 5-3; study.py reduces the last 0.1 s, runs the sample-size scan and writes CSVs and plots.
Checks, against references independent of the code:
  * the poured beds are complete, 50/50, at rest (wall force = weight), the segregated one layered;
  * the mixing index of the initial beds equals the loop-by-loop Lacey/Feng reference
    (tests/reference/lacey_feng_reference.py) over the first dump; the randomly assigned bed lies within
    3 sd of random relabellings of the same positions (M ~ 1), the segregated start far below;
  * AR(1,1): the two drag models give identical forces per component (thesis Fig. 5-3a): the series agree
    to 1e-6 until the trajectories part (first 0.05 s; the round-off differences of the two code
    paths reach 1e-8 at 0.06 s and 1e-4 at 0.2 s), and in each run the two identical
    components feel the same mean particle-fluid force (ratio 1 within 10 %);
  * once fluidized the AR(1,1) beds carry their weight: time-averaged dp/W = 1 within 15 %, and the mean
    vertical forces per species sum to ~1 (Newton's second law of a steady bed, Sec. 5.5.3); the
    segregated AR(1,0.5) bed is still in its start-up transient at 0.2 s (its light top layer of discs is
    lifted as a slug and falls back: dp/W ~ 0.5), so it is checked for its segregation only;
  * regression guard (not proof): the reduced numbers equal the reference log of this rank count
    (examples/gas-shape-mixing/reference/) within tolerances set by the 1 vs 2 rank spread;
  * restartability: a second study.py call finds every run finished and runs nothing.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args  # noqa: E402
import shape_mixing_checks as smc  # noqa: E402
sys.path.insert(0, os.path.join(smc.repo, "tools"))
import fluidbed_study as fs  # noqa: E402

args = deck_args(__doc__)
checks = Checks("gas_shape_mixing.np%d" % args.np)
out, cmd, env, p = smc.run_study(args, "gas-shape-mixing")
checks.true(p.returncode == 0, "study.py --ci exits 0 (got %d)" % p.returncode)
smc.check_pours(checks, out, [("mixed", "1.0"), ("segregated", "0.5")], 400)

rows = smc.read_rows(out)
MNS, HS = "mns", "hs-exponent-rong2013"
keys = [(1.0, 2.4, MNS, "mixed"), (1.0, 2.4, HS, "mixed"), (0.5, 2.4, MNS, "segregated")]
smc.check_rows(checks, rows, keys, keys[:2], 0.15, "weight")
for key in keys[:2]:
    if key in rows:
        checks.close(rows[key]["pf_ratio"], 1.0, "%s: identical components, particle-fluid force ratio" % (key,),
                     rtol=0.10)

# the two drag models on AR(1,1): identical forces per component until chaos parts the trajectories
a = fs.Series(os.path.join(smc.run_dir(out, keys[0]), "run.series.txt"))
b = fs.Series(os.path.join(smc.run_dir(out, keys[1]), "run.series.txt"))
wa, wb = a.window(-1.0, 0.05), b.window(-1.0, 0.05)
checks.true(len(wa) >= 6 and len(wa) == len(wb), "AR(1,1): both drag models have the first 0.05 s")
for col in ("drag1", "drag2", "pg1", "pg2", "pf1", "pf2", "dp"):
    if wa and wb:
        worst = max(abs(x - y) / max(abs(x), abs(y), 1e-12) for x, y in zip(a.col(col, wa), b.col(col, wb)))
        checks.true(worst < 1e-6, "AR(1,1): %s of multi-nonspherical = mono-sized model (rel. diff %.1e)" % (col, worst))

smc.check_initial_mixing(checks, out, keys[0], 0.0105, rows.get(keys[0], {}).get("M_start", float("nan")), True)
smc.check_initial_mixing(checks, out, keys[2], 0.0105, rows.get(keys[2], {}).get("M_start", float("nan")), False)
if keys[2] in rows:
    checks.true(rows[keys[2]]["z1"] < rows[keys[2]]["z2"], "AR(1,0.5): the spheres stay lower after 0.2 s")

ref = os.path.join(smc.repo, "examples", "gas-shape-mixing", "reference", "log.22Dec26.gas-shape-mixing-ci.g++.%d" % args.np)
smc.check_reference(checks, rows, ref, {"M": 0.15, "M_start": 1e-3, "dpW": 0.08, "z1": 0.01, "z2": 0.01,
                                        "pf1": 0.1, "pf2": 0.1})
for f in ("runs.csv", "mixing_vs_u.csv", "mixing_vs_ar.csv", "profiles.csv", "sample_scan.csv",
          "mixing_vs_time.png", "mixing_vs_u_ar.png", "profiles.png", "snapshots.png"):
    checks.true(os.path.exists(os.path.join(out, f)), "%s written" % f)
smc.check_resume(checks, cmd, env)
sys.exit(checks.report())
