"""Helpers for USER-FLUIDBED deck tests: run lmp (serial or MPI), parse dumps and thermo output,
and collect numeric checks. Standard library only, so that tests run on a bare Debian python3.

A check script ends with ``sys.exit(checks.report())``; report() prints each failure and a closing
line "N passed, M failed" and returns the exit code (0 only if at least one check ran and none failed).
"""
import argparse
import glob
import math
import os
import re
import subprocess
import sys


def deck_args(description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--lmp", required=True, help="path of the lmp executable")
    p.add_argument("--np", type=int, default=1, help="MPI ranks")
    p.add_argument("--mpirun", default=None, help="mpirun wrapper: WRAPPER N cmd...")
    p.add_argument("--workdir", required=True, help="scratch directory for logs and dumps")
    args = p.parse_args()
    args.lmp = os.path.abspath(args.lmp)
    if args.mpirun:
        args.mpirun = os.path.abspath(args.mpirun)
    args.workdir = os.path.abspath(args.workdir)
    os.makedirs(args.workdir, exist_ok=True)
    return args


def deck_variables(deck_text):
    """numeric variables of a deck: {name: value} of every 'variable NAME index|equal VALUE' whose value is a
    plain number or a product of plain numbers and earlier variables (as ``1.5182*${d}``); the first
    definition wins, as for LAMMPS' index variables."""
    out = {}
    for line in deck_text.splitlines():
        v = line.split("#", 1)[0].split()
        if len(v) >= 4 and v[0] == "variable" and v[2] in ("index", "equal") and v[1] not in out:
            try:
                value = 1.0
                for factor in v[3].split("*"):
                    m = re.fullmatch(r"\$\{(\w+)\}|v_(\w+)", factor)
                    value *= out[m.group(1) or m.group(2)] if m else float(factor)
                out[v[1]] = value
            except (ValueError, KeyError, TypeError):
                pass
    return out


def deck_value(deck_text, command, key=None, index=None):
    """A number of a deck command: on the first line that starts with `command` (e.g. "fix cfd",
    "set type 2", "region box"), the word after keyword `key`, or the word at position `index` after
    `command`; ${name} is resolved with deck_variables."""
    variables = deck_variables(deck_text)
    for line in deck_text.splitlines():
        words = line.split("#", 1)[0].split()
        head = command.split()
        if words[:len(head)] != head:
            continue
        rest = words[len(head):]
        word = rest[rest.index(key) + 1] if key is not None else rest[index]
        m = re.fullmatch(r"\$\{(\w+)\}", word)
        return variables[m.group(1)] if m else float(word)
    raise KeyError("deck has no command '%s'" % command)


def registered_styles(pkg_dir, internal=False):
    """(kind, name) of every style a package registers: the *Style(name,Class) macros of its headers,
    e.g. ('compute', 'fluidbed/shape'). Internal styles (upper-case names, the LAMMPS convention for
    fixes that a command creates for itself, e.g. FLUIDBED_PAIR_FORCE) are left out unless internal."""
    styles = []
    for h in sorted(glob.glob(os.path.join(pkg_dir, "*.h"))):
        for kind, name in re.findall(r"^(\w+)Style\(([^,]+),", open(h).read(), re.M):
            if name.strip().isupper() and not internal:
                continue
            styles.append((kind.lower(), name.strip()))
    return styles


class LammpsRun:
    def __init__(self, returncode, output, log):
        self.returncode = returncode
        self.output = output
        self.log = log

    def errors(self):
        return [l.strip() for l in self.output.splitlines() if l.startswith("ERROR")]


def lmp_env():
    """Environment for running lmp. Sanitizer builds: Open MPI has one-off allocations it never frees
    (not a package defect)."""
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "verify_asan_link_order=0:detect_leaks=0")
    return env


def run_lmp(args, deck_text, name="in.deck", variables=None, np=None, expect_ok=True, timeout=900):
    """Write deck_text to workdir/name and run it. Returns a LammpsRun."""
    np = args.np if np is None else np
    deck = os.path.join(args.workdir, name)
    with open(deck, "w") as f:
        f.write(deck_text)
    logname = name.replace("in.", "log.", 1) if name.startswith("in.") else name + ".log"
    # no stdbuf: the project's lmp (src/lmp_main) flushes its output before an error->one() aborts MPI,
    # and the tests must see what a user with "lmp -in deck > out" sees
    cmd = [args.lmp, "-in", name, "-log", logname]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    if np > 1:
        if not args.mpirun:
            raise SystemExit("--mpirun is needed for --np > 1")
        cmd = [args.mpirun, str(np)] + cmd
    p = subprocess.run(cmd, cwd=args.workdir, env=lmp_env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=timeout)
    logpath = os.path.join(args.workdir, logname)
    log = open(logpath).read() if os.path.exists(logpath) else ""
    run = LammpsRun(p.returncode, p.stdout, log)
    if expect_ok and p.returncode != 0:
        sys.stderr.write("lmp failed (rc=%d): %s\n%s\n" % (p.returncode, " ".join(cmd), p.stdout[-4000:]))
        raise SystemExit(1)
    return run


def check_error_cases(args, checks, cases, workers=1):
    """Run each (name, deck text, expected) case: lmp must stop cleanly (rc > 0, no crash) with an ERROR
    line containing the expected substring, or one of them if expected is a tuple of alternatives.
    name is used for the input file and the messages; workers > 1 runs that many lmp at a time.
    Returns one boolean per case (all of its checks passed)."""
    import concurrent.futures

    def run_case(case):
        name, body, _ = case
        return run_lmp(args, body, "in." + name, expect_ok=False, timeout=120)

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        runs = list(pool.map(run_case, cases))
    results = []
    for (name, _, expect), run in zip(cases, runs):
        errs = run.errors()
        alternatives = expect if isinstance(expect, tuple) else (expect,)
        ok = checks.true(run.returncode > 0,  # > 0: LAMMPS stopped with an error; < 0: killed by a signal
                         "%s: lmp must fail cleanly (rc %d)" % (name, run.returncode))
        ok &= checks.true(len(errs) > 0 and any(x in e for e in errs for x in alternatives),
                          "%s: expected an ERROR containing %r, got %r" % (name, expect, errs))
        ok &= checks.true("Segmentation" not in run.output and "signal" not in run.output.lower(),
                          "%s: no crash" % name)
        results.append(ok)
    return results


def read_dump(path):
    """Parse a LAMMPS text dump (dump custom / atom). Returns a list of snapshots, each a dict with
    'timestep', 'columns', 'box' and 'atoms' (a dict id -> dict column -> float), atoms sorted by id."""
    snaps = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            natoms = int(lines[i + 3])
            box = [tuple(float(v) for v in lines[i + 5 + k].split()[:2]) for k in range(3)]
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
            cols = lines[j].split()[2:]
            atoms = {}
            for line in lines[j + 1:j + 1 + natoms]:
                vals = line.split()
                rec = {c: float(v) for c, v in zip(cols, vals)}
                atoms[int(rec["id"])] = rec
            snaps.append({"timestep": step, "columns": cols, "box": box, "atoms": dict(sorted(atoms.items()))})
            i = j + 1 + natoms
        else:
            i += 1
    return snaps


def read_vtk(path):
    """cell fields of a STRUCTURED_POINTS VTK file: name -> list of floats (vectors flattened)"""
    fields, cur, want = {}, None, 0
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "CELL_DATA":
                n = int(w[1])
            elif w[0] == "SCALARS":
                cur, want = w[1], n
                fields[cur] = []
            elif w[0] == "VECTORS":
                cur, want = w[1], 3 * n
                fields[cur] = []
            elif w[0] == "LOOKUP_TABLE":
                continue
            elif cur is not None and len(fields[cur]) < want:
                fields[cur] += [float(x) for x in w]
    return fields


def read_thermo(log_text):
    """Return a list of runs; each a dict column -> list of floats (LAMMPS thermo blocks)."""
    runs = []
    lines = log_text.splitlines()
    i = 0
    while i < len(lines):
        if re.match(r"^\s*Step\s", lines[i]):
            cols = lines[i].split()
            data = {c: [] for c in cols}
            i += 1
            while i < len(lines):
                vals = lines[i].split()
                if len(vals) != len(cols):
                    break
                try:
                    nums = [float(v) for v in vals]
                except ValueError:
                    break
                for c, v in zip(cols, nums):
                    data[c].append(v)
                i += 1
            runs.append(data)
        else:
            i += 1
    return runs


class Checks:
    def __init__(self, name):
        self.name = name
        self.passed = 0
        self.failures = []

    def true(self, cond, what):
        if cond:
            self.passed += 1
        else:
            self.failures.append(what)
        return cond

    def close(self, got, want, what, rtol=1e-9, atol=0.0):
        ok = (isinstance(got, float) or isinstance(got, int)) and math.isfinite(got) and \
            abs(got - want) <= atol + rtol * abs(want)
        return self.true(ok, "%s: got %r, want %r (rtol %g, atol %g)" % (what, got, want, rtol, atol))

    def report(self):
        for f in self.failures:
            print("FAIL [%s] %s" % (self.name, f))
        total = self.passed + len(self.failures)
        print("%s: %d passed, %d failed" % (self.name, self.passed, len(self.failures)))
        if total == 0:
            print("%s: no checks ran" % self.name)
            return 1
        return 0 if not self.failures else 1


def lammps_year(lmp):
    """Release year of an lmp executable (from the first line of `lmp -h`, e.g. "... - 4 Feb 2025"):
    for checks whose LAMMPS reference changed between the supported versions."""
    out = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, universal_newlines=True, env=lmp_env()).stdout
    # the release date, before an optional " - Update N" ("29 Sep 2021 - Update 2")
    m = re.search(r"Simulator - \d{1,2} \w+ (\d{4})\b", out)
    if not m:
        raise RuntimeError("cannot read the LAMMPS release year from '%s -h'" % lmp)
    return int(m.group(1))
