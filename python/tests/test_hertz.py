# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""exadem.hertz against the closed forms of Hertz's elastic impact (Johnson 1985) and the
Tsuji dashpot's restitution."""
import math
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from exadem import hertz  # noqa: E402


def test_elastic_impact_closed_form():
    # energy: 1/2 = 2/5 s_max^(5/2); duration 2.9432752 s_max ((4/5) B(2/5, 1/2))
    d = hertz.dimensionless_impact(0.0)
    smax = 1.25 ** 0.4
    assert d["smax"] == pytest.approx(smax, rel=1e-8)
    assert d["tau"] == pytest.approx(0.8 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9) * smax,
                                     rel=1e-7)
    assert d["e"] == pytest.approx(1.0, abs=1e-8)
    assert d["pull"] == 0.0


@pytest.mark.parametrize("e", [0.1, 0.5, 0.7, 0.95])
def test_tsuji_restitution_is_exact(e):
    assert hertz.dimensionless_impact(hertz.damping_ratio(e))["e"] == pytest.approx(e, abs=1e-6)


def test_normal_impact_scaling():
    # t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) (the form of the closed form above)
    estar, reff, meff, v = 3.2e10, 2.5e-3, 1.0e-3, 0.7
    imp = hertz.normal_impact(estar, reff, meff, v, 1.0)
    assert imp["tc"] == pytest.approx(2.87 * (meff ** 2 / (reff * estar ** 2 * v)) ** 0.2, rel=2e-3)
    assert imp["dmax"] == pytest.approx((15 * meff * v * v / (16 * estar * math.sqrt(reff))) ** 0.4,
                                        rel=1e-8)
    slow = hertz.normal_impact(estar, reff, meff, v / 32.0, 0.5)
    fast = hertz.normal_impact(estar, reff, meff, v, 0.5)
    assert slow["tc"] / fast["tc"] == pytest.approx(2.0, rel=1e-12)      # v^(-1/5)


def test_effective_modulus_and_bad_restitution():
    assert hertz.effective_modulus(2e11, 0.3) == pytest.approx(2e11 / (2 * 0.91))
    assert hertz.effective_modulus(2e11, 0.3, math.inf, 0.0) == pytest.approx(2e11 / 0.91)
    with pytest.raises(ValueError, match="restitution"):
        hertz.damping_ratio(0.0)
