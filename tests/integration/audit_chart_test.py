#!/usr/bin/python3
"""The independent audit of result files (tests/bench/audit_chart, with the oracle
build/thom_oracle_counts), first on a piece of the chart: the oracle agrees at 2 random
designs in every proved cell and at both witnesses of every certified boundary leaf.
The audit has teeth: a copy of the file with one proved cell's node count changed, and
one with a certifying witness's cusp count changed, are each caught (exit status 1,
naming the cell or leaf); a file that is not a result gets exit status 2. A tolerance box
(a single case of wide parameters, internal motion, both counts proved): the oracle
agrees at 10 random designs in it, and a copy whose box was moved to robots of another
class is caught. A robot on a J with a border (θ2 ∈ [0.1, 3]): the oracle counts in that J.

usage: audit_chart_test.py THOM_MPI SWEEP_CFG BUILD_DIR WORKDIR"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "resume"))
import jobs  # noqa: E402  (sets the Open MPI root variables)

AUDIT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bench", "audit_chart")


def audit(path, build, per_cell=2):
    p = subprocess.run([AUDIT, path, "--build", build, "--per-cell", str(per_cell), "--jobs", "2"],
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


def main():
    thom, cfg, build, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "piece.h5")
    with open(os.path.join(work, "run.log"), "w") as log:
        code = subprocess.run([thom, cfg, "-o", out, "--quiet"], stdout=log, stderr=subprocess.STDOUT,
                              timeout=900).returncode
    if code != 0:
        raise jobs.TestFailure(f"thom_mpi {cfg}: exit status {code}")
    with h5py.File(out, "r") as f:
        status, nodes = f["sweep/status"][:], f["sweep/nodes"][:]
        motion, verdict = f["sweep/internal_motion"][:], f["boundary/verdict"][:]
        leaf, first = f["boundary/cell"][:], f["boundary/first"][:]
        w_cell, w_sample = f["witness/cell"][:], f["witness/sample"][:]
    proved = np.where(status == 0)[0]
    need = {"a proved cell with nodes": np.any(nodes[proved] > 0),
            "a proved internal-motion cell": np.any(motion[proved] == 1),
            "a proved cell without internal motion": np.any(motion[proved] == 0),
            "a certified boundary leaf": np.any(verdict == 0)}
    missing = [k for k, ok in need.items() if not ok]
    if missing:
        raise jobs.TestFailure("the sweep lacks " + ", ".join(missing) + ": the audit would prove little")

    code, text = audit(out, build)
    designs = 2 * len(proved) + 2 * int(np.sum(verdict == 0))
    if code != 0 or f"oracle agrees: {designs}, disagrees: 0, unresolved by the oracle: 0" not in text:
        raise jobs.TestFailure(f"audit of the sweep ({designs} designs expected to agree): exit {code}\n{text}")

    # One proved cell's node count off by two: its designs disagree.
    cell = int(proved[np.argmax(nodes[proved])])
    bad = os.path.join(work, "bad_cell.h5")
    shutil.copy(out, bad)
    with h5py.File(bad, "r+") as f:
        f["sweep/nodes"][cell] = nodes[cell] + 2
    code, text = audit(bad, build)
    if code != 1 or f"DISAGREES: proved cell {cell} at" not in text:
        raise jobs.TestFailure(f"a wrong node count in cell {cell} not caught: exit {code}\n{text}")

    # A certifying witness's class changed: the certificate no longer matches the oracle.
    k = int(np.where(verdict == 0)[0][0])
    row = int(np.where((w_cell == leaf[k]) & (w_sample == first[k]))[0][0])
    bad = os.path.join(work, "bad_witness.h5")
    shutil.copy(out, bad)
    with h5py.File(bad, "r+") as f:
        f["witness/cusps"][row] = f["witness/cusps"][row] + 1
    code, text = audit(bad, build)
    if code != 1 or f"DISAGREES: witness {first[k]} of boundary leaf {leaf[k]} at" not in text:
        raise jobs.TestFailure(f"a wrong witness class in leaf {leaf[k]} not caught: exit {code}\n{text}")

    # Not a result file: one line, exit status 2.
    code, text = audit(cfg, build)
    if code != 2 or "not a thom result file" not in text:
        raise jobs.TestFailure(f"a config given as the result file: exit {code}\n{text}")

    # A tolerance box: d3, d4 and r2 wide, two lines for every robot, 2 cusps and 2 nodes.
    box_cfg, box = os.path.join(work, "box.cfg"), os.path.join(work, "box.h5")
    with open(box_cfg, "w") as c:
        c.write("[manipulator]\nd2 = 1\nd3 = [1.0, 1.02]\nd4 = [1.5, 1.52]\nr2 = [0.49, 0.51]\nr3 = 0\n"
                "[search]\ntheta2 = [-3.14159265358979324, 3.14159265358979324]\n"
                "theta3 = [-3.14159265358979324, 3.14159265358979324]\n")
    if subprocess.run([thom, box_cfg, "-o", box, "--quiet"], stdout=subprocess.DEVNULL, timeout=300).returncode != 0:
        raise jobs.TestFailure(f"thom_mpi {box_cfg} failed")
    with h5py.File(box, "r") as f:
        if not (f.attrs["cusps_proved"] == 1 and f.attrs["nodes_proved"] == 1 and f["internal_motion/line"].shape[0] > 0):
            raise jobs.TestFailure("the tolerance box is not proved with its lines: nothing to audit")
    code, text = audit(box, build, per_cell=10)
    if code != 0 or "oracle agrees: 10, disagrees: 0, unresolved by the oracle: 0" not in text:
        raise jobs.TestFailure(f"audit of the tolerance box: exit {code}\n{text}")
    # Moved to d3 ≈ 2, d4 ≈ 1.5, r2 ≈ 1 (4 cusps, no nodes, no lines): caught.
    bad = os.path.join(work, "bad_box.h5")
    shutil.copy(box, bad)
    with h5py.File(bad, "r+") as f:
        f["parameters"][1:4] = [[2.0, 2.02], [1.5, 1.52], [0.99, 1.01]]
    code, text = audit(bad, build, per_cell=10)
    if code != 1 or "DISAGREES: proved cell 0 at" not in text:
        raise jobs.TestFailure(f"a tolerance box moved to another class not caught: exit {code}\n{text}")
    # A robot on a J with a border, half the θ2 circle: the oracle counts in the run's J
    # (its stored config), where the whole torus holds twice the cusps.
    half_cfg, half = os.path.join(work, "half.cfg"), os.path.join(work, "half.h5")
    with open(half_cfg, "w") as c:
        c.write("[manipulator]\nd2 = 1\nd3 = 2\nd4 = 1.5\nr2 = 1\nr3 = 0\n"
                "[search]\ntheta2 = [0.1, 3]\ntheta3 = [-3.1415, 3.1415]\n")
    if subprocess.run([thom, half_cfg, "-o", half, "--quiet"], stdout=subprocess.DEVNULL, timeout=300).returncode != 0:
        raise jobs.TestFailure(f"thom_mpi {half_cfg} failed")
    with h5py.File(half, "r") as f:
        half_cusps = f["cusps/joint"].shape[0]
    code, text = audit(half, build, per_cell=1)
    if half_cusps == 0 or code != 0 or "J = [0.1, 3] x [-3.1415, 3.1415]" not in text or "disagrees: 0" not in text:
        raise jobs.TestFailure(f"audit of a robot on half the θ2 circle ({half_cusps} cusps): exit {code}\n{text}")
    print(f"audit: the oracle agrees at {designs} designs of {len(proved)} proved cells and "
          f"{int(np.sum(verdict == 0))} certified leaves and 10 in a tolerance box; a wrong count, a wrong "
          "witness and a moved box are caught")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except jobs.TestFailure as e:
        print(f"FAIL: {e}", file=sys.stderr)
        sys.exit(1)
