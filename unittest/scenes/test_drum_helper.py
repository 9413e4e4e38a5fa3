# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""python/exadem/drum.py (angle of repose of a rotating drum) against synthetic beds of
known surface slope, and its LAMMPS dump reader on handwritten text. No LAMMPS needed."""
import math
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))
from exadem import drum  # noqa: E402

D = 1.0           # particle diameter
R_DRUM = 25.0     # drum radius (25 d)
THICK = 8.0       # slice along the axis


def random_bed(angle_deg, seed=1, saltating=0, tilt_sign=1.0, fill=0.37):
    """As bed(), random: jittered cubic lattice of spacing 1.05 d, jitter 0.05 d (a dense,
    disordered bed without overlaps), and a few saltating particles above the surface."""
    rng = np.random.default_rng(seed)
    b = tilt_sign * math.tan(math.radians(angle_deg))
    t = 2 * math.pi * fill
    for _ in range(60):
        t -= (t - math.sin(t) - 2 * math.pi * fill) / (1 - math.cos(t))
    h = R_DRUM * math.cos(t / 2)
    a = -h * math.sqrt(1 + b * b)
    rc = R_DRUM - 0.5 * D
    sp = 1.05 * D
    g = np.arange(-R_DRUM, R_DRUM, sp)
    uu, ww, ss = np.meshgrid(g, g, np.arange(0, THICK, sp), indexing="ij")
    pts = np.column_stack([uu.ravel(), ww.ravel(), ss.ravel()])
    pts += rng.uniform(0, sp, 3) + rng.uniform(-0.025, 0.025, pts.shape) * D
    keep = (np.hypot(pts[:, 0], pts[:, 1]) <= rc) & (pts[:, 1] <= a + b * pts[:, 0])
    pts = pts[keep]
    if saltating:
        u = rng.uniform(-0.6 * R_DRUM, 0.6 * R_DRUM, saltating)
        fly = np.column_stack([u, a + b * u + rng.uniform(0.5, 3.0, saltating) * D,
                               rng.uniform(0, THICK, saltating)])
        fly = fly[np.hypot(fly[:, 0], fly[:, 1]) <= rc]
        pts = np.vstack([pts, fly])
    return pts, a, b


def to_snapshot(pts, frame_axes=("x", "y", "z"), step=0, radius=0.5 * D):
    """Embed (u, w, s) points in 3-d: frame_axes names the 3-d axes of u, s, w (default:
    u = x, axis s = y, w = z: a drum about y under gravity -z)."""
    cols = {"id": np.arange(1, len(pts) + 1), "type": np.ones(len(pts), np.int64),
            "radius": np.full(len(pts), radius)}
    xyz = {}
    for comp, (name, sign) in zip((pts[:, 0], pts[:, 2], pts[:, 1]), frame_axes_signed(frame_axes)):
        xyz[name] = sign * comp
    for k in ("x", "y", "z"):
        cols[k] = xyz[k]
    box = np.array([[-R_DRUM, R_DRUM], [-R_DRUM, R_DRUM], [-R_DRUM, R_DRUM]])
    return drum.Snapshot(step, box, cols)


def frame_axes_signed(names):
    return [(n.lstrip("+-"), -1.0 if n.startswith("-") else 1.0) for n in names]


@pytest.mark.parametrize("angle", [20.0, 30.0, 35.0])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_angle_of_a_random_bed_under_a_known_plane(angle, sign):
    pts, _, _ = random_bed(angle, seed=int(angle), tilt_sign=sign)
    fit = drum.measure(to_snapshot(pts), drum.DrumFrame("y", "-z"), radius=R_DRUM)
    assert abs(fit.angle - angle) < 1.0, fit
    assert np.sign(fit.slope) == sign
    assert 0 < fit.error < 1.0
    assert fit.used.sum() >= 5


def test_no_bias_over_many_beds():
    """One bed scatters by 0.3-0.5 deg (R = 25 d, 8 d thick); the mean of 12 has no bias."""
    for angle in (20.0, 35.0):
        got = [drum.measure(to_snapshot(random_bed(angle, seed=100 + k)[0]), radius=R_DRUM).angle
               for k in range(12)]
        assert abs(np.mean(got) - angle) < 0.3, got


@pytest.mark.parametrize("angle", [20.0, 30.0, 35.0])
def test_angle_of_a_lattice_bed_with_saltating_particles(angle):
    """A hexagonal lattice (rows of spheres in contact) and 150 particles flying above the
    surface: the saltating layer is ignored."""
    rng = np.random.default_rng(7)
    h = math.sqrt(3) / 2 * D
    g = np.arange(-R_DRUM, R_DRUM, D)
    rows = np.arange(-R_DRUM, R_DRUM, h)
    uu, ww, ss = np.meshgrid(g, rows, np.arange(0.0, THICK, D), indexing="ij")
    uu = uu + 0.5 * D * (np.round(ww / h) % 2)
    pts = np.column_stack([uu.ravel(), ww.ravel(), ss.ravel()])
    # rotate the lattice so its rows are not aligned with the surface
    c, s = math.cos(0.3), math.sin(0.3)
    pts[:, :2] = pts[:, :2] @ np.array([[c, s], [-s, c]])
    b, a = math.tan(math.radians(angle)), -8.0
    keep = (np.hypot(pts[:, 0], pts[:, 1]) <= R_DRUM - 0.5 * D) & (pts[:, 1] <= a + b * pts[:, 0])
    u = rng.uniform(-15, 15, 150)
    fly = np.column_stack([u, a + b * u + rng.uniform(0.8, 3.0, 150), rng.uniform(0, THICK, 150)])
    pts = np.vstack([pts[keep], fly[np.hypot(fly[:, 0], fly[:, 1]) <= R_DRUM - 0.5 * D]])
    fit = drum.measure(to_snapshot(pts), radius=R_DRUM)
    assert abs(fit.angle - angle) < 1.0, fit
    # the surface found is that of the bed, its top particles' centers just below the plane
    assert a - 1.5 * D < fit.intercept < a, fit
    # a plain maximum per bin follows the flying particles: 2-3 d higher
    top = drum.measure(to_snapshot(pts), radius=R_DRUM, layer=0.0)
    assert top.intercept - fit.intercept > 2.0 * D, top


def test_axis_and_gravity_options():
    """The same bed about x under gravity +y (and about z under gravity -x): same angle."""
    pts, _, _ = random_bed(30.0, seed=3)
    ref = drum.measure(to_snapshot(pts), drum.DrumFrame("y", "-z"), radius=R_DRUM)
    # drum about x, up = -y (gravity +y): u = axis x up = x cross (-y) = -z
    snap = to_snapshot(pts, frame_axes=("-z", "x", "-y"))
    fit = drum.measure(snap, drum.DrumFrame("x", "+y"), radius=R_DRUM)
    assert abs(fit.angle - ref.angle) < 1e-9 and abs(fit.slope - ref.slope) < 1e-9
    # drum about z, gravity -x: up = x, u = z cross x = y
    snap = to_snapshot(pts, frame_axes=("y", "z", "x"))
    fit = drum.measure(snap, drum.DrumFrame("0 0 2", "-1 0 0"), radius=R_DRUM)
    assert abs(fit.angle - ref.angle) < 1e-9
    # gravity with a component along the axis: only its perpendicular part counts
    fit = drum.measure(to_snapshot(pts), drum.DrumFrame("y", "0 -0.5 -1"), radius=R_DRUM)
    assert abs(fit.angle - ref.angle) < 1e-9
    with pytest.raises(ValueError, match="parallel to the drum axis"):
        drum.DrumFrame("y", "-y")


def test_drum_radius_and_center_estimated():
    """Without --radius the outermost particle surface gives the drum; a shifted drum
    with its center given measures the same."""
    pts, _, _ = random_bed(25.0, seed=5)
    ref = drum.measure(to_snapshot(pts), radius=R_DRUM)
    est = drum.measure(to_snapshot(pts))
    assert abs(est.radius - R_DRUM) < 0.2
    assert abs(est.angle - ref.angle) < 0.3
    snap = to_snapshot(pts)
    for k, off in zip(("x", "y", "z"), (3.0, -2.0, 7.0)):
        snap.columns[k] = snap.columns[k] + off
    moved = drum.measure(snap, drum.DrumFrame("y", "-z", center=(3.0, -2.0, 7.0)), radius=R_DRUM)
    assert abs(moved.angle - ref.angle) < 1e-6


DUMP_TEXT = """ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS ff pp ff
-0.052 0.052
0 0.02
-0.052 0.052
ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz
3 1 0.001 0.01 0.005 -0.02 0.1 0 -0.2 0 3.5 0
1 1 0.0011 -0.01 0.015 -0.03 0 0 0 0 0 0
2 1 0.0009 0 0.01 -0.04 1e-3 -2e-3 3e-3 1 2 3
ITEM: TIMESTEP
2941
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS ff pp ff
-0.052 0.052
0 0.02
-0.052 0.052
ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz
1 1 0.0011 -0.011 0.016 -0.031 0 0 0 0 0 0
2 1 0.0009 0.001 0.011 -0.041 0 0 0 0 0 -1.5e+2
"""


def test_dump_reader_on_handwritten_text(tmp_path):
    path = tmp_path / "two.dump"
    path.write_text(DUMP_TEXT)
    snaps = drum.read_dump(path)
    assert [s.step for s in snaps] == [100, 2941]
    assert [s.natoms for s in snaps] == [3, 2]
    first, second = snaps
    assert list(first.columns) == ["id", "type", "radius", "x", "y", "z", "vx", "vy", "vz",
                                   "omegax", "omegay", "omegaz"]
    assert first.columns["id"].dtype.kind == "i" and list(first.columns["id"]) == [3, 1, 2]
    np.testing.assert_array_equal(first.box, [[-0.052, 0.052], [0, 0.02], [-0.052, 0.052]])
    assert first.box_header == "ff pp ff"
    np.testing.assert_array_equal(first.positions()[2], [0.0, 0.01, -0.04])
    np.testing.assert_array_equal(first.velocities()[2], [1e-3, -2e-3, 3e-3])
    np.testing.assert_array_equal(first.radii(), [0.001, 0.0011, 0.0009])
    assert second.columns["omegaz"][1] == -150.0
    # and back: written and read again, the same
    again = tmp_path / "again.dump"
    drum.write_dump(again, snaps)
    snaps2 = drum.read_dump(again)
    for a, b in zip(snaps, snaps2):
        assert a.step == b.step and a.box_header == b.box_header
        np.testing.assert_array_equal(a.box, b.box)
        assert list(a.columns) == list(b.columns)
        for k in a.columns:
            np.testing.assert_array_equal(a.columns[k], b.columns[k])


def test_dump_reader_scaled_and_gzip(tmp_path):
    import gzip
    text = DUMP_TEXT.replace("radius x y z", "radius xs ys zs").split("ITEM: TIMESTEP\n2941")[0]
    with gzip.open(tmp_path / "one.dump.gz", "wt") as fh:
        fh.write(text)
    (snap,) = drum.read_dump(tmp_path / "one.dump.gz")
    # xs = 0.01 in a box -0.052..0.052 -> x = -0.052 + 0.01 * 0.104
    assert abs(snap.positions()[0, 0] - (-0.052 + 0.01 * 0.104)) < 1e-15


def test_dump_reader_names_a_truncated_snapshot(tmp_path):
    path = tmp_path / "cut.dump"
    path.write_text(DUMP_TEXT.rsplit("\n", 2)[0] + "\n")
    with pytest.raises(ValueError, match="step 2941 is truncated"):
        drum.read_dump(path)


def test_command_line_table_steady_mean_and_plots(tmp_path, capsys):
    """A 'run' of five snapshots: the surface at 10 deg (start-up) then 28, 30, 32, 30 deg."""
    snaps = []
    for k, angle in enumerate([10.0, 28.0, 30.0, 32.0, 30.0]):
        pts, _, _ = random_bed(angle, seed=10 + k)
        snaps.append(to_snapshot(pts, step=1000 * k))
    path = tmp_path / "run.dump"
    drum.write_dump(path, snaps)
    runs = drum.main([str(path), "--dt", "0.001", "--steady-from", "0.95", "--radius", str(R_DRUM),
                      "--axis", "y", "--gravity", "-z", "--labels", "synthetic",
                      "--plot", str(tmp_path / "a.png"),
                      "--cross-section", str(tmp_path / "s.png"), "--out", str(tmp_path / "t.txt")])
    out = capsys.readouterr().out
    rows = runs[0][1]
    assert [r["step"] for r in rows] == [0, 1000, 2000, 3000, 4000]
    assert [r["time"] for r in rows] == pytest.approx([0, 1, 2, 3, 4])
    for r, angle in zip(rows, [10.0, 28.0, 30.0, 32.0, 30.0]):
        assert abs(r["angle"] - angle) < 1.0
    mean, std, n = drum.steady_stats(rows, 0.95)
    assert n == 4 and abs(mean - 30.0) < 0.6 and abs(std - 1.63) < 0.6
    assert f"angle of repose = {mean:.2f} +- {std:.2f} deg (mean +- std over 4 snapshots)" in out
    assert (tmp_path / "t.txt").read_text().strip() == out.strip()
    for png in ("a.png", "s.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("delta", [3.0, 6.0])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_flowing_layer_depth_of_a_known_velocity_field(delta, sign):
    """A bed whose particles move along the surface at V (delta - h) / delta downslope, h
    their depth below the surface plane (down the slope above delta, up it below, as in
    a rolling drum): the layer depth found is delta, measured from the fitted surface (the
    top particles' centres, about half a diameter below the plane), whichever side is high."""
    angle = 30.0
    pts, a, b = random_bed(angle, seed=11, tilt_sign=sign)
    snap = to_snapshot(pts)
    frame = drum.DrumFrame("y", "-z")
    fit = drum.measure(snap, frame, radius=R_DRUM)
    u, w = pts[:, 0], pts[:, 1]
    h = (a + b * u - w) / math.hypot(1.0, b)          # depth below the plane
    down = -np.sign(b) * np.array([1.0, b]) / math.hypot(1.0, b)
    speed = 0.1 * (delta - h) / delta
    snap.columns["vx"] = speed * down[0]              # u = x, w = z here
    snap.columns["vy"] = np.zeros(len(pts))
    snap.columns["vz"] = speed * down[1]
    prof = drum.layer_profile(snap, fit, frame)
    top = (a - fit.intercept) / math.hypot(1.0, b)    # the fitted line below the plane
    assert 0.0 < top < 1.5 * D
    assert abs(prof.depth() - (delta - top)) < 0.15 * D, (prof.depth(), delta, top)
    # profiles of snapshots add up: twice the same snapshot, the same depth
    both = prof + drum.layer_profile(snap, fit, frame)
    assert both.counts.sum() == 2 * prof.counts.sum()
    assert abs(both.depth() - prof.depth()) < 1e-12
    # a bed at rest has no layer
    for k in ("vx", "vz"):
        snap.columns[k] = np.zeros(len(pts))
    assert math.isnan(drum.layer_profile(snap, fit, frame).depth())
