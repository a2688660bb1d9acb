#!/usr/bin/python3
"""`thom_mpi --resume FILE` on a file it cannot continue: a truncated or bit-damaged thom
file, a text file, a foreign HDF5 file, a thom file with a checkpoint table removed, a
missing file. Each must give exit status 2 with one line `thom_mpi: ...FILE...` (no
traceback, nothing else from thom), both without mpirun and under mpirun -np 2, and leave
the file byte-identical. Also a checkpoint that is sound HDF5 but would make a resume do
work twice: an item for a complete cell, an item id twice.

usage: resume_errors_test.py THOM_MPI MPIEXEC SWEEP_CFG WORKDIR
SWEEP_CFG: a short sweep whose interrupted result file the damaged files are made from.
"""
import hashlib
import os
import shutil
import subprocess
import sys

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jobs  # noqa: E402

TIMEOUT = 60


def digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest() if os.path.exists(path) else None


def bad_files(thom, mpiexec, config, workdir):
    """name -> path of each file to resume from."""
    good = os.path.join(workdir, "good.h5")
    # A real checkpoint to damage: the job killed with some cells complete and at least
    # two items outstanding (of cells cut at their budget).
    config = jobs.job_config(config, workdir, "job")
    proc = jobs.start(mpiexec, 2, [thom, config, "-o", good, "--quiet"], good + ".log")
    jobs.wait_for_file(proc, good, lambda f: len(f["checkpoint/items"]) >= 2 and f["cells/complete"][()].any(),
                       TIMEOUT, "run for a checkpoint")
    jobs.kill_job(proc)
    data = open(good, "rb").read()
    files = {}

    def put(name, content):
        files[name] = os.path.join(workdir, name)
        with open(files[name], "wb") as f:
            f.write(content)

    put("truncated.h5", data[: len(data) // 2])
    # Zeros over the middle third: the superblock survives, the objects do not.
    third = len(data) // 3
    put("zeroed.h5", data[:third] + bytes(third) + data[2 * third:])
    put("text.h5", b"[manipulator]\nd2 = 1\n")
    put("empty.h5", b"")
    files["foreign.h5"] = os.path.join(workdir, "foreign.h5")
    with h5py.File(files["foreign.h5"], "w") as f:
        f["data"] = [1.0, 2.0]
        f.attrs["format"] = "something-else"
    files["no_items.h5"] = os.path.join(workdir, "no_items.h5")
    shutil.copy(good, files["no_items.h5"])
    with h5py.File(files["no_items.h5"], "a") as f:
        del f["checkpoint/items"]
    # Consistent HDF5, inconsistent checkpoint: resuming would do work twice.
    for name in ("complete_cell.h5", "duplicate_id.h5"):
        files[name] = os.path.join(workdir, name)
        shutil.copy(good, files[name])
        with h5py.File(files[name], "a") as f:
            items = f["checkpoint/items"][()]
            if name == "complete_cell.h5":
                items[0, 1] = list(f["cells/complete"][()]).index(1)
            else:
                items[1, 0] = items[0, 0]
            f["checkpoint/items"][...] = items
    files["missing.h5"] = os.path.join(workdir, "missing.h5")
    return files


def check(name, path, launcher, thom):
    before = digest(path)
    cmd = launcher + [thom, "--resume", path]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return [f"{name}: {' '.join(cmd)} did not end within {TIMEOUT} s"]
    problems = []
    thom_lines = [l for l in (r.stdout + r.stderr).splitlines() if l.startswith("thom_mpi:")]
    how = "mpirun" if launcher else "serial"
    if r.returncode != 2:
        problems.append(f"{name} ({how}): exit status {r.returncode}, expected 2")
    if len(thom_lines) != 1 or path not in thom_lines[0]:
        problems.append(f"{name} ({how}): expected one 'thom_mpi: ...{path}...' line, got {thom_lines}")
    if not launcher and (r.stdout.strip() or len(r.stderr.strip().splitlines()) != 1):
        problems.append(f"{name} ({how}): more output than one line: {r.stdout!r} {r.stderr!r}")
    if "Traceback" in r.stderr or "terminate called" in r.stderr:
        problems.append(f"{name} ({how}): crashed: {r.stderr[-500:]}")
    if digest(path) != before:
        problems.append(f"{name} ({how}): the file was changed")
    if not problems:
        print(f"  {name} ({how}): {thom_lines[0]}")
    return problems


def main():
    if len(sys.argv) != 5:
        print(__doc__)
        return 2
    thom, mpiexec, config, workdir = sys.argv[1:]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    try:
        files = bad_files(thom, mpiexec, config, workdir)
    except jobs.TestFailure as e:
        print("FAIL:", e)
        return 1
    problems = []
    for name, path in files.items():
        for launcher in ([], [mpiexec, "--oversubscribe", "-np", "2"]):
            problems += check(name, path, launcher, thom)
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
