# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix deposit with pair exadem/sphere and exadem/sphere/kk: the neighbor cutoff covers the
deposited spheres (a small sphere placed before must not set it) and they land without
overlapping. fix pour (which refuses the KOKKOS package in this LAMMPS version) against
gran/hooke/history is test_validation_feeding.py's, from validation/feeding.py."""
import numpy as np
import pytest

from conftest import run_lmp
import validation_cases    # noqa: F401  (validation/ on the path)
import feeding            # noqa: E402  (validation/feeding.py: the pour's law and measurements)

DT = feeding.DT


@pytest.mark.parametrize("kokkos", [False, pytest.param(True, marks=pytest.mark.kokkos)])
def test_deposit_sets_the_cutoff(tmp_path, kokkos):
    """fix deposit of spheres of diameter 1 (its atoms' radius 0.5) next to a sphere of
    diameter 0.25: the neighbor cutoff is 0.5 + 0.5 + skin, not the small sphere's; the
    deposited spheres land without overlapping."""
    log = run_lmp(f"""
units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 6 0 6 0 10
create_box 1 box
create_atoms 1 single 3 3 0.125
set atom 1 diameter 0.25
{feeding.POUR_LAW["exadem"]}
neighbor 0.2 bin
region feed block 0 6 0 6 6 9
fix dep all deposit 20 1 100 4567 region feed near 1.0 vz -1 -1
fix g all gravity 1.0 vector 0 0 -1
fix 1 all nve/sphere
timestep {DT}
dump d all custom 1000 pour.dump id x y z radius
run 20000
""", tmp_path, extra=("-k", "on", "t", "1", "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton",
                      "off") if kokkos else ())
    line = next(l for l in log.splitlines() if "master list distance cutoff" in l)
    assert abs(float(line.split("=")[1]) - 1.2) < 1e-9, line
    last = feeding.dump_frames(tmp_path / "pour.dump")[-1]
    assert len(last["z"]) == 21
    x = np.stack([last["x"], last["y"], last["z"]], axis=1)
    assert feeding.deepest_overlap(x, last["radius"], 6.0) < 0.01
