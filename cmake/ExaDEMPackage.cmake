# Registering PKG-EXADEM with the LAMMPS CMake build (LAMMPS 29 Sep 2021).
#
# exadem_register_styles(DIR): before add_subdirectory(<lammps>/cmake): our style
#   headers join LAMMPS's global style lists, so the generated style_*.h include them.
# exadem_add_to_lammps(DIR): after it: our sources and include directory on the
#   lammps target, and EXADEM among the installed packages (lmp -h, Python API).

# A second directory (KK_DIR, the *_kokkos variants) joins both steps when KOKKOS is on.

function(exadem_register_styles pkg_dir kk_dir)
  list(APPEND CMAKE_MODULE_PATH ${LAMMPS_ROOT}/cmake/Modules)
  include(StyleHeaderUtils)
  RegisterStyles(${pkg_dir})
  if(PKG_KOKKOS)
    RegisterStyles(${kk_dir})
  endif()
endfunction()

function(exadem_add_to_lammps pkg_dir kk_dir)
  file(GLOB sources CONFIGURE_DEPENDS ${pkg_dir}/[^.]*.cpp)
  if(PKG_KOKKOS)
    file(GLOB kk_sources CONFIGURE_DEPENDS ${kk_dir}/[^.]*.cpp)
    list(APPEND sources ${kk_sources})
    target_include_directories(lammps PRIVATE ${kk_dir})
  endif()
  target_sources(lammps PRIVATE ${sources})
  target_include_directories(lammps PRIVATE ${pkg_dir})
  # Eigen (header only) for shape preprocessing: principal axes
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  target_link_libraries(lammps PRIVATE Eigen3::Eigen)
  # Debug info for the package's own code (profiles and backtraces; no cost at run time).
  set_source_files_properties(${sources} TARGET_DIRECTORY lammps PROPERTIES COMPILE_OPTIONS "-g;-fno-tree-slp-vectorize")

  set(header ${CMAKE_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h)
  file(READ ${header} text)
  if(NOT text MATCHES "\"EXADEM\"")
    string(REPLACE "  NULL\n" "  \"EXADEM\",\n  NULL\n" text "${text}")
    file(WRITE ${header} "${text}")
  endif()
endfunction()
