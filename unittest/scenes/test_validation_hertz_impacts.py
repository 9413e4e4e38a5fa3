# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Chung & Ooi's tests 1-5 with Hertz-Mindlin in PKG-EXADEM and LIGGGHTS, reduced set.

Runs validation/hertz_impacts.py with its quick sets (a few onset phases and angles, two
timesteps each) and asserts every comparison (each code against Hertz's impact and
rigid-body theory, and the codes against each other) within the tolerance the case
derives for it. LIGGGHTS is required: without it the tests fail.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import hertz_impacts    # noqa: E402  (validation/hertz_impacts.py)


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(hertz_impacts, tmp_path_factory.mktemp("hertz_impacts"))


@pytest.mark.parametrize("test", ["1", "2", "3", "4", "5"])
def test_hertz_impacts_within_tolerance(quick_case, test):
    checks = checks_of(quick_case, test)
    worst = max(checks, key=lambda c: c.ratio)
    report(f"validation Hertz impacts test {test}: {len(checks)} comparisons, worst |diff|/tol "
           f"{worst.ratio:.2f} ({worst.label}, {worst.what}, {worst.where})")
    assert_all(checks)


def test_hertz_impacts_compare_with_the_analytic_and_with_liggghts(quick_case):
    labels = {c.label for c in checks_of(quick_case, "1") + checks_of(quick_case, "3")}
    assert {"PKG-EXADEM vs analytic", "LIGGGHTS vs analytic", "PKG-EXADEM vs LIGGGHTS"} <= labels
