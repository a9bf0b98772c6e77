#!/usr/bin/env python3
"""CI-sized run of the layer-inversion mean-height measure (examples/layer-inversion/heights.py).

24 large + 1703 small particles (Jean & Fan mixture I, x_L = 0.48), created well mixed at the expanded
voidage of `fluidbed-tool inversion` for U0 = 0.4 and 1.7 cm/s, fluidized for 0.012 s with the
segregation metrics every ~1 ms. Checks, against references computed here from the dumps (not from the
code under test):
  * the species mean heights H_S, H_L, the highest centre and the bed height of the 0.99 solids-volume
    quantile in heights.<step>.txt equal those of the particles in the dump of the same step;
  * the layer heights are inside the bed (0 <= h_BN, h_TP <= h_T) and the bottom species is 0, 1 or 2;
  * the analysis: heights_windows.csv has one row per complete window (3 of 0.004 s), D = (H_L - H_S) /
    H_max of every row is recomputed from its own columns, a run that did not meet the plateau test is
    recorded as such (DONE: steady False, at t_end), the plots are written;
  * restartability: a second call finds both runs finished and starts nothing; a run cut back to its
    second-latest restart continues from it to the same rows with the same values; a longer --tend
    continues the runs that ended without a plateau.
"""
import csv
import glob
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", "..", ".."))
args = deck_args(__doc__)
checks = Checks("layer_inversion_heights.np%d" % args.np)
out = os.path.join(args.workdir, "heights")
env = dict(os.environ, FLUIDBED_LMP=args.lmp)
if args.mpirun:
    env["FLUIDBED_MPIRUN"] = args.mpirun
cmd = [sys.executable, os.path.join(repo, "examples", "layer-inversion", "heights.py"), "--nlarge", "24",
       "--u0", "0.004,0.017", "--tend", "0.012", "--tmin", "0.008", "--window", "0.004", "--tol", "1e-12",
       "--dump-every", "0.004", "--restart-every", "0.005", "--np", str(args.np), "--jobs", "1", "--out", out]
p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                   timeout=900)
print(p.stdout[-3000:])
checks.true(p.returncode == 0, "heights.py exits 0 (got %d)" % p.returncode)


def rows_of(path):
    names, rows = None, []
    for line in open(path):
        if line.startswith("# TimeStep"):
            names = line[2:].split()
        elif line.strip() and not line.startswith("#"):
            rows.append(dict(zip(names, map(float, line.split()))))
    return rows


def dump_frames(path):
    frames, cur, cols, mode, step = {}, None, None, None, None
    for line in open(path):
        if line.startswith("ITEM: TIMESTEP"):
            mode = "step"
        elif line.startswith("ITEM: ATOMS"):
            cols, mode, cur = line.split()[2:], "atoms", []
            frames[step] = cur
        elif line.startswith("ITEM:"):
            mode = None
        elif mode == "step":
            step = int(line)
        elif mode == "atoms":
            cur.append(dict(zip(cols, map(float, line.split()))))
    return frames


runs = sorted(glob.glob(os.path.join(out, "rong2014", "U*cm")))
checks.true(len(runs) == 2, "two run directories (%d)" % len(runs))
for d in runs:
    name = os.path.basename(d)
    hs = {int(r["TimeStep"]): r for f in glob.glob(os.path.join(d, "heights.*.txt")) for r in rows_of(f)}
    checks.true(len(hs) >= 12, "%s: >= 12 rows of segregation metrics (%d)" % (name, len(hs)))
    dumps = glob.glob(os.path.join(d, "dump.force-ratio.*"))
    checks.true(len(dumps) >= 3, "%s: dumps every 0.004 s (%d)" % (name, len(dumps)))
    for path in dumps:
        for step, atoms in dump_frames(path).items():
            if step not in hs:
                continue
            h = hs[step]
            small = [a["z"] for a in atoms if int(a["type"]) == 1]
            large = [a["z"] for a in atoms if int(a["type"]) == 2]
            checks.close(h["c_seg[5]"], sum(small) / len(small), "%s step %d: H_S from the dump" % (name, step),
                         rtol=1e-4)
            checks.close(h["c_seg[6]"], sum(large) / len(large), "%s step %d: H_L from the dump" % (name, step),
                         rtol=1e-4)
            checks.close(h["c_zmax"], max(a["z"] for a in atoms), "%s step %d: highest centre" % (name, step),
                         rtol=1e-4)
            # bed height: the first centre (sorted by height) at which 0.99 of the solids volume lies below
            srt = sorted(atoms, key=lambda a: a["z"])
            vol = [a["radius"] ** 3 for a in srt]
            tot, acc, hq = sum(vol), 0.0, None
            for a, v in zip(srt, vol):
                acc += v
                if acc >= 0.99 * tot * (1 - 1e-12):
                    hq = a["z"]
                    break
            checks.close(h["c_seg[1]"], hq, "%s step %d: bed height (0.99 volume quantile)" % (name, step),
                         rtol=1e-4)
    for step, h in hs.items():
        ok = 0 <= h["c_seg[2]"] <= h["c_seg[1]"] + 1e-12 and 0 <= h["c_seg[3]"] <= h["c_seg[1]"] + 1e-12 \
            and h["c_seg[4]"] in (0.0, 1.0, 2.0)
        if not ok:
            checks.true(False, "%s step %d: layer heights inside the bed, bottom species 0/1/2" % (name, step))
            break
    else:
        checks.true(True, "%s: layer heights inside the bed in every row" % name)
    done = open(os.path.join(d, "DONE")).read() if os.path.exists(os.path.join(d, "DONE")) else ""
    checks.true(done.startswith("steady False"), "%s: DONE records no plateau (%r)" % (name, done.strip()))

wpath = os.path.join(out, "heights_windows.csv")
wins = list(csv.DictReader(open(wpath))) if os.path.exists(wpath) else []
checks.true(len(wins) == 2 * 3, "heights_windows.csv: 2 velocities x 3 windows (%d rows)" % len(wins))
for w in wins:
    D = (float(w["zL_mm"]) - float(w["zS_mm"])) / float(w["zmax_mm"])
    checks.close(float(w["D"]), D, "U0 %s window %s-%s: D = (H_L - H_S)/H_max" % (w["U0_m_s"], w["t0"], w["t1"]),
                 rtol=1e-9, atol=1e-12)
for f in ("heights_summary.csv", "heights_inversion.csv", "heights_vs_time.png", "heights_vs_u0.png",
          "snapshots.png"):
    checks.true(os.path.exists(os.path.join(out, f)), "%s written" % f)

p2 = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                    timeout=300)
checks.true(p2.returncode == 0 and "0 to run" in p2.stdout and "[heights] start" not in p2.stdout,
            "a second call: nothing left to run")

# an interrupted run: the 1.7 cm/s run cut back to its second-latest restart (output rows after it removed,
# the latest restart and DONE deleted), rerun: it resumes from that restart and writes the same rows again
d = runs[-1] if runs else None
if d:
    full = {int(r["TimeStep"]): r for f in glob.glob(os.path.join(d, "heights.*.txt")) for r in rows_of(f)}
    keep = sorted(glob.glob(os.path.join(d, "restart.*")), key=lambda q: int(q.rsplit(".", 1)[1]))
    checks.true(len(keep) == 2, "the two latest restart files are kept (%d)" % len(keep))
    if len(keep) == 2:
        cut = int(keep[0].rsplit(".", 1)[1])
        os.remove(keep[1])
        os.remove(os.path.join(d, "DONE"))
        for f in glob.glob(os.path.join(d, "heights.*.txt")):
            lines = [l for l in open(f) if l.startswith("#") or not l.strip() or int(l.split()[0]) <= cut]
            open(f, "w").writelines(lines)
        p3 = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                            timeout=600)
        print(p3.stdout[-1500:])
        checks.true(p3.returncode == 0 and "resume from restart.%d" % cut in p3.stdout,
                    "the interrupted run resumes from restart.%d" % cut)
        again = {int(r["TimeStep"]): r for f in glob.glob(os.path.join(d, "heights.*.txt")) for r in rows_of(f)}
        checks.true(sorted(again) == sorted(full), "the resumed run has the same output steps")
        later = [s for s in full if s > cut and s in again]
        checks.true(len(later) >= 2, "rows after the restart (%d)" % len(later))
        for s in later:
            for k in ("c_seg[1]", "c_seg[5]", "c_seg[6]", "c_zmax"):
                checks.close(again[s][k], full[s][k], "step %d %s: the resumed run equals the uninterrupted one" % (s, k),
                             rtol=1e-6)

# a longer --tend continues the runs that ended without a plateau, from their last restart
cmd4 = [c if c != "0.012" else "0.016" for c in cmd]
p4 = subprocess.run(cmd4, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                    timeout=900)
print(p4.stdout[-1500:])
checks.true(p4.returncode == 0 and p4.stdout.count("(resume from restart.2860)") == 2,
            "--tend 0.016 continues both runs from restart.2860")
for d in runs:
    last = max(int(r["TimeStep"]) for f in glob.glob(os.path.join(d, "heights.*.txt")) for r in rows_of(f))
    checks.true(last == 3740, "%s: rows up to step 3740 = 0.016 s (%d)" % (os.path.basename(d), last))
sys.exit(checks.report())
