#!/usr/bin/env python3
"""fix fluidbed/cfd's default void-fraction mapping gives the bed weight with small noise on the grids users
pick (the thesis' cells are 1.6-2 particle diameters; issue: `mapping centre`, once the default, swung the
pressure drop by +-35 kPa where the signal is ~50 Pa).

A liquid-fluidized bed of 630 glass beads (2 mm, 2500 kg/m3) in water at U0 = 6 cm/s (about 3 U_mf), in a
24 mm wide slot, run for 1 s and averaged over t > 0.5 s, without a mapping keyword:
  * a quasi-2D slot 7.2 mm thick (one cell through it) on 8 x 1 x 50 cells of 3 mm = 1.5 d;
  * a 3-D slot 8 mm thick on 6 x 2 x 38 cells of 4 mm = 2 d (cubic cells, two across the thickness);
  * the quasi-2D slot on 16 x 1 x 100 cells of 1.5 mm = 0.75 d (cells smaller than the particles).
Checks, against the buoyant bed weight per area W = N (rho_p - rho_f) pi/6 d^3 g / A computed here:
  * time-averaged frictional pressure drop dp / W = 1 within 3%;
  * its standard deviation over the window below 0.1 W (measured 0.06, 0.05 and 0.09);
  * no cell at the porosity floor at any thermo step (fix output 13; centre on cells smaller than the
    particles put ~190 cells there);
  * the log names the mapping in use (kernel, auto width = 3 mm / 4 mm, the smallest resolved edge);
and, to show the check can fail, the quasi-2D bed with `mapping centre` for 0.3 s: standard deviation of
dp / W above 5 (measured ~140) and the centre-mapping warning printed.
"""
import math
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, deck_value, read_thermo, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("cfd_default_mapping.np%d" % args.np)
deck = open(os.path.join(os.path.dirname(__file__), "in.bed")).read()
d = deck_value(deck, "variable d equal", index=0)
rhop = deck_value(deck, "set type 1", key="density")
rhof = deck_value(deck, "fix cfd all fluidbed/cfd", key="density")
dt = deck_value(deck, "timestep", index=0)
g = 9.81


def window(run, ly, t_from):
    th = read_thermo(run.log)[-1]
    n = th["v_np"][-1]
    w = n * (rhop - rhof) * math.pi / 6 * d ** 3 * g / (0.024 * ly)
    dpw = [p / w for t, p in zip(th["Time"], th["f_cfd[2]"]) if t > t_from]
    checks.true(all(x == n for x in th["v_np"]), "no particle lost")
    return statistics.mean(dpw), statistics.pstdev(dpw), n


for name, ly, cells, sigma in (("slot", 0.0072, (8, 1, 50), 0.003), ("3d", 0.008, (6, 2, 38), 0.15 / 38),
                               ("fine", 0.0072, (16, 1, 100), 0.0015)):
    run = run_lmp(args, deck, "in.%s" % name, variables={"ly": ly, "nx": cells[0], "ny": cells[1], "nz": cells[2]})
    mean, sd, n = window(run, ly, 0.5)
    print("%s (%d x %d x %d cells, %d particles): dp/W = %.4f, sd %.4f" % (name, *cells, n, mean, sd))
    checks.close(mean, 1.0, "%s: time-averaged dp / W, default mapping" % name, rtol=0.03)
    checks.true(sd < 0.1, "%s: sd(dp / W) = %.4f < 0.1 with the default mapping" % (name, sd))
    floor = max(read_thermo(run.log)[-1]["f_cfd[13]"])
    checks.true(floor == 0, "%s: no cell at the porosity floor (at most %d)" % (name, floor))
    m = re.search(r"mapping kernel, sigma = ([0-9.e+-]+) m \(auto", run.output)
    checks.true(m is not None and abs(float(m.group(1)) / sigma - 1) < 1e-5,
                "%s: default mapping is the kernel of width %.4g m (got %r)" % (name, sigma, m and m.group(1)))
    checks.true(not [l for l in run.output.splitlines() if l.startswith("WARNING") and "mapping" in l],
                "%s: no mapping warning with the default" % name)

nshort = int(round(0.3 / dt))
run = run_lmp(args, deck, "in.centre", variables={"nsteps": nshort, "mapkw": "mapping centre"})
mean, sd, n = window(run, 0.0072, 0.1)
print("slot with mapping centre (0.3 s): dp/W = %.3f, sd %.3f" % (mean, sd))
checks.true(sd > 5.0, "mapping centre: sd(dp / W) = %.3g > 5 (the noise the default avoids)" % sd)
checks.true(any(l.startswith("WARNING") and "mapping centre" in l for l in run.output.splitlines()),
            "mapping centre: the warning is printed")
sys.exit(checks.report())
