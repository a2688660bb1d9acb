"""thom_report on files thom_mpi writes during the test: the figures show what the file
holds, the tables give the file's numbers, and bad files give one line and exit 2."""

import csv
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pytest
from matplotlib import image
from matplotlib.collections import PatchCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle
from matplotlib.text import Annotation

import thom_runs as runs

sys.path.insert(0, os.path.dirname(os.path.realpath(runs.THOM_REPORT)))
from thom_analysis import figures, h5file, sweep_map  # noqa: E402


@pytest.fixture(scope="module")
def files():
    return {
        "e": runs.run_thom("e", runs.case_config("e", "singular_set_precision = 0.05\n")),
        "f": runs.run_thom("f", runs.case_config("f")),
        "sweep": runs.run_thom("sweep", runs.SWEEP_CFG),
    }


@pytest.fixture(scope="module")
def reports(files):
    out = {}
    for name, path in files.items():
        d = os.path.join(runs.WORK, f"report_{name}")
        shutil.rmtree(d, ignore_errors=True)
        r = runs.run_report(path, d)
        assert r.returncode == 0, r.stderr
        out[name] = d
    return out


def artists(fig, gid, kind):
    return [a for ax in fig.axes for a in ax.findobj(kind) if a.get_gid() == gid]


def points(fig, gid):
    return sum(len(line.get_xdata()) for line in artists(fig, gid, Line2D))


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def assert_image(png, pdf):
    assert open(pdf, "rb").read(5) == b"%PDF-"
    pixels = image.imread(png)[..., :3]
    drawn = (pixels < 0.9).any(axis=-1).mean()
    assert 0.01 < drawn < 0.9, f"{png}: {drawn:.3f} of the pixels drawn"


@pytest.mark.parametrize("case", ["e", "f"])
def test_case_figure_shows_the_file(files, reports, case):
    c = runs.counts(files[case])
    fig = figures.case_figure(h5file.load(files[case]))
    cusps, nodes = c["/cusps/joint"], c["/nodes/joint"]
    assert points(fig, figures.GIDS["cusps_joint"]) == cusps
    assert points(fig, figures.GIDS["cusps_workspace"]) == cusps
    assert points(fig, figures.GIDS["nodes_joint"]) == 2 * nodes
    assert points(fig, figures.GIDS["nodes_workspace"]) == nodes
    labels = lambda key: sorted(a.get_text() for a in artists(fig, figures.GIDS[key], Annotation))
    assert labels("cusp_label_joint") == sorted(f"$c_{{{i}}}$" for i in range(1, cusps + 1))
    assert labels("cusp_label_workspace") == sorted(f"$C_{{{i}}}$" for i in range(1, cusps + 1))
    assert len(labels("node_label_joint")) == 2 * nodes
    assert len(labels("node_label_workspace")) == nodes
    assert len(artists(fig, figures.GIDS["band"], Rectangle)) == c["/internal_motion/joint"]
    for key in ("singular_joint", "singular_workspace"):
        boxes = sum(len(p.get_paths()) for p in artists(fig, figures.GIDS[key], PatchCollection))
        assert boxes == c["/singular_set/joint"]
    stem = os.path.join(reports[case], case)
    assert_image(f"{stem}_fig2.png", f"{stem}_fig2.pdf")


def test_case_e_has_cusps_and_nodes_and_f_internal_motion(files):
    # The figures above are only meaningful if the runs found something to draw.
    e, f = runs.counts(files["e"]), runs.counts(files["f"])
    assert e["/cusps/joint"] > 0 and e["/nodes/joint"] > 0
    assert f["/internal_motion/joint"] > 0


@pytest.mark.parametrize("case", ["e", "f", "sweep"])
def test_tables_give_the_file_counts(files, reports, case):
    c = runs.counts(files[case])
    a = c["attrs"]
    (row,) = read_csv(os.path.join(reports[case], f"{case}_table2.csv"))
    assert int(row["cusps"]) == c["/cusps/joint"]
    assert int(row["nodes"]) == c["/nodes/joint"]
    assert int(row["cusp indeterminate"]) == c["/indeterminate/cusp"]
    assert int(row["node indeterminate"]) == c["/indeterminate/node"]
    assert int(row["pair indeterminate"]) == c["/indeterminate/pair"]
    assert int(row["ranks"]) == a["ranks"]
    status = a["status"].decode() if isinstance(a["status"], bytes) else a["status"]
    assert row["status"] == status
    assert float(row["cusp precision"]) == a["cusp_precision"]
    assert float(row["node precision"]) == a["node_precision"]
    assert float(row["wall seconds"]) == a["wall_seconds"]
    md = open(os.path.join(reports[case], f"{case}_table2.md"), encoding="utf-8").read()
    assert f"| {c['/cusps/joint']} |" in md
    roots = read_csv(os.path.join(reports[case], f"{case}_roots.csv"))
    assert len(roots) == c["/cusps/joint"] + 2 * c["/nodes/joint"]


def test_sweep_map_and_regions(files, reports):
    s = runs.counts(files["sweep"])["sweep"]
    attrs = runs.counts(files["sweep"])["attrs"]
    assert attrs["verify_disagreements"] == 0
    assert attrs["verify_checked"] == 2 * np.sum(s["status"] == 0)
    fig = sweep_map.sweep_figure(h5file.load(files["sweep"]))
    leaves = s["status"] != h5file.REFINED
    for status in (h5file.PROVED, h5file.BOUNDARY, h5file.UNDECIDED):
        drawn = sum(len(p.get_paths()) for p in artists(fig, sweep_map.GIDS[status], PatchCollection))
        assert drawn == np.sum(leaves & (s["status"] == status))
        if status != h5file.PROVED:  # not proved: hatched
            for p in artists(fig, sweep_map.GIDS[status], PatchCollection):
                assert p.get_hatch()
    assert points(fig, sweep_map.GIDS["internal_motion"]) == np.sum(leaves & (s["internal_motion"] == 1))
    assert fig.axes[0].get_legend() is not None
    stem = os.path.join(reports["sweep"], "sweep")
    assert_image(f"{stem}_sweep_map.png", f"{stem}_sweep_map.pdf")
    regions = read_csv(f"{stem}_regions.csv")
    assert sum(int(r["cells"]) for r in regions) == np.sum(leaves)
    not_proved = {1: 0, 2: 0}  # boundary leaves (certified or not), undecided cells
    for r in regions:
        if r["status"] == "proved":
            mine = leaves & (s["status"] == 0) & (s["cusps"] == int(r["cusps"])) & (s["nodes"] == int(r["nodes"]))
            mine &= (s["internal_motion"] == 1) == (r["internal motion"] == "True")
            assert int(r["cells"]) == np.sum(mine)
            assert 1 <= int(r["regions"]) <= int(r["cells"])
        else:
            not_proved[{"certified boundary": 1, "boundary, unexplained": 1, "undecided": 2}[r["status"]]] += int(r["cells"])
    for status, cells in not_proved.items():
        assert cells == np.sum(leaves & (s["status"] == status))


def test_the_region_table_names_leaves_proved_by_a_second_search():
    """[sweep] retry_precision: leaves proved by their second search are proved leaves of
    their class, and the table's title says how many there are."""
    here = os.path.dirname(os.path.realpath(__file__))
    with open(os.path.join(here, "..", "integration", "sweep_ranks_retry.cfg"), encoding="utf-8") as f:
        path = runs.run_thom("retry", f.read())
    with h5py.File(path, "r") as f:
        status, retried = f["sweep/status"][()], f["sweep/retried"][()]
    again = int(np.sum((status == h5file.PROVED) & (retried == 1)))
    assert again >= 1
    d = os.path.join(runs.WORK, "report_retry")
    shutil.rmtree(d, ignore_errors=True)
    r = runs.run_report(path, d)
    assert r.returncode == 0, r.stderr
    with open(os.path.join(d, "retry_regions.md"), encoding="utf-8") as f:
        title = f.readline()
    assert f"({again} leaves by a second search)" in title, title
    proved = sum(int(row["cells"]) for row in read_csv(os.path.join(d, "retry_regions.csv")) if row["status"] == "proved")
    assert proved == np.sum(status == h5file.PROVED)


def bad_files(good):
    d = os.path.join(runs.WORK, "bad")
    os.makedirs(d, exist_ok=True)
    made = {"missing": os.path.join(d, "missing.h5")}
    made["text"] = os.path.join(d, "text.h5")
    with open(made["text"], "w") as f:
        f.write("not HDF5\n")
    made["other_hdf5"] = os.path.join(d, "other.h5")
    with h5py.File(made["other_hdf5"], "w") as f:
        f["x"] = np.arange(3)
    data = open(good, "rb").read()
    made["truncated"] = os.path.join(d, "truncated.h5")
    with open(made["truncated"], "wb") as f:
        f.write(data[: len(data) // 2])
    made["no_cusps"] = os.path.join(d, "no_cusps.h5")
    shutil.copy(good, made["no_cusps"])
    with h5py.File(made["no_cusps"], "a") as f:
        del f["/cusps/joint"]
    # h5py's default string: variable-length, in HDF5's unchecksummed global heap.
    made["variable_string"] = os.path.join(d, "variable_string.h5")
    shutil.copy(good, made["variable_string"])
    with h5py.File(made["variable_string"], "a") as f:
        f.attrs["status"] = "complete"
    return made


def test_bad_files_give_one_line_and_exit_2(files):
    for kind, path in bad_files(files["e"]).items():
        out = os.path.join(runs.WORK, "bad", f"out_{kind}")
        r = runs.run_report(path, out)
        assert r.returncode == 2, (kind, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in r.stderr, (kind, r.stderr)
        assert path in lines[0], (kind, lines[0])
        assert not os.path.exists(out) or not os.listdir(out), kind


def test_module_entry_point_and_its_readme(files, reports):
    """`python3 -m thom_analysis` is thom_report; the README thom_report names exists."""
    analysis = os.path.dirname(os.path.realpath(runs.THOM_REPORT))
    readme = os.path.join(analysis, "README.md")
    assert "analysis/README.md" in open(runs.THOM_REPORT).read() and os.path.isfile(readme)
    assert "python3 -m thom_analysis" in open(readme).read()
    env = dict(os.environ, PYTHONPATH=analysis)
    out = os.path.join(runs.WORK, "module_e")
    shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run(["/usr/bin/python3", "-m", "thom_analysis", files["e"], "-o", out], capture_output=True,
                       text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(out)) == sorted(os.listdir(reports["e"]))
    r = subprocess.run(["/usr/bin/python3", "-m", "thom_analysis", os.path.join(runs.WORK, "absent.h5")],
                       capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_regions_are_edge_connected_components():
    from types import SimpleNamespace
    # Four unit cells in a row, the third refined into halves, and one cell apart; cells
    # touching only at a corner are separate regions.
    boxes = [[[0, 1], [0, 1]], [[1, 2], [0, 1]], [[2, 3], [0, 0.5]], [[2, 3], [0.5, 1]],
             [[5, 6], [0, 1]], [[6, 7], [1, 2]]]
    sweep = SimpleNamespace(params=np.array(boxes, dtype=float))
    assert sweep_map.regions(sweep, np.arange(4)) == 1
    assert sweep_map.regions(sweep, np.array([0, 2, 3])) == 2
    assert sweep_map.regions(sweep, np.arange(6)) == 3
