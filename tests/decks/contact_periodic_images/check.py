#!/usr/bin/env python3
"""Contacts with two periodic images of one partner (pair fluidbed/hertz/ellipsoid, internal fix
FLUIDBED_NEIGH_HISTORY): a box periodic in x and y only 5 mm wide holds spheroids 4.2 mm long, so a
particle touches another particle and that particle's image at once.

The independent reference is the same system replicated 2 x 2 (replicate 2 2 1): its period, 10 mm,
is above twice the contact range, so every contact there has a partner ID of its own and LAMMPS'
plain FixNeighHistory keeps it; physically the two systems are identical (each replica moves as its
original). With one history per partner ID (what FixNeighHistory alone does in the 5 mm box) they
differ by O(1) in force and velocity within a few thousand steps (measured: 0.85 of the scale).

* Settled bed, shaken by random velocities, friction and damping, neighbour lists rebuilt at every
  step (history handed over each step) and every 10 steps: the 5 mm box and its replicas agree.
* Each image is told apart, not merely reset: neighbour images that take another image's contact
  (compute pair column 7) are counted and must occur; the replicated box needs none.
* write_restart / read_restart keep the histories with their separations (elastic run, no damping,
  as in contact_ellipsoids).
* The same replica comparison for atom_style sphere (3 mm spheres in the 5 mm box).
* With --np 2 the runs on 2 ranks match the serial ones.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, read_dump, read_thermo, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("contact_periodic_images.np%d" % args.np)
deck = open(os.path.join(os.path.dirname(__file__), "in.images")).read()
PERIOD = 5e-3
half = 3000

# the same deck for atom_style sphere: spheres of 3 and 2.6 mm (contact range 3 mm > 5 mm / 2), one
# per 5 mm layer (two side by side in a 5 mm period would be jammed)
sphere_deck = (deck.replace("atom_style      ellipsoid", "atom_style      sphere")
               .replace("a1 1 0 0 a2 0 1 0 a3 0 0 1.8", "a1 2 0 0 a2 0 2 0 a3 0 0 1.2")
               .replace("set             type 1 shape 2.52e-3 2.52e-3 1.26e-3", "set             type 1 diameter 3e-3")
               .replace("set             type 2 shape 1.4e-3 1.4e-3 4.2e-3", "set             type 2 diameter 2.6e-3")
               .replace("set             group all quat/random 4411\n", "")
               .replace("nve/asphere", "nve/sphere").replace("angmomx angmomy angmomz", "omegax omegay omegaz"))
checks.true(all(k in sphere_deck for k in ("atom_style      sphere", "a2 0 2 0", "diameter 3e-3", "diameter 2.6e-3",
                                           "nve/sphere", "omegax")) and "shape" not in sphere_deck
            and "quat" not in sphere_deck, "the sphere variant of the deck was derived")

FRICTION = {"cn": 0.3, "ct": 0.3, "mur": 0}
ELASTIC = {"cn": 0, "ct": 0, "mur": 0}


def run(label, mode, copies=1, every=1, coeffs=FRICTION, np=None, source=None, settled="settled.data"):
    text = (source or deck).replace("settled.data", settled).replace("restart.half", "restart.%s" % label)
    v = dict(coeffs, mode=mode, copies=copies, every=every, half=half, label=label, shake=3e13)
    if mode == "settle":
        v.update(half=150000, every=10, shake=0)
    return run_lmp(args, text, "in." + label, variables=v, np=np)


def atoms(label):
    return read_dump(os.path.join(args.workdir, "dump." + label))[-1]["atoms"]


GROUPS = {"position": ("x", "y", "z"), "velocity": ("vx", "vy", "vz"), "force": ("fx", "fy", "fz"),
          "torque": ("tqx", "tqy", "tqz")}


def compare(p, q, what, tol, spin="angmom", replicated=False):
    """q is p (n atoms) or its 2 x 2 replica (4n atoms: ID t + k n is copy k of t, shifted by
    (k % 2, k // 2) periods, LAMMPS' replicate numbering)."""
    n = len(p)
    checks.true(len(q) == (4 * n if replicated else n), "%s: %d vs %d atoms" % (what, n, len(q)))
    groups = dict(GROUPS, spin=(spin + "x", spin + "y", spin + "z"))
    for g, cols in groups.items():
        s = max(max(abs(x[c]) for c in cols) for x in p.values())
        worst = 0.0
        for r, x in q.items():
            y = p[(r - 1) % n + 1]
            for c in cols:
                d = x[c] - y[c]
                if g == "position" and c in "xy":
                    d = (d + 0.5 * PERIOD) % PERIOD - 0.5 * PERIOD  # the same point of the periodic box
                worst = max(worst, abs(d) / s)
        print("%s %-8s max diff / scale = %.3g" % (what, g, worst))
        checks.true(worst < tol, "%s: %s differs by %.3g of its scale (want < %g)" % (what, g, worst, tol))


settle = run("settle", "settle")
checks.true("kept per periodic image of a partner" in settle.log,
            "the pair style says that it keeps the history per periodic image")
th = read_thermo(settle.log)[-1]
checks.true(th["c_cp[1]"][-1] >= 48, "a settled bed: at least 2 contacts per particle (%g)" % th["c_cp[1]"][-1])

for every in (1, 10):
    one = run("one%d" % every, "straight", every=every)
    four = run("four%d" % every, "straight", copies=2, every=every)
    compare(atoms("one%d" % every), atoms("four%d" % every), "5 mm box vs 2x2 replica, build every %d" % every,
            1e-7, replicated=True)
    t1, t4 = read_thermo(one.log)[-1], read_thermo(four.log)[-1]
    checks.true(t1["c_cp[7]"][-1] > 0, "images took another image's stored contact (%g times)" % t1["c_cp[7]"][-1])
    checks.true(t4["c_cp[7]"][-1] == 0 and t4["c_cp[8]"][-1] == 0,
                "the replicated box needs no image matching (%g, %g)" % (t4["c_cp[7]"][-1], t4["c_cp[8]"][-1]))
    checks.close(t4["c_cp[1]"][-1], 4 * t1["c_cp[1]"][-1], "contacts: replica = 4 x box (every %d)" % every,
                 rtol=0, atol=0)
    if every == 1 and args.np > 1:
        run("serial", "straight", np=1)
        compare(atoms("one1"), atoms("serial"), "np%d vs np1" % args.np, 1e-7)

# restart: 2N steps vs N + write_restart + read_restart + N (no velocity-dependent forces)
run("straight", "straight", coeffs=ELASTIC)
run("first", "first", coeffs=ELASTIC)
run("second", "second", coeffs=ELASTIC, source=deck.replace("restart.half", "restart.first"))
compare(atoms("straight"), atoms("second"), "restart", 1e-8)

# atom_style sphere: the same replica comparison
sphsettle = run("sphsettle", "settle", source=sphere_deck, settled="sphsettled.data")
th = read_thermo(sphsettle.log)[-1]
checks.true(th["c_cp[1]"][-1] >= 2 * th["Atoms"][-1],
            "spheres: a settled bed with at least 2 contacts per particle (%g)" % th["c_cp[1]"][-1])
sph1 = run("sph1", "straight", source=sphere_deck, settled="sphsettled.data")
run("sph4", "straight", copies=2, source=sphere_deck, settled="sphsettled.data")
compare(atoms("sph1"), atoms("sph4"), "spheres: 5 mm box vs 2x2 replica", 1e-7, spin="omega", replicated=True)
checks.true(read_thermo(sph1.log)[-1]["c_cp[7]"][-1] > 0, "spheres: images took another image's stored contact")
sys.exit(checks.report())
