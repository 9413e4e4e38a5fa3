#!/usr/bin/env bash
# Set up (idempotent) and run the whole test suite: GoogleTest kernels (ctest),
# the Python package's tests and LAMMPS-driven scene tests (pytest, through the
# LAMMPS Python API and lmp).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# EXADEM_LAMMPS=2025: the build against trixie's LAMMPS 4 Feb 2025 (scripts/setup.sh),
# its Python module first on the path
bash "$repo/scripts/setup.sh"
if [ "${EXADEM_LAMMPS:-2021}" = 2025 ]; then
  build=${EXADEM_BUILD:-$repo/build-2025}
  export PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH}
else
  build=${EXADEM_BUILD:-$repo/build}
fi
export EXADEM_BUILD=$build OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
printf '\n== [test] unit tests (ctest)\n'
ctest --test-dir "$build" --output-on-failure
printf '\n== [test] Python package (pytest)\n'
(cd "$repo/python" && /usr/bin/python3 -m pytest -q -p no:cacheprovider tests)
printf '\n== [test] scene tests (pytest)\n'
cd "$repo/unittest/scenes"
/usr/bin/python3 -m pytest -q -p no:cacheprovider "$@"
