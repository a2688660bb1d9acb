"""thom_report on collision result files: the joint-space paving picture and the robot
picture exist, show what the file holds (box counts per class, cusps, paths, the
certificate), a 3-D paving is drawn as a slice, a file without collision analysis gets
neither picture, and a bad --posture is one line with exit status 2."""

import os
import sys

import h5py
import numpy as np
import pytest
from matplotlib.collections import PatchCollection

import thom_runs as runs

sys.path.insert(0, os.path.dirname(runs.THOM_REPORT))
from thom_analysis import collision, h5file  # noqa: E402


def _config(name, precision):
    with open(os.path.join(runs.CASES, f"{name}.cfg"), encoding="utf-8") as f:
        text = "".join(l for l in f if not l.startswith("file"))
    return text.replace("precision = 1e-3", f"precision = {precision}").replace("precision = 1e-2", f"precision = {precision}")


@pytest.fixture(scope="module")
def files():
    return {"e": runs.run_thom("coll_e", _config("collision_e", 4e-3)),
            "3d": runs.run_thom("coll_3d", _config("collision_3d", 8e-2)),
            "plain": runs.run_thom("plain_e", runs.case_config("e"))}


def _patches(fig, gid):
    return sum(len(c.get_paths()) for ax in fig.axes for c in ax.collections
               if isinstance(c, PatchCollection) and c.get_gid() == gid)


def test_pictures_are_written(files, tmp_path):
    for key in ("e", "3d"):
        p = runs.run_report(files[key], str(tmp_path))
        assert p.returncode == 0, p.stderr
        stem = os.path.splitext(os.path.basename(files[key]))[0]
        for suffix in ("collision.png", "collision.pdf", "robot.png", "robot.pdf"):
            path = tmp_path / f"{stem}_{suffix}"
            assert path.exists() and path.stat().st_size > 1000, path
    p = runs.run_report(files["plain"], str(tmp_path))
    assert p.returncode == 0, p.stderr
    assert not (tmp_path / "plain_e_collision.png").exists()


def test_joint_picture_shows_the_paving(files):
    result = h5file.load(files["e"])
    c = collision.read(files["e"])
    fig = collision.joint_figure(result, c)
    with h5py.File(files["e"], "r") as f:
        free_sign = f["/collision/free/det_sign"][()]
        assert _patches(fig, collision.GIDS["free_pos"]) == int((free_sign == 1).sum())
        assert _patches(fig, collision.GIDS["free_neg"]) == int((free_sign == -1).sum())
        assert _patches(fig, collision.GIDS["colliding"]) == len(f["/collision/colliding/box"])
        assert _patches(fig, collision.GIDS["undecided"]) == len(f["/collision/undecided/box"])
        assert _patches(fig, collision.GIDS["chain"]) == len(f["/posture_change/chain"]) > 0
        assert f["/posture_change"].attrs["verdict"] == b"yes"
    lines = [l for ax in fig.axes for l in ax.lines if l.get_gid() == collision.GIDS["paths"]]
    assert len(lines) == 2
    cusps = [s for ax in fig.axes for s in ax.collections if s.get_gid() == collision.GIDS["cusps"]]
    assert len(cusps) == 1 and len(cusps[0].get_offsets()) == 4


def test_three_d_paving_is_a_slice(files):
    result = h5file.load(files["3d"])
    c = collision.read(files["3d"])
    assert c.dimension == 3
    theta1 = 0.25
    fig = collision.joint_figure(result, c, theta1)
    box = c.colliding.box
    inside = int(((box[:, 0, 0] <= theta1) & (theta1 <= box[:, 0, 1])).sum())
    assert 0 < _patches(fig, collision.GIDS["colliding"]) == inside < len(box)


def test_robot_picture(files):
    result = h5file.load(files["e"])
    c = collision.read(files["e"])
    fig = collision.robot_figure(result, c)
    ax = fig.axes[0]
    gids = [a.get_gid() for a in ax.get_children()]
    assert collision.GIDS["robot"] in gids and collision.GIDS["robot_second"] in gids
    assert collision.GIDS["obstacles"] in gids and collision.GIDS["capsules"] in gids
    # Both postures of the certificate reach one tip.
    params = result.parameters.mean(axis=1)
    p1, p2 = c.posture.points.mean(axis=-1)
    a = collision.tip(params, (0.0, p1[1], p1[2]))
    b = collision.tip(params, (0.0, p2[1], p2[2]))
    assert np.isclose(a[0] ** 2 + a[1] ** 2, b[0] ** 2 + b[1] ** 2, atol=1e-9) and np.isclose(a[2], b[2], atol=1e-9)


def test_bad_posture_option(files):
    import subprocess
    p = subprocess.run([runs.THOM_REPORT, files["e"], "--posture", "1,2"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
