"""Issue 13, "what fuzzing broke": one test per failure found, each run against thom_mpi
as a user runs it. Bad input must give one line `thom_mpi: ...` naming the file, exit
status 2, and leave every file as it was; SIGTERM must be honoured within a second in
every phase; a result file must prove its own consistency.

Environment (tests/integration/CMakeLists.txt): THOM_MPI, MPIEXEC, THOM_CASES (jobs/cases),
THOM_ANALYSIS (analysis/, for thom_analysis), HARDENING_WORK (a scratch folder).
"""

import hashlib
import os
import random
import re
import shutil
import signal
import stat
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

THOM = os.environ["THOM_MPI"]
MPIEXEC = os.environ.get("MPIEXEC", "mpiexec")
CASES = os.environ["THOM_CASES"]
WORK = os.environ["HARDENING_WORK"]
sys.path.insert(0, os.environ["THOM_ANALYSIS"])
from thom_analysis import digest, h5file  # noqa: E402

os.environ["HDF5_USE_FILE_LOCKING"] = "FALSE"
if os.getuid() == 0:
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

# How long a signalled thom may take to end. The issue asks for a second; the CI machine
# is shared by parallel tests, so the bound leaves room, and the time is printed.
STOP_SECONDS = 2.5

# A sweep of 1.6e9 cells: it never ends, and before the fix it built its whole grid first.
HUGE_SWEEP = """[manipulator]
d2 = 1
d3 = 1.5
d4 = 0.7
r2 = 0.5
[search]
nodes = no
[output]
flush_seconds = 0.2
[sweep]
d3 = [0.5, 3] / 40000
d4 = [0.2, 2] / 40000
"""

# A sweep of some 20 s here (cusps only), interrupted by SIGTERM after a second and again
# after a second of its resumption: neither run may end by itself, even on a machine several
# times faster (with 400 cells, 2 s here, the resumed run ended first on CI).
MEDIUM_SWEEP = """[manipulator]
d2 = 1
d3 = 1.5
d4 = 0.7
r2 = 0.5
[search]
nodes = no
cusp_precision = 1e-3
[output]
flush_seconds = 0.2
[sweep]
d3 = [1.3, 1.7] / 4000
"""

# A small sweep (2 cells, cusps only) that takes a fraction of a second.
SMALL_SWEEP = """[manipulator]
d2 = 1
d3 = 1.5
d4 = 0.7
r2 = 0.5
[search]
nodes = no
cusp_precision = 1e-3
[sweep]
d3 = [1.48, 1.52] / 2
verify = 1
"""


@pytest.fixture
def work(request):
    d = os.path.join(WORK, request.node.name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def case_text(case, replace=None, drop_output=True):
    """jobs/cases/case_X.cfg with `replace` = {key: "key = value"} lines replaced."""
    lines = []
    for line in open(os.path.join(CASES, f"case_{case}.cfg"), encoding="utf-8"):
        key = line.split("=")[0].strip()
        if drop_output and key == "file":
            continue
        if replace and key in replace:
            line = replace[key] + "\n"
        lines.append(line)
    return "".join(lines)


def write(path, content):
    with open(path, "wb" if isinstance(content, bytes) else "w") as f:
        f.write(content)
    return path


def sha(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest() if os.path.exists(path) else None


def listing(d):
    return sorted(os.listdir(d))


def run(args, timeout=30, launcher=()):
    try:
        return subprocess.run(list(launcher) + [THOM] + args, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"thom_mpi {args} did not end within {timeout} s")


def refused(r, names):
    """Exit status 2 and exactly one short printable line `thom_mpi: ...` naming `names`."""
    err = r.stderr.decode("latin-1")
    lines = err.splitlines()
    assert r.returncode == 2, f"exit status {r.returncode}, expected 2; stderr {err[-600:]!r}"
    assert len(lines) == 1 and err.endswith("\n"), f"expected one line, got {err[:600]!r}"
    line = lines[0]
    assert line.startswith("thom_mpi: "), line
    assert all(32 <= ord(c) < 127 for c in line), f"unprintable bytes: {line[:300]!r}"
    assert len(line) < 1200, f"a line of {len(line)} bytes"
    for name in names:
        assert name in line, f"{name!r} not named in {line!r}"
    assert r.stdout == b"", r.stdout[:300]
    return line


def start(args, launcher=()):
    return subprocess.Popen(list(launcher) + [THOM] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)


def rss_mb(pid):
    try:
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def stop(proc, sig=signal.SIGTERM):
    """Sends `sig`; returns (exit status, seconds to end, stderr). Kills and fails past 20 s."""
    t0 = time.time()
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        pytest.fail(f"still running 20 s after signal {sig}")
    return proc.returncode, time.time() - t0, err.decode("latin-1")


def status_of(path):
    with h5py.File(path, "r") as f:
        s = f.attrs["status"]
        return s.decode() if isinstance(s, bytes) else s


def interrupted_file(work, name="job", text=MEDIUM_SWEEP, after=1.0):
    """A result file of a run stopped by SIGTERM (status 'interrupted', work pending)."""
    cfg = write(os.path.join(work, name + ".cfg"), text)
    out = os.path.join(work, name + ".h5")
    proc = start([cfg, "-o", out, "--quiet"])
    time.sleep(after)
    code, _, err = stop(proc)
    assert code == 128 + signal.SIGTERM, (code, err)
    assert status_of(out) == "interrupted"
    return cfg, out


# ---- 1. the temporary output cannot be created: was an abort (exit 134)

def test_item1_unwritable_temporary_output(work):
    cfg = write(os.path.join(work, "e.cfg"), case_text("e"))
    before = listing(work)
    long_name = os.path.join(work, "x" * 250 + ".h5")  # the name fits, name + ".tmp-PID" does not
    refused(run([cfg, "-o", long_name, "--quiet"]), [long_name[-40:]])
    assert listing(work) == before
    refused(run([cfg, "-o", "/proc/thom_result.h5", "--quiet"]), ["/proc/thom_result.h5"])
    refused(run(["--check-config", cfg, "-o", long_name]), [long_name[-40:]])
    assert listing(work) == before


# ---- 2. SIGTERM during set-up, memory during set-up

def test_item2_sigterm_and_memory_during_setup(work):
    # A grid of 1.6e9 cells: made lazily, so the run starts at once with little memory,
    # and SIGTERM ends it with its checkpoint.
    cfg = write(os.path.join(work, "huge.cfg"), HUGE_SWEEP)
    out = os.path.join(work, "huge.h5")
    proc = start([cfg, "-o", out, "--quiet"])
    time.sleep(1.5)
    memory = rss_mb(proc.pid)
    code, seconds, err = stop(proc)
    print(f"huge sweep: {memory:.0f} MB after 1.5 s, ended {seconds:.2f} s after SIGTERM")
    assert code == 128 + signal.SIGTERM, (code, err)
    assert seconds < STOP_SECONDS
    assert memory < 300, f"{memory:.0f} MB after 1.5 s"
    assert status_of(out) == "interrupted" and "resume with" in err
    # Resumed, it is as quick to start and to stop.
    proc = start(["--resume", out, "--quiet"])
    time.sleep(1.5)
    code, seconds, _ = stop(proc, signal.SIGINT)
    assert code == 128 + signal.SIGINT and seconds < STOP_SECONDS, (code, seconds)
    assert status_of(out) == "interrupted"

    # Parameter boxes that made find_internal_motion split theta3 down to 1e-12 for ever
    # (4 GB, SIGTERM ignored): refused at once now (d4 must be > 0) or, when accepted,
    # stopped by SIGTERM within a second (or ended by itself).
    for value in ("[-1, 1]", "[-1e300, 1e300]", "[1e-300, 1e6]", "[0.2, 1e6]"):
        cfg = write(os.path.join(work, "box.cfg"), case_text("f", {"d4": f"d4 = {value}"}))
        out = os.path.join(work, "box.h5")
        proc = start([cfg, "-o", out, "--quiet"])
        time.sleep(1.0)
        memory = rss_mb(proc.pid)
        if proc.poll() is None:
            code, seconds, _ = stop(proc)
            print(f"d4 = {value}: {memory:.0f} MB, ended {seconds:.2f} s after SIGTERM with status {code}")
            # [1e-300, 1e6] is answered in about a second ("not searched"): SIGTERM may come
            # while its result is written, and then the job ends complete.
            done = code == 0 and status_of(out) == "complete"
            assert (code == 128 + signal.SIGTERM or done) and seconds < STOP_SECONDS, (value, code, seconds)
            assert memory < 500, (value, memory)
        else:
            proc.communicate()
            print(f"d4 = {value}: ended by itself with status {proc.returncode}")
            assert proc.returncode in (0, 2), (value, proc.returncode)


def test_item2_sigterm_under_mpirun(work):
    cfg = write(os.path.join(work, "huge.cfg"), HUGE_SWEEP)
    out = os.path.join(work, "huge.h5")
    proc = start([cfg, "-o", out, "--quiet"], launcher=[MPIEXEC, "--oversubscribe", "-np", "2"])
    time.sleep(3.0)  # mpirun itself takes a moment to start the ranks
    code, seconds, _ = stop(proc)
    print(f"mpirun -np 2: ended {seconds:.2f} s after SIGTERM with status {code}")
    assert code != 0 and seconds < 10, (code, seconds)
    assert status_of(out) == "interrupted"


# ---- 3. --merge OUT that is one of its inputs

def test_item3_merge_never_writes_into_an_input(work):
    cfg = write(os.path.join(work, "s.cfg"), SMALL_SWEEP)
    slices = []
    for k in range(2):
        path = os.path.join(work, f"s{k}.h5")
        r = run([cfg, "--slice", f"{k}/2", "-o", path, "--quiet"], timeout=120)
        assert r.returncode == 0, r.stderr
        slices.append(path)
    os.link(slices[1], os.path.join(work, "hard.h5"))
    os.symlink(slices[0], os.path.join(work, "soft.h5"))
    before = {p: sha(p) for p in slices}
    spellings = [slices[0], slices[1], os.path.join(work, ".", "s0.h5"), os.path.join(work, "hard.h5"),
                 os.path.join(work, "soft.h5")]
    for out in spellings:
        refused(run(["--merge", out] + slices), [out])
        assert {p: sha(p) for p in slices} == before, f"--merge {out} changed a slice"
    merged = os.path.join(work, "merged.h5")
    r = run(["--merge", merged] + slices)
    assert r.returncode == 0, r.stderr
    r = run(["--merge", os.path.join(work, "again.h5")] + slices)  # the slices still merge
    assert r.returncode == 0, r.stderr


# ---- 4. the output is the config

def test_item4_output_is_never_the_config(work):
    text = case_text("e")
    cfg = write(os.path.join(work, "X.cfg"), text)
    refused(run([cfg, "-o", cfg, "--quiet"]), [cfg])
    os.symlink(cfg, os.path.join(work, "link.h5"))
    refused(run([cfg, "-o", os.path.join(work, "link.h5"), "--quiet"]), ["link.h5"])
    # [output] file naming the config itself.
    own = write(os.path.join(work, "own.cfg"), text + "\n[output]\nfile = " + os.path.join(work, "own.cfg") + "\n")
    own_text = open(own).read()
    refused(run([own, "--quiet"]), ["own.cfg"])
    assert open(cfg).read() == text and open(own).read() == own_text
    assert listing(work) == ["X.cfg", "link.h5", "own.cfg"]


# ---- 5. edited result files

def edit(path, fn, reseal=False):
    with h5py.File(path, "a") as f:
        fn(f)
    if reseal:
        digest.seal(path)


def test_item5_edited_result_files_are_refused(work):
    _, good = interrupted_file(work)

    def variant(name, fn, reseal=False):
        path = os.path.join(work, name)
        shutil.copy(good, path)
        edit(path, fn, reseal)
        return path

    def set_config(text):
        def fn(f):
            digest.write_string(f, "config", text)
        return fn

    config = open(os.path.join(work, "job.cfg")).read()
    cases = {
        "r2.h5": set_config(config.replace("r2 = 0.5", "r2 = 0.9")),
        "status.h5": lambda f: digest.write_string(f, "status", "complete"),
        "parameters.h5": lambda f: f["parameters"].__setitem__((3, 1), 0.9),
        # A sweep's cells go out whole: its checkpoint is the grid's progress and the cells.
        "checkpoint.h5": lambda f: f["checkpoint"].attrs.__setitem__("grid_next", f["checkpoint"].attrs["grid_next"] - 1),
    }
    for name, fn in cases.items():
        path = variant(name, fn)
        before = sha(path)
        line = refused(run(["--resume", path, "--quiet"]), [path])
        print(f"{name}: {line}")
        assert sha(path) == before

    # Consistent by its digest (resealed) but not with its own config: r2 of the cells.
    path = variant("resealed_r2.h5", set_config(config.replace("r2 = 0.5", "r2 = 0.9")), reseal=True)
    line = refused(run(["--resume", path, "--quiet"]), [path])
    assert "does not match its own config" in line, line
    # A config that no longer parses is reported under the result file's name.
    path = variant("resealed_bad.h5", set_config(config.replace("r2 = 0.5", "r2 = oops")), reseal=True)
    line = refused(run(["--resume", path, "--quiet"]), [path + "[config]:5: key 'r2'"])
    assert "job.cfg" not in line, line
    # A status 'complete' with work left (resealed) is refused too.
    path = variant("resealed_status.h5", lambda f: digest.write_string(f, "status", "complete"), reseal=True)
    refused(run(["--resume", path, "--quiet"]), [path, "complete"])

    # The untouched file resumes (and stops again on SIGTERM).
    proc = start(["--resume", good, "--quiet"])
    time.sleep(1.0)
    code, _, err = stop(proc)
    assert code == 128 + signal.SIGTERM, (code, err)


# ---- 6. messages

def test_item6_messages_are_one_short_printable_line(work):
    e = case_text("e")
    bad = {
        "nul.cfg": b"[manipulator]\nd2 = 1\n\0\0\n",
        "utf16.cfg": e.encode("utf-16"),
        "utf16be.cfg": e.encode("utf-16-be"),
        "escape.cfg": e.replace("d2 = 1", "d2 = \x1b[31mred\x1b[0m\x07").encode(),
        "binary.cfg": bytes(range(256)) * 4,
        "latin1.cfg": e.replace("# Case", "# Caf\xe9").encode("latin-1"),
        "key.cfg": ("[manipulator]\n" + "k" * 1_000_000 + " = 1\n").encode(),
        "value.cfg": e.replace("d2 = 1", "d2 = " + "9" * 1_000_000 + "x").encode(),
        "line.cfg": ("[manipulator]\n" + "\x1b" * 100_000 + "\n").encode(),
    }
    for name, content in bad.items():
        path = write(os.path.join(work, name), content)
        line = refused(run([path, "-o", os.path.join(work, "out.h5"), "--quiet"]), [path])
        assert re.match(r"^thom_mpi: .+:\d+: ", line), line  # FILE:LINE: ...
        assert "\x1b" not in line and len(line) < 600, line[:200]
        print(f"{name}: {line[:160]}")
    assert not os.path.exists(os.path.join(work, "out.h5"))
    # Not tied to a key: still FILE:LINE: (0: the whole file), or one line for the command line.
    line = refused(run([os.path.join(work, "absent.cfg")]), ["absent.cfg:0: cannot read"])
    line = refused(run(["--frobnicate\x1b[2J"]), ["--frobnicate"])
    assert "\\x1b" in line
    line = refused(run([os.path.join(work, "nul.cfg"), "--slice", "x" * 100_000]), ["--slice"])
    cfg = write(os.path.join(work, "e.cfg"), e)
    line = refused(run([cfg, "-o", os.path.join(work, "no\nsuch\x1bdir", "out.h5")]), ["no\\x0asuch\\x1bdir"])


# ---- 7. non-regular inputs

def test_item7_non_regular_inputs_are_refused(work):
    fifo = os.path.join(work, "fifo.cfg")
    os.mkfifo(fifo)
    refused(run([fifo, "--quiet"], timeout=10), [fifo])
    refused(run(["--resume", fifo, "--quiet"], timeout=10), [fifo])
    refused(run(["--merge", os.path.join(work, "m.h5"), fifo], timeout=10), [fifo])
    refused(run(["/dev/zero", "-o", os.path.join(work, "z.h5")], timeout=10), ["/dev/zero"])
    # A FIFO as the result: renaming the result over it would replace it.
    cfg = write(os.path.join(work, "e.cfg"), case_text("e"))
    out_fifo = os.path.join(work, "out.h5")
    os.mkfifo(out_fifo)
    refused(run([cfg, "-o", out_fifo, "--quiet"], timeout=10), [out_fifo])
    assert stat.S_ISFIFO(os.stat(out_fifo).st_mode)
    # thom_report too.
    with pytest.raises(h5file.ThomFileError):
        h5file.load(fifo)


# ---- 8. values that run but mean nothing

@pytest.mark.parametrize("key, value, words", [
    ("d2", "-0.5", "must be > 0"),
    ("d3", "[-1, 2]", "must be > 0"),
    ("d4", "-0.7", "theta3 + pi"),
    ("d2", "0", "axes 1 and 2 intersect"),
    ("d3", "0", "axes 2 and 3 intersect"),
    ("d4", "0", "tip lies on joint axis 3"),
    ("d4", "[0, 1]", "tip lies on joint axis 3"),
    ("d2", "1e-400", "smallest normal double"),
    ("d2", "1e300", "[-1e6, 1e6]"),
    ("beta2", "1e300", "[-2*pi, 2*pi]"),
    ("cusp_precision", "7", "not smaller than the joint box"),
    ("node_precision", "100", "not smaller than the joint box"),
    ("theta2", "[-10, -9]", "not inside [-pi, pi]"),
    ("theta3", "[1, 1]", "no width"),
])
def test_item8_meaningless_values_are_refused(work, key, value, words):
    cfg = write(os.path.join(work, "v.cfg"), case_text("e", {key: f"{key} = {value}"}))
    t0 = time.time()
    line = refused(run([cfg, "-o", os.path.join(work, "v.h5"), "--quiet"], timeout=20), [f"key '{key}'", words])
    assert time.time() - t0 < 10
    assert not os.path.exists(os.path.join(work, "v.h5"))
    print(line)


def test_item8_sweep_values_are_refused(work):
    for text, words in ((SMALL_SWEEP.replace("verify = 1", "refine_depth = 1000"), "at most 20"),
                        (SMALL_SWEEP.replace("d3 = [1.48, 1.52] / 2", "d3 = [-1.5, 1.5] / 2"), "must be > 0"),
                        (HUGE_SWEEP.replace("/ 40000\n", "/ 100000\n"), "more than 2147483647")):
        cfg = write(os.path.join(work, "s.cfg"), text)
        refused(run([cfg, "-o", os.path.join(work, "s.h5"), "--quiet"], timeout=20), ["s.cfg:", words])


# ---- 9. thom_report checks what --resume checks

def test_item9_report_refuses_what_resume_refuses(work):
    cfg = write(os.path.join(work, "s.cfg"), SMALL_SWEEP)
    good = os.path.join(work, "good.h5")
    r = run([cfg, "-o", good, "--quiet"], timeout=120)
    assert r.returncode == 0, r.stderr
    h5file.load(good)  # the good file is accepted by both
    data = open(good, "rb").read()
    rng = random.Random(13)
    variants = {}
    # One byte changed at seeded places all over the file.
    for i in range(60):
        at = rng.randrange(len(data))
        variants[f"flip{i}_at{at}.h5"] = data[:at] + bytes([data[at] ^ (1 << rng.randrange(8))]) + data[at + 1:]
    # Edits of datasets thom_report does not show (the checkpoint, cells, balance).
    for name, dataset, value in (("cells.h5", "cells/seconds", 9.0), ("balance.h5", "balance/boxes", 7),
                                 ("sweep.h5", "sweep/seconds", 5.0), ("stats.h5", "cells/cusp_stats", 3)):
        path = os.path.join(work, name)
        shutil.copy(good, path)
        with h5py.File(path, "a") as f:
            f[dataset][0] = value
        variants[name] = open(path, "rb").read()
    disagree, refused_by_resume = [], 0
    for name, content in variants.items():
        path = write(os.path.join(work, name), content)
        resume = run(["--resume", path, "--quiet"], timeout=60)
        try:
            h5file.load(path)
            report_refuses = False
        except h5file.ThomFileError:
            report_refuses = True
        if resume.returncode == 2:
            refused_by_resume += 1
            if not report_refuses:
                disagree.append(f"{name}: --resume refuses ({resume.stderr.decode()[:200].strip()}), thom_report accepts")
        elif resume.returncode != 0:
            disagree.append(f"{name}: --resume exit status {resume.returncode}")
    print(f"{len(variants)} damaged files, {refused_by_resume} refused by --resume")
    assert refused_by_resume >= len(variants) // 4  # many bytes of an HDF5 file are free space
    assert not disagree, "\n".join(disagree)
