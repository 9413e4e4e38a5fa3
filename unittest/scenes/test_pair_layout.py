# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""pair exadem/sphere's loop over the listed pairs, flat: the history fix lays the pairs
out in runs of the neighbor list's pages, with a byte per pair to the next atom i (a
run breaks where that step would pass 255). Where the pairs are read must not change
what is computed: the same trajectories with the pairs over many small pages (a run
per page), with LAMMPS's default pages, and from exadem/sphere/kk (which keeps each
pair's two atoms instead), in a scene whose atoms include 288 in a row without
neighbors (a run broken by the gap)."""
import pytest

from conftest import max_diff, read_dump, run_lmp
from test_kokkos import kokkos_args

# A dense gas in two slabs with a sparse one between (atoms 2 apart, at rest: never
# within reach of anything): after the spatial sort the sparse atoms follow each other
# in the list, without neighbors.
SCENE = """
units           lj
atom_style      sphere
atom_modify     map array
boundary        p p f
newton          off
comm_modify     vel yes
region          box block 0 12 0 12 0 40
create_box      2 box
lattice         sc 0.84
region          low block 0 12 0 12 0 8 units box
region          high block 0 12 0 12 30 38 units box
create_atoms    1 region low
create_atoms    1 region high
lattice         sc 0.125
region          mid block 0 12 0 12 12 26 units box
create_atoms    2 region mid
set             type 1 diameter 1.0 density 1.0
set             type 2 diameter 0.9 density 2.0
group           dense type 1
velocity        dense create 0.5 8271 loop geom
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.8
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.3 damp 0.1
pair_coeff      2 2 kn 4e4 kt 1e4 mu 0.8 gamman 20
neighbor        0.15 bin
neigh_modify    every 1 delay 0 check yes {pages}
fix             1 all nve/sphere
fix             w all wall/reflect zlo EDGE zhi EDGE
timestep        2e-4
dump            d all custom 600 final.dump id xu yu zu vx vy vz omegax omegay omegaz
dump_modify     d sort id format float %.16e
run             600
"""


def final_state(work, pages="", extra=()):
    work.mkdir()
    run_lmp(SCENE.format(pages=pages), work, 1, extra)
    return read_dump(work / "final.dump")


@pytest.fixture(scope="module")
def default_pages(tmp_path_factory):
    return final_state(tmp_path_factory.mktemp("layout") / "default")


def test_many_pages_match_default_pages(default_pages, tmp_path):
    # pages of 500 neighbors: about a dozen runs for 5,500 pairs
    state = final_state(tmp_path / "small", pages="one 50 page 500")
    assert max_diff(default_pages, state) < 1e-8


@pytest.mark.kokkos
def test_pairs_after_a_gap_match_kokkos(default_pages, tmp_path):
    state = final_state(tmp_path / "kk", extra=kokkos_args(1))
    assert max_diff(default_pages, state) < 1e-8


def test_sparse_atoms_stay_untouched(default_pages):
    # what the comparisons rely on: the sparse slab (the atoms created last, ids
    # 2161-2448) was not reached, its atoms still at rest
    sparse = default_pages["id"] > 2160
    assert sparse.sum() == 288
    at_rest = (default_pages["vx"][sparse] == 0.0) & (default_pages["vz"][sparse] == 0.0)
    assert at_rest.sum() >= 256
