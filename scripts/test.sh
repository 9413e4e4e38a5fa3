#!/usr/bin/env bash
# Set up (idempotent) and run the whole test suite: GoogleTest kernels (ctest),
# the Python package's tests and LAMMPS-driven scene tests (pytest, through the
# LAMMPS Python API and lmp), on both builds of the package: the default one (LAMMPS
# 29 Sep 2021 with KOKKOS, build/) and the one in LAMMPS 4 Feb 2025 (build-2025/),
# whose pass also compares the two (unittest/scenes/test_two_releases.py).
#   EXADEM_LAMMPS=2021 or 2025: that build only (EXADEM_BUILD: its directory).
#   Arguments go to the scene tests' pytest.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
releases=${EXADEM_LAMMPS:-2021 2025}
if [ -n "${EXADEM_BUILD:-}" ] && [ "$releases" != 2021 ] && [ "$releases" != 2025 ]; then
  echo "test.sh: EXADEM_BUILD names one build: set EXADEM_LAMMPS=2021 or 2025 with it" >&2
  exit 2
fi
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

for release in $releases; do
  EXADEM_LAMMPS=$release bash "$repo/scripts/setup.sh"
done

run_suite() {    # release build
  local release=$1 build=$2
  printf '\n== [test] LAMMPS %s build: %s\n' "$release" "$build"
  printf '\n== [test] unit tests (ctest)\n'
  ctest --test-dir "$build" --output-on-failure
  printf '\n== [test] Python package (pytest)\n'
  (cd "$repo/python" && /usr/bin/python3 -m pytest -q -p no:cacheprovider tests)
  printf '\n== [test] scene tests (pytest)\n'
  (cd "$repo/unittest/scenes" && /usr/bin/python3 -m pytest -q -p no:cacheprovider "${@:3}")
}

for release in $releases; do
  if [ "$release" = 2025 ]; then
    # its Python module first on the path; the default build, when there, to compare with
    build=${EXADEM_BUILD:-$repo/build-2025} other=$repo/build
    [ -x "$other/lmp" ] || other=
    PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH} EXADEM_BUILD=$build \
      EXADEM_OTHER_BUILD=$other run_suite 2025 "$build" "$@"
  else
    build=${EXADEM_BUILD:-$repo/build}
    EXADEM_BUILD=$build run_suite 2021 "$build" "$@"
  fi
done
