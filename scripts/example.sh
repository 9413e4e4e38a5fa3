#!/usr/bin/env bash
# Set up (idempotent) and run the main example: polydisperse chute flow of spheres.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/scripts/setup.sh"
build=${EXADEM_BUILD:-$repo/build}
out=${EXADEM_EXAMPLE_OUT:-$repo/build/example-chute}
mkdir -p "$out"
printf '\n== [example] chute flow, output in %s\n' "$out"
cd "$out"
OMP_NUM_THREADS=1 "$build/lmp" -in "$repo/examples/chute/in.chute" -log log.lammps
printf '\n== [example] done: %s (log.lammps, chute.dump, profile.txt, chute.restart)\n' "$out"
