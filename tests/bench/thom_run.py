"""Running thom_mpi for the benchmarks: config variants, one timed run (wall clock and the
child's getrusage), and the figures of its HDF5 result file."""
import os
import re
import signal
import subprocess
import tempfile
import time

import h5py

MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def config_variant(src, dest, changes, drop_sections=()):
    """Copies config `src` to `dest` with `changes` {(section, key): value} applied: a key
    present is rewritten, a missing one is added at the end of its section (created if
    needed). Sections in `drop_sections` are left out."""
    out, section, pending = [], None, dict(changes)

    def flush(sec):
        for (s, k), v in list(pending.items()):
            if s == sec:
                out.append(f"{k} = {v}")
                del pending[(s, k)]

    with open(src) as f:
        lines = f.read().splitlines()
    for line in lines:
        header = re.match(r"\s*\[([^\]]+)\]", line)
        if header:
            flush(section)
            section = header.group(1)
        key = re.match(r"\s*(\w+)\s*=", line)
        if section in drop_sections:
            continue
        if key and (section, key.group(1)) in pending:
            line = f"{key.group(1)} = {pending.pop((section, key.group(1)))}"
        out.append(line)
    flush(section)
    for sec in sorted({s for s, _ in pending}):
        out.append(f"[{sec}]")
        flush(sec)
    with open(dest, "w") as f:
        f.write("\n".join(out) + "\n")
    return dest


def find_exe(build):
    """thom_mpi in a build dir: BUILD/thom_mpi (current layout) or BUILD/mpi/thom_mpi."""
    for p in (os.path.join(build, "thom_mpi"), os.path.join(build, "mpi", "thom_mpi")):
        if os.access(p, os.X_OK):
            return p
    raise SystemExit(f"{build}: no thom_mpi in it (build the thom_mpi target first)")


def run(exe, cfg, out, ranks=None, oversubscribe=False, timeout=None):
    """Runs thom_mpi once (serially when `ranks` is None, else under mpirun -np ranks).
    Returns wall seconds, user/sys CPU seconds and peak RSS (MB) of the process tree as
    wait4 reports it, the exit status, whether it was stopped at `timeout` (SIGTERM:
    thom then writes an 'interrupted' file), and under mpirun `rank_cpu`: user + sys
    seconds of each rank (each runs under /usr/bin/time)."""
    cmd = [exe, cfg, "-o", out, "--quiet"]
    rank_dir = None
    if ranks is not None:
        rank_dir = tempfile.mkdtemp(prefix="thom_ranks_")
        timed = ("exec /usr/bin/time -o " + rank_dir + '/$OMPI_COMM_WORLD_RANK -f "%U %S" "$0" "$@"')
        cmd = (["mpirun", "-np", str(ranks)] + (["--oversubscribe"] if oversubscribe else [])
               + ["sh", "-c", timed] + cmd)
    env = dict(os.environ, **MPI_ENV)
    t0 = time.monotonic()
    # stderr to a file, not a pipe: a full pipe would block the child while we poll.
    with tempfile.TemporaryFile() as errf:
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=errf)
        timed_out = False
        while True:  # poll with wait4 (Popen.wait would reap the child and lose its rusage)
            pid, status, ru = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if timeout is not None and not timed_out and time.monotonic() - t0 > timeout:
                timed_out = True
                p.send_signal(signal.SIGTERM)
            time.sleep(0.01)
        wall = time.monotonic() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        errf.seek(0)
        err = errf.read().decode(errors="replace")
    if p.returncode != 0 and not timed_out:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}): {err.strip()[-500:]}")
    rank_cpu = []
    if rank_dir:
        for r in range(ranks):
            with open(os.path.join(rank_dir, str(r))) as f:
                rank_cpu.append(sum(float(x) for x in f.read().split()[-2:]))
            os.remove(os.path.join(rank_dir, str(r)))
        os.rmdir(rank_dir)
    return {"wall": wall, "user": ru.ru_utime, "sys": ru.ru_stime, "rank_cpu": rank_cpu,
            "rss_mb": ru.ru_maxrss / 1024.0, "rc": p.returncode, "timed_out": timed_out}


def result(path):
    """Root attributes plus row counts and the per-rank balance of a result file."""
    with h5py.File(path, "r") as f:
        r = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        r["cusps"] = f["cusps/joint"].shape[0]
        r["nodes"] = f["nodes/joint"].shape[0]
        r["indet_cusp"] = f["indeterminate/cusp"].shape[0]
        r["indet_node"] = f["indeterminate/node"].shape[0] + f["indeterminate/pair"].shape[0]
        r["balance_boxes"] = f["balance/boxes"][:].tolist()
        r["balance_items"] = f["balance/items"][:].tolist()
        r["balance_busy"] = f["balance/busy_seconds"][:].tolist()
        r["pending_items"] = f["checkpoint/items"].shape[0] if "checkpoint/items" in f else 0
        if "sweep/status" in f:
            r["cells"] = f["sweep/status"].shape[0]
            r["cell_seconds"] = f["sweep/seconds"][:].tolist()
    return r


def best_of(repeat, once):
    """Runs `once()` (→ (run, result)) `repeat` times; keeps the last result (counts are
    deterministic) with every timing replaced by its minimum over the runs."""
    runs = [once() for _ in range(repeat)]
    proc = {k: min(r[0][k] for r in runs) for k in ("wall", "user", "sys", "rss_mb")}
    res = dict(runs[-1][1])
    for k in ("cusp_seconds", "node_seconds", "wall_seconds"):
        res[k] = min(r[1][k] for r in runs)
    return proc, res


def run_version(exe):
    """Wall seconds of `thom_mpi --version`: MPI start-up and shutdown with no work."""
    t0 = time.monotonic()
    subprocess.run([exe, "--version"], env=dict(os.environ, **MPI_ENV), check=True,
                   stdout=subprocess.DEVNULL)
    return time.monotonic() - t0


def one_cell(out):
    """The figures of a one-cell sweep's result file: /sweep status, cusp and node counts,
    the /cells/searched codes and the boxes of both searches."""
    with h5py.File(out, "r") as f:
        return {"status": int(f["sweep/status"][0]),
                "cusps": int(f["sweep/cusps"][0]), "nodes": int(f["sweep/nodes"][0]),
                "searched": f["cells/searched"][0].tolist(),
                "boxes": int(f["cells/cusp_stats"][0][0] + f["cells/node_stats"][0][0])}
