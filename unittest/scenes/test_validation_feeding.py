# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Filling scenes, reduced set of validation/feeding.py: fix pour with exadem/sphere against
LAMMPS's gran/hooke/history (two seeds each: the packing fraction of the bed, the deepest
overlap under 1% of a diameter, the neighbor cutoff from the largest poured sphere, not
from the small one placed before the pour), and beds of 300 cubes and 300 octahedra fed by fix
exadem/insert, their packing fractions within the published range of random packings
(Baker & Kudrolli 2010, Xiang et al. 2016). About two minutes on two cores."""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of

import common    # noqa: E402  (validation/, on the path through validation_cases)
import feeding   # noqa: E402


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    try:
        common.exadem_lmp()
    except RuntimeError as err:
        pytest.fail(str(err))
    return feeding.run(quick=True, workdir=tmp_path_factory.mktemp("feeding"))


@pytest.mark.parametrize("test", ["pour", "pour-overlap", "pour-cutoff", "bed"])
def test_feeding(quick_case, test):
    checks = checks_of(quick_case, test)
    for c in checks:
        report(f"validation feeding {c.label} {c.what} [{c.where}]: {c.value:.4f} vs {c.reference:.4f}, "
               f"tolerance {c.tol:.4f}")
    assert_all(checks)
