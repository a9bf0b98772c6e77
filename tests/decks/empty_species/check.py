#!/usr/bin/env python3
"""Keyword `empty warn` of fix fluidbed/drag, compute fluidbed/forces and compute fluidbed/mixing: a species
listed in the command but without particles (a mono-component bed run by a deck written for a binary one,
thesis Fig. 5-4; particles that fix pour inserts later) is reported by a warning instead of an error.

Checks:
  * without the keyword the run stops with the error naming the empty species (the default: a typo);
  * a bad value of the keyword stops with an error naming the value, for each of the three styles;
  * with `empty warn`: the run completes, each style's warning is in the output and in log.lammps;
  * the empty species changes no physics: a bed of type-1 spheres fluidized with a polydisperse law
    (rong2014, whose mixture terms sum over the species) listing `species types 1 2 empty warn` gives the
    same pressure drop, drag and particle trajectories as the same bed with `species types 1`, to
    round-off; the forces of the empty species are zero, not NaN; the mixing index is undefined
    (M = 0 and the valid flag c_mix[7] = 0).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args, read_thermo, run_lmp  # noqa: E402

# 64 spheres of 1 mm (type 1) in a 4 x 4 x 8 mm periodic column, water from below at 5 mm/s; type 2 exists
# but has no particle
BED = """units si
atom_style sphere
boundary p p f
comm_modify vel yes
newton off
region box block 0 0.004 0 0.004 0 0.008 units box
create_box 2 box
lattice sc 0.001 origin 0.5 0.5 0.5
region low block INF INF INF INF 0 0.004 units box
create_atoms 1 region low
set group all diameter 0.0009 density 2500
pair_style granular
pair_coeff * * hertz/material 1e7 0.3 0.4 tangential linear_nohistory 1.0 0.3
fix wz all wall/gran granular hertz/material 1e7 0.3 0.4 tangential linear_nohistory 1.0 0.3 zplane 0 NULL contacts
fix g all gravity 9.81 vector 0 0 -1
fix nve all nve/sphere
timestep 1e-5
fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 inlet 0.005 every 10
"""
SAMPLES = "compute b all chunk/atom bin/2d x lower 0.002 z lower 0.002 units box\n"


def deck(drag_species, extra=""):
    return (BED + "fix d all fluidbed/drag c rong2014 species %s\n" % drag_species + SAMPLES + extra +
            "compute xs all reduce sum x z vx vz\n"
            "thermo_style custom step f_c[2] f_d[3] c_xs[1] c_xs[2] c_xs[3] c_xs[4]%s\n"
            "thermo_modify format float %%.15g\nthermo 50\nrun 200\n" % (
                " c_f[2] c_f[14] c_f[16] c_f[31] c_m c_m[7]" if extra else ""))


ANALYSIS = ("compute f all fluidbed/forces d species types 1 2 empty warn walls wz\n"
            "compute m all fluidbed/mixing b species types 1 2 empty warn\n")

args = deck_args(__doc__)
checks = Checks("empty_species.np%d" % args.np)

CASES = [
    ("drag_empty_default", deck("types 1 2"), "Fix fluidbed/drag: species 2 (atom type 2) has no particles"),
    ("forces_empty_default", deck("types 1 2 empty warn", ANALYSIS.replace(" empty warn walls", " walls")),
     "Compute fluidbed/forces: species 2 (atom type 2) has no particles"),
    ("mixing_empty_default", deck("types 1 2 empty warn", ANALYSIS.replace("types 1 2 empty warn\n", "types 1 2\n")),
     "Compute fluidbed/mixing: species 2 (atom type 2) has no particles"),
    ("drag_empty_value", deck("types 1 2 empty maybe"), "Fix fluidbed/drag: empty maybe must be 'error' or 'warn'"),
    ("drag_empty_missing", BED + "fix d all fluidbed/drag c rong2014 species types 1 2 empty\nrun 0\n",
     "Fix fluidbed/drag: empty needs a value"),
    ("forces_empty_value", BED + "compute f all fluidbed/forces NULL empty yes\nrun 0\n",
     "Compute fluidbed/forces: empty yes must be 'error' or 'warn'"),
    ("mixing_empty_value", BED + SAMPLES + "compute m all fluidbed/mixing b species types 1 2 empty 1\nrun 0\n",
     "Compute fluidbed/mixing: empty 1 must be 'error' or 'warn'"),
]
check_error_cases(args, checks, CASES)

mono = run_lmp(args, deck("types 1"), "in.mono")
both = run_lmp(args, deck("types 1 2 empty warn", ANALYSIS), "in.empty")
for style in ("Fix fluidbed/drag", "Compute fluidbed/forces", "Compute fluidbed/mixing"):
    msg = "WARNING: %s: species 2 (atom type 2) has no particles in group all" % style
    checks.true(msg in both.output, "%s: the warning is in the output" % style)
    checks.true(msg in both.log, "%s: the warning is in log.lammps" % style)
checks.true(not any("WARNING" in l and "no particles" in l for l in mono.output.splitlines()),
            "the mono-species input warns of nothing")

tm, tb = read_thermo(mono.log)[-1], read_thermo(both.log)[-1]
checks.true(len(tm["Step"]) == 5 and tm["Step"] == tb["Step"], "both runs print steps 0..200 (%s)" % tb["Step"])
for col in ("f_c[2]", "f_d[3]", "c_xs[1]", "c_xs[2]", "c_xs[3]", "c_xs[4]"):
    worst = max(abs(a - b) / max(abs(a), abs(b), 1e-30) for a, b in zip(tm[col], tb[col]))
    checks.true(worst < 1e-12, "%s with an empty species = with one species (rel. diff %.1e)" % (col, worst))
checks.true(tm["f_c[2]"][-1] > 0 and abs(tm["f_d[3]"][-1]) > 0, "the bed feels the flow (dp %.4g Pa, drag_z %.4g N)"
            % (tm["f_c[2]"][-1], tm["f_d[3]"][-1]))
finite = all(math.isfinite(v) for c in ("c_f[2]", "c_f[14]", "c_f[16]", "c_f[31]", "c_m", "c_m[7]") for v in tb[c])
checks.true(finite, "every output of the computes is finite")
checks.true(all(v == 0.0 for c in ("c_f[14]", "c_f[16]", "c_f[31]") for v in tb[c]),
            "the empty species' drag, particle-fluid force and force ratio are 0")
checks.true(abs(tb["c_f[2]"][-1]) > 0, "species 1's drag over its weight is non-zero (%.4g)" % tb["c_f[2]"][-1])
checks.true(all(v == 0.0 for v in tb["c_m"]) and all(v == 0.0 for v in tb["c_m[7]"]),
            "the mixing index of one species is undefined: M = 0, valid = 0")
sys.exit(checks.report())
