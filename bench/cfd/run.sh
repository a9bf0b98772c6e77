#!/usr/bin/env bash
# bench/cfd: cost of the CFD-DEM coupling (fix fluidbed/cfd + fix fluidbed/drag). Prints loop times
# and RATIOS; each variant runs REPEAT times and the best loop time is kept (machines are noisy).
#   bench/cfd/run.sh [NP]     NP = ranks of part 1 (default 1)
#   PARTS="1 2 3"             1: coupling overhead per DEM step, layer-inversion stage 2 at its default
#                                coupling interval (every 50), same input with and without fix cfd/drag
#                             2: fluid-solve cost against grid size (n^3 cells, GRIDS="10 22 46 100")
#                             3: 1 vs 2 ranks for the stage-2 case
#   STEPS=5000 (part 1, 3), REPEAT=2, GRIDS, GSTEPS="20 10 4 2" (warm fluid steps per grid), PULSE=0,
#   GNP="1 2" (ranks of part 2), PRECONDS="ic pfmg" (pressure solvers of part 2, fix fluidbed/cfd "solver ...
#   precond P"; the first is the base of the RATIO lines: "ic pfmg smg" compares the built-in CG with hypre's multigrid)
# The stage-2 input needs a bed: examples/layer-inversion/output/bed.restart if present, else stage 1
# is run once into bench/cfd/output (NLARGE=50, as the example).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
lmp="${FLUIDBED_LMP:-$repo/build/lmp}"
mpirun="${FLUIDBED_MPIRUN:-$repo/tools/build/mpirun.sh}"
[ -x "$lmp" ] || "$repo/fluidbed" build
np="${1:-1}"; steps="${STEPS:-5000}"; repeat="${REPEAT:-2}"; parts="${PARTS:-1 2 3}"
grids=(${GRIDS:-10 22 46 100}); gsteps=(${GSTEPS:-20 10 4 2}); pulse="${PULSE:-0}"; gnps=(${GNP:-1 2}); preconds=(${PRECONDS:-ic pfmg})
out="$here/output"; mkdir -p "$out"; cd "$out"
echo "# bench/cfd $(date -u '+%Y-%m-%d %H:%M UTC'), nproc $(nproc), load average $(cut -d' ' -f1-3 /proc/loadavg)"

bed="$repo/examples/layer-inversion/output/bed.restart"
if [[ " $parts " == *" 1 "* || " $parts " == *" 3 "* ]] && [ ! -f "$bed" ]; then
  bed="$out/bed.restart"
  [ -f "$bed" ] || { echo "# no bed.restart: running layer-inversion stage 1 into $out"
    OUT="$out" STAGES=1 FLUIDBED_LMP="$lmp" "$repo/examples/layer-inversion/run.sh" > "$out/stage1.txt"; }
fi

timing() {  # log section -> CPU seconds of that section (avg wall time x %CPU of "timer full")
  awk -F'|' -v s="$2" '$1 ~ "^"s" " {print $3 * $6 / 100; exit}' "$1"
}
cputotal() {  # log -> CPU seconds of the run loop (sum of the sections; "Other" counted as wall time)
  awk -F'|' '/^Section/ {f=1} f && $1 ~ /^(Pair|Neigh|Comm|Output|Modify) / {c += $3 * $6 / 100}
             f && $1 ~ /^Other / {c += $3; print c; exit}' "$1"
}
stage2() {  # ranks coupling -> best loop CPU time (per rank); leaves log.s2.<ranks>.<coupling> of the best run
  local best="" t
  for _ in $(seq "$repeat"); do
    "$mpirun" "$1" "$lmp" -in "$repo/examples/layer-inversion/in.fluidization" -log "log.tmp" \
      -var coupling "$2" -var restart "$bed" -var potdir "$repo/potentials" -var outdir "$out" \
      -var nsteps "$steps" -var nthermo "$steps" -var ndump "$((steps * 10))" -var timer full > /dev/null 2>&1 \
      || { echo "lmp failed (see $out/log.tmp)" >&2; exit 1; }
    t=$(cputotal log.tmp)
    if [ -z "$best" ] || awk "BEGIN{exit !($t < $best)}"; then best=$t; cp log.tmp "log.s2.$1.$2"; fi
  done
  echo "$best"
}

if [[ " $parts " == *" 1 "* ]]; then
  echo
  echo "## 1. coupling overhead per DEM step: layer-inversion stage 2 (3598 particles, grid 8x1x144, every 50), $steps steps, np=$np"
  t0=$(stage2 "$np" no); t1=$(stage2 "$np" yes)
  echo "(CPU seconds: LAMMPS 'timer full' wall time x %CPU per section, so that a shared machine's load cancels)"
  printf "%-34s %9s %9s %9s %9s %9s %12s\n" variant cpu_s wall_s Pair_s Modify_s Neigh_s us/DEM-step
  for v in no yes; do
    l="log.s2.$np.$v"; t=$([ $v = no ] && echo "$t0" || echo "$t1")
    printf "%-34s %9.3f %9.3f %9.3f %9.3f %9.3f %12.1f\n" "$([ $v = no ] && echo 'DEM only (no fix cfd/drag)' || echo 'DEM + fix fluidbed/cfd + drag')" \
      "$t" "$(awk '/^Loop time of/ {v=$4} END {print v}' "$l")" "$(timing "$l" Pair)" "$(timing "$l" Modify)" "$(timing "$l" Neigh)" "$(awk "BEGIN{print 1e6*$t/$steps}")"
  done
  mp0=$(timing "log.s2.$np.no" Modify); mp1=$(timing "log.s2.$np.yes" Modify); pair1=$(timing "log.s2.$np.yes" Pair)
  printf "RATIO coupling overhead / DEM step (cpu_yes - cpu_no) / cpu_no          = %.3f  (target < 0.20)\n" "$(awk "BEGIN{print ($t1-$t0)/$t0}")"
  printf "RATIO coupling Modify time (Modify_yes - Modify_no) / (cpu_yes - (Modify_yes - Modify_no)) = %.3f  (same, without the Pair/Neigh noise)\n" \
    "$(awk "BEGIN{print ($mp1-$mp0)/($t1-($mp1-$mp0))}")"
  printf "coupling cost (Modify difference) per DEM step %.1f us, per fluid step (x50) %.2f ms; DEM step without it %.1f us\n" \
    "$(awk "BEGIN{print 1e6*($mp1-$mp0)/$steps}")" "$(awk "BEGIN{print 1e3*($mp1-$mp0)/($steps/50)}")" \
    "$(awk "BEGIN{print 1e6*($t1-($mp1-$mp0))/$steps}")"
fi

if [[ " $parts " == *" 2 "* ]]; then
  echo
  echo "## 2. fluid solve against grid size: n^3 cells, 8 particles, one fluid step per DEM step, inlet pulse $pulse"
  printf "%-12s %4s %8s %10s %12s %12s %8s %8s %12s %10s %12s\n" precond np cells cold_s warm_s/step us/cell-step cg_cold cg_warm maxRSS_MB/rk lammps_MB dRSS_B/cell
  declare -A warmstep
  for pcd in "${preconds[@]}"; do
  tag="${pcd//\//_}"
  for gnp in "${gnps[@]}"; do
  prss=0; pc=0   # dRSS_B/cell: RSS growth (sum over ranks) per added cell from the previous grid (first row: RSS / cells)
  for i in "${!grids[@]}"; do
    n=${grids[$i]}; k=${gsteps[$i]:-2}
    lg="log.grid$n.$gnp.$tag"
    # peak RSS of every rank (GNU time around each rank)
    rm -f time.grid$n.$gnp.$tag.*
    "$mpirun" "$gnp" bash -c 'exec /usr/bin/time -f "MAXRSS_KB %M" -o "time.grid'$n.$gnp.$tag'.$OMPI_COMM_WORLD_RANK" "$@"' _ \
      "$lmp" -in "$here/in.bench-grid" -log "$lg" \
      -var n "$n" -var nsteps "$k" -var pulse "$pulse" -var precond "$pcd" > /dev/null 2>&1 || { echo "grid $n np $gnp precond $pcd failed ($lg)" >&2; continue; }
    cold=$(awk '/^Loop time of/ {print $4; exit}' "$lg")
    warm=$(awk '/^Loop time of/ {v=$4} END {print v}' "$lg")
    rss=$(cat time.grid$n.$gnp.$tag.* | awk '/MAXRSS_KB/ {s += $2/1024; if ($2/1024 > m) m = $2/1024} END {print s, m}')
    rsum=${rss% *}; rmax=${rss#* }
    lmem=$(awk '/^Per MPI rank memory allocation/ {v=$(NF-1)} END {print v}' "$lg")
    # CG iterations: thermo column 2 of the first step of the cold run and the last step of the warm run
    itc=$(awk 'NF==5 && $1==1 && $2 ~ /^[0-9]+$/ {print $2; exit}' "$lg")
    itw=$(awk 'NF==5 && $1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/ {v=$2} END {print v}' "$lg")
    ws=$(awk "BEGIN{print $warm/$k}"); warmstep["$gnp $n $pcd"]=$ws
    printf "%-12s %4d %8d %10.3f %12.4f %12.3f %8s %8s %12.1f %10s %12.0f\n" "$pcd" "$gnp" "$((n*n*n))" "$cold" "$ws" \
      "$(awk "BEGIN{print 1e6*$warm/$k/($n*$n*$n)}")" "$itc" "$itw" "$rmax" "$lmem" "$(awk "BEGIN{print ($rsum-$prss)*1048576/($n*$n*$n-$pc)}")"
    prss=$rsum; pc=$((n*n*n))
  done
  done
  done
  # ratios of the warm fluid step against the first solver of PRECONDS (the same run, the same machine)
  base="${preconds[0]}"
  for pcd in "${preconds[@]:1}"; do
    for gnp in "${gnps[@]}"; do
      for n in "${grids[@]}"; do
        a="${warmstep["$gnp $n $base"]:-}"; b="${warmstep["$gnp $n $pcd"]:-}"
        [ -n "$a" ] && [ -n "$b" ] && printf "RATIO fluid step %s / %s, np %d, %d cells = %.2f\n" "$base" "$pcd" "$gnp" "$((n*n*n))" "$(awk "BEGIN{print $a/$b}")"
      done
    done
  done
fi

if [[ " $parts " == *" 3 "* ]]; then
  echo
  echo "## 3. stage 2 (coupled) on 1 and 2 ranks, $steps steps"
  t1=$(stage2 1 yes); t2=$(stage2 2 yes)
  w1=$(awk '/^Loop time of/ {v=$4} END {print v}' log.s2.1.yes); w2=$(awk '/^Loop time of/ {v=$4} END {print v}' log.s2.2.yes)
  printf "np=1 loop wall %.3f s (cpu %.3f), np=2 loop wall %.3f s (cpu per rank %.3f)\n" "$w1" "$t1" "$w2" "$t2"
  printf "RATIO speed-up wall np1/np2 = %.3f, per-rank CPU np1/np2 = %.3f (ideal 2; wall is meaningful only on an idle machine)\n" \
    "$(awk "BEGIN{print $w1/$w2}")" "$(awk "BEGIN{print $t1/$t2}")"
  for r in 1 2; do
    printf "np=%d cpu: Pair %s Modify %s Comm %s s; %%CPU of the loop %s\n" "$r" "$(timing "log.s2.$r.yes" Pair)" "$(timing "log.s2.$r.yes" Modify)" \
      "$(timing "log.s2.$r.yes" Comm)" "$(awk '/CPU use with/ {v=$1} END {print v}' "log.s2.$r.yes")"
  done
fi
