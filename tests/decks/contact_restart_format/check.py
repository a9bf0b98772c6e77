#!/usr/bin/env python3
"""Restart files of pair fluidbed/hertz/ellipsoid: the named text records of this build, and the
binary layout of earlier builds, which checkpoints of long studies still have.

Deck in.restart: 27 spheroids and spheres of three types, all six type pairs with different
coefficients, the non-default settings damping_prefactor 6, tangential mindlin, lever lammps,
advance no; 300 steps build up tangential histories, then write_restart.

Fixtures (written by the build before the record layout, main at a4a8732; not by the code under test):
  restart.old2025  /work/main/build/lmp -in in.restart -var mode write -var nrun 300 \
                       -var restart restart.old -var label write_old       (LAMMPS 4 Feb 2025)
  restart.old2021  the same with /work/main/build-2021/lmp                  (LAMMPS 29 Sep 2021)
  forces.old       that old build reading its own restart.old2025 and running 2 steps (mode read):
                   the forces at steps 300-302 (the 2021 build wrote the same bytes). The restart
                   files of the two LAMMPS versions differ in LAMMPS' own format (2021 cannot read a
                   2025 file); the pair's part is the same old layout in both.
  Keep the part of in.restart after "label common" as it is: the forces of forces.old depend on it.

Checks:
* Old layout: this build reads its LAMMPS version's old restart, says so in the log, and gives the
  forces and torques of steps 300-302 that the old build gave (forces.old); on 2025 it also reads
  the 2021 file (its settings; LAMMPS' compatibility mode for 2021 files changes the state, with the
  old build as well, so the forces are not compared there). The old layout has no advance setting: the default (yes), as the old build used.
* The same system run serially by this build from the deck continues to the old build's forces
  (the old checkpoint resumes the run the new build makes).
* New layout: the restart holds the settings and the six coefficient records as named text; read
  back it gives the forces of the uninterrupted run (steps 300-302), with every setting restored
  (log: advance no), on 1 or --np ranks.
* Control: with the default settings (pair_style re-issued after read_restart) the forces differ,
  so the restored settings are what gave the agreement.
* A damaged record stops with a message that names the bad word (settings value, coefficient
  name, record version).
"""
import os
import shutil
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, lammps_year, read_dump, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("contact_restart_format.np%d" % args.np)
here = os.path.dirname(os.path.abspath(__file__))
deck = open(os.path.join(here, "in.restart")).read()
NRUN = 300
SETTINGS = b"damping_prefactor=6 tangential=mindlin lever=lammps advance=no"


def run(label, mode, restart, expect_ok=True, np=None):
    return run_lmp(args, deck, "in." + label, variables={"mode": mode, "nrun": NRUN, "restart": restart,
                                                         "label": label}, expect_ok=expect_ok, np=np)


def snapshots(path):
    return read_dump(path if os.path.isabs(path) else os.path.join(args.workdir, path))


def worst_difference(a, b, what):
    """largest |a - b| over atoms, columns and steps, relative to the largest |a| of the column group"""
    checks.true([s["timestep"] for s in a] == [s["timestep"] for s in b] == [NRUN, NRUN + 1, NRUN + 2],
                "%s: steps %s and %s (want %d-%d)" % (what, [s["timestep"] for s in a],
                                                      [s["timestep"] for s in b], NRUN, NRUN + 2))
    worst = 0.0
    for sa, sb in zip(a, b):
        checks.true(sorted(sa["atoms"]) == sorted(sb["atoms"]), "%s: the same atoms" % what)
        for cols in (("fx", "fy", "fz"), ("tqx", "tqy", "tqz")):
            scale = max(abs(x[c]) for x in sa["atoms"].values() for c in cols)
            checks.true(scale > 0, "%s: nonzero %s" % (what, cols[0]))
            for i, x in sa["atoms"].items():
                y = sb["atoms"].get(i, {})
                for c in cols:
                    worst = max(worst, abs(x[c] - y.get(c, float("inf"))) / scale)
    print("%s: max difference / scale = %.3g" % (what, worst))
    return worst


# tolerance of runs that must agree: the same arithmetic up to the order of the sums over ranks
TOL = 1e-12 if args.np == 1 else 1e-10
old_forces = snapshots(os.path.join(here, "forces.old"))
year = lammps_year(args.lmp)
# (fixture, compare forces): a 2025 build also reads the 2021 file (LAMMPS' compatibility mode), but
# LAMMPS' own cross-version reading changes the state (the old 2025 build gives the same other forces
# from it as this one): there, the pair's records are checked, not the forces
fixtures = {2025: [("restart.old2025", True), ("restart.old2021", False)],
            2021: [("restart.old2021", True)]}.get(year, [])
checks.true(len(fixtures) > 0, "an old-layout fixture for this LAMMPS version (%d)" % year)

# ---- the old layout
for fixture, same_version in fixtures:
    copy = os.path.join(args.workdir, fixture)
    shutil.copyfile(os.path.join(here, fixture), copy)
    checks.true(b"damping_prefactor=" not in open(copy, "rb").read(),
                "%s is in the old layout (no text records)" % fixture)
    label = "old_" + fixture.replace("restart.", "")
    r = run(label, "read", fixture)
    checks.true("restart settings damping_prefactor 6 tangential mindlin lever lammps advance yes "
                "(old restart layout)" in r.log, "%s: read as the old layout, its settings restored" % fixture)
    if not same_version:
        checks.true(len(snapshots("dump." + label)) == 3, "%s: read and run by this build" % fixture)
        continue
    w = worst_difference(old_forces, snapshots("dump." + label), "%s read by this build vs the old build" % fixture)
    checks.true(w <= TOL, "%s: this build's forces after reading it = the old build's (%.3g, want <= %g)"
                % (fixture, w, TOL))

# ---- the new layout: the uninterrupted run and its restart
run("write", "write", "restart.new")
data = open(os.path.join(args.workdir, "restart.new"), "rb").read()
checks.true(struct.pack("=di", -1.0, 1) in data, "the new restart has the record marker -1 and version 1")
checks.true(SETTINGS in data, "the new restart holds the settings as named text")
checks.true(data.count(b"E=") == 6 and data.count(b" mu_r=") == 6, "the new restart holds six coefficient records")
checks.true(b"E=4100000 nu=0.27 mu_s=0.45 c_n=0.15 c_t=0.35 mu_r=0" in data, "the 1 2 coefficients as given")
uninterrupted = snapshots("dump.write")
# the old checkpoint was written by a serial run; 300 steps on other rank counts (other orders of
# the force sums) drift apart from it at round-off level and grow: compared with a serial run
if args.np > 1:
    run("write_serial", "write", "restart.serial", np=1)
w = worst_difference(old_forces, snapshots("dump.write" if args.np == 1 else "dump.write_serial"),
                     "this build's serial run vs the old build's checkpoint")
checks.true(w <= 1e-9, "the old checkpoint resumes the run of this build (%.3g, want <= 1e-9)" % w)

r = run("read", "read", "restart.new")
checks.true("restart settings damping_prefactor 6 tangential mindlin lever lammps advance no\n" in r.log,
            "new restart: every setting restored (advance no included)")
w = worst_difference(uninterrupted, snapshots("dump.read"), "new restart read vs the uninterrupted run")
checks.true(w <= TOL, "new restart: the forces of the uninterrupted run (%.3g, want <= %g)" % (w, TOL))

run("defaults", "defaults", "restart.new")
w = worst_difference(uninterrupted, snapshots("dump.defaults"), "default settings vs the uninterrupted run")
checks.true(w > 1e-3, "control: the default settings change the forces (%.3g of the scale)" % w)

# ---- damaged records
cases = [
    ("bad_setting", SETTINGS, SETTINGS.replace(b"mindlin", b"mindlyn"),
     "tangential must be langston or mindlin, not 'mindlyn'"),
    ("bad_advance", SETTINGS, SETTINGS.replace(b"advance=no", b"advance=on"), "advance must be yes or no, not 'on'"),
    ("bad_coefficient", b"mu_s=0.45", b"mu_x=0.45", "unknown coefficient 'mu_x'"),
    ("bad_number", b"nu=0.27", b"nu=0,27", "invalid value '0,27' of coefficient 'nu'"),
    ("bad_version", struct.pack("=di", -1.0, 1), struct.pack("=di", -1.0, 7), "record marker -1 version 7"),
]
for name, old, new, expect in cases:
    checks.true(data.count(old) == 1 and len(old) == len(new), "%s: one record to damage" % name)
    with open(os.path.join(args.workdir, "restart." + name), "wb") as f:
        f.write(data.replace(old, new))
    r = run(name, "read", "restart." + name, expect_ok=False)
    errs = r.errors()
    checks.true(r.returncode > 0 and any(expect in e for e in errs),
                "%s: stops with an ERROR containing %r (rc %d, %r)" % (name, expect, r.returncode, errs))
sys.exit(checks.report())
