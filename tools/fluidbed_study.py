"""Shared machinery of the resumable study runners (examples/*/study.py): run LAMMPS decks in chunks from
their latest checkpoint until a steadiness criterion or tmax, read the appended time series deduplicated
by step, account wall time per simulated second, and publish the small results (CSV, plots, series) to
the example's results/ directory. Standard library only.

A run lives in its own directory d with the files of the deck's `label` (default "run"):
  run.series.txt          fix print ... append, with a title line "# step t name name ..." (column names)
  run.check.{a,b}.restart the deck's `restart N a b` checkpoints; the newest non-empty one is resumed
  wall.txt                one line per chunk: t_from t_to wall_seconds
  DONE                    written when the run is finished (steady or tmax); a finished run is skipped
"""
import glob
import math
import os
import shutil
import subprocess
import time

repo = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
STARTED = time.time()  # the wall-time budget of a study counts from its start (this module's import)


def budget_used(budget):
    """True when a study's wall-time budget (seconds since it started; 0: none) is used up."""
    return budget > 0 and time.time() - STARTED > budget


def lmp_path(lmp=None):
    return lmp or os.environ.get("FLUIDBED_LMP") or os.path.join(repo, "build", "lmp")


def lmp_cmd(lmp, np_):
    """The command prefix that runs lmp on np_ MPI ranks (FLUIDBED_MPIRUN or tools/build/mpirun.sh)."""
    lmp = lmp_path(lmp)
    if np_ > 1:
        return [os.environ.get("FLUIDBED_MPIRUN") or os.path.join(repo, "tools", "build", "mpirun.sh"), str(np_), lmp]
    return [lmp]


def tool_path(lmp=None):
    return os.environ.get("FLUIDBED_TOOL") or os.path.join(os.path.dirname(lmp_path(lmp)), "fluidbed-tool")


def read_series(path):
    """(column names, rows) of a fix print series. Rows are deduplicated by step (a resumed run rewrites the
    rows after its checkpoint; the last one wins) and sorted; the names come from the last title line."""
    names, rows = [], {}
    if not os.path.exists(path):
        return names, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                names = line[1:].split()
                continue
            v = line.split()
            if not v:
                continue
            try:
                rows[int(v[0])] = [float(x) for x in v]
            except ValueError:
                continue
    return names, [rows[k] for k in sorted(rows)]


class Series:
    """Columns of a deduplicated series by name: s["M"] is a list, s.window(t0, t1) the rows in (t0, t1]."""

    def __init__(self, path, tcol="t"):
        self.names, self.rows = read_series(path)
        self.tcol = tcol

    def __bool__(self):
        return bool(self.rows)

    def col(self, name, rows=None):
        i = self.names.index(name)
        return [r[i] for r in (self.rows if rows is None else rows) if len(r) > i]

    __getitem__ = col

    @property
    def t_end(self):
        return self.rows[-1][self.names.index(self.tcol)] if self.rows else 0.0

    def window(self, t0, t1):
        i = self.names.index(self.tcol)
        return [r for r in self.rows if t0 < r[i] <= t1 + 1e-9]


def mean(x):
    x = [v for v in x if math.isfinite(v)]
    return sum(x) / len(x) if x else float("nan")


def sd(x):
    x = [v for v in x if math.isfinite(v)]
    if len(x) < 2:
        return float("nan")
    m = mean(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))


def umf_from_curve(pts, plateau=None):
    """U_mf: the packed-bed branch dp/W = a U + b U^2 (Ergun's form, least squares through the origin over the
    points with dp/W < 0.9 below the first point that reaches 0.97) meets the fluidized plateau: the mean dp/W
    of the points from that first one on, or the given plateau (e.g. 1, the bed weight, where the fluidized
    points are transients). None if either branch has fewer than 2 points."""
    pts = sorted(pts)
    first = next((u for u, y in pts if y >= 0.97), None)
    if first is None:
        return None
    fixed = [(u, y) for u, y in pts if y < 0.9 and u < first]  # the packed branch: below the first plateau point
    if len(fixed) < 2:
        return None
    if plateau is None:
        plateau = mean([y for u, y in pts if u >= first])
    s11 = sum(u ** 2 for u, _ in fixed)
    s12 = sum(u ** 3 for u, _ in fixed)
    s22 = sum(u ** 4 for u, _ in fixed)
    r1 = sum(u * y for u, y in fixed)
    r2 = sum(u * u * y for u, y in fixed)
    det = s11 * s22 - s12 * s12
    a = (r1 * s22 - r2 * s12) / det
    b = (s11 * r2 - s12 * r1) / det
    if abs(b) < 1e-12:
        return plateau / a
    disc = a * a + 4 * b * plateau
    if disc < 0:
        return None
    return (-a + math.sqrt(disc)) / (2 * b)


def ergun_dpdz(u0, eps, d, mu, rho):
    """Ergun (1952) pressure gradient, Pa/m, of a packed bed of voidage eps and particle diameter d at the
    superficial velocity u0: 150 mu u0 (1 - eps)^2 / (eps^3 d^2) + 1.75 rho u0^2 (1 - eps) / (eps^3 d)."""
    return 150 * mu * u0 * (1 - eps) ** 2 / (eps ** 3 * d * d) + 1.75 * rho * u0 * u0 * (1 - eps) / (eps ** 3 * d)


def material(pot):
    """{name: value} of the plain-number variables of potentials/<pot> (rhop, dv, rhof, muf, ...)."""
    out = {}
    with open(os.path.join(repo, "potentials", pot)) as f:
        for line in f:
            v = line.split("#", 1)[0].split()
            if len(v) >= 4 and v[0] == "variable" and v[2] == "equal":
                try:
                    out[v[1]] = float(v[3])
                except ValueError:
                    pass
    return out


def sphericity(ar):
    """Wadell sphericity of a spheroid of aspect ratio ar (closed-form surface)."""
    if abs(ar - 1) < 1e-12:
        return 1.0
    r = 1.0 / ar ** (1.0 / 3.0)  # equatorial radius of a volume-equivalent spheroid of unit equivalent radius
    a = ar * r
    if ar < 1:
        e = math.sqrt(1 - a * a / (r * r))
        S = 2 * math.pi * r * r * (1 + (1 - e * e) / e * math.atanh(e))
    else:
        e = math.sqrt(1 - r * r / (a * a))
        S = 2 * math.pi * r * r * (1 + a / (r * e) * math.asin(e))
    return 4 * math.pi / S


def steady_by(series, name, tmin, window, tol, relative=False):
    """(steady, t): t >= tmin and the means of column `name` over the last two windows differ by at most tol
    (relative to the last mean with relative=True)."""
    if not series:
        return False, 0.0
    t = series.t_end
    if t < tmin - 1e-9:
        return False, t
    a = series.col(name, series.window(t - 2 * window, t - window))
    b = series.col(name, series.window(t - window, t))
    if len(a) < 3 or len(b) < 3:
        return False, t
    d = abs(mean(b) - mean(a))
    return (d <= tol * abs(mean(b)) if relative else d <= tol), t


def latest_checkpoint(d, label="run"):
    c = [p for p in glob.glob(os.path.join(d, label + ".check.*.restart")) if os.path.getsize(p) > 0]
    return max(c, key=os.path.getmtime) if c else None


def wall_accounting(d):
    """(wall seconds, simulated seconds) summed over the chunks in d/wall.txt."""
    wall = simt = 0.0
    p = os.path.join(d, "wall.txt")
    if os.path.exists(p):
        for line in open(p):
            v = line.split()
            if len(v) >= 3:
                simt += float(v[1]) - float(v[0])
                wall += float(v[2])
    return wall, simt


def log_cost(paths):
    """(wall s, CPU s, particle-steps) of the runs in LAMMPS logs: each "Loop time" line with the "% CPU use"
    line that follows it (a run of 0 steps has none; the CPU time is what a run costs on a shared machine)."""
    import re
    wall = cpu = psteps = 0.0
    loop = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
    use = re.compile(r"^(\S+)% CPU use")
    for p in paths:
        if not os.path.exists(p):
            continue
        pending = None
        for line in open(p):
            m = loop.match(line)
            if m:
                pending = m.groups()
                continue
            m = use.match(line)
            if m and pending:
                lt, nproc, steps, atoms = pending
                wall += float(lt)
                cpu += float(lt) * float(m.group(1)) / 100.0 * int(nproc)
                psteps += int(steps) * int(atoms)
                pending = None
    return wall, cpu, psteps


def run_once(cmd, cwd, screen, log=None):
    """Run a command into cwd/screen (appended); raise with the tail of the screen on failure."""
    with open(os.path.join(cwd, screen), "a") as so:
        p = subprocess.run(cmd, cwd=cwd, stdout=so, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        tail = open(os.path.join(cwd, screen)).read()[-2000:]
        raise RuntimeError("%s failed (exit %d) in %s:\n%s" % (" ".join(cmd[:3]), p.returncode, cwd, tail))


def run_resumable(d, make_cmd, is_steady, tmax, tmin, chunk, log, name, budget=0.0, label="run",
                  first_chunk_to=0.0, tcol="t"):
    """Advance the run in directory d chunk by chunk until is_steady(Series) or tmax.
    make_cmd(checkpoint or None, tend, logfile) returns the LAMMPS command of one chunk (the deck resumes from
    the checkpoint, or starts from its initial state when None); a chunk ends at t + chunk, or at
    first_chunk_to if that is later. Returns "done" (finished, now or before), "budget" (the study's
    wall-time budget, counted from its start, is used up before the next chunk: run the study again to
    resume) or "inconsistent" (DONE, but the series ends before DONE's time: done_mismatch). tcol: the series' time column."""
    os.makedirs(d, exist_ok=True)
    done = os.path.join(d, "DONE")
    series = os.path.join(d, label + ".series.txt")
    if os.path.exists(done):
        bad = done_mismatch(d, label, tcol)
        if bad:
            log("%s: %s" % (name, bad))
            return "inconsistent"
        return "done"
    while True:
        s = Series(series, tcol)
        ok, t = is_steady(s)
        if ok or t >= tmax - 1e-9:
            with open(done, "w") as f:
                f.write("steady %s t %.4f\n" % (ok, t))
            log("%s: %s at t = %.3f s" % (name, "steady" if ok else "tmax reached", t))
            return "done"
        if budget_used(budget):
            log("%s: wall-time budget reached, stopping (run again to resume)" % name)
            return "budget"
        ck = latest_checkpoint(d, label)
        tend = min(tmax, max(first_chunk_to, t + chunk))
        log("%s: running to t = %.3f s (from %s)" % (name, tend, "checkpoint" if ck else "the initial bed"))
        cmd = make_cmd(ck, tend, os.path.join(d, "log.%d" % int(time.time() * 1000)))
        t1 = time.time()
        run_once(cmd, d, "screen.txt")
        t_new = Series(series, tcol).t_end
        with open(os.path.join(d, "wall.txt"), "a") as f:
            f.write("%.6g %.6g %.3f\n" % (t, t_new, time.time() - t1))
        if t_new <= t + 1e-12:
            raise RuntimeError("%s: the chunk to t = %g made no progress (see %s/screen.txt)" % (name, tend, d))


def done_time(d):
    """The simulated time that run_resumable wrote into d/DONE ("steady <bool> t <time>"), or None."""
    try:
        words = open(os.path.join(d, "DONE")).read().split()
        return float(words[words.index("t") + 1])
    except (OSError, ValueError, IndexError):
        return None


def done_mismatch(d, label="run", tcol="t", tol=1e-3, t_series=None):
    """A finished run whose series ends before the time its DONE records (a series replaced by an older
    copy, a truncated file): the message saying so, else None. Such a run must not be reduced: its last
    window would be that of another time. t_series: the series' last time if the caller has read it (else
    the series is read here)."""
    t_done = done_time(d)
    if t_done is None:
        return None
    if t_series is None:
        s = Series(os.path.join(d, label + ".series.txt"), tcol)
        t_series = s.t_end if s else 0.0
    if t_series < t_done - tol:
        return ("DONE records t = %.4f s but %s.series.txt ends at t = %.4f s: the series is incomplete; "
                "the run is left out (delete %s to run it again)" % (t_done, label, t_series, d))
    return None


def write_csv(path, rows, keys=None):
    import csv
    if not rows:
        return
    keys = keys or list(rows[0].keys())
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else ("" if v is None else v)) for k, v in r.items()})


def publish(out, dest, run_glob, run_files, top_patterns=("*.csv", "*.png", "log.pour*"), extra_glob=None):
    """Copy the small results of out/ to dest/ (committed): the top-level files matching top_patterns, and
    for every run directory out/<run_glob> the listed run_files; dumps and restart files stay in out/."""
    os.makedirs(dest, exist_ok=True)
    for pat in top_patterns:
        for f in glob.glob(os.path.join(out, pat)):
            shutil.copy2(f, dest)
    for d in glob.glob(os.path.join(out, run_glob)):
        if not os.path.isdir(d):
            continue
        sub = os.path.join(dest, os.path.basename(d))
        os.makedirs(sub, exist_ok=True)
        files = [os.path.join(d, f) for f in run_files] + (glob.glob(os.path.join(d, extra_glob)) if extra_glob else [])
        for f in files:
            if os.path.exists(f):
                shutil.copy2(f, sub)


def write_ci_log(path, header, result_lines, lammps_logs, base):
    """The CI run as one log in LAMMPS' log.<date>.<input>.g++.<np> convention: the RESULT lines, then the
    LAMMPS logs. A copy in the example's reference/ is the regression guard of the test suite."""
    with open(path, "w") as f:
        f.write(header.rstrip() + "\n")
        for line in result_lines:
            f.write(line.rstrip() + "\n")
        for lg in lammps_logs:
            if os.path.exists(lg):
                f.write("\n# ---- %s\n" % os.path.relpath(lg, base))
                f.write(open(lg).read())


def read_profile_blocks(path):
    """Blocks of a fix ave/chunk file: [(step, [[chunk, coord, count, v1, v2, ...], ...]), ...]."""
    blocks = []
    if not os.path.exists(path):
        return blocks
    cur, left = None, 0
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = line.split()
        if left == 0:
            cur = (int(v[0]), [])
            left = int(v[1])
            blocks.append(cur)
        else:
            cur[1].append([float(x) for x in v])
            left -= 1
    return blocks


def fmt_ar(ar):
    """1.0 -> "1.0", 0.25 -> "0.25", 3.5 -> "3.5" (the AR tag of file names)."""
    s = "%g" % ar
    return s + ".0" if "." not in s else s


def make_logger(tag):
    def log(msg):
        print("[%s] %s" % (tag, msg), flush=True)
    return log


# ---- carrying unfinished runs across machines ---------------------------------------------------------------
# A study outlives one session, and a session's machine may be new: output/ (git-ignored) is then gone. The
# carry directory (committed, examples/<study>/carry/<mode>/) keeps what an unfinished study needs to resume:
# the newest checkpoint of every unfinished run with its text files, the newest checkpoint of an unfinished
# pour, and the poured beds the unfinished runs start from. Restart files are stored gzip-compressed.
CARRY_RUN_FILES = ("run.series.txt", "run.orient.txt", "run.profile.txt", "wall.txt")


def _gz_copy(src, dst):
    """src gzip-compressed to dst.gz, the same bytes for the same content (no name or time in the gzip header),
    so that a carry saved again over unchanged files changes nothing in git"""
    import gzip
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    with open(src, "rb") as fi, open(dst + ".gz", "wb") as raw, \
            gzip.GzipFile(filename="", mode="wb", fileobj=raw, compresslevel=6, mtime=0) as fo:
        shutil.copyfileobj(fi, fo)


def carry_save(out, carry, run_glob="AR*", run_files=CARRY_RUN_FILES, pour_glob="pour.*.check.*.restart",
               bed_glob="packed.*.restart", checkpoint=latest_checkpoint):
    """Write out/'s unfinished state to carry/ (replacing what carry/ held): the newest checkpoint and the text
    files of every unfinished run, the newest checkpoint of every pour without its poured bed, and every poured
    bed (runs not started yet start from them). checkpoint(d): the file a run in d continues from (None: none).
    Returns the list of files written."""
    if os.path.isdir(carry):
        shutil.rmtree(carry)
    written = []

    def carry_gz(src, sub=""):
        dst = os.path.join(carry, sub, os.path.basename(src))
        _gz_copy(src, dst)
        written.append(dst + ".gz")

    for d in sorted(glob.glob(os.path.join(out, run_glob))):
        if not os.path.isdir(d) or os.path.exists(os.path.join(d, "DONE")):
            continue
        sub = os.path.basename(d)
        ck = checkpoint(d)
        if ck:
            carry_gz(ck, sub)
        for f in run_files:  # names, or glob patterns (run.profile.*.txt: one file per chunk)
            for p in sorted(glob.glob(os.path.join(d, f))):
                os.makedirs(os.path.join(carry, sub), exist_ok=True)
                shutil.copy2(p, os.path.join(carry, sub))
                written.append(os.path.join(carry, sub, os.path.basename(p)))
    poured = {os.path.basename(p) for p in glob.glob(os.path.join(out, bed_glob))}
    stems = {os.path.basename(p).split(".check.")[0] for p in glob.glob(os.path.join(out, pour_glob))}
    for stem in sorted(stems):  # the newest checkpoint of each pour that has not finished
        if any(b.startswith(stem.replace("pour.", "packed.", 1) + ".") for b in poured):
            continue
        ck = latest_checkpoint(out, stem)
        if ck:
            carry_gz(ck)
    for p in sorted(glob.glob(os.path.join(out, bed_glob))):
        carry_gz(p)
    for p in glob.glob(os.path.join(out, "log.pour.*")):  # the pour logs go with the pours and beds
        if os.path.isdir(carry):
            shutil.copy2(p, carry)
    return written


def carry_save_finished(out, carry, run_glob="AR*", files=("run.series.txt", "wall.txt", "DONE"),
                        globs=("run.profile.*.txt", "log.*"), last_dump="run.dump.*"):
    """Add the finished runs of out/ to carry/ (after carry_save): their text files (series, profiles,
    LAMMPS logs for the cost accounting, DONE) and their last dump (gzip; the snapshots), so that the
    analysis of a new machine still has every run. Returns the list of files written."""
    written = []
    for d in sorted(glob.glob(os.path.join(out, run_glob))):
        if not (os.path.isdir(d) and os.path.exists(os.path.join(d, "DONE"))):
            continue
        sub = os.path.join(carry, os.path.basename(d))
        os.makedirs(sub, exist_ok=True)
        for p in [os.path.join(d, f) for f in files] + [q for g in globs for q in glob.glob(os.path.join(d, g))]:
            if os.path.isfile(p):
                shutil.copy2(p, sub)
                written.append(os.path.join(sub, os.path.basename(p)))
        dumps = [p for p in glob.glob(os.path.join(d, last_dump)) if p.rsplit(".", 1)[1].isdigit()]
        if dumps:
            last = max(dumps, key=lambda p: int(p.rsplit(".", 1)[1]))
            _gz_copy(last, os.path.join(sub, os.path.basename(last)))
            written.append(os.path.join(sub, os.path.basename(last)) + ".gz")
    return written


def carry_restore(carry, out, log=print):
    """Copy carry/ into out/ where out/ lacks the file (restart files gunzipped); a run already finished
    in out/ (DONE) is left alone. Returns the number of files restored."""
    import gzip
    n = 0
    if not os.path.isdir(carry):
        return 0
    for root, _, files in os.walk(carry):
        rel = os.path.relpath(root, carry)
        dst_dir = os.path.normpath(os.path.join(out, rel))
        if rel != "." and os.path.exists(os.path.join(dst_dir, "DONE")):
            continue
        for f in files:
            src = os.path.join(root, f)
            dst = os.path.join(dst_dir, f[:-3] if f.endswith(".gz") else f)
            if os.path.exists(dst):
                continue
            os.makedirs(dst_dir, exist_ok=True)
            if f.endswith(".gz"):
                with gzip.open(src, "rb") as fi, open(dst, "wb") as fo:
                    shutil.copyfileobj(fi, fo)
            else:
                shutil.copy2(src, dst)
            n += 1
    if n:
        log("restored %d files of unfinished runs from %s" % (n, carry))
    return n
