"""Checks that two thom sweep files hold the same sweep: every /sweep dataset (cells,
their parameters, cusp and node counts, statuses, refinement tree) equal, except the
timings; the cusp and node rows identical; both runs complete; the rows per cell
consistent with the counts (-1: that search did not run, no rows); the /verify designs
([sweep] verify) equal, in proved cells only, and none disagreeing with its cell.

usage: compare_sweeps.py [--min-cells N] [--min-designs V] REFERENCE.h5 CANDIDATE.h5 [...]
--min-cells: the reference must have at least N cells (an empty sweep proves nothing);
--min-designs: and at least V verification designs.
Exit status 0 when they agree, 1 (with the differences printed) otherwise.
"""
import argparse
import sys

import h5py
import numpy as np

IGNORED = {"seconds"}  # wall time differs between runs
ROOT_DATASETS = ["cusps/joint", "cusps/unique", "cusps/cell", "nodes/joint", "nodes/cell"]


def attribute_text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def sweep_datasets(f):
    return {name: f["sweep"][name][()] for name in f["sweep"] if name not in IGNORED}


def problems_of_file(path, f):
    problems = []
    if attribute_text(f.attrs.get("status", "")) != "complete":
        problems.append(f"{path}: status is {f.attrs.get('status')!r}, not 'complete'")
    if "sweep" not in f:
        problems.append(f"{path}: no /sweep group")
        return problems
    cells = len(f["sweep/status"])
    for kind in ("cusps", "nodes"):
        rows = np.bincount(f[f"{kind}/cell"][()], minlength=cells) if cells else []
        # A count of -1 means that search did not run for the cell: it has no rows.
        counts = np.maximum(f[f"sweep/{kind}"][()], 0)
        if len(rows) != cells or not np.array_equal(rows, counts):
            problems.append(f"{path}: /{kind}/cell rows per cell {list(rows)} "
                            f"differ from /sweep/{kind} {list(counts)}")
    verdict, vcell = f["verify/verdict"][()], f["verify/cell"][()]
    status = f["sweep/status"][()]
    if np.any(verdict == 1) or f.attrs["verify_disagreements"] != 0:
        problems.append(f"{path}: verification designs disagree with their cells (/verify rows "
                        f"{np.flatnonzero(verdict == 1).tolist()})")
    if len(vcell) and np.any(status[vcell] != 0):
        problems.append(f"{path}: verification designs in cells that are not proved: {vcell.tolist()}")
    return problems


def verify_datasets(f):
    return {name: f["verify"][name][()] for name in f["verify"] if name not in IGNORED}


def differences(reference_path, candidate_path):
    with h5py.File(reference_path, "r") as ref, h5py.File(candidate_path, "r") as cand:
        problems = problems_of_file(reference_path, ref) + problems_of_file(candidate_path, cand)
        if problems:
            return problems
        a, b = sweep_datasets(ref), sweep_datasets(cand)
        if a.keys() != b.keys():
            return [f"/sweep datasets differ: {sorted(a)} vs {sorted(b)}"]
        for name in sorted(a):
            if a[name].shape != b[name].shape or not np.array_equal(a[name], b[name]):
                problems.append(f"/sweep/{name} differs:\n  {reference_path}: {a[name].tolist()}"
                                f"\n  {candidate_path}: {b[name].tolist()}")
        va, vb = verify_datasets(ref), verify_datasets(cand)
        for name in sorted(va.keys() | vb.keys()):
            if name not in va or name not in vb or not np.array_equal(va[name], vb[name]):
                problems.append(f"/verify/{name} differs")
        # The roots themselves: cells in canonical order and roots sorted within a cell,
        # so the same search gives the same rows whatever the slicing or rank count.
        for name in ROOT_DATASETS:
            x, y = ref[name][()], cand[name][()]
            if x.shape != y.shape or not np.array_equal(x, y):
                problems.append(f"{name} differs: shapes {x.shape} vs {y.shape}")
        if not problems:
            print(f"{candidate_path}: {len(a['status'])} cells, "
                  f"{int(np.maximum(a['cusps'], 0).sum())} cusps, {int(np.maximum(a['nodes'], 0).sum())} nodes, "
                  f"statuses {a['status'].tolist()}, {len(va['verdict'])} verification designs: "
                  f"same as {reference_path}")
        return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--min-cells", type=int, default=1)
    parser.add_argument("--min-designs", type=int, default=0)
    parser.add_argument("reference")
    parser.add_argument("candidates", nargs="+")
    args = parser.parse_args()
    problems = []
    with h5py.File(args.reference, "r") as ref:
        cells = len(ref["sweep/status"]) if "sweep/status" in ref else 0
        designs = len(ref["verify/verdict"]) if "verify/verdict" in ref else 0
    if designs < args.min_designs:
        problems.append(f"{args.reference}: {designs} verification designs, expected at least {args.min_designs}")
    if cells < args.min_cells:
        problems.append(f"{args.reference}: {cells} cells, expected at least {args.min_cells}")
    for candidate in args.candidates:
        problems += differences(args.reference, candidate)
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
