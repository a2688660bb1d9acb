#!/usr/bin/python3
"""Checks thom result files against io/FORMAT.md, read with h5py (a reader independent
of thom's own): every dataset the format lists exists with its type and shape, is chunked
and extendible, every root attribute is there, and the single-case file (case e) holds
boxes that contain the reference roots.

usage: check_layout.py FORMAT.md REFERENCE.json SWEEP.h5 SINGLE.h5
"""
import json
import re
import sys
from fractions import Fraction

import h5py
import numpy as np

failures = []


def fail(msg):
    failures.append(msg)


def format_tables(path):
    """(datasets, attributes) as documented: {name: (dtype, trailing shape)}, [attr names]."""
    datasets, attributes = {}, []
    section = None
    for line in open(path, encoding="utf-8"):
        if line.startswith("Root attributes"):
            section = "attr"
        elif line.startswith("Datasets"):
            section = "data"
        if not line.startswith("| `"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        names = re.findall(r"`([^`]+)`", cells[0])
        if section == "attr":
            attributes += names
        elif section == "data":
            m = re.match(r"(\w+) \[([^\]]*)\]", cells[1])
            if not m:
                fail(f"FORMAT.md: cannot read the shape of {cells[0]}")
                continue
            dims = [d.strip() for d in m.group(2).split(",")]
            trailing = tuple(int(d) for d in dims[1:] if d.isdigit())
            for n in names:
                datasets[n] = (m.group(1), trailing)
    return datasets, attributes


def check_file(path, datasets, attributes, is_sweep):
    with h5py.File(path, "r") as f:
        for a in attributes:
            if a not in f.attrs:
                fail(f"{path}: root attribute '{a}' missing")
        for name, (dtype, trailing) in datasets.items():
            if name.startswith("/sweep/") and not is_sweep:
                if name in f:
                    fail(f"{path}: {name} present in a single-case file")
                continue
            if name not in f:
                fail(f"{path}: dataset {name} missing")
                continue
            d = f[name]
            if np.dtype(dtype) != d.dtype:
                fail(f"{path}: {name} is {d.dtype}, FORMAT.md says {dtype}")
            if d.shape[1:] != trailing and name != "/sweep/params":
                fail(f"{path}: {name} has shape {d.shape}, FORMAT.md says [N,{trailing}]")
            if name != "/parameters":
                if d.chunks is None or d.maxshape[0] is not None:
                    fail(f"{path}: {name} is not chunked and extendible along its first axis")
        for a in ("status", "version", "config"):
            if a in f.attrs and not isinstance(f.attrs[a], (str, bytes)):
                fail(f"{path}: attribute {a} is not a string")
        return {k: f[k][()] for k in datasets if k in f}


def contains(box, value):
    """box: (lo, hi) doubles; value: a decimal string, compared exactly."""
    v = Fraction(value)
    return Fraction(float(box[0])) <= v <= Fraction(float(box[1]))


def check_case_e(path, data, reference):
    case = next(c for c in reference["cases"] if c["case"] == "e")
    cusps = data["/cusps/joint"]
    nodes = data["/nodes/joint"]
    if len(cusps) != len(case["cusps"]):
        fail(f"{path}: {len(cusps)} cusps, case e has {len(case['cusps'])}")
    if len(nodes) != len(case["nodes"]):
        fail(f"{path}: {len(nodes)} nodes, case e has {len(case['nodes'])}")
    for ref in case["cusps"]:
        hits = [c for c in cusps if contains(c[0], ref["theta2"]) and contains(c[1], ref["theta3"])]
        if len(hits) != 1:
            fail(f"{path}: cusp ({ref['theta2']}, {ref['theta3']}) in {len(hits)} boxes, not 1")
    for ref in case["nodes"]:
        def holds(n, a, b):
            return all(contains(n[a][k], ref["first"][k]) for k in range(2)) and all(
                contains(n[b][k], ref["second"][k]) for k in range(2))
        hits = [n for n in nodes if holds(n, 0, 1) or holds(n, 1, 0)]
        if len(hits) != 1:
            fail(f"{path}: node {ref['first']}~{ref['second']} in {len(hits)} node boxes, not 1")
    for name in ("/cusps/workspace", "/nodes/workspace"):
        w = data[name]
        if len(w) and not np.all(w[..., 0] <= w[..., 1]):
            fail(f"{path}: {name} has a reversed interval")


def check_verify(path, is_sweep):
    """Verification designs are no sweep cells; /verify rows fit their cells."""
    with h5py.File(path, "r") as f:
        role = f["cells/role"][()]
        if is_sweep and len(f["sweep/status"]) != np.count_nonzero(role == 0):
            fail(f"{path}: /sweep has {len(f['sweep/status'])} rows, /cells {np.count_nonzero(role == 0)} sweep cells")
        if np.any(np.diff(role) < 0):
            fail(f"{path}: a sweep cell after a verification cell in /cells/role {role.tolist()}")
        meaning = f["verify/verdict"].attrs.get("meaning")
        if (meaning.decode() if isinstance(meaning, bytes) else meaning) != "0 agrees, 1 disagrees, 2 inconclusive":
            fail(f"{path}: /verify/verdict meaning {meaning!r}")
        cell, params = f["verify/cell"][()], f["verify/params"][()]
        if len(cell) and (cell.min() < 0 or cell.max() >= np.count_nonzero(role == 0)):
            fail(f"{path}: /verify/cell {cell.tolist()} refers to no sweep cell")
        if is_sweep and not len(cell):
            fail(f"{path}: the sample sweep has no /verify rows")
        checked = f.attrs["verify_checked"]
        bad = f.attrs["verify_disagreements"]
        unsure = f.attrs["verify_inconclusive"]
        verdict = f["verify/verdict"][()]
        if (checked, bad, unsure) != (len(verdict), np.count_nonzero(verdict == 1), np.count_nonzero(verdict == 2)):
            fail(f"{path}: root verify attributes ({checked}, {bad}, {unsure}) differ from /verify/verdict {verdict}")
        if len(params) and not np.all(params[..., 0] <= params[..., 1]):
            fail(f"{path}: /verify/params has a reversed interval")


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    fmt, ref_path, sweep, single = sys.argv[1:]
    datasets, attributes = format_tables(fmt)
    if len(datasets) < 30 or len(attributes) < 10:
        fail(f"{fmt}: read only {len(datasets)} datasets and {len(attributes)} attributes")
    check_file(sweep, datasets, attributes, True)
    check_verify(sweep, True)
    data = check_file(single, datasets, attributes, False)
    check_verify(single, False)
    check_case_e(single, data, json.load(open(ref_path)))
    for msg in failures:
        print(msg)
    print(f"{len(datasets)} datasets and {len(attributes)} attributes checked: "
          f"{'FAILED' if failures else 'ok'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
