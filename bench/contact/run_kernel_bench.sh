#!/bin/bash
# Builds and runs bench/contact/kernel_bench.cpp (the contact kernels alone, no LAMMPS) with the
# flags of the Release build. usage: bench/contact/run_kernel_bench.sh [contacts] [repeats]
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
out="${TMPDIR:-/tmp}/fluidbed_kernel_bench"
g++ -O3 -DNDEBUG -std=c++17 -I "$repo/src/USER-FLUIDBED/core" "$repo/bench/contact/kernel_bench.cpp" \
    "$repo"/src/USER-FLUIDBED/core/contact/*.cpp -o "$out"
"$out" "$@"
