#!/usr/bin/env bash
# bench/gpu: the /kk styles on one GPU, the chute and the rotating drum at about 1e5
# and 1e6 spheres, with gran/hooke/history/kk beside exadem/sphere/kk on the chute.
# Prints particle-steps per second (spheres x steps / loop time) for each run.
#
# Runs where the CUDA bundle of scripts/setup_cuda.sh and the two beds are (a GPU host
# without network gets them carried along; bench/gpu/prepare.sh puts them in place):
#   build-cuda/lmp-cuda.tar.xz    (or LMP=/path/to/a CUDA lmp)
#   bench/gpu/data/data.chute     LAMMPS's bench/data.chute (32,000 spheres)
#   bench/gpu/data/drum.data      bench/drum's bed (5184 beads, in.drum -var mode prep)
# Output (logs and a summary) goes to $OUT (default bench/gpu/out).
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
data=$repo/bench/gpu/data
out=${OUT:-$repo/bench/gpu/out}
mkdir -p "$out"
if [ -z "${LMP:-}" ]; then
  tar -C "$out" -xJf "$repo/build-cuda/lmp-cuda.tar.xz" || { echo "no CUDA bundle"; exit 1; }
  LMP=$out/lmp-cuda/run-lmp
fi
GPU=${GPU_ARGS:--k on g 1 -sf kk -pk kokkos neigh half newton off}
summary=$out/summary.txt
: > "$summary"
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader >> "$summary" 2>&1

# one run: name, steps, lmp arguments...
run() {
  local name=$1 steps=$2; shift 2
  local log=$out/$name.log
  local start=$SECONDS
  $LMP $GPU -nocite -log none -echo none "$@" -var steps "$steps" > "$log" 2>&1
  local rc=$?
  local loop atoms
  loop=$(awk '/^Loop time of/ {print $4; exit}' "$log")
  atoms=$(awk '/^Loop time of/ {print $(NF-1); exit}' "$log")
  if [ $rc -ne 0 ] || [ -z "$loop" ]; then
    printf '%-28s FAILED (rc %s); last lines:\n' "$name" "$rc" >> "$summary"
    tail -n 15 "$log" >> "$summary"
  else
    awk -v n="$name" -v a="$atoms" -v s="$steps" -v t="$loop" -v w=$((SECONDS - start)) \
      'BEGIN {printf "%-28s %8d spheres %5d steps %8.3f s loop: %.3e particle-steps/s (%d s in all)\n", n, a, s, t, a * s / t, w}' \
      >> "$summary"
  fi
  tail -n 1 "$summary"
}

chute=(-in "$repo/bench/chute/in.chute" -var data "$data/data.chute")
drum=(-in "$repo/bench/drum/in.drum" -var mode run -var data "$data/drum.data")
for size in 1e5 1e6; do
  if [ $size = 1e5 ]; then copies=2; ny=20; steps=2000; else copies=6; ny=193; steps=500; fi
  run "chute-$size-exadem" $steps "${chute[@]}" -var pair exadem -var copies $copies
  run "chute-$size-gran" $steps "${chute[@]}" -var pair gran -var copies $copies
  run "drum-$size-exadem" $steps "${drum[@]}" -var pair exadem -var ny $ny
done
echo "summary: $summary"
