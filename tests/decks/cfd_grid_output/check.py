#!/usr/bin/env python3
"""Per-grid output of fix fluidbed/cfd (LAMMPS 2023+: dump grid, dump grid/vtk, fix ave/grid).

A small liquid-fluidized bed (in.bed: 390 spheres of 2 mm, 8 x 1 x 30 cells spanning the box, a fluid step
every 20 DEM steps, 2000 steps) writes the fix's own VTK files (keyword vtk, every 1000 steps) and a text
`dump grid` of the same fields every 20 steps (printed with 17 digits: the exact doubles).
1. At the VTK steps (1000, 2000) every cell's porosity, pressure (dynamic), pressure_total, velocity (3
   columns) and solids_fraction[1] of the dump, printed with the VTK writer's %.8g, are the VTK file's
   strings: the per-grid data are the fields the fix writes itself, cell for cell, on 1 and on 2 ranks.
2. fix ave/grid 20 5 1000 over porosity, pressure and velocity[3]: at steps 1000 and 2000 its values are
   the mean of the five dumps 920..1000 (1920..2000) to round-off, and finite; a dump grid/vtk file is
   written.
   With turbulence k-epsilon, k, epsilon_turbulence and mu_t likewise (first fluid step).
3. The log says the Grid3d partition equals the fluid grid's on every rank (no cell a cell centre on a
   subdomain boundary here); 2 ranks only: after `balance 1.0 x 0.3` (Grid3d follows the new subdomains at
   once, the fluid grid at the next run) the log reports the cells that change rank, and a write_dump
   then still gives the VTK file's values in every cell (the redistribution path); and the first fluid
   step on 1 and on 2 ranks gives the same per-grid values (to 1e-9 of each field's largest magnitude:
   only the order of the MPI sums differs; for a velocity component, of the largest of
   the three).
4. Errors: an unknown data name (and k of a laminar fix), an unknown grid name, a dump interval that is
   not a multiple of the coupling interval, a grid smaller than the box (keyword bounds), a
   shrink-wrapped boundary.
On LAMMPS 2021 (no per-grid output) the deck runs with its VTK output only and the rest is skipped.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args, lammps_year, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("cfd_grid_output.np%d" % args.np)
here = os.path.dirname(os.path.abspath(__file__))
BED = open(os.path.join(here, "in.bed")).read()
FIELDS = ("porosity", "pressure", "pressure_total", "velocity[1]", "velocity[2]", "velocity[3]",
          "solids_fraction[1]")
VTK_NAME = {"porosity": "porosity", "pressure": "p_dynamic", "pressure_total": "p_total",
            "solids_fraction[1]": "solids_fraction_1"}
GRID_ARGS = " ".join("f_cfd:grid:" + f for f in FIELDS)
NCELLS = 8 * 1 * 30


def deck(output="", after="", bounds=""):
    body = BED.split("\n", 3)[3]  # (the header comment names the placeholders)
    return body.replace("OUTPUT", output).replace("AFTER", after).replace("BOUNDS", bounds)


def grid_dump(name, every, fields=GRID_ARGS):
    return ("dump {0} all grid {1} {0}.*.txt {2}\ndump_modify {0} sort id format float %.17g\n"
            .format(name, every, fields))


def read_grid(path):
    """one snapshot of a dump grid text file (sorted by id): data name (f_ID:grid:NAME) -> printed strings"""
    lines = open(path).read().splitlines()
    head = next(k for k, l in enumerate(lines) if l.startswith("ITEM: GRID CELLS"))
    names = [c.split(":")[-1] for c in lines[head].split()[3:]]
    rows = [l.split() for l in lines[head + 1:] if l.strip()]
    return {name: [r[k] for r in rows] for k, name in enumerate(names)}


def read_vtk_strings(path):
    """legacy VTK cell data as printed: scalar name -> strings; velocity -> 3 lists of strings"""
    tok = open(path).read().split()
    n = int(tok[tok.index("CELL_DATA") + 1])
    out = {}
    for k, t in enumerate(tok):
        if t == "SCALARS":
            out[tok[k + 1]] = tok[k + 6:k + 6 + n]   # SCALARS name double 1 LOOKUP_TABLE default v...
        elif t == "VECTORS":
            vals = tok[k + 3:k + 3 + 3 * n]         # VECTORS name double vx vy vz ...
            for q in range(3):
                out["velocity[%d]" % (q + 1)] = vals[q::3]
    return out


def compare_to_vtk(dump_path, vtk_path, what, fields=FIELDS):
    if not (checks.true(os.path.exists(dump_path), "%s: %s written" % (what, dump_path))
            and checks.true(os.path.exists(vtk_path), "%s: %s written" % (what, vtk_path))):
        return
    g, v = read_grid(dump_path), read_vtk_strings(vtk_path)
    for f in fields:
        a, b = g[f], v[VTK_NAME.get(f, f)]
        bad = [c for c in range(NCELLS) if "%.8g" % float(a[c]) != b[c]]
        checks.true(len(a) == len(b) == NCELLS and not bad,
                    "%s: %s of %d cells as in the VTK file (%d differ%s)" %
                    (what, f, len(a), len(bad), ", first cell %d: %s vs %s" % (bad[0], a[bad[0]], b[bad[0]])
                     if bad else ""))


wd = args.workdir
if lammps_year(args.lmp) < 2023:
    run_lmp(args, deck(), "in.bed2021", variables={"N": 1000})
    checks.true(os.path.exists(os.path.join(wd, "flow.1000.vtk")), "LAMMPS 2021: the fix's VTK output works")
    print("cfd_grid_output: per-grid output needs LAMMPS 2023+; dump grid, fix ave/grid checks skipped")
    sys.exit(checks.report())

# ---- 1.-3. the bed with its VTK files, the per-grid dump, fix ave/grid and dump grid/vtk
AVE = ("fix ave all ave/grid 20 5 1000 8 1 30 f_cfd:grid:porosity f_cfd:grid:pressure f_cfd:grid:velocity[3]\n"
       + grid_dump("ave", 1000, "f_ave:grid:data[1] f_ave:grid:data[2] f_ave:grid:data[3]")
       + "dump gv all grid/vtk 1000 gridvtk.*.vti f_cfd:grid:velocity[*]\n")
after = ""
if args.np == 2:
    # (fix ave/grid of per-grid data crashes in its own reset_grid on a balance in LAMMPS 4 Feb 2025: its
    # remap packs the per-atom counts it has only for per-atom input; so it goes first)
    after = "undump ave\nunfix ave\nbalance 1.0 x 0.3\nwrite_dump all grid balanced.txt %s modify sort id format float %%.17g\n" % GRID_ARGS
res = run_lmp(args, deck(grid_dump("grid", 20) + AVE, after), "in.bed")
checks.true("per-grid data on a 8 x 1 x 30 Grid3d, partitioned like the fluid grid on every rank" in res.log,
            "log: the Grid3d partition equals the fluid grid's on every rank")
for step in (1000, 2000):
    compare_to_vtk(os.path.join(wd, "grid.%d.txt" % step), os.path.join(wd, "flow.%d.vtk" % step),
                   "step %d, %d rank(s)" % (step, args.np))
    ave = read_grid(os.path.join(wd, "ave.%d.txt" % step))
    samples = [read_grid(os.path.join(wd, "grid.%d.txt" % s)) for s in range(step - 80, step + 1, 20)]
    for k, f in enumerate(("porosity", "pressure", "velocity[3]")):
        got = [float(x) for x in ave["data[%d]" % (k + 1)]]
        want = [sum(float(s[f][c]) for s in samples) / 5.0 for c in range(NCELLS)]
        scale = max(abs(w) for w in want) or 1.0
        worst = max(abs(a - b) for a, b in zip(got, want)) / scale
        checks.true(len(got) == NCELLS and all(math.isfinite(x) for x in got) and worst < 1e-12,
                    "step %d: fix ave/grid %s = mean of the 5 samples (largest difference %.3g of the largest "
                    "value)" % (step, f, worst))
    checks.true(all(0.0 < float(x) <= 1.0 for x in ave["data[1]"]), "step %d: averaged porosity in (0, 1]" % step)
checks.true(os.path.getsize(os.path.join(wd, "gridvtk.2000.vti")) > 0 if os.path.exists(
    os.path.join(wd, "gridvtk.2000.vti")) else False, "dump grid/vtk wrote gridvtk.2000.vti")

# k-epsilon: its three fields too (first fluid step)
KE = ("k", "epsilon_turbulence", "mu_t")
ke = deck(grid_dump("ke", 20, GRID_ARGS + " " + " ".join("f_cfd:grid:" + f for f in KE))).replace(
    "vtk 1000 flow", "vtk 20 flowke turbulence k-epsilon intensity 0.05 length 0.002")
run_lmp(args, ke, "in.ke", variables={"N": 20})
compare_to_vtk(os.path.join(wd, "ke.20.txt"), os.path.join(wd, "flowke.20.vtk"), "k-epsilon, step 20, %d rank(s)"
               % args.np, FIELDS + KE)

if args.np == 2:
    moved = [l for l in res.log.splitlines() if "cells owned by another rank than in the fluid grid" in l]
    checks.true(len(moved) == 1 and int(moved[0].split("Grid3d, ")[1].split()[0]) > 0,
                "log: after balance the Grid3d partition differs (%s)" % (moved[0].strip() if moved else "no line"))
    compare_to_vtk(os.path.join(wd, "balanced.txt"), os.path.join(wd, "flow.2000.vtk"),
                   "after balance (redistributed), 2 ranks")
    # first fluid step: 1 vs 2 ranks
    first = {}
    for n in (1, 2):
        run_lmp(args, deck(grid_dump("first%d" % n, 20)), "in.first%d" % n, variables={"N": 20}, np=n)
        first[n] = read_grid(os.path.join(wd, "first%d.20.txt" % n))

    def scale(f):  # a field's largest magnitude; for a velocity component, the largest of all three
        group = [g for g in FIELDS if g.startswith("velocity")] if f.startswith("velocity") else [f]
        return max(abs(float(x)) for g in group for x in first[1][g]) or 1.0

    for f in FIELDS:
        a = [float(x) for x in first[1][f]]
        b = [float(x) for x in first[2][f]]
        worst = max(abs(x - y) for x, y in zip(a, b)) / scale(f)
        checks.true(len(a) == len(b) == NCELLS and worst < 1e-9,
                    "first fluid step, 1 vs 2 ranks: %s agrees (largest difference %.3g of the largest value)"
                    % (f, worst))

# ---- 4. errors (stop at the definition: no run)
cases = [
    ("unknown_data", deck(grid_dump("e", 20, "f_cfd:grid:pressur")), "unknown per-grid data name pressur"),
    ("unknown_grid", deck(grid_dump("e", 20, "f_cfd:fluid:porosity")), "unknown grid name fluid"),
    ("interval", deck(grid_dump("e", 30, "f_cfd:grid:porosity")), "not computed at compatible time"),
    ("bounds", deck(grid_dump("e", 20, "f_cfd:grid:porosity"), bounds="bounds 0 0.024 0 0.0072 0 0.05"),
     "per-grid output needs a fluid grid that spans the simulation box"),
    ("shrink_wrapped", deck(grid_dump("e", 20, "f_cfd:grid:porosity")).replace("boundary f p f", "boundary f p fm"),
     "per-grid output needs fixed or periodic boundaries: in z"),
    ("k_laminar", deck(grid_dump("e", 20, "f_cfd:grid:k")), "(k, epsilon_turbulence and mu_t with turbulence"),
]
cases = [(n, "variable N index 0\n" + body, e) for n, body, e in cases]
check_error_cases(args, checks, cases)
sys.exit(checks.report())
