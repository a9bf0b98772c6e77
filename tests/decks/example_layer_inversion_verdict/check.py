#!/usr/bin/env python3
"""What `./fluidbed example` shows a newcomer (examples/layer-inversion/run.sh, default STAGES=inversion):
three well-mixed beds of Jean & Fan's mixture I fluidized at 0.6, 1.0 and 1.5 cm/s, the force ratio
F_L/F_S of each and the verdict line with the inversion velocity. Checks against numbers that do not
come from the code: the ratio is above 1 at 0.6 cm/s and below 1 at 1.5 cm/s (Jean & Fan 1986 measured
the inversion at 0.99 cm/s, inside the range), the verdict's U_inv lies between 0.8 and 1.3 cm/s (the
measured 0.99 +- 30 %: the example's beds are small and short), and the plot and CSV files it names
exist. Runs the script as a user would (python, lmp and fluidbed-tool from the build).
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", "..", ".."))
args = deck_args(__doc__)
checks = Checks("example_layer_inversion_verdict.np%d" % args.np)
out = os.path.join(args.workdir, "output")
env = dict(os.environ, FLUIDBED_LMP=args.lmp, FLUIDBED_TOOL=os.path.join(os.path.dirname(args.lmp), "fluidbed-tool"),
           OUT=out, NP=str(args.np))
if args.mpirun:
    env["FLUIDBED_MPIRUN"] = args.mpirun
p = subprocess.run([os.path.join(repo, "examples", "layer-inversion", "run.sh")], env=env, capture_output=True,
                   text=True)
print(p.stdout)
print(p.stderr, file=sys.stderr)
checks.true(p.returncode == 0, "run.sh exits 0 (got %d)" % p.returncode)
ratios = {float(m.group(1)): float(m.group(2))
          for m in re.finditer(r"U0 ([0-9.]+) cm/s: F_L/F_S = ([0-9.]+)", p.stdout)}
checks.true(sorted(ratios) == [0.6, 1.0, 1.5], "a ratio at each of 0.6, 1.0, 1.5 cm/s (got %s)" % sorted(ratios))
if 0.6 in ratios and 1.5 in ratios:
    checks.true(ratios[0.6] > 1.0, "F_L/F_S > 1 at 0.6 cm/s: large on top below U_inv (%.3f)" % ratios[0.6])
    checks.true(ratios[1.5] < 1.0, "F_L/F_S < 1 at 1.5 cm/s: small on top above U_inv (%.3f)" % ratios[1.5])
m = re.search(r"VERDICT: the layers invert at U_inv = ([0-9.]+) \+- ([0-9.]+) cm/s", p.stdout)
checks.true(m is not None, "the verdict line gives U_inv")
if m:
    checks.true(0.8 <= float(m.group(1)) <= 1.3, "U_inv %s cm/s within 0.8-1.3 (Jean & Fan: 0.99)" % m.group(1))
for f in ("force_ratio.png", "force_ratio_summary.csv", "inversion.csv"):
    path = os.path.join(out, "inversion", f)
    checks.true(os.path.exists(path) and path in p.stdout, "%s written and named in the output" % f)
sys.exit(checks.report())
