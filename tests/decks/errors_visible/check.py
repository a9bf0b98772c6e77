#!/usr/bin/env python3
"""Errors stay visible when stdout is redirected or piped (no stdbuf): the ERROR line reaches the
captured stdout and log.lammps, and so do the thermo lines printed before it, for

  - an error->one() of LAMMPS itself on rank 0 (include of a missing file after a run), which aborts MPI:
    without the project's main (src/lmp_main) the stdio buffers were lost;
  - the package's per-particle errors found on one rank (a particle outside the fluid grid; with
    2 ranks the particle is owned by rank 1), which stop every rank collectively so that rank 0 prints
    the message on the screen and in the log;
  - an error of a file rank 0 cannot write (the VTK output of fix fluidbed/cfd);
  - an error->one() of LAMMPS itself raised by rank 1 only (with 2 ranks): rank 0 never sees it, so
    src/lmp_main appends the message to rank 0's log file.

Each case runs twice: stdout to a file, and stdout to a pipe (subprocess.PIPE); stderr separately.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, lmp_env  # noqa: E402

BED = """units si
atom_style sphere
boundary f f f
comm_modify vel yes
processors * 1 1
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.25 0.5 0.3
create_atoms 1 single 0.75 0.5 0.3
set group all diameter 0.01 density 2500
timestep 1e-4
thermo_style custom step atoms
thermo 10
"""
CASES = [
    # LAMMPS' own error->one after 30 steps of thermo: the last thermo line is step 30
    ("lammps_error_one", BED + "fix n all nve/sphere\nrun 30\ninclude no_such_file.in\n",
     "Cannot open input script no_such_file.in", 30),
    # LAMMPS' own error->one found by the rank of particle 2 only (x = 0.75, beyond a wall at x = 0.7;
    # rank 1 with 2 ranks, whose messages src/lmp_main appends to rank 0's log file)
    ("lammps_error_one_rank1", BED + "fix n all nve/sphere\nrun 20\nfix w all wall/lj93 xhi 0.7 1.0 1.0 0.5\n"
     "run 10\n", "Particle on or inside fix wall surface", 20),
    # particle 2 (x = 0.75, rank 1 with 2 ranks) outside a grid that ends at x = 0.6
    ("particle_outside_grid", BED + "fix n all nve/sphere\nrun 20\n"
     "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 bounds 0 0.6 0 1 0 1\n"
     "fix d all fluidbed/drag c difelice\nrun 10\n", "particle 2 at x = 0.75 is outside the fluid grid", 20),
    ("vtk_cannot_open", BED + "fix n all nve/sphere\nrun 20\n"
     "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 vtk 5 no_such_dir/flow\n"
     "fix d all fluidbed/drag c difelice\nrun 10\n", "cannot open VTK file no_such_dir/flow", 20),
]


def last_thermo_step(text):
    last = -1
    for line in text.splitlines():
        w = line.split()
        if len(w) == 2 and w[0].isdigit() and w[1].isdigit():
            last = int(w[0])
    return last


args = deck_args(__doc__)
checks = Checks("errors_visible")
env = lmp_env()
for name, deck, expect, last_step in CASES:
    with open(os.path.join(args.workdir, "in." + name), "w") as f:
        f.write(deck)
    for mode in ("file", "pipe"):
        log = "log.%s.%s" % (name, mode)
        cmd = [args.lmp, "-in", "in." + name, "-log", log]
        if args.np > 1:
            cmd = [args.mpirun, str(args.np)] + cmd
        if mode == "file":
            out_path = os.path.join(args.workdir, "out.%s" % name)
            with open(out_path, "w") as out:
                p = subprocess.run(cmd, cwd=args.workdir, env=env, stdout=out, stderr=subprocess.PIPE,
                                   universal_newlines=True, timeout=120)
            stdout = open(out_path).read()
        else:
            p = subprocess.run(cmd, cwd=args.workdir, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=120)
            stdout = p.stdout
        logpath = os.path.join(args.workdir, log)
        logtext = open(logpath).read() if os.path.exists(logpath) else ""
        what = "%s (np %d, stdout to a %s)" % (name, args.np, mode)
        checks.true(p.returncode != 0, "%s: lmp fails (rc %d)" % (what, p.returncode))
        checks.true(any(l.startswith("ERROR") and expect in l for l in stdout.splitlines()),
                    "%s: stdout has the ERROR line %r; stdout ends %r, stderr %r" %
                    (what, expect, stdout[-300:], p.stderr[-300:]))
        checks.true(any(l.startswith("ERROR") and expect in l for l in logtext.splitlines()),
                    "%s: log.lammps has the ERROR line %r; log ends %r" % (what, expect, logtext[-300:]))
        checks.true(last_thermo_step(stdout) == last_step and last_thermo_step(logtext) == last_step,
                    "%s: the thermo lines up to step %d are in stdout and the log (got %d, %d)" %
                    (what, last_step, last_thermo_step(stdout), last_thermo_step(logtext)))
sys.exit(checks.report())
