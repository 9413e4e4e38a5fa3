# PKG-EXADEM: the LAMMPS interfaces that changed between the releases the package
# builds in (29 Sep 2021 to 4 Feb 2025, and 22 Jul 2025 as far as checked), read from
# the tree's headers (not from its date: each changed in a release of its own).
#
# exadem_lammps_api(VAR SRC): the compile definitions exadem_lammps_compat.h reads for
# the LAMMPS sources in SRC (a tree's src/), into VAR. Used by this repository's build
# and by the package's module in a user's LAMMPS tree (cmake/lammps/EXADEM.cmake).

# NAME|header|pattern: EXADEM_LMP_NAME when the header has the pattern (the newer form);
# !NAME|header|pattern: when it no longer has it.
set(EXADEM_LAMMPS_PROBES
  "ADD_REQUEST|neighbor.h|add_request\\(class Pair"
  "REGION_BY_ID|domain.h|get_region_by_id"
  "FIX_BY_STYLE_LIST|modify.h|get_fix_by_style"
  "REVERSE_COMM_OVERLOADS|comm.h|reverse_comm\\(class Fix"
  "HISTORY_TYPES|pair.h|transfer_history\\(double \\*, double \\*, int, int\\)"
  "FIELDS_AS_STRINGS|atom_vec.h|std::vector<std::string> fields_grow"
  "PERATOM_VECTOR|atom.h|std::vector<PerAtom> peratom"
  "!NO_SIZE_CUTOFF_METHODS|pair.h|virtual double atom2cut\\(int\\)")

function(exadem_lammps_api var src)
  set(defs)
  foreach(probe ${EXADEM_LAMMPS_PROBES})
    string(REPLACE "|" ";" parts "${probe}")
    list(GET parts 0 name)
    list(GET parts 1 file)
    list(GET parts 2 pattern)
    if(NOT EXISTS ${src}/${file})
      message(FATAL_ERROR "PKG-EXADEM: ${src}/${file} not found: not a LAMMPS source tree")
    endif()
    file(STRINGS ${src}/${file} found REGEX "${pattern}")
    if(name MATCHES "^!")
      string(SUBSTRING ${name} 1 -1 name)
      if(NOT found)
        list(APPEND defs EXADEM_LMP_${name})
      endif()
    elseif(found)
      list(APPEND defs EXADEM_LMP_${name})
    endif()
  endforeach()
  message(STATUS "PKG-EXADEM: LAMMPS interfaces of ${src}: ${defs}")
  set(${var} ${defs} PARENT_SCOPE)
endfunction()
