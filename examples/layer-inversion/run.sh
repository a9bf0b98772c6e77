#!/usr/bin/env bash
# Layer-inversion example, small default size. Called by "./fluidbed example" (which builds lmp
# first); can also be run directly with FLUIDBED_LMP pointing at an lmp binary.
#   NP=2 (MPI ranks), NLARGE=50 (size), OUT=examples/layer-inversion/output
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
lmp="${FLUIDBED_LMP:-$repo/build/lmp}"
mpirun="${FLUIDBED_MPIRUN:-$repo/tools/build/mpirun.sh}"
np="${NP:-2}"
out="${OUT:-$here/output}"
mkdir -p "$out"
cd "$out"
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
