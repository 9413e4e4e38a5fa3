#!/usr/bin/env bash
# Set up (idempotent) and run the main example: octahedra tumbling in a rotating drum
# (examples/drum), with ParaView output of their rounded surfaces.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/scripts/setup.sh"
build=${EXADEM_BUILD:-$repo/build}
out=${EXADEM_EXAMPLE_OUT:-$repo/build/example-drum}
mkdir -p "$out"
printf '\n== [example] octahedra in a rotating drum (about a minute), output in %s\n' "$out"
cd "$out"
OMP_NUM_THREADS=1 "$build/lmp" -in "$repo/examples/drum/in.drum" -var shapes "$repo/examples/shapes" \
  -log log.lammps
printf '\n== [example] done: %s (log.lammps; drum.pvd: open it in ParaView; drum.restart)\n' "$out"
