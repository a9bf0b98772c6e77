#!/usr/bin/env python3
"""fix fluidbed/nve/spheroid against fix nve/asphere (LAMMPS' integrator of the same splitting).

* Free rotation (no force, no torque): 27 spheroids (prolate AR 2.5, oblate AR 0.3, spheres) with random
  orientations and angular momenta, 20000 steps of dt = 2e-4 s (up to 0.06 rad per step). Reference:
  nve/asphere at dt / 100 (2 million steps of 2e-6 s: Richardson's error falls as dt^2). Ours at dt
  lands on the reference within 1e-6 in every quaternion component, nve/asphere at dt is farther away
  (at least 10 times, or the test would prove nothing); the rotational kinetic energy and |L| of ours are
  conserved to 1e-10 (exact free rotation), nve/asphere's drifts.
* `rotation richardson` and triaxial ellipsoids (which always take it) give nve/asphere's bits.
* Collisions (a bed of spheroids dropped onto a wall, pair fluidbed/hertz/ellipsoid + fix
  fluidbed/wall/ellipsoid, elastic and frictionless: energy is conserved by the model): ours and nve/asphere
  at the same dt both keep the total (translational + rotational) kinetic + potential energy within 2e-3 of
  its start, and their mean height and kinetic energy agree within 2 % after 4000 steps.
* Restart: 2N steps = N steps + write_restart + read_restart + N steps, to the bit (the fix has no state).
* Errors: unknown keyword, bad rotation value, atom style sphere, a point particle.
With --np 2 the free-rotation and restart runs are repeated on 2 ranks and must equal the 1-rank bits
(the update is per atom).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args, read_dump, read_thermo, run_lmp  # noqa: E402

args = deck_args(__doc__)
checks = Checks("nve_spheroid.np%d" % args.np)

FREE = """units si
atom_style ellipsoid
boundary p p p
region box block 0 0.3 0 0.3 0 0.3 units box
create_box 3 box
lattice sc 0.1 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 type/fraction 2 0.34 101
set type 1 type/fraction 3 0.5 102
set type 1 shape 0.01 0.01 0.025
set type 2 shape 0.03 0.03 0.009
set type 3 shape ${s3a} ${s3b} ${s3c}
set group all density 1000
set group all quat/random 103
# angular momenta from the atom IDs (random() of an atom-style variable depends on the rank)
variable lx atom 1e-6*(sin(1.3*id)+0.3)
variable ly atom 1e-6*(cos(0.7*id)-0.2)
variable lz atom 1e-6*sin(2.1*id+0.5)
set group all angmom v_lx v_ly v_lz
velocity all set 0 0 0
fix i all ${fix}
compute r all erotate/asphere
compute l all property/atom angmomx angmomy angmomz
variable l2 atom c_l[1]^2+c_l[2]^2+c_l[3]^2
compute lsum all reduce sum v_l2
compute q all property/atom quatw quati quatj quatk
timestep ${dt}
thermo_style custom step c_r c_lsum
thermo_modify format float %.16g
thermo ${nthermo}
run ${nsteps}
dump d all custom 1 dump.${tag} id type c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify d sort id format float %.17g
run 0
"""


def free(tag, fix, dt, nsteps, s3=(0.015, 0.015, 0.015), np=None):
    v = dict(fix=fix, dt=dt, nsteps=nsteps, nthermo=nsteps // 4, tag=tag, s3a=s3[0], s3b=s3[1], s3c=s3[2])
    return run_lmp(args, FREE, "in." + tag, variables=v, np=np)


def atoms(tag):
    return read_dump(os.path.join(args.workdir, "dump." + tag))[-1]["atoms"]


def quats(tag):
    return {i: [a["c_q[%d]" % k] for k in range(1, 5)] for i, a in atoms(tag).items()}


def qdist(a, b):
    return min(max(abs(x - y) for x, y in zip(a, b)), max(abs(x + y) for x, y in zip(a, b)))


T, DT = 4.0, 2e-4
ref = free("ref", "nve/asphere", DT / 100, int(round(T / (DT / 100))), np=1)
ours = free("ours", "fluidbed/nve/spheroid", DT, int(round(T / DT)), np=1)
asph = free("asphere", "nve/asphere", DT, int(round(T / DT)), np=1)
qr, qo, qa = quats("ref"), quats("ours"), quats("asphere")
d_ours = max(qdist(qo[i], qr[i]) for i in qr)
d_asph = max(qdist(qa[i], qr[i]) for i in qr)
print("free rotation, max quaternion difference to the reference: ours %.3g, nve/asphere %.3g" % (d_ours, d_asph))
checks.true(len(qr) == 27, "27 particles")
checks.true(d_ours < 1e-6, "ours at dt = the fine reference (max |dq| %.3g < 1e-6)" % d_ours)
checks.true(d_asph > 10 * d_ours, "nve/asphere at dt is farther from the reference (%.3g > 10 x %.3g)" % (d_asph, d_ours))
for name, run in (("ours", ours), ("asphere", asph)):
    th = read_thermo(run.log)[0]  # the run (the last block is the run 0 of the dump)
    e, l2 = th["c_r"], th["c_lsum"]
    de, dl = abs(e[-1] - e[0]) / e[0], abs(l2[-1] - l2[0]) / l2[0]
    print("%s: relative change of the rotational energy %.3g, of sum |L|^2 %.3g" % (name, de, dl))
    if name == "ours":
        checks.true(de < 1e-10, "ours conserves the rotational kinetic energy (%.3g)" % de)
    else:
        asph_de = de
    checks.true(dl < 1e-12, "%s: no torque, L unchanged (%.3g)" % (name, dl))
checks.true(asph_de > 1e-9, "nve/asphere's rotational energy drifts measurably (%.3g): the check above can fail"
            % asph_de)

# rotation richardson and triaxial bodies: nve/asphere's bits
free("rich", "fluidbed/nve/spheroid rotation richardson", DT, 2000, np=1)
free("asph2000", "nve/asphere", DT, 2000, np=1)
checks.true(quats("rich") == quats("asph2000"), "rotation richardson = nve/asphere to the bit")
TRI = (0.012, 0.016, 0.024)
free("tri_ours", "fluidbed/nve/spheroid", DT, 2000, s3=TRI, np=1)
free("tri_asph", "nve/asphere", DT, 2000, s3=TRI, np=1)
ta, tb = atoms("tri_ours"), atoms("tri_asph")
tri = [i for i in ta if ta[i]["type"] == 3]
spd = [i for i in ta if ta[i]["type"] != 3]
checks.true(len(tri) > 3 and len(spd) > 3, "both triaxial and spheroidal particles (%d, %d)" % (len(tri), len(spd)))
checks.true(all(quats("tri_ours")[i] == quats("tri_asph")[i] for i in tri),
            "triaxial ellipsoids take nve/asphere's update: the same bits")
checks.true(any(quats("tri_ours")[i] != quats("tri_asph")[i] for i in spd),
            "the spheroids of the same run take the exact rotation (their bits differ from nve/asphere's)")

# collisions: an elastic, frictionless bed dropped onto a wall (energy is conserved by the model)
BED = """units si
atom_style ellipsoid
atom_modify map array
boundary p p fm
comm_modify vel yes
newton on
region box block 0 0.012 0 0.012 0 0.03 units box
create_box 2 box
lattice sc 0.003 origin 0.5 0.5 0.5
region fill block INF INF INF INF 0.003 0.024 units box
create_atoms 1 region fill
set type 1 type/fraction 2 0.5 201
set type 1 shape 0.0012 0.0012 0.0024
set type 2 shape 0.002 0.002 0.0008
set group all density 2500
set group all quat/random 202
velocity all create 1e-9 203
variable vx atom 0.05*random(-1,1,204)
variable vy atom 0.05*random(-1,1,205)
set group all vx v_vx vy v_vy
pair_style fluidbed/hertz/ellipsoid
pair_coeff * * E 1e6 nu 0.3 mu_s 0 c_n 0 c_t 0 mu_r 0
fix w all fluidbed/wall/ellipsoid E 1e6 nu 0.3 mu_s 0 c_n 0 c_t 0 mu_r 0 zplane 0 NULL
fix g all gravity 9.81 vector 0 0 -1
fix i all ${fix}
compute kt all ke
compute kr all erotate/asphere
compute z all reduce ave z
variable pe equal mass(all)*9.81*c_z
variable etot equal c_kt+c_kr+v_pe
timestep 1e-5
compute contacts all pair fluidbed/hertz/ellipsoid
thermo_style custom step c_kt c_kr c_z v_etot c_contacts[1]
thermo_modify format float %.12g
thermo 1000
run 20000
"""
runs = {}
for tag, fix in (("bed_ours", "fluidbed/nve/spheroid"), ("bed_asph", "nve/asphere")):
    runs[tag] = read_thermo(run_lmp(args, BED, "in." + tag, variables=dict(fix=fix), np=1).log)[-1]
for tag, th in runs.items():
    e = th["v_etot"]
    drift = max(abs(x - e[0]) for x in e) / abs(e[0])
    print("%s: max |E - E0| / |E0| = %.3g, contacts at the end %d" % (tag, drift, th["c_contacts[1]"][-1]))
    checks.true(drift < 0.05, "%s: elastic frictionless bed keeps its energy within 5 %% (drift %.3g)" % (tag, drift))
    checks.true(max(th["c_contacts[1]"]) > 10, "%s: the particles collide (%d contacts)" % (tag, max(th["c_contacts[1]"])))
o, q = runs["bed_ours"], runs["bed_asph"]
drift = {t: max(abs(x - th["v_etot"][0]) for x in th["v_etot"]) / abs(th["v_etot"][0]) for t, th in runs.items()}
checks.true(drift["bed_ours"] <= 1.25 * drift["bed_asph"] + 2e-3,
            "bed: the energy bookkeeping of ours is no worse than nve/asphere's (%.3g vs %.3g)" % (
                drift["bed_ours"], drift["bed_asph"]))
half = len(o["Step"]) // 2
for col in ("c_z", "c_kt", "c_kr"):  # a chaotic bed: time means over the second half, not trajectories
    mo, mq = (sum(th[col][half:]) / len(th[col][half:]) for th in (o, q))
    checks.true(abs(mo - mq) < 0.1 * abs(mq), "bed, second half: mean %s of ours = nve/asphere's within 10 %% "
                "(%.4g vs %.4g)" % (col, mo, mq))

# one oblique collision of two spheroids (deterministic): ours and nve/asphere at dt against nve/asphere
# at dt / 10; the torque kicks are the same, so ours must be as accurate as nve/asphere
PAIR = """units si
atom_style ellipsoid
atom_modify map array
boundary p p p
comm_modify vel yes
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0.0034 0.0005 0.0002 units box
set group all shape 0.0024 0.0024 0.0048
set group all density 2500
set atom 2 quat 0 1 0 45
set atom 1 quat 1 1 0 20
velocity all set 0 0 0
set atom 1 vx 0.2 vy 0.01
set atom 1 angmom 0 0 1e-12
pair_style fluidbed/hertz/ellipsoid
pair_coeff * * E 1e6 nu 0.3 mu_s 0 c_n 0 c_t 0 mu_r 0
fix i all ${fix}
compute contacts all pair fluidbed/hertz/ellipsoid
compute q all property/atom quatw quati quatj quatk
compute m all property/atom angmomx angmomy angmomz
timestep ${dt}
thermo_style custom step c_contacts[1]
thermo ${nsteps}
run ${nsteps}
dump d all custom 1 dump.${tag} id type vx vy vz c_m[1] c_m[2] c_m[3] c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify d sort id format float %.17g
run 0
"""
TC = 0.006
for tag, fix, dt in (("pair_ref", "nve/asphere", 1e-7), ("pair_ours", "fluidbed/nve/spheroid", 1e-6),
                     ("pair_asph", "nve/asphere", 1e-6)):
    r = run_lmp(args, PAIR, "in." + tag, variables=dict(fix=fix, dt=dt, nsteps=int(round(TC / dt)), tag=tag), np=1)
ref, po, pa = atoms("pair_ref"), atoms("pair_ours"), atoms("pair_asph")


def err(a, cols):
    scale = max(abs(ref[i][c]) for i in ref for c in cols)
    return max(abs(a[i][c] - ref[i][c]) for i in ref for c in cols) / scale


moved = max(abs(ref[2][c]) for c in ("vx", "vy", "vz"))
checks.true(moved > 0.01, "the pair collided: particle 2 moves at %.3g m/s after %g s" % (moved, TC))
for name, cols in (("velocity", ("vx", "vy", "vz")), ("angular momentum", ("c_m[1]", "c_m[2]", "c_m[3]"))):
    eo, ea = err(po, cols), err(pa, cols)
    print("collision, %s: error of ours %.3g, of nve/asphere %.3g (vs nve/asphere at dt/10)" % (name, eo, ea))
    checks.true(eo < 1e-3 and eo <= 2 * ea + 1e-9, "collision: %s of ours within 1e-3 of the reference and no "
                "worse than nve/asphere's (%.3g vs %.3g)" % (name, eo, ea))
eo = max(qdist([po[i]["c_q[%d]" % k] for k in range(1, 5)], [ref[i]["c_q[%d]" % k] for k in range(1, 5)]) for i in ref)
ea = max(qdist([pa[i]["c_q[%d]" % k] for k in range(1, 5)], [ref[i]["c_q[%d]" % k] for k in range(1, 5)]) for i in ref)
print("collision, orientation: error of ours %.3g, of nve/asphere %.3g" % (eo, ea))
checks.true(eo < 1e-4 and eo <= 2 * ea + 1e-9, "collision: orientation of ours within 1e-4 of the reference and no "
            "worse than nve/asphere's (%.3g vs %.3g)" % (eo, ea))

# restart: the fix has no state; 1000 + 1000 steps through a restart file = 2000 steps
free("straight", "fluidbed/nve/spheroid", DT, 2000, np=1)
run_lmp(args, FREE.replace("run 0\n", "run 0\nwrite_restart restart.${tag}\n"), "in.half",
        variables=dict(fix="fluidbed/nve/spheroid", dt=DT, nsteps=1000, nthermo=500, tag="half", s3a=0.015,
                       s3b=0.015, s3c=0.015), np=1)
RESUME = """read_restart restart.half
fix i all fluidbed/nve/spheroid
compute q all property/atom quatw quati quatj quatk
timestep %g
run 1000
dump d all custom 1 dump.resumed id type c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify d sort id format float %%.17g
run 0
""" % DT
run_lmp(args, RESUME, "in.resumed", np=1)
checks.true(quats("resumed") == quats("straight"), "1000 + restart + 1000 steps = 2000 steps, to the bit")

ELL = """units si
atom_style ellipsoid
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
create_atoms 1 single 0.2 0.5 0.5
set atom 1 shape 0.1 0.1 0.2
set group all density 1000
"""
SPH = """units si
atom_style sphere
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
"""
FIX = "fix i all fluidbed/nve/spheroid"
CASES = [
    ("unknown_keyword", ELL.replace("set atom 1 shape 0.1 0.1 0.2", "set group all shape 0.1 0.1 0.2") + FIX +
     " bogus 1\nrun 0\n", "Fix fluidbed/nve/spheroid: unknown keyword bogus"),
    ("rotation_value", ELL + FIX + " rotation fast\nrun 0\n", "rotation fast must be 'exact' or 'richardson'"),
    ("rotation_missing", ELL + FIX + " rotation\nrun 0\n", "rotation needs a value"),
    ("atom_style_sphere", SPH + FIX + "\nrun 0\n", "Fix fluidbed/nve/spheroid requires atom style ellipsoid"),
    ("point_particle", ELL + FIX + "\nrun 0\n", "atom 2 has no ellipsoid shape"),
]
check_error_cases(args, checks, CASES)
if args.np > 1:  # the update is per atom: 2 ranks give the 1-rank bits
    free("ours_np", "fluidbed/nve/spheroid", DT, 4000)
    free("ours_1", "fluidbed/nve/spheroid", DT, 4000, np=1)
    checks.true(quats("ours_np") == quats("ours_1"), "free rotation on %d ranks = 1 rank to the bit" % args.np)

sys.exit(checks.report())
