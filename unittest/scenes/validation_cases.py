# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""What the validation tests share: the cases of validation/ (run reduced, once per module)
and their comparisons, failing with the case's own message when it cannot run."""
import pathlib
import sys

import pytest

VALIDATION = pathlib.Path(__file__).resolve().parents[2] / "validation"
sys.path.insert(0, str(VALIDATION))

import common    # noqa: E402  (validation/common.py)


def run_quick(case_module, workdir):
    """The reduced case; its error message instead when it cannot run (LIGGGHTS or lmp
    missing, a run failing): the tests then fail with it."""
    try:
        common.liggghts_bin()
        common.exadem_lmp()
        return case_module.run(quick=True, workdir=workdir)
    except RuntimeError as err:
        return str(err)


def checks_of(case, test):
    if isinstance(case, str):
        pytest.fail(case)
    checks = [c for c in case.checks if c.test == test]
    assert checks, f"no comparisons for {test}"
    return checks


def assert_all(checks):
    bad = [f"{c.label} {c.what} [{c.where}]: {c.value:.6g} vs {c.reference:.6g}, "
           f"tolerance {c.tol:.3g}" for c in checks if not c.passed]
    assert not bad, "\n".join(bad)
