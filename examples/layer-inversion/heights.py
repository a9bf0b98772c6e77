#!/usr/bin/env python3
"""Layer-inversion study, mean-height measure (thesis Figs. 3-1 insets, 3-2a/b; Jean & Fan 1986 mixture I).

For every drag law and inlet velocity U0: create the well-mixed, expanded bed of the force-ratio
measure (study.py, in.force-ratio: the solids fraction of `fluidbed-tool inversion --force-ratio`'s
homogeneous bed at U0), fluidize it for seconds and record every ~1 ms the segregation metrics of
compute fluidbed/segregation: the species mean heights H_S, H_L, the bed height and the Jean & Fan
layer heights (bottom layer h_BN, its species). A run stops when the normalized height difference
D = (H_L - H_S) / H_max has reached a plateau: the means of the last two windows of --window s differ by
less than --tol (and t >= --tmin), or at --tend. H_max is the "maximum bed height" of thesis Fig. 3-2a,
the time-averaged height of the highest particle centre (--normalize bed: the bed height of the 0.99
solids-volume quantile instead). D > 0: the large particles on top (below U_inv); D < 0: inverted.

The inversion velocity is where D crosses 0 against U0 (linear interpolation), once with the means of the
last window and once with those of the window before; the estimate is their mean, the uncertainty half
their difference. The normalized bottom-layer height h_BN/h_T (Fig. 3-2b) and the bottom species are
reported per U0: at the inversion the bottom layer changes species.

Resumable: a run writes restart files every ~0.05 s (the two latest are kept); a rerun skips finished runs
and continues the others from their last restart (a run without a plateau by --tend continues when --tend is
raised); --save-carry copies what a later machine needs to
continue (the latest restart, compressed, and the output so far) to carry/heights, and a run whose
output is missing is restored from there. Writes <out>/heights_summary.csv (one row per law and U0, for every run in
the output whatever the call's --laws and --u0),
heights_windows.csv, heights_inversion.csv and the plots heights_vs_time.png (Fig. 3-1 insets),
heights_vs_u0.png (Fig. 3-2a/b) and snapshots.png (Fig. 3-1, from the last dump of each run).

  examples/layer-inversion/heights.py --u0 0.006,0.015              # two velocities, rong2014
  examples/layer-inversion/heights.py --estimate                    # runs and estimated wall time
  examples/layer-inversion/heights.py --analyse                     # CSV + plots from what has run

With the default --out the CSVs, plots and the runs' text output are also copied to results/heights-quick
(committed; --no-publish: not).
"""
import argparse
import csv
import glob
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import study as li  # the force-ratio study's bed, runs and fluidbed-tool helpers
import fluidbed_study as fs  # noqa: E402  (tools/: publish; study.py put tools/ on the path)

here, repo = li.here, li.repo
U0_DEFAULT = [0.0034, 0.006, 0.010, 0.015, 0.017]
# measured: the quick bed (100 large + 7096 small) ran at 5.9e6 particle-steps/s on a core of the
# 2-core VM (274 wall s per simulated second); a loaded machine is slower
RATE = 3.0e6


# columns of the heights file (in.force-ratio, heights 1; compute fluidbed/segregation's vector)
COLS = {"H": "c_seg[1]", "hBN": "c_seg[2]", "hTP": "c_seg[3]", "bottom": "c_seg[4]", "zS": "c_seg[5]",
        "zL": "c_seg[6]", "entS": "c_seg[11]", "entL": "c_seg[12]", "zmax": "c_zmax"}


def heights_series(d):
    out = []
    for r in li.read_rows(d, "heights"):
        row = {"t": r["v_t"]}
        row.update({k: r[c] for k, c in COLS.items()})
        out.append(row)
    return out


def window_means(series, window):
    """Means over consecutive windows of `window` s from t = 0 (complete windows only)."""
    if not series:
        return []
    nwin = int(series[-1]["t"] / window + 1e-9)
    out = []
    for k in range(nwin):
        part = [r for r in series if k * window < r["t"] <= (k + 1) * window + 1e-12]
        if not part:
            continue
        m = {key: sum(r[key] for r in part) / len(part) for key in part[0] if key != "bottom"}
        # the bottom layer's species: the one it is most of the time (0: no bottom layer)
        counts = {}
        for r in part:
            b = int(round(r["bottom"])) if r["hBN"] > 0 else 0
            counts[b] = counts.get(b, 0) + 1
        m["bottom"] = max(counts, key=counts.get)
        m["bottom_share"] = counts[m["bottom"]] / len(part)
        m["t0"], m["t1"] = k * window, (k + 1) * window
        out.append(m)
    return out


def normalized(m, norm):
    h = m["zmax"] if norm == "zmax" else m["H"]
    return m["zS"] / h, m["zL"] / h, (m["zL"] - m["zS"]) / h, m["hBN"] / m["H"] if m["H"] > 0 else 0.0


def steady(wins, tmin, tol, norm):
    """True when the last two windows' D, H_S/H_max and H_L/H_max differ by less than tol, after tmin."""
    if len(wins) < 2 or wins[-1]["t1"] < tmin - 1e-9:
        return False
    a, b = normalized(wins[-2], norm), normalized(wins[-1], norm)
    return all(abs(x - y) < tol for x, y in zip(a[:3], b[:3]))


def prune_restarts(d, keep=2):
    rs = sorted((int(p.rsplit(".", 1)[1]), p) for p in glob.glob(os.path.join(d, "restart.*"))
                if p.rsplit(".", 1)[1].isdigit())
    for _, p in rs[:-keep]:
        os.remove(p)


def size_tag(nlarge):
    """'' for the quick bed (100 large particles), '-N<nlarge>' for another size: the suffix of the default
    output, carry and results directories (the run directories themselves do not name the size)."""
    return "" if nlarge == 100 else "-N%d" % nlarge


def law_dir(law):
    """The directory of a drag law's runs under an output, carry or results directory."""
    return os.path.basename(os.path.dirname(li.run_dir("", law, 0.0)))


def runs_on_disk(out):
    """(law, U0) of every run in out that has output: the analysis and the carry cover all of them, not
    only the laws and velocities of this call. The law is read from the LAW file of its directory (written
    when a run starts; a law with options has a directory name it cannot be read back from), else it is
    the directory's name."""
    found = []
    for d in sorted(glob.glob(os.path.join(out, "*", "U*cm"))):
        m = re.match(r"U(\d+\.\d+)cm$", os.path.basename(d))
        if not m or not glob.glob(os.path.join(d, "heights.*.txt")):
            continue
        lawfile = os.path.join(os.path.dirname(d), "LAW")
        law = open(lawfile).read().strip() if os.path.exists(lawfile) else os.path.basename(os.path.dirname(d))
        found.append((law, round(float(m.group(1)) / 100.0, 6)))
    return found


# the text output of a run (fix ave/time files, one per continuation)
RUN_TEXT = ("heights.*.txt", "profile.*.txt", "series.*.txt")


def save_carry(out, carry, laws):
    """out's runs to carry (tools/fluidbed_study.py's carry): of an unfinished run its latest restart (gzip)
    and its text output, of a finished one its text output, DONE and last dump. Returns the files written."""
    files = []
    for law in laws:
        o, c = os.path.join(out, law_dir(law)), os.path.join(carry, law_dir(law))
        files += fs.carry_save(o, c, run_glob="U*cm", run_files=RUN_TEXT, checkpoint=li.latest_restart)
        files += fs.carry_save_finished(o, c, run_glob="U*cm", files=("DONE",), globs=RUN_TEXT,
                                        last_dump="dump.force-ratio.*")
        if os.path.exists(os.path.join(o, "LAW")) and os.path.isdir(c):  # the law's name (runs_on_disk)
            shutil.copy2(os.path.join(o, "LAW"), c)
            files.append(os.path.join(c, "LAW"))
    return files


def read_dump(path):
    """x, z, type of the last frame of a LAMMPS text dump (id type x y z radius ...)."""
    frames, cur, cols, mode = [], None, None, None
    for line in open(path):
        if line.startswith("ITEM: ATOMS"):
            cols, mode, cur = line.split()[2:], "atoms", []
            frames.append(cur)
        elif line.startswith("ITEM:"):
            mode = None
        elif mode == "atoms":
            cur.append(dict(zip(cols, map(float, line.split()))))
    return frames[-1] if frames else []


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--laws", default="rong2014", help="drag laws (study.py's --laws form)")
    p.add_argument("--u0", default=",".join("%g" % u for u in U0_DEFAULT), help="inlet velocities, m/s")
    p.add_argument("--nlarge", type=int, default=100, help="large particles (100: the quick bed, ~5 mm at rest; "
                   "300: the force-ratio study's)")
    p.add_argument("--tend", type=float, default=4.0, help="longest run, simulated s")
    p.add_argument("--tmin", type=float, default=1.0, help="no plateau before this time, s")
    p.add_argument("--window", type=float, default=0.25, help="averaging window, s")
    p.add_argument("--tol", type=float, default=0.01, help="plateau: change of D, H_S/H_max, H_L/H_max")
    p.add_argument("--normalize", choices=("zmax", "bed"), default="zmax",
                   help="H_max: the highest particle centre (thesis Fig. 3-2a) or the bed height of the 0.99 quantile")
    p.add_argument("--dt", type=float, default=4.455e-6)
    p.add_argument("--every", type=int, default=11)
    p.add_argument("--dump-every", type=float, default=0.5, help="dump interval, s (snapshots)")
    p.add_argument("--restart-every", type=float, default=0.05, help="restart interval, s (the two latest are kept)")
    p.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    p.add_argument("--jobs", type=int, default=2, help="runs at the same time")
    p.add_argument("--out", default=None, help="output directory (default output/heights, carried in carry/heights "
                   "and published to results/heights-quick; output/heights-N<nlarge> etc. for another --nlarge; an "
                   "explicit --out has no carry and is not published)")
    p.add_argument("--no-publish", action="store_true", help="do not copy the CSVs, plots and run series to results/")
    p.add_argument("--estimate", action="store_true")
    p.add_argument("--analyse", action="store_true")
    p.add_argument("--save-carry", action="store_true", help="copy the runs' state to carry/heights and stop")
    a = p.parse_args()
    # the default output of this bed size has a carry (a later machine continues its runs) and is published;
    # an explicit --out (tests, side studies) has neither
    publish_to, carry = None, None
    if a.out is None:
        tag = size_tag(a.nlarge)
        a.out = os.path.join(here, "output", "heights" + tag)
        carry = os.path.join(here, "carry", "heights" + tag)
        if not a.no_publish:
            publish_to = os.path.join(here, "results", "heights-quick" if not tag else "heights" + tag)

    def log(msg):
        print("[heights] " + msg)
        sys.stdout.flush()

    laws = [x for x in a.laws.split(",") if x]
    u0s = [float(x) for x in a.u0.split(",")]
    lmp, tool, mpirun = li.executables("heights.py")
    os.makedirs(a.out, exist_ok=True)
    nthermo, nsteps = li.output_steps(a.dt, a.every, a.tend)
    nrestart = nthermo * max(1, int(round(a.restart_every / (a.dt * nthermo))))
    ndump = nthermo * max(1, int(round(a.dump_every / (a.dt * nthermo))))
    nL, nS, Vs = li.counts(a.nlarge)

    def make_runs(pairs):
        """run records of (law, U0) pairs, with the homogeneous bed of the tool per law (model)"""
        out = []
        for law in dict.fromkeys(law for law, _ in pairs):
            us = [u for lw, u in pairs if lw == law]
            rows, res = li.tool_forces(tool, law, us)
            model[law] = (rows, res)
            for u in us:
                eps = float(rows[u]["eps"])
                out.append(dict(law=law, U0=u, phi0=min(li.PHI_MAX, 1.0 - eps), eps_tool=eps,
                                dir=li.run_dir(a.out, law, u)))
        return out

    model = {}
    runs = make_runs([(law, u) for law in laws for u in u0s])
    if carry:
        fs.carry_restore(carry, a.out, log)
    # the other runs of this output (other laws or velocities): analysed, published and carried with these
    mine = set((r["law"], round(r["U0"], 6)) for r in runs)
    others = make_runs([k for k in runs_on_disk(a.out) if k not in mine])
    if a.save_carry:
        if not carry:
            sys.exit("heights.py: --save-carry is for the default output directory (no --out)")
        log("carried %d files to %s" % (len(save_carry(a.out, carry, laws_of(runs + others))),
                                        os.path.relpath(carry, repo)))
        return 0

    def finished(r):
        """DONE with a plateau, or without one at this --tend (a longer --tend continues such a run)."""
        path = os.path.join(r["dir"], "DONE")
        if not os.path.exists(path):
            return False
        words = open(path).read().split()
        return words[1] == "True" or float(words[3]) >= nsteps * a.dt - 0.5 * nthermo * a.dt
    todo = [r for r in runs if not finished(r)]
    cost = (nL + nS) * nsteps / RATE
    log("Jean & Fan mixture I: %d large + %d small particles, %d runs of up to %.2f s (%d steps of %.3g s), "
        "plateau: windows of %.2f s, tol %.3g, after %.2f s" % (nL, nS, len(runs), nsteps * a.dt, nsteps, a.dt,
                                                                 a.window, a.tol, a.tmin))
    log("%d to run, %d jobs: at most %.1f h of wall time (%.2g particle-steps/s/core)" % (
        len(todo), a.jobs, cost * math.ceil(len(todo) / max(1, a.jobs)) / 3600, RATE))
    if a.estimate:
        return 0

    if not a.analyse:
        pending, active, t0 = list(todo), [], time.time()
        while pending or active:
            while pending and len(active) < a.jobs:
                r = pending.pop(0)
                os.makedirs(r["dir"], exist_ok=True)
                with open(os.path.join(os.path.dirname(r["dir"]), "LAW"), "w") as f:
                    f.write(r["law"] + "\n")
                if os.path.exists(os.path.join(r["dir"], "DONE")):  # no plateau by an earlier --tend: continue
                    os.remove(os.path.join(r["dir"], "DONE"))
                v = dict(U0=r["U0"], law=li.deck_law(r["law"]), phi0="%.5f" % r["phi0"], nlarge=a.nlarge, dt=a.dt,
                         every=a.every, nsteps=nsteps, nthermo=nthermo, nrestart=nrestart, nprof=nrestart,
                         ndump=ndump, heights=1, outdir=r["dir"], potdir=os.path.join(repo, "potentials"),
                         # the profile of compute fluidbed/segregation: 1 mm slabs over 3 times the quick bed's
                         # tallest expansion (H_max 32 mm at 1.7 cm/s for 100 large particles), scaled with the bed
                         segtop="%.6g" % (0.03 * max(1.0, a.nlarge / 100.0)),
                         segbins=int(round(30 * max(1.0, a.nlarge / 100.0))))
                cmd, rs = li.deck_command(mpirun, a.np, lmp, r["dir"], v)
                log("start %s U0 %.2f cm/s%s" % (r["law"], 100 * r["U0"],
                                                 " (resume from %s)" % os.path.basename(rs) if rs else ""))
                r["proc"] = subprocess.Popen(cmd, stdout=subprocess.DEVNULL,
                                             stderr=open(os.path.join(r["dir"], "stderr.txt"), "w"),
                                             start_new_session=True)
                active.append(r)
            time.sleep(20)
            for r in list(active):
                prune_restarts(r["dir"])
                s = heights_series(r["dir"])
                wins = window_means(s, a.window)
                tnow = s[-1]["t"] if s else 0.0
                rc = r["proc"].poll()
                if rc is None and steady(wins, a.tmin, a.tol, a.normalize):
                    os.killpg(r["proc"].pid, signal.SIGTERM)
                    r["proc"].wait()
                    rc = 0
                if rc is not None:
                    active.remove(r)
                    if rc != 0:
                        log("FAILED %s U0 %.2f cm/s (exit %d): see %s" % (r["law"], 100 * r["U0"], rc, r["dir"]))
                        continue
                    ok = steady(wins, a.tmin, a.tol, a.normalize)
                    with open(os.path.join(r["dir"], "DONE"), "w") as f:
                        f.write("steady %s t %.4f\n" % (ok, tnow))
                    log("done %s U0 %.2f cm/s at t = %.3f s (%s)" % (r["law"], 100 * r["U0"], tnow,
                                                                    "plateau" if ok else "no plateau by tend"))
                else:
                    D = normalized(wins[-1], a.normalize)[2] if wins else float("nan")
                    log("  %s U0 %.2f cm/s: t = %.3f / %.2f s, D = %+.4f  (%.0f s elapsed)" % (
                        r["law"], 100 * r["U0"], tnow, nsteps * a.dt, D, time.time() - t0))

    # one order whatever the call: rong2014 (the thesis' law) first, then the others by name
    every = sorted(runs + others, key=lambda r: (r["law"] != "rong2014", r["law"], r["U0"]))
    analyse(a, every, model)
    if publish_to:
        publish(a.out, publish_to, laws_of(every))
        log("published to %s" % os.path.relpath(publish_to, repo))
    return 0


def publish(out, dest, laws):
    """The CSVs and plots, and per run its text output (heights, profile, series, DONE) to dest (committed);
    restart files and dumps stay in out."""
    fs.publish(out, dest, "no-run-dirs-at-the-top", [], top_patterns=("*.csv", "*.png"))
    for law in laws:
        fs.publish(os.path.join(out, law_dir(law)), os.path.join(dest, law_dir(law)), "U*cm", ["DONE"],
                   top_patterns=("LAW",), extra_glob="*.*.txt")


def analyse(a, runs, model):
    win_rows, summary, inv = [], [], []
    for r in runs:
        wins = window_means(heights_series(r["dir"]), a.window)
        r["wins"] = wins
        for m in wins:
            zs, zl, D, hb = normalized(m, a.normalize)
            win_rows.append(dict(law=r["law"], U0_m_s=r["U0"], t0=m["t0"], t1=m["t1"], zS_mm=1e3 * m["zS"],
                                 zL_mm=1e3 * m["zL"], H_mm=1e3 * m["H"], zmax_mm=1e3 * m["zmax"], zS_norm=zs,
                                 zL_norm=zl, D=D, hBN_over_hT=hb, bottom_species=m["bottom"]))
        if len(wins) >= 2:
            last, prev = [normalized(m, a.normalize) for m in wins[-2:]][::-1]
            done = os.path.join(r["dir"], "DONE")
            summary.append(dict(law=r["law"], U0_m_s=r["U0"], t_end=wins[-1]["t1"],
                                plateau=steady(wins, a.tmin, a.tol, a.normalize), zS_norm=last[0], zL_norm=last[1],
                                D=last[2], D_prev=prev[2], dD_dt_per_s=(last[2] - prev[2]) / a.window,
                                hBN_over_hT=last[3], bottom_species=wins[-1]["bottom"],
                                bottom_share=wins[-1]["bottom_share"], zS_mm=1e3 * wins[-1]["zS"],
                                zL_mm=1e3 * wins[-1]["zL"], zmax_mm=1e3 * wins[-1]["zmax"], H_mm=1e3 * wins[-1]["H"],
                                finished=os.path.exists(done)))
    for law in laws_of(runs):
        rows = [s for s in summary if s["law"] == law]
        xs = [s["U0_m_s"] for s in rows]
        c1 = li.crossing(xs, [s["D"] for s in rows], 0.0) if len(rows) >= 2 else None
        c0 = li.crossing(xs, [s["D_prev"] for s in rows], 0.0) if len(rows) >= 2 else None
        est = (c0 + c1) / 2 if c0 is not None and c1 is not None else c1
        res = model[law][1]
        # bottom-layer species change (1: small at the bottom, 2: large at the bottom)
        swap = None
        srt = sorted((s for s in rows if s["bottom_species"] in (1, 2)), key=lambda s: s["U0_m_s"])  # with a bottom layer
        for s0, s1 in zip(srt, srt[1:]):
            if s0["bottom_species"] == 1 and s1["bottom_species"] == 2:
                swap = "%.4g-%.4g" % (s0["U0_m_s"], s1["U0_m_s"])
        inv.append(dict(law=law, points=len(rows), U_inv_heights_m_s=est,
                        halfrange_m_s=abs(c1 - c0) / 2 if c0 is not None and c1 is not None else None,
                        last_window_m_s=c1, previous_window_m_s=c0, bottom_species_swap_between_m_s=swap,
                        measured_m_s=li.MEASURED, thesis_m_s=li.THESIS.get(law),
                        tool_m_s=res.get("U_inv") if res.get("found", True) else None))

    li.write_csv(a.out, "heights_windows.csv", win_rows, "heights")
    li.write_csv(a.out, "heights_summary.csv", summary, "heights")
    li.write_csv(a.out, "heights_inversion.csv", inv, "heights")
    for s in summary:
        print("[heights] %s U0 %.2f cm/s t %.2f s: H_S/H_max %.3f H_L/H_max %.3f D %+.4f (prev %+.4f, dD/dt %+.3f/s) "
              "h_BN/h_T %.3f bottom %d%s" % (s["law"], 100 * s["U0_m_s"], s["t_end"], s["zS_norm"], s["zL_norm"],
                                             s["D"], s["D_prev"], s["dD_dt_per_s"], s["hBN_over_hT"], s["bottom_species"],
                                             "" if s["plateau"] else "  (no plateau yet)"))
    cm = li.cm
    for e in inv:
        print("[heights] %s: U_inv by mean heights %s +- %s cm/s (J&F %s, thesis %s, fluidbed-tool %s)" % (
            e["law"], cm(e["U_inv_heights_m_s"]), cm(e["halfrange_m_s"]), cm(e["measured_m_s"]),
            cm(e["thesis_m_s"]), cm(e["tool_m_s"])))
    plots(a, runs, summary)


def laws_of(runs):
    return list(dict.fromkeys(r["law"] for r in runs))


def plots(a, runs, summary):
    import fluidbed_plotlib as fp
    plt = fp.pyplot()
    have = [r for r in runs if r.get("wins")]
    if not have:
        return
    # Fig. 3-1 insets: mean heights against time
    n = len(have)
    fig, axs = plt.subplots(1, n, figsize=(3.2 * n, 3.2), squeeze=False, sharey=True)
    for ax, r in zip(axs[0], have):
        s = heights_series(r["dir"])
        t = [x["t"] for x in s]
        ax.plot(t, [1e3 * x["zS"] for x in s], color="tab:green", lw=1, label="small (193 um glass)")
        ax.plot(t, [1e3 * x["zL"] for x in s], color="tab:red", lw=1, label="large (778 um carbon)")
        ax.plot(t, [1e3 * x["zmax"] for x in s], color="0.6", lw=0.8, label="highest particle")
        ax.set_title("%s, U0 %.2f cm/s" % (r["law"], 100 * r["U0"]), fontsize=9)
        ax.set_xlabel("t (s)")
    axs[0][0].set_ylabel("mean height (mm)")
    axs[0][0].legend(fontsize=7)
    fp.save(fig, os.path.join(a.out, "heights_vs_time.png"))
    # Fig. 3-2a/b: normalized mean heights and bottom-layer height against U0
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    styles = ["-", "--", ":", "-."]  # one line style per law; colour: the species (ax1), the law (ax2)
    for k, law in enumerate(laws_of(runs)):
        rows = sorted((s for s in summary if s["law"] == law), key=lambda s: s["U0_m_s"])
        u = [100 * s["U0_m_s"] for s in rows]
        ls = styles[k % len(styles)]
        ax1.plot(u, [s["zS_norm"] for s in rows], ls, color="tab:green", label="small, %s" % law)
        ax1.plot(u, [s["zL_norm"] for s in rows], ls, color="tab:red", label="large, %s" % law)
        line, = ax2.plot(u, [s["hBN_over_hT"] for s in rows], ls, label=law)
        # filled markers: a plateau; open: the run has not reached one (its last window)
        for s, x in zip(rows, u):
            fill = "full" if s["plateau"] else "none"
            ax1.plot([x], [s["zS_norm"]], "o", color="tab:green", fillstyle=fill)
            ax1.plot([x], [s["zL_norm"]], "s", color="tab:red", fillstyle=fill)
            ax2.plot([x], [s["hBN_over_hT"]], "o", color=line.get_color(), fillstyle=fill)
    for ax in (ax1, ax2):
        ax.axvline(100 * li.MEASURED, color="0.5", ls=":", label="Jean & Fan U_inv")
        ax.set_xlabel("U0 (cm/s)")
    ax1.set_ylabel("mean height / H_max (open: no plateau yet)")
    ax2.set_ylabel("h_BN / h_T")
    ax1.legend(fontsize=6)
    ax2.legend(fontsize=6)
    fp.save(fig, os.path.join(a.out, "heights_vs_u0.png"))
    # Fig. 3-1: snapshots from the last dump of each run
    dumps = []
    for r in have:
        ds = sorted(glob.glob(os.path.join(r["dir"], "dump.force-ratio.*")), key=lambda p: int(p.rsplit(".", 1)[1]))
        if ds:
            dumps.append((r, ds[-1]))
    if dumps:
        fig, axs = plt.subplots(1, len(dumps), figsize=(1.6 * len(dumps), 4.5), squeeze=False)
        for ax, (r, path) in zip(axs[0], dumps):
            atoms = read_dump(path)
            for typ, col in ((1, "tab:green"), (2, "tab:red")):
                sel = [x for x in atoms if int(x["type"]) == typ]
                ax.scatter([1e3 * x["x"] for x in sel], [1e3 * x["z"] for x in sel], s=0.3 if typ == 1 else 4,
                           color=col, linewidths=0)
            ax.set_aspect("equal")
            ax.set_xlim(0, 1e3 * li.MIX["W"])
            ax.set_ylim(0, max(1e3 * x["z"] for x in atoms) * 1.05)
            step = int(path.rsplit(".", 1)[1])
            ax.set_title("%.2f cm/s\nt %.2f s" % (100 * r["U0"], step * a.dt), fontsize=8)
            ax.set_xticks([])
        axs[0][0].set_ylabel("z (mm)")
        fp.save(fig, os.path.join(a.out, "snapshots.png"))


if __name__ == "__main__":
    sys.exit(main())
