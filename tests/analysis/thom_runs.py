"""Result files written by thom_mpi during the test run (paths from the environment that
tests/analysis/CMakeLists.txt sets), and an independent h5py reading of their counts."""

import os
import subprocess

import h5py
import numpy as np

THOM_MPI = os.environ["THOM_MPI"]
THOM_REPORT = os.environ["THOM_REPORT"]
CASES = os.environ["THOM_CASES"]
WORK = os.environ["ANALYSIS_WORK"]

# A sweep of 4 cells that takes seconds: cusps only (with nodes, or with wider cells,
# it takes minutes: parameter intervals make the boxes slow to decide); its proved cells
# are verified by 2 point designs each (the report must read such files).
SWEEP_CFG = """[manipulator]
d2 = 1
d3 = 1.5
d4 = 0.7
r2 = 0.5
[search]
cusp_precision = 1e-3
node_precision = 1e-3
nodes = no
[sweep]
d3 = [1.48, 1.52] / 2
d4 = [0.69, 0.71] / 2
verify = 2
"""


def case_config(case, extra_search=""):
    """A paper case with its [output] line dropped and `extra_search` added to [search]."""
    with open(os.path.join(CASES, f"case_{case}.cfg"), encoding="utf-8") as f:
        # The test sets its own singular-set precision (the case files set one too).
        lines = [l for l in f if not l.startswith(("file", "singular_set_precision"))]
    text = "".join(lines)
    return text.replace("[search]\n", f"[search]\n{extra_search}", 1)


def run_thom(name, config_text):
    """Runs thom_mpi (one rank) on config_text; returns the result path."""
    os.makedirs(WORK, exist_ok=True)
    cfg = os.path.join(WORK, f"{name}.cfg")
    out = os.path.join(WORK, f"{name}.h5")
    with open(cfg, "w", encoding="utf-8") as f:
        f.write(config_text)
    subprocess.run([THOM_MPI, cfg, "-o", out, "--quiet"], check=True, timeout=240,
                   stdout=subprocess.DEVNULL)
    return out


def run_report(path, out_dir):
    return subprocess.run([THOM_REPORT, path, "-o", out_dir], capture_output=True, text=True,
                          timeout=120)


def counts(path):
    """Rows and attributes straight from the file."""
    with h5py.File(path, "r") as f:
        c = {name: f[name].shape[0] for name in (
            "/cusps/joint", "/nodes/joint", "/internal_motion/joint", "/indeterminate/cusp",
            "/indeterminate/node", "/indeterminate/pair", "/singular_set/joint")}
        c["attrs"] = dict(f.attrs)
        if "/sweep/status" in f:
            c["sweep"] = {k: np.asarray(f[f"/sweep/{k}"]) for k in
                          ("status", "cusps", "nodes", "internal_motion")}
    return c
