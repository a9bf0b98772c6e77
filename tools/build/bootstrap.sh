#!/usr/bin/env bash
# USER-FLUIDBED bootstrap: install Debian build dependencies and fetch the LAMMPS source.
# Idempotent: every step checks first and does nothing when it is already done.
#   tools/build/bootstrap.sh [2025|2021]   # packages + LAMMPS source of that version
# Environment: FLUIDBED_CACHE (default <repo>/.cache) holds the LAMMPS sources (lammps-src-2025/ for
#              4 Feb 2025, lammps-src/ for 29 Sep 2021); FLUIDBED_LAMMPS (2025|2021, default 2025)
#              when no argument is given.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cache="${FLUIDBED_CACHE:-$repo/.cache}"

say()  { printf '[bootstrap] %s\n' "$*"; }
die()  { printf '[bootstrap] ERROR: %s\n' "$*" >&2; exit 1; }

packages=(
  build-essential cmake ninja-build ccache pkg-config git xz-utils
  openmpi-bin libopenmpi-dev
  libfftw3-dev libeigen3-dev libhypre-dev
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
# Which LAMMPS: FLUIDBED_LAMMPS=2025 (default, "4 Feb 2025", Debian 13 trixie's source package) or
# 2021 ("29 Sep 2021 Update 2", Debian 12 bookworm's). Only the source packages are used: never
# install trixie binary packages on bookworm (they pull a newer libc).
lammps_sel="${1:-${FLUIDBED_LAMMPS:-2025}}"
case "$lammps_sel" in
  2025)
    lammps_pkg_version="20250204+dfsg.1-2"
    lammps_suite=trixie
    lammps_dir="$cache/lammps-src-2025"
    lammps_tarball="lammps_20250204+dfsg.1.orig.tar.xz"
    lammps_sha256="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"
    lammps_size="132 MB"
    lammps_version_string="4 Feb 2025"
    srcfile=/etc/apt/sources.list.d/fluidbed-deb-src-trixie.sources
    ;;
  2021)
    lammps_pkg_version="20220106.git7586adbb6a+ds1-2"
    lammps_suite=bookworm
    lammps_dir="$cache/lammps-src"
    lammps_tarball="lammps_20220106.git7586adbb6a+ds1.orig.tar.xz"
    lammps_sha256=""   # bookworm's .dsc is served, so apt itself verifies this one
    lammps_size="80 MB"
    lammps_version_string="29 Sep 2021"
    srcfile=/etc/apt/sources.list.d/fluidbed-deb-src.sources
    ;;
  *) die "FLUIDBED_LAMMPS must be 2025 or 2021 (got '$lammps_sel')" ;;
esac

if [ -f "$lammps_dir/.fluidbed-ok" ]; then
  exit 0
fi

# Add a deb-src entry for $lammps_suite main, derived from the machine's own apt configuration (the
# stanza or line of plain 'bookworm', with only Types/Suites/Components changed) so that no archive
# host is written anywhere by this project. Each suite gets its own sources file.
add_deb_src() {
  local suite="$1" file="$2" tmp
  tmp=$(mktemp)
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    awk -v suite="$suite" 'BEGIN{RS="";ORS="\n\n"} /Suites:[^\n]*(^|[ ])bookworm([ ]|$|\n)/ {
           gsub(/Types:[^\n]*/, "Types: deb-src");
           gsub(/Suites:[^\n]*/, "Suites: " suite);
           gsub(/Components:[^\n]*/, "Components: main");
           print }' /etc/apt/sources.list.d/debian.sources > "$tmp"
  fi
  if [ ! -s "$tmp" ]; then
    # one-line format: copy a 'deb <uri> bookworm ...' line as deb-src
    file="${file%.sources}.list"
    cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
      | awk '$1=="deb" && $0 ~ / bookworm( |$)/ { $1="deb-src"; print; exit }' \
      | sed -E "s/ bookworm .*/ $suite main/" > "$tmp" || true
  fi
  [ -s "$tmp" ] || die "could not derive a deb-src entry for $suite from /etc/apt/sources.list*; add one by hand"
  say "adding a deb-src entry for $suite main (derived from the existing apt sources) in $file"
  as_root install -m 0644 "$tmp" "$file"
  rm -f "$tmp"
}

mkdir -p "$cache/downloads"
tarball="$cache/downloads/$lammps_tarball"
if [ -n "$lammps_sha256" ] && [ -f "$tarball" ] \
   && ! echo "$lammps_sha256  $tarball" | sha256sum -c --status; then
  say "removing $lammps_tarball: wrong checksum (interrupted download?)"
  rm -f "$tarball"
fi
if [ ! -f "$tarball" ]; then
  if [ -z "$(apt-get source --download-only --print-uris "lammps=$lammps_pkg_version" 2>/dev/null | grep orig)" ]; then
    [ -f "$srcfile" ] || [ -f "${srcfile%.sources}.list" ] || add_deb_src "$lammps_suite" "$srcfile"
    as_root apt-get update -qq || die "apt-get update failed after adding the deb-src entry for $lammps_suite"
  fi
  say "downloading the Debian source of LAMMPS ($lammps_pkg_version, about $lammps_size)"
  # trixie's .dsc has answered 404 while the orig tarball downloads: apt then exits non-zero
  # after fetching the tarball, so the tarball's checksum decides, not apt's exit status.
  rc=0
  ( cd "$cache/downloads" && apt-get source --download-only "lammps=$lammps_pkg_version" >"$cache/downloads/apt-source-$lammps_sel.log" 2>&1 ) || rc=$?
  [ -f "$tarball" ] || die "apt-get source lammps=$lammps_pkg_version (exit $rc) did not fetch $lammps_tarball; see $cache/downloads/apt-source-$lammps_sel.log and the deb-src entry in $srcfile"
  if [ -n "$lammps_sha256" ]; then
    echo "$lammps_sha256  $tarball" | sha256sum -c --status \
      || { rm -f "$tarball"; die "$lammps_tarball: sha256 differs from $lammps_sha256 (removed)"; }
    [ "$rc" = 0 ] || say "apt-get source exited $rc (the .dsc is missing upstream); the tarball's sha256 is correct"
  elif [ "$rc" != 0 ]; then
    die "apt-get source lammps=$lammps_pkg_version failed (exit $rc); see $cache/downloads/apt-source-$lammps_sel.log"
  fi
fi

say "unpacking $(basename "$tarball")"
unpack="$lammps_dir.unpack"
rm -rf "$lammps_dir" "$unpack"
mkdir -p "$unpack"
tar -xf "$tarball" -C "$unpack"
top=$(find "$unpack" -mindepth 1 -maxdepth 1 -type d | head -n1)
[ -f "$top/cmake/CMakeLists.txt" ] || die "unexpected layout of the LAMMPS tarball ($top)"
mv "$top" "$lammps_dir"
rm -rf "$unpack"
grep -q "$lammps_version_string" "$lammps_dir/src/version.h" \
  || say "warning: LAMMPS version is not $lammps_version_string: $(cat "$lammps_dir/src/version.h")"
touch "$lammps_dir/.fluidbed-ok"
say "LAMMPS source ready in $lammps_dir"
