#!/usr/bin/env bash
# Layer-inversion example, small default size. Called by "./fluidbed example" (which builds lmp
# first); can also be run directly with FLUIDBED_LMP pointing at an lmp binary.
#   NP=2 (MPI ranks), NLARGE=50 (size), OUT=examples/layer-inversion/output
#   stage 2: U0=0.0099 (m/s), NFLUID=40000 DEM steps of 1e-6 s (short default, ~0.04 s of fluidization),
#   FULL=1 for the full-length run (NFLUID=2000000, 2 s), STAGES="1 2" (e.g. STAGES=2 reuses bed.restart)
#   STAGES="inversion" (the default): the force ratio of well-mixed beds below, near and above the
#   inversion velocity (study.py at a reduced size, ~1-2 min on 2 cores) and a one-line verdict;
#   STAGES="inversion 1 2" adds the bed preparation and the fluidization of a packed bed
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
lmp="${FLUIDBED_LMP:-$repo/build/lmp}"
mpirun="${FLUIDBED_MPIRUN:-$repo/tools/build/mpirun.sh}"
np="${NP:-2}"
out="${OUT:-$here/output}"
mkdir -p "$out"
cd "$out"
stages="${STAGES:-inversion}"
if [[ " $stages " == *" inversion "* ]]; then
  inv="$out/inversion"
  echo "[layer-inversion] the phenomenon: force ratio of the large to the small particles in well-mixed beds of"
  echo "[layer-inversion] Jean & Fan mixture I at U0 = 0.6, 1.0, 1.5 cm/s (rong2014 drag; ${NLARGE_INV:-100} large particles;"
  echo "[layer-inversion] the full study: examples/layer-inversion/study.py, see README)"
  /usr/bin/python3 "$here/study.py" --nlarge "${NLARGE_INV:-100}" --u0 0.006,0.010,0.015 --tend 0.016 --tskip 0.004 \
    --windows 2 --jobs "$np" --out "$inv" > "$out/screen.inversion" 2>&1 || {
    tail -20 "$out/screen.inversion" >&2; echo "[layer-inversion] study failed; see $out/screen.inversion" >&2; exit 1; }
  /usr/bin/python3 - "$inv" <<'PYEOF'
import csv, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "force_ratio_summary.csv"))))
inv = list(csv.DictReader(open(os.path.join(d, "inversion.csv"))))[0]
for r in rows:
    q = float(r["ratio_eq"])
    print("[layer-inversion]   U0 %.1f cm/s: F_L/F_S = %.3f (fluid force per weight, large / small): %s" % (
        100 * float(r["U0_m_s"]), q, "> 1, the large particles rise: large on top" if q > 1 else
        "< 1, the small particles rise: small on top"))
u = inv["ratio_eq_vs_Urel_m_s"]
if u:
    print("[layer-inversion] VERDICT: the layers invert at U_inv = %.2f +- %.2f cm/s (force ratio = 1; Jean & Fan "
          "measured %.2f, the thesis' CFD-DEM %.2f, the inversion model %.2f cm/s)" % (
              100 * float(u), 100 * float(inv["ratio_eq_vs_Urel_halfrange_m_s"]), 100 * float(inv["measured_m_s"]),
              100 * float(inv["thesis_m_s"]), 100 * float(inv["tool_m_s"])))
else:
    print("[layer-inversion] VERDICT: no crossing of 1 between 0.6 and 1.5 cm/s in this run (see %s)" % d)
PYEOF
  echo "[layer-inversion] plot:   $inv/force_ratio.png (ratio vs U0), data $inv/force_ratio_summary.csv, $inv/inversion.csv"
fi
if [[ " $stages " == *" 1 "* ]]; then
echo "[layer-inversion] stage 1: packed, well-mixed bed of Jean & Fan mixture I (np=$np, nlarge=${NLARGE:-50})"
"$mpirun" "$np" stdbuf -oL "$lmp" -in "$here/in.bed-preparation" -log "$out/log.bed-preparation" \
  -var outdir "$out" -var potdir "$repo/potentials" -var nlarge "${NLARGE:-50}" -var nsettle "${NSETTLE:-60000}" > "$out/screen.bed-preparation" 2>&1 || {
  tail -20 "$out/screen.bed-preparation" >&2; echo "[layer-inversion] lmp failed; see $out/screen.bed-preparation" >&2; exit 1; }
grep '^BED ' "$out/log.bed-preparation" | tail -n1
last=$(ls -v "$out"/dump.bed.* | tail -n1)
/usr/bin/python3 "$repo/tools/plot_bed_profile.py" "$last" --out "$out/bed-profile.png" --report "$out/bed-profile.txt"
echo "[layer-inversion] log:    $out/log.bed-preparation"
echo "[layer-inversion] dumps:  $out/dump.bed.* (open in OVITO)"
echo "[layer-inversion] bed:    $out/bed.restart (input of the fluidization stage)"
echo "[layer-inversion] plot:   $out/bed-profile.png ($out/bed-profile.txt)"
fi
if [[ " $stages " == *" 2 "* ]]; then
  u0="${U0:-0.0099}"
  nfluid="${NFLUID:-$([ "${FULL:-0}" = 1 ] && echo 2000000 || echo 40000)}"
  ndump=$(( nfluid >= 200000 ? 50000 : 10000 ))
  [ -f "$out/bed.restart" ] || { echo "[layer-inversion] no $out/bed.restart: run stage 1 first" >&2; exit 1; }
  echo "[layer-inversion] stage 2: fluidization with water at U0=$u0 m/s, $nfluid steps (np=$np)"
  "$mpirun" "$np" stdbuf -oL "$lmp" -in "$here/in.fluidization" -log "$out/log.fluidization" \
    -var outdir "$out" -var potdir "$repo/potentials" -var restart "$out/bed.restart" -var U0 "$u0" \
    -var nsteps "$nfluid" -var ndump "$ndump" > "$out/screen.fluidization" 2>&1 || {
    tail -20 "$out/screen.fluidization" >&2; echo "[layer-inversion] lmp failed; see $out/screen.fluidization" >&2; exit 1; }
  grep -E '^FLUIDIZ(ATION|ED) ' "$out/log.fluidization"
  echo "[layer-inversion] log:     $out/log.fluidization (thermo: dp = f_cfd[2], dp/Wb = v_dpW, zS zL = c_zS c_zL)"
  echo "[layer-inversion] dumps:   $out/dump.fluid.* (open in OVITO)"
  echo "[layer-inversion] profile: $out/profile.fluidization.txt (z, porosity, p, p_dyn, superficial w per cell layer)"
  echo "[layer-inversion] restart: $out/fluidized.restart"
fi
