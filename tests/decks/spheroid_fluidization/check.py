#!/usr/bin/env python3
"""CI-sized run of the spheroid-fluidization study (examples/spheroid-fluidization/study.py --ci).

The pipeline: in.pour pours 300 spheres (AR 1) and 300 oblate spheroids (AR 0.5) of the thesis'
Table 4-2 material into the slot, in.fluidize fluidizes each bed for 0.3 s at U0 = 0.03 m/s (below
U_mf: a fixed bed) and 0.15 m/s (fluidized), study.py reduces the last 0.1 s and writes the CSVs and
plots. Checks, against references independent of the code:
  * every run has the 300 particles, and the poured beds are at rest on the floor (wall force = weight);
  * the fixed bed of spheres at 0.03 m/s: frictional pressure drop within 25% of the uniform-bed
    prediction of the Hoelzer-Sommerfeld law in the Di Felice form (tests/reference/drag_reference.py,
    dp = N f_d(U0/eps)/(eps A) at the bed's own voidage; the bed is 5 diameters deep between two walls,
    whose more open wall zones let the flow bypass: measured 0.86 on 1 rank, 0.82 on 2), and between
    0.5 and 1.1 of Ergun (1952) (measured 0.65: the Di Felice form gives less than Ergun in dense beds
    at Re ~ 300);
  * the fluidized beds at 0.15 m/s carry their buoyant weight: dp/W = 1 within 10%;
  * oblate spheroids poured under gravity lie flat-ish: their mean orientation angle (symmetry axis vs
    z) is well below the 57.3 deg of isotropic orientations;
  * regression guard (not proof): the reduced numbers equal those of the reference log of this rank
    count (examples/spheroid-fluidization/reference/) within tolerances of about twice the measured
    1 vs 2 rank spread (the pour is chaotic: 1 and 2 ranks gave dp/W within 0.024, voidage within
    0.009, the mean angle of the oblate beds within 4.1 deg);
  * restartability: a second study.py call finds every run finished and runs nothing.
"""
import csv
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args  # noqa: E402
from fluidbed_reference import sphere_drag  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", "..", ".."))
example = os.path.join(repo, "examples", "spheroid-fluidization")
args = deck_args(__doc__)
checks = Checks("spheroid_fluidization.np%d" % args.np)
out = os.path.join(args.workdir, "study")
env = dict(os.environ, FLUIDBED_LMP=args.lmp)
if args.mpirun:
    env["FLUIDBED_MPIRUN"] = args.mpirun
cmd = [sys.executable, os.path.join(example, "study.py"), "--ci", "--np", str(args.np), "--out", out]
p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                   timeout=1500)
print(p.stdout[-3000:])
checks.true(p.returncode == 0, "study.py --ci exits 0 (got %d)" % p.returncode)

# the poured beds: at rest, the floor and walls carry the weight
for ar in ("1.0", "0.5"):
    lg = os.path.join(out, "log.pour.AR%s.N300" % ar)
    packed = [l.split() for l in open(lg) if l.startswith("PACKED ")] if os.path.exists(lg) else []
    checks.true(bool(packed), "AR %s: poured bed written" % ar)
    if packed:
        v = dict(zip(packed[-1][1::2], packed[-1][2::2]))
        checks.true(int(v["atoms"]) == 300, "AR %s: 300 particles poured" % ar)
        checks.close(-float(v["wall_force_z"]), float(v["weight"]), "AR %s: wall force = weight" % ar, rtol=0.01)
        checks.true(int(v["failures"]) == 0, "AR %s: no contact-detection failures" % ar)

rows = {}
if os.path.exists(os.path.join(out, "runs.csv")):
    for r in csv.DictReader(open(os.path.join(out, "runs.csv"))):
        rows[(float(r["AR"]), float(r["U0"]))] = {k: float(v) for k, v in r.items()}
checks.true(len(rows) == 4, "runs.csv: 2 aspect ratios x 2 velocities (%d rows)" % len(rows))
for key, r in rows.items():
    checks.true(int(r["npart"]) == 300, "AR %g U0 %g: 300 particles" % key)
    checks.true(all(math.isfinite(v) for v in r.values()), "AR %g U0 %g: finite row" % key)


def ergun(u0, eps, h, d, mu=1.0e-3, rho=1000.0):
    # Ergun (1952): dp/L = 150 mu U (1-eps)^2/(eps^3 d^2) + 1.75 rho U^2 (1-eps)/(eps^3 d)
    return h * (150 * mu * u0 * (1 - eps) ** 2 / (eps ** 3 * d * d) + 1.75 * rho * u0 * u0 * (1 - eps) / (eps ** 3 * d))


dv, rhop, W, D = 9.525e-3, 2160.3, 0.127, 4 * 9.525e-3
Wb = 300 * (rhop - 1000.0) * math.pi / 6 * dv ** 3 * 9.81 / (W * D)
if (1.0, 0.03) in rows:
    r = rows[(1.0, 0.03)]
    checks.true(0.34 < r["eps"] < 0.50, "fixed bed of spheres: voidage %.3f of a poured packing" % r["eps"])
    law = 300 * sphere_drag("holzer-sommerfeld", 1000.0, 1.0e-3, dv, r["eps"], 0.03 / r["eps"]) / (r["eps"] * W * D)
    checks.close(r["dpW"] * Wb, law, "fixed bed of spheres: dp vs the drag law's uniform bed", rtol=0.25)
    er = r["dpW"] * Wb / ergun(0.03, r["eps"], r["h_bed"], dv)
    checks.true(0.5 < er < 1.1, "fixed bed of spheres: dp / Ergun = %.3f in (0.5, 1.1)" % er)
    checks.true(r["dpW"] < 0.8, "fixed bed of spheres at 0.03 m/s is not fluidized (dp/W %.3f)" % r["dpW"])
for ar in (1.0, 0.5):
    if (ar, 0.15) in rows:
        checks.close(rows[(ar, 0.15)]["dpW"], 1.0, "AR %g at 0.15 m/s: dp / buoyant weight" % ar, rtol=0.10)
if (0.5, 0.03) in rows:
    th = rows[(0.5, 0.03)]["theta"]
    checks.true(5.0 < th < 50.0, "poured oblate spheroids (AR 0.5) lie flat-ish: mean angle %.1f deg < 50 (isotropic 57.3)" % th)

# regression guard against the reference log of this rank count
ref = os.path.join(example, "reference", "log.17Dec26.spheroid-fluidization-ci.g++.%d" % args.np)
checks.true(os.path.exists(ref), "reference log %s exists" % os.path.basename(ref))
if os.path.exists(ref):
    refrows = {}
    for line in open(ref):
        m = re.search(r"RESULT AR (\S+) U0 (\S+) dpW (\S+) eps (\S+) theta (\S+)", line)
        if m:
            refrows[(float(m.group(1)), float(m.group(2)))] = [float(m.group(i)) for i in (3, 4, 5)]
    checks.true(len(refrows) == 4, "reference log has 4 RESULT lines")
    for key, (dpw, eps, th) in refrows.items():
        if key in rows:
            r = rows[key]
            checks.close(r["dpW"], dpw, "AR %g U0 %g: dp/W as in the reference log" % key, atol=0.05)
            checks.close(r["eps"], eps, "AR %g U0 %g: voidage as in the reference log" % key, atol=0.02)
            checks.close(r["theta"], th, "AR %g U0 %g: mean angle as in the reference log" % key, atol=8.0)

for f in ("runs.csv", "summary.csv", "fluidization.png"):
    checks.true(os.path.exists(os.path.join(out, f)), "%s written" % f)
p2 = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                    timeout=300)
checks.true(p2.returncode == 0 and "running to" not in p2.stdout and "pouring" not in p2.stdout,
            "a second call resumes: nothing left to run")
sys.exit(checks.report())
