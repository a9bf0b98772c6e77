#!/usr/bin/env python3
"""tools/fluidbed_study.py carry_save / carry_restore: the state an unfinished study needs to resume on
another machine. On a synthetic output directory (made here, bytes chosen here): an unfinished run keeps
its newest checkpoint (the older one is left out) and its text files; a finished run (DONE) and the
checkpoints of a finished pour are not carried; an unfinished pour's newest checkpoint and the poured beds
are; restore into an empty directory gives back the same bytes (restart files travel gzip-compressed), and
a restore into a directory that has a file or a finished run leaves them alone. The shape-mixing form
(carry_save with glob run files, carry_save_finished) carries the per-chunk profiles of an unfinished run
and the text files and last dump of a finished one."""
import glob
import os
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
from fluidbed_testlib import Checks  # noqa: E402
import fluidbed_study as fs  # noqa: E402

checks = Checks("tools.study_carry")


def write(path, data, age=0.0):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    t = time.time() - age
    os.utime(path, (t, t))


def read(path):
    with open(path, "rb") as f:
        return f.read()


with tempfile.TemporaryDirectory() as tmp:
    out, carry, back = (os.path.join(tmp, d) for d in ("out", "carry", "back"))
    new_ck, old_ck = os.urandom(5000), os.urandom(4000)
    series = b"# step t zbed\n100 0.001 0.2\n200 0.002 0.21\n"
    write(os.path.join(out, "AR1.0.U0.100", "run.check.a.restart"), old_ck, age=100)
    write(os.path.join(out, "AR1.0.U0.100", "run.check.b.restart"), new_ck, age=10)
    write(os.path.join(out, "AR1.0.U0.100", "run.series.txt"), series)
    write(os.path.join(out, "AR1.0.U0.100", "wall.txt"), b"0 0.002 12.5\n")
    write(os.path.join(out, "AR1.0.U0.100", "dump.run.100"), b"not carried")
    write(os.path.join(out, "AR1.0.U0.200", "run.check.a.restart"), os.urandom(3000))
    write(os.path.join(out, "AR1.0.U0.200", "run.series.txt"), series)
    write(os.path.join(out, "AR1.0.U0.200", "DONE"), b"steady True t 2.0\n")
    bed = os.urandom(7000)
    write(os.path.join(out, "packed.AR1.0.N300.restart"), bed)
    write(os.path.join(out, "pour.AR1.0.N300.check.0.restart"), os.urandom(100))  # finished pour: left out
    pour_new, pour_old = os.urandom(6000), os.urandom(6000)
    write(os.path.join(out, "pour.AR5.33.N300.check.0.restart"), pour_old, age=50)
    write(os.path.join(out, "pour.AR5.33.N300.check.1.restart"), pour_new, age=5)
    write(os.path.join(out, "log.pour.AR5.33.N300"), b"pour log\n")

    written = fs.carry_save(out, carry)
    names = sorted(os.path.relpath(w, carry) for w in written)
    want = sorted(["AR1.0.U0.100/run.check.b.restart.gz", "AR1.0.U0.100/run.series.txt", "AR1.0.U0.100/wall.txt",
                   "pour.AR5.33.N300.check.1.restart.gz", "packed.AR1.0.N300.restart.gz"])
    checks.true(names == want, "carried exactly the resumable state: %s (want %s)" % (names, want))
    checks.true(not os.path.exists(os.path.join(carry, "AR1.0.U0.200")), "a finished run is not carried")
    checks.true(os.path.exists(os.path.join(carry, "log.pour.AR5.33.N300")), "the pour log goes with the pour")
    checks.true(os.path.getsize(os.path.join(carry, "packed.AR1.0.N300.restart.gz")) > 0, "compressed bed written")

    n = fs.carry_restore(carry, back, log=lambda m: None)
    checks.true(n == 6, "restored 6 files (got %d)" % n)
    checks.true(read(os.path.join(back, "AR1.0.U0.100", "run.check.b.restart")) == new_ck,
                "the newest run checkpoint comes back byte for byte")
    checks.true(read(os.path.join(back, "AR1.0.U0.100", "run.series.txt")) == series, "the series comes back")
    checks.true(read(os.path.join(back, "pour.AR5.33.N300.check.1.restart")) == pour_new,
                "the newest pour checkpoint comes back byte for byte")
    checks.true(read(os.path.join(back, "packed.AR1.0.N300.restart")) == bed, "the poured bed comes back")
    checks.true(fs.latest_checkpoint(os.path.join(back, "AR1.0.U0.100")) ==
                os.path.join(back, "AR1.0.U0.100", "run.check.b.restart"), "the runner resumes from it")

    # a second machine that already has a newer series and a finished copy of the run keeps them
    other = os.path.join(tmp, "other")
    write(os.path.join(other, "AR1.0.U0.100", "run.series.txt"), b"# newer\n")
    n = fs.carry_restore(carry, other, log=lambda m: None)
    checks.true(read(os.path.join(other, "AR1.0.U0.100", "run.series.txt")) == b"# newer\n",
                "an existing file is not overwritten")
    done_dir = os.path.join(tmp, "done")
    write(os.path.join(done_dir, "AR1.0.U0.100", "DONE"), b"steady True\n")
    fs.carry_restore(carry, done_dir, log=lambda m: None)
    checks.true(not os.path.exists(os.path.join(done_dir, "AR1.0.U0.100", "run.check.b.restart")),
                "a run finished on this machine is left alone")
    checks.true(fs.carry_restore(os.path.join(tmp, "none"), back) == 0, "no carry directory: nothing restored")

    # the shape-mixing form: run files as glob patterns, and the finished runs' text files and last dump
    out2, carry2, back2 = (os.path.join(tmp, d) for d in ("out2", "carry2", "back2"))
    prof = {"run.profile.0.txt": b"# p0\n", "run.profile.300.txt": b"# p300\n"}
    for f, b in prof.items():
        write(os.path.join(out2, "AR0.5.U2.400.mns.mixed", f), b)
    write(os.path.join(out2, "AR0.5.U2.400.mns.mixed", "run.check.a.restart"), new_ck)
    write(os.path.join(out2, "AR0.5.U2.400.mns.mixed", "run.series.txt"), series)
    done_run = os.path.join(out2, "AR1.0.U2.400.mns.mixed")
    dump_last, dump_old = b"ITEM: TIMESTEP\n700\n", b"ITEM: TIMESTEP\n50\n"
    for f, b in (("run.series.txt", series), ("wall.txt", b"0 1 60\n"), ("DONE", b"steady True t 7\n"),
                 ("log.123", b"Loop time\n"), ("run.profile.0.txt", b"# p\n"), ("run.dump.700", dump_last),
                 ("run.dump.50", dump_old), ("run.check.end.restart", os.urandom(100))):
        write(os.path.join(done_run, f), b)
    w2 = fs.carry_save(out2, carry2, run_files=("run.series.txt", "run.profile.*.txt"))
    w2 += fs.carry_save_finished(out2, carry2)
    names = sorted(os.path.relpath(w, carry2) for w in w2)
    want = sorted(["AR0.5.U2.400.mns.mixed/run.check.a.restart.gz", "AR0.5.U2.400.mns.mixed/run.series.txt",
                   "AR0.5.U2.400.mns.mixed/run.profile.0.txt", "AR0.5.U2.400.mns.mixed/run.profile.300.txt",
                   "AR1.0.U2.400.mns.mixed/run.series.txt", "AR1.0.U2.400.mns.mixed/wall.txt",
                   "AR1.0.U2.400.mns.mixed/DONE", "AR1.0.U2.400.mns.mixed/log.123",
                   "AR1.0.U2.400.mns.mixed/run.profile.0.txt", "AR1.0.U2.400.mns.mixed/run.dump.700.gz"])
    checks.true(names == want, "glob run files and the finished run's text files and last dump only: %s (want %s)"
                % (names, want))
    fs.carry_restore(carry2, back2, log=lambda m: None)
    checks.true(read(os.path.join(back2, "AR1.0.U2.400.mns.mixed", "run.dump.700")) == dump_last and
                os.path.exists(os.path.join(back2, "AR1.0.U2.400.mns.mixed", "DONE")),
                "a finished run comes back with its DONE and its last dump, byte for byte")
    checks.true(read(os.path.join(back2, "AR0.5.U2.400.mns.mixed", "run.profile.300.txt")) == prof["run.profile.300.txt"],
                "the per-chunk profiles of an unfinished run come back")

    # another checkpoint naming (the layer-inversion heights runs: restart.<step>, the highest step newest):
    # carry_save takes the run's checkpoint from the given function
    out3, carry3 = os.path.join(tmp, "out3"), os.path.join(tmp, "carry3")
    ck_new = os.urandom(2000)
    write(os.path.join(out3, "U01.00cm", "restart.100"), os.urandom(2000), age=1)  # newer by time, older by step
    write(os.path.join(out3, "U01.00cm", "restart.200"), ck_new, age=60)
    write(os.path.join(out3, "U01.00cm", "heights.0.txt"), series)

    def by_step(d):
        rs = [(int(q.rsplit(".", 1)[1]), q) for q in glob.glob(os.path.join(d, "restart.*"))]
        return max(rs)[1] if rs else None
    w3 = fs.carry_save(out3, carry3, run_glob="U*cm", run_files=("heights.*.txt",), checkpoint=by_step)
    names = sorted(os.path.relpath(w, carry3) for w in w3)
    checks.true(names == ["U01.00cm/heights.0.txt", "U01.00cm/restart.200.gz"],
                "checkpoint=function: the run's chosen restart and its text (%s)" % names)
    checks.true(fs.carry_save(out3, os.path.join(tmp, "carry4"), run_glob="U*cm", run_files=()) == [],
                "the default checkpoint (run.check.*.restart) finds none there")

    # saving a carry again over unchanged files writes the same bytes (no name or time in the gzip
    # header), so that a refreshed carry changes nothing in git
    out6 = os.path.join(tmp, "out6")
    write(os.path.join(out6, "AR1.0.U2.400", "run.check.a.restart"), os.urandom(3000))
    write(os.path.join(out6, "AR1.0.U2.400", "run.series.txt"), series)
    c6a, c6b = os.path.join(tmp, "carry6a"), os.path.join(tmp, "carry6b")
    fs.carry_save(out6, c6a)
    time.sleep(1.1)
    os.utime(os.path.join(out6, "AR1.0.U2.400", "run.check.a.restart"))
    fs.carry_save(out6, c6b)
    ga = read(os.path.join(c6a, "AR1.0.U2.400", "run.check.a.restart.gz"))
    gb = read(os.path.join(c6b, "AR1.0.U2.400", "run.check.a.restart.gz"))
    checks.true(ga == gb, "the same checkpoint gives the same .gz bytes a second later (%d, %d bytes)" % (len(ga), len(gb)))

    # a finished run whose series ends before the time in its DONE (seen once: a 0.45 s series beside
    # "steady True t 5.0000"): done_mismatch names it, run_resumable does not call it done, and a run whose
    # series reaches DONE's time is fine
    d5 = os.path.join(tmp, "out5", "AR0.25.U1.600")
    rows = "".join("%d %.6f 1.6 0.1\n" % (i * 1000, i * 0.01) for i in range(46))
    write(os.path.join(d5, "run.series.txt"), ("# step t U0 M\n" + rows).encode())
    write(os.path.join(d5, "DONE"), b"steady True t 5.0000\n")
    checks.true(fs.done_time(d5) == 5.0, "done_time reads DONE's t (%s)" % fs.done_time(d5))
    msg = fs.done_mismatch(d5)
    checks.true(msg is not None and "5.0000" in msg and "0.4500" in msg,
                "done_mismatch: DONE at 5 s, series to 0.45 s (%s)" % msg)
    said = []
    state = fs.run_resumable(d5, lambda *a: None, lambda s: (True, s.t_end), 10.0, 1.0, 1.0, said.append, "AR0.25")
    checks.true(state == "inconsistent" and said and "incomplete" in said[0],
                "run_resumable: such a run is 'inconsistent', not 'done' (%s, %s)" % (state, said))
    write(os.path.join(d5, "DONE"), b"steady True t 0.4500\n")
    checks.true(fs.done_mismatch(d5) is None, "a series that reaches DONE's time is consistent")
    os.remove(os.path.join(d5, "DONE"))
    checks.true(fs.done_mismatch(d5) is None and fs.done_time(d5) is None, "no DONE: no mismatch")

sys.exit(checks.report())
