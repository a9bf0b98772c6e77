"""Series runner of the shape-mixing studies (thesis Ch. 5 gas, Ch. 6 liquid): binary beds of spheres
(type 1) and spheroids (type 2, aspect ratio AR) of equal volume and density, 50/50 by volume.
examples/gas-shape-mixing/study.py and examples/liquid-shape-mixing/study.py call main(Spec(...)).

For every aspect ratio AR and initial configuration: pour the bed once (gas-shape-mixing/in.pour-binary);
then for every superficial velocity U and drag model fluidize it (the example's in.fluidize) in chunks
from the latest checkpoint (tools/fluidbed_study.py) until the mixing index is steady or tmax; reduce the
last --window s of each run to one row (runs.csv), and write the reductions and plots:
  mixing_vs_time.png   Lacey index M(t) of every run (Figs. 5-3, 5-6, 6-3, 6-5)
  mixing_vs_u.csv/png  the steady mean of M vs U per AR (Figs. 5-6, 6-6)
  mixing_vs_ar.csv/png the steady M vs AR at the largest U, with the particle-fluid force ratio (Fig. 5-8)
                       and the drag and projected-area ratios spheroids / spheres (Fig. 6-10)
  forces_vs_ar.png     mean vertical drag, pressure-gradient, particle-fluid, contact and wall forces over
                       the weight per species vs AR (Figs. 5-9, 6-9)
  profiles.csv/png     time-averaged sphere fraction vs height (Fig. 6-4)
  sample_scan.csv/png  Lacey index of the poured bed, shuffled and sorted, vs sample size (Fig. 5-1)
  snapshots.png        the last snapshot of each run coloured by species (Figs. 5-5, 6-1, 6-2)
"""
import argparse
import glob
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fluidbed_study as fs  # noqa: E402

repo = fs.repo
POUR = os.path.join(repo, "examples", "gas-shape-mixing", "in.pour-binary")
GASDECK = os.path.join(repo, "examples", "gas-shape-mixing", "in.fluidize")


class Spec:
    """What differs between the two studies."""

    def __init__(self, name, here, pot, ars, us, u_name, u_unit_note, configs, drags, thesis, rate, quick_n,
                 tmax, tmin, window, chunk, every, ci, sample_default, extra_scan=True):
        self.__dict__.update(locals())
        del self.__dict__["self"]


def thesis_sample_size(ar):
    """Sample size of the mixing index, m: thesis Sec. 5.4 (Fig. 5-1) gives 0.0215 m for AR(1,0.25), 0.018 m
    for AR(1,1) and 0.028 m for AR(1,3.5); the other oblate / prolate mixtures take the value of their side
    (an explicit choice: the thesis does not list them, and Ch. 6 refers to Sec. 5.4; check with --scan)."""
    return 0.018 if abs(ar - 1.0) < 1e-9 else (0.0215 if ar < 1 else 0.028)


def drag_parts(spec_drag):
    """'holzer-sommerfeld:exponent=rong2013' -> ('holzer-sommerfeld', 'option exponent rong2013', 'hs-exponent-rong2013')."""
    law, _, opts = spec_drag.partition(":")
    kv = [o.split("=") for o in opts.split(",") if o]
    dragopt = " ".join("option %s %s" % (k, v) for k, v in kv)
    short = {"multi-nonspherical": "mns", "holzer-sommerfeld": "hs"}.get(law, law)
    tag = "-".join([short] + ["%s-%s" % (k, v) for k, v in kv])
    return law, dragopt, tag


def sample_size(args, spec, ar):
    if args.sample:
        return args.sample
    return spec.sample_default(ar)


def packed(args, ar, config):
    return os.path.join(args.out, "packed.%s.AR%s.N%d.restart" % (config, fs.fmt_ar(ar), args.npart))


DEFAULT_RAMP = 0.01  # in.fluidize's default ramp of U, s


def ramp_tag(args):
    """'' for in.fluidize's default ramp, '.ramp<R>' for another: the suffix of the run directories."""
    return "" if abs(args.ramp - DEFAULT_RAMP) < 1e-12 else ".ramp%g" % args.ramp


def run_dir(args, ar, u, drag, config):
    return os.path.join(args.out, "AR%s.U%.3f.%s.%s%s" % (fs.fmt_ar(ar), u, drag_parts(drag)[2], config,
                                                          ramp_tag(args)))


def pour(args, spec, ar, config, log, x1=None):
    """The poured bed of AR (the spheroids' aspect ratio) in configuration config, poured once. x1: the volume
    fraction of spheres (None: the potentials file's 50/50; 1 or 0: a mono-component bed, named
    packed.mono.AR<ar>.N<n>, with AR 1 for the spheres)."""
    kind = "mono" if x1 is not None else config
    f = packed(args, ar, kind)
    tag = "%s.AR%s" % (kind, fs.fmt_ar(ar))
    if os.path.exists(f):
        return f
    log("%s: pouring %d particles (in.pour-binary)" % (tag, args.npart))
    t0 = time.time()
    lg = os.path.join(args.out, "log.pour.%s.N%d" % (tag, args.npart))
    cmd = fs.lmp_cmd(args.lmp, args.np) + [
        "-in", POUR, "-var", "pot", spec.pot, "-var", "AR2", fs.fmt_ar(ar), "-var", "config", config,
        "-var", "npart", str(args.npart), "-var", "potdir", os.path.join(repo, "potentials"),
        "-var", "outdir", args.out, "-var", "dtdem", str(args.dt), "-log", lg]
    if x1 is not None:
        cmd += ["-var", "x1", "%g" % x1, "-var", "name", os.path.basename(f)[:-len(".restart")]]
    fs.run_once(cmd, args.out, "screen.pour.%s" % tag)
    log("%s: poured in %.0f s" % (tag, time.time() - t0))
    return f


def fluidize_cmd(args, spec, start, d, ar, u, drag):
    """make_cmd(checkpoint, tend, logfile) of fluidbed_study.run_resumable: the example's in.fluidize on the
    bed `start` at U = u with drag law `drag`, outputs in d."""
    law, dragopt, _ = drag_parts(drag)

    def make_cmd(ck, tend, logfile):
        return fs.lmp_cmd(args.lmp, args.np) + [
            "-in", os.path.join(spec.here, "in.fluidize"), "-var", "start", ck or start, "-var", "U0", "%.6g" % u,
            "-var", "tend", "%.6g" % tend, "-var", "potdir", os.path.join(repo, "potentials"), "-var", "outdir", d,
            "-var", "label", "run", "-var", "dtdem", str(args.dt), "-var", "every", str(args.every),
            "-var", "drag", law, "-var", "dragopt", dragopt, "-var", "sample", "%.6g" % sample_size(args, spec, ar),
            "-var", "ndump", str(args.ndump), "-var", "ncheck", str(args.ncheck), "-var", "nprof", str(args.nprof),
            "-var", "gasdeck", GASDECK, "-var", "ramp", "%.6g" % args.ramp, "-log", logfile]
    return make_cmd


def fluidize(args, spec, ar, u, drag, config, log):
    d = run_dir(args, ar, u, drag, config)
    if os.path.exists(os.path.join(d, "DONE")):
        return "done"
    start = pour(args, spec, ar, config, log)
    make_cmd = fluidize_cmd(args, spec, start, d, ar, u, drag)

    def is_steady(s):
        return fs.steady_by(s, "M", args.tmin, args.window, args.steady)

    return fs.run_resumable(d, make_cmd, is_steady, args.tmax, args.tmin, args.chunk, log,
                            os.path.basename(d), budget=args.budget)


def runs(args):
    if getattr(args, "runlist", None):
        return args.runlist
    return [(ar, u, drag, config) for ar in args.ars for config in args.configs for drag in args.drags for u in args.us]


FORCES = ["drag", "pg", "pf", "pp", "pw", "sum"]
LID_DPW = 1.3  # dp/W above this over the last window: the bed is pinned against the lid (a bed carries ~1)


def reduce_run(args, spec, key):
    ar, u, drag, config = key
    d = run_dir(args, ar, u, drag, config)
    s = fs.Series(os.path.join(d, "run.series.txt"))
    if not s:
        return None
    bad = fs.done_mismatch(d, t_series=s.t_end)
    if bad:
        print("[%s] %s: %s" % (spec.name, os.path.basename(d), bad), flush=True)
        return None
    t = s.t_end
    w = s.window(t - args.window, t)
    if len(w) < 3:
        return None
    m = lambda name: fs.mean(s.col(name, w))  # noqa: E731
    wall, simt = fs.wall_accounting(d)
    r = dict(AR=ar, U=u, drag=drag_parts(drag)[2], config=config, npart=args.npart, t_end=t, window=args.window,
             steady=int(os.path.exists(os.path.join(d, "DONE")) and "True" in open(os.path.join(d, "DONE")).read()),
             M=m("M"), M_sd=fs.sd(s.col("M", w)), M_start=s.col("M")[0], sample=sample_size(args, spec, ar),
             dpW=m("dpavg") / w[-1][s.names.index("Wb")], z1=m("z1"), z2=m("z2"), theta2=m("theta2"),
             eps_bed=m("eps_bed"))
    r["t_mix"] = mixing_time(s["t"], s["M"], r["M"], args.mix_band, args.mix_average)
    for k in FORCES:
        r[k + "1"], r[k + "2"] = m(k + "1"), m(k + "2")
    r["pf_ratio"] = r["pf2"] / r["pf1"] if r["pf1"] else float("nan")
    r["drag_ratio"] = r["drag2"] / r["drag1"] if r["drag1"] else float("nan")
    r["area_ratio"] = m("A2") / m("A1") if m("A1") else float("nan")
    # a plug of particles pressed against the lid by the gas (seen with the full AR(1,0.25) bed after an
    # impulsive start): the pressure drop is then several bed weights and M is not that of a fluidized bed
    r["lid_pinned"] = int(r["dpW"] > LID_DPW)
    r["wall_per_sim_s"] = wall / simt if simt > 0 else float("nan")
    lw, lc, ps = fs.log_cost(glob.glob(os.path.join(d, "log.*")))
    r["particle_steps_per_wall_s"] = ps / lw if lw > 0 else float("nan")
    r["particle_steps_per_cpu_s"] = ps / lc if lc > 0 else float("nan")
    r["cpu_per_sim_s"] = lc / simt if simt > 0 else float("nan")
    return r


def mixing_time(t, m, m_final, band, average):
    """Time to reach the steady mixed state (thesis Figs. 5-6b/d/f, whose text does not define it): the
    first time from which the trailing mean of M over `average` s stays within `band` of m_final (the
    steady M, the mean of the last window) up to the end of the series. None for an empty series. A bed
    that never leaves its start (M ~ M_start ~ m_final) gets a time near 0: read it with M."""
    if not t:
        return None
    run = []
    j, acc = 0, 0.0
    for i in range(len(t)):  # trailing mean over (t_i - average, t_i]
        acc += m[i]
        while t[j] <= t[i] - average:
            acc -= m[j]
            j += 1
        run.append(acc / (i - j + 1))
    t_mix = t[-1]
    for i in range(len(t) - 1, -1, -1):
        if abs(run[i] - m_final) > band:
            break
        t_mix = t[i]
    return t_mix


RESULT_FMT = "RESULT AR %g U %g drag %s config %s M %.4f M_start %.4f dpW %.4f z1 %.5f z2 %.5f pf1 %.4f pf2 %.4f ratio %.4f"


def result_line(r):
    return RESULT_FMT % (r["AR"], r["U"], r["drag"], r["config"], r["M"], r["M_start"], r["dpW"], r["z1"], r["z2"],
                         r["pf1"], r["pf2"], r["pf_ratio"])


def profile_of(args, key):
    """Time-averaged sphere fraction and solids fraction per height bin over the last window: [(z, x1, phi)]."""
    d = run_dir(args, *key)
    s = fs.Series(os.path.join(d, "run.series.txt"))
    merged = {}
    for f in glob.glob(os.path.join(d, "run.profile.*.txt")):   # one file per resumed chunk; dedupe by step
        merged.update(dict(fs.read_profile_blocks(f)))
    blocks = sorted(merged.items())
    if not s or not blocks:
        return []
    t = s.t_end
    dt = args.dt
    use = [b for b in blocks if b[0] * dt > t - args.window - 1e-9] or blocks[-1:]
    acc = {}
    for _, rows in use:
        for r in rows:   # chunk coord count v_is1 density/number
            a = acc.setdefault(r[1], [0.0, 0.0, 0.0, 0])
            a[0] += r[3] * r[2]
            a[1] += r[2]
            a[2] += r[4]
            a[3] += 1
    vp = math.pi / 6 * args.dv ** 3
    return [(z, a[0] / a[1], a[2] / a[3] * vp) for z, a in sorted(acc.items()) if a[1] > 0]


def fix_dump_header(src, dst):
    """The deck's dumps name the axes c_q[1..3]; tools/mixing_sample_scan.py reads shapex shapey shapez."""
    with open(src) as f, open(dst, "w") as g:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                line = line.replace("c_q[1]", "shapex").replace("c_q[2]", "shapey").replace("c_q[3]", "shapez")
            g.write(line)


def sample_scan(args, spec, log):
    """Fig. 5-1: M of the bed at the start of fluidization (the poured packing), of its labels shuffled (well
    mixed) and sorted by height (fully segregated), against the sample size; one scan per AR."""
    rows = []
    sizes = ",".join("%.4g" % (k * 0.5e-3) for k in range(16, 81, 4))   # 8 .. 40 mm
    for ar in args.ars:
        dumps = []
        for key in runs(args):
            if key[0] == ar:
                dumps += sorted(glob.glob(os.path.join(run_dir(args, *key), "run.dump.*")),
                                key=lambda p: int(p.rsplit(".", 1)[1]))
        if not dumps:
            continue
        tmp = os.path.join(args.out, ".scan.dump")
        fix_dump_header(dumps[0], tmp)
        p = subprocess.run([sys.executable, os.path.join(repo, "tools", "mixing_sample_scan.py"), tmp, "--sizes",
                            sizes, "--out", os.path.join(args.out, "sample_scan.AR%s.png" % fs.fmt_ar(ar))],
                           capture_output=True, text=True)
        os.remove(tmp)
        if p.returncode != 0:
            log("sample scan AR %s failed: %s" % (fs.fmt_ar(ar), p.stderr.strip()[-300:]))
            continue
        for line in p.stdout.splitlines():
            v = line.split()
            try:
                vals = [float(x) for x in v[:5]]
            except ValueError:
                continue
            if len(vals) == 5:
                rows.append(dict(AR=ar, size=vals[0], M_bed=vals[1], M_shuffled=vals[2], M_shuffled_sd=vals[3],
                                 M_sorted=vals[4]))
    fs.write_csv(os.path.join(args.out, "sample_scan.csv"), rows)
    return rows


def analyse(args, spec, log):
    rows = [r for r in (reduce_run(args, spec, k) for k in runs(args)) if r]
    if not rows:
        log("nothing to analyse in %s" % args.out)
        return []
    fs.write_csv(os.path.join(args.out, "runs.csv"), rows)
    for r in rows:
        log(result_line(r))
        log("  t_mix %s s (M within %g of %.3f from then on; %s)" % (
            "-" if r["t_mix"] is None else "%.2f" % r["t_mix"], args.mix_band, r["M"],
            "steady" if r["steady"] else "not steady by tmax"))
        if r["lid_pinned"]:
            log("WARNING AR %g U %g %s: dp/W %.2f over the last window: the bed is pressed against the lid (a "
                "plug lifted by the gas), its M is not that of a fluidized bed; try --ramp" % (
                    r["AR"], r["U"], r["drag"], r["dpW"]))
    # M vs U per AR (and drag, config); M and the force ratios vs AR at the largest U
    vs_u = [dict(AR=r["AR"], U=r["U"], drag=r["drag"], config=r["config"], M=r["M"], M_sd=r["M_sd"],
                 t_mix=r["t_mix"], steady=r["steady"]) for r in rows]
    fs.write_csv(os.path.join(args.out, "mixing_vs_u.csv"), vs_u)
    umax = max(r["U"] for r in rows)
    vs_ar = [dict(AR=r["AR"], U=r["U"], drag=r["drag"], config=r["config"], M=r["M"], pf_ratio=r["pf_ratio"],
                  drag_ratio=r["drag_ratio"], area_ratio=r["area_ratio"], thesis_M=spec.thesis.get("M", {}).get(r["AR"]))
             for r in rows if r["U"] == umax]
    fs.write_csv(os.path.join(args.out, "mixing_vs_ar.csv"), sorted(vs_ar, key=lambda r: r["AR"]))
    prof = []
    for k in runs(args):
        for z, x1, phi in profile_of(args, k):
            prof.append(dict(AR=k[0], U=k[1], drag=drag_parts(k[2])[2], config=k[3], z=z, sphere_fraction=x1,
                             solids_fraction=phi))
    fs.write_csv(os.path.join(args.out, "profiles.csv"), prof)
    if args.scan:
        sample_scan(args, spec, log)
    if args.ci:
        lines = [result_line(r) for r in rows]
        logs = sorted(glob.glob(os.path.join(args.out, "log.pour.*")))
        for k in runs(args):
            logs += sorted(glob.glob(os.path.join(run_dir(args, *k), "log.*")))
        name = "log.%s.%s-ci.g++.%d" % (time.strftime("%d%b%y"), spec.name, args.np)
        fs.write_ci_log(os.path.join(args.out, name), "# examples/%s/study.py --ci --np %d (%s)" % (
            spec.name, args.np, time.strftime("%Y-%m-%d")), lines, logs, args.out)
    plots(args, spec, rows, prof, log)
    if not args.ci and not args.no_publish:
        # the CSVs and plots of results/ summarize every run of the mode: a call for a subset (e.g. one AR
        # with another drag law) publishes its runs' series but leaves the summaries alone
        # (runs with another --ramp are a side study: their calls never replace the summaries)
        covered = set(os.path.basename(run_dir(args, *k)) for k in runs(args))
        present = set(os.path.basename(d) for d in glob.glob(os.path.join(args.out, "AR*.U*")) if os.path.isdir(d)
                      and ".ramp" not in os.path.basename(d))
        others = sorted(present - covered)
        if ramp_tag(args):
            others = others or ["the runs of the default ramp"]
        if others:
            log("results/: the summaries (CSV, plots) are not updated: this call covers %d of the %d runs in %s "
                "(not %s%s); --analyse with --ar/--u/--drag listing them all updates them" % (
                    len(present & covered), len(present), args.out, ", ".join(others[:3]),
                    " ..." if len(others) > 3 else ""))
        fs.publish(args.out, os.path.join(spec.here, "results", os.path.basename(args.out)), "AR*.U*",
                   ("run.series.txt", "wall.txt", "DONE"), extra_glob="run.profile.*.txt",
                   top_patterns=("log.pour*",) if others else ("*.csv", "*.png", "log.pour*"))
    return rows


def plots(args, spec, rows, prof, log):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        log("matplotlib missing: no plots")
        return
    # M(t) per AR
    ars = sorted(set(r["AR"] for r in rows))
    fig, ax = plt.subplots(1, len(ars), figsize=(4.2 * len(ars), 3.6), squeeze=False)
    for i, ar in enumerate(ars):
        a = ax[0][i]
        for k in runs(args):
            if k[0] != ar:
                continue
            s = fs.Series(os.path.join(run_dir(args, *k), "run.series.txt"))
            if s:
                a.plot(s["t"], s["M"], lw=0.9, label="%s %.3g %s %s" % (spec.u_name, k[1], drag_parts(k[2])[2], k[3]))
        a.set_title("AR(1, %s)" % fs.fmt_ar(ar))
        a.set_xlabel("t (s)")
        a.set_ylabel("Lacey mixing index M")
        a.set_ylim(0, 1.2)
        a.grid(alpha=0.3)
        a.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "mixing_vs_time.png"), dpi=110)
    plt.close(fig)
    # M vs U, M and ratios vs AR, forces vs AR
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    groups = sorted(set((r["drag"], r["config"]) for r in rows))
    for g in groups:
        for ar in ars:
            rs = sorted([r for r in rows if r["AR"] == ar and (r["drag"], r["config"]) == g], key=lambda r: r["U"])
            if len(rs) > 0:
                ax[0].errorbar([r["U"] for r in rs], [r["M"] for r in rs], [r["M_sd"] for r in rs], marker="o",
                               capsize=2, label="AR %s %s %s" % (fs.fmt_ar(ar), g[0], g[1]))
        umax = max(r["U"] for r in rows)
        rs = sorted([r for r in rows if r["U"] == umax and (r["drag"], r["config"]) == g], key=lambda r: r["AR"])
        if rs:
            x = [r["AR"] for r in rs]
            ax[1].plot(x, [r["M"] for r in rs], "o-", label="M %s %s" % g)
            ax[1].plot(x, [r["pf_ratio"] for r in rs], "s--", label="pf ratio %s %s" % g)
            ax[1].plot(x, [r["drag_ratio"] for r in rs], "^:", label="drag ratio %s %s" % g)
            ax[1].plot(x, [r["area_ratio"] for r in rs], "v:", label="area ratio %s %s" % g)
            for k, mk in zip(FORCES[:5], "osd^v"):
                ax[2].plot(x, [r[k + "2"] for r in rs], mk + "-", label="%s spheroids" % k)
                ax[2].plot(x, [r[k + "1"] for r in rs], mk + "--", mfc="none", label="%s spheres" % k)
    ax[0].set_xlabel("%s (m/s)" % spec.u_name)
    ax[0].set_ylabel("steady M (Figs. 5-6, 6-6)")
    ax[1].set_xlabel("AR of the spheroids")
    ax[1].set_title("at %s = %.3g m/s (Figs. 5-8, 6-10)" % (spec.u_name, max(r["U"] for r in rows)), fontsize=9)
    ax[2].set_xlabel("AR of the spheroids")
    ax[2].set_ylabel("mean vertical force / weight (Fig. 5-9)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=6)
    for a in ax[1:]:
        a.set_xscale("log")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "mixing_vs_u_ar.png"), dpi=110)
    plt.close(fig)
    # Fig. 5-6 / 6-6: steady M and the time to reach it vs U per mixture (open markers: not steady by tmax)
    fig, ax = plt.subplots(1, 2, figsize=(9.5, 3.8))
    for g in groups:
        for ar in ars:
            rs = sorted([r for r in rows if r["AR"] == ar and (r["drag"], r["config"]) == g and r["t_mix"] is not None],
                        key=lambda r: r["U"])
            if len(rs) < 2:
                continue
            lab = "AR(1,%s) %s %s" % (fs.fmt_ar(ar), g[0], g[1])
            for a, key in ((ax[0], "M"), (ax[1], "t_mix")):
                line, = a.plot([r["U"] for r in rs], [r[key] for r in rs], "-", lw=0.8, label=lab)
                for r in rs:
                    a.plot(r["U"], r[key], "o", color=line.get_color(), mfc=line.get_color() if r["steady"] else "none")
    ax[0].set_ylabel("steady M")
    ax[1].set_ylabel("t_mix (s): M within %.3g of its steady value" % args.mix_band)
    for a in ax:
        a.set_xlabel("%s (m/s)" % spec.u_name)
        a.grid(alpha=0.3)
        a.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "mixing_time_vs_u.png"), dpi=110)
    plt.close(fig)
    if prof:
        fig, ax = plt.subplots(figsize=(5, 4.5))
        keys = sorted(set((p["AR"], p["U"], p["drag"], p["config"]) for p in prof))
        for k in keys:
            ps = [p for p in prof if (p["AR"], p["U"], p["drag"], p["config"]) == k and p["solids_fraction"] > 0.02]
            ax.plot([p["sphere_fraction"] for p in ps], [p["z"] for p in ps], label="AR %s %.3g %s %s" % (
                fs.fmt_ar(k[0]), k[1], k[2], k[3]))
        ax.set_xlabel("sphere volume fraction among the solids")
        ax.set_ylabel("height (m) (Fig. 6-4)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "profiles.png"), dpi=110)
        plt.close(fig)
    snapshots(args, plt)


def snapshots(args, plt):
    sys.path.insert(0, os.path.join(repo, "tests", "lib"))
    from fluidbed_testlib import read_dump
    ks = [k for k in runs(args) if glob.glob(os.path.join(run_dir(args, *k), "run.dump.*"))]
    if not ks:
        return
    fig, ax = plt.subplots(1, len(ks), figsize=(2.2 * len(ks), 6), squeeze=False)
    for i, k in enumerate(ks):
        last = max(glob.glob(os.path.join(run_dir(args, *k), "run.dump.*")), key=lambda p: int(p.rsplit(".", 1)[1]))
        snap = read_dump(last)[-1]
        at = list(snap["atoms"].values())
        for typ, col in ((1, "tab:green"), (2, "tab:pink")):
            ax[0][i].scatter([a["x"] for a in at if a["type"] == typ], [a["z"] for a in at if a["type"] == typ],
                             s=2, c=col)
        ax[0][i].set_aspect("equal")
        ax[0][i].set_xlim(0, snap["box"][0][1])
        ax[0][i].set_ylim(0, max(a["z"] for a in at) * 1.05)
        ax[0][i].set_title("AR %s\n%.3g %s\nt %.2f" % (fs.fmt_ar(k[0]), k[1], drag_parts(k[2])[2],
                                                     snap["timestep"] * args.dt), fontsize=7)
        ax[0][i].tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "snapshots.png"), dpi=110)
    plt.close(fig)


def estimate(args, spec, log):
    total = 0.0
    for k in runs(args):
        total += args.npart / args.dt / spec.rate(k[0]) * args.tmax
    log("%d runs, N = %d, at most %.1f core-hours of CPU time (tmax %.1f s each; steady runs stop earlier; "
        "rates measured in CPU time on the shared 2-core VM, README \"Cost\")" % (
            len(runs(args)), args.npart, total / 3600, args.tmax))


def main(spec):
    ap = argparse.ArgumentParser(description=spec.doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ar", default=",".join("%g" % a for a in spec.ars), help="aspect ratios of the spheroids")
    ap.add_argument("--u", default=",".join("%g" % u for u in spec.us), help="superficial velocities, m/s")
    ap.add_argument("--drag", default=",".join(spec.drags),
                    help="drag laws, law[:key=value,...] (options of the law), e.g. holzer-sommerfeld")
    ap.add_argument("--config", default=",".join(spec.configs), help="initial beds: segregated, mixed")
    ap.add_argument("--full", action="store_true", help="the thesis' 6000 particles (default: the quick mode)")
    ap.add_argument("--npart", type=int, default=None)
    ap.add_argument("--out", default=None)
    ap.add_argument("--dt", type=float, default=1.0e-5)
    ap.add_argument("--ramp", type=float, default=DEFAULT_RAMP,
                    help="U rises linearly from 0 over this time, s (default %g: an impulsive start; runs with "
                         "another ramp get their own directories, AR...ramp<R>)" % DEFAULT_RAMP)
    ap.add_argument("--every", type=int, default=spec.every)
    ap.add_argument("--sample", type=float, default=None, help="sample size of the mixing index, m (default per AR)")
    ap.add_argument("--tmin", type=float, default=spec.tmin)
    ap.add_argument("--tmax", type=float, default=spec.tmax)
    ap.add_argument("--chunk", type=float, default=spec.chunk)
    ap.add_argument("--window", type=float, default=spec.window)
    ap.add_argument("--steady", type=float, default=0.03, help="steady when M of the last two windows differs by less")
    ap.add_argument("--mix-band", type=float, default=0.05,
                    help="t_mix (Fig. 5-6b/d/f): M's trailing mean stays within this of the steady M from t_mix on")
    ap.add_argument("--mix-average", type=float, default=0.5, help="t_mix: the trailing mean's length, s")
    ap.add_argument("--ndump", type=int, default=50000)
    ap.add_argument("--ncheck", type=int, default=20000)
    ap.add_argument("--nprof", type=int, default=30000)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--budget", type=float, default=0, help="start no chunk after this many wall seconds of the study "
                    "(0: no limit)")
    ap.add_argument("--lmp", default=None)
    ap.add_argument("--scan", action="store_true", help="sample-size scan of the poured beds (Fig. 5-1)")
    ap.add_argument("--analyse", action="store_true")
    ap.add_argument("--no-publish", action="store_true", help="do not copy CSV/plots/series to results/")
    ap.add_argument("--estimate", action="store_true")
    ap.add_argument("--ci", action="store_true")
    ap.add_argument("--save-carry", action="store_true", help="write the unfinished runs' newest checkpoints, the "
                    "finished runs' series, logs and last dumps and the poured beds to carry/<mode>/ (committed) and "
                    "stop: the next study.py on another machine restores them and continues")
    ap.add_argument("--no-carry", action="store_true", help="do not restore carry/<mode>/ into the output directory")
    args = ap.parse_args()
    log = fs.make_logger(spec.name)
    if args.ci:
        for k, v in spec.ci.items():
            setattr(args, k, v)
        args.scan = True
    else:
        args.ars = [float(a) for a in args.ar.split(",")]
        args.us = [float(u) for u in args.u.split(",")]
        args.drags = args.drag.split(",")
        args.configs = args.config.split(",")
    args.npart = args.npart or (6000 if args.full else spec.quick_n)
    args.dv = 7.0e-3
    args.out = os.path.abspath(args.out or os.path.join(spec.here, "output", "full" if args.npart == 6000 else
                                                        "N%d" % args.npart))
    os.makedirs(args.out, exist_ok=True)
    carry = os.path.join(spec.here, "carry", os.path.basename(args.out))
    if not args.no_carry and not args.ci:  # a new machine: what the last one carried (fluidbed_study.carry_*)
        fs.carry_restore(carry, args.out, log)
    if args.save_carry:
        files = fs.carry_save(args.out, carry, run_files=("run.series.txt", "wall.txt", "run.profile.*.txt", "log.*"))
        files += fs.carry_save_finished(args.out, carry)
        log("carried %d files to %s (%.1f MB)" % (len(files), carry, sum(os.path.getsize(f) for f in files) / 1e6))
        return
    if args.estimate:
        estimate(args, spec, log)
        return
    if not args.analyse:
        t0 = time.time()
        for k in runs(args):
            if fluidize(args, spec, *k, log) == "budget":
                analyse(args, spec, log)
                return
        log("all runs done in %.0f s" % (time.time() - t0))
    analyse(args, spec, log)
