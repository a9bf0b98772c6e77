#!/usr/bin/env bash
# USER-FLUIDBED benchmarks: prints loop times and ratios against LAMMPS' own styles on the same input.
# Ratios, not absolute times, are the result (machines are noisy): each variant runs REPEAT times
# and the best loop time is kept.
#   bench/run.sh [NP]      (default NP=1; N=20 -> 8000 particles; STEPS=2000; REPEAT=3)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
lmp="${FLUIDBED_LMP:-$repo/build/lmp}"
[ -x "$lmp" ] || "$repo/fluidbed" build
np="${1:-1}"; n="${N:-20}"; steps="${STEPS:-2000}"; repeat="${REPEAT:-3}"
out="$here/output"; mkdir -p "$out"; cd "$out"

looptime() {  # variant -> best "Loop time" in seconds
  local best=""
  for _ in $(seq "$repeat"); do
    "$repo/tools/build/mpirun.sh" "$np" "$lmp" -in "$here/in.bench-shape" -log "log.$1" \
      -var variant "$1" -var n "$n" -var steps "$steps" > /dev/null 2>&1
    t=$(awk '/^Loop time of/ {print $4}' "log.$1")
    if [ -z "$best" ] || awk "BEGIN{exit !($t < $best)}"; then best=$t; fi
  done
  echo "$best"
}

echo "# compute fluidbed/shape, evaluated every step; $((n*n*20)) spheroids, $steps steps, np=$np"
t0=$(looptime none); t1=$(looptime lammps); t2=$(looptime fluidbed)
printf "%-28s %10s %10s\n" variant loop_s ratio_to_none
printf "%-28s %10.3f %10.3f\n" "no per-atom compute" "$t0" 1
printf "%-28s %10.3f %10.3f\n" "compute property/atom (7)" "$t1" "$(awk "BEGIN{print $t1/$t0}")"
printf "%-28s %10.3f %10.3f\n" "compute fluidbed/shape (7)" "$t2" "$(awk "BEGIN{print $t2/$t0}")"
printf "overhead of fluidbed/shape relative to property/atom: %.3f\n" "$(awk "BEGIN{print ($t2-$t0)/(($t1-$t0)>1e-9?($t1-$t0):1e-9)}")"
