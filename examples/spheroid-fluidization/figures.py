#!/usr/bin/python3
"""Thesis Ch. 4 figures not drawn by study.py, from the committed run folders of the spheroid study
(results/N1125/AR*.U* and results/full/AR*.U*: run.series.txt, run.profile.txt, run.orient.txt, DONE)
and the per-run table study.py writes (runs.csv: the x-z angles of the last dumps). No LAMMPS, no dumps.

  fig4-07_pressure_gradient  time-averaged frictional pressure gradient -dp_dyn/dz vs height, per AR, at
                             U0 = 0.1 and 0.251 m/s; normalised by the bed's mean buoyant weight per
                             volume W_b / h_bed (W_b: buoyant bed weight per area, h_bed = 2<z>, both from
                             run.series.txt over the 0.5 s of the profile's average), so a uniform
                             fluidized bed reads 1 inside and 0 above
  fig4-15_orientation_vs_time  mean orientation angle (3-D, symmetry axis vs z) vs time per AR
  fig4-17_orientation_vs_height  the same angle vs height (run.orient.txt: 0.02 m slabs, 0.5 s average),
                             bed height 2<z> and the first slab with a solids fraction below 0.05 marked
  fig4-16_orientation_vs_ar  steady mean angle vs AR at 0.1 and 0.251 m/s: 3-D from the steady window of
                             study.py (study.reduce_run), x-z projection from runs.csv (last dump)

Each figure is a PNG with a CSV of the plotted numbers beside it. Missing runs, files or blocks are
skipped with a printed note. Spheres (AR 1) have no symmetry axis: compute fluidbed/shape gives them 0, so
they appear only through the body-axis angles of runs.csv (isotropic: 45 deg in x-z, 57.3 deg in 3-D).

  examples/spheroid-fluidization/figures.py [--results DIR] [--out DIR]
"""
import argparse
import csv
import glob
import math
import os
import re
import types

import study  # noqa: E402  (importable without side effects: its runner is under __main__)
from study import P, THESIS, ar_label, column, window
import fluidbed_study as fs  # noqa: E402  (on sys.path through study)

here = os.path.dirname(os.path.abspath(__file__))
MODES = ("N1125", "full")          # results/<mode>/AR*.U*
NPART = {"N1125": 1125, "full": P["N"]}
WINDOW = 0.5                       # s, study.py --window (its default): the steady averaging window
U0_FIG = (0.1, 0.251)              # the thesis' velocities of Figs. 4-7, 4-16, 4-17
# the thesis' AR 0.28 angle at the start of fluidization (examples/RESULTS.md, "Spheroid fluidization"; planar)
THESIS_START = {0.28: 27.0}
PHI_TOP = 0.05                     # solids fraction of the bed top (study.entrained_from_dump)
VP = math.pi / 6 * P["dv"] ** 3
WB_VOL = (P["rhop"] - P["rhof"]) * 9.81  # buoyant weight per volume of solid, N/m3


def note(msg):
    print("[figures] " + msg, flush=True)


class Run:
    """One run folder: mode, AR, U0, its deduplicated series (study.series_rows), DONE state."""

    def __init__(self, mode, mode_dir, path, ar, u0):
        self.mode, self.mode_dir, self.path, self.ar, self.u0 = mode, mode_dir, path, ar, u0
        self.rows = study.series_rows(os.path.join(path, "run.series.txt"))
        done = os.path.join(path, "DONE")
        self.done = os.path.exists(done)
        self.done_text = open(done).read().strip() if self.done else ""
        self.t_end = self.rows[-1][1] if self.rows else 0.0

    @property
    def name(self):
        return "%s/%s" % (self.mode, os.path.basename(self.path))

    def tag(self):
        """legend suffix for runs that did not finish or stopped at tmax"""
        if not self.done:
            return " (running, t %.2f s)" % self.t_end
        return "" if "True" in self.done_text else " (tmax)"

    def blocks(self, fname):
        return fs.read_profile_blocks(os.path.join(self.path, fname))


def find_runs(results):
    runs = []
    for mode in MODES:
        mdir = os.path.join(results, mode)
        if not os.path.isdir(mdir):
            note("no %s: skipped" % mdir)
            continue
        for d in sorted(glob.glob(os.path.join(mdir, "AR*.U*"))):
            m = re.match(r"AR([\d.]+)\.U([\d.]+)$", os.path.basename(d))
            if not m:
                note("%s/%s: not a plain study run (sensitivity variant): skipped" % (mode, os.path.basename(d)))
                continue
            r = Run(mode, mdir, d, float(m.group(1)), float(m.group(2)))
            if not r.rows:
                note("%s: no run.series.txt rows: skipped" % r.name)
                continue
            runs.append(r)
    return runs


def select(runs, mode, u0, spheroids_only=False):
    return sorted((r for r in runs if r.mode == mode and abs(r.u0 - u0) < 1e-9 and
                   not (spheroids_only and r.ar == 1.0)), key=lambda r: r.ar)


def runs_table(mode_dir):
    """{(AR, U0): row} of results/<mode>/runs.csv (study.py analyse), {} without one."""
    p = os.path.join(mode_dir, "runs.csv")
    if not os.path.exists(p):
        note("%s missing: no x-z angles from it" % p)
        return {}
    with open(p) as f:
        return {(float(r["AR"]), float(r["U0"])): r for r in csv.DictReader(f)}


def wall_bands(mode_dir, npart):
    """{(AR, U0): bed row} of orientation_by_wall.csv (orientation.py --csv, its default 3 dumps): the mean
    x-z and y-z angles of the whole bed over the last dumps. The file names the run folder, not the mode:
    a row belongs to the mode whose 3 N particles it counts; other rows are skipped."""
    p = os.path.join(mode_dir, "orientation_by_wall.csv")
    if not os.path.exists(p):
        return {}
    out = {}
    with open(p) as f:
        for r in csv.DictReader(f):
            m = re.match(r"AR([\d.]+)\.U([\d.]+)$", r["run"])
            if r["band"] == "bed" and m and int(r["n"]) == 3 * npart:
                out[(float(m.group(1)), float(m.group(2)))] = r
    return out


def block_sizes(path):
    """the row counts that the block headers of a fix ave/time (step N) or ave/chunk (step N total) file
    announce, in order (fluidbed_study.read_profile_blocks does not keep them)"""
    sizes = []
    with open(path) as f:
        for line in f:
            v = line.split()
            if not line.startswith("#") and len(v) in (2, 3) and v[0].isdigit() and v[1].isdigit():
                sizes.append(int(v[1]))
    return sizes


def last_block(run, fname):
    """(step, rows) of the last complete block of a profile file; None (with a note) otherwise: a block
    cut short (a run writing it now) is passed over for the one before it."""
    b = run.blocks(fname)
    if b:
        sizes = block_sizes(os.path.join(run.path, fname))
        b = [blk for blk, n in zip(b, sizes) if blk[1] and len(blk[1]) == n]
    if not b:
        note("%s: no complete averaged block in %s%s: skipped" % (run.name, fname, run.tag()))
        return None
    return b[-1]


def block_window(run, step):
    """The series rows over the 0.5 s ending at a profile block's step (its averaging interval)."""
    # the block's time from the series itself (the deck's dt: t / step of the last row)
    last = run.rows[-1]
    t = step * last[1] / last[0] if last[0] else 0.0
    return window(run.rows, t - WINDOW, t), t


def write_csv(path, rows):
    if not rows:
        return
    fs.write_csv(path, rows)
    note("wrote %s (%d rows)" % (path, len(rows)))


def panels(plt):
    """a figure of one panel per mode (rows) and U0 (columns), titled: (fig, [(axes, mode, U0), ...])"""
    fig, ax = plt.subplots(len(MODES), len(U0_FIG), figsize=(5.2 * len(U0_FIG), 3.9 * len(MODES)), squeeze=False)
    cells = [(ax[i][j], mode, u0) for i, mode in enumerate(MODES) for j, u0 in enumerate(U0_FIG)]
    for a, mode, u0 in cells:
        a.set_title("%s, U0 = %g m/s" % ("quick N = 1125" if mode == "N1125" else "full N = 4500", u0), fontsize=9)
        a.grid(alpha=0.3)
    return fig, cells


def colour(ar):
    order = [0.28, 0.5, 0.75, 1.0, 1.5, 2.5, 3.5, 5.33]
    return "C%d" % (order.index(ar) if ar in order else 9)


def save(fig, out, name, rows):
    """name.png and name.csv (the plotted numbers) in out"""
    p = os.path.join(out, name + ".png")
    fig.tight_layout()
    fig.savefig(p, dpi=110)
    note("wrote %s" % p)
    write_csv(os.path.join(out, name + ".csv"), rows)


# ---------------------------------------------------------------- Fig. 4-7: pressure gradient vs height
def fig_pressure_gradient(plt, runs, out):
    fig, cells = panels(plt)
    rows = []
    for a, mode, u0 in cells:
        zmax = 0.0
        for r in select(runs, mode, u0):
            b = last_block(r, "run.profile.txt")
            if b is None:
                continue
            step, prof = b
            w, t = block_window(r, step)
            if len(w) < 3:
                note("%s: fewer than 3 series rows in the profile's window: skipped" % r.name)
                continue
            wb, h = w[-1][5], study.mean(column(w, "h"))
            z = [p[1] for p in prof]
            pd = [p[4] for p in prof]
            eps = [p[2] for p in prof]
            g = [-(pd[min(k + 1, len(z) - 1)] - pd[max(k - 1, 0)]) /
                 (z[min(k + 1, len(z) - 1)] - z[max(k - 1, 0)]) for k in range(len(z))]
            gn = [x / (wb / h) for x in g]
            a.plot(z, gn, "-", color=colour(r.ar), lw=1.2, label="AR %s%s" % (ar_label(r.ar), r.tag()))
            a.axvline(h, color=colour(r.ar), ls=":", lw=0.8)
            top = next((z[k] for k in range(len(z)) if (1 - eps[k]) < PHI_TOP), z[-1])
            zmax = max(zmax, top, h)
            for k in range(len(z)):
                rows.append(dict(mode=mode, AR=r.ar, U0=u0, t_from=t - WINDOW, t_to=t, z=z[k], eps_layer=eps[k],
                                 p_dyn=pd[k], dpdz=g[k], Wb=wb, h_bed=h, dpdz_over_Wb_per_h=gn[k],
                                 dpdz_over_solid=g[k] / WB_VOL, solids_layer_over_bed=(1 - eps[k]) /
                                 (1 - study.mean(column(w, "eps")))))
        a.set_xlim(0, 1.15 * zmax if zmax > 0 else 0.5)
        a.axhline(1.0, color="k", lw=0.6, ls="--")
        a.axhline(0.0, color="k", lw=0.4)
        a.set_xlabel("height z (m)")
        a.set_ylabel(r"$-(dp_{dyn}/dz)\,/\,(W_b/h_{bed})$")
        if a.lines[2:]:
            a.legend(fontsize=7)
        else:
            a.text(0.5, 0.5, "no runs", transform=a.transAxes, ha="center")
    fig.suptitle("Fig. 4-7 style: time-averaged frictional pressure gradient (last 0.5 s) over the bed's mean "
                 "buoyant weight per volume;\ndotted: bed height h = 2<z>", fontsize=9)
    save(fig, out, "fig4-07_pressure_gradient", rows)


# ---------------------------------------------------------------- Fig. 4-15: angle vs time
def thesis_marks(a, u0, x, ars):
    """the thesis' steady angles quoted in its text (study.THESIS) as stars at x; ars: the ARs run here"""
    for (ar, uu), th in sorted(THESIS["theta"].items()):
        if abs(uu - u0) < 1e-9:
            a.plot([x], [th], "*", ms=13, mec="k", color=colour(ar), zorder=5,
                   label="thesis AR %s: %.1f deg (planar)%s" % (ar_label(ar), th, "" if ar in ars else "; no run here"))
    for ar, th in sorted(THESIS_START.items()):
        if ar in ars:
            a.plot([0.0], [th], "P", ms=10, mec="k", color=colour(ar), zorder=5, clip_on=False,
                   label="thesis AR %s at the start: %.0f deg" % (ar_label(ar), th))


def fig_orientation_time(plt, runs, tables, out):
    fig, cells = panels(plt)
    rows = []
    for a, mode, u0 in cells:
        tab = tables.get(mode, {})
        tmax = 0.0
        sel = select(runs, mode, u0, spheroids_only=True)
        for r in sel:
            t, th = column(r.rows, "t"), column(r.rows, "theta")
            a.plot(t, th, "-", color=colour(r.ar), lw=1.0, label="AR %s, 3-D%s" % (ar_label(r.ar), r.tag()))
            tmax = max(tmax, r.t_end)
            for tt, x in zip(t, th):
                rows.append(dict(mode=mode, AR=r.ar, U0=u0, t=tt, theta_3d=x))
            tr = tab.get((r.ar, u0))
            if tr and tr.get("theta_xz"):
                a.plot([float(tr["t_end"])], [float(tr["theta_xz"])], "o", mfc="none", color=colour(r.ar),
                       ms=7, label="AR %s, x-z, last dump" % ar_label(r.ar))
        s = tab.get((1.0, u0))
        if s and s.get("theta_xz"):
            a.plot([float(s["t_end"])], [float(s["theta_xz"])], "o", mfc="none", color=colour(1.0), ms=7,
                   label="spheres, body axis x-z, last dump")
            tmax = max(tmax, float(s["t_end"]))
        xm = 1.04 * tmax if tmax > 0 else 1.0
        thesis_marks(a, u0, xm, [r.ar for r in sel])
        a.axhline(57.3, color="grey", lw=0.6, ls="--")
        a.axhline(45.0, color="grey", lw=0.6, ls=":")
        a.set_xlim(0, 1.08 * xm)
        a.set_ylim(0, 90)
        a.set_xlabel("time since the inflow started (s)")
        a.set_ylabel("mean orientation angle (deg)")
        if not sel:
            a.text(0.5, 0.5, "no spheroid runs", transform=a.transAxes, ha="center")
        a.legend(fontsize=6, loc="lower right", ncol=2)
    fig.suptitle("Fig. 4-15 style: mean angle of the symmetry axis with z vs time (lines: 3-D, run.series.txt); "
                 "circles: x-z projection of the last dump (runs.csv);\nstars / crosses: the thesis' steady values "
                 "and the start (its angle is planar);\ndashed 57.3 / dotted 45 deg: isotropic axes in 3-D / projected "
                 "(the thesis gives spheres ~45 deg)",
                 fontsize=8)
    save(fig, out, "fig4-15_orientation_vs_time", rows)


# ---------------------------------------------------------------- Fig. 4-17: angle vs height
def fig_orientation_height(plt, runs, out):
    fig, cells = panels(plt)
    rows = []
    for a, mode, u0 in cells:
        zmax = 0.0
        n = 0
        for r in select(runs, mode, u0, spheroids_only=True):
            b = last_block(r, "run.orient.txt")
            if b is None:
                continue
            step, prof = b
            w, t = block_window(r, step)
            h = study.mean(column(w, "h")) if w else float("nan")
            dz = prof[1][1] - prof[0][1] if len(prof) > 1 else 0.02
            phi = [p[4] * VP for p in prof]  # density/number * particle volume: solids fraction
            k_top = next((k for k in range(len(prof)) if phi[k] < PHI_TOP), len(prof) - 1)
            top = prof[k_top][1] - dz / 2
            keep = [p for p in prof if p[2] >= 0.5]  # slabs holding half a particle on average
            a.plot([p[1] for p in keep], [p[3] for p in keep], "-", color=colour(r.ar), lw=1.2,
                   label="AR %s%s" % (ar_label(r.ar), r.tag()))
            a.axvline(h, color=colour(r.ar), ls="--", lw=0.8)
            a.axvline(top, color=colour(r.ar), ls=":", lw=0.8)
            zmax = max(zmax, top, h, max(p[1] for p in keep) if keep else 0.0)
            n += 1
            for k, p in enumerate(prof):
                rows.append(dict(mode=mode, AR=r.ar, U0=u0, t_from=t - WINDOW, t_to=t, z=p[1], count=p[2],
                                 theta_3d=p[3], solids_fraction=phi[k], plotted=int(p[2] >= 0.5),
                                 h_bed_2z=h, bed_top_phi005=top))
        a.set_xlim(0, 1.1 * zmax if zmax > 0 else 0.5)
        a.set_ylim(0, 90)
        a.axhline(57.3, color="grey", lw=0.6, ls="--")
        a.set_xlabel("height z (m)")
        a.set_ylabel("mean orientation angle, 3-D (deg)")
        if n:
            a.legend(fontsize=7)
        else:
            a.text(0.5, 0.5, "no spheroid runs with a profile", transform=a.transAxes, ha="center")
    fig.suptitle("Fig. 4-17 style: mean 3-D orientation angle in 0.02 m slabs (last 0.5 s; slabs with >= 0.5 "
                 "particles) vs height;\ndashed: bed height 2<z>; dotted: first slab with solids fraction < 0.05; "
                 "grey: isotropic 57.3 deg", fontsize=8)
    save(fig, out, "fig4-17_orientation_vs_height", rows)


# ---------------------------------------------------------------- Fig. 4-16: steady angle vs AR
def fig_orientation_ar(plt, runs, tables, wall, out):
    fig, ax = plt.subplots(1, len(U0_FIG), figsize=(5.6 * len(U0_FIG), 6.0), squeeze=False)
    rows = []
    style = {"N1125": ("o", "quick N = 1125"), "full": ("s", "full N = 4500")}
    for j, u0 in enumerate(U0_FIG):
        a = ax[0][j]
        for mode in MODES:
            mk, lab = style[mode]
            tab = tables.get(mode, {})
            pts3, ptsxz, ptsw = [], [], []
            bands = wall.get(mode, {})
            for r in select(runs, mode, u0):
                if not r.done:
                    note("%s: not finished (t %.2f s): not in Fig. 4-16" % (r.name, r.t_end))
                    continue
                red = study.reduce_run(types.SimpleNamespace(out=r.mode_dir, window=WINDOW, include_running=False,
                                                             npart=0), r.ar, r.u0)
                if red is None:
                    note("%s: no steady window: skipped" % r.name)
                    continue
                tr = tab.get((r.ar, u0), {})
                if not tr:
                    note("%s: not in %s/runs.csv: no last-dump angles" % (r.name, mode))
                if "True" not in r.done_text:
                    a.annotate("tmax, not steady", (r.ar, red["theta"]), textcoords="offset points", xytext=(6, 4),
                               fontsize=7)
                xz = float(tr["theta_xz"]) if tr.get("theta_xz") else float("nan")
                ax3 = float(tr["theta_axis_3d"]) if tr.get("theta_axis_3d") else float("nan")
                if r.ar != 1.0:
                    pts3.append((r.ar, red["theta"]))
                if math.isfinite(xz):
                    ptsxz.append((r.ar, xz))
                wb = bands.get((r.ar, u0), {})
                xz3 = float(wb["theta_xz"]) if wb else float("nan")
                yz3 = float(wb["theta_yz"]) if wb else float("nan")
                if wb:
                    ptsw.append((r.ar, xz3, yz3))
                rows.append(dict(mode=mode, U0=u0, AR=r.ar, t_from=red["t_end"] - WINDOW, t_to=red["t_end"],
                                 steady="True" in r.done_text, theta_3d_window=red["theta"] if r.ar != 1.0 else None,
                                 theta_xz_last_dump=xz, theta_axis_3d_last_dump=ax3, theta_xz_3dumps=xz3,
                                 theta_yz_3dumps=yz3, thesis=THESIS["theta"].get((r.ar, u0))))
            if pts3:
                a.plot(*zip(*pts3), mk + "-", color="C0", label="3-D, steady window (%s)" % lab)
            if ptsxz:
                a.plot(*zip(*ptsxz), mk + "--", color="C1", mfc="none", label="x-z, last dump (%s)" % lab)
            if ptsw:
                x, xz3, yz3 = zip(*ptsw)
                a.plot(x, xz3, mk, color="C2", ms=9, mfc="none", mew=1.5, label="x-z, last 3 dumps (%s)" % lab)
                a.plot(x, yz3, mk, color="C4", ms=9, mfc="none", mew=1.5, label="y-z, last 3 dumps (%s)" % lab)
        th = [(ar, v) for (ar, uu), v in THESIS["theta"].items() if abs(uu - u0) < 1e-9]
        for ar, v in th:
            a.plot([ar], [v], "*", ms=14, color="C3", mec="k", zorder=5, label="thesis AR %s: %.1f deg" % (ar_label(ar), v))
            if not any(r["AR"] == ar for r in rows if r["U0"] == u0):
                rows.append(dict(mode="thesis", U0=u0, AR=ar, thesis=v))
        a.axhline(57.3, color="grey", lw=0.6, ls="--")
        a.axhline(45.0, color="grey", lw=0.6, ls=":")
        a.set_xscale("log")
        a.set_xticks([0.28, 0.5, 1, 2.5, 3.5, 5.33])
        a.set_xticklabels(["0.28", "0.5", "1", "2.5", "3.5", "5.33"])
        a.minorticks_off()
        a.set_xlim(0.22, 6.5)
        a.set_ylim(0, 90)
        a.set_xlabel("aspect ratio")
        a.set_ylabel("steady mean orientation angle (deg)")
        a.set_title("U0 = %g m/s" % u0, fontsize=9)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    fig.suptitle("Fig. 4-16 style: steady mean orientation angle vs AR (spheres: body axis, x-z only); "
                 "dashed 57.3 / dotted 45 deg: isotropic 3-D / projected", fontsize=8)
    save(fig, out, "fig4-16_orientation_vs_ar", rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(here, "results"), help="folder with N1125/ and full/")
    ap.add_argument("--out", default=None, help="where the PNG and CSV files go (default: --results)")
    args = ap.parse_args()
    out = args.out or args.results
    os.makedirs(out, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = find_runs(args.results)
    if not runs:
        note("no runs in %s: nothing to plot" % args.results)
        return
    tables = {m: runs_table(os.path.join(args.results, m)) for m in MODES if os.path.isdir(os.path.join(args.results, m))}
    for u0 in U0_FIG:
        for mode in MODES:
            ars = [ar_label(r.ar) for r in select(runs, mode, u0)]
            note("%s U0 %g: AR %s" % (mode, u0, ", ".join(ars) if ars else "none"))
    fig_pressure_gradient(plt, runs, out)
    fig_orientation_time(plt, runs, tables, out)
    fig_orientation_height(plt, runs, out)
    wall = {}  # orientation.py's bed rows, wherever its CSV lies (results/N1125 holds full-size rows too)
    for mode in MODES:
        for m in MODES:
            wall.setdefault(mode, {}).update(wall_bands(os.path.join(args.results, m), NPART[mode]))
    fig_orientation_ar(plt, runs, tables, wall, out)


if __name__ == "__main__":
    main()
