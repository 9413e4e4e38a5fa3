# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Bad input to pair exadem/sphere gets a LAMMPS error that names the argument."""
import pytest

from conftest import commands, error_of, new_lammps

BOX = """
units lj
atom_style sphere
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 single 1 1 1
create_atoms 2 single 2 2 2
fix 1 all nve/sphere
timestep 0.0005
"""

GOOD = "kn 1e5 kt 3e4 mu 0.5 restitution 0.8"


@pytest.mark.parametrize("coeffs, expected", [
    ("kn 0 kt 3e4 mu 0.5 damp 0.1", "kn must be > 0, got 0"),
    ("kn -5 kt 3e4 mu 0.5 damp 0.1", "kn must be > 0, got -5"),
    ("kn 1e5 kt -1 mu 0.5 damp 0.1", "kt must be >= 0, got -1"),
    ("kn 1e5 kt 3e4 mu -0.1 damp 0.1", "mu must be >= 0, got -0.1"),
    ("kn 1e5 kt 3e4 mu 0.5 damp 1.5", "damp (damping ratio) must be in [0, 1], got 1.5"),
    ("kn 1e5 kt 3e4 mu 0.5 damp -0.2", "damp (damping ratio) must be in [0, 1], got -0.2"),
    ("kn 1e5 kt 3e4 mu 0.5 restitution 0", "restitution must be in (0, 1], got 0"),
    ("kn 1e5 kt 3e4 mu 0.5 restitution 1.2", "restitution must be in (0, 1], got 1.2"),
    ("kn 1e5 kt 3e4 mu 0.5 gamman -3", "gamman must be >= 0, got -3"),
    ("kn 1e5 kt 3e4 mu 0.5", "missing keyword damp, restitution or gamman"),
    ("kt 3e4 mu 0.5 damp 0.1", "missing keyword kn"),
    ("kn 1e5 mu 0.5 damp 0.1", "missing keyword kt"),
    ("kn 1e5 kt 3e4 damp 0.1", "missing keyword mu"),
    ("kn 1e5 kt 3e4 mu 0.5 damp 0.1 gamman 3", "'gamman' given after 'damp'"),
    ("kn 1e5 kt 3e4 mu 0.5 damp 0.1 stiffness 3", "unknown keyword 'stiffness'"),
    ("kn 1e5 kt 3e4 mu 0.5 damp", "keyword 'damp' expects a value"),
    ("kn abc kt 3e4 mu 0.5 damp 0.1", "abc"),
    (GOOD + " cohesion 1", "keyword 'cohesion' expects 2 values"),
    (GOOD + " cohesion -1 0.1", "cohesion force FC must be >= 0, got -1"),
    (GOOD + " cohesion 1 0", "cohesion distance DNCUT must be > 0, got 0"),
    (GOOD + " rolling -1 0.1", "rolling stiffness KR must be >= 0, got -1"),
    (GOOD + " rolling 1 -0.1", "rolling friction MUR must be >= 0, got -0.1"),
])
def test_bad_coefficients_are_named(coeffs, expected):
    msg = error_of(BOX + f"pair_style exadem/sphere\npair_coeff 1 1 {coeffs}\n")
    assert msg is not None and expected in msg, msg
    assert "pair_coeff 1 1" in msg or expected == "abc", msg


def test_missing_pair_coeff_names_the_types():
    msg = error_of(BOX + f"pair_style exadem/sphere\npair_coeff 1 1 {GOOD}\npair_coeff 2 2 {GOOD}\nrun 0\n")
    assert msg is not None and "missing pair_coeff for atom types 1 2" in msg, msg


def test_atom_style_without_rotation_is_refused():
    msg = error_of("""
units lj
atom_style atomic
region box block 0 4 0 4 0 4
create_box 1 box
pair_style exadem/sphere
""")
    assert msg is not None and "atom_style atomic lacks radius/rmass/omega/torque" in msg, msg


def test_unknown_pair_style_argument_is_named():
    msg = error_of(BOX + "pair_style exadem/sphere 1.0\n")
    assert msg is not None and "unknown argument '1.0'; expected stability check|warn" in msg, msg


def test_ghost_velocities_required():
    msg = error_of(BOX.replace("comm_modify vel yes", "") +
                   f"pair_style exadem/sphere\npair_coeff * * {GOOD}\nrun 0\n")
    assert msg is not None and "comm_modify vel yes" in msg, msg


def test_large_timestep_warns_with_collision_time(tmp_path):
    from conftest import run_lmp
    log = run_lmp(BOX + f"pair_style exadem/sphere\npair_coeff * * {GOOD}\n"
                  "set type * diameter 1.0 density 1.0\ntimestep 0.001\nrun 0\n", tmp_path)
    # m = pi/6, meff = pi/12, z(e=0.8) = 0.0709: t_c = pi / sqrt(kn/meff (1 - z^2))
    assert "shortest collision time t_c = 0.0050" in log, log
    assert "WARNING: pair exadem/sphere: timestep 0.001 > t_c/10" in log, log


def test_coincident_atoms_are_named():
    msg = error_of(BOX + "create_atoms 1 single 1 1 1\n"
                   f"pair_style exadem/sphere\npair_coeff * * {GOOD}\nrun 0\n")
    assert msg is not None and "atoms 1 and 3 at the same or a NaN position" in msg, msg


def test_nan_position_is_named():
    lmp = new_lammps()
    commands(lmp, BOX + "create_atoms 1 single 1.5 1 1\n"
             f"pair_style exadem/sphere\npair_coeff * * {GOOD}\nrun 0\n")
    ids = lmp.numpy.extract_atom("id")
    x = lmp.numpy.extract_atom("x")
    x[list(ids).index(3)][0] = float("nan")    # atom 3, touching atom 1
    with pytest.raises(Exception, match="NaN position"):
        lmp.command("run 1 pre no post no")
    lmp.close()


def test_stiff_rolling_spring_warns_with_its_period(tmp_path):
    from conftest import run_lmp
    log = run_lmp(BOX + f"pair_style exadem/sphere\npair_coeff * * {GOOD} rolling 1e6 0.1\n"
                  "set type * diameter 1.0 density 1.0\ntimestep 0.0001\nrun 0\n", tmp_path)
    # I = 2/5 m r^2 = pi/60, I_eff = pi/120: t_r = pi sqrt(I_eff / kr) = 5.08e-4
    assert "rolling-spring half period t_r = 0.000508" in log, log
    assert "WARNING: pair exadem/sphere: timestep 0.0001 > t_r/10" in log, log
    assert "> t_c/10" not in log


def test_rolling_turned_on_after_a_run_is_named():
    msg = error_of(BOX + f"pair_style exadem/sphere\npair_coeff * * {GOOD}\n"
                   "set type * diameter 1.0 density 1.0\nrun 0\n"
                   f"pair_coeff * * {GOOD} rolling 10 0.1\nrun 0\n")
    assert msg is not None and "the contact history changed size after the first run" in msg, msg


def test_restart_with_other_rolling_setting_is_named(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from conftest import commands, new_lammps
    first = new_lammps()
    commands(first, BOX + f"pair_style exadem/sphere\npair_coeff * * {GOOD} rolling 10 0.1\n"
             "set type * diameter 1.0 density 1.0\nrun 0\nwrite_restart r.restart\n")
    first.close()
    msg = error_of(f"read_restart r.restart\ncomm_modify vel yes\npair_coeff * * {GOOD}\nrun 0\n")
    assert msg is not None and "the restart file's contact history has 8 values per pair" in msg, msg


def test_wall_restart_with_other_rolling_setting_is_named(tmp_path, monkeypatch):
    """A wall's contacts are stored with their values per contact: a wall given again
    after read_restart with rolling resistance turned off names the mismatch."""
    monkeypatch.chdir(tmp_path)
    wall = "fix w all exadem/wall/plane point 0 0 0.6 normal 0 0 1 " + GOOD
    first = new_lammps()
    commands(first, BOX + f"pair_style exadem/sphere\npair_coeff * * {GOOD}\n"
             f"set type * diameter 1.0 density 1.0\n{wall} rolling 10 0.1\nrun 2\n"
             "write_restart r.restart\n")
    first.close()
    msg = error_of("read_restart r.restart\ncomm_modify vel yes\nfix 1 all nve/sphere\n"
                   f"{wall}\nrun 0\n")
    assert msg is not None and "restart: 9 values per wall contact, not 6" in msg, msg


def test_tiled_communication_with_newton_on_is_named():
    msg = error_of(BOX.replace("comm_modify vel yes", "comm_modify vel yes\ncomm_style tiled")
                   + f"pair_style exadem/sphere\npair_coeff * * {GOOD}\nrun 0\n")
    assert msg is not None and "comm_style tiled needs newton off" in msg, msg
