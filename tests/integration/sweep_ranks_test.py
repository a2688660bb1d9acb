#!/usr/bin/python3
"""A sweep gives identical cells for 1, 2 and 4 ranks (issue 4): the same sweep run
without mpirun (serial), and with mpiexec -np 1, 2 and 4 (oversubscribed; 2 and 4 ranks
are a master and 1 or 3 workers, so load balancing and donations happen), then every
result dataset compared with the serial run (compare_results.py: /sweep tables cell by
cell, roots, undecided boxes as sets, box counts, /verify designs row by row). The sweep must have teeth: proved cells
with cusps, proved cells without, a refined cell and a boundary cell.

usage: sweep_ranks_test.py THOM_MPI MPIEXEC SWEEP_CFG WORKDIR"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "resume"))
import compare_results  # noqa: E402
import jobs  # noqa: E402  (sets the Open MPI root variables)

TIMEOUT = 300


def run(cmd, log):
    with open(log, "w") as f:
        code = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=TIMEOUT).returncode
    if code != 0:
        raise jobs.TestFailure(f"{' '.join(cmd)}: exit status {code}; log {log}:\n{open(log).read()[-2000:]}")


def teeth(path, retry):
    """The statuses and counts that make the comparison worth something; with `retry`
    ([sweep] retry_precision), leaves searched again, proved and not."""
    with h5py.File(path, "r") as f:
        status, cusps, retried = f["sweep/status"][:], f["sweep/cusps"][:], f["sweep/retried"][:]
    need = {"a proved cell with cusps": np.any((status == 0) & (cusps > 0)),
            "a proved cell without cusps": np.any((status == 0) & (cusps == 0)),
            "a refined cell": np.any(status == 3),
            "a boundary cell": np.any(status == 1)}
    if retry:
        need["leaf proved by its second search"] = np.any((status == 0) & (retried == 1))
        need["leaf searched again and still a boundary"] = np.any((status == 1) & (retried == 1))
    missing = [k for k, ok in need.items() if not ok]
    if missing:
        raise jobs.TestFailure(f"{path}: the sweep has no {', no '.join(missing)} (status {status}, cusps {cusps})")
    # [sweep] verify = 2: two designs in every proved cell (none elsewhere), none disagreeing
    # (a leaf proved by its second search: its 2 witnesses instead, with witnesses = 2).
    problems = compare_results.verification_problems(path, 2 * int(np.sum(status == 0)))
    with h5py.File(path, "r") as f:
        cell = f["verify/cell"][()]
    if problems or sorted(cell.tolist()) != sorted(2 * np.flatnonzero(status == 0).tolist()):
        raise jobs.TestFailure(f"{path}: {problems}, designs in cells {cell.tolist()}, statuses {status.tolist()}")
    print(f"{path}: {len(status)} cells, status {status.tolist()}, cusps {cusps.tolist()}, "
          f"{len(cell)} verification designs")


def main():
    if len(sys.argv) != 5:
        print(__doc__)
        return 2
    thom, mpiexec, cfg, workdir = sys.argv[1:]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    try:
        serial = os.path.join(workdir, "serial.h5")
        run([thom, cfg, "-o", serial, "--quiet"], serial + ".log")
        with open(cfg) as f:
            teeth(serial, "retry_precision" in f.read())
        outs = [serial]
        for ranks in (1, 2, 4):
            out = os.path.join(workdir, f"np{ranks}.h5")
            run([mpiexec, "--oversubscribe", "-np", str(ranks), thom, cfg, "-o", out, "--quiet"], out + ".log")
            outs.append(out)
        return compare_results.main_with(outs)
    except (jobs.TestFailure, subprocess.TimeoutExpired) as e:
        print("FAIL:", e)
        return 1


if __name__ == "__main__":
    sys.exit(main())
