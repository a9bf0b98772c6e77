#!/usr/bin/python3
"""Liquid fluidization of mono-sized spheroids (thesis Ch. 4; Escudie et al. 2006a set-up).

For every aspect ratio AR: pour the bed (in.pour, once), then fluidize it at each superficial velocity
U0 (in.fluidize, one independent run per U0 from the same poured bed, as in the thesis) until the bed
is steady, and reduce the time series of the steady window to one row per (AR, U0):
  dp/W        time-averaged frictional pressure drop over the buoyant bed weight (Fig. 4-5),
  sd(dp/W)    its standard deviation over the window (the pressure-gradient fluctuation, Fig. 4-3d),
  eps         bed voidage from the particles, 1 - V_s/(A h) with h = 2 <z> (Fig. 4-10),
  theta       mean orientation angle between the symmetry axis and z (Figs. 4-15, 4-16),
  theta_xz    the same for the axis projected on the x-z plane (last dump; spheres: a body axis),
  entrained   particles more than 2 dv above the bed top in the last dump (the top: the highest 2 dv
              slab whose solids fraction reaches half the bed mean, scanning down from the top; Fig. 4-2).
and per AR: U_mf (intersection of the packed-bed branch with dp/W = 1, see README "Methods"),
U_tran = the U0 of the largest sd(dp/W) (Fig. 4-4), and the Richardson-Zaki U_e and n of the
fluidized points (fluidbed-tool rz, Fig. 4-11).

Steady state: a run advances in chunks of --chunk s (from its last checkpoint: resumable) and stops
when t >= --tmin and the mean bed height of the last two windows of --window s differ by less than
--steady (relative) and their mean orientation angles by less than --steady-theta deg, or at --tmax. The averages are over the last window.

  examples/spheroid-fluidization/study.py                   # quick mode: N = 1125, all ARs, default U0
  examples/spheroid-fluidization/study.py --full --ar 1.0,0.28 --u0 0.1,0.251
  examples/spheroid-fluidization/study.py --estimate        # run list and estimated wall time
  examples/spheroid-fluidization/study.py --analyse         # CSV + plots from what has run
  examples/spheroid-fluidization/study.py --ci              # CI size (tests/decks/spheroid_fluidization)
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
import fluidbed_study as fs  # noqa: E402  (shared runner helpers: lmp command, series, statistics)
from fluidbed_study import mean, sd, sphericity, umf_from_curve  # noqa: E402

# thesis Table 4-2, from the decks' parameter file (its slot thickness D = 4 dv is an expression there)
_M = fs.material("thesis-ch4-liquid-mono-spheroids.lmp")
P = dict(rhop=_M["rhop"], dv=_M["dv"], rhof=_M["rhof"], mu=_M["muf"], W=_M["W"], D=4 * _M["dv"], N=int(_M["N"]))
AR_ALL = [1.0, 0.28, 3.5, 0.5, 2.5, 5.33, 1.5, 0.75]   # in the order they run
U0_DEFAULT = [0.02, 0.04, 0.055, 0.07, 0.1, 0.15, 0.2, 0.251, 0.316]
# thesis numbers quoted in the text of Ch. 4 (the figures' data are not tabulated)
THESIS = {
    "Utran_over_Umf": {1.0: 1.87, 3.5: 3.46, 0.28: 5.56},
    "theta": {(0.28, 0.1): 36.7, (3.5, 0.251): 48.0},
}
# measured cost (bench/RESULTS.md "spheroid fluidization"): particle-steps per second on one core of the
# shared 2-core VM, kernel mapping, coupling every 50 steps; spheroids from the AR 0.28 run
RATE = {1.0: 1.1e6, "spheroid": 6.0e5}


def ar_label(ar):
    s = "%g" % ar
    return s + ".0" if "." not in s else s


def packed(out, ar, n):
    return os.path.join(out, "packed.AR%s.N%d.restart" % (ar_label(ar), n))


def run_label(ar, u0):
    return "AR%s.U%.3f" % (ar_label(ar), u0)


def series_rows(path):
    """rows of a run's series, deduplicated by step (fluidbed_study.read_series)"""
    return fs.read_series(path)[1]


COLS = ["step", "t", "U0", "dp", "dpavg", "Wb", "eps", "eps_cells", "h", "ztop", "nent", "theta", "contacts"]


def column(rows, name):
    i = COLS.index(name)
    return [r[i] for r in rows]


def window(rows, t0, t1):
    return [r for r in rows if t0 < r[1] <= t1 + 1e-9]


def steady(rows, args):
    """(is steady, t): the mean bed height (relative) and orientation angle (deg) of the last two windows agree."""
    if not rows:
        return False, 0.0
    t = rows[-1][1]
    if t < args.tmin - 1e-9:
        return False, t
    wa = window(rows, t - 2 * args.window, t - args.window)
    wb = window(rows, t - args.window, t)
    if len(wa) < 3 or len(wb) < 3:
        return False, t
    a, b = column(wa, "h"), column(wb, "h")
    ta, tb = column(wa, "theta"), column(wb, "theta")
    return abs(mean(b) - mean(a)) <= args.steady * mean(b) and abs(mean(tb) - mean(ta)) <= args.steady_theta, t


def log(msg):
    print("[spheroid-fluidization] " + msg, flush=True)


def pour(args, ar):
    """The poured bed of (ar, N): made by in.pour, resumed from its newest checkpoint when a pour was cut
    short (a long prolate's pour is ~7 s of fall)."""
    out = args.out
    f = packed(out, ar, args.npart)
    if os.path.exists(f):
        return f
    ck = fs.latest_checkpoint(out, "pour.AR%s.N%d" % (ar_label(ar), args.npart))
    nseg = len(glob.glob(os.path.join(out, "log.pour.AR%s.N%d*" % (ar_label(ar), args.npart))))
    logname = "log.pour.AR%s.N%d" % (ar_label(ar), args.npart) + (".part%d" % (nseg + 1) if ck and nseg else "")
    log("AR %s: pouring %d particles (in.pour)%s" % (ar_label(ar), args.npart, " from checkpoint " + ck if ck else ""))
    t0 = time.time()
    cmd = fs.lmp_cmd(args.lmp, args.np) + ["-in", os.path.join(here, "in.pour"), "-var", "AR", ar_label(ar), "-var", "npart",
                                     str(args.npart), "-var", "potdir", os.path.join(repo, "potentials"), "-var",
                                     "outdir", out, "-var", "dtdem", str(args.dt), "-var", "resume", ck or "none",
                                     "-log", os.path.join(out, logname)]
    with open(os.path.join(out, "screen.pour.AR%s" % ar_label(ar)), "a") as so:
        subprocess.run(cmd, check=True, cwd=out, stdout=so, stderr=subprocess.STDOUT)
    log("AR %s: poured in %.0f s" % (ar_label(ar), time.time() - t0))
    return f


def fluidize(args, ar, u0):
    """Advance the run (ar, u0) from the poured bed until steady or tmax; None when the study's wall-time
    budget is used up (run the study again to resume)."""
    d = os.path.join(args.out, run_label(ar, u0))
    os.makedirs(d, exist_ok=True)
    label = "run"
    series = os.path.join(d, label + ".series.txt")
    done = os.path.join(d, "DONE")
    if os.path.exists(done):
        if not args.recheck:
            return d
        ok, t = steady(series_rows(series), args)
        if ok or t >= args.tmax - 1e-9:
            return d
        log("%s: not steady by the current criterion at t = %.2f s: continuing" % (run_label(ar, u0), t))
        os.remove(done)
    if fs.budget_used(args.budget):
        log("%s: wall-time budget reached, stopping (resume by running again)" % run_label(ar, u0))
        return None
    start = pour(args, ar)

    def make_cmd(ck, tend, logfile):
        return fs.lmp_cmd(args.lmp, args.np) + [
            "-in", os.path.join(here, "in.fluidize"), "-var", "start", ck or start, "-var", "U0", "%.6g" % u0,
            "-var", "tend", "%.6g" % tend, "-var", "potdir", os.path.join(repo, "potentials"), "-var", "outdir", d,
            "-var", "label", label, "-var", "dtdem", str(args.dt), "-var", "every", str(args.every),
            "-var", "mapping", args.mapping, "-var", "ndump", str(args.ndump), "-var", "ncheck", str(args.ncheck),
            "-log", logfile]

    state = fs.run_resumable(d, make_cmd, lambda s: steady(s.rows, args), args.tmax, args.tmin,
                             args.chunk, log, run_label(ar, u0), budget=args.budget, label=label,
                             first_chunk_to=args.tmin, tcol="time")
    return d if state == "done" else None


def reduce_run(args, ar, u0):
    d = os.path.join(args.out, run_label(ar, u0))
    rows = series_rows(os.path.join(d, "run.series.txt"))
    if not rows:
        return None
    t = rows[-1][1]
    bad = fs.done_mismatch(d, t_series=t)
    if bad:
        log("%s: %s" % (run_label(ar, u0), bad))
        return None
    w = window(rows, t - args.window, t)
    if len(w) < 3:
        return None
    Wb = w[-1][5]
    dpw = [r[3] / Wb for r in w]
    h = column(w, "h")
    nd = os.path.exists(os.path.join(d, "DONE"))
    if not nd and not args.include_running:
        return None
    steady_flag = nd and open(os.path.join(d, "DONE")).read().split()[1:2] == ["True"]
    wall = 0.0
    simt = 0.0
    if os.path.exists(os.path.join(d, "wall.txt")):
        for line in open(os.path.join(d, "wall.txt")):
            a, b, c = (float(x) for x in line.split())
            wall += c
            simt += b - a
    ergun = ergun_dp(u0, mean(column(w, "eps")), mean(h), ar) / Wb
    ent, top = entrained_from_dump(d, mean(column(w, "eps")))
    th3, thxz = angles_from_dump(d)
    return dict(AR=ar, U0=u0, t_end=t, window=args.window, steady=int(steady_flag), dpW=mean(dpw), dpW_sd=sd(dpw),
                dpW_ergun=ergun, dp_over_ergun=mean(dpw) / ergun,
                eps=mean(column(w, "eps")), eps_sd=sd(column(w, "eps")), h_bed=mean(h), theta=mean(column(w, "theta")),
                theta_xz=thxz, theta_axis_3d=th3, entrained=ent, bed_top=top, above_h_3dv=mean(column(w, "nent")), contacts=mean(column(w, "contacts")),
                wall_per_sim_s=(wall / simt if simt > 0 else float("nan")), npart=args.npart)


def entrained_from_dump(d, eps_bed, slab=2.0):
    """Particles in the freeboard of the last dump of a run (thesis Fig. 4-2): scanning slabs of `slab` dv
    downward from the highest particle, the bed top is the top of the highest slab whose solids fraction
    reaches half the bed's mean, phi_min = (1 - eps_bed) / 2; the particles more than one slab above it are
    entrained. (A scan upward from the floor with a fixed phi_min, used before 22 Dec 2026, stopped at the
    first dilute slab and counted a whole dilute bed above it as entrained.) Returns (count, bed top) or
    (nan, nan) without a dump."""
    cols, atoms = read_last_dump(d)
    if not atoms:
        return float("nan"), float("nan")
    iz = cols.index("z")
    z = sorted(float(v[iz]) for v in atoms)
    dz = slab * P["dv"]
    vslab = P["W"] * P["D"] * dz
    vp = math.pi / 6 * P["dv"] ** 3
    phi_min = 0.5 * max(0.0, 1.0 - eps_bed)
    nslab = int(z[-1] / dz) + 1
    counts = [0] * nslab
    for x in z:
        counts[min(nslab - 1, max(0, int(x / dz)))] += 1
    top = 0.0
    for k in range(nslab - 1, -1, -1):
        if counts[k] * vp / vslab >= phi_min:
            top = (k + 1) * dz
            break
    return float(sum(1 for x in z if x >= top + dz)), top


def read_last_dump(d):
    """(column names, rows of split fields) of the last dump of a run; ([], []) without one."""
    dumps = glob.glob(os.path.join(d, "run.dump.*"))
    if not dumps:
        return [], []
    with open(max(dumps, key=lambda p: int(p.rsplit(".", 1)[1]))) as f:
        lines = f.read().splitlines()
    j = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    return lines[j].split()[2:], [l.split() for l in lines[j + 1:] if l.strip()]


def angles_from_dump(d):
    """Mean orientation angles of the last dump of a run, from the quaternions: of the body z axis (the
    symmetry axis of `set shape 2r 2r 2a`; for a sphere an arbitrary body axis, as the thesis' vector
    OA) with the lab z axis in 3-D, and of its projection on the x-z plane (the plane of the thesis'
    2-D pictures) with z. Both folded into [0, 90] deg. Isotropic axes give 57.3 and 45 deg."""
    cols, atoms = read_last_dump(d)
    if not atoms:
        return float("nan"), float("nan")
    iw, ii, ij, ik = (cols.index("c_q[%d]" % n) for n in (1, 2, 3, 4))
    a3, axz, n = 0.0, 0.0, 0
    for v in atoms:
        qw, qi, qj, qk = (float(v[k]) for k in (iw, ii, ij, ik))
        # third column of the rotation matrix: the body z axis in the lab frame
        ux, uz = 2 * (qi * qk + qw * qj), 1 - 2 * (qi * qi + qj * qj)
        uy = 2 * (qj * qk - qw * qi)
        a3 += math.degrees(math.acos(min(1.0, abs(uz) / math.sqrt(ux * ux + uy * uy + uz * uz))))
        axz += math.degrees(math.atan2(abs(ux), abs(uz)))
        n += 1
    return (a3 / n, axz / n) if n else (float("nan"), float("nan"))


def ergun_dp(u0, eps, h, ar):
    """Ergun (1952) pressure drop over a packed bed of height h, with the sphericity correction d -> phi d_v."""
    return fs.ergun_dpdz(u0, eps, sphericity(ar) * P["dv"], P["mu"], P["rhof"]) * h


def rz_fit(args, rows):
    pts = [(r["U0"], r["eps"]) for r in rows if r["dpW"] >= 0.95 and r["eps"] < 0.95]
    if len(pts) < 2:
        return None
    tool = fs.tool_path(args.lmp)
    f = os.path.join(args.out, ".rz.tmp")
    with open(f, "w") as fh:
        fh.write("U0,eps\n")
        for u, e in pts:
            fh.write("%.8g,%.8g\n" % (u, e))
    try:
        out = subprocess.run([tool, "rz", f], check=True, capture_output=True, text=True).stdout
        js = json.loads(out)
    except (OSError, subprocess.CalledProcessError, ValueError):
        return None
    finally:
        os.remove(f)
    fit = js.get("fit", js)
    return dict(Ue=fit.get("U_e", fit.get("Ue")), n=fit.get("n"), points=len(pts))


def committed_rows(args):
    """The rows of the committed results/<mode>/runs.csv: the runs reduced before, on this machine or another
    (their dumps are not committed, so they cannot be reduced again here)."""
    p = os.path.join(here, "results", os.path.basename(args.out), "runs.csv")
    if args.ci or not os.path.exists(p):
        return []
    out = []
    for r in csv.DictReader(open(p)):
        row = {}
        for k, v in r.items():
            try:
                row[k] = float(v) if v != "" else None
            except ValueError:
                row[k] = v
        out.append(row)
    return out


def analyse(args):
    # the runs of this invocation reduced from output/, merged with the committed rows of every other run
    # (a machine holds the dumps of its own runs only); a run reduced here replaces its committed row
    fresh = {}
    for ar in args.ars:
        for u0 in args.u0s:
            r = reduce_run(args, ar, u0)
            if r:
                fresh[(round(ar, 4), round(u0, 4))] = r
    merged = {(round(r["AR"], 4), round(r["U0"], 4)): r for r in committed_rows(args)}
    merged.update(fresh)
    order = {round(a, 4): i for i, a in enumerate(AR_ALL)}
    rows = sorted(merged.values(), key=lambda r: (order.get(round(r["AR"], 4), 99), r["AR"], r["U0"]))
    args.ars = sorted({r["AR"] for r in rows}, key=lambda a: (order.get(round(a, 4), 99), a))
    if not rows:
        log("nothing to analyse in %s" % args.out)
        return
    keys = list(rows[0].keys())
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    summary = []
    for ar in args.ars:
        rs = sorted([r for r in rows if r["AR"] == ar], key=lambda r: r["U0"])
        if not rs:
            continue
        umf = umf_from_curve([(r["U0"], r["dpW"]) for r in rs])
        fl = [r for r in rs if r["dpW"] >= 0.95]
        # U_tran: the velocity of the largest pressure-drop fluctuation (thesis Fig. 4-4). A maximum at the
        # highest velocity run is no maximum: then U_tran is only known to be above it (Utran_above)
        peak = max(fl, key=lambda r: r["dpW_sd"])["U0"] if len(fl) >= 3 else None
        utran = peak if peak is not None and peak < rs[-1]["U0"] else None
        utran_above = peak if peak is not None and utran is None else None
        rz = rz_fit(args, rs)
        summary.append(dict(AR=ar, npart=args.npart, runs=len(rs), Umf=umf, Utran=utran,
                            Utran_over_Umf=(utran / umf if utran and umf else None), Utran_above=utran_above,
                            thesis_Utran_over_Umf=THESIS["Utran_over_Umf"].get(ar),
                            RZ_Ue=rz["Ue"] if rz else None, RZ_n=rz["n"] if rz else None,
                            theta_lowest_U=rs[0]["theta"], sphericity=sphericity(ar)))
    with open(os.path.join(args.out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, list(summary[0].keys()))
        w.writeheader()
        for s in summary:
            w.writerow({k: ("%.5g" % v if isinstance(v, float) else ("" if v is None else v)) for k, v in s.items()})
    for r in rows:
        log("RESULT AR %g U0 %g dpW %.5f eps %.5f theta %.3f dpW_sd %.5f h_bed %.5f" % (
            r["AR"], r["U0"], r["dpW"], r["eps"], r["theta"], r["dpW_sd"], r["h_bed"]))
    write_markdown(args, rows, summary)
    if args.ci:
        ci_log(args, rows)
    for s in summary:
        log("AR %-5s runs %2d  U_mf %s  U_tran %s  U_tran/U_mf %s (thesis %s)  RZ U_e %s n %s" % (
            ar_label(s["AR"]), s["runs"], fmtn(s["Umf"]), utran_text(s), utran_ratio_text(s),
            fmtn(s["thesis_Utran_over_Umf"]), fmtn(s["RZ_Ue"]), fmtn(s["RZ_n"])))
    plots(args, rows, summary)
    publish(args)


def publish(args):
    """Copy the small results (CSV, plots, time series, profiles) to results/<out name>/ (committed);
    output/ keeps the dumps and restart files (git-ignored)."""
    if args.ci or args.no_publish:
        return
    fs.publish(args.out, os.path.join(here, "results", os.path.basename(args.out)), "AR*.U*",
               ("run.series.txt", "run.profile.txt", "run.orient.txt", "wall.txt", "DONE"),
               top_patterns=("*.csv", "*.png", "tables.md", "log.pour.*"))


def write_markdown(args, rows, summary):
    """tables.md: the per-run and per-AR tables for examples/RESULTS.md"""
    with open(os.path.join(args.out, "tables.md"), "w") as f:
        f.write("    AR    U0 m/s  t_end s  dp/W    sd(dp/W)  dp/Ergun  eps     h_bed m  theta  theta_xz  entrained  wall s/sim s\n")
        for r in rows:
            f.write("    %-5s %-7g %-8.2f %-7.3f %-9.4f %-9.3f %-7.3f %-8.3f %-6.1f %-9.1f %-10.0f %.0f\n" % (
                ar_label(r["AR"]), r["U0"], r["t_end"], r["dpW"], r["dpW_sd"], r["dp_over_ergun"], r["eps"], r["h_bed"],
                r["theta"], r["theta_xz"], r["entrained"], r["wall_per_sim_s"]))
        f.write("\n    AR    sphericity  U_mf m/s  U_tran m/s  U_tran/U_mf (thesis)  RZ U_e m/s  RZ n\n")
        for x in summary:
            f.write("    %-5s %-11.3f %-9s %-11s %-21s %-11s %s\n" % (
                ar_label(x["AR"]), x["sphericity"], fmtn(x["Umf"]), utran_text(x),
                "%s (%s)" % (utran_ratio_text(x), fmtn(x["thesis_Utran_over_Umf"])), fmtn(x["RZ_Ue"]), fmtn(x["RZ_n"])))


def utran_text(x):
    """U_tran, or "> U" when the fluctuation maximum is at the series' highest velocity (a lower bound)"""
    return "> %s" % fmtn(x["Utran_above"]) if x.get("Utran_above") else fmtn(x["Utran"])


def utran_ratio_text(x):
    if x.get("Utran_above") and x["Umf"]:
        return "> %s" % fmtn(x["Utran_above"] / x["Umf"])
    return fmtn(x["Utran_over_Umf"])


def ci_log(args, rows):
    """The CI run as one log (fluidbed_study.write_ci_log): the RESULT lines, then the LAMMPS logs of the
    pours and runs. A copy in reference/ is the regression guard of the test suite."""
    name = "log.%s.spheroid-fluidization-ci.g++.%d" % (time.strftime("%d%b%y"), args.np)
    results = ["RESULT AR %g U0 %g dpW %.5f eps %.5f theta %.3f dpW_sd %.5f h_bed %.5f" % (
        r["AR"], r["U0"], r["dpW"], r["eps"], r["theta"], r["dpW_sd"], r["h_bed"]) for r in rows]
    logs = []
    for ar in args.ars:
        logs.append(os.path.join(args.out, "log.pour.AR%s.N%d" % (ar_label(ar), args.npart)))
        for u0 in args.u0s:
            logs += sorted(glob.glob(os.path.join(args.out, run_label(ar, u0), "log.*")))
    fs.write_ci_log(os.path.join(args.out, name), "# examples/spheroid-fluidization/study.py --ci --np %d (%s)" % (
        args.np, time.strftime("%Y-%m-%d")), results, logs, args.out)


def fmtn(v):
    return "-" if v is None else "%.4g" % v


def plots(args, rows, summary):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        log("matplotlib missing: no plots")
        return
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    for ar in args.ars:
        rs = sorted([r for r in rows if r["AR"] == ar], key=lambda r: r["U0"])
        if not rs:
            continue
        u = [r["U0"] for r in rs]
        ax[0][0].plot(u, [r["dpW"] for r in rs], "o-", label="AR %s" % ar_label(ar))
        ax[0][1].plot(u, [r["dpW_sd"] for r in rs], "o-", label="AR %s" % ar_label(ar))
        ax[1][0].plot(u, [r["eps"] for r in rs], "o-", label="AR %s" % ar_label(ar))
        ax[1][1].plot(u, [r["theta"] for r in rs], "o-", label="AR %s" % ar_label(ar))
    for a, yl in zip([ax[0][0], ax[0][1], ax[1][0], ax[1][1]],
                     ["dp / W (Fig. 4-5)", "sd(dp / W) (Fig. 4-3d)", "bed voidage (Fig. 4-10)",
                      "mean orientation angle, deg (Fig. 4-16)"]):
        a.set_xlabel("U0 (m/s)")
        a.set_ylabel(yl)
        a.grid(alpha=0.3)
    ax[0][0].legend(fontsize=8)
    fig.suptitle("Spheroid fluidization, N = %d (examples/spheroid-fluidization)" % args.npart)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fluidization.png"), dpi=110)
    s = sorted((x for x in summary if x["Umf"]), key=lambda x: x["AR"])
    if s:
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.plot([x["AR"] for x in s], [x["Umf"] for x in s], "o-")
        ax.set_xscale("log")
        ax.set_xlabel("aspect ratio")
        ax.set_ylabel("U_mf (m/s) (Fig. 4-6)")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "umf_vs_ar.png"), dpi=110)


def estimate(args):
    total = 0.0
    for ar in args.ars:
        rate = RATE[1.0] if ar == 1.0 else RATE["spheroid"]
        per_s = args.npart / args.dt / rate
        for u0 in args.u0s:
            total += per_s * args.tmax
    log("%d runs, N = %d, at most %.1f h on one core (tmax %.1f s each; steady runs stop earlier)" % (
        len(args.ars) * len(args.u0s), args.npart, total / 3600, args.tmax))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ar", default=",".join(str(a) for a in AR_ALL))
    ap.add_argument("--u0", default=",".join(str(u) for u in U0_DEFAULT))
    ap.add_argument("--full", action="store_true", help="the thesis' 4500 particles (default: 1125, the quick mode)")
    ap.add_argument("--npart", type=int, default=None)
    ap.add_argument("--out", default=None)
    ap.add_argument("--dt", type=float, default=1.0e-5)
    ap.add_argument("--every", type=int, default=50)
    ap.add_argument("--mapping", default="kernel 7.1e-3")
    ap.add_argument("--tmin", type=float, default=1.0)
    ap.add_argument("--tmax", type=float, default=8.0)
    ap.add_argument("--chunk", type=float, default=0.5)
    ap.add_argument("--window", type=float, default=0.5)
    ap.add_argument("--steady", type=float, default=0.01, help="relative change of the mean bed height")
    ap.add_argument("--steady-theta", type=float, default=1.0, help="change of the mean orientation angle, deg")
    ap.add_argument("--ndump", type=int, default=50000)
    ap.add_argument("--ncheck", type=int, default=20000)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--budget", type=float, default=0, help="start no chunk or pour after this many wall seconds of the "
                    "study (0: no limit)")
    ap.add_argument("--lmp", default=None)
    ap.add_argument("--recheck", action="store_true", help="continue finished runs that the current steadiness "
                    "criterion does not call steady")
    ap.add_argument("--analyse", action="store_true")
    ap.add_argument("--include-running", action="store_true", help="--analyse: also runs that have not finished")
    ap.add_argument("--no-publish", action="store_true", help="do not copy CSV/plots/series to results/")
    ap.add_argument("--estimate", action="store_true")
    ap.add_argument("--ci", action="store_true")
    ap.add_argument("--save-carry", action="store_true", help="write the unfinished runs' newest checkpoints, their "
                    "series and the poured beds they start from to carry/<mode>/ (committed) and stop: the next "
                    "session, on any machine, resumes from there")
    ap.add_argument("--no-carry", action="store_true", help="do not restore carry/<mode>/ into the output directory")
    args = ap.parse_args()
    args.ars = [float(a) for a in args.ar.split(",")]
    args.u0s = [float(u) for u in args.u0.split(",")]
    if args.ci:
        args.npart = args.npart or 300
        args.tmin, args.tmax, args.chunk, args.window = 0.3, 0.3, 0.3, 0.1
        args.ars, args.u0s = [1.0, 0.5], [0.03, 0.15]
        args.ndump = 10000
    args.npart = args.npart or (P["N"] if args.full else 1125)
    args.out = os.path.abspath(args.out or os.path.join(here, "output", "full" if args.npart == P["N"] else
                                                        "N%d" % args.npart))
    os.makedirs(args.out, exist_ok=True)
    carry = os.path.join(here, "carry", os.path.basename(args.out))
    if args.save_carry:
        if not args.no_carry:  # what carry/ holds and output/ lacks (a new machine) is kept, not dropped
            fs.carry_restore(carry, args.out, log)
        files = fs.carry_save(args.out, carry)  # every poured bed: runs not started yet start from them
        log("carried %d files to %s (%.1f MB)" % (len(files), carry, sum(os.path.getsize(f) for f in files) / 1e6))
        return
    if not args.no_carry and not args.ci:
        fs.carry_restore(carry, args.out, log)
    if args.estimate:
        estimate(args)
        return
    if not args.analyse:
        t0 = time.time()
        for ar in args.ars:
            for u0 in args.u0s:
                if fluidize(args, ar, u0) is None:
                    analyse(args)
                    return
        log("all runs done in %.0f s" % (time.time() - t0))
    analyse(args)


if __name__ == "__main__":
    main()
