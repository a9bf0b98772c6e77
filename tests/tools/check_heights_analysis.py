#!/usr/bin/env python3
"""examples/layer-inversion/heights.py --analyse: the mean-height measure's reduction, on synthetic run
directories made here (values chosen here, not produced by the code under test).

Four runs of rong2014 at U0 = 0.6, 1.0, 1.2 and 1.5 cm/s, 2 s of rows every 0.01 s with H_max = 10 mm, a
constant H_S and H_L per run (the plateau) except a first transient second, and a bottom layer of the
small beads at 0.6 and 1.0 cm/s, none at 1.2 cm/s, of the large particles at 1.5 cm/s. Expected, by hand:
  * windows of 0.25 s: 8 per run; D = (H_L - H_S)/H_max of the last window = +0.10, +0.02, -0.01, -0.10;
  * the plateau test (tmin 1 s, tol 0.01) holds for every run (the last two windows are equal);
  * U_inv = where D crosses 0, between 1.0 (D +0.02) and 1.2 cm/s (D -0.01):
    1.0 + 0.2 * 0.02/0.03 = 1.13333 cm/s, with a half-range of 0 (the window before has the same D);
  * the bottom species changes between 1.0 and 1.5 cm/s (the run without a bottom layer is skipped);
    h_BN/h_T = 0.3 / 0.2 / 0 / 0.25 (h_BN / H);
  * a run whose heights move by 0.2 mm per window after tmin has no plateau.
"""
import csv
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from fluidbed_testlib import Checks  # noqa: E402

repo = os.path.abspath(os.path.join(here, "..", ".."))
tool = os.path.abspath(sys.argv[1])
checks = Checks("tools.heights_analysis")
HEADER = ("# Time-averaged data for fix segseries\n# TimeStep v_t c_seg[1] c_seg[2] c_seg[3] c_seg[4] c_seg[5] "
          "c_seg[6] c_seg[7] c_seg[8] c_seg[11] c_seg[12] c_zmax\n")
dt = 4.455e-6
# U0 (m/s) -> (H_S mm, H_L mm, h_BN mm, bottom species, drift of both heights per s after 1 s, mm)
RUNS = {0.006: (4.5, 5.5, 3.0, 1, 0.0), 0.010: (4.9, 5.1, 2.0, 1, 0.0), 0.012: (5.05, 4.95, 0.0, 0, 0.0),
        0.015: (5.5, 4.5, 2.5, 2, 0.0)}


def write_run(d, zs, zl, hbn, bottom, drift):
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "heights.0.txt"), "w") as f:
        f.write(HEADER)
        for k in range(0, 201):
            t = 0.01 * k
            step = int(round(t / dt))
            if t <= 1.0:  # transient: from the mixed start (both at 5 mm) to the plateau
                s, l = 5.0 + (zs - 5.0) * t, 5.0 + (zl - 5.0) * t
            else:
                s, l = zs + drift * (t - 1.0), zl - drift * (t - 1.0)
            H = 10.0
            f.write("%d %.6f %.6e %.6e 0 %d %.6e %.6e %.6f %.6f 0 0 %.6e\n" % (
                step, t, 1e-3 * H, 1e-3 * hbn, bottom, 1e-3 * s, 1e-3 * l, s / H, l / H, 1e-3 * H))
    open(os.path.join(d, "DONE"), "w").write("steady True t 2.0\n")


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "heights")
    for u, spec in RUNS.items():
        write_run(os.path.join(out, "rong2014", "U%05.2fcm" % (100 * u)), *spec)
    env = dict(os.environ, FLUIDBED_LMP=tool, FLUIDBED_TOOL=tool, MPLBACKEND="Agg")
    cmd = [sys.executable, os.path.join(repo, "examples", "layer-inversion", "heights.py"), "--analyse", "--out", out,
           "--u0", ",".join("%g" % u for u in RUNS), "--tmin", "1.0", "--window", "0.25", "--tol", "0.01"]
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       timeout=300)
    print(p.stdout[-2500:])
    checks.true(p.returncode == 0, "heights.py --analyse exits 0 (%d)" % p.returncode)
    wins = list(csv.DictReader(open(os.path.join(out, "heights_windows.csv"))))
    checks.true(len(wins) == 4 * 8, "8 windows of 0.25 s per run (%d rows)" % len(wins))
    summ = {round(float(r["U0_m_s"]), 4): r for r in csv.DictReader(open(os.path.join(out, "heights_summary.csv")))}
    for u, (zs, zl, hbn, bottom, _) in RUNS.items():
        r = summ.get(round(u, 4))
        checks.true(r is not None, "summary row for U0 %g" % u)
        if not r:
            continue
        checks.close(float(r["D"]), (zl - zs) / 10.0, "U0 %g: D of the last window" % u, rtol=1e-5, atol=1e-7)
        checks.close(float(r["zS_norm"]), zs / 10.0, "U0 %g: H_S/H_max" % u, rtol=1e-5)
        checks.close(float(r["hBN_over_hT"]), hbn / 10.0, "U0 %g: h_BN/h_T" % u, rtol=1e-5)
        checks.true(int(float(r["bottom_species"])) == bottom, "U0 %g: bottom species %d" % (u, bottom))
        checks.true(r["plateau"] == "True", "U0 %g: plateau found" % u)
    inv = list(csv.DictReader(open(os.path.join(out, "heights_inversion.csv"))))
    checks.true(len(inv) == 1, "one inversion row")
    if inv:
        checks.close(float(inv[0]["U_inv_heights_m_s"]), 0.010 + 0.002 * 0.02 / 0.03, "U_inv where D crosses 0",
                     rtol=1e-4)
        checks.close(float(inv[0]["halfrange_m_s"]), 0.0, "its half-range (the two last windows agree)", atol=1e-7)
        checks.true(inv[0]["bottom_species_swap_between_m_s"] == "0.01-0.015",
                    "bottom species swaps between 1.0 and 1.5 cm/s (%s)" % inv[0]["bottom_species_swap_between_m_s"])
    for f in ("heights_vs_time.png", "heights_vs_u0.png"):
        checks.true(os.path.exists(os.path.join(out, f)), "%s written" % f)

    # a call for one velocity (and the default law) still analyses every run of the output: the other three
    # velocities, and another law's runs found on disk (its name from the LAW file of its directory)
    for u, (zs, zl) in {0.008: (4.7, 5.3), 0.012: (5.2, 4.8)}.items():
        write_run(os.path.join(out, "yin-sundaresan", "U%05.2fcm" % (100 * u)), zs, zl, 1.0, 1, 0.0)
    open(os.path.join(out, "yin-sundaresan", "LAW"), "w").write("yin-sundaresan\n")
    cmd1 = cmd[:cmd.index("--u0") + 1] + ["0.006"] + cmd[cmd.index("--u0") + 2:]
    p1 = subprocess.run(cmd1, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                        timeout=300)
    checks.true(p1.returncode == 0, "heights.py --analyse --u0 0.006 exits 0 (%d)" % p1.returncode)
    summ1 = list(csv.DictReader(open(os.path.join(out, "heights_summary.csv"))))
    keys = sorted((r["law"], round(float(r["U0_m_s"]), 4)) for r in summ1)
    checks.true(keys == sorted([("rong2014", round(u, 4)) for u in RUNS] + [("yin-sundaresan", 0.008),
                                                                             ("yin-sundaresan", 0.012)]),
                "a call for one velocity keeps every run of the output in the summary (%s)" % keys)
    inv1 = {r["law"]: r for r in csv.DictReader(open(os.path.join(out, "heights_inversion.csv")))}
    checks.true(sorted(inv1) == ["rong2014", "yin-sundaresan"], "an inversion row per law on disk (%s)" % sorted(inv1))
    if "rong2014" in inv1 and "yin-sundaresan" in inv1:
        checks.close(float(inv1["rong2014"]["U_inv_heights_m_s"]), 0.010 + 0.002 * 0.02 / 0.03,
                     "rong2014's U_inv unchanged by the narrower call", rtol=1e-4)
        checks.close(float(inv1["yin-sundaresan"]["U_inv_heights_m_s"]), 0.008 + 0.004 * 0.06 / 0.10,
                     "yin-sundaresan: D +0.06 at 0.8, -0.04 at 1.2 cm/s: U_inv 0.8 + 0.4 x 0.6 cm/s", rtol=1e-4)

    # a drifting run: 0.8 mm/s on each height after 1 s, i.e. D changes by 0.016 per window > tol
    out2 = os.path.join(tmp, "drift")
    write_run(os.path.join(out2, "rong2014", "U00.60cm"), 4.5, 5.5, 3.0, 1, 0.8)
    cmd2 = [sys.executable, os.path.join(repo, "examples", "layer-inversion", "heights.py"), "--analyse", "--out", out2,
            "--u0", "0.006", "--tmin", "1.0", "--window", "0.25", "--tol", "0.01"]
    p2 = subprocess.run(cmd2, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                        timeout=300)
    s2 = list(csv.DictReader(open(os.path.join(out2, "heights_summary.csv")))) if p2.returncode == 0 else []
    checks.true(len(s2) == 1 and s2[0]["plateau"] == "False", "a drifting run has no plateau")
    if s2:
        checks.close(float(s2[0]["D"]) - float(s2[0]["D_prev"]), -2 * 0.8 * 0.25 / 10.0,
                     "its D moves by -2 x 0.8 mm/s x 0.25 s / 10 mm per window", rtol=1e-3)
        checks.close(float(s2[0]["dD_dt_per_s"]), -2 * 0.8 / 10.0, "dD/dt = -2 x 0.8 mm/s / 10 mm", rtol=1e-3)
sys.exit(checks.report())
