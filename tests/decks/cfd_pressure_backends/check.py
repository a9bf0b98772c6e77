#!/usr/bin/env python3
"""fix fluidbed/cfd pressure solvers: hypre's PFMG / SMG multigrid (solver precond pfmg, pfmg/jacobi, smg)
give the fluid of the built-in CG, with an iteration count that does not grow with the grid.

A packed block of 0.5 mm glass beads (a porosity and drag jump at its top and sides) at the bottom of an
n x n x n box of 1 mm cells, walls all round (the red/black Gauss-Seidel PFMG) or periodic in x (weighted
Jacobi); the inlet velocity pulses, so that each of the 4 fluid steps moves the whole pressure field.

Checks, on this rank count:
  * the default 'precond auto' takes PFMG on these 3-D grids (16^3; 8^3 is "thin" by the rule of the
    built-in solver, 8 x 8 <= 64, and keeps its exact Cholesky blocks);
  * each backend's porosity, pressure, velocity and solids-fraction fields after 4 fluid steps agree with
    the built-in CG's ('precond ic'; all solved to 1e-12) to 1e-8 of the field's range, and its thermo outputs to 1e-8;
  * the log names the backend and the relaxation that 'pfmg' chose (red/black with walls only, weighted
    Jacobi with a periodic direction);
  * PFMG-CG needs at most 1.5x + 3 the iterations on 16^3 cells that it needs on 8^3, while the built-in
    incomplete-Cholesky CG needs more than PFMG on 16^3 (the grid independence of multigrid);
  * the continuity residual (output 5) is below 1e-9 m/s with every backend;
  * an unknown preconditioner is an error that lists the valid ones.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args, read_thermo, read_vtk, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("cfd_pressure_backends.np%d" % args.np)

DECK = """units si
atom_style sphere
boundary {bx} f f
comm_modify vel yes
variable L equal {n}*1.0e-3
region box block 0 ${{L}} 0 ${{L}} 0 ${{L}} units box
create_box 1 box
lattice sc 6.0e-4 origin 0.5 0.5 0.5
region bed block $(0.25*v_L) $(0.75*v_L) $(0.25*v_L) $(0.75*v_L) 1.0e-3 4.0e-3 units box
create_atoms 1 region bed
set type 1 diameter 5.0e-4 density 2500
pair_style granular
pair_coeff * * hertz/material 1.0e7 0.5 0.3 tangential mindlin NULL 1.0 0.3 damping tsuji
neighbor 1.0e-4 bin
variable U equal 0.01*(1+0.5*sin(2*PI*step/4))
fix cfd all fluidbed/cfd {n} {n} {n} density 1000 viscosity 1.0e-3 inlet v_U every 1 mapping divided &
    solver tol 1e-12 maxiter 20000 precond {pc} vtk 4 vtk.{name}
fix drag all fluidbed/drag cfd difelice
fix integ all nve/sphere
thermo_style custom step f_cfd[1] f_cfd[2] f_cfd[3] f_cfd[5] f_cfd[6] f_cfd[7] f_cfd[9] f_drag[3]
thermo_modify format float %.15g
thermo 1
timestep 1.0e-5
run 4
"""
COLS = ("f_cfd[1]", "f_cfd[2]", "f_cfd[3]", "f_cfd[9]", "f_drag[3]")


def run(name, n, pc, bx="f"):
    r = run_lmp(args, DECK.format(n=n, pc=pc, name=name, bx=bx), "in." + name)
    return read_thermo(r.log)[-1], r


def compare(name, ref, th, tol=1e-8):
    for col in COLS:
        checks.close(th[col][-1], ref[col][-1], "%s: %s vs the built-in CG" % (name, col), rtol=tol,
                     atol=1e-12 * max(abs(ref["f_cfd[1]"][-1]), 1.0))
    va = read_vtk(os.path.join(args.workdir, "vtk.%s.4.vtk" % name))
    vb = read_vtk(os.path.join(args.workdir, "vtk.%s.4.vtk" % ref["name"]))
    worst = 0.0
    ok = sorted(va) == sorted(vb) and len(va) >= 4
    for k in vb:
        x, y = va.get(k, []), vb[k]
        ok &= len(x) == len(y) > 0
        if len(x) == len(y) > 0:
            scale = max(max(abs(v) for v in y), 1e-30)
            worst = max(worst, max(abs(p - q) for p, q in zip(x, y)) / scale)
    print("  %-18s worst VTK difference %.2e of the range, CG iterations %s" % (name, worst, th["f_cfd[6]"][1:]))
    checks.true(ok and worst < tol, "%s: every cell of every VTK field agrees with the built-in CG (worst %.2e)"
                % (name, worst))
    checks.true(max(th["f_cfd[5]"][1:]) < 1e-9, "%s: continuity residual %.2e < 1e-9 m/s" % (name, max(th["f_cfd[5]"][1:])))


iters = {}
for n in (8, 16):
    for bx in ("f", "p"):
        tag = "n%d%s" % (n, "" if bx == "f" else "_px")
        ref, rr = run("ref_" + tag, n, "ic", bx)
        ref["name"] = "ref_" + tag
        iters[("ic", tag)] = max(ref["f_cfd[6]"][1:])
        th, r = run("auto_" + tag, n, "auto", bx)
        compare("auto_" + tag, ref, th)
        want = "one PFMG V-cycle" if n == 16 else "exact Cholesky"
        checks.true(want in r.log, "auto_%s: 'precond auto' chose %s" % (tag, want))
        for pc in ("pfmg", "pfmg/jacobi", "smg"):
            name = pc.replace("/", "_") + "_" + tag
            th, r = run(name, n, pc, bx)
            iters[(pc, tag)] = max(th["f_cfd[6]"][1:])
            compare(name, ref, th)
            if pc == "pfmg":
                relax = "red/black Gauss-Seidel" if bx == "f" else "weighted Jacobi"
                checks.true("one PFMG V-cycle per iteration (%s relaxation)" % relax in r.log,
                            "%s: 'pfmg' chose %s relaxation and the log says so" % (name, relax))
            if pc == "smg":
                checks.true("one SMG V-cycle per iteration" in r.log, "%s: the log names SMG" % name)

for tag in ("", "_px"):
    a, b = iters[("pfmg", "n8" + tag)], iters[("pfmg", "n16" + tag)]
    checks.true(0 < b <= 1.5 * a + 3, "PFMG-CG iterations nearly independent of the grid%s: %d on 8^3, %d on 16^3"
                % (" (periodic x)" if tag else "", a, b))
    checks.true(iters[("ic", "n16" + tag)] > b, "built-in IC-CG needs more iterations than PFMG on 16^3%s (%d vs %d)"
                % (" (periodic x)" if tag else "", iters[("ic", "n16" + tag)], b))

bad = DECK.format(n=8, pc="multigrid", name="bad", bx="f")
check_error_cases(args, checks, [("bad_precond", bad, "solver precond multigrid is unknown (auto, cholesky, ic, jacobi, pfmg")])
sys.exit(checks.report())
