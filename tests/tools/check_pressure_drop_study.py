#!/usr/bin/env python3
"""tools/pressure_drop_study.py (thesis Fig. 5-4): the reduction of the (bed, U) runs to dp/W curves and
U_mf, on synthetic run series written here (no LAMMPS).

The synthetic beds follow a curve with a known answer: dp/W = a U + b U^2 below the U_mf chosen here and 1
above it (a, b chosen so that the two branches meet at U_mf); the series carry a sinusoidal fluctuation of
zero mean over the averaging window. Checks: the window means recover the curve (dp/W to 1e-9), the sd is
the fluctuation's, U_mf comes back to 1e-9 for each bed, a run shorter than --tend is left out (not
averaged as if finished), and the Ergun column of the spheres equals Ergun's equation evaluated here by
hand from the potentials file's gas (and is absent for the other beds)."""
import math
import os
import sys
import tempfile
import types

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
from fluidbed_testlib import Checks  # noqa: E402
import fluidbed_study as fs  # noqa: E402
import pressure_drop_study as pds  # noqa: E402

checks = Checks("tools.pressure_drop_study")
US = [0.3, 0.6, 0.9, 1.1, 1.3, 1.5, 1.8, 2.4]
UMF = {"spheres": 1.25, "mono.AR0.5": 0.95, "binary.AR0.5": 1.1}
WB, AMP, EPS0 = 1456.0, 0.02, 0.41
TEND, TAVG = 0.5, 0.25


def curve(bed, u):
    umf = UMF[bed]
    b = 0.3 / umf ** 2            # a U + b U^2 = 1 at U_mf: a = (1 - b U_mf^2) / U_mf
    a = (1 - b * umf * umf) / umf
    return a * u + b * u * u if u < umf else 1.0


def write_series(path, bed, u, tend):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# step t U0 dp dpavg Wb eps_bed M\n")
        for k in range(int(round(tend / 0.01)) + 1):
            t = 0.01 * k
            # one full period over each 0.05 s: the 25 samples of (0.25, 0.5] have zero mean fluctuation
            dp = WB * (curve(bed, u) + AMP * math.sin(2 * math.pi * t / 0.05 + 0.3)) if k else 0.0
            f.write("%d %.6f %g %.10g %.10g %.10g %.6f 0\n" % (1000 * k, t, u, dp, dp, WB, EPS0))


spec = types.SimpleNamespace(pot="thesis-ch5-gas-binary-spheroids.lmp", name="test")
with tempfile.TemporaryDirectory() as tmp:
    args = types.SimpleNamespace(out=tmp, ars=[0.5], config="segregated", us=US, tend=TEND, tavg=TAVG)
    beds = pds.beds(args)
    checks.true([(b[0], b[1]) for b in beds] == [("spheres", 1.0), ("mono", 0.5), ("binary", 0.5)],
                "beds: spheres, then the mono and the binary bed of each AR (%s)" % beds)
    for name, ar, _, _ in beds:
        for u in US:
            tend = TEND if not (name == "mono" and u == 2.4) else 0.3  # an unfinished run
            write_series(os.path.join(pds.run_dir(args, name, ar, u), "run.series.txt"),
                         pds.bed_label(name, ar), u, tend)
    rows = pds.reduce(args, spec)
    by = {(r["bed"], r["U"]): r for r in rows}
    checks.true(("mono.AR0.5", 2.4) not in by, "a run that has not reached --tend is left out")
    checks.true(len(rows) == 3 * len(US) - 1, "one row per finished run (%d)" % len(rows))
    sd_want = AMP * math.sqrt(25 / 24 * 0.5)  # sample sd of 25 samples of A sin over 5 full periods
    for (bed, u), r in sorted(by.items()):
        checks.close(r["dpW"], curve(bed, u), "%s U %g: dp/W = the window mean" % (bed, u), atol=1e-9)
        checks.close(r["dpW_sd"], sd_want, "%s U %g: sd of dp/W" % (bed, u), rtol=1e-6)
        checks.true(r["samples"] == 25, "%s U %g: 25 samples in (tavg, tend]" % (bed, u))
    mat = fs.material(spec.pot)
    for u in US:
        r = by[("spheres", u)]
        d, mu, rho = mat["dv"], mat["muf"], mat["rhof"]
        dpdz = 150 * mu * u * (1 - EPS0) ** 2 / (EPS0 ** 3 * d * d) + 1.75 * rho * u * u * (1 - EPS0) / (EPS0 ** 3 * d)
        want = dpdz / ((1 - EPS0) * (mat["rhop"] - mat["rhof"]) * 9.81)
        checks.close(r["ergun"], want, "spheres U %g: Ergun by hand (dv %g, rho %g, mu %g)" % (u, d, rho, mu),
                     rtol=1e-12)
        checks.true(math.isnan(by[("mono.AR0.5", u)]["ergun"]) if ("mono.AR0.5", u) in by else True,
                    "mono AR 0.5 U %g: no Ergun column" % u)
    for r in pds.umf_rows(rows):
        checks.close(r["U_mf"], UMF[r["bed"]], "%s: U_mf of the curve" % r["bed"], rtol=1e-9)
        checks.close(r["U_mf_weight"], UMF[r["bed"]], "%s: U_mf where the packed branch reaches 1" % r["bed"],
                     rtol=1e-9)
sys.exit(checks.report())
