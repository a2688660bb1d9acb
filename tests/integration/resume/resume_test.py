#!/usr/bin/python3
"""Checkpoint and resume: a job killed with SIGKILL (mpirun and every rank at once) at
several moments, then continued with `thom_mpi --resume`, ends with exactly the result of
an uninterrupted run (compare_results.py: same roots, cells, box and Newton counts, so
nothing was lost or done twice). Jobs: case e (cusps and nodes) and a small sweep with
refinement and verification designs. The moments are read from the result file (outstanding items and
open cells), not guessed
from the clock; flush and checkpoint every 50 ms so that there are many states to hit.

usage: resume_test.py THOM_MPI MPIEXEC CASE_E_CFG SWEEP_CFG WORKDIR
"""
import os
import shutil
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_results  # noqa: E402
import jobs  # noqa: E402

RANKS = 2
RUN_TIMEOUT = 120
# (name, fractions of the most outstanding items seen still outstanding at each kill
# (one kill per run; 1.0: as soon as the first file is written), ranks of the last run,
# which completes).
SCENARIOS = [("start", [1.0], 2), ("early", [0.7], 2), ("late", [0.25], 2), ("twice", [0.6, 0.5], 3)]
# Sweeps also: killed while verification designs are open and some are done.
DESIGNS = "designs"
SWEEP_SCENARIOS = SCENARIOS + [("designs", [DESIGNS], 2)]


def designs_open_and_done(f):
    open_designs = int(((f["cells/role"][()] == 1) & (f["cells/complete"][()] == 0)).sum())
    return f.attrs["status"] == b"running" and open_designs > 0 and len(f["verify/cell"]) > 0


def run_to_end(thom, mpiexec, args, log, what, ranks=RANKS):
    proc = jobs.start(mpiexec, ranks, [thom] + args + ["--quiet"], log)
    code = jobs.wait(proc, RUN_TIMEOUT, what)
    if code != 0:
        raise jobs.TestFailure(f"{what}: exit status {code}; log {log}:\n{open(log).read()[-2000:]}")


def run_and_kill(thom, mpiexec, args, out, fraction, log, what):
    proc = jobs.start(mpiexec, RANKS, [thom] + args + ["--quiet"], log)
    _, first = jobs.wait_for(proc, out, lambda status, n: True, RUN_TIMEOUT, what)
    # A sweep's outstanding items grow as cells are refined: the fraction is of the most
    # seen so far, so that "late" still comes before the (fast) last children are done.
    most = [first]

    def ready(status, n):
        most[0] = max(most[0], n)
        return status == "running" and n <= fraction * most[0]

    if fraction == DESIGNS:
        jobs.wait_for_file(proc, out, designs_open_and_done, RUN_TIMEOUT, what)
    else:
        jobs.wait_for(proc, out, ready, RUN_TIMEOUT, what)
    jobs.kill_job(proc)
    status, n = jobs.state(out)
    with h5py.File(out, "r") as f:
        open_designs, designs = int(np.sum(f["cells/role"][()] == 1)), len(f["verify/cell"])
    print(f"  {what}: killed with {n} items and open cells outstanding (first file {first}, most {most[0]}; file status {status}; "
          f"verification designs {open_designs} open, {designs} done)")
    if status != "running":
        raise jobs.TestFailure(f"{what}: file status {status!r} after SIGKILL, expected 'running'")


# A short job on a fast or idle machine can end before a kill's moment (the poll saw the
# file too late, and the next run had too little left): the scenario starts again.
ATTEMPTS = 4


def scenario(thom, mpiexec, cfg, workdir, job, name, fractions, final_ranks):
    out = os.path.join(workdir, f"{job}_{name}.h5")
    for attempt in range(1, ATTEMPTS + 1):
        if os.path.exists(out):
            os.remove(out)
        args = [cfg, "-o", out]
        try:
            for k, fraction in enumerate(fractions):
                run_and_kill(thom, mpiexec, args, out, fraction, f"{out}.run{k}.log", f"{job}/{name} run {k}")
                args = ["--resume", out]
        except jobs.JobTooShort as e:
            if attempt == ATTEMPTS:
                raise
            print(f"  {job}/{name}: moment missed ({e}); attempt {attempt + 1}")
            continue
        break
    run_to_end(thom, mpiexec, args, f"{out}.final.log", f"{job}/{name} final resume", final_ranks)
    return out


def main():
    if len(sys.argv) != 6:
        print(__doc__)
        return 2
    thom, mpiexec, case_e, sweep, workdir = sys.argv[1:]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    problems = []
    for job, source in (("case_e", case_e), ("sweep", sweep)):
        cfg = jobs.job_config(source, workdir, job)
        reference = os.path.join(workdir, f"{job}_reference.h5")
        try:
            run_to_end(thom, mpiexec, [cfg, "-o", reference], reference + ".log", f"{job} uninterrupted")
            # The sweep verifies its proved cells ([sweep] verify = 2): designs, no disagreement.
            problems += [f"{reference}: {p}" for p in
                         compare_results.verification_problems(reference, 1 if job == "sweep" else 0)]
            resumed = [scenario(thom, mpiexec, cfg, workdir, job, *s)
                       for s in (SWEEP_SCENARIOS if job == "sweep" else SCENARIOS)]
        except jobs.TestFailure as e:
            problems.append(str(e))
            continue
        if compare_results.main_with([reference] + resumed) != 0:
            problems.append(f"{job}: a resumed result differs from the uninterrupted run")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
