#!/usr/bin/python3
"""Snapshots of fluidized spheroid beds in the style of thesis Figs. 4-2 and 4-13, from the dumps of
in.fluidize: every particle drawn as its exact shadow on the x-z plane (the projection of the
ellipsoid along the periodic thickness y), coloured by its orientation angle (symmetry axis vs z) or
by its vertical drag force.

  examples/spheroid-fluidization/snapshots.py output/N1125 --ar 0.28,1.0 --u0 0.1,0.15,0.251
  examples/spheroid-fluidization/snapshots.py output/N1125 --color drag --out drag.png

One column per (AR, U0) run, the last dump of each run; --step picks another one.
"""
import argparse
import glob
import os
import re

import numpy as np


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[i + 1])
    j = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[j].split()[2:]
    data = np.array([l.split() for l in lines[j + 1:j + 1 + n]], dtype=float)
    return {c: data[:, k] for k, c in enumerate(cols)}


def rotation(qw, qi, qj, qk):
    """body-to-lab rotation matrices of unit quaternions, shape (n, 3, 3)"""
    n = len(qw)
    R = np.empty((n, 3, 3))
    R[:, 0, 0] = 1 - 2 * (qj * qj + qk * qk)
    R[:, 0, 1] = 2 * (qi * qj - qw * qk)
    R[:, 0, 2] = 2 * (qi * qk + qw * qj)
    R[:, 1, 0] = 2 * (qi * qj + qw * qk)
    R[:, 1, 1] = 1 - 2 * (qi * qi + qk * qk)
    R[:, 1, 2] = 2 * (qj * qk - qw * qi)
    R[:, 2, 0] = 2 * (qi * qk - qw * qj)
    R[:, 2, 1] = 2 * (qj * qk + qw * qi)
    R[:, 2, 2] = 1 - 2 * (qi * qi + qj * qj)
    return R


def shadows(d):
    """semi-axes (w, h) and angle (deg) of each ellipsoid's projection on the x-z plane.
    Ellipsoid: x^T M x <= 1 with M = R diag(1/a^2) R^T; its shadow along y is the ellipse of the
    Schur complement M' = M_xz,xz - M_xz,y M_yy^-1 M_y,xz (eliminating y at the extremum)."""
    a = np.stack([d["c_q[5]"], d["c_q[6]"], d["c_q[7]"]], axis=1) / 2.0
    R = rotation(d["c_q[1]"], d["c_q[2]"], d["c_q[3]"], d["c_q[4]"])
    M = np.einsum("nij,nj,nkj->nik", R, 1.0 / a ** 2, R)
    idx = [0, 2]
    Mp = M[:, idx][:, :, idx] - np.einsum("ni,nj->nij", M[:, idx, 1], M[:, 1, idx]) / M[:, 1, 1][:, None, None]
    w, v = np.linalg.eigh(Mp)
    semi = 1.0 / np.sqrt(w)
    ang = np.degrees(np.arctan2(v[:, 1, 0], v[:, 0, 0]))
    return semi[:, 0], semi[:, 1], ang


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir", help="a study output folder (output/N1125 or output/full)")
    ap.add_argument("--ar", default=None, help="aspect ratios (default: all found)")
    ap.add_argument("--u0", default=None, help="velocities (default: all found)")
    ap.add_argument("--color", choices=["orientation", "drag"], default="orientation")
    ap.add_argument("--step", type=int, default=None, help="dump step (default: the last of each run)")
    ap.add_argument("--zmax", type=float, default=None, help="upper end of the plots, m")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection

    runs = []
    for d in sorted(glob.glob(os.path.join(args.outdir, "AR*.U*"))):
        m = re.match(r"AR([\d.]+)\.U([\d.]+)$", os.path.basename(d))
        if not m:
            continue
        ar, u0 = float(m.group(1)), float(m.group(2))
        if args.ar and not any(abs(ar - float(x)) < 1e-9 for x in args.ar.split(",")):
            continue
        if args.u0 and not any(abs(u0 - float(x)) < 1e-9 for x in args.u0.split(",")):
            continue
        dumps = glob.glob(os.path.join(d, "run.dump.*"))
        if not dumps:
            continue
        steps = sorted(int(p.rsplit(".", 1)[1]) for p in dumps)
        step = args.step if args.step in steps else steps[-1]
        runs.append((ar, u0, os.path.join(d, "run.dump.%d" % step), step))
    if not runs:
        raise SystemExit("no dumps found in %s/AR*.U*/" % args.outdir)
    fig, axes = plt.subplots(1, len(runs), figsize=(1.6 * len(runs) + 1.2, 6.5), sharey=True, squeeze=False)
    zmax = args.zmax
    data = [read_dump(p) for _, _, p, _ in runs]
    if zmax is None:
        zmax = 1.1 * max(float(np.percentile(d["z"], 99.5)) for d in data)
    if args.color == "orientation":
        vmin, vmax, label, key = 0.0, 90.0, "orientation angle (deg)", "c_shape[4]"
    else:
        key = "f_drag[3]"
        vmax = max(float(np.percentile(d[key], 99)) for d in data)
        vmin, label = 0.0, "vertical drag (N)"
    for ax, (ar, u0, path, step), d in zip(axes[0], runs, data):
        w, h, ang = shadows(d)
        col = EllipseCollection(2 * w, 2 * h, ang, units="xy", offsets=np.stack([d["x"], d["z"]], axis=1),
                                offset_transform=ax.transData, cmap="jet", edgecolors="none")
        col.set_array(d[key])
        col.set_clim(vmin, vmax)
        ax.add_collection(col)
        ax.set_xlim(0, max(d["x"]) + max(w))
        ax.set_ylim(0, zmax)
        ax.set_aspect("equal")
        ax.set_title("AR %g\nU0 %g m/s" % (ar, u0), fontsize=8)
        ax.set_xticks([])
    axes[0][0].set_ylabel("z (m)")
    fig.colorbar(col, ax=axes[0].tolist(), label=label, shrink=0.8)
    out = args.out or os.path.join(args.outdir, "snapshots.%s.png" % args.color)
    fig.savefig(out, dpi=130)
    print("snapshots: %s (%d runs)" % (out, len(runs)))


if __name__ == "__main__":
    main()
