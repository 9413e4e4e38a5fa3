/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: compiler-specific hints, in one place.

   Every hint has a plain fallback: a compiler without it builds the same
   code, only without the hint. None changes a result.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_COMPILER_H
#define LMP_EXADEM_COMPILER_H

#if defined(__GNUC__) || defined(__clang__)
#define EXADEM_GNU_LIKE 1
#else
#define EXADEM_GNU_LIKE 0
#endif

// Host and device functions in a CUDA build, whichever headers came first.
#if defined(__CUDACC__)
#define EXADEM_INLINE __host__ __device__ inline
#elif defined(KOKKOS_INLINE_FUNCTION)
#define EXADEM_INLINE KOKKOS_INLINE_FUNCTION
#else
#define EXADEM_INLINE inline
#endif

// Inlined into each loop that calls it (a function that is most of its loop).
#if defined(__CUDACC__)
#define EXADEM_FORCE_INLINE __host__ __device__ __forceinline__
#elif defined(KOKKOS_FORCEINLINE_FUNCTION)
#define EXADEM_FORCE_INLINE KOKKOS_FORCEINLINE_FUNCTION
#elif EXADEM_GNU_LIKE
#define EXADEM_FORCE_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define EXADEM_FORCE_INLINE __forceinline
#else
#define EXADEM_FORCE_INLINE inline
#endif

// The same for a lambda, after its parameter list.
#if EXADEM_GNU_LIKE && !defined(__CUDACC__)
#define EXADEM_LAMBDA_FORCE_INLINE __attribute__((always_inline))
#else
#define EXADEM_LAMBDA_FORCE_INLINE
#endif

// Kept out of line (a rare path that would crowd the loop it is called from).
#if EXADEM_GNU_LIKE
#define EXADEM_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define EXADEM_NOINLINE __declspec(noinline)
#else
#define EXADEM_NOINLINE
#endif

// Data a loop will read (or write) soon, fetched into the cache meanwhile.
#if EXADEM_GNU_LIKE && !defined(__CUDA_ARCH__)
#define EXADEM_PREFETCH(address) __builtin_prefetch(address)
#define EXADEM_PREFETCH_WRITE(address) __builtin_prefetch(address, 1)
#else
#define EXADEM_PREFETCH(address) ((void) 0)
#define EXADEM_PREFETCH_WRITE(address) ((void) 0)
#endif

// The next loop's iterations are independent (vectorize it); unroll a short loop.
#if defined(__GNUC__) && !defined(__clang__)
#define EXADEM_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#define EXADEM_UNROLL_8 _Pragma("GCC unroll 8")
#elif defined(__clang__)
#define EXADEM_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#define EXADEM_UNROLL_8 _Pragma("clang loop unroll_count(8)")
#else
#define EXADEM_INDEPENDENT_ITERATIONS
#define EXADEM_UNROLL_8
#endif

// A hot host loop compiled also for AVX2 and for AVX-512 where the compiler can;
// the widest the processor runs is picked when the library loads.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && \
    !defined(__INTEL_COMPILER) && !defined(__INTEL_LLVM_COMPILER)
#define EXADEM_VECTOR_CLONES \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define EXADEM_VECTOR_CLONES
#endif

#endif
