# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Poured packings with Hertz-Mindlin in PKG-EXADEM and LIGGGHTS, reduced set
(validation/hertz_bulk.py: one seed, mu = 0.1 and 0.5, four runs of 2048 spheres, about a
minute on two cores; the drum runs in the full set only).

Asserts each comparison of the codes' packing fraction and coordination numbers within the
case's tolerance (three standard errors from the slab's columns plus the linear case's
allowance), and the physics in both codes: looser at the higher friction, values in the
range of poured packings, settled, each code's contacts the geometry's. LIGGGHTS is
required: without it the tests fail.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import hertz_bulk    # noqa: E402  (validation/hertz_bulk.py)
import pouring       # noqa: E402


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(hertz_bulk, tmp_path_factory.mktemp("hertz_bulk"))


@pytest.mark.parametrize("mu", pouring.scene(quick=True).mus)
def test_hertz_pouring_codes_agree(quick_case, mu):
    checks = checks_of(quick_case, f"pouring mu={mu}")
    assert {c.what for c in checks} == {what for _, what in pouring.QUANTITIES}
    for c in checks:
        report(f"validation Hertz pouring mu={mu} {c.what}: PKG-EXADEM {c.value:.4f}, LIGGGHTS "
               f"{c.reference:.4f}, |diff| {abs(c.error):.4f}, tolerance {c.tol:.4f}")
    assert_all(checks)


@pytest.mark.parametrize("test", ["friction", "plausible", "settled", "contacts"])
def test_hertz_pouring_physics(quick_case, test):
    checks = checks_of(quick_case, f"pouring {test}")
    assert {c.label for c in checks} == {"PKG-EXADEM", "LIGGGHTS"}
    assert_all(checks)
