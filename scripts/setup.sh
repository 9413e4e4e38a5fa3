#!/usr/bin/env bash
# Set up PKG-EXADEM on a Debian bookworm machine: system packages, the LAMMPS and
# Kokkos sources (from Debian source packages, cached), and a ninja+ccache build
# of LAMMPS with the package compiled in. Idempotent: a second run takes seconds.
#
# Environment:
#   EXADEM_CACHE   download + ccache cache      (default: ~/.cache/pkg-exadem)
#   EXADEM_BUILD   build directory              (default: <repo>/build)
#   EXADEM_KOKKOS  build the KOKKOS package     (default: on)
#   EXADEM_JOBS    parallel build jobs          (default: nproc)
#   EXADEM_LAMMPS  2021: bookworm's LAMMPS 29 Sep 2021 (default); 2025: trixie's LAMMPS
#                  4 Feb 2025, plain styles only (its KOKKOS needs Kokkos >= 4.5, which
#                  no Debian source provides), default build directory <repo>/build-2025,
#                  its Python module in <build>/python (the system's stays the 2021 one's)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${EXADEM_CACHE:-$HOME/.cache/pkg-exadem}
release=${EXADEM_LAMMPS:-2021}
case $release in
  2021) build=${EXADEM_BUILD:-$repo/build}; kokkos=${EXADEM_KOKKOS:-on} ;;
  2025) build=${EXADEM_BUILD:-$repo/build-2025}; kokkos=off ;;
  *) echo "EXADEM_LAMMPS must be 2021 or 2025, got '$release'" >&2; exit 2 ;;
esac
jobs=${EXADEM_JOBS:-$(nproc)}
PY=/usr/bin/python3            # the project's interpreter (Debian's, with its modules)

LAMMPS_DEB_VERSION=20220106.git7586adbb6a+ds1-2
LAMMPS_2025_DEB_VERSION=20250204+dfsg.1-2    # trixie
TRILINOS_DEB_VERSION=13.2.0-4

step() { printf '\n== [setup] %s\n' "$*"; }
mkdir -p "$cache"

# --- 1. system packages --------------------------------------------------
pkgs=(build-essential cmake ninja-build ccache dpkg-dev xz-utils
      libopenmpi-dev openmpi-bin libeigen3-dev libccd-dev libgtest-dev
      python3-dev python3-pytest python3-numpy python3-matplotlib)
# LIGGGHTS 3.8, the reference code of validation/ (without its recommended ParaView)
refs=(liggghts)
# install_missing WHAT [apt-get options] -- packages: those not installed yet
install_missing() {
  local what=$1; shift
  local opts=()
  while [ "$1" != -- ]; do opts+=("$1"); shift; done; shift
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    step "installing $what: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq "${opts[@]}" "${missing[@]}"
  else
    step "$what present"
  fi
}
install_missing "Debian packages" -- "${pkgs[@]}"
install_missing "reference codes" --no-install-recommends -- "${refs[@]}"

# --- 2. source packages, through a private apt configuration --------------
# One deb-src line with the system's mirror and keyring; the system's own
# sources and lists are never touched.
apt_src() {
  local aptdir=$cache/apt
  mkdir -p "$aptdir/lists/partial"
  if [ ! -f "$aptdir/sources.list" ]; then
    local uri keyring
    uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    keyring=$(awk '/^Signed-By:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    uri=${uri:-http://deb.debian.org/debian}
    keyring=${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}
    echo "deb-src [signed-by=$keyring] $uri bookworm main" > "$aptdir/sources.list"
  fi
  local opts=(-o "Dir::Etc::SourceList=$aptdir/sources.list" -o Dir::Etc::SourceParts=/nonexistent
              -o "Dir::State::Lists=$aptdir/lists")
  if [ ! -f "$aptdir/updated" ]; then
    apt-get "${opts[@]}" update -qq && touch "$aptdir/updated"
  fi
  (cd "$cache/src" && apt-get "${opts[@]}" source "$@")
}

# trixie's LAMMPS: its .dsc is missing from the archive, so apt downloads the two
# tarballs and fails; they are checked against the signed Sources index instead,
# then unpacked with Debian's patches applied (as dpkg-source would).
fetch_trixie_lammps() {
  local aptdir=$cache/apt-trixie dir=$cache/src2025
  mkdir -p "$aptdir/lists/partial" "$dir"
  local uri keyring
  uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  keyring=$(awk '/^Signed-By:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  echo "deb-src [signed-by=${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}] ${uri:-http://deb.debian.org/debian} trixie main" \
    > "$aptdir/sources.list"
  local opts=(-o "Dir::Etc::SourceList=$aptdir/sources.list" -o Dir::Etc::SourceParts=/nonexistent
              -o "Dir::State::Lists=$aptdir/lists")
  apt-get "${opts[@]}" update -qq
  (cd "$dir" && apt-get "${opts[@]}" source --download-only "lammps=$LAMMPS_2025_DEB_VERSION" || true)
  local index
  index=$(ls "$aptdir"/lists/*trixie_main_source_Sources* | head -n1)
  /usr/lib/apt/apt-helper cat-file "$index" | awk -v v="$LAMMPS_2025_DEB_VERSION" '
    /^Package: / { pkg = $2 } /^Version: / { ver = $2 }
    /^Checksums-Sha256:/ { sums = (pkg == "lammps" && ver == v) ; next }
    /^[^ ]/ { sums = 0 } sums && /tar/ { print $1 "  " $3 }' > "$dir/SHA256SUMS"
  [ "$(wc -l < "$dir/SHA256SUMS")" = 2 ] || { echo "no checksums of lammps $LAMMPS_2025_DEB_VERSION in $index" >&2; exit 1; }
  (cd "$dir" && sha256sum -c SHA256SUMS)
  rm -rf "$dir/lammps-4Feb2025" "$dir/debian"
  tar -xJf "$dir"/lammps_*.orig.tar.xz -C "$dir"
  tar -xJf "$dir"/lammps_*.debian.tar.xz -C "$dir"
  local patch
  while read -r patch; do
    [ -n "$patch" ] && [ "${patch#\#}" = "$patch" ] && patch -d "$dir/lammps-4Feb2025" -p1 -s < "$dir/debian/patches/$patch"
  done < "$dir/debian/patches/series"
}
mkdir -p "$cache/src"

if [ "$release" = 2021 ]; then
  if [ ! -f "$cache/src/lammps.ok" ]; then
    step "fetching the LAMMPS source package ($LAMMPS_DEB_VERSION)"
    apt_src "lammps=$LAMMPS_DEB_VERSION"
    touch "$cache/src/lammps.ok"
  fi
  lammps_src=$(ls -d "$cache"/src/lammps-2022*/ | head -n1); lammps_src=${lammps_src%/}
else
  lammps_src=$cache/src2025/lammps-4Feb2025
  if [ ! -f "$cache/src2025/lammps.ok" ]; then
    step "fetching trixie's LAMMPS source package ($LAMMPS_2025_DEB_VERSION)"
    fetch_trixie_lammps
    touch "$cache/src2025/lammps.ok"
  fi
fi
echo "LAMMPS source: $lammps_src"

kokkos_src=$cache/src/kokkos-3.4.01
if [ "$kokkos" = on ] && [ ! -f "$kokkos_src/CMakeLists.txt" ]; then
  step "fetching Kokkos 3.4.01 from the Trilinos source package ($TRILINOS_DEB_VERSION)"
  if ! ls "$cache"/src/trilinos_*.orig.tar.* >/dev/null 2>&1; then
    apt_src --download-only "trilinos=$TRILINOS_DEB_VERSION"
  fi
  tarball=$(ls "$cache"/src/trilinos_*.orig.tar.* | head -n1)
  tmp=$(mktemp -d "$cache/src/kokkos.XXXX")
  top=$(tar -tf "$tarball" | head -n1 | cut -d/ -f1 || true)
  tar -xf "$tarball" -C "$tmp" "$top/packages/kokkos"
  rm -rf "$kokkos_src"; mv "$tmp/$top/packages/kokkos" "$kokkos_src"; rm -rf "$tmp"
fi

# --- 3. Kokkos (OpenMP backend) -------------------------------------------
export CCACHE_DIR=$cache/ccache
# paths inside the checkout hashed relative to it: clones of the project share the cache
export CCACHE_BASEDIR=$repo CCACHE_NOHASHDIR=1
ccache -M 5G >/dev/null
kokkos_prefix=$cache/kokkos-openmp
if [ "$kokkos" = on ] && [ ! -f "$kokkos_prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]; then
  step "building Kokkos 3.4.01 (OpenMP, Serial)"
  cmake -S "$kokkos_src" -B "$cache/kokkos-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_INSTALL_PREFIX="$kokkos_prefix" \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=ON \
    -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON -DKokkos_CXX_STANDARD=17 >/dev/null
  cmake --build "$cache/kokkos-build" -j "$jobs"
  cmake --install "$cache/kokkos-build" >/dev/null
fi

# --- 4. LAMMPS with PKG-EXADEM built in -----------------------------------
step "building LAMMPS + PKG-EXADEM in $build"
cfg=(-DLAMMPS_ROOT="$lammps_src" -DEXADEM_KOKKOS="$kokkos"
     -DPython_EXECUTABLE="$PY" -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
[ "$kokkos" = on ] && cfg+=(-DKokkos_DIR="$kokkos_prefix/lib/cmake/Kokkos")
# configured every time (seconds), so that a changed setting reaches an existing build
mkdir -p "$build"
cmake -S "$repo" -B "$build" -G Ninja "${cfg[@]}" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"

# --- 5. the LAMMPS Python module, loading our library ---------------------
# (the 2025 build's in the build, for PYTHONPATH: scripts/test.sh sets it)
site=$($PY -c 'import sys; print(f"/usr/local/lib/python3.{sys.version_info.minor}/dist-packages")')
[ "$release" = 2025 ] && site=$build/python
mkdir -p "$site"
rm -rf "$site/lammps"
cp -r "$lammps_src/python/lammps" "$site/lammps"
ln -sf "$build/liblammps.so.0" "$site/lammps/liblammps.so"
pypath=; [ "$release" = 2025 ] && pypath=$site
env ${pypath:+PYTHONPATH=$pypath} $PY - <<PYEOF
from lammps import lammps
lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
assert "EXADEM" in lmp.installed_packages, lmp.installed_packages
print("[setup] python:", lmp.version(), "packages:", " ".join(lmp.installed_packages))
lmp.close()
PYEOF
step "done: $build/lmp"
