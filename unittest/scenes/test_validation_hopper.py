# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Discharge of an STL silo in PKG-EXADEM and LIGGGHTS, reduced set (validation/hopper.py).

Runs the case behind validation/run.py with the widest outlet only (about 3400 spheres
settled in a flat-bottomed cylindrical silo given to both codes as the same STL files,
the outlet opened, 0.45 s of discharge; both codes, two runs, about three minutes on two
cores) and asserts that the codes' mass flow rates agree within the tolerance the case
derives (three standard errors of the difference plus the allowance for the laws'
differences). The full case (three outlets, Beverloo's law) is
`validation/run.py --case hopper`. LIGGGHTS is required: without it the test fails.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import hopper    # noqa: E402  (validation/hopper.py, on the path through validation_cases)


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(hopper, tmp_path_factory.mktemp("hopper"))


def test_stl_silo_flow_rates_agree(quick_case):
    checks = checks_of(quick_case, "codes")
    assert len(checks) == len(hopper.scene(quick=True).outlets)
    for c in checks:
        assert c.value > 0.0 and c.reference > 0.0, c
        report(f"validation hopper {c.where}: flow rate PKG-EXADEM {c.value:.4f} kg/s, LIGGGHTS "
               f"{c.reference:.4f} kg/s, |diff| {abs(c.error):.4f}, tolerance {c.tol:.4f}")
    assert_all(checks)
