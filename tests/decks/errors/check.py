#!/usr/bin/env python3
"""Error paths of the package's styles: bad input must stop LAMMPS with a clear ERROR line that
names the bad keyword or value, never a crash, a hang or a silent run.

Each case is (name, deck body, expected substring of the ERROR line). New styles add their cases here.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, run_lmp  # noqa: E402

ELLIPSOIDS = """units si
atom_style ellipsoid
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
set group all shape 0.1 0.1 0.3
set group all density 1000
"""
ATOMIC = """units si
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
mass 1 1.0
"""

CASES = [
    ("shape_unknown_keyword", ELLIPSOIDS + "compute s all fluidbed/shape bogus 1\nrun 0\n",
     "unknown keyword 'bogus'"),
    ("shape_axis_missing", ELLIPSOIDS + "compute s all fluidbed/shape axis\nrun 0\n",
     "missing value for 'axis'"),
    ("shape_axis_bad_letter", ELLIPSOIDS + "compute s all fluidbed/shape axis w\nrun 0\n",
     "axis value 'w'"),
    ("shape_axis_zero", ELLIPSOIDS + "compute s all fluidbed/shape axis 0 0 0\nrun 0\n",
     "axis: vector must be non-zero"),
    ("shape_axis_not_number", ELLIPSOIDS + "compute s all fluidbed/shape axis 1 abc 0\nrun 0\n",
     "Expected floating point parameter"),
    ("shape_wrong_atom_style", ATOMIC + "compute s all fluidbed/shape\nrun 0\n",
     "requires atom style ellipsoid or sphere"),
]

args = deck_args(__doc__)
checks = Checks("errors")
for name, body, expect in CASES:
    run = run_lmp(args, body, "in." + name, expect_ok=False, timeout=120)
    errs = run.errors()
    checks.true(run.returncode > 0,  # > 0: LAMMPS stopped with an error; < 0: killed by a signal
                "%s: lmp must fail cleanly (rc %d)" % (name, run.returncode))
    checks.true(len(errs) > 0 and any(expect in e for e in errs),
                "%s: expected an ERROR containing %r, got %r" % (name, expect, errs))
    checks.true("Segmentation" not in run.output and "signal" not in run.output.lower(),
                "%s: no crash" % name)
sys.exit(checks.report())
