#!/usr/bin/python3
"""The collision analysis run as a user runs it (thom_mpi, result file read by h5py):

- collision_e without mpirun and with 2 and 4 ranks: identical paving (every box, class,
  det sign, pair set, aspect), accessibility, paths and posture-change answer;
- killed with SIGKILL at two moments (its result file flushed every 50 ms) and resumed
  with --resume, on another rank count: the same again;
- bad collision input: exit status 2, one line on stderr, no result file.

usage: collision_test.py THOM_MPI MPIEXEC CASES_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "resume"))
import jobs  # noqa: E402

THOM, MPIEXEC, CASES, WORK = sys.argv[1:5]
failures = []

COMPARED = ["collision/free/box", "collision/free/det_sign", "collision/free/component",
            "collision/colliding/box", "collision/colliding/pairs", "collision/colliding/det_sign",
            "collision/undecided/box", "collision/undecided/pairs", "collision/undecided/det_sign",
            "collision/components/det_sign", "collision/components/boxes", "collision/pairs",
            "accessibility/cusps/verdict", "accessibility/nodes/verdict",
            "paths/collision", "paths/first_collision", "paths/singular", "paths/crossings",
            "posture_change/points", "posture_change/chain", "cusps/joint", "nodes/joint"]


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def contents(path):
    with h5py.File(path, "r") as f:
        out = {name: f[name][()] for name in COMPARED}
        out["verdict"] = f["posture_change"].attrs["verdict"].decode()
        out["status"] = f.attrs["status"].decode()
        out["boxes"] = f["collision"].attrs["boxes"]
    return out


def same(a, b, what):
    for k in a:
        x, y = a[k], b[k]
        equal = np.array_equal(x, y, equal_nan=True) if isinstance(x, np.ndarray) and x.dtype.kind == "f" \
            else np.array_equal(x, y)
        if not equal:
            fail(f"{what}: {k} differs")


def run(args, ranks, log):
    cmd = ([THOM] if ranks == 0 else [MPIEXEC, "--oversubscribe", "-np", str(ranks), THOM]) + args + ["--quiet"]
    with open(log, "w") as out:
        return subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, timeout=300).returncode


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    case = os.path.join(CASES, "collision_e.cfg")
    results = {}
    for ranks in (0, 2, 4):
        out = os.path.join(WORK, f"e_{ranks}.h5")
        code = run([case, "-o", out], ranks, out + ".log")
        if code != 0:
            fail(f"collision_e with {ranks} ranks: exit status {code}")
            continue
        results[ranks] = contents(out)
        log = open(out + ".log").read()
        for line in ("posture change avoiding singularities and collisions: yes", "collision-free]",
                     "2-D paving over (theta2, theta3)", "path stay:", "path over:"):
            if line not in log:
                fail(f"collision_e with {ranks} ranks: summary lacks '{line}'")
    if 0 in results:
        if results[0]["verdict"] != "yes":
            fail(f"collision_e: posture change {results[0]['verdict']}, expected yes")
        if not len(results[0]["collision/colliding/box"]) or not len(results[0]["collision/free/box"]):
            fail("collision_e: the paving has no colliding or no free box")
        for ranks in (2, 4):
            if ranks in results:
                same(results[0], results[ranks], f"1 rank vs {ranks} ranks")

    # Killed and resumed: a finer paving, written often.
    text = open(case).read().replace("precision = 1e-3", "precision = 3e-4")
    text = text.replace("file = collision_e.h5", "file = slow.h5\nflush_seconds = 0.05\ncheckpoint_seconds = 0.05")
    slow = os.path.join(WORK, "slow.cfg")
    open(slow, "w").write(text)
    direct = os.path.join(WORK, "slow_direct.h5")
    if run([slow, "-o", direct], 2, direct + ".log") != 0:
        fail("the direct run of the fine paving failed")
        return
    reference = contents(direct)
    total = sum(len(reference[f"collision/{g}/box"]) for g in ("free", "colliding", "undecided"))
    # Killed once early in the paving and once past its middle (by the paving boxes that
    # the checkpoint holds), resumed on other rank counts.
    for k, (fraction, resume_ranks) in enumerate(((0.02, 3), (0.5, 1))):
        out = os.path.join(WORK, f"slow_killed_{k}.h5")
        proc = jobs.start(MPIEXEC, 2, [THOM, slow, "-o", out, "--quiet"], out + ".log")
        try:
            jobs.wait_for_file(proc, out, lambda f: len(f["checkpoint/raw/collision/box"]) >= fraction * total,
                               120, f"kill {k}")
        except jobs.TestFailure as e:
            fail(str(e))
            continue
        finally:
            jobs.kill_job(proc)
        st = jobs.state(out)
        if st is None or st[0] == "complete":
            fail(f"kill {k}: the job was not caught running (state {st})")
            continue
        with h5py.File(out, "r") as f:
            raw = len(f["checkpoint/raw/collision/box"])
        code = run(["--resume", out], resume_ranks, out + ".resume.log")
        if code != 0:
            fail(f"kill {k}: --resume exit status {code}")
            continue
        got = contents(out)
        print(f"kill {k}: {st[1]} items outstanding, {raw} of {total} paving boxes checkpointed")
        if raw == 0:
            fail(f"kill {k}: no paving box was checkpointed before the kill")
        same(reference, got, f"killed (kill {k}) and resumed on {resume_ranks} ranks")
        if got["status"] != "complete":
            fail(f"kill {k}: status {got['status']} after resume")

    # Bad input.
    arm = "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n"
    bad = {
        "negative_radius": arm + "[obstacles]\np = 0 0 1, 0 0 2, -0.3\n[solids]\nlink_radius = 0.1\n",
        "unknown_body": arm + "[solids]\na = link5: 0 0 0, 1 0 0, 0.1\n",
        "unknown_solid": arm + "[solids]\nlink_radius = 0.1\n[collision]\npairs = link1_d2 wall\n",
        "self_pair": arm + "[solids]\nlink_radius = 0.1\n[collision]\npairs = link1_d2 link1_d2\n",
        "malformed_point": arm + "[obstacles]\np = 0 0, 0 0 2, 0.3\n[solids]\nlink_radius = 0.1\n",
    }
    for name, text in bad.items():
        cfg = os.path.join(WORK, f"bad_{name}.cfg")
        open(cfg, "w").write(text)
        out = os.path.join(WORK, f"bad_{name}.h5")
        p = subprocess.run([THOM, cfg, "-o", out], capture_output=True, text=True, timeout=60)
        lines = p.stderr.strip().splitlines()
        if p.returncode != 2 or len(lines) != 1 or not lines[0].startswith(f"thom_mpi: {cfg}:"):
            fail(f"bad input {name}: exit {p.returncode}, stderr {p.stderr!r}")
        if os.path.exists(out):
            fail(f"bad input {name}: a result file was created")


main()
if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("collision integration: all checks passed")
