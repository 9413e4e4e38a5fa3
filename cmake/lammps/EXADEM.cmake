# PKG-EXADEM as a package of a LAMMPS source tree (-D PKG_EXADEM=on), put there by
# scripts/add_to_lammps.sh: src/EXADEM (the package), src/EXADEM/KOKKOS (its /kk styles)
# and this module, which LAMMPS's CMake includes after adding src/EXADEM's sources.

include(${CMAKE_CURRENT_LIST_DIR}/EXADEM-api.cmake)
set(EXADEM_SOURCES_DIR ${LAMMPS_SOURCE_DIR}/EXADEM)
file(GLOB exadem_sources CONFIGURE_DEPENDS ${EXADEM_SOURCES_DIR}/[^.]*.cpp)

# The /kk styles, with the KOKKOS package. They are written for the Kokkos 3 interface
# and checked with Kokkos 3.4 (LAMMPS 29 Sep 2021); EXADEM_KOKKOS=off leaves them out
# where the tree's Kokkos does not take them.
option(EXADEM_KOKKOS "PKG-EXADEM's /kk styles (with PKG_KOKKOS)" ON)
if(PKG_KOKKOS AND EXADEM_KOKKOS)
  RegisterStyles(${EXADEM_SOURCES_DIR}/KOKKOS)
  file(GLOB exadem_kk_sources CONFIGURE_DEPENDS ${EXADEM_SOURCES_DIR}/KOKKOS/[^.]*.cpp)
  target_sources(lammps PRIVATE ${exadem_kk_sources})
  target_include_directories(lammps PRIVATE ${EXADEM_SOURCES_DIR}/KOKKOS)
  list(APPEND exadem_sources ${exadem_kk_sources})
endif()

# The package is C++17; LAMMPS 29 Sep 2021 builds C++11 unless told otherwise.
if(CMAKE_CXX_STANDARD LESS 17)
  set_property(TARGET lammps PROPERTY CXX_STANDARD 17)
endif()

# Eigen (header only): the principal axes of shapes
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

# No errno from sqrt and no floating-point traps (LAMMPS enables none): the compiler
# may vectorize the contact law over contacts. Results are unchanged.
set_source_files_properties(${exadem_sources} PROPERTIES COMPILE_OPTIONS
  "-fno-tree-slp-vectorize;-fno-math-errno;-fno-trapping-math")

# The forms of the LAMMPS interfaces that changed, read from this tree's headers, on the
# whole library: LAMMPS's style lists include the package's headers.
exadem_lammps_api(exadem_api ${LAMMPS_SOURCE_DIR})
if(exadem_api)
  target_compile_definitions(lammps PRIVATE ${exadem_api})
endif()
