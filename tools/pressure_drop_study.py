"""Pressure drop against the superficial velocity of mono-component and binary beds of the shape-mixing
studies (thesis Fig. 5-4 for the gas, Sec. 6.4.1 for the liquid): the permeability of the packed beds and
the minimum fluidization velocity U_mf of each bed. examples/gas-shape-mixing/pressure_drop.py and
examples/liquid-shape-mixing/pressure_drop.py call main(spec, defaults) with the spec of their study.py.

Beds, each poured once by gas-shape-mixing/in.pour-binary (tools/shape_mixing_study.pour):
  spheres          mono-component bed of spheres (x1 = 1), packed.mono.AR1.0.N<n>
  mono AR          mono-component bed of spheroids of aspect ratio AR (x1 = 0), packed.mono.AR<AR>.N<n>
  binary AR        the 50/50 bed of the mixing study (same file: packed.<config>.AR<AR>.N<n>)
Protocol: every (bed, U) is one run of the example's in.fluidize from the poured bed (U reached over the deck's
ramp of 0.01 s), --tend s long; dp/W is the time mean of the bed pressure drop over the buoyant bed weight per
area in (--tavg, --tend]. Below U_mf the bed stays packed and dp/W is its permeability; above it dp/W ~ 1.
(Each U starts from the same packed bed, as an increasing-velocity experiment that is not stepped: the
hysteresis of a defluidized bed is not measured.)

U_mf of a bed: fluidbed_study.umf_from_curve (Ergun's form a U + b U^2 fitted to the packed points with
dp/W < 0.9 meets the plateau of the points from the first that reaches 0.97), and U_mf_weight where that
fit reaches dp/W = 1 (the robust value when the fluidized points are transients: a light or flat bed thrown up
by the start of the gas is still in flight after 0.5 s). Ergun (1952) for the
spheres: dp/W = (dp/dz)_Ergun / ((1 - eps)(rho_p - rho_f) g) with the poured bed's voidage eps (the
deck's eps_bed at t = 0), independent of the bed height.

Writes in <out>/dp/ (and copies, without dumps and restarts, to the example's results/<mode>/dp/): pressure_drop.csv (bed, AR, U, dpW, dpW_sd, eps0, ergun for spheres), umf.csv (bed, AR,
U_mf, thesis trend), pressure_drop.png (panel a: the mono-component beds and Ergun; one panel per binary
AR with its two components, as Fig. 5-4 b-d).
"""
import argparse
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fluidbed_study as fs  # noqa: E402
import shape_mixing_study as sm  # noqa: E402


def beds(args):
    """[(name, AR, x1 or None, config)]: the spheres, then per AR the mono-component and the binary bed."""
    out = [("spheres", 1.0, 1.0, "mixed")]
    for ar in args.ars:
        if abs(ar - 1.0) > 1e-9:
            out.append(("mono", ar, 0.0, "mixed"))
        out.append(("binary", ar, None, args.config))
    return out


def bed_label(name, ar):
    return "spheres" if name == "spheres" else "%s.AR%s" % (name, fs.fmt_ar(ar))


def run_dir(args, name, ar, u):
    return os.path.join(args.out, "dp", "%s.U%.3f" % (bed_label(name, ar), u))


def run_all(args, spec, log):
    for name, ar, x1, config in beds(args):
        start = sm.pour(args, spec, ar, config, log, x1=x1)
        for u in args.us:
            d = run_dir(args, name, ar, u)
            make_cmd = sm.fluidize_cmd(args, spec, start, d, ar, u, args.drag)
            if fs.run_resumable(d, make_cmd, lambda s: (False, s.t_end if s else 0.0), args.tend, args.tend,
                                args.tend, log, os.path.relpath(d, args.out), budget=args.budget) == "budget":
                return False
    return True


def reduce(args, spec):
    mat = fs.material(spec.pot)
    rows = []
    for name, ar, x1, config in beds(args):
        for u in args.us:
            s = fs.Series(os.path.join(run_dir(args, name, ar, u), "run.series.txt"))
            if not s or s.t_end < args.tend - 1e-6:
                continue
            w = s.window(args.tavg, args.tend)
            wb = s.col("Wb")[0]
            dpw = [v / wb for v in s.col("dp", w)]
            eps0 = s.col("eps_bed")[0]
            r = dict(bed=bed_label(name, ar), kind=name, AR=ar, U=u, dpW=fs.mean(dpw), dpW_sd=fs.sd(dpw), eps0=eps0,
                     samples=len(dpw), ergun=float("nan"))
            if name == "spheres":
                r["ergun"] = fs.ergun_dpdz(u, eps0, mat["dv"], mat["muf"], mat["rhof"]) / (
                    (1 - eps0) * (mat["rhop"] - mat["rhof"]) * 9.81)
            rows.append(r)
    return rows


def umf_rows(rows):
    out = []
    for bed in dict.fromkeys(r["bed"] for r in rows):  # in the order of the rows
        rs = [r for r in rows if r["bed"] == bed]
        pts = [(r["U"], r["dpW"]) for r in rs]
        umf = fs.umf_from_curve(pts)
        umf_w = fs.umf_from_curve(pts, plateau=1.0)  # where the packed branch carries the weight
        out.append(dict(bed=bed, kind=rs[0]["kind"], AR=rs[0]["AR"], U_mf=umf if umf is not None else float("nan"),
                        U_mf_weight=umf_w if umf_w is not None else float("nan"), eps0=rs[0]["eps0"],
                        points=len(rs)))
    return out


def plot(args, rows, log):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        log("matplotlib missing: no pressure_drop.png")
        return
    binaries = sorted(set(r["AR"] for r in rows if r["kind"] == "binary" and abs(r["AR"] - 1) > 1e-9))
    n = 1 + len(binaries)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False)
    axes = axes[0]

    def curve(ax, bed, label, style):
        rs = sorted([r for r in rows if r["bed"] == bed], key=lambda r: r["U"])
        if rs:
            ax.errorbar([r["U"] for r in rs], [r["dpW"] for r in rs], yerr=[r["dpW_sd"] for r in rs], fmt=style,
                        capsize=2, label=label)

    curve(axes[0], "spheres", "spheres", "o-")
    sph = sorted([r for r in rows if r["kind"] == "spheres"], key=lambda r: r["U"])
    if sph:
        axes[0].plot([r["U"] for r in sph], [r["ergun"] for r in sph], "k--", label="Ergun (spheres)")
    for ar in sorted(set(r["AR"] for r in rows if r["kind"] == "mono")):
        curve(axes[0], "mono.AR%s" % fs.fmt_ar(ar), "AR %g" % ar, "s-")
    axes[0].set_title("(a) mono-component beds")
    for ax, ar in zip(axes[1:], binaries):
        curve(ax, "spheres", "spheres", "o:")
        curve(ax, "mono.AR%s" % fs.fmt_ar(ar), "AR %g" % ar, "s:")
        curve(ax, "binary.AR%s" % fs.fmt_ar(ar), "AR(1,%g)" % ar, "D-")
        ax.set_title("binary AR(1,%g)" % ar)
    for ax in axes:
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_xlabel("U (m/s)")
        ax.set_ylim(0, 1.4)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("dp / bed weight per area")
    fig.tight_layout()
    path = os.path.join(args.out, "dp", "pressure_drop.png")
    fig.savefig(path, dpi=110)
    log("wrote %s" % path)


def main(spec, defaults):
    """spec: the study's shape_mixing_study.Spec (its potentials file gives dv, rhop, rhof, muf for Ergun);
    defaults: dict of the default ars, us, tend, tavg."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ar", default=",".join("%g" % a for a in defaults["ars"]),
                    help="aspect ratios of the spheroids (a mono and a binary bed each)")
    ap.add_argument("--u", default=",".join("%g" % u for u in defaults["us"]), help="superficial velocities, m/s")
    ap.add_argument("--drag", default=spec.drags[0], help="drag law, law[:key=value,...]")
    ap.add_argument("--config", default=spec.configs[0], help="initial configuration of the binary beds")
    ap.add_argument("--full", action="store_true", help="the thesis' 6000 particles (default: the quick mode)")
    ap.add_argument("--npart", type=int, default=None)
    ap.add_argument("--out", default=None, help="the study's output directory (default: as study.py)")
    ap.add_argument("--tend", type=float, default=defaults["tend"], help="length of each run, s")
    ap.add_argument("--tavg", type=float, default=defaults["tavg"], help="dp/W is averaged over (tavg, tend]")
    ap.add_argument("--dt", type=float, default=1.0e-5)
    ap.add_argument("--every", type=int, default=spec.every)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--budget", type=float, default=0, help="start no run after this many wall seconds (0: none)")
    ap.add_argument("--lmp", default=None)
    ap.add_argument("--analyse", action="store_true", help="only the CSV and plot of what has run")
    ap.add_argument("--no-publish", action="store_true", help="do not copy the CSVs, plot and series to results/")
    ap.add_argument("--estimate", action="store_true")
    ap.add_argument("--save-carry", action="store_true", help="add the finished runs to carry/<mode>/dp (after "
                    "study.py --save-carry of the same mode, which carries the poured beds) and stop")
    args = ap.parse_args()
    if not 0 <= args.tavg < args.tend:
        ap.error("--tavg %g must be in [0, --tend %g)" % (args.tavg, args.tend))
    args.ars = [float(a) for a in args.ar.split(",")]
    args.us = [float(u) for u in args.u.split(",")]
    args.npart = args.npart or (6000 if args.full else spec.quick_n)
    args.sample = None
    args.ramp = sm.DEFAULT_RAMP  # every (bed, U) starts as the mixing runs do (in.fluidize's default ramp)
    # one dump (the start) and one profile per run; no checkpoint before the end (runs are short)
    args.ndump, args.ncheck = 10 ** 9, 10 ** 9
    args.nprof = max(1500, int(round(args.tend / args.dt / 1500)) * 1500)
    args.out = os.path.abspath(args.out or os.path.join(spec.here, "output", "full" if args.npart == 6000 else
                                                        "N%d" % args.npart))
    os.makedirs(os.path.join(args.out, "dp"), exist_ok=True)
    log = fs.make_logger(spec.name + " dp")
    # a new machine: the beds and finished runs the last one carried (carry/<mode>/, study.py --save-carry and
    # this script's --save-carry)
    carry = os.path.join(spec.here, "carry", os.path.basename(args.out))
    fs.carry_restore(carry, args.out, log)
    if args.save_carry:
        files = fs.carry_save_finished(os.path.join(args.out, "dp"), os.path.join(carry, "dp"), run_glob="*.U*",
                                       globs=("log.*",), last_dump="no-dumps")
        log("carried %d files of finished runs to %s/dp (an unfinished run starts again: one 0.5 s chunk)" % (
            len(files), carry))
        return
    nruns = len(beds(args)) * len(args.us)
    cost = nruns * args.npart / args.dt / spec.rate(1.0) * args.tend
    log("%d beds x %d velocities = %d runs of %g s, N = %d: about %.1f core-hours of CPU time (plus the pours "
        "not yet made)" % (len(beds(args)), len(args.us), nruns, args.tend, args.npart, cost / 3600))
    if args.estimate:
        return
    if not args.analyse:
        t0 = time.time()
        if run_all(args, spec, log):
            log("all runs done in %.0f s" % (time.time() - t0))
    rows = reduce(args, spec)
    if not rows:
        log("nothing to analyse in %s/dp" % args.out)
        return
    fs.write_csv(os.path.join(args.out, "dp", "pressure_drop.csv"), rows)
    umfs = umf_rows(rows)
    fs.write_csv(os.path.join(args.out, "dp", "umf.csv"), umfs)
    def fmt(v):
        return "%.3f" % v if math.isfinite(v) else "-"
    for r in umfs:
        log("UMF %-16s eps0 %.3f U_mf %s m/s (plateau of the points), %s m/s (packed branch at dp/W = 1; %d "
            "velocities)" % (r["bed"], r["eps0"], fmt(r["U_mf"]), fmt(r["U_mf_weight"]), r["points"]))
    plot(args, rows, log)
    if not args.no_publish:  # the small results to the example's results/<mode>/dp (committed)
        fs.publish(os.path.join(args.out, "dp"), os.path.join(spec.here, "results", os.path.basename(args.out), "dp"),
                   "*.U*", ("run.series.txt", "wall.txt", "DONE"), top_patterns=("*.csv", "*.png"))
