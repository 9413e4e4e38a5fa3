#!/bin/bash
# Builds ExaDEM 1.2.2 (onika e2d3a1a, exaNBody d94494b, exaDEM 0d0dc656) from source,
# CUDA off, each project in its own install prefix under $PREFIX (default
# ~/.cache/pkg-exadem/exadem). For the side-by-side benchmark only: the package's own
# build never needs it. About 40 minutes on 2 cores.
#
#   bash bench/exadem_drum/build_exadem.sh [SOURCES]
#
# SOURCES holds git repositories (clones or snapshots) of onika, exaNBody and exaDEM,
# SOURCES/onika etc., or is left out: the three are cloned from GitHub. On success it prints
# the line EXADEM_BIN=..., the exaDEM binary bench/exadem_drum/run.py takes.
set -euo pipefail
PREFIX=${PREFIX:-$HOME/.cache/pkg-exadem/exadem}
JOBS=${JOBS:-$(nproc)}
SOURCES=${1:-}
declare -A COMMIT=([onika]=e2d3a1a [exaNBody]=d94494b [exaDEM]=0d0dc656)

say() { echo "[build_exadem] $*"; }

if ! dpkg -s libyaml-cpp-dev >/dev/null 2>&1 || ! command -v mpicxx >/dev/null; then
  say "apt: libyaml-cpp-dev, Open MPI, python3-venv"
  apt-get install -y -q libyaml-cpp-dev libopenmpi-dev openmpi-bin python3-venv git >/dev/null
fi
# (bookworm's CMake is 3.25; the three projects ask for 3.26)
if [ ! -x "$PREFIX/venv/bin/cmake" ]; then
  say "CMake >= 3.26 from PyPI in $PREFIX/venv"
  /usr/bin/python3 -m venv "$PREFIX/venv"
  "$PREFIX/venv/bin/pip" install -q 'cmake>=3.26,<4'
fi
CMAKE="$PREFIX/venv/bin/cmake"

# A clone whose snapshot lacks some large example data files (a mirror may keep them
# out) checks out all but those: the build needs none of them.
checkout() {    # source, destination, commit
  git clone -q --no-checkout "$1" "$2"
  local missing
  missing=$(git -C "$2" ls-tree -r "$3" | awk '$2 == "blob" {print $3}' |
            git -C "$2" cat-file --batch-check='%(objectname) %(objecttype)' | awk '$2 == "missing" {print $1}')
  if [ -n "$missing" ]; then
    say "$(basename "$2"): $(echo "$missing" | wc -l) files absent from the source, left out"
    git -C "$2" sparse-checkout set --no-cone '/*' $(git -C "$2" ls-tree -r "$3" |
      awk -v m="$missing" 'BEGIN {n = split(m, a, "\n"); for (k = 1; k <= n; k++) miss[a[k]] = 1}
                           $2 == "blob" && ($3 in miss) {print "!/" $4}')
  fi
  git -C "$2" checkout -q "$3"
}

mkdir -p "$PREFIX/src"
for p in onika exaNBody exaDEM; do
  src="$PREFIX/src/$p"
  if [ ! -d "$src/.git" ] || ! git -C "$src" rev-parse -q --verify "${COMMIT[$p]}^{commit}" >/dev/null; then
    rm -rf "$src"
    checkout "${SOURCES:-https://github.com/Collab4exaNBody}/$p" "$src" "${COMMIT[$p]}"
  fi
  [ "$(git -C "$src" rev-parse HEAD)" = "$(git -C "$src" rev-parse "${COMMIT[$p]}^{commit}")" ] ||
    git -C "$src" checkout -q "${COMMIT[$p]}"
done

build() {    # project, extra cmake arguments
  local p=$1; shift
  if [ -f "$PREFIX/$p/.built-${COMMIT[$p]}" ]; then say "$p: built"; return; fi
  say "$p: configure"
  "$CMAKE" -S "$PREFIX/src/$p" -B "$PREFIX/build/$p" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$PREFIX/$p" "$@" > "$PREFIX/build-$p.log" 2>&1 ||
    { tail -30 "$PREFIX/build-$p.log"; exit 1; }
  say "$p: build and install (-j $JOBS; log $PREFIX/build-$p.log)"
  "$CMAKE" --build "$PREFIX/build/$p" --target install -j "$JOBS" >> "$PREFIX/build-$p.log" 2>&1 ||
    { tail -30 "$PREFIX/build-$p.log"; exit 1; }
  touch "$PREFIX/$p/.built-${COMMIT[$p]}"
}
build onika -DONIKA_BUILD_CUDA=OFF
build exaNBody -Donika_DIR="$PREFIX/onika"
build exaDEM -DexaNBody_DIR="$PREFIX/exaNBody" -DEXADEM_BUILD_CONTRIBS=OFF
bin="$PREFIX/exaDEM/bin/exaDEM"
[ -x "$bin" ] || { say "no $bin after the install"; exit 1; }
say "EXADEM_BIN=$bin"
