# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""scripts/add_to_lammps.sh on a copy of the LAMMPS tree this build was made from (hard
links: the script replaces the files it edits): LAMMPS's own CMake then takes
-D PKG_EXADEM=on, lists the package's styles and installed package, reads the tree's
interfaces, and compiles a package source with them. A second run updates the copy
without editing the lists twice; a tree that is not LAMMPS's is refused."""
import re
import shutil
import subprocess

import pytest

from conftest import BUILD, REPO

SCRIPT = REPO / "scripts" / "add_to_lammps.sh"


def lammps_root():
    cache = (BUILD / "CMakeCache.txt").read_text()
    return re.search(r"^LAMMPS_ROOT:PATH=(.*)$", cache, re.M).group(1)


def add(tree):
    return subprocess.run(["bash", str(SCRIPT), str(tree)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    copy = tmp_path_factory.mktemp("tree") / "lammps"
    subprocess.run(["cp", "-al", lammps_root(), str(copy)], check=True)
    yield copy
    shutil.rmtree(copy)


def test_the_package_builds_in_a_lammps_tree(tree, tmp_path):
    first = add(tree)
    assert first.returncode == 0, first.stderr
    assert "EXADEM added to the package lists" in first.stdout
    again = add(tree)
    assert again.returncode == 0 and "added to the package lists" not in again.stdout
    lists = (tree / "cmake" / "CMakeLists.txt").read_text()
    assert lists.count("\n  EXADEM\n") == 1 and lists.count("PKG_WITH_INCL EXADEM") == 1
    # the original tree is untouched
    assert "EXADEM" not in open(lammps_root() + "/cmake/CMakeLists.txt").read()

    build = tmp_path / "build"
    configure = subprocess.run(
        ["cmake", "-G", "Ninja", "-S", str(tree / "cmake"), "-B", str(build),
         "-D", "PKG_EXADEM=on", "-D", "PKG_GRANULAR=on", "-D", "BUILD_MPI=on"], capture_output=True, text=True)
    assert configure.returncode == 0, configure.stdout[-3000:] + configure.stderr[-3000:]
    assert "PKG-EXADEM: LAMMPS interfaces of" in configure.stdout
    styles = build / "styles"
    assert '"pair_exadem_sphere.h"' in (styles / "style_pair.h").read_text()
    assert '"fix_exadem_wall_mesh.h"' in (styles / "style_fix.h").read_text()
    assert '"EXADEM"' in (styles / "lmpinstalledpkgs.h").read_text()
    # a source that reads the compatibility header (history bits, neighbor requests)
    target = next(line.split(":")[0] for line in
                  subprocess.run(["ninja", "-C", str(build), "-t", "targets", "all"],
                                 capture_output=True, text=True).stdout.splitlines()
                  if line.split(":")[0].endswith("EXADEM/fix_exadem_contact_history.cpp.o"))
    compiled = subprocess.run(["ninja", "-C", str(build), target], capture_output=True, text=True)
    assert compiled.returncode == 0, compiled.stdout[-3000:]


def test_a_tree_that_is_not_lammps_is_refused(tmp_path):
    res = add(tmp_path)
    assert res.returncode != 0
    assert f"'{tmp_path}' is not a LAMMPS source tree with CMake support: no src/version.h" in res.stderr
    res = add(tmp_path / "nowhere")
    assert res.returncode != 0 and "is not a directory" in res.stderr
