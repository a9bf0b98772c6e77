#!/usr/bin/python3
"""Layer-inversion study, force-ratio measure (thesis Figs. 3-6a, 3-9c; Jean & Fan 1986 mixture I).

For every drag law and inlet velocity U0: create the well-mixed bed at the solids fraction of its
expanded state (from `fluidbed-tool inversion --force-ratio`, the force balance of a homogeneous bed),
fluidize it for a short time (in.force-ratio) and record the particle-fluid force per weight of each
species in time windows. The inversion velocity U_inv is where the ratio L/S crosses 1 (linear
interpolation between the U0 points), once per time window; the spread over the windows is the
uncertainty. Three estimators are reported (README.md "Force-ratio study"):
  ratio     F_L/F_S as recorded (drag + pressure gradient over weight),
  ratio_eq  the same with both species' drag taken at the solids' mean velocity (no drift between
            the species: the well-mixed bed's force, the quantity of the inversion model),
  drift     the mean vertical velocity of the small minus the large particles (crosses 0 at U_inv).

Resumable: every run writes restart files; a rerun skips finished runs and continues interrupted ones
from their last restart. Writes <out>/force_ratio.csv (one row per law, U0, window),
<out>/force_ratio_summary.csv, <out>/inversion.csv (U_inv per law and estimator) and the plots
<out>/force_ratio.png, <out>/forces.png.

  examples/layer-inversion/study.py                     # rong2014, default U0 list
  examples/layer-inversion/study.py --laws rong2014,yin-sundaresan,difelice
  examples/layer-inversion/study.py --estimate           # print the run list and its estimated wall time
  examples/layer-inversion/study.py --analyse            # CSV and plots from what has been run
  examples/layer-inversion/study.py --ci                 # CI size: small bed, 3 velocities, short runs
"""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(repo, "tools"))

# Jean & Fan (1986) mixture I (potentials/thesis-ch3-jean-fan-mixture-I.lmp, thesis Table 3-3)
MIX = dict(dS=193e-6, rhoS=2510.0, dL=778e-6, rhoL=1509.0, xL=0.48, rhof=1000.0, mu=1e-3, W=0.010, D=0.001556)
U0_DEFAULT = [0.0034, 0.006, 0.008, 0.010, 0.012, 0.015, 0.017]
# thesis Table 3-4 (CFD-DEM) and the measurement
THESIS = {"rong2014": 0.010, "yin-sundaresan": 0.0079, "difelice": None}
MEASURED = 0.0099
# measured cost of in.force-ratio (bench/RESULTS.md): particle-steps per second on one core of the shared
# 2-core VM under a load of ~19 (an idle core is faster, so the estimate is pessimistic)
RATE = 6.0e5
# the lattice packing of in.force-ratio cannot create solids fractions above about this
PHI_MAX = 0.45


def counts(nlarge):
    vL, vS = math.pi / 6 * MIX["dL"] ** 3, math.pi / 6 * MIX["dS"] ** 3
    Vs = nlarge * vL / MIX["xL"]
    return nlarge, int(round(Vs * (1 - MIX["xL"]) / vS)), Vs


def tool_forces(tool, law, u0s):
    """fluidbed-tool's homogeneous well-mixed bed: eps and force ratio at each U0, and U_inv."""
    base = [tool, "inversion", "--d-small", str(MIX["dS"]), "--rho-small", str(MIX["rhoS"]), "--d-large",
            str(MIX["dL"]), "--rho-large", str(MIX["rhoL"]), "--x-large", str(MIX["xL"]), "--rho-f",
            str(MIX["rhof"]), "--mu", str(MIX["mu"]), "--law", law.replace(";", ",")]
    rows = {}
    for u in u0s:
        out = subprocess.run(base + ["--force-ratio", "%.8g:%.8g:2" % (u, u * 1.000001)], check=True, capture_output=True,
                             text=True).stdout
        r = list(csv.DictReader(out.splitlines()))[0]
        rows[u] = {k: r[k] for k in r}
    js = json.loads(subprocess.run(base + (["--measured", str(MEASURED)] if MEASURED else []), check=True, capture_output=True,
                                   text=True).stdout)
    res = js["results"][0] if "results" in js else js
    return rows, res


def deck_law(spec):
    """A law as --laws gives it, NAME[:key=value,...] (fluidbed-tool's form), in fix fluidbed/drag's form:
    NAME option key value ..."""
    name, _, opts = spec.partition(":")
    words = [name]
    for kv in filter(None, opts.replace(";", ",").split(",")):
        k, _, v = kv.partition("=")
        words += ["option", k, v]
    return " ".join(words)


def run_dir(out, law, u0, tag=""):
    return os.path.join(out, law.replace(":", "_").replace("=", "-").replace(";", "_"), "U%05.2fcm%s" % (100 * u0, tag))


def latest_restart(d):
    rs = [(int(p.rsplit(".", 1)[1]), p) for p in glob.glob(os.path.join(d, "restart.*"))
          if p.rsplit(".", 1)[1].isdigit()]
    return max(rs)[1] if rs else None


def read_rows(d, prefix):
    """Rows of the <prefix>.<step>.txt files of a run (fix ave/time output; continuations after a restart are
    named after their first step and merged, duplicate steps dropped), as dicts by column name."""
    files = sorted(glob.glob(os.path.join(d, prefix + ".*.txt")), key=lambda p: int(p.rsplit(".", 2)[1]))
    names, rows = None, {}
    for f in files:
        for line in open(f):
            if line.startswith("# TimeStep"):
                names = line[2:].split()
            elif line.strip() and not line.startswith("#"):
                v = [float(x) for x in line.split()]
                if names and len(v) == len(names):
                    rows[int(v[0])] = dict(zip(names, v))
    return [rows[k] for k in sorted(rows)]


def read_series(d):
    """Rows of the series.<step>.txt files of a run."""
    return read_rows(d, "series")


def write_csv(out, name, rows, tag="study"):
    """rows (dicts with the same keys) to out/name; nothing for no rows."""
    if not rows:
        return
    path = os.path.join(out, name)
    with open(path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        wr.writeheader()
        wr.writerows(rows)
    print("[%s] wrote %s" % (tag, os.path.relpath(path, repo)))


def cm(v):
    """A velocity in m/s as cm/s text, or "none"."""
    return "%.3f" % (100 * v) if v is not None else "none"


def windows(series, tskip, nwin):
    """Means over nwin equal time windows after tskip: list of dicts."""
    s = [r for r in series if r["v_t"] > tskip]
    if len(s) < nwin:
        return []
    out, n = [], len(s) // nwin
    for w in range(nwin):
        part = s[w * n:(w + 1) * n]
        m = {k: sum(r[k] for r in part) / len(part) for k in part[0]}
        m["t0"], m["t1"] = part[0]["v_t"], part[-1]["v_t"]
        out.append(m)
    return out


def crossing(xs, ys, level):
    pts = sorted(zip(xs, ys))
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        a, b = y0 - level, y1 - level
        if a == 0:
            return x0
        if (a > 0) != (b > 0):
            return x0 + (x1 - x0) * a / (a - b)
    return None


def executables(script):
    """(lmp, fluidbed-tool, mpirun wrapper): FLUIDBED_LMP, FLUIDBED_TOOL, FLUIDBED_MPIRUN or the build's;
    exits with a message naming the missing one."""
    lmp = os.environ.get("FLUIDBED_LMP", os.path.join(repo, "build", "lmp"))
    tool = os.environ.get("FLUIDBED_TOOL", os.path.join(repo, "build", "fluidbed-tool"))
    mpirun = os.environ.get("FLUIDBED_MPIRUN", os.path.join(repo, "tools", "build", "mpirun.sh"))
    for f in (lmp, tool):
        if not os.path.exists(f):
            sys.exit("%s: %s not found: run ./fluidbed build first" % (script, f))
    return lmp, tool, mpirun


def output_steps(dt, every, tend):
    """(nthermo, nsteps): the ~1 ms output interval (a multiple of every) and the run length in steps (a
    multiple of nthermo, at least tend)."""
    nthermo = every * max(1, int(round(1e-3 / (dt * every))))
    return nthermo, nthermo * int(math.ceil(tend / (dt * nthermo)))


def deck_command(mpirun, np_, lmp, d, variables):
    """(command, restart or None): in.force-ratio on np_ ranks with the -var variables, logging into run
    directory d; continued from d's latest restart file when there is one."""
    v = dict(variables)
    rs = latest_restart(d)
    if rs:
        v["restart"], v["resume"] = rs, 1
    cmd = [mpirun, str(np_), lmp, "-in", os.path.join(here, "in.force-ratio"), "-log",
           os.path.join(d, "log.%d" % int(time.time())), "-screen", "none"]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    return cmd, rs


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--laws", default="rong2014", help="drag laws separated by ',': NAME or NAME:key=value;key=value "
                   "(fluidbed-tool's --law form with ';' between options, e.g. multi-nonspherical:cd-reynolds=mean)")
    p.add_argument("--u0", default=",".join("%g" % u for u in U0_DEFAULT), help="inlet velocities, m/s")
    p.add_argument("--nlarge", type=int, default=300, help="large particles (300: a bed ~15 mm tall at rest)")
    p.add_argument("--tend", type=float, default=0.03, help="simulated time per run, s")
    p.add_argument("--tskip", type=float, default=0.004, help="start of the first window, s")
    p.add_argument("--windows", type=int, default=4)
    p.add_argument("--dt", type=float, default=4.455e-6)
    p.add_argument("--every", type=int, default=11)
    p.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    p.add_argument("--jobs", type=int, default=2, help="runs at the same time")
    p.add_argument("--phi-scale", type=float, default=1.0,
                   help="created solids fraction = scale x that of the tool's homogeneous bed (protocol check)")
    p.add_argument("--tag", default="", help="suffix of the run directories (protocol / time-step checks)")
    p.add_argument("--out", default=os.path.join(here, "output", "study"))
    p.add_argument("--size-ratio", type=float, default=0.0,
                   help="d_L/d_S with d_L varied (thesis Fig. 3-9a/c; 0: the mixture's 4.03); nlarge is scaled by "
                   "(778 um/d_L)^3 so that the bed keeps its solids volume")
    p.add_argument("--density-ratio", type=float, default=0.0,
                   help="(rho_L - rho_f)/(rho_S - rho_f) with rho_L varied (thesis Fig. 3-9b/d; 0: the mixture's 0.337)")
    p.add_argument("--ci", action="store_true", help="CI size: nlarge 24, U0 0.4/1.0/1.7 cm/s, 0.012 s")
    p.add_argument("--estimate", action="store_true", help="print the runs and the estimated wall time only")
    p.add_argument("--analyse", action="store_true", help="analyse what exists, run nothing")
    a = p.parse_args()
    if a.ci:
        a.nlarge, a.u0, a.tend, a.tskip, a.windows = 24, "0.004,0.010,0.017", 0.012, 0.004, 2
    base_mixture = not (a.size_ratio or a.density_ratio)
    if a.size_ratio:
        d0 = MIX["dL"]
        MIX["dL"] = a.size_ratio * MIX["dS"]
        a.nlarge = max(1, int(round(a.nlarge * (d0 / MIX["dL"]) ** 3)))
    if a.density_ratio:
        MIX["rhoL"] = MIX["rhof"] + a.density_ratio * (MIX["rhoS"] - MIX["rhof"])
    if not base_mixture:  # the thesis' and J&F's numbers are of mixture I only
        global MEASURED
        THESIS.clear()
        MEASURED = None
    laws = [x for x in a.laws.split(",") if x]
    u0s = [float(x) for x in a.u0.split(",")]
    lmp, tool, mpirun = executables("study.py")
    os.makedirs(a.out, exist_ok=True)
    nthermo, nsteps = output_steps(a.dt, a.every, a.tend)
    nrestart = nthermo * max(1, int(round(0.005 / (a.dt * nthermo))))
    nL, nS, Vs = counts(a.nlarge)
    hrest = Vs / (MIX["W"] * MIX["D"] * 0.63)

    runs, model = [], {}
    for law in laws:
        rows, res = tool_forces(tool, law, u0s)
        model[law] = (rows, res)
        for u in u0s:
            eps = float(rows[u]["eps"])
            phi = min(PHI_MAX, a.phi_scale * (1.0 - eps))
            runs.append(dict(law=law, U0=u, phi0=phi, eps_tool=eps, dir=run_dir(a.out, law, u, a.tag)))
    def done(r):
        s = read_series(r["dir"])
        return bool(s) and s[-1]["TimeStep"] >= nsteps
    todo = [r for r in runs if not done(r)]
    # the ends of the U0 range and its middle first: a crossing is bracketed as early as possible
    first = {0: 0, len(u0s) - 1: 1, len(u0s) // 2: 2}
    todo.sort(key=lambda r: (laws.index(r["law"]), first.get(u0s.index(r["U0"]), 3 + u0s.index(r["U0"]))))
    cost = (nL + nS) * nsteps / RATE * a.np
    wall = cost * math.ceil(len(todo) / max(1, a.jobs)) / a.np
    if not base_mixture:
        print("[study] mixture I with d_L = %.4g um (size ratio %.3f), rho_L = %.1f kg/m3 (density ratio %.3f)" % (
            1e6 * MIX["dL"], MIX["dL"] / MIX["dS"], MIX["rhoL"], (MIX["rhoL"] - MIX["rhof"]) / (MIX["rhoS"] - MIX["rhof"])))
    print("[study] Jean & Fan mixture I: %d large + %d small particles (bed ~%.1f mm at rest, solids 0.63), "
          "%d runs of %.3f s (%d steps of %.3g s, fluid every %d)" % (nL, nS, 1e3 * hrest, len(runs),
                                                                         nsteps * a.dt, nsteps, a.dt, a.every))
    print("[study] %d to run, %d jobs x %d rank(s): estimated wall time %.0f min "
          "(%.2g particle-steps/s/core, bench/RESULTS.md)" % (len(todo), a.jobs, a.np, wall / 60, RATE))
    for r in runs:
        print("[study]   %-15s U0 %.2f cm/s  phi0 %.3f (tool eps %.3f)  %s" % (
            r["law"], 100 * r["U0"], r["phi0"], r["eps_tool"], os.path.relpath(r["dir"], repo)))
    if a.estimate:
        return 0

    if not a.analyse:
        pending, active, t0, failed = list(todo), [], time.time(), []
        while pending or active:
            while pending and len(active) < a.jobs:
                r = pending.pop(0)
                os.makedirs(r["dir"], exist_ok=True)
                v = dict(U0=r["U0"], law=deck_law(r["law"]), phi0="%.5f" % r["phi0"], nlarge=a.nlarge, dt=a.dt,
                         every=a.every, nsteps=nsteps, nthermo=nthermo, nrestart=nrestart, outdir=r["dir"],
                         potdir=os.path.join(repo, "potentials"))
                if not base_mixture:
                    v["dl"], v["rhol"] = "%.6g" % MIX["dL"], "%.6g" % MIX["rhoL"]
                cmd, rs = deck_command(mpirun, a.np, lmp, r["dir"], v)
                print("[study] start %s U0 %.2f cm/s%s" % (r["law"], 100 * r["U0"],
                                                           " (resume from %s)" % os.path.basename(rs) if rs else ""))
                r["proc"] = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=open(
                    os.path.join(r["dir"], "stderr.txt"), "w"))
                active.append(r)
            time.sleep(10)
            for r in list(active):
                s = read_series(r["dir"])
                tnow = s[-1]["v_t"] if s else 0.0
                rc = r["proc"].poll()
                if rc is not None:
                    active.remove(r)
                    if rc != 0:
                        print("[study] FAILED %s U0 %.2f cm/s (exit %d): see %s" % (r["law"], 100 * r["U0"], rc,
                                                                                  r["dir"]))
                        failed.append(r)
                        continue
                    print("[study] done %s U0 %.2f cm/s" % (r["law"], 100 * r["U0"]))
                else:
                    print("[study]   %s U0 %.2f cm/s: t = %.4f / %.4f s  (%.0f s elapsed)" % (
                        r["law"], 100 * r["U0"], tnow, nsteps * a.dt, time.time() - t0))
            sys.stdout.flush()

        if failed:
            print("[study] %d run(s) failed; the analysis uses the others" % len(failed))

    # ---- analysis
    import fluidbed_plotlib as fp
    table, summary, inv = [], [], []
    keys = ["v_fS", "v_fL", "v_ratio", "v_fSeq", "v_fLeq", "v_ratioeq", "v_fdS", "v_fdL", "v_fpS", "v_fpL",
            "v_vzS", "v_vzL", "v_vbar", "v_Urel", "v_zS", "v_zL", "c_zmax", "v_dpW", "f_cfd[3]", "f_cfd[14]"]
    # contact and wall forces and the force balance per species (series written since 22 Dec 2026)
    FORCE_KEYS = ["v_ppS", "v_ppL", "v_pwS", "v_pwL", "v_sumS", "v_sumL"]
    for r in runs:
        w = windows(read_series(r["dir"]), a.tskip, a.windows)
        r["win"] = w
        for k, m in enumerate(w):
            table.append(dict(law=r["law"], U0_m_s=r["U0"], phi0=r["phi0"], eps_tool=r["eps_tool"], window=k,
                              t0=m["t0"], t1=m["t1"], **{c: m[c] for c in keys},
                              **{c: m.get(c, float("nan")) for c in FORCE_KEYS}))
        if w:
            mean = {c: sum(m[c] for m in w) / len(w) for c in keys}
            spread = {c: (max(m[c] for m in w) - min(m[c] for m in w)) / 2 for c in ("v_ratio", "v_ratioeq")}
            summary.append(dict(law=r["law"], U0_m_s=r["U0"], phi0=r["phi0"],
                                ratio_tool=float(model[r["law"]][0][r["U0"]]["force_ratio"]),
                                ratio=mean["v_ratio"], ratio_halfrange=spread["v_ratio"], ratio_eq=mean["v_ratioeq"],
                                ratio_eq_halfrange=spread["v_ratioeq"], fS=mean["v_fS"], fL=mean["v_fL"],
                                drift_SL=mean["v_vzS"] - mean["v_vzL"], vbar=mean["v_vbar"], Urel=mean["v_Urel"],
                                dpW=mean["v_dpW"], zS=mean["v_zS"], zL=mean["v_zL"], zmax=mean["c_zmax"],
                                eps_bed=mean["f_cfd[3]"], cfl=mean["f_cfd[14]"],
                                sumS=sum(m.get("v_sumS", float("nan")) for m in w) / len(w),
                                sumL=sum(m.get("v_sumL", float("nan")) for m in w) / len(w)))
    for law in laws:
        rs = [r for r in runs if r["law"] == law and r["win"]]
        rows, res = model[law]
        entry = dict(law=law, measured_m_s=MEASURED, thesis_m_s=THESIS.get(law),
                     tool_m_s=res.get("U_inv") if res.get("found", True) else None, points=len(rs))
        for est, col, lev, xcol in (("ratio", "v_ratio", 1.0, None), ("ratio_vs_Urel", "v_ratio", 1.0, "v_Urel"),
                                    ("ratio_eq", "v_ratioeq", 1.0, None), ("ratio_eq_vs_Urel", "v_ratioeq", 1.0, "v_Urel"),
                                    ("drift", "drift", 0.0, None)):
            cs = []
            for k in range(a.windows):
                xs, ys = [], []
                for r in rs:
                    if k < len(r["win"]):
                        m = r["win"][k]
                        xs.append(m[xcol] if xcol else r["U0"])
                        ys.append(m["v_vzS"] - m["v_vzL"] if col == "drift" else m[col])
                c = crossing(xs, ys, lev) if len(xs) >= 2 else None
                cs.append(c)
            ok = [c for c in cs if c is not None]
            entry[est + "_m_s"] = sum(ok) / len(ok) if len(ok) == len(cs) and ok else None
            entry[est + "_halfrange_m_s"] = (max(ok) - min(ok)) / 2 if len(ok) == len(cs) and ok else None
            entry[est + "_windows"] = ";".join("%.5g" % c if c is not None else "none" for c in cs)
        inv.append(entry)

    write_csv(a.out, "force_ratio.csv", table)
    write_csv(a.out, "force_ratio_summary.csv", summary)
    write_csv(a.out, "inversion.csv", inv)
    for e in inv:
        print("[study] %s: U_inv (cm/s) force ratio %s +- %s, vs U0-vbar %s +- %s, equal-velocity ratio %s +- %s, "
              "vs U0-vbar %s +- %s, drift %s +- %s; tool %s, thesis %s, Jean & Fan %s" % (
                  e["law"], cm(e["ratio_m_s"]), cm(e["ratio_halfrange_m_s"]), cm(e["ratio_vs_Urel_m_s"]),
                  cm(e["ratio_vs_Urel_halfrange_m_s"]), cm(e["ratio_eq_m_s"]), cm(e["ratio_eq_halfrange_m_s"]),
                  cm(e["ratio_eq_vs_Urel_m_s"]), cm(e["ratio_eq_vs_Urel_halfrange_m_s"]),
                  cm(e["drift_m_s"]), cm(e["drift_halfrange_m_s"]), cm(e["tool_m_s"]), cm(e["thesis_m_s"]),
                  cm(MEASURED)))
        print("[study] %s: per window (cm/s): ratio %s | ratio_eq %s | drift %s" % (
            e["law"], e["ratio_windows"], e["ratio_eq_windows"], e["drift_windows"]))
    if summary:
        plt = fp.pyplot()
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(5.5, 7.5), sharex=True)
        for law in laws:
            sel = [s for s in summary if s["law"] == law]
            u = [100 * s["U0_m_s"] for s in sel]
            ax1.errorbar(u, [s["ratio"] for s in sel], yerr=[s["ratio_halfrange"] for s in sel], fmt="o-", ms=4,
                         capsize=2, label="CFD-DEM %s: $F_L/F_S$" % law)
            ax1.errorbar(u, [s["ratio_eq"] for s in sel], yerr=[s["ratio_eq_halfrange"] for s in sel], fmt="s--",
                         ms=3, capsize=2, label="CFD-DEM %s: species at equal velocity" % law)
            ax1.plot(u, [s["ratio_tool"] for s in sel], "k:", label="fluidbed-tool %s (homogeneous bed)" % law)
            ax2.plot(u, [1e3 * s["drift_SL"] for s in sel], "o-", ms=4, label=law)
        ax1.axhline(1.0, color="grey", lw=0.8)
        if MEASURED:
            ax1.axvline(100 * MEASURED, color="r", lw=0.8, ls="--", label="Jean & Fan 0.99 cm/s")
        ax1.set_ylabel("particle-fluid force ratio L/S (-)")
        ax1.legend(fontsize=6)
        ax2.axhline(0.0, color="grey", lw=0.8)
        if MEASURED:
            ax2.axvline(100 * MEASURED, color="r", lw=0.8, ls="--")
        ax2.set_ylabel("$v_{z,S} - v_{z,L}$ (mm/s)")
        ax2.set_xlabel("$U_0$ (cm/s)")
        ax2.legend(fontsize=6)
        fp.save(fig, os.path.join(a.out, "force_ratio.png"))
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for law in laws:
            sel = [s for s in summary if s["law"] == law]
            u = [100 * s["U0_m_s"] for s in sel]
            for key, st in (("fS", "o-"), ("fL", "s-")):
                ax.plot(u, [s[key] for s in sel], st, ms=4, label="%s %s" % (key, law))
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.set_xlabel("$U_0$ (cm/s)")
        ax.set_ylabel("particle-fluid force / weight (-)")
        ax.legend(fontsize=7)
        fp.save(fig, os.path.join(a.out, "forces.png"))
        # time series of every run: the windows start at tskip
        fig, axs = plt.subplots(3, 1, figsize=(5.5, 8), sharex=True)
        for r in runs:
            s = read_series(r["dir"])
            if not s:
                continue
            t = [1e3 * x["v_t"] for x in s]
            lab = "%s %.2f cm/s" % (r["law"], 100 * r["U0"])
            axs[0].plot(t, [x["v_ratio"] for x in s], lw=1, label=lab)
            axs[1].plot(t, [x["v_ratioeq"] for x in s], lw=1, label=lab)
            axs[2].plot(t, [1e3 * (x["v_vzS"] - x["v_vzL"]) for x in s], lw=1, label=lab)
        for ax, yl in zip(axs, ("$F_L/F_S$", "$F_L/F_S$ at equal velocity", "$v_{z,S} - v_{z,L}$ (mm/s)")):
            ax.axvline(1e3 * a.tskip, color="grey", ls=":")
            ax.set_ylabel(yl)
        axs[0].set_ylim(0.8, 1.3)
        axs[0].legend(fontsize=6, ncol=2)
        axs[2].set_xlabel("t (ms)")
        fp.save(fig, os.path.join(a.out, "series.png"))
        print("[study] plots: %s, %s, %s" % (os.path.relpath(os.path.join(a.out, "force_ratio.png"), repo),
                                             os.path.relpath(os.path.join(a.out, "forces.png"), repo),
                                             os.path.relpath(os.path.join(a.out, "series.png"), repo)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
