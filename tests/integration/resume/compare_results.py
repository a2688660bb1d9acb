"""Checks that a thom result file holds exactly the result of a reference file of the
same job: every result dataset (roots, undecided boxes, cells, sweep tables) and every
count attribute (boxes, Newton calls, bisections: they expose work done twice or lost)
identical; only timings, rank counts and the load balance may differ. The candidate must
be complete with an empty checkpoint, and hold no root twice. Every file must have no
verification design ([sweep] verify) that disagrees with its cell.

usage: compare_results.py REFERENCE.h5 CANDIDATE.h5 [CANDIDATE.h5 ...]
Exit status 0 when every candidate agrees, 1 (differences printed) otherwise.
"""
import sys

import h5py
import numpy as np

# Per run, not per result: timings, the ranks of the last run, the load balance.
# The digest covers the timings too, so it differs whenever they do.
IGNORED_ATTRIBUTES = {"wall_seconds", "cusp_seconds", "node_seconds", "ranks", "digest"}
IGNORED_GROUPS = ("balance", "checkpoint")
# The tables of certified roots: a row appearing twice would be a root counted twice.
ROOT_TABLES = ["cusps/unique", "nodes/joint"]
# Tables whose row order follows the order in which work items finished (it differs with
# the number of workers): compared as sorted rows, the columns of one table together.
UNORDERED_TABLES = [["indeterminate/cusp_cell", "indeterminate/cusp_reason", "indeterminate/cusp"],
                    ["indeterminate/node_cell", "indeterminate/node_reason", "indeterminate/node"],
                    ["indeterminate/pair_cell", "indeterminate/pair_reason", "indeterminate/pair"],
                    ["singular_set/cell", "singular_set/joint", "singular_set/workspace"]]


def text(value):
    return value.decode() if isinstance(value, bytes) else value


def result_datasets(f):
    found = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and not name.startswith(IGNORED_GROUPS) \
                and "seconds" not in name.rsplit("/", 1)[-1]:
            found[name] = obj[()]

    f.visititems(visit)
    return found


def flat(d):
    """One row per entry of the first axis (also for 0 entries)."""
    return d.reshape(d.shape[0], int(np.prod(d.shape[1:]))).astype(float)


def sorted_rows(datasets, columns):
    rows = np.hstack([flat(datasets[c]) for c in columns])
    return rows[np.lexsort(rows.T[::-1])]


def result_attributes(f, ignore=()):
    return {k: text(v) for k, v in f.attrs.items() if k not in IGNORED_ATTRIBUTES and k not in ignore}


def verification_problems(path, min_designs=0):
    """[sweep] verify: no disagreement (root attribute and /verify/verdict), and at least
    min_designs designs checked."""
    with h5py.File(path, "r") as f:
        verdict = f["verify/verdict"][()]
        problems = []
        if f.attrs["verify_disagreements"] != 0 or np.any(verdict == 1):
            rows = np.flatnonzero(verdict == 1)
            problems.append(f"verification designs disagree with their cells: rows {rows.tolist()} "
                            f"of /verify (cells {f['verify/cell'][()][rows].tolist()})")
        if f.attrs["verify_checked"] != len(verdict) or len(verdict) < min_designs:
            problems.append(f"{len(verdict)} verification designs (verify_checked "
                            f"{f.attrs['verify_checked']}), expected at least {min_designs}")
        return problems


def differences(ref_path, cand_path, ignore=()):
    """Problems of the candidate against the reference; attributes in `ignore` are not
    compared (the config text of runs of one job with different item budgets)."""
    problems = verification_problems(cand_path)
    with h5py.File(ref_path, "r") as ref, h5py.File(cand_path, "r") as cand:
        if text(cand.attrs.get("status")) != "complete":
            problems.append(f"status {cand.attrs.get('status')!r}, not 'complete'")
        if len(cand["checkpoint/items"]) != 0:
            problems.append(f"{len(cand['checkpoint/items'])} items left in /checkpoint")
        a, b = result_attributes(ref, ignore), result_attributes(cand, ignore)
        for k in sorted(a.keys() | b.keys()):
            if not np.array_equal(a.get(k), b.get(k)):
                problems.append(f"attribute {k}: {a.get(k)!r} vs {b.get(k)!r}")
        x, y = result_datasets(ref), result_datasets(cand)
        if x.keys() != y.keys():
            problems.append(f"datasets differ: {sorted(x.keys() ^ y.keys())}")
        unordered = {c for table in UNORDERED_TABLES for c in table}
        for table in UNORDERED_TABLES:
            if all(c in x and c in y for c in table):
                if not np.array_equal(sorted_rows(x, table), sorted_rows(y, table)):
                    problems.append(f"/{table[-1]} differs (as a set of rows)")
        for name in sorted((x.keys() & y.keys()) - unordered):
            if x[name].shape != y[name].shape or not np.array_equal(x[name], y[name]):
                problems.append(f"/{name} differs: shape {x[name].shape} vs {y[name].shape}")
        for name in ROOT_TABLES:
            rows = flat(y[name])
            if len(np.unique(rows, axis=0)) != len(rows):
                problems.append(f"/{name} holds a row twice")
    return [f"{cand_path}: {p}" for p in problems]


def main_with(paths, ignore=()):
    """Compares paths[1:] with paths[0]; prints the outcome; 0 when all agree."""
    ref = paths[0]
    with h5py.File(ref, "r") as f:
        if text(f.attrs.get("status")) != "complete":
            print(f"FAIL: reference {ref} is not complete")
            return 1
        summary = {n: len(f[n]) for n in ("cusps/cell", "nodes/cell", "verify/cell")}
    problems = [f"{ref}: {p}" for p in verification_problems(ref)]
    for cand in paths[1:]:
        problems += differences(ref, cand, ignore)
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print(f"{len(paths) - 1} file(s) identical in results to {ref} (rows: {summary})")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) < 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main_with(sys.argv[1:]))
