#!/usr/bin/env bash
# USER-FLUIDBED bootstrap: install Debian build dependencies and fetch the LAMMPS source.
# Idempotent: every step checks first and does nothing when it is already done.
#   tools/build/bootstrap.sh            # packages + LAMMPS source
# Environment: FLUIDBED_CACHE (default <repo>/.cache) holds the LAMMPS source.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cache="${FLUIDBED_CACHE:-$repo/.cache}"
# Debian 12 "bookworm" ships exactly this LAMMPS ("29 Sep 2021 Update 2").
lammps_pkg_version="20220106.git7586adbb6a+ds1"
lammps_dir="$cache/lammps-src"

say()  { printf '[bootstrap] %s\n' "$*"; }
die()  { printf '[bootstrap] ERROR: %s\n' "$*" >&2; exit 1; }

packages=(
  build-essential cmake ninja-build ccache pkg-config git xz-utils
  openmpi-bin libopenmpi-dev
  libfftw3-dev libeigen3-dev
  libgtest-dev libgmock-dev libyaml-dev
  python3 python3-numpy python3-matplotlib
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@";
  elif command -v sudo >/dev/null 2>&1; then sudo "$@";
  else die "need root (or sudo) to run: $*"; fi
}

# ---------------------------------------------------------------- packages
missing=()
for p in "${packages[@]}"; do
  st=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$st" = "install ok installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  command -v apt-get >/dev/null 2>&1 || die "apt-get not found: this project targets Debian 12; install: ${missing[*]}"
  say "installing Debian packages: ${missing[*]}"
  as_root apt-get update -qq || die "apt-get update failed (is the Debian archive reachable?)"
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/dev/null || die "apt-get install failed for: ${missing[*]}"
fi

# ---------------------------------------------------------------- LAMMPS source
if [ -f "$lammps_dir/.fluidbed-ok" ]; then
  exit 0
fi

mkdir -p "$cache/downloads"
tarball=$(ls "$cache"/downloads/lammps_*.orig.tar.* 2>/dev/null | head -n1 || true)
if [ -z "$tarball" ]; then
  # apt-get source needs a deb-src entry. Derive it from the machine's own apt configuration so
  # that no archive host is written anywhere by this project.
  srcfile=/etc/apt/sources.list.d/fluidbed-deb-src.sources
  if ! apt-get source --download-only --print-uris lammps >/dev/null 2>&1 \
     || [ -z "$(apt-get source --download-only --print-uris lammps 2>/dev/null | grep orig)" ]; then
    if [ ! -f "$srcfile" ]; then
      say "adding a deb-src entry for bookworm main (derived from the existing apt sources)"
      tmp=$(mktemp)
      if [ -f /etc/apt/sources.list.d/debian.sources ]; then
        # deb822: take the stanza(s) whose Suites contain plain 'bookworm'.
        awk 'BEGIN{RS="";ORS="\n\n"} /Suites:[^\n]*(^|[ ])bookworm([ ]|$|\n)/ {
               gsub(/Types:[^\n]*/, "Types: deb-src");
               gsub(/Suites:[^\n]*/, "Suites: bookworm");
               gsub(/Components:[^\n]*/, "Components: main");
               print }' /etc/apt/sources.list.d/debian.sources > "$tmp"
      fi
      if [ ! -s "$tmp" ]; then
        # one-line format: copy a 'deb <uri> bookworm ...' line as deb-src
        srcfile=/etc/apt/sources.list.d/fluidbed-deb-src.list
        cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
          | awk '$1=="deb" && $0 ~ / bookworm( |$)/ { $1="deb-src"; print; exit }' \
          | sed -E 's/ bookworm .*/ bookworm main/' > "$tmp" || true
      fi
      [ -s "$tmp" ] || die "could not derive a deb-src entry for bookworm from /etc/apt/sources.list*; add one by hand"
      as_root install -m 0644 "$tmp" "$srcfile"
      rm -f "$tmp"
    fi
    as_root apt-get update -qq || die "apt-get update failed after adding $srcfile"
  fi
  say "downloading the Debian source of LAMMPS ($lammps_pkg_version, about 80 MB)"
  ( cd "$cache/downloads" && apt-get source --download-only "lammps=$lammps_pkg_version" >/dev/null 2>&1 ) \
    || ( cd "$cache/downloads" && apt-get source --download-only lammps >/dev/null ) \
    || die "apt-get source lammps failed; check the deb-src entry in $srcfile"
  tarball=$(ls "$cache"/downloads/lammps_*.orig.tar.* 2>/dev/null | head -n1 || true)
  [ -n "$tarball" ] || die "no lammps_*.orig.tar.* in $cache/downloads after apt-get source"
fi

say "unpacking $(basename "$tarball")"
rm -rf "$lammps_dir" "$cache/lammps-unpack"
mkdir -p "$cache/lammps-unpack"
tar -xf "$tarball" -C "$cache/lammps-unpack"
top=$(find "$cache/lammps-unpack" -mindepth 1 -maxdepth 1 -type d | head -n1)
[ -f "$top/cmake/CMakeLists.txt" ] || die "unexpected layout of the LAMMPS tarball ($top)"
mv "$top" "$lammps_dir"
rm -rf "$cache/lammps-unpack"
grep -q '29 Sep 2021' "$lammps_dir/src/version.h" || say "warning: LAMMPS version is not 29 Sep 2021: $(cat "$lammps_dir/src/version.h")"
touch "$lammps_dir/.fluidbed-ok"
say "LAMMPS source ready in $lammps_dir"
