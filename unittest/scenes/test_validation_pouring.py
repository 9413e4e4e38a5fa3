# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Poured packings in PKG-EXADEM and LIGGGHTS, reduced set (validation/pouring.py).

Runs the case behind validation/run.py with one seed (2048 spheres settled on a floor,
mu = 0.1 and 0.5, both codes: four runs, about 40 s on two cores) and asserts each
comparison of the codes' packing fraction and coordination numbers within the tolerance
the case derives (three standard errors from the spread over the slab's columns plus the
allowance for the laws' differences), and that the physics shows in both codes: the
packing is looser and less connected at the higher friction, and its values lie in the
range poured packings have. LIGGGHTS is required: without it the tests fail.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import pouring    # noqa: E402  (validation/pouring.py, on the path through validation_cases)


MUS = pouring.scene(quick=True).mus


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(pouring, tmp_path_factory.mktemp("pouring"))


@pytest.mark.parametrize("mu", MUS)
def test_pouring_codes_agree(quick_case, mu):
    checks = checks_of(quick_case, f"mu={mu}")
    assert {c.what for c in checks} == {what for _, what in pouring.QUANTITIES}
    for c in checks:
        report(f"validation pouring mu={mu} {c.what}: PKG-EXADEM {c.value:.4f}, LIGGGHTS "
               f"{c.reference:.4f}, |diff| {abs(c.error):.4f}, tolerance {c.tol:.4f}")
    assert_all(checks)


def test_pouring_friction_loosens_the_packing(quick_case):
    """phi and Z drop from mu = 0.1 to 0.5 in each code, beyond three standard errors."""
    checks = checks_of(quick_case, "friction")
    assert {c.label for c in checks} == {"PKG-EXADEM", "LIGGGHTS"}
    assert len(checks) == 4
    for c in checks:
        assert c.value > 0, f"{c.label} {c.what}: {c.value:.4g}"
        report(f"validation pouring {c.label} {c.what}: {c.value:.4f} ({c.where})")
    assert_all(checks)


def test_pouring_values_plausible(quick_case):
    """phi between random loose and random close packing, Z without rattlers between the
    isostatic limits (4 frictional, 6 frictionless, plus the overlaps' contacts)."""
    checks = checks_of(quick_case, "plausible")
    assert len(checks) == 2 * 2 * len(MUS)
    assert_all(checks)


def test_pouring_settled_and_contacts_consistent(quick_case):
    """The packings are at rest at the end, and each code's own contact list is the one
    the measurement finds from the positions."""
    checks = checks_of(quick_case, "settled") + checks_of(quick_case, "contacts")
    for c in checks:
        if c.test == "settled" and "kinetic" in c.what:
            report(f"validation pouring {c.label} {c.what}: {c.value:.3g} ({c.where})")
    assert_all(checks)
