#!/usr/bin/env python3
"""Soak: tens of thousands of coupled steps of a fluidized bed of spheroids, with every style of the
package (pair fluidbed/hertz/ellipsoid + fix fluidbed/wall/ellipsoid in a slot thinner than twice the
contact range, fix fluidbed/cfd + fluidbed/drag holzer-sommerfeld, computes fluidbed/forces, shape,
segregation, mixing), in three segments joined by write_restart / read_restart in new processes
(4 N steps in all; N = 10000, dt = 1e-5 s: 0.4 s of a bed that falls, settles and fluidizes).

* No particle is lost (thermo_modify lost error) and the particle count and mass never change.
* Every thermo value of every segment is finite.
* Each segment continues where the last ended: at the restart step the particle count, mass and
  kinetic energy are those of the end of the previous segment (to 1e-10), the bed voidage from the
  particles (fix fluidbed/cfd output 15) too, and the fluid's pressure drop to 1e-6.
* Memory stays flat: the maximum resident set size of rank 0 after 7 N/4 more steps of the last
  segment exceeds the one after its first N/4 by less than 2 % + 1 MB (LAMMPS' info memory).
* The run did what it is for: contact histories of two images of one partner were matched (compute
  pair column 7 > 0), no contact detection failed, and at the end the bed is fluidized and carried by
  the fluid: the dynamic pressure drop over the last segment's second half averages the buoyant
  weight per area within 10 % (an analytic balance, computed here from the particles' mass).
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, read_thermo, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("soak.np%d" % args.np)
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(args.workdir, "in.common"), "w") as f:
    f.write(open(os.path.join(here, "in.common")).read())
deck = open(os.path.join(here, "in.soak")).read()
N = 10000

segments = []
for seg in (1, 2, 3):
    run = run_lmp(args, deck, "in.soak%d" % seg, variables={"segment": seg, "N": N}, timeout=1200)
    blocks = read_thermo(run.log)
    checks.true(len(blocks) == (2 if seg == 3 else 1), "segment %d: %d thermo blocks" % (seg, len(blocks)))
    segments.append((run, blocks))

first = segments[0][1][0]
atoms0, mass0 = first["Atoms"][0], first["v_mass"][0]
checks.true(atoms0 == 126, "126 particles created (%g)" % atoms0)
bad = []
for seg, (run, blocks) in enumerate(segments, 1):
    for b in blocks:
        for col, vals in b.items():
            if not all(math.isfinite(v) for v in vals):
                bad.append("segment %d %s" % (seg, col))
        checks.true(all(a == atoms0 for a in b["Atoms"]), "segment %d: the particle count stays %g" % (seg, atoms0))
        worst = max(abs(m - mass0) / mass0 for m in b["v_mass"])
        checks.true(worst < 1e-12, "segment %d: the mass stays %.6g kg (largest change %.2g)" % (seg, mass0, worst))
        checks.true(all(e == 0 for e in b["f_cfd[8]"]), "segment %d: no particle above the outlet" % seg)
        checks.true(b["c_cp[4]"][-1] == 0, "segment %d: no contact detection failed" % seg)
checks.true(not bad, "every thermo value is finite (%s)" % (", ".join(bad[:5]) or "all"))
steps = sum(len(b["Step"]) for _, blocks in segments for b in blocks)
print("thermo rows checked: %d, last step %d" % (steps, segments[-1][1][-1]["Step"][-1]))
checks.true(segments[-1][1][-1]["Step"][-1] == 4 * N, "4 N = %d steps in all" % (4 * N))

# continuity across the restarts
for seg in (1, 2):
    end, start = segments[seg - 1][1][-1], segments[seg][1][0]
    checks.true(start["Step"][0] == end["Step"][-1], "segment %d starts at step %d" % (seg + 1, end["Step"][-1]))
    for col, rtol in (("Atoms", 0), ("v_mass", 1e-12), ("KinEng", 1e-10), ("f_cfd[15]", 1e-10), ("f_cfd[1]", 1e-6)):
        checks.close(start[col][0], end[col][-1], "restart %d -> %d: %s" % (seg, seg + 1, col), rtol=rtol,
                     atol=1e-300)

# memory of the long last segment
rss = [float(x) for x in re.findall(r"Maximum resident set size:\s*([0-9.eE+-]+)\s*Mbyte", segments[2][0].log)]
checks.true(len(rss) == 2, "two memory reports in the last segment (%d)" % len(rss))
if len(rss) == 2:
    print("max RSS rank 0: %.2f MB after N/4 steps, %.2f MB after 2 N" % tuple(rss))
    checks.true(rss[1] <= 1.02 * rss[0] + 1.0, "memory flat: %.2f -> %.2f MB" % tuple(rss))

# what the soak is for
matched = max(v for _, blocks in segments for b in blocks for v in b["c_cp[7]"])
checks.true(matched > 0, "periodic images matched to their contacts (%g)" % matched)
last = segments[2][1][-1]
half = [v for s, v in zip(last["Step"], last["f_cfd[2]"]) if s >= 3.5 * N]
checks.true(len(half) >= 20, "%d thermo rows in the last half segment" % len(half))
weight = mass0 * 9.81 * (1.0 - 1000.0 / 2500.0) / (0.024 * 0.004)  # slot 24 mm x 4 mm
mean_dp = sum(half) / max(len(half), 1)
print("dynamic pressure drop %.2f Pa vs buoyant weight per area %.2f Pa (ratio %.3f)" % (mean_dp, weight, mean_dp / weight))
checks.close(mean_dp, weight, "fluidized bed: dynamic pressure drop = buoyant weight per area", rtol=0.10)
sys.exit(checks.report())
