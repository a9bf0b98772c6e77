#!/usr/bin/env python3
"""fix fluidbed/cfd on decomposed grids: the same fluid on any processor layout.

A small 3-D liquid-fluidized bed (walls in x, periodic y; 8 x 4 x 30 cells, 600 particles of 2 mm) is run
for one coupling step (20 DEM steps) on processor layouts that cut the grid along the wall direction, the
flow direction (the pressure solve couples across ranks) and both; with the 'divided' and the wide
'kernel' mapping (ghost layers of several cells: particles deposit into cells owned by other ranks); and
on a thin periodic y (one cell layer) split in y, where one rank owns no cell at all; and with hypre's
PFMG and SMG multigrid as the pressure solver (solver precond pfmg, pfmg/jacobi, smg), also after a
balance (a new backend on the new decomposition). Reference: 1 rank with the built-in CG.

Checks (the pressure solve runs to tol 1e-13, so the layouts differ only by the order of sums and the
block-Jacobi preconditioner):
  * every cell of the VTK fields (porosity, pressure, velocity, solids fraction) after the first
    coupling step agrees with 1 rank to 1e-9 of the field's range, and the thermo outputs (pressure
    drops, bed voidage, outflow/inflow, drag reaction, drag totals) to 1e-9 relative;
  * the number of CG iterations is reported for each layout (it may differ: preconditioner blocks), and
    the deflated CG needs fewer iterations than block Jacobi alone (incomplete Cholesky blocks);
  * a change of decomposition between two runs (balance shift z) keeps the fluid state: the second run
    matches the 1-rank continuous run to 1e-8;
  * a user halo too narrow for the mapping stops with an error naming the halo keyword;
  * a restart written on 4 ranks and read on 1 rank (and the converse) continues like the run that was
    not interrupted, to 1e-8 (the restart holds the whole grid in global order).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, read_thermo, read_vtk, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("cfd_decomposition.np%d" % args.np)

SETUP = """units si
atom_style sphere
atom_modify map array
boundary f p f
comm_modify vel yes
processors {procs}
{create}
variable contact string "hertz/material 5.0e6 0.5 0.3 tangential mindlin NULL 1.0 0.3 damping tsuji"
pair_style granular
pair_coeff * * ${{contact}}
fix wx all wall/gran granular ${{contact}} xplane 0 0.024
fix wz all wall/gran granular ${{contact}} zplane 0 NULL
neighbor 0.0004 bin
neigh_modify delay 0 every 1 check yes
fix cfd all fluidbed/cfd 8 {ny} 30 density 1000 viscosity 1.0e-3 inlet 0.05 every 20 mapping {mapping} &
    solver tol 1e-13 maxiter 20000 {solver} vtk 20 {vtk}
fix drag all fluidbed/drag cfd difelice
fix grav all gravity 9.81 vector 0 0 -1
fix integ all nve/sphere
thermo_style custom step f_cfd[1] f_cfd[2] f_cfd[3] f_cfd[6] f_cfd[9] f_cfd[10] f_cfd[12] f_drag[3] f_drag[6]
thermo_modify format float %.15g
thermo 20
timestep 5.0e-6
{body}
"""
CREATE = """region box block 0 0.024 0 {ly} 0 0.1 units box
create_box 1 box
lattice sc 0.0024 origin 0.5 0.5 0.5
region start block 0 0.024 0 {ly} 0 0.03 units box
create_atoms 1 region start
set type 1 diameter 0.002 density 2500
displace_atoms all random 2.0e-4 2.0e-4 2.0e-4 4928459 units box"""
COLS = ("f_cfd[1]", "f_cfd[2]", "f_cfd[3]", "f_cfd[9]", "f_cfd[12]", "f_drag[3]", "f_drag[6]")


def deck(name, procs, mapping="divided", ny=4, body="run 20", restart_in=None, solver=""):
    ly = "0.012" if ny > 1 else "0.0024"
    create = ("read_restart %s" % restart_in) if restart_in else CREATE.format(ly=ly)
    text = SETUP.format(procs=procs, create=create, ny=ny, mapping=mapping, vtk="vtk." + name, body=body,
                        solver=solver)
    np = 1
    for p in procs.split():
        np *= int(p)
    return text, np


def run(name, procs, **kw):
    text, np = deck(name, procs, **kw)
    r = run_lmp(args, text, "in." + name, np=np)
    return read_thermo(r.log)[-1], r


def compare_fields(a, b, what, tol=1e-9):
    va, vb = read_vtk(os.path.join(args.workdir, a)), read_vtk(os.path.join(args.workdir, b))
    checks.true(sorted(va) == sorted(vb) and len(va) >= 5, "%s: same VTK fields (%s)" % (what, ", ".join(sorted(va))))
    worst = 0.0
    for k in va:
        x, y = va[k], vb.get(k, [])
        if len(x) != len(y) or not x:
            checks.true(False, "%s: field %s has %d vs %d values" % (what, k, len(x), len(y)))
            continue
        scale = max(max(abs(v) for v in x), 1e-30)
        worst = max(worst, max(abs(p - q) for p, q in zip(x, y)) / scale)
    print("  %s: worst VTK difference %.2e of the range" % (what, worst))
    checks.true(worst < tol, "%s: every VTK cell value agrees (worst %.2e of the field range)" % (what, worst))


def compare_thermo(a, b, what, rtol=1e-9):
    for col in COLS:
        x, y = a[col][-1], b[col][-1]
        checks.close(x, y, "%s: %s" % (what, col), rtol=rtol, atol=1e-12 * max(abs(a["f_cfd[1]"][-1]), 1.0))


# ---- first coupling step on several layouts (1 rank as the reference)
cases = [
    ("x2", "2 1 1", "divided", 4),
    ("x2_ic_nodefl", "2 1 1", "divided", 4, "precond ic deflation 0"),
    ("x2_ic", "2 1 1", "divided", 4, "precond ic"),
    ("z2", "1 1 2", "divided", 4),
    ("x2z2", "2 1 2", "divided", 4),
    ("kernel_x2z2", "2 1 2", "kernel 0.003", 4),
    ("kernel_z4", "1 1 4", "kernel 0.003", 4),
    ("thin_y2", "1 2 1", "divided", 1),
    ("thin_x2y2", "2 2 1", "kernel 0.003", 1),
    # hypre's structured multigrid (fluidbed_pressure_hypre.h): the same fluid as the built-in CG
    ("pfmg", "1 1 1", "divided", 4, "precond pfmg"),
    ("pfmg_x2z2", "2 1 2", "divided", 4, "precond pfmg"),
    ("smg_z2", "1 1 2", "divided", 4, "precond smg"),
    ("pfmg_thin_y2", "1 2 1", "divided", 1, "precond pfmg"),
    ("pfmg_kernel_z4", "1 1 4", "kernel 0.003", 4, "precond pfmg/jacobi"),
]
refs = {}
iters = {}
for case in cases:
    name, procs, mapping, ny = case[:4]
    solver = case[4] if len(case) > 4 else ""
    key = (mapping, ny)
    if key not in refs:
        refname = "ref_%s_ny%d" % (mapping.split()[0], ny)
        refs[key] = (refname, run(refname, "1 1 1", mapping=mapping, ny=ny)[0])
    refname, ref = refs[key]
    th, r = run(name, procs, mapping=mapping, ny=ny, solver=solver)
    iters[name] = th["f_cfd[6]"][-1]
    if "pfmg" in solver or "smg" in solver:
        want = "one SMG V-cycle" if "smg" in solver else "one PFMG V-cycle"
        checks.true("(hypre " in r.log and want in r.log, "%s: the log names the hypre backend (%s)" % (name, want))
    checks.true(th["Step"][-1] == 20, "%s (%s): reached the first coupling step" % (name, procs))
    compare_thermo(th, ref, "%s vs 1 rank" % name)
    compare_fields("vtk.%s.20.vtk" % name, "vtk.%s.20.vtk" % refname, "%s vs 1 rank" % name)
    print("  %-12s processors %s: CG iterations %d (1 rank: %d)" % (name, procs, th["f_cfd[6]"][-1], ref["f_cfd[6]"][-1]))

checks.true(0 < iters["pfmg"] <= 30 and 0 < iters["pfmg_x2z2"] <= 30,
            "hypre PFMG-CG: a few iterations on 1 and 4 ranks (%d, %d; the tolerance is 1e-13)"
            % (iters["pfmg"], iters["pfmg_x2z2"]))
checks.true(iters["x2_ic"] < iters["x2_ic_nodefl"],
            "deflation reduces the CG iterations on 2 ranks (ic: %d with, %d without)" % (iters["x2_ic"], iters["x2_ic_nodefl"]))

# ---- a new decomposition between two runs keeps the fluid state
body_cont = "run 20\nrun 20"
body_bal = "run 20\nbalance 1.0 shift z 5 1.0\nrun 20"
ref_c, _ = run("cont1", "1 1 1", body=body_cont)
bal, rb = run("balance_z2", "1 1 2", body=body_bal)
checks.true("balance" in rb.log, "the balance command ran")
compare_thermo(bal, ref_c, "after balance shift z (2 ranks) vs 1 rank continuous", rtol=1e-8)
compare_fields("vtk.balance_z2.40.vtk", "vtk.cont1.40.vtk", "after balance shift z vs 1 rank", tol=1e-8)

bal, rb = run("balance_z2_pfmg", "1 1 2", body=body_bal, solver="precond pfmg")
compare_thermo(bal, ref_c, "hypre PFMG, after balance shift z (2 ranks) vs 1 rank continuous", rtol=1e-8)
compare_fields("vtk.balance_z2_pfmg.40.vtk", "vtk.cont1.40.vtk", "hypre PFMG after balance shift z vs 1 rank", tol=1e-8)

# ---- restarts across rank counts
run("rs_write4", "2 1 2", body="run 20\nwrite_restart bed4.restart")
run("rs_write1", "1 1 1", body="run 20\nwrite_restart bed1.restart")
a, _ = run("rs_read1", "1 1 1", body="run 20", restart_in="bed4.restart")
b, _ = run("rs_read4", "2 1 2", body="run 20", restart_in="bed1.restart")
compare_thermo(a, ref_c, "restart written on 4 ranks, read on 1, vs continuous", rtol=1e-8)
compare_thermo(b, ref_c, "restart written on 1 rank, read on 4, vs continuous", rtol=1e-8)
compare_fields("vtk.rs_read1.40.vtk", "vtk.cont1.40.vtk", "restart 4 -> 1 rank vs continuous", tol=1e-8)
compare_fields("vtk.rs_read4.40.vtk", "vtk.cont1.40.vtk", "restart 1 -> 4 ranks vs continuous", tol=1e-8)

# ---- a halo too narrow for the mapping (user-set) is an error, not a silent loss of particle volume
text, np = deck("halo1", "2 1 1", mapping="kernel 0.003 halo 1")
r = run_lmp(args, text, "in.halo1", np=np, expect_ok=False, timeout=120)
checks.true(r.returncode != 0 and "beyond this rank's halo" in r.output,
            "halo 1 with a 3-cell kernel on 2 ranks stops with the halo error")
sys.exit(checks.report())
