#!/usr/bin/python3
"""A worker that dies: SIGKILL to the process of MPI rank 1 of a running 3-rank job. The
job must end on its own (no hang) with a non-zero status and the master's line naming
the rank and its pid, leave an 'interrupted' checkpoint, and `thom_mpi --resume` of it
must give exactly the result of an uninterrupted run.

usage: worker_death_test.py THOM_MPI MPIEXEC SWEEP_CFG WORKDIR
"""
import os
import shutil
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_results  # noqa: E402
import jobs  # noqa: E402

VICTIM = 1
END_TIMEOUT = 60  # the job must be over this long after the worker died


def rank_of(pid):
    try:
        env = open(f"/proc/{pid}/environ", "rb").read().split(b"\0")
    except OSError:
        return None
    for e in env:
        if e.startswith(b"OMPI_COMM_WORLD_RANK="):
            return int(e.split(b"=")[1])
    return None


def run(thom, mpiexec, cfg, workdir):
    reference = os.path.join(workdir, "reference.h5")
    proc = jobs.start(mpiexec, 2, [thom, cfg, "-o", reference, "--quiet"], reference + ".log")
    if jobs.wait(proc, 120, "uninterrupted run") != 0:
        raise jobs.TestFailure(f"uninterrupted run failed: {open(reference + '.log').read()[-2000:]}")
    problems = compare_results.verification_problems(reference, 1)  # [sweep] verify = 2
    if problems:
        raise jobs.TestFailure(f"{reference}: {problems}")

    out = os.path.join(workdir, "died.h5")
    log = out + ".log"
    # When a rank dies, mpirun sends SIGTERM to the others and SIGKILL 1 s later (Open MPI's
    # odls_base_sigkill_timeout): on a loaded machine that can cut the master's last
    # checkpoint short (seen under ctest -j2). The master's part is tested with time to do it.
    proc = jobs.start(mpiexec, 3, ["--mca", "odls_base_sigkill_timeout", "20", thom, cfg, "-o", out, "--quiet"], log)
    # Kill once some cells are done while much is still pending (both workers busy).
    def midway(f):
        done = int(f["cells/complete"][()].sum())
        return f.attrs["status"] == b"running" and done >= 2 and jobs.state(out)[1] >= 8
    jobs.wait_for_file(proc, out, midway, 60, "run with 3 ranks")
    victims = [pid for pid in jobs.session_pids(proc.pid) if rank_of(pid) == VICTIM]
    if len(victims) != 1:
        jobs.kill_job(proc)
        raise jobs.TestFailure(f"found {len(victims)} processes of rank {VICTIM}")
    os.kill(victims[0], signal.SIGKILL)
    code = jobs.wait(proc, END_TIMEOUT, f"the job after rank {VICTIM} was killed")
    jobs.kill_job(proc)  # nothing may be left; fails if something stays
    text = open(log).read()
    print(f"  job ended with status {code}; thom said: "
          f"{[l for l in text.splitlines() if l.startswith('thom')]}")
    expected = f"worker rank {VICTIM} (pid {victims[0]}) died"
    if code == 0:
        raise jobs.TestFailure("the job ended with status 0 although a worker died")
    if expected not in text:
        raise jobs.TestFailure(f"no '{expected}' in the job's output:\n{text[-2000:]}")
    status, n = jobs.state(out)
    if status != "interrupted":
        raise jobs.TestFailure(f"file status {status!r} after the worker died, expected 'interrupted'")
    proc = jobs.start(mpiexec, 2, [thom, "--resume", out, "--quiet"], out + ".resume.log")
    if jobs.wait(proc, 120, "resume") != 0:
        raise jobs.TestFailure(f"resume failed: {open(out + '.resume.log').read()[-2000:]}")
    return compare_results.main_with([reference, out])


def main():
    if len(sys.argv) != 5:
        print(__doc__)
        return 2
    thom, mpiexec, sweep, workdir = sys.argv[1:]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    try:
        return run(thom, mpiexec, jobs.job_config(sweep, workdir, "sweep"), workdir)
    except jobs.TestFailure as e:
        print("FAIL:", e)
        return 1


if __name__ == "__main__":
    sys.exit(main())
