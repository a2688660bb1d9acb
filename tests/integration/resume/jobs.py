"""Running thom_mpi jobs that the resume tests interrupt: each job in its own session so
that the whole job (mpirun and every rank) can be killed at once and its end checked;
the progress of a job read back from its result file while it runs."""
import os
import re
import signal
import subprocess
import time

import h5py

# The result file is replaced by rename while we read it; never lock it.
os.environ["HDF5_USE_FILE_LOCKING"] = "FALSE"
if os.getuid() == 0:
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


class TestFailure(Exception):
    pass


class JobTooShort(TestFailure):
    """The job ended before the moment to interrupt it came: a missed moment, not a wrong result."""


def start(mpiexec, ranks, args, log_path):
    """mpirun -np RANKS ARGS in a new session (its id is the returned process's pid)."""
    cmd = [mpiexec, "--oversubscribe", "-np", str(ranks)] + args
    log = open(log_path, "w")
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


def session_pids(sid):
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":  # fields[3]: session id
            pids.append(int(entry))
    return pids


def send(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def signal_job(proc, sig):
    send(session_pids(proc.pid), sig)


def hold(proc, timeout=5):
    """SIGSTOP to every process of the job (again to any that a process of the job started
    meanwhile); returns once each is stopped (or gone)."""
    deadline = time.time() + timeout
    while True:
        running = [(pid, st) for pid in session_pids(proc.pid) if (st := process_state(pid)) not in ("T", "t", "Z", None)]
        if not running:
            return
        if time.time() > deadline:
            raise TestFailure(f"processes of the job not stopped {timeout} s after SIGSTOP (pid, state): {running}")
        send([pid for pid, _ in running], signal.SIGSTOP)
        time.sleep(0.0005)


def release(proc):
    signal_job(proc, signal.SIGCONT)


def process_state(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def kill_job(proc, timeout=20):
    """SIGKILL to every process of the job's session; waits until none is left."""
    deadline = time.time() + timeout
    while True:
        pids = session_pids(proc.pid)
        send(pids, signal.SIGKILL)
        proc.poll()
        if not pids:
            proc.wait()
            return
        if time.time() > deadline:
            raise TestFailure(f"processes {pids} of the killed job are still there after {timeout} s")
        time.sleep(0.05)


def wait(proc, timeout, what):
    release(proc)  # a job held by wait_for runs on
    try:
        return proc.wait(timeout)
    except subprocess.TimeoutExpired:
        kill_job(proc)
        raise TestFailure(f"{what} did not end within {timeout} s (killed)")


def state(path):
    """(status, outstanding work) of the result file, or None while it is not there. The
    outstanding work counts the checkpoint's items and the open cells: a sweep hands its
    cells out whole, and a cell out whole has no item in the checkpoint (mpi/PROTOCOL.md)),
    and the grid cells not made yet (made as they are taken: io/FORMAT.md, grid_next)."""
    try:
        with h5py.File(path, "r") as f:
            c = f["checkpoint"].attrs
            grid = int(c["grid_end"]) - int(c["grid_next"]) if "grid_end" in c else 0
            return f.attrs["status"].decode(), len(f["checkpoint/items"]) + int((f["cells/complete"][()] == 0).sum()) + grid
    except (OSError, KeyError):
        return None


def wait_for_file(proc, path, ready, timeout, what):
    """wait_for with ready(h5py.File)."""
    def check(*_):
        try:
            with h5py.File(path, "r") as f:
                return ready(f)
        except (OSError, KeyError):
            return False
    return wait_for(proc, path, check, timeout, what)


# How long a job runs between two looks at its result file (FREQUENT_OUTPUT rewrites it
# every 10 ms, so most looks see a new state).
STEP_SECONDS = 0.004


def wait_for(proc, path, ready, timeout, what):
    """Runs the job in steps of STEP_SECONDS and holds it still (SIGSTOP) while it reads the
    result file, until ready(status, outstanding) holds; returns that state with the job
    held, for the caller to kill (kill_job) or let go on (release, wait). Held, the job
    cannot move past the moment between the look and the kill, and a short job on a fast
    machine is looked at as often as a long one: the moments do not depend on its speed."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        release(proc)
        time.sleep(STEP_SECONDS)
        hold(proc)
        s = state(path)
        if s is not None and ready(*s):
            return s
        if proc.poll() is not None:
            raise JobTooShort(f"{what}: the job ended (status {proc.returncode}, file state {state(path)}) "
                              "before the moment to interrupt it; the job is too short")
    kill_job(proc)
    raise TestFailure(f"{what}: the moment to interrupt never came within {timeout} s (file state {state(path)})")


# Rewritten often, so that a test finds many states of a short job to interrupt.
FREQUENT_OUTPUT = "[output]\nflush_seconds = 0.01\ncheckpoint_seconds = 0.01\n"


def job_config(case_cfg, workdir, name):
    """WORKDIR/NAME.cfg: the case's text with its [output] section replaced by FREQUENT_OUTPUT."""
    text = open(case_cfg).read()
    text = re.split(r"^\[output\]", text, flags=re.M)[0].rstrip() + "\n\n" + FREQUENT_OUTPUT
    path = os.path.join(workdir, name + ".cfg")
    with open(path, "w") as f:
        f.write(text)
    return path
