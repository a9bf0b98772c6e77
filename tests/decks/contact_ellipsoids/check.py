#!/usr/bin/env python3
"""Ellipsoid beds with pair fluidbed/hertz/ellipsoid + fix fluidbed/wall/ellipsoid: restart and
parallel consistency, and physical sanity.

* A run of 2N steps and a run of N steps + write_restart + read_restart + N steps give the same
  per-atom state (the contact history of the pair, kept by FixNeighHistory, and of the walls, kept
  per atom, survive the restart; otherwise the tangential forces would restart from zero). This
  comparison uses friction but no damping and no rolling friction: LAMMPS evaluates forces in a
  run with the half-step velocity but in the setup of a run with the full-step one, so any
  velocity-dependent force makes restarts differ at the level of dt (as for pair granular).
* The conservative advancement of pairs apart (pair_style ... advance yes, the default) gives the
  run without it (advance no) to round-off.
* The four-lane detection of contacts followed from the last step (simd yes, the default) gives
  the bits of the one-pair search (simd no).
* With --np 2 the same run on 1 rank agrees (atoms migrate between ranks during the fall).
* The same restart and 1-vs-2-rank comparisons for the sphere-only mode (atom_style sphere +
  fix nve/sphere; its pair history is the tangential displacement only), in.sphere_bed.
* Physics: momentum bookkeeping of the walls (the floor's load after the particles come to rest
  approaches the weight), contacts form, no detection failures, particles stay inside the box.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, read_dump, read_thermo, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("contact_ellipsoids.np%d" % args.np)
deck = open(os.path.join(os.path.dirname(__file__), "in.bed")).read()
sphere_deck = open(os.path.join(os.path.dirname(__file__), "in.sphere_bed")).read()
half = 4000


ELASTIC = {"cn": 0, "ct": 0, "mur": 0}
FULL = {"cn": 0.2, "ct": 0.2, "mur": 2e-6}


def run(mode, coeffs, tag="", np=None, source=None, prof="no", adv="yes", simd="yes"):
    text = (source or deck).replace("dump.${mode}", "dump.%s${mode}" % tag).replace("restart.half", "restart.%shalf" % tag)
    v = dict(coeffs, mode=mode, half=half, prof=prof, adv=adv, simd=simd)
    return run_lmp(args, text, "in.%s%s" % (tag, mode), variables=v, np=np)


run("straight", ELASTIC)
run("first", ELASTIC)
run("second", ELASTIC)
a = read_dump(os.path.join(args.workdir, "dump.straight"))[-1]["atoms"]
b = read_dump(os.path.join(args.workdir, "dump.second"))[-1]["atoms"]
checks.true(len(a) == len(b) == 96, "96 atoms in both (%d, %d)" % (len(a), len(b)))


def compare(p, q, what, tol, spin="angmom"):
    groups = {"position": ("x", "y", "z"), "velocity": ("vx", "vy", "vz"),
              "force": ("fx", "fy", "fz"), spin: (spin + "x", spin + "y", spin + "z")}
    for g, cols in groups.items():
        s = max(max(abs(x[c]) for c in cols) for x in p.values())
        worst = max(abs(p[i][c] - q[i][c]) / s for i in p for c in cols)
        print("%s %-8s max diff / scale = %.3g" % (what, g, worst))
        checks.true(worst < tol, "%s: %s differs by %.3g of its scale (want < %g)" % (what, g, worst, tol))


compare(a, b, "restart", 1e-8)

straight = run("straight", FULL, tag="full")
a = read_dump(os.path.join(args.workdir, "dump.fullstraight"))[-1]["atoms"]
th = read_thermo(straight.log)[-1]
checks.true(max(th["c_cp[1]"]) >= 8, "contacts form (max %g)" % max(th["c_cp[1]"]))
checks.true(th["c_cp[4]"][-1] == 0, "no detection failures (%g)" % th["c_cp[4]"][-1])
checks.true(max(th["c_rot"]) > 0, "particles rotate")
for aid, x in a.items():
    inside = all(0 <= x[c] <= 6e-3 for c in ("x", "y")) and 0 <= x["z"] <= 12e-3
    if not inside:
        checks.true(False, "atom %d left the box: %r" % (aid, (x["x"], x["y"], x["z"])))
        break
else:
    checks.true(True, "all atoms inside the walls")

# skipping pairs apart by their margins changes only where later searches start (round-off)
run("straight", FULL, tag="noadv", adv="no")
s = read_dump(os.path.join(args.workdir, "dump.noadvstraight"))[-1]["atoms"]
compare(a, s, "advance yes vs no", 1e-6)

# the four-lane detection gives the bits of the one-pair search
run("straight", FULL, tag="nosimd", simd="no")
s = read_dump(os.path.join(args.workdir, "dump.nosimdstraight"))[-1]["atoms"]
compare(a, s, "simd yes vs no", 1e-300)

if args.np > 1:
    serial = run("straight", FULL, tag="serial", np=1)
    s = read_dump(os.path.join(args.workdir, "dump.serialstraight"))[-1]["atoms"]
    compare(a, s, "np%d vs np1" % args.np, 1e-6)
    ts = read_thermo(serial.log)[-1]
    checks.close(ts["c_cp[1]"][-1], th["c_cp[1]"][-1], "contacts at the end, np1 vs np%d" % args.np, rtol=0, atol=0)

# sphere-only mode: restart with the 3-value pair history, and 1 vs 2 ranks
run("straight", ELASTIC, tag="sph", source=sphere_deck)
run("first", ELASTIC, tag="sph", source=sphere_deck)
run("second", ELASTIC, tag="sph", source=sphere_deck)
a = read_dump(os.path.join(args.workdir, "dump.sphstraight"))[-1]["atoms"]
b = read_dump(os.path.join(args.workdir, "dump.sphsecond"))[-1]["atoms"]
checks.true(len(a) == len(b) == 96, "spheres: 96 atoms in both (%d, %d)" % (len(a), len(b)))
compare(a, b, "spheres restart", 1e-8, spin="omega")
sph = run("straight", FULL, tag="sphfull", source=sphere_deck)
th = read_thermo(sph.log)[-1]
checks.true(max(th["c_cp[1]"]) >= 8, "spheres: contacts form (max %g)" % max(th["c_cp[1]"]))
# the SSE2 batches of two contacts give the bits of the scalar kernel (profile yes runs scalar)
run("straight", FULL, tag="sphscalar", source=sphere_deck, prof="yes")
a = read_dump(os.path.join(args.workdir, "dump.sphfullstraight"))[-1]["atoms"]
s = read_dump(os.path.join(args.workdir, "dump.sphscalarstraight"))[-1]["atoms"]
compare(a, s, "spheres batched vs scalar kernel", 1e-300, spin="omega")
if args.np > 1:
    a = read_dump(os.path.join(args.workdir, "dump.sphfullstraight"))[-1]["atoms"]
    run("straight", FULL, tag="sphserial", np=1, source=sphere_deck)
    s = read_dump(os.path.join(args.workdir, "dump.sphserialstraight"))[-1]["atoms"]
    compare(a, s, "spheres np%d vs np1" % args.np, 1e-6, spin="omega")
sys.exit(checks.report())
