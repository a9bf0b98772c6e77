#!/usr/bin/env python3
"""Orientation of the spheroids' symmetry axes by distance from the side walls, from a run's dumps.

For each run directory (output/<mode>/AR*.U*), the last --dumps dumps are read. The symmetry (polar)
axis of each particle is the body z axis rotated by its quaternion (c_q[1..4] = w, i, j, k), so
n = (2(ik + wj), 2(jk - wi), 1 - 2(i^2 + j^2)).

Printed per band of distance from the nearer side wall (x = 0 or W, bands of one dv), and for the bed:
  - the 3-D angle of n with z (compute fluidbed/shape column 4);
  - the angles of its projections on the x-z plane (the slot's face, the view of the thesis' figures)
    and on the y-z plane;
  - the mean |n_x|, |n_y|, |n_z| (each 0.5 for isotropic axes).

An oblate disc with n along x stands with its faces parallel to the side walls.

    orientation.py output/N1125/AR0.28.U0.100 output/full/AR0.28.U0.100 [--dumps 3] [--csv out.csv]
"""
import argparse
import csv
import glob
import math
import os

W, DV = 0.127, 9.525e-3  # slot width and equivalent diameter (thesis Table 4-2)


def read_dump(path):
    lines = open(path).read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    return [dict(zip(cols, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]


def axis(a):
    w, x, y, z = a["c_q[1]"], a["c_q[2]"], a["c_q[3]"], a["c_q[4]"]
    n = (2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))
    s = math.sqrt(sum(c * c for c in n))
    return [c / s for c in n]


def summary(samples):
    n = len(samples)
    return {k: sum(s[k] for s in samples) / n for k in samples[0]} if n else {}, n


def analyse(run, ndumps, bands=6):
    dumps = sorted(glob.glob(os.path.join(run, "run.dump.*")), key=lambda p: int(p.rsplit(".", 1)[1]))[-ndumps:]
    by_band, every = {}, []
    for f in dumps:
        for a in read_dump(f):
            n = axis(a)
            s = {"theta_3d": math.degrees(math.acos(min(1.0, abs(n[2])))),
                 "theta_xz": math.degrees(math.atan2(abs(n[0]), abs(n[2]))),
                 "theta_yz": math.degrees(math.atan2(abs(n[1]), abs(n[2]))),
                 "nx": abs(n[0]), "ny": abs(n[1]), "nz": abs(n[2])}
            band = min(int(min(a["x"], W - a["x"]) / DV), bands)
            by_band.setdefault(band, []).append(s)
            every.append(s)
    rows = []
    for band in sorted(by_band):
        m, count = summary(by_band[band])
        rows.append(dict(run=os.path.basename(run), band="%d-%d dv" % (band, band + 1) if band < bands else
                         ">%d dv" % bands, n=count, **m))
    m, count = summary(every)
    rows.append(dict(run=os.path.basename(run), band="bed", n=count, **m))
    return dumps, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--dumps", type=int, default=3, help="the last N dumps of each run (default 3)")
    ap.add_argument("--csv", default=None)
    args = ap.parse_args()
    out = []
    for run in args.runs:
        dumps, rows = analyse(run, args.dumps)
        print("%s (%s)" % (run, ", ".join(os.path.basename(d) for d in dumps)))
        print("  wall distance   n      3-D   x-z   y-z   |n_x| |n_y| |n_z|")
        for r in rows:
            print("  %-12s %6d  %5.1f %5.1f %5.1f  %.2f  %.2f  %.2f" % (
                r["band"], r["n"], r["theta_3d"], r["theta_xz"], r["theta_yz"], r["nx"], r["ny"], r["nz"]))
        out += rows
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, list(out[0].keys()))
            w.writeheader()
            for r in out:
                w.writerow({k: ("%.4f" % v if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main()
