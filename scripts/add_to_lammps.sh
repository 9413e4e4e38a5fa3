#!/usr/bin/env bash
# Adds PKG-EXADEM to a LAMMPS source tree (29 Sep 2021 or later), as a package of
# that tree's CMake build: afterwards `cmake -D PKG_EXADEM=on ../cmake` builds it in.
#
#   bash scripts/add_to_lammps.sh /path/to/lammps
#
# Copies src/PKG-EXADEM to <lammps>/src/EXADEM and kokkos/ to <lammps>/src/EXADEM/KOKKOS,
# this package's CMake module to <lammps>/cmake/Modules/Packages/EXADEM.cmake, and adds
# EXADEM to the tree's package lists in cmake/CMakeLists.txt. Run it again to update
# the tree's copy (the files are replaced; the lists are edited once).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
die() { echo "add_to_lammps.sh: $*" >&2; exit 1; }

[ $# -eq 1 ] || die "usage: bash scripts/add_to_lammps.sh LAMMPS_SOURCE_TREE"
[ -d "$1" ] || die "'$1' is not a directory"
lammps=$(cd "$1" && pwd)
lists=$lammps/cmake/CMakeLists.txt
for f in src/version.h src/pair.h cmake/CMakeLists.txt cmake/Modules/StyleHeaderUtils.cmake; do
  [ -f "$lammps/$f" ] || die "'$lammps' is not a LAMMPS source tree with CMake support: no $f"
done
version=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$lammps/src/version.h")
grep -q 'set(STANDARD_PACKAGES' "$lists" && grep -q 'foreach(PKG_WITH_INCL .*KOKKOS' "$lists" \
  || die "$lists has no STANDARD_PACKAGES list or no list of package modules with KOKKOS (LAMMPS '$version'; 29 Sep 2021 or later is needed)"
[ -d "$lammps/src/PKG-EXADEM" ] && die "'$lammps/src/PKG-EXADEM' exists: a copy for LAMMPS's make build? remove it first"

echo "PKG-EXADEM into LAMMPS $version at $lammps"
pkg=$lammps/src/EXADEM
rm -rf "$pkg"
mkdir -p "$pkg/KOKKOS"
cp "$repo"/src/PKG-EXADEM/*.h "$repo"/src/PKG-EXADEM/*.cpp "$repo"/src/PKG-EXADEM/README "$pkg/"
cp "$repo"/kokkos/*.h "$repo"/kokkos/*.cpp "$pkg/KOKKOS/"
cp "$repo/cmake/lammps/EXADEM.cmake" "$lammps/cmake/Modules/Packages/EXADEM.cmake"
cp "$repo/cmake/ExaDEMLammpsApi.cmake" "$lammps/cmake/Modules/Packages/EXADEM-api.cmake"
echo "  src/EXADEM: $(ls "$pkg" | grep -c '\.cpp$') sources, src/EXADEM/KOKKOS: $(ls "$pkg/KOKKOS" | grep -c '\.cpp$')"

# EXADEM among the standard packages (its PKG_EXADEM option, sources and styles) and
# among the modules included after the packages' sources (with the accelerators').
if ! grep -qx '  EXADEM' "$lists"; then
  sed -i 's/^set(STANDARD_PACKAGES$/&\n  EXADEM/' "$lists"
  sed -i 's/^\(foreach(PKG_WITH_INCL\) \(.*KOKKOS.*\)$/\1 EXADEM \2/' "$lists"
  grep -qx '  EXADEM' "$lists" && grep -q 'foreach(PKG_WITH_INCL EXADEM .*KOKKOS' "$lists" \
    || die "could not add EXADEM to the package lists of $lists"
  echo "  cmake/CMakeLists.txt: EXADEM added to the package lists"
fi
cat <<MSG
Done. Build LAMMPS with the package (Eigen 3 is needed: Debian's libeigen3-dev):
  mkdir build && cd build
  cmake -D PKG_EXADEM=on -D PKG_GRANULAR=on ../cmake      # your other options as usual
  cmake --build . -j
With -D PKG_KOKKOS=on the /kk styles are built too (-D EXADEM_KOKKOS=off leaves them out).
MSG
