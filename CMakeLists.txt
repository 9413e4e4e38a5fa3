# PKG-EXADEM: LAMMPS (Debian's 7 Jan 2022 source) built with this package compiled in.
cmake_minimum_required(VERSION 3.16)
project(pkg-exadem CXX C)

set(LAMMPS_ROOT "" CACHE PATH "LAMMPS source tree (the Debian source package, unpacked)")
option(EXADEM_KOKKOS "Build LAMMPS's KOKKOS package and our /kk styles (external Kokkos)" ON)
option(EXADEM_CUDA "The /kk styles on GPUs: Kokkos_DIR must name a Kokkos built with CUDA (scripts/setup_cuda.sh)" OFF)
option(EXADEM_TESTS "Build the GoogleTest unit tests" ON)
option(EXADEM_POLYHEDRA "Build the polyhedron code (atom style polyhedron, its pair style, integrator, shapes, VTK dump); OFF: spheres only" ON)

if(NOT EXISTS "${LAMMPS_ROOT}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "LAMMPS_ROOT='${LAMMPS_ROOT}' is not a LAMMPS source tree; run scripts/setup.sh")
endif()
if(EXADEM_CUDA)
  if(NOT EXADEM_KOKKOS)
    message(FATAL_ERROR "EXADEM_CUDA needs EXADEM_KOKKOS on")
  endif()
  find_package(Kokkos 3 REQUIRED CONFIG)
  kokkos_check(DEVICES CUDA RETURN_VALUE exadem_kokkos_has_cuda)
  if(NOT exadem_kokkos_has_cuda)
    message(FATAL_ERROR "EXADEM_CUDA: the Kokkos at Kokkos_DIR=${Kokkos_DIR} has no CUDA backend")
  endif()
endif()
if(EXADEM_TESTS AND NOT EXADEM_POLYHEDRA)
  message(FATAL_ERROR "EXADEM_TESTS needs EXADEM_POLYHEDRA on (the unit tests cover the shape code)")
endif()

set(EXADEM_PKG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/PKG-EXADEM)
set(EXADEM_KOKKOS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/kokkos)

# LAMMPS configuration: the packages we build on or compare against.
set(BUILD_SHARED_LIBS ON CACHE BOOL "" FORCE)
set(BUILD_MPI ON CACHE BOOL "")
set(BUILD_OMP ON CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "" FORCE)
foreach(pkg GRANULAR BODY OPENMP MPIIO PYTHON)
  set(PKG_${pkg} ON CACHE BOOL "" FORCE)
endforeach()
set(PKG_KOKKOS ${EXADEM_KOKKOS} CACHE BOOL "" FORCE)
if(EXADEM_KOKKOS)
  set(EXTERNAL_KOKKOS ON CACHE BOOL "" FORCE)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ExaDEMPackage.cmake)
exadem_register_styles(${EXADEM_PKG_DIR} ${EXADEM_KOKKOS_DIR})
add_subdirectory(${LAMMPS_ROOT}/cmake lammps)
exadem_add_to_lammps(${EXADEM_PKG_DIR} ${EXADEM_KOKKOS_DIR})

# lmp from this build's driver (src/lmp/main.cpp), which makes the errors of one rank
# visible when the output goes to files.
set_property(TARGET lmp PROPERTY SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/lmp/main.cpp)
target_include_directories(lmp PRIVATE ${EXADEM_PKG_DIR})

# lmp next to liblammps at the top of the build tree.
set_target_properties(lmp lammps PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(EXADEM_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
