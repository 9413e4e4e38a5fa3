# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""pair exadem/sphere/kk against the plain style: the same trajectories (to round-off)
on 1 and 2 OpenMP threads, newton on and off, 1 and 2 MPI ranks, with the plain law and
with cohesion and rolling resistance; restart files read across the two; energy and
virial; errors. Runs the lmp binary (Kokkos initialises once per process)."""
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import error_of, max_diff, read_dump, run_lmp
from test_invariance import CONTINUED, DUMP, PAIRS, RUN, scene

pytestmark = pytest.mark.kokkos

# 'newton' comes from the input (the package default would be on)
KOKKOS = ("-k", "on", "t", "{threads}", "-sf", "kk", "-pk", "kokkos", "neigh", "half")


def kokkos_args(threads):
    return tuple(a.format(threads=threads) for a in KOKKOS)


def final_state(work, script, nprocs=1, extra=()):
    work.mkdir(parents=True, exist_ok=True)
    log = run_lmp(script, work, nprocs, extra)
    return read_dump(work / "final.dump"), log


def trajectory_script(pair, newton="off", steps=600):
    return scene(pair, newton=newton) + DUMP.format(every=steps, name="final.dump") + f"run {steps}\n"


@pytest.fixture(scope="module", params=list(PAIRS))
def plain(request, tmp_path_factory):
    pair = request.param
    state, log = final_state(tmp_path_factory.mktemp("plain"), trajectory_script(pair))
    return pair, state, log


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("newton", ["off", "on"])
def test_kokkos_matches_plain(plain, tmp_path, threads, newton):
    pair, reference, _ = plain
    state, log = final_state(tmp_path / "kk", trajectory_script(pair, newton), extra=kokkos_args(threads))
    assert "pair exadem/sphere/kk:" in log and re.search(r"pair build: half/\S*kk/device", log)
    assert max_diff(reference, state) < 1e-8


@pytest.mark.parametrize("newton", ["off", "on"])
def test_kokkos_two_threads_repeat_exactly(tmp_path, newton):
    """On the host each thread writes the forces of its own atoms and the shares across
    the threads' atom ranges are added after the loop in a fixed order: two runs on 2
    threads give the same bits, whichever thread finishes first."""
    script = trajectory_script("plain", newton)
    first, _ = final_state(tmp_path / "a", script, extra=kokkos_args(2))
    second, _ = final_state(tmp_path / "b", script, extra=kokkos_args(2))
    assert max_diff(first, second) == 0.0


@pytest.mark.parametrize("newton", ["off", "on"])
def test_kokkos_two_ranks_match_plain(plain, tmp_path, newton):
    """Pairs across the ranks: with newton on their history reaches the ghost's owner by
    reverse communication at each rebuild."""
    pair, reference, _ = plain
    state, _ = final_state(tmp_path / "kk2", trajectory_script(pair, newton), nprocs=2,
                           extra=kokkos_args(1))
    assert max_diff(reference, state) < 1e-8


def test_kokkos_tiled_rcb_two_ranks_match_plain(plain, tmp_path):
    """comm_style tiled with recursive-bisection balancing every 100 steps: atoms and
    their contact history move between irregular subdomains."""
    pair, reference, _ = plain
    script = scene(pair, comm_style="tiled", balance="fix lb all balance 100 1.0 rcb") \
        + DUMP.format(every=600, name="final.dump") + "run 600\n"
    state, log = final_state(tmp_path / "rcb", script, nprocs=2, extra=kokkos_args(1))
    assert "pair exadem/sphere/kk:" in log
    assert max_diff(reference, state) < 1e-8


@pytest.mark.parametrize("first,second", [("plain", "kk"), ("kk", "plain"), ("kk", "kk")])
def test_restart_read_across_plain_and_kokkos(plain, tmp_path, first, second):
    """300 steps by one, write_restart, 300 more by the other: as 600 steps of the plain
    style in one go, the contact history included. A restart written under -sf kk names
    the Kokkos atom style, so the plain pair style continues it in a LAMMPS started with
    -k on (and without -sf kk), after pair_style exadem/sphere."""
    pair, reference, _ = plain
    work = tmp_path / "split"
    work.mkdir()
    run_lmp(scene(pair) + "run 300\nwrite_restart state.restart\n", work, 1,
            () if first == "plain" else kokkos_args(2))
    start = CONTINUED
    if second == "kk":
        extra, styles = kokkos_args(2), ""
    elif first == "plain":
        extra, styles = (), ""
    else:
        extra, styles = ("-k", "on", "t", "1"), "run_style verlet/kk\n" + PAIRS[pair]
        start = CONTINUED.replace("atom_style sphere", "atom_style sphere/kk")
    state, log = final_state(work, start + "read_restart state.restart\n" + styles + RUN
                             + DUMP.format(every=300, name="final.dump") + "run 300\n", extra=extra)
    assert ("pair exadem/sphere/kk:" in log) == (second == "kk")
    assert max_diff(reference, state) < 1e-8


THERMO = """
compute         pea all pe/atom
compute         pesum all reduce sum c_pea
compute         sa all stress/atom NULL pair
compute         ssum all reduce sum c_sa[1] c_sa[2] c_sa[3]
variable        ptrace equal -(c_ssum[1]+c_ssum[2]+c_ssum[3])/(3*vol)
thermo_style    custom step pe c_pesum press v_ptrace
thermo_modify   format float %.15e
thermo          100
"""


def thermo_rows(log):
    num = r"\s+([-+]?\d[-+.\deE]*)"
    rows = re.findall(r"^\s*(\d+)" + 4 * num + r"\s*$", log, re.M)
    return np.array([[float(v) for v in r] for r in rows])


@pytest.mark.parametrize("pair", list(PAIRS))
def test_energy_and_virial_match_plain(tmp_path, pair):
    """Global and per-atom energy and virial of the /kk style, on 2 threads, equal the
    plain style's; the per-atom sums equal the global values."""
    script = scene(pair).replace("thermo          100\n", THERMO) + "run 300\n"
    (tmp_path / "p").mkdir()
    (tmp_path / "k").mkdir()
    ref = thermo_rows(run_lmp(script, tmp_path / "p"))
    kk = thermo_rows(run_lmp(script, tmp_path / "k", extra=kokkos_args(2)))
    assert ref.shape == kk.shape and ref.shape[0] >= 4
    assert np.abs(ref[:, 1]).max() > 0.0 and np.abs(ref[:, 3]).max() > 0.0
    scale = np.abs(ref[:, 1:]).max(axis=0)
    assert (np.abs(kk[:, 1:] - ref[:, 1:]).max(axis=0) <= 1e-9 * scale).all()
    # pe/atom sums to pe; the pair's per-atom virial to the pressure less the kinetic part
    assert np.allclose(kk[:, 1], kk[:, 2], rtol=1e-9, atol=1e-12 * scale[0])
    assert np.allclose(ref[:, 4], kk[:, 4], rtol=1e-9, atol=1e-12 * scale[3])


def test_coincident_atoms_are_an_error(tmp_path):
    """Through the Python API in a fresh process (Kokkos starts once per process), which
    carries the error message."""
    script = """
units lj
atom_style sphere
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1 1 1
create_atoms 1 single 1 1 1
set type 1 diameter 1.0 density 1.0
pair_style exadem/sphere
pair_coeff 1 1 kn 1e4 kt 3e3 mu 0.5 damp 0.1
fix 1 all nve/sphere
run 1
"""
    assert "pair exadem/sphere/kk: atoms 1 and 2 at the same or a NaN position" in \
        kokkos_error(script, tmp_path)


def kokkos_error(script, workdir):
    """The error a script stops with under -sf kk, through the Python API in a fresh
    process (Kokkos starts once per process; the API carries the message)."""
    probe = (
        "import sys\nfrom lammps import lammps\n"
        f"lmp = lammps(cmdargs={['-nocite', '-log', 'none', '-screen', 'none', *kokkos_args(2)]!r})\n"
        "try:\n    lmp.commands_string(sys.stdin.read())\nexcept Exception as err:\n    print(err)\n")
    res = subprocess.run([sys.executable, "-c", probe], input=script, capture_output=True, text=True,
                         cwd=workdir, timeout=120)
    return res.stdout + res.stderr


def contact_table(path):
    """The last frame of a dump local of the 13 columns of compute exadem/contacts, each
    contact as seen from its lower atom ID (the other atom's view reverses the normal and
    the tangential force), sorted."""
    lines = path.read_text().splitlines()
    start = max(k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES"))
    rows = np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])
    swap = rows[:, 0] > rows[:, 1]
    rows[swap, 0], rows[swap, 1] = rows[swap, 1].copy(), rows[swap, 0].copy()
    rows[np.ix_(swap, [4, 5, 6, 10, 11, 12])] *= -1.0
    return rows[np.lexsort((rows[:, 1], rows[:, 0]))]


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "off"), (2, "on")])
def test_contact_output_matches_plain(tmp_path, nprocs, newton):
    """compute exadem/contacts under the /kk style (a host copy of the Kokkos list and
    history, on the steps it is invoked): the plain style's rows, each contact once."""
    from test_output import CONTACT_SCENE
    columns = " ".join(f"c_c[{k}]" for k in range(1, 14))
    script = CONTACT_SCENE.format(newton=newton) + f"dump d all local 300 contacts.dump {columns}\n" \
        "dump_modify d format float %.15e\nrun 300\n"
    tables = {}
    for name, extra in (("plain", ()), ("kk", kokkos_args(2))):
        (tmp_path / name).mkdir()
        run_lmp(script, tmp_path / name, nprocs if name == "kk" else 1, extra)
        tables[name] = contact_table(tmp_path / name / "contacts.dump")
    plain, kk = tables["plain"], tables["kk"]
    assert len(plain) > 50 and plain.shape == kk.shape
    assert (plain[:, :2] == kk[:, :2]).all()
    scale = np.abs(plain).max(axis=0) + 1e-300
    assert (np.abs(kk - plain).max(axis=0) <= 1e-8 * scale).all()


def test_pair_local_is_refused_with_a_clear_error(tmp_path):
    script = scene("plain") + "compute p all pair/local dist force\ndump d all local 10 p.dump c_p[1] c_p[2]\nrun 10\n"
    assert "compute pair/local is not available with the Kokkos style" in kokkos_error(script, tmp_path)


@pytest.mark.parametrize("command,name", [
    ("pair_style exadem/sphere/kk", "pair exadem/sphere/kk"),
    ("fix w all exadem/wall/plane/kk point 0 0 0 normal 0 0 1 kn 1e4 kt 3e3 mu 0.5 damp 0.1",
     "fix w exadem/wall/plane/kk"),
    ("fix w all exadem/wall/cylinder/kk axis z center 2 2 0 radius 2 kn 1e4 kt 3e3 mu 0.5 damp 0.1",
     "fix w exadem/wall/cylinder/kk")])
def test_kokkos_style_without_kokkos_is_an_error(command, name):
    """In a LAMMPS started without -k on (this process's)."""
    msg = error_of("units lj\natom_style sphere\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n"
                   + command + "\n")
    assert f"{name} needs the KOKKOS package enabled" in msg
