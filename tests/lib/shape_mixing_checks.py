"""Checks shared by the CI-sized shape-mixing deck tests (tests/decks/gas_shape_mixing,
tests/decks/liquid_shape_mixing): run examples/<name>/study.py --ci, then test the poured beds, the
mixing index of the initial beds against an independent reference, the reduced rows against the
reference log, and that a second call resumes without running anything."""
import csv
import math
import os
import random
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "reference"))
from fluidbed_testlib import read_dump  # noqa: E402
from lacey_feng_reference import lacey_feng  # noqa: E402

repo = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(repo, "tools"))
import fluidbed_study as fs  # noqa: E402


def run_study(args, name, timeout=1500):
    out = os.path.join(args.workdir, "study")
    env = dict(os.environ, FLUIDBED_LMP=args.lmp)
    if args.mpirun:
        env["FLUIDBED_MPIRUN"] = args.mpirun
    cmd = [sys.executable, os.path.join(repo, "examples", name, "study.py"), "--ci", "--np", str(args.np), "--out", out]
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       timeout=timeout)
    print(p.stdout[-3000:])
    return out, cmd, env, p


def check_pours(checks, out, pours, npart):
    """pours: [(config, AR)]. The beds are at rest (floor + walls carry the weight), complete, 50/50, and the
    segregated ones have the spheres below the spheroids."""
    for config, ar in pours:
        lg = os.path.join(out, "log.pour.%s.AR%s.N%d" % (config, ar, npart))
        packed = [l.split() for l in open(lg) if l.startswith("PACKED ")] if os.path.exists(lg) else []
        checks.true(bool(packed), "%s AR %s: poured bed written" % (config, ar))
        if not packed:
            continue
        v = dict(zip(packed[-1][2::2], packed[-1][3::2]))
        checks.true(int(v["atoms"]) == npart, "%s AR %s: %d particles poured" % (config, ar, npart))
        checks.true(int(v["spheres"]) == npart // 2 and int(v["spheroids"]) == npart - npart // 2,
                    "%s AR %s: 50/50 by number (= by volume)" % (config, ar))
        checks.close(-float(v["wall_force_z"]), float(v["weight"]), "%s AR %s: wall force = weight" % (config, ar),
                     rtol=0.01)
        checks.true(int(float(v["failures"])) == 0, "%s AR %s: no contact-detection failures" % (config, ar))
        if config == "segregated":
            checks.true(float(v["z1"]) < 0.7 * float(v["z2"]),
                        "segregated AR %s: spheres below the spheroids (<z1> %s, <z2> %s)" % (ar, v["z1"], v["z2"]))


def read_rows(out):
    rows = {}
    if os.path.exists(os.path.join(out, "runs.csv")):
        for r in csv.DictReader(open(os.path.join(out, "runs.csv"))):
            rows[(float(r["AR"]), float(r["U"]), r["drag"], r["config"])] = {
                k: (v if k in ("drag", "config") else float(v)) for k, v in r.items()}
    return rows


def check_rows(checks, rows, keys, steady_keys, dpw_rtol, label):
    """runs.csv holds exactly the CI runs, with finite values; each bed of steady_keys (fluidized and no
    longer in its start-up transient) carries its (buoyant) weight, dp/W = 1 within dpw_rtol, and the mean
    vertical forces on each species sum to ~1 (Newton's second law of a steady bed: drag + pressure
    gradient + contacts + walls = weight)."""
    checks.true(sorted(rows) == sorted(keys), "runs.csv: the %d CI runs (%d rows)" % (len(keys), len(rows)))
    for key, r in rows.items():
        checks.true(all(math.isfinite(v) for k, v in r.items() if k not in ("drag", "config")),
                    "%s: finite row" % (key,))
        if key not in steady_keys:
            continue
        checks.close(r["dpW"], 1.0, "%s: fluidized, dp / %s" % (key, label), rtol=dpw_rtol)
        for s in ("1", "2"):
            checks.close(r["sum" + s], 1.0, "%s: forces on species %s balance the weight" % (key, s), atol=0.15)


def run_dir(out, key):
    return os.path.join(out, "AR%s.U%.3f.%s.%s" % (fs.fmt_ar(key[0]), key[1], key[2], key[3]))


def first_snapshot(d):
    import glob
    dumps = sorted(glob.glob(os.path.join(d, "run.dump.*")), key=lambda p: int(p.rsplit(".", 1)[1]))
    return read_dump(dumps[0])[0] if dumps else None


def lacey_of(snap, sample, types=None):
    atoms = []
    for a in snap["atoms"].values():
        b = dict(a)
        b["volume"] = math.pi / 6 * a["c_q[1]"] * a["c_q[2]"] * a["c_q[3]"]
        if types is not None:
            b["type"] = types[len(atoms)]
        atoms.append(b)
    return lacey_feng(atoms, snap["box"], (0, 2), (sample, sample), (1, 2))["M"]


def check_initial_mixing(checks, out, key, sample, series_m0, mixed):
    """M of the bed at the start of fluidization: compute fluidbed/mixing (the series) = the independent
    reference of the dump; a randomly assigned bed lies within 3 sd of the mean over random relabellings of
    the same positions (~1); a segregated start lies far below it."""
    snap = first_snapshot(run_dir(out, key))
    checks.true(snap is not None and snap["timestep"] == 0, "%s: dump of the initial bed" % (key,))
    if snap is None:
        return
    m = lacey_of(snap, sample)
    checks.close(series_m0, m, "%s: M of the initial bed = the Lacey/Feng reference" % (key,), atol=2e-4)
    types = [int(a["type"]) for a in snap["atoms"].values()]
    rng = random.Random(7)
    ms = []
    for _ in range(40):
        rng.shuffle(types)
        ms.append(lacey_of(snap, sample, list(types)))
    mu = sum(ms) / len(ms)
    sd = math.sqrt(sum((x - mu) ** 2 for x in ms) / (len(ms) - 1))
    checks.close(mu, 1.0, "%s: random relabellings of the bed give M ~ 1 (%.3f +- %.3f)" % (key, mu, sd), atol=0.1)
    if mixed:
        checks.true(abs(m - mu) < 3 * sd + 1e-9, "%s: the 'mixed' bed is a random mixture: M %.3f within 3 sd of %.3f"
                    % (key, m, mu))
    else:
        checks.true(m < 0.6 and m < mu - 3 * sd, "%s: the segregated start is well below: M %.3f (random %.3f +- %.3f)"
                    % (key, m, mu, sd))


RESULT_RE = re.compile(r"RESULT AR (\S+) U (\S+) drag (\S+) config (\S+) M (\S+) M_start (\S+) dpW (\S+) "
                       r"z1 (\S+) z2 (\S+) pf1 (\S+) pf2 (\S+) ratio (\S+)")


def check_reference(checks, rows, ref, tol):
    """Regression guard (not proof): the reduced rows equal the RESULT lines of the reference log within tol
    ({name: atol}), set from the spread of the 1 vs 2 rank runs."""
    checks.true(os.path.exists(ref), "reference log %s exists" % os.path.basename(ref))
    if not os.path.exists(ref):
        return
    names = ["M", "M_start", "dpW", "z1", "z2", "pf1", "pf2", "ratio"]
    refrows = {}
    for line in open(ref):
        m = RESULT_RE.search(line)
        if m:
            refrows[(float(m.group(1)), float(m.group(2)), m.group(3), m.group(4))] = dict(
                zip(names, [float(m.group(i)) for i in range(5, 13)]))
    checks.true(len(refrows) == len(rows), "reference log has %d RESULT lines" % len(rows))
    for key, ref_r in refrows.items():
        if key not in rows:
            checks.true(False, "%s of the reference log was run" % (key,))
            continue
        for n, atol in tol.items():
            col = "pf_ratio" if n == "ratio" else n
            checks.close(rows[key][col], ref_r[n], "%s: %s as in the reference log" % (key, n), atol=atol)


def check_resume(checks, cmd, env):
    p2 = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                        timeout=300)
    checks.true(p2.returncode == 0 and "running to" not in p2.stdout and "pouring" not in p2.stdout,
                "a second call resumes: nothing left to run")
