#!/usr/bin/python3
"""[sweep] verify = N, as a user runs it: a sweep whose proved cells each get N point
designs solved as single robots. Checked from the file (h5py): every proved cell has its
N designs (samples 0..N-1), each inside its cell (swept parameters single doubles in the
cell's range, the others as in the cell), none elsewhere; verdicts consistent with the
counts of /verify and /sweep and with the root attributes; the summary line; exit status
0; the same /verify with 3 ranks. Then a disagreement: the file crafted (h5py) so that
one design was proved with another cusp count than its cell's (and its content digest
rewritten, as thom refuses edited files); `--resume` of that
complete file (serial and under mpirun) and `--merge` of it must exit with status 3 and
print the loud line naming the design and both counts, and the merged file must carry
the crafted /verify rows, status complete.

usage: verify_test.py THOM_MPI MPIEXEC VERIFY_CFG WORKDIR"""
import hashlib
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "resume"))
import jobs  # noqa: E402  (sets the Open MPI root variables)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "analysis"))
from thom_analysis import digest as thom_digest  # noqa: E402

TIMEOUT = 120
VERDICT_MEANING = "0 agrees, 1 disagrees, 2 inconclusive"


def run(cmd, expected_status):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    if r.returncode != expected_status:
        raise jobs.TestFailure(f"{' '.join(cmd)}: exit status {r.returncode}, expected {expected_status}:\n"
                               f"{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return r.stdout


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def verify_datasets(path):
    with h5py.File(path, "r") as f:
        return {k: f["verify"][k][()] for k in f["verify"] if k != "seconds"}


def check_designs(path, per_cell):
    """The /verify rows of a complete sweep file; returns (rows, cells verified)."""
    problems = []
    with h5py.File(path, "r") as f:
        status, cusps, nodes = f["sweep/status"][()], f["sweep/cusps"][()], f["sweep/nodes"][()]
        full = f["sweep/full_params"][()]
        names = text(f["sweep/params"].attrs["names"]).split(",")
        all_names = text(f["verify/params"].attrs["names"]).split(",")
        swept = [all_names.index(n) for n in names]
        v = {k: f["verify"][k][()] for k in f["verify"]}
        attrs = {k: int(f.attrs[k]) for k in ("verify_checked", "verify_disagreements", "verify_inconclusive")}
        meaning = text(f["verify/verdict"].attrs["meaning"])
        role = f["cells/role"][()]
        if text(f.attrs["status"]) != "complete":
            problems.append(f"status {f.attrs['status']!r}")
    proved = np.flatnonzero(status == 0)
    if len(proved) == 0:
        problems.append("no proved cell: nothing verified")
    if meaning != VERDICT_MEANING:
        problems.append(f"/verify/verdict meaning {meaning!r}")
    if len(role) != len(status) or np.any(role != 0):
        problems.append(f"/cells/role {role.tolist()}: verification cells among the /sweep rows")
    cell, sample, params, verdict = v["cell"], v["sample"], v["params"], v["verdict"]
    if sorted(zip(cell.tolist(), sample.tolist())) != [(c, k) for c in proved.tolist() for k in range(per_cell)]:
        problems.append(f"designs (cell, sample) {list(zip(cell.tolist(), sample.tolist()))}, "
                        f"expected {per_cell} in each proved cell {proved.tolist()}")
    if list(zip(cell.tolist(), sample.tolist())) != sorted(zip(cell.tolist(), sample.tolist())):
        problems.append("/verify rows not in (cell, sample) order")
    for i, c in enumerate(cell):
        box = full[c]
        for p in range(7):
            lo, hi = params[i, p]
            if p in swept:
                if not (lo == hi and box[p, 0] <= lo <= box[p, 1]):
                    problems.append(f"design {i}: {all_names[p]} = [{lo!r}, {hi!r}] is no double of its cell "
                                    f"[{box[p, 0]!r}, {box[p, 1]!r}]")
            elif not (lo == box[p, 0] and hi == box[p, 1]):
                problems.append(f"design {i}: {all_names[p]} = [{lo!r}, {hi!r}] is not its cell's")
        same = v["cusps"][i] == cusps[c] and v["nodes"][i] == nodes[c]
        if (verdict[i] == 0 and not same) or (verdict[i] == 1 and same) or verdict[i] not in (0, 1, 2):
            problems.append(f"design {i}: verdict {verdict[i]} with counts ({v['cusps'][i]}, {v['nodes'][i]}), "
                            f"cell ({cusps[c]}, {nodes[c]})")
    if len(np.unique(params.reshape(len(params), -1), axis=0)) != len(params):
        problems.append("two designs are the same")
    tally = {"verify_checked": len(verdict), "verify_disagreements": int(np.sum(verdict == 1)),
             "verify_inconclusive": int(np.sum(verdict == 2))}
    if attrs != tally:
        problems.append(f"root attributes {attrs}, /verify/verdict says {tally}")
    if problems:
        raise jobs.TestFailure(f"{path}: " + "; ".join(problems))
    return len(cell), len(proved), tally


def craft_disagreement(source, path):
    """A copy of `source` in which one agreeing design was proved with one more cusp than its
    cell. Returns (design d3, cell cusps, cell nodes, design cusps)."""
    shutil.copy(source, path)
    with h5py.File(path, "a") as f:
        verdict = f["verify/verdict"][()]
        row = int(np.flatnonzero(verdict == 0)[-1])
        cell = int(f["verify/cell"][row])
        claimed, claimed_nodes = int(f["sweep/cusps"][cell]), int(f["sweep/nodes"][cell])
        f["verify/cusps"][row] = claimed + 1
        f["verify/verdict"][row] = 1
        f.attrs["verify_disagreements"] = np.uint64(1)
        d3 = float(f["verify/params"][row, 1, 0])
    thom_digest.seal(path)  # an edited file is refused unless sealed again
    return row, cell, d3, claimed, claimed_nodes


def main():
    if len(sys.argv) != 5:
        print(__doc__)
        return 2
    thom, mpiexec, cfg, workdir = sys.argv[1:]
    per_cell = int(re.search(r"^verify\s*=\s*(\d+)", open(cfg).read(), re.M).group(1))
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    try:
        serial = os.path.join(workdir, "serial.h5")
        out = run([thom, cfg, "-o", serial, "--quiet"], 0)
        designs, cells, tally = check_designs(serial, per_cell)
        line = (f"verify: {designs} designs in {cells} proved cells: 0 disagreements, "
                f"{tally['verify_inconclusive']} inconclusive")
        if tally["verify_disagreements"] != 0 or line not in out.splitlines():
            raise jobs.TestFailure(f"expected 0 disagreements and the line {line!r}; stdout:\n{out}")
        print(f"{serial}: {line}")

        ranks3 = os.path.join(workdir, "np3.h5")
        run([mpiexec, "--oversubscribe", "-np", "3", thom, cfg, "-o", ranks3, "--quiet"], 0)
        check_designs(ranks3, per_cell)
        a, b = verify_datasets(serial), verify_datasets(ranks3)
        if a.keys() != b.keys() or any(not np.array_equal(a[k], b[k]) for k in a):
            raise jobs.TestFailure(f"{ranks3}: /verify differs from the serial run's")
        print(f"{ranks3}: /verify identical to the serial run")

        crafted = os.path.join(workdir, "crafted.h5")
        row, cell, d3, claimed, nodes = craft_disagreement(serial, crafted)
        loud = (f"VERIFY DISAGREEMENT: design d3 = {'%.17g' % d3} (sample {row % per_cell} of cell {cell}, d3 in [")
        counts = f"the cell is proved with {claimed} cusps, {nodes} nodes, the design with {claimed + 1} cusps, {nodes} nodes"
        digest = hashlib.sha256(open(crafted, "rb").read()).hexdigest()
        for launcher in ([], [mpiexec, "--oversubscribe", "-np", "2"]):
            out = run(launcher + [thom, "--resume", crafted], 3)
            lines = [l for l in out.splitlines() if l.startswith("VERIFY DISAGREEMENT")]
            if len(lines) != 1 or not lines[0].startswith(loud) or not lines[0].endswith(counts) \
                    or "1 disagreements" not in out:
                raise jobs.TestFailure(f"--resume of {crafted}: expected one line '{loud}...{counts}'; stdout:\n{out}")
            print(f"--resume {'(mpirun) ' if launcher else ''}of the crafted file: exit status 3, {lines[0]}")
        if hashlib.sha256(open(crafted, "rb").read()).hexdigest() != digest:
            raise jobs.TestFailure(f"--resume of the complete file {crafted} changed it")

        merged = os.path.join(workdir, "merged.h5")
        out = run([thom, "--merge", merged, crafted], 3)
        if not any(l.startswith(loud) and l.endswith(counts) for l in out.splitlines()):
            raise jobs.TestFailure(f"--merge: no loud line; stdout:\n{out}")
        with h5py.File(merged, "r") as f:
            if text(f.attrs["status"]) != "complete" or int(f.attrs["verify_disagreements"]) != 1:
                raise jobs.TestFailure(f"{merged}: status {f.attrs['status']!r}, "
                                       f"{f.attrs['verify_disagreements']} disagreements")
        a, b = verify_datasets(crafted), verify_datasets(merged)
        if a.keys() != b.keys() or any(not np.array_equal(a[k], b[k]) for k in a):
            raise jobs.TestFailure(f"{merged}: /verify differs from the merged slice's")
        print(f"--merge of the crafted file: exit status 3, {merged} complete with its /verify rows")
    except (jobs.TestFailure, subprocess.TimeoutExpired) as e:
        print("FAIL:", e)
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
