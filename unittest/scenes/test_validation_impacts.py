# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Single impacts (Chung & Ooi 2011, tests 1-5) in PKG-EXADEM and LIGGGHTS, reduced set.

Runs validation/impacts.py (the case behind validation/run.py) with its quick sets: a few
onset phases and incident angles at dt = t_c/20 and t_c/100, and asserts every comparison
(each code against the analytic solutions, and the codes against each other) within the
tolerance the case derives for it. LIGGGHTS is required: without it the tests fail.
"""
import pytest

from conftest import report
from validation_cases import assert_all, checks_of, run_quick

import impacts    # noqa: E402  (validation/impacts.py, on the path through validation_cases)


@pytest.fixture(scope="module")
def quick_case(tmp_path_factory):
    return run_quick(impacts, tmp_path_factory.mktemp("impacts"))


@pytest.mark.parametrize("test", ["1", "2", "3", "4", "5"])
def test_impacts_within_tolerance(quick_case, test):
    checks = checks_of(quick_case, test)
    worst = max(checks, key=lambda c: c.ratio)
    report(f"validation impacts test {test}: {len(checks)} comparisons, worst |diff|/tol "
           f"{worst.ratio:.2f} ({worst.label}, {worst.what}, {worst.where})")
    assert_all(checks)


def test_impacts_cover_both_regimes(quick_case):
    """The reduced oblique sets keep impacts on both sides of the sliding threshold, so the
    analytic comparisons (gross sliding) and the code comparisons (sticking) both run."""
    checks = checks_of(quick_case, "3") + checks_of(quick_case, "5")
    labels = {c.label for c in checks}
    assert {"PKG-EXADEM vs analytic", "LIGGGHTS vs analytic", "PKG-EXADEM vs LIGGGHTS"} <= labels
    for scene, _ in impacts.scenes(quick=True)[2:]:
        regimes = {impacts.oblique_theory(impacts.P, scene.kind, i.vn, i.vt)["sliding"]
                   for i in scene.impacts}
        assert regimes == {True, False}, scene.title
