#!/usr/bin/env python3
"""Benchmark of pair fluidbed/hertz/ellipsoid + fix fluidbed/wall/ellipsoid on settled beds.

Times are CPU times of the loop (wall time x LAMMPS' "CPU use"), so that other jobs on the
machine distort them less. Input: the packed beds written by examples/poured-packing (packed.AR<ar>.data, 1215 particles in a
10 dv x 10 dv box), replicated R x R in x and y with periodic sides and the floor wall kept
(R = 3: ~11k particles). Removing the side walls of the poured box releases their stress: the
replicated bed first jumps and falls back (contacts 26k -> 6k -> 21k within 3000 steps), so it is
settled again before timing: --relax steps with viscous damping (tau = 2 ms) and twice as many
without, by our styles; the settled beds are kept in bench/contact/output/ for later runs (delete
them after changing the poured beds). Each variant runs STEPS steps on one MPI rank; the repeats go round all
variants (a drifting machine load then affects all alike) and the best of REPEAT runs is kept. Printed: steps/s of every variant and the ratios that count:

  * our style on spheres vs LAMMPS gran/hertz/history (and pair granular hertz/material + mindlin,
    the model ours reproduces) on the same spheres (atom_style sphere) - target <= 1.3x the time;
    ours both as atom_style ellipsoid + nve/asphere and in its sphere-only mode (atom_style sphere +
    nve/sphere, the same integrator as LAMMPS' styles), the latter also with LAMMPS' tangential
    law (tangential mindlin) instead of the thesis' Langston law;
  * our style on spheroids AR 0.5 and 2 vs on spheres - target <= 3x the time;
  * the fraction of the loop time spent in contact detection (separate runs with pair_style ...
    profile yes; the timers themselves add to the loop time, so the fraction is approximate).

With --baseline LMP2 (another build, e.g. of the commit before a change) the main variants also
run with LMP2 in the same rounds, and the ratios are printed for both builds side by side: a
before/after comparison under the same machine load.

usage: run_bench.py [--lmp build/lmp] [--baseline LMP2] [--beds DIR] [--replicate 3] [--steps 1000]
                    [--repeat 2] [--no-profiled]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", ".."))

COMMON = """units si
boundary p p f
comm_modify vel yes
newton on
{style_lines}
read_data {data}
neighbor 1e-4 bin
neigh_modify delay 0 every 1 check yes
fix g all gravity 9.81 vector 0 0 -1
timestep 2e-6
{model_lines}
thermo_style custom step atoms ke {thermo}
thermo {steps}
run 0 post no
run {steps}
"""

OURS = dict(style_lines="atom_style ellipsoid",
            model_lines="""pair_style fluidbed/hertz/ellipsoid profile no
pair_coeff * * E 1e7 nu 0.3 mu_s 0.1 c_n 0.3 c_t 0.3 mu_r 0
fix w all fluidbed/wall/ellipsoid E 1e7 nu 0.3 mu_s 0.1 c_n 0.3 c_t 0.3 mu_r 0 zplane 0 NULL
fix i all nve/asphere
compute cp all pair fluidbed/hertz/ellipsoid""",
            thermo="c_cp[1] c_cp[5] c_cp[6]")
# the sphere-only mode of the same styles: atom_style sphere, fix nve/sphere (as LAMMPS' own styles)
OURS_SPHERE = dict(OURS, style_lines="atom_style sphere",
                   model_lines=OURS["model_lines"].replace("nve/asphere", "nve/sphere"))
# the sphere-only mode with LAMMPS' tangential law (tangential mindlin: a linear spring
# k_t ~ sqrt(R* delta), as gran/hertz/history's and pair granular's) instead of the thesis' Langston
# law: the like-for-like model of the LAMMPS styles
OURS_SPHERE_MINDLIN = dict(OURS_SPHERE, model_lines=OURS_SPHERE["model_lines"]
                           .replace("profile no", "profile no tangential mindlin")
                           .replace("fluidbed/wall/ellipsoid E", "fluidbed/wall/ellipsoid tangential mindlin E"))
# the spheroids integrated by fix fluidbed/nve/spheroid (exact free rotation; nve/asphere's splitting)
OURS_NVE_SPHEROID = dict(OURS, model_lines=OURS["model_lines"].replace("nve/asphere", "fluidbed/nve/spheroid"))
# the same with timers around detection and force model (the timers add overhead: separate runs)
OURS_PROFILED = dict(OURS, model_lines=OURS["model_lines"].replace("profile no", "profile yes"))
# gran/hertz/history: kn = 4/3 E* (same elastic Hertz force), kt = 2/7 kn, damping for timing only
GRAN_HERTZ = dict(style_lines="atom_style sphere",
                  model_lines="""pair_style gran/hertz/history 7.326e6 2.093e6 5.0e3 NULL 0.1 1
pair_coeff * *
fix w all wall/gran hertz/history 7.326e6 2.093e6 5.0e3 NULL 0.1 1 zplane 0 NULL
fix i all nve/sphere""", thermo="")
GRANULAR = dict(style_lines="atom_style sphere",
                model_lines="""pair_style granular
pair_coeff * * hertz/material 1e7 0.34 0.3 tangential mindlin NULL 0.5 0.1 damping tsuji
fix w all wall/gran granular hertz/material 7.69e6 0.34 0.3 tangential mindlin 9.05e6 0.5 0.1 damping tsuji zplane 0 NULL
fix i all nve/sphere""", thermo="")


RELAX = """units si
boundary p p f
comm_modify vel yes
newton on
atom_style ellipsoid
read_data {data}
replicate {rep} {rep} 1
neighbor 1e-4 bin
neigh_modify delay 0 every 1 check yes
fix g all gravity 9.81 vector 0 0 -1
timestep 2e-6
pair_style fluidbed/hertz/ellipsoid
pair_coeff * * E 1e7 nu 0.3 mu_s 0.1 c_n 0.3 c_t 0.3 mu_r 0
fix w all fluidbed/wall/ellipsoid E 1e7 nu 0.3 mu_s 0.1 c_n 0.3 c_t 0.3 mu_r 0 zplane 0 NULL
fix i all nve/asphere
compute cp all pair fluidbed/hertz/ellipsoid
thermo_style custom step atoms ke c_cp[1]
thermo 1000
# tau = m / gamma = 2 ms for particles of dv = 1 mm, density 2500 (the poured beds)
variable gamma equal 2500*PI/6*1e-9/2e-3
fix damp all viscous ${{gamma}}
run {relax}
unfix damp
run {relax2}
write_data {out} nocoeff
"""


def relaxed_bed(lmp, src, rep, relax, workdir):
    """The replicated poured bed settled again (see the module doc); cached in bench/contact/output."""
    outdir = os.path.join(here, "output")
    os.makedirs(outdir, exist_ok=True)
    name = os.path.basename(src).replace(".data", ".R%d.relax%d.data" % (rep, relax))
    out = os.path.join(outdir, name)
    if os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(src):
        return out
    deck = RELAX.format(data=src, rep=rep, relax=relax, relax2=2 * relax, out=out)
    path = os.path.join(workdir, "in.relax." + name)
    open(path, "w").write(deck)
    print("settling %s (%d + %d steps) ..." % (name, relax, 2 * relax), flush=True)
    p = subprocess.run([lmp, "-in", path, "-log", path.replace("in.relax", "log.relax")], cwd=workdir,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0 or not os.path.exists(out):
        sys.exit("lmp failed settling %s:\n%s" % (name, p.stdout[-3000:]))
    return out


def sphere_data(src, dst):
    """atom_style ellipsoid data (spherical shapes) -> atom_style sphere data (same atoms)."""
    text = open(src).read()
    shapes, density = {}, {}
    m = re.search(r"\nEllipsoids\s*\n\n(.*?)(\n\n|\Z)", text, re.S)
    for line in m.group(1).splitlines():
        v = line.split()
        shapes[v[0]] = float(v[1])
    out = []
    section = None
    for line in text.splitlines():
        s = line.strip()
        if re.match(r"^[A-Z][a-z]+", s):
            section = s.split()[0]
            if section == "Atoms":
                out.append("Atoms # sphere")
            elif section != "Ellipsoids":
                out.append(line)
            continue
        if section == "Ellipsoids":
            continue
        if "ellipsoids" in s:
            continue
        if section == "Atoms" and s:
            v = s.split()  # id type ellipsoidflag density x y z [image]
            density[v[0]] = float(v[3])
            out.append(" ".join([v[0], v[1], repr(shapes[v[0]]), v[3]] + v[4:]))
            continue
        if section == "Velocities" and s:
            v = s.split()  # id vx vy vz lx ly lz -> id vx vy vz wx wy wz, omega = L / (2/5 m r^2)
            r = 0.5 * shapes[v[0]]
            inertia = 0.4 * density[v[0]] * 4.0 / 3.0 * 3.141592653589793 * r ** 5
            out.append(" ".join(v[:4] + [repr(float(x) / inertia) for x in v[4:7]]))
            continue
        out.append(line)
    open(dst, "w").write("\n".join(out) + "\n")


def run(lmp, deck, workdir, name):
    path = os.path.join(workdir, "in." + name)
    open(path, "w").write(deck)
    p = subprocess.run([lmp, "-in", path, "-log", os.path.join(workdir, "log." + name)], cwd=workdir,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0:
        sys.exit("lmp failed for %s:\n%s" % (name, p.stdout[-3000:]))
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", p.stdout)
    loop, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2])
    # on a shared machine the wall time includes waiting for the CPU: LAMMPS' "CPU use" gives the
    # CPU time of the loop, the quantity compared here
    cpu = re.findall(r"^([0-9.]+)% CPU use", p.stdout, re.M)
    wall = loop
    if cpu:
        loop *= float(cpu[-1]) / 100.0
    # LAMMPS' timing breakdown of the timed run: Pair (pair style) and Modify (fixes: wall, integrator)
    sections = {k: float(v) for k, v in re.findall(r"^(Pair|Modify)\s+\|\s+([0-9.eE+-]+)", p.stdout, re.M)[-2:]}
    # last thermo line of the timed run
    lines = [l.split() for l in p.stdout.splitlines() if re.match(r"^\s+%d\s" % steps, l)]
    sections["wall"] = wall
    return loop, steps, atoms, lines[-1] if lines else [], sections


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(repo, "build", "lmp"))
    ap.add_argument("--beds", default=os.path.join(repo, "examples", "poured-packing", "output"))
    ap.add_argument("--replicate", type=int, default=3)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--relax", type=int, default=10000, help="settling steps with damping (and as many without)")
    ap.add_argument("--baseline", help="a second lmp build timed in the same rounds (before/after)")
    ap.add_argument("--no-profiled", action="store_true", help="skip the runs with profile yes")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="bench-contact-")
    results = {}

    variants = []  # (name, config, data file, lmp), timed round-robin
    times = {}

    def best(name, cfg, data, lmp=None):
        if a.no_profiled and name.endswith("profiled"):
            return
        variants.append((name, cfg, data, lmp or a.lmp))

    def time_all():
        # the repeats go round the variants, so that a change of the machine's load during the
        # benchmark affects all of them alike; the best run of each is kept
        for r in range(a.repeat):
            for name, cfg, data, lmp in variants:
                deck = COMMON.format(data=data, steps=a.steps, **cfg)
                times.setdefault(name, []).append(
                    run(lmp, deck, work, "%s.%d" % (re.sub(r"[^A-Za-z0-9.]+", "_", name), r)))
        for name, cfg, data, lmp in variants:
            results[name] = min(times[name], key=lambda t: t[0])
            loop, steps, atoms, last, sections = results[name]
            extra = ""
            if name.startswith("ours") or name.startswith("before: ours"):
                contacts, t_detect, t_model = float(last[3]), float(last[4]), float(last[5])
                extra = "contacts %6d" % contacts
                if name.endswith("profiled"):
                    # the timers accumulate over run 0 and the timed run; run 0 is one force evaluation
                    f = steps / (steps + 1) / sections["wall"]  # the timers measure wall time
                    extra += "  detection %.2f, force model %.2f of the loop" % (t_detect * f, t_model * f)
            per_step = sorted(t[0] / t[1] for t in times[name])
            spread = "spread %4.1f %%" % (100.0 * (per_step[-1] / per_step[0] - 1.0))
            print("%-30s atoms %6d  %8.1f steps/CPU-s  %s  pair %.3f s  fixes %.3f s  %s"
                  % (name, atoms, steps / loop, spread, sections.get("Pair", 0), sections.get("Modify", 0), extra),
                  flush=True)

    beds = {}
    for ar in ("1.0", "0.5", "2.0"):
        data = os.path.join(a.beds, "packed.AR%s.data" % ar)
        if not os.path.exists(data):
            sys.exit("missing %s: run examples/poured-packing/run.sh first" % data)
        beds[ar] = relaxed_bed(a.lmp, data, a.replicate, a.relax, work)
    spheres = beds["1.0"]
    sphere_file = os.path.join(work, "packed.spheres.data")
    sphere_data(spheres, sphere_file)
    best("ours AR 1", OURS, spheres)
    best("ours AR 1 profiled", OURS_PROFILED, spheres)
    best("ours AR 1 sphere style", OURS_SPHERE, sphere_file)
    best("ours AR 1 sphere mindlin", OURS_SPHERE_MINDLIN, sphere_file)
    best("gran/hertz/history", GRAN_HERTZ, sphere_file)
    best("granular (mindlin)", GRANULAR, sphere_file)
    best("ours AR 0.5", OURS, beds["0.5"])
    best("ours AR 0.5 profiled", OURS_PROFILED, beds["0.5"])
    best("ours AR 2", OURS, beds["2.0"])
    best("ours AR 2 profiled", OURS_PROFILED, beds["2.0"])
    best("ours AR 0.5 nve/spheroid", OURS_NVE_SPHEROID, beds["0.5"])
    best("ours AR 2 nve/spheroid", OURS_NVE_SPHEROID, beds["2.0"])
    if a.baseline:
        for name, cfg, data in (("ours AR 1", OURS, spheres), ("ours AR 1 sphere style", OURS_SPHERE, sphere_file),
                                ("ours AR 1 sphere mindlin", OURS_SPHERE_MINDLIN, sphere_file),
                                ("ours AR 0.5", OURS, beds["0.5"]), ("ours AR 2", OURS, beds["2.0"])):
            best("before: " + name, cfg, data, a.baseline)
    time_all()

    t = {k: v[0] / v[1] for k, v in results.items()}
    pair = {k: v[4].get("Pair", 0) / v[1] for k, v in results.items()}
    print()
    print("pair section only, ours spheres / gran/hertz/history : %.2f" % (pair["ours AR 1"] / pair["gran/hertz/history"]))
    print("pair section only, ours spheres / granular mindlin   : %.2f" % (pair["ours AR 1"] / pair["granular (mindlin)"]))
    print("time per step, ours spheres (atom_style ellipsoid) / gran/hertz/history : %.2f" % (t["ours AR 1"] / t["gran/hertz/history"]))
    print("time per step, ours spheres / granular mindlin   : %.2f" % (t["ours AR 1"] / t["granular (mindlin)"]))
    print("time per step, ours spheres (atom_style sphere, nve/sphere) / gran/hertz/history : %.2f  (target <= 1.3)"
          % (t["ours AR 1 sphere style"] / t["gran/hertz/history"]))
    print("pair section only, ours spheres (atom_style sphere) / gran/hertz/history       : %.2f"
          % (pair["ours AR 1 sphere style"] / pair["gran/hertz/history"]))
    print("time per step, ours spheres (atom_style sphere, tangential mindlin) / gran/hertz/history : %.2f"
          % (t["ours AR 1 sphere mindlin"] / t["gran/hertz/history"]))
    print("time per step, ours spheres (atom_style sphere) / granular mindlin   : %.2f"
          % (t["ours AR 1 sphere style"] / t["granular (mindlin)"]))
    print("time per step, ours AR 0.5 / ours spheres        : %.2f  (target <= 3)" % (t["ours AR 0.5"] / t["ours AR 1"]))
    print("time per step, ours AR 2   / ours spheres        : %.2f  (target <= 3)" % (t["ours AR 2"] / t["ours AR 1"]))
    # the settled spheroid beds have more contacts per particle than the spheres: per contact too
    contacts = {k: float(v[3][3]) for k, v in results.items() if k.startswith("ours") and len(v[3]) > 3}
    for ar in ("0.5", "2"):
        k = "ours AR %s" % ar
        print("time per contact, ours AR %-3s / ours spheres     : %.2f  (contacts %d vs %d)"
              % (ar, (t[k] / contacts[k]) / (t["ours AR 1"] / contacts["ours AR 1"]), contacts[k], contacts["ours AR 1"]))
        print("time per step, ours AR %-3s / ours spheres (atom_style sphere): %.2f  (target <= 3)"
              % (ar, t[k] / t["ours AR 1 sphere style"]))
        print("time per step, ours AR %-3s with fix fluidbed/nve/spheroid / ours spheres (atom_style sphere): "
              "%.2f  (target <= 3); / with nve/asphere: %.2f"
              % (ar, t[k + " nve/spheroid"] / t["ours AR 1 sphere style"], t[k + " nve/spheroid"] / t[k]))
    if a.baseline:
        # the same ratios for both builds, each from the best run of each variant; the spread is
        # that of the ratio over the rounds (the runs of one round share the machine's load)
        def ratio_rounds(num, den):
            return sorted((p[0] / p[1]) / (q[0] / q[1]) for p, q in zip(times[num], times[den]))

        print()
        print("%-58s %14s %14s" % ("ratio (time per step; best runs, [range over rounds])", "before", "after"))
        rows = (("ours spheres, sphere-only mode / gran/hertz/history", "ours AR 1 sphere style", "gran/hertz/history"),
                ("ours spheres, sphere mindlin / gran/hertz/history", "ours AR 1 sphere mindlin", "gran/hertz/history"),
                ("ours spheres, sphere-only mode / granular mindlin", "ours AR 1 sphere style", "granular (mindlin)"),
                ("ours AR 0.5 / ours spheres (atom_style ellipsoid)", "ours AR 0.5", "ours AR 1"),
                ("ours AR 2 / ours spheres (atom_style ellipsoid)", "ours AR 2", "ours AR 1"),
                ("ours AR 0.5 / ours spheres, sphere-only mode", "ours AR 0.5", "ours AR 1 sphere style"),
                ("ours AR 2 / ours spheres, sphere-only mode", "ours AR 2", "ours AR 1 sphere style"))
        for label, num, den in rows:
            cells = []
            for prefix in ("before: ", ""):
                n_ = prefix + num
                d_ = den if den.startswith("gran") else prefix + den
                rr = ratio_rounds(n_, d_)
                cells.append("%.2f [%.2f-%.2f]" % (t[n_] / t[d_], rr[0], rr[-1]))
            print("%-58s %14s %14s" % (label, cells[0], cells[1]))
        for ar in ("0.5", "2"):
            k = "ours AR %s" % ar
            print("time per step, %s, after / before: %.2f" % (k, t[k] / t["before: " + k]))
        print("time per step, ours spheres sphere-only mode, after / before: %.2f"
              % (t["ours AR 1 sphere style"] / t["before: ours AR 1 sphere style"]))
    print("(work files in %s)" % work)


if __name__ == "__main__":
    main()
