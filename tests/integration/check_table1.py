#!/usr/bin/python3
"""Runs thom_mpi on one case of the paper's Table 1 with several rank counts and checks
the HDF5 results: the counts of Table 1, every certified box holds the root that the
independent oracle (oracle.py: sympy + mpmath Newton at 50 digits from the box's
midpoint) converges to, every reference root of tests/data lies in exactly one box, and
the certified sets are identical for every rank count.

with 1 (no mpirun, and mpiexec -np 1), 2, 3 and 4 ranks.

usage: check_table1.py THOM_MPI MPIEXEC CASE_CFG REFERENCE_JSON WORKDIR
"""
import configparser
import json
import os
import subprocess
import sys

import h5py
import mpmath
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oracle  # noqa: E402

# Table 1 of the paper (src/DESIGN.md §Paper cases): cusps, nodes (None: not asserted), motion lines.
# Case c (nodes "not obtained" in the paper) is case a's box: thom proves its 0 nodes.
TABLE1 = {"a": (4, 0, 0), "b": (4, 0, 0), "c": (4, 0, 0), "d": (0, 0, 0), "e": (4, 2, 0), "f": (0, 2, 2)}
# (name, launcher prefix): serial without mpirun, then 1 to 4 ranks under mpiexec.
RUNS = [("serial", []), ("np1", ["-np", "1"]), ("np2", ["-np", "2"]),
        ("np3", ["-np", "3", "--oversubscribe"]), ("np4", ["-np", "4", "--oversubscribe"])]
DATASETS = ["/cusps/joint", "/cusps/unique", "/cusps/workspace", "/nodes/joint", "/nodes/workspace",
            "/internal_motion/joint", "/indeterminate/cusp", "/indeterminate/node", "/indeterminate/pair"]

errors = []


def check(cond, msg):
    if not cond:
        errors.append(msg)


def mid(lo_hi):
    return (mpmath.mpf(float(lo_hi[0])) + mpmath.mpf(float(lo_hi[1]))) / 2


def run(thom, mpiexec, cfg, name, prefix, workdir):
    out = os.path.join(workdir, f"{name}.h5")
    if os.path.exists(out):
        os.remove(out)
    cmd = ([mpiexec] + prefix if prefix else []) + [thom, cfg, "-o", out, "--quiet"]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    with h5py.File(out, "r") as f:
        data = {k: f[k][()] for k in DATASETS}
        attrs = dict(f.attrs)
    return data, attrs


def parameters(cfg):
    """Point parameters of the config as decimal strings (None for an interval)."""
    c = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
    c.read(cfg)
    m = c["manipulator"]
    out = {}
    for k in oracle.NAMES:
        v = m.get(k, "0").strip()
        out[k] = None if v.startswith("[") else v
    return out


def check_cusps(man, data, label):
    for b, w in zip(data["/cusps/joint"], data["/cusps/workspace"]):
        root = man.cusp([mid(b[0]), mid(b[1])])
        check(all(oracle.inside(root[i], b[i]) for i in range(2)), f"{label}: cusp box {b.tolist()} misses {root}")
        image = man.f(*root)
        check(all(oracle.inside(image[i], w[i]) for i in range(2)), f"{label}: cusp workspace {w.tolist()} misses {image}")
        check(abs(man.det(*root)) < 1e-30, f"{label}: det ≠ 0 at the cusp {root}")
        check(max(abs(v) for v in man.w(*root)) > 1e-6, f"{label}: w = 0 at {root}: a critical point, not a cusp")


def check_nodes(man, data, label):
    for n, w in zip(data["/nodes/joint"], data["/nodes/workspace"]):
        root = man.node([mid(n[0][0]), mid(n[0][1]), mid(n[1][0]), mid(n[1][1])])
        check(all(oracle.inside(root[2 * k + i], n[k][i]) for k in range(2) for i in range(2)),
              f"{label}: node boxes {n.tolist()} miss {root}")
        check(abs(root[0] - root[2]) + abs(root[1] - root[3]) > 1e-6, f"{label}: node points coincide at {root}")
        image = man.f(root[0], root[1])
        check(all(oracle.inside(image[i], w[i]) for i in range(2)), f"{label}: node workspace {w.tolist()} misses {image}")


def in_exactly_one(boxes, point, what, label):
    hits = sum(1 for b in boxes if all(oracle.inside(mpmath.mpf(point[i]), b[i]) for i in range(len(point))))
    check(hits == 1, f"{label}: reference {what} {point} lies in {hits} boxes")


def check_reference(case, data, reference, label):
    names = [case] if case != "c" else [c["case"] for c in reference["cases"] if c["case"].startswith("c_")]
    for ref in (c for c in reference["cases"] if c["case"] in names):
        for c in ref["cusps"]:
            in_exactly_one(data["/cusps/joint"], [c["theta2"], c["theta3"]], "cusp", f"{label} {ref['case']}")
        if case != "c":
            for n in ref["nodes"]:
                boxes = [np.array([x[0], x[1], y[0], y[1]]) for x, y in data["/nodes/joint"]]
                boxes += [np.array([y[0], y[1], x[0], x[1]]) for x, y in data["/nodes/joint"]]
                in_exactly_one(boxes, n["first"] + n["second"], "node", f"{label} {ref['case']}")


def check_internal_motion(man, data, label):
    for band in data["/internal_motion/joint"]:
        th3 = mpmath.findroot(lambda t: man.axis_distance(t)[0], mid(band[1]))
        check(oracle.inside(th3, band[1]), f"{label}: band {band[1].tolist()} misses the line θ3 = {th3}")
        check(max(abs(v) for v in man.axis_distance(th3)) < 1e-30, f"{label}: θ3 = {th3} is not on joint axis 2")


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    thom, mpiexec, cfg, ref_path, workdir = sys.argv[1:]
    os.makedirs(workdir, exist_ok=True)
    case = os.path.basename(cfg)[len("case_"):-len(".cfg")]
    want_cusps, want_nodes, want_lines = TABLE1[case]
    reference = json.load(open(ref_path))
    params = parameters(cfg)
    if None in params.values():  # a parameter box: the oracle at its centre
        centre = next(c for c in reference["cases"] if c["case"] == "c_centre")
        params = centre["parameters"]
    man = oracle.Manipulator(params)

    results = {}
    for name, prefix in RUNS:
        data, attrs = run(thom, mpiexec, cfg, name, prefix, workdir)
        results[name] = data
        label = f"case {case} ({name})"
        check(attrs["status"] in ("complete", b"complete"), f"{label}: status {attrs['status']}")
        check(len(data["/cusps/joint"]) == want_cusps, f"{label}: {len(data['/cusps/joint'])} cusps, Table 1 says {want_cusps}")
        check(attrs["cusps_proved"] == 1 and len(data["/indeterminate/cusp"]) == 0, f"{label}: cusps not all proved")
        nodes_undecided = len(data["/indeterminate/node"]) + len(data["/indeterminate/pair"])
        check((attrs["nodes_proved"] == 1) == (nodes_undecided == 0), f"{label}: nodes_proved disagrees with the undecided boxes")
        if want_nodes is not None:
            check(attrs["nodes_proved"] == 1, f"{label}: nodes not all proved ({nodes_undecided} undecided)")
            check(len(data["/nodes/joint"]) == want_nodes, f"{label}: {len(data['/nodes/joint'])} nodes, Table 1 says {want_nodes}")
        elif attrs["nodes_proved"] == 1:
            check(len(data["/nodes/joint"]) == 0, f"{label}: nodes proved, but case c is case a's box (0 nodes)")
        check(len(data["/internal_motion/joint"]) == want_lines, f"{label}: {len(data['/internal_motion/joint'])} bands")
        check(attrs["ranks"] == (1 if not prefix else int(prefix[1])), f"{label}: ranks attribute {attrs['ranks']}")
        check_reference(case, data, reference, label)
        if case != "c":
            check_cusps(man, data, label)
            check_nodes(man, data, label)
        check_internal_motion(man, data, label)
    for name in results:
        for k in DATASETS:
            check(np.array_equal(results[name][k], results["serial"][k]), f"case {case}: {k} differs between serial and {name}")
    for e in errors:
        print("FAIL", e)
    counts = {k: len(v) for k, v in results["serial"].items()}
    print(f"case {case}: {counts}; {len(RUNS)} runs compared; {'FAILED' if errors else 'ok'}")
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
