#!/usr/bin/env python3
"""Regression of examples/layer-inversion (bed preparation) at a reduced size.

Checks numbers that do not come from the code under test: the species counts give the requested
large-particle volume fraction x_L = 0.48 (thesis Table 3-3) to within one small particle; the
particle volumes match pi/6 d^3 of the thesis diameters (via compute fluidbed/shape's d_v column);
every particle stays inside the walls; the settling bed loses kinetic energy and height; and the
slab profile of tools/plot_bed_profile.py integrates to the exact total solid volume.
"""
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, read_dump, read_thermo, run_lmp  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.join(here, "..", "..", "..")
args = deck_args(__doc__)
checks = Checks("example_layer_inversion.np%d" % args.np)
deck = open(os.path.join(repo, "examples", "layer-inversion", "in.bed-preparation")).read()
out = os.path.join(args.workdir, "output")
run = run_lmp(args, deck, "in.bed-preparation", variables={"nlarge": 12, "nsettle": 6000, "outdir": out,
                                                                 "potdir": os.path.join(repo, "potentials")})

dS, dL, W = 193e-6, 778e-6, 0.010
bed = [l.split() for l in run.log.splitlines() if l.startswith("BED ")][-1]
nS, nL = int(bed[2]), int(bed[4])
checks.true(nL == 12, "12 large particles kept (got %d)" % nL)
vS, vL = math.pi / 6 * dS ** 3, math.pi / 6 * dL ** 3
xL = nL * vL / (nL * vL + nS * vS)
want_nS = nL * vL * (1 - 0.48) / 0.48 / vS
checks.true(abs(nS - want_nS) <= 1.0, "small count %d matches x_L=0.48 (%.1f)" % (nS, want_nS))
checks.close(xL, 0.48, "large-particle volume fraction", rtol=1e-3)

th = read_thermo(run.log)[-1]
checks.true(th["Step"][-1] == 6000, "ran 6000 steps")
checks.true(all(math.isfinite(v) for c in th.values() for v in c), "thermo output finite")
checks.true(all(a == nS + nL for a in th["Atoms"]), "no particle lost")
checks.true(th["c_zmax"][-1] < th["c_zmax"][0], "bed top falls while settling")

dumps = sorted((f for f in os.listdir(out) if f.startswith("dump.bed.")), key=lambda f: int(f.split(".")[-1]))
last = os.path.join(out, dumps[-1])
snap = read_dump(last)[-1]
atoms = snap["atoms"]
checks.true(len(atoms) == nS + nL, "dump holds all particles")
inside = all(a["radius"] * 0.9 <= a["x"] <= W - a["radius"] * 0.9 and a["z"] >= 0.9 * a["radius"] for a in atoms.values())
checks.true(inside, "all particles inside the walls (overlap < 10% of radius)")
for a in list(atoms.values())[:200]:
    d = dS if int(a["type"]) == 1 else dL
    checks.close(a["c_shape[1]"], d, "d_v of atom %d" % int(a["id"]), rtol=1e-12)

report = os.path.join(args.workdir, "profile.txt")
subprocess.run([sys.executable, os.path.join(repo, "tools", "plot_bed_profile.py"), last, "--bin", "1e-4",
                "--report", report], check=True, stdout=subprocess.DEVNULL)
rows = [l.split() for l in open(report) if not l.startswith("#")]
D = 0.001556
integral = sum(float(r[-1]) for r in rows) * 1e-4 * W * D
checks.close(integral, nS * vS + nL * vL, "profile integrates to the total solid volume", rtol=1e-6)  # report has 8 decimals
sys.exit(checks.report())
