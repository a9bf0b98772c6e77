#!/usr/bin/env python3
"""Size- and density-ratio effects on the layer inversion (thesis Figs. 3-9a-d), by the force-ratio measure.

For each size ratio d_L/d_S (d_L varied, the bed's solids volume kept) and each density ratio
(rho_L - rho_f)/(rho_S - rho_f) (rho_L varied) of Jean & Fan's mixture I, run study.py (the force-ratio
measure: well-mixed beds created at the expanded voidage, short fluidization, the particle-fluid force per
weight of each species) over the velocities U0 and find where the force ratio L/S crosses 1. The headline
estimator is the force ratio at equal species velocity against the fluid velocity relative to the solids
(study.py's ratio_eq_vs_Urel, README "Force-ratio study"), with the spread of the time windows as its
uncertainty; beside it, `fluidbed-tool inversion` (thesis Sec. 3.5.5 model) for the same mixture, and
the thesis' finding: no inversion for size ratios below 2.85, density ratios below 0.19 or above 0.52
(in its velocity range, 0.34-1.7 cm/s).

  examples/layer-inversion/ratio_sweep.py              # quick size: 100 large particles (base), 16 ms runs
  examples/layer-inversion/ratio_sweep.py --full       # the study's size: 300 large particles, 30 ms
  examples/layer-inversion/ratio_sweep.py --analyse    # tables and plots from what has run

Writes <out>/ratio_sweep.csv (one row per case), <out>/ratio_sweep_force.csv (force ratio per case and
U0) and <out>/ratio_sweep.png (U_inv vs size and density ratio, force ratio vs U0 per case). Resumable
(study.py skips finished runs).
"""
import argparse
import csv
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(repo, "tools"))

BASE_SIZE, BASE_DENSITY = 778.0 / 193.0, (1509.0 - 1000.0) / (2510.0 - 1000.0)
SIZE_RATIOS = [2.85, 3.5, BASE_SIZE, 5.0]
DENSITY_RATIOS = [0.19, 0.25, BASE_DENSITY, 0.45, 0.52]
U0 = [0.0034, 0.006, 0.008, 0.010, 0.012, 0.015, 0.017, 0.020, 0.024]
EPS_MAX = 0.95  # velocities whose homogeneous bed is more dilute than this are left out (the bed outgrows the column)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--full", action="store_true", help="300 large particles (base mixture), 30 ms, 4 windows")
    p.add_argument("--law", default="rong2014")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--out", default=None)
    p.add_argument("--analyse", action="store_true")
    a = p.parse_args()
    out = a.out or os.path.join(here, "output", "ratios-full" if a.full else "ratios")
    size = ["--nlarge", "300", "--tend", "0.03", "--windows", "4"] if a.full else \
        ["--nlarge", "100", "--tend", "0.016", "--windows", "2"]
    tool = os.environ.get("FLUIDBED_TOOL", os.path.join(repo, "build", "fluidbed-tool"))
    cases = [("size", r) for r in SIZE_RATIOS] + [("density", r) for r in DENSITY_RATIOS if r != BASE_DENSITY]
    rows, force = [], []
    for kind, r in cases:
        name = "%s%.3f" % (kind, r)
        d = os.path.join(out, name)
        dL = 193e-6 * (r if kind == "size" else BASE_SIZE)
        rhoL = 1509.0 if kind == "size" else 1000.0 + r * 1510.0
        mix = ["--d-small", "193e-6", "--rho-small", "2510", "--d-large", "%.6g" % dL, "--rho-large", "%.6g" % rhoL,
               "--x-large", "0.48", "--law", a.law]
        # the tool's homogeneous-bed voidage at each U0 (to leave out beds that would not fit the column)
        us = []
        for u in U0:
            o = subprocess.run([tool, "inversion"] + mix + ["--force-ratio", "%.8g:%.8g:2" % (u, u * 1.000001)],
                               check=True, capture_output=True, text=True).stdout
            eps = float(list(csv.DictReader(o.splitlines()))[0]["eps"])
            if eps <= EPS_MAX:
                us.append(u)
        ratio_arg = ["--size-ratio", "%.6g" % r] if kind == "size" and abs(r - BASE_SIZE) > 1e-9 else []
        if kind == "density":
            ratio_arg = ["--density-ratio", "%.6g" % r]
        cmd = [sys.executable, os.path.join(here, "study.py"), "--laws", a.law, "--u0", ",".join("%g" % u for u in us),
               "--tskip", "0.004", "--jobs", str(a.jobs), "--out", d] + size + ratio_arg
        if a.analyse:
            cmd.append("--analyse")
        print("[ratios] %s %.3f: d_L %.0f um, rho_L %.0f kg/m3, %d velocities %.2f-%.2f cm/s" % (
            kind, r, 1e6 * dL, rhoL, len(us), 100 * us[0], 100 * us[-1]), flush=True)
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            print(res.stdout[-2000:], res.stderr[-2000:])
            print("[ratios] %s: study.py failed" % name)
            continue
        inv = list(csv.DictReader(open(os.path.join(d, "inversion.csv"))))[0]
        summ = list(csv.DictReader(open(os.path.join(d, "force_ratio_summary.csv"))))

        def num(k):
            v = inv.get(k, "")
            return float(v) if v not in ("", "None", "nan") else None
        row = dict(kind=kind, ratio=r, d_L_m=dL, rho_L=rhoL, velocities=len(us), U0_max_m_s=us[-1],
                   U_inv_m_s=num("ratio_eq_vs_Urel_m_s"), U_inv_halfrange_m_s=num("ratio_eq_vs_Urel_halfrange_m_s"),
                   U_inv_ratio_eq_vs_U0_m_s=num("ratio_eq_m_s"), U_inv_tool_m_s=num("tool_m_s"),
                   failed_runs=len(us) - len(summ))
        rows.append(row)
        for s in summ:
            force.append(dict(kind=kind, ratio=r, U0_m_s=s["U0_m_s"], ratio_eq=s["ratio_eq"],
                              ratio_eq_halfrange=s["ratio_eq_halfrange"], ratio_tool=s["ratio_tool"], Urel=s.get("Urel", "")))

        def cm(v):
            return "%.3f" % (100 * v) if v is not None else "none"
        print("[ratios] %s %.3f: U_inv %s +- %s cm/s (CFD-DEM, force ratio = 1), tool %s cm/s" % (
            kind, r, cm(row["U_inv_m_s"]), cm(row["U_inv_halfrange_m_s"]), cm(row["U_inv_tool_m_s"])), flush=True)

    # mixture I is the base of both sweeps: its run (the size case 4.03) is also the density case 0.337
    for x in [x for x in rows if x["kind"] == "size" and abs(x["ratio"] - BASE_SIZE) < 1e-9]:
        rows.append(dict(x, kind="density", ratio=BASE_DENSITY))
        force += [dict(f, kind="density", ratio=BASE_DENSITY) for f in force if f["kind"] == "size" and f["ratio"] == x["ratio"]]
    rows.sort(key=lambda x: (x["kind"] != "size", x["ratio"]))
    os.makedirs(out, exist_ok=True)
    for fname, data in (("ratio_sweep.csv", rows), ("ratio_sweep_force.csv", force)):
        if data:
            with open(os.path.join(out, fname), "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(data[0]))
                w.writeheader()
                w.writerows(data)
    if rows:
        import fluidbed_plotlib as fp
        plt = fp.pyplot()
        fig, axes = plt.subplots(2, 2, figsize=(9, 7.5))
        for col, kind, label in ((0, "size", "size ratio $d_L/d_S$"),
                                 (1, "density", r"density ratio $(\rho_L-\rho_f)/(\rho_S-\rho_f)$")):
            sel = [x for x in rows if x["kind"] == kind]
            ax = axes[0][col]
            xs = [x["ratio"] for x in sel if x["U_inv_m_s"] is not None]
            ax.errorbar(xs, [100 * x["U_inv_m_s"] for x in sel if x["U_inv_m_s"] is not None],
                        yerr=[100 * (x["U_inv_halfrange_m_s"] or 0) for x in sel if x["U_inv_m_s"] is not None],
                        fmt="o-", capsize=2, label="CFD-DEM %s (force ratio = 1)" % a.law)
            ax.plot([x["ratio"] for x in sel if x["U_inv_tool_m_s"]], [100 * x["U_inv_tool_m_s"] for x in sel if x["U_inv_tool_m_s"]],
                    "k:", marker="x", label="fluidbed-tool inversion")
            ax.axhspan(0.34, 1.7, color="0.9", label="thesis' velocity range")
            ax.set_xlabel(label)
            ax.set_ylabel("$U_{inv}$ (cm/s)")
            ax.legend(fontsize=7)
            ax = axes[1][col]
            for x in sel:
                fs = [f for f in force if f["kind"] == kind and f["ratio"] == x["ratio"]]
                ax.plot([100 * float(f["U0_m_s"]) for f in fs], [float(f["ratio_eq"]) for f in fs], "o-", ms=3,
                        label="%.3g" % x["ratio"])
            ax.axhline(1.0, color="grey", lw=0.8)
            ax.set_xlabel("$U_0$ (cm/s)")
            ax.set_ylabel("force ratio L/S (equal species velocity)")
            ax.legend(fontsize=7, title=label, title_fontsize=7)
        fig.suptitle("Layer inversion vs size and density ratio (thesis Fig. 3-9), Jean & Fan mixture I")
        fp.save(fig, os.path.join(out, "ratio_sweep.png"))
        print("[ratios] wrote %s" % os.path.relpath(os.path.join(out, "ratio_sweep.csv"), repo))
    return 0


if __name__ == "__main__":
    sys.exit(main())
