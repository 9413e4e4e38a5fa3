#!/usr/bin/env bash
# Puts what bench/gpu/run.sh needs on a GPU host into the working tree (ignored by git):
# the two beds (the drum's is built once with the CPU build, about 80 s) and, if built,
# the CUDA bundle stays in build-cuda/. Carry bench/gpu/data and build-cuda/lmp-cuda.tar.xz.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
data=$repo/bench/gpu/data
mkdir -p "$data"
lammps_src=$(ls -d "${EXADEM_CACHE:-$HOME/.cache/pkg-exadem}"/src/lammps-*/ | head -n1)
cp "$lammps_src/bench/data.chute" "$data/"
if [ ! -f "$data/drum.data" ]; then
  (cd "$data" && "$repo/build/lmp" -nocite -log none -screen none -in "$repo/bench/drum/in.drum" \
     -var mode prep -var data drum.data)
fi
ls -la "$data" "$repo/build-cuda/lmp-cuda.tar.xz" 2>/dev/null || true
