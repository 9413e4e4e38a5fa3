# Registering PKG-EXADEM with the LAMMPS CMake build (LAMMPS 29 Sep 2021 to 4 Feb 2025).
#
# exadem_register_styles(DIR): before add_subdirectory(<lammps>/cmake): our style
#   headers join LAMMPS's global style lists, so the generated style_*.h include them.
# exadem_add_to_lammps(DIR): after it: our sources and include directory on the
#   lammps target, and EXADEM among the installed packages (lmp -h, Python API).

include(${CMAKE_CURRENT_LIST_DIR}/ExaDEMLammpsApi.cmake)

# A second directory (KK_DIR, the *_kokkos variants) joins both steps when KOKKOS is on.

# The polyhedron code: left out, sources and style headers, when EXADEM_POLYHEDRA is off
# (a spheres-only package; the walls' polyhedron branch is compiled out by
# EXADEM_SPHERES_ONLY).
set(EXADEM_POLYHEDRON_FILES
  atom_vec_polyhedron pair_exadem_polyhedron fix_nve_polyhedron fix_exadem_shapes
  exadem_shape exadem_shape_command exadem_shape_io exadem_shape_mesh
  exadem_orient_command compute_exadem_feature_counts dump_exadem_vtk
  atom_vec_polyhedron_kokkos pair_exadem_polyhedron_kokkos fix_nve_polyhedron_kokkos)

# Paths of the polyhedron files in DIR (and KK_DIR) with extension EXT, into VAR.
function(exadem_polyhedron_paths var dir kk_dir ext)
  set(paths)
  foreach(name ${EXADEM_POLYHEDRON_FILES})
    list(APPEND paths ${dir}/${name}${ext} ${kk_dir}/${name}${ext})
  endforeach()
  set(${var} ${paths} PARENT_SCOPE)
endfunction()

function(exadem_register_styles pkg_dir kk_dir)
  list(APPEND CMAKE_MODULE_PATH ${LAMMPS_ROOT}/cmake/Modules)
  include(StyleHeaderUtils)
  RegisterStyles(${pkg_dir})
  if(PKG_KOKKOS)
    RegisterStyles(${kk_dir})
  endif()
  if(NOT EXADEM_POLYHEDRA)
    # out of the style lists RegisterStyles filled (those AddStyleHeader appends to)
    exadem_polyhedron_paths(skipped ${pkg_dir} ${kk_dir} .h)
    foreach(styles ANGLE ATOM_VEC BODY BOND COMMAND COMPUTE DIHEDRAL DUMP FIX IMPROPER
                   INTEGRATE KSPACE MINIMIZE NBIN NPAIR NSTENCIL NTOPO PAIR READER REGION)
      get_property(headers GLOBAL PROPERTY ${styles})
      if(headers)
        list(REMOVE_ITEM headers ${skipped})
        set_property(GLOBAL PROPERTY ${styles} "${headers}")
      endif()
    endforeach()
  endif()
endfunction()

function(exadem_add_to_lammps pkg_dir kk_dir)
  file(GLOB sources CONFIGURE_DEPENDS ${pkg_dir}/[^.]*.cpp)
  if(PKG_KOKKOS)
    file(GLOB kk_sources CONFIGURE_DEPENDS ${kk_dir}/[^.]*.cpp)
    list(APPEND sources ${kk_sources})
    target_include_directories(lammps PRIVATE ${kk_dir})
  endif()
  if(NOT EXADEM_POLYHEDRA)
    exadem_polyhedron_paths(skipped ${pkg_dir} ${kk_dir} .cpp)
    list(REMOVE_ITEM sources ${skipped})
  endif()
  target_sources(lammps PRIVATE ${sources})
  target_include_directories(lammps PRIVATE ${pkg_dir})
  # Eigen (header only) for shape preprocessing: principal axes
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  target_link_libraries(lammps PRIVATE Eigen3::Eigen)
  # Debug info for the package's own code (profiles and backtraces; no cost at run time).
  # No errno from sqrt and no floating-point traps (LAMMPS enables none): the compiler
  # may then evaluate both sides of a branch of the contact law and vectorize over
  # contacts (pair exadem/sphere's batches). Results are unchanged.
  set_source_files_properties(${sources} TARGET_DIRECTORY lammps PROPERTIES COMPILE_OPTIONS
    "-g;-fno-tree-slp-vectorize;-fno-math-errno;-fno-trapping-math")
  # the interfaces' forms on the whole library: LAMMPS's style lists include our headers
  exadem_lammps_api(api ${LAMMPS_ROOT}/src)
  if(api)
    target_compile_definitions(lammps PRIVATE ${api})
  endif()
  if(NOT EXADEM_POLYHEDRA)
    # on our sources only: LAMMPS's own keep their command lines (and ccache entries)
    set_source_files_properties(${sources} TARGET_DIRECTORY lammps PROPERTIES COMPILE_DEFINITIONS EXADEM_SPHERES_ONLY)
  endif()

  set(header ${CMAKE_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h)
  file(READ ${header} text)
  if(NOT text MATCHES "\"EXADEM\"")
    string(REPLACE "  NULL\n" "  \"EXADEM\",\n  NULL\n" text "${text}")
    file(WRITE ${header} "${text}")
  endif()
endfunction()
