#!/usr/bin/env bash
# Build the CUDA variant of LAMMPS + PKG-EXADEM (Kokkos CUDA backend) on a Debian
# bookworm machine; no GPU is needed to build. Runs scripts/setup.sh first (sources,
# caches), then:
#   1. Debian's CUDA toolkit (non-free nvidia-cuda-toolkit, CUDA 11.8) and g++-11 (the
#      newest host compiler that CUDA 11.8 accepts), installed through a private apt
#      configuration that adds contrib and non-free (the system's sources are not touched);
#   2. Kokkos 3.4.01 with CUDA (+ Serial, OpenMP on the host), for the architecture
#      EXADEM_CUDA_ARCH (default AMPERE80: its PTX runs on newer chips such as H100);
#   3. LAMMPS with the package in $EXADEM_CUDA_BUILD, nvcc_wrapper as the C++ compiler;
#   4. a tarball (lmp, the libraries, libcudart) to carry to a GPU host without network.
# Idempotent and cached like setup.sh. The /kk styles then run on the GPU with
#   lmp -k on g 1 -sf kk -pk kokkos neigh half newton off -in in.file
#
# Environment (besides setup.sh's):
#   EXADEM_CUDA_BUILD  build directory          (default: <repo>/build-cuda)
#   EXADEM_CUDA_ARCH   Kokkos architecture name (default: AMPERE80)
#   EXADEM_CUDA_MPI    build with MPI (default: on; off makes a one-rank lmp that needs no
#                      Open MPI on the GPU host: the bundle then carries everything it needs)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${EXADEM_CACHE:-$HOME/.cache/pkg-exadem}
build=${EXADEM_CUDA_BUILD:-$repo/build-cuda}
arch=${EXADEM_CUDA_ARCH:-AMPERE80}
mpi=${EXADEM_CUDA_MPI:-on}
jobs=${EXADEM_JOBS:-$(nproc)}
step() { printf '\n== [setup-cuda] %s\n' "$*"; }

bash "$repo/scripts/setup.sh"

# --- 1. CUDA toolkit and host compiler ------------------------------------
if ! command -v nvcc >/dev/null || ! command -v g++-11 >/dev/null; then
  step "installing nvidia-cuda-toolkit (non-free) and g++-11 (about 5 minutes)"
  aptdir=$cache/apt-nonfree
  mkdir -p "$aptdir/lists/partial"
  uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  keyring=$(awk '/^Signed-By:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  uri=${uri:-http://deb.debian.org/debian}
  keyring=${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}
  echo "deb [signed-by=$keyring] $uri bookworm main contrib non-free" > "$aptdir/sources.list"
  opts=(-o "Dir::Etc::SourceList=$aptdir/sources.list" -o Dir::Etc::SourceParts=/nonexistent
        -o "Dir::State::Lists=$aptdir/lists")
  export DEBIAN_FRONTEND=noninteractive
  apt-get "${opts[@]}" update -qq
  apt-get "${opts[@]}" install -y -qq --no-install-recommends nvidia-cuda-toolkit g++-11
fi
echo "nvcc: $(nvcc --version | tail -n1)"

# --- 2. Kokkos with CUDA --------------------------------------------------
kokkos_src=$cache/src/kokkos-3.4.01
kokkos_prefix=$cache/kokkos-cuda-$arch
export NVCC_WRAPPER_DEFAULT_COMPILER=g++-11
export CCACHE_DIR=$cache/ccache CCACHE_BASEDIR=$repo CCACHE_NOHASHDIR=1
wrapper=$kokkos_src/bin/nvcc_wrapper
if [ ! -f "$kokkos_prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]; then
  step "building Kokkos 3.4.01 (CUDA $arch, OpenMP, Serial)"
  cmake -S "$kokkos_src" -B "$cache/kokkos-cuda-build-$arch" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$wrapper" -DCMAKE_INSTALL_PREFIX="$kokkos_prefix" \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=ON -DKokkos_CXX_STANDARD=17 \
    -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_"$arch"=ON \
    -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON > "$cache/kokkos-cuda-$arch.log" 2>&1 ||
    { tail -n 40 "$cache/kokkos-cuda-$arch.log"; exit 1; }
  cmake --build "$cache/kokkos-cuda-build-$arch" -j "$jobs"
  cmake --install "$cache/kokkos-cuda-build-$arch" >/dev/null
fi

# --- 3. LAMMPS + PKG-EXADEM -----------------------------------------------
step "building LAMMPS + PKG-EXADEM with Kokkos CUDA in $build"
lammps_src=$(ls -d "$cache"/src/lammps-*/ | head -n1); lammps_src=${lammps_src%/}
mkdir -p "$build"
cmake -S "$repo" -B "$build" -G Ninja -DLAMMPS_ROOT="$lammps_src" -DEXADEM_KOKKOS=on \
  -DEXADEM_CUDA=on -DEXADEM_TESTS=off -DBUILD_MPI="$mpi" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$wrapper" -DCMAKE_C_COMPILER=gcc-11 \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache \
  -DKokkos_DIR="$kokkos_prefix/lib/cmake/Kokkos" -DPython_EXECUTABLE=/usr/bin/python3 \
  > "$build/configure.log" 2>&1 || { tail -n 40 "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"

# --- 4. what a GPU host needs ---------------------------------------------
step "packing lmp and its libraries"
bundle=$build/lmp-cuda
rm -rf "$bundle"; mkdir -p "$bundle/lib"
cp "$build/lmp" "$bundle/"
# every library the loader resolves, but the C library's own (the host has those) and
# the GPU driver (it comes with the host's driver)
for lib in $(ldd "$build/lmp" "$build/liblammps.so.0" | awk '$3 ~ /^\// {print $3}' | sort -u); do
  case $(basename "$lib") in
    libc.so*|libm.so*|libpthread.so*|libdl.so*|librt.so*|ld-linux*|libcuda.so*) ;;
    *) cp -L "$lib" "$bundle/lib/" ;;
  esac
done
printf '#!/bin/sh\nhere=$(cd "$(dirname "$0")" && pwd)\nLD_LIBRARY_PATH="$here/lib:${LD_LIBRARY_PATH:-}" exec "$here/lmp" "$@"\n' \
  > "$bundle/run-lmp"
chmod +x "$bundle/run-lmp"
tar -C "$build" -cJf "$build/lmp-cuda.tar.xz" lmp-cuda
step "done: $build/lmp ($(du -h "$build/lmp-cuda.tar.xz" | cut -f1) bundle: $build/lmp-cuda.tar.xz)"
"$build/lmp" -h | grep -o "exadem/[a-z/]*kk[a-z/]*" | sort -u | tr '\n' ' '; echo
