# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Silo discharge through a slot in PKG-EXADEM and LIGGGHTS, reduced set (validation/silo.py).

Runs the case behind validation/run.py with the widest slot only (about 4000 spheres
settled on a floor of fixed spheres, the slot opened, 0.5 s of discharge; both codes,
and PKG-EXADEM with the restitution raised by the largest difference the two codes'
dashpots make: three runs, about a minute on two cores) and asserts that the codes'
mass flow rates agree within the tolerance the case derives (three standard errors of
the difference plus the allowance for the laws' differences), and that the allowance
covers that change of restitution. The full case (three slot widths, Beverloo's law) is
`validation/run.py --case silo`. LIGGGHTS is required: without it the tests fail.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import silo    # noqa: E402  (validation/silo.py, on the path through validation_cases)


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(silo, tmp_path_factory.mktemp("silo"))


def test_silo_flow_rates_agree(quick_case):
    checks = checks_of(quick_case, "codes")
    assert len(checks) == len(silo.scene(quick=True).slots)
    for c in checks:
        assert c.value > 0.0 and c.reference > 0.0, c
        report(f"validation silo {c.where}: flow rate PKG-EXADEM {c.value:.4f} kg/s, LIGGGHTS "
               f"{c.reference:.4f} kg/s, |diff| {abs(c.error):.4f}, tolerance {c.tol:.4f}")
    assert_all(checks)


def test_silo_allowance_covers_the_dashpots_difference(quick_case):
    checks = checks_of(quick_case, "allowance")
    for c in checks:
        report(f"validation silo {c.label} {c.where}: {c.value:.4f} against {c.reference:.4f} "
               f"kg/s, tolerance {c.tol:.4f}")
    assert_all(checks)
