#!/usr/bin/env bash
# Time to result of the study examples (issue "Performance", item 6): particle-steps per second per
# core of each study's production deck, beside LAMMPS' own bench/in.chute (granular chute flow,
# 32000 spheres, pair gran/hookean, fix nve/sphere) on the same machine as the yardstick, and the
# wall time per simulated second. Each input runs REPEAT times in turn (round robin); the best time
# of each is kept; the ratios are what counts (machines are noisy).
#   bench/studies/run.sh            (STEPS=2000, REPEAT=3, NP=1; FLUIDBED_LMP=path/to/lmp)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
lmp="${FLUIDBED_LMP:-$repo/build/lmp}"
mpirun="${FLUIDBED_MPIRUN:-$repo/tools/build/mpirun.sh}"
np="${NP:-1}"
steps="${STEPS:-2000}"
repeat="${REPEAT:-3}"
out="$here/output"
mkdir -p "$out" "$out/li"
chute_dir="$(ls -d "$repo"/.cache/lammps-src-2025/bench 2>/dev/null || ls -d "$repo"/.cache/lammps-src/bench)"
sf="$repo/examples/spheroid-fluidization"
gs="$repo/examples/gas-shape-mixing"
# the quick-mode poured beds of the spheroid study (poured here if the study has not made them)
for ar in 1.0 0.28; do
  bed="$sf/output/N1125/packed.AR$ar.N1125.restart"
  if [ ! -f "$bed" ]; then
    mkdir -p "$sf/output/N1125"
    (cd "$sf/output/N1125" && "$lmp" -in "$sf/in.pour" -var AR $ar -var npart 1125 -var potdir "$repo/potentials" \
       -var outdir . -log log.pour.AR$ar.N1125 > /dev/null)
  fi
done
run_case() {  # name, atoms, dt, workdir, args... ; prints "name atoms seconds"
  local name=$1 atoms=$2 dt=$3 wd=$4; shift 4
  local log="$out/log.$name"
  (cd "$wd" && "$mpirun" "$np" "$lmp" -log "$log" "$@" > /dev/null 2>&1) || { echo "$name failed (see $log)" >&2; exit 1; }
  local t; t=$(grep -m1 "^Loop time" <(grep "^Loop time" "$log" | tail -n1) | awk '{print $4}')
  echo "$name $atoms $dt $t"
}
declare -A best meta
for r in $(seq 1 "$repeat"); do
  while read -r name atoms dt secs; do
    if [ -z "${best[$name]:-}" ] || awk "BEGIN{exit !($secs < ${best[$name]})}"; then best[$name]=$secs; fi
    meta[$name]="$atoms $dt"
  done < <(
    run_case chute 32000 0.0001 "$chute_dir" -in in.chute -var dummy 0 -echo none -screen none
    for ar in 1.0 0.28; do
      run_case "spheroid-fluidization.AR$ar" 1125 1e-5 "$out" -in "$sf/in.fluidize" -var start \
        "$sf/output/N1125/packed.AR$ar.N1125.restart" -var U0 0.15 -var tend $(awk "BEGIN{print $steps*1e-5}") \
        -var potdir "$repo/potentials" -var outdir "$out" -var label bench.AR$ar -var ndump 1000000 -var ncheck 1000000
      rm -f "$out"/bench.AR$ar.*
    done
    # gas shape mixing (thesis Ch. 5), the quick-mode poured beds (2000 particles), 2.4 m/s from rest
    for ar in 1.0 0.5; do
      bed="$gs/output/N2000/packed.segregated.AR$ar.N2000.restart"
      [ -f "$bed" ] || continue
      run_case "gas-shape-mixing.AR$ar" 2000 1e-5 "$out" -in "$gs/in.fluidize" -var start "$bed" -var U0 2.4 \
        -var tend $(awk "BEGIN{print $steps*1e-5}") -var potdir "$repo/potentials" -var outdir "$out" -var label gas.AR$ar \
        -var drag multi-nonspherical -var dragopt "" -var sample 0.018 -var gasdeck "$gs/in.fluidize" \
        -var ndump 1000000 -var ncheck 1000000 -var nprof 1500000
      rm -f "$out"/gas.AR$ar.*
    done
    # layer inversion (thesis Ch. 3), the force-ratio measure's quick bed (100 large + 7096 small), 1.0 cm/s
    run_case layer-inversion.force-ratio 7196 4.455e-6 "$out" -in "$repo/examples/layer-inversion/in.force-ratio" \
      -var U0 0.010 -var phi0 0.23 -var nlarge 100 -var nsteps $(( (steps / 220 + 1) * 220 )) -var nthermo 220 \
      -var nrestart 1000000 -var outdir "$out/li" -var potdir "$repo/potentials"
  )
done
printf "%-32s %8s %10s %14s %12s %16s\n" input atoms steps "loop s" "Mp-steps/s" "wall s / sim s"
chute_rate=""
names="chute spheroid-fluidization.AR1.0 spheroid-fluidization.AR0.28 gas-shape-mixing.AR1.0 gas-shape-mixing.AR0.5 layer-inversion.force-ratio"
for name in $names; do
  [ -n "${meta[$name]:-}" ] || continue
  read -r atoms dt <<< "${meta[$name]}"
  n=$steps; [ "$name" = chute ] && n=100; [ "$name" = layer-inversion.force-ratio ] && n=$(( (steps / 220 + 1) * 220 ))
  rate=$(awk "BEGIN{printf \"%.4g\", $atoms*$n/${best[$name]}/1e6/$np}")
  [ "$name" = chute ] && chute_rate=$rate
  printf "%-32s %8s %10s %14s %12s %16s\n" "$name" "$atoms" "$n" "${best[$name]}" "$rate" \
    "$(awk "BEGIN{printf \"%.4g\", ${best[$name]}/($n*$dt)}")"
done
echo "ratios (particle-steps per second per core, study / chute):"
for name in $names; do
  [ "$name" != chute ] && [ -n "${meta[$name]:-}" ] || continue
  read -r atoms dt <<< "${meta[$name]}"
  n=$steps; [ "$name" = layer-inversion.force-ratio ] && n=$(( (steps / 220 + 1) * 220 ))
  awk "BEGIN{printf \"  %-30s %.3f\n\", \"$name\", ($atoms*$n/${best[$name]}/1e6/$np)/$chute_rate}"
done
echo "NP=$np STEPS=$steps REPEAT=$repeat load: $(cut -d' ' -f1-3 /proc/loadavg) $(date -u +%Y-%m-%dT%H:%MZ)"
