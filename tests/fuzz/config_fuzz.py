#!/usr/bin/python3
"""Seeded config fuzzer (issue 13). Mutations of the example configs — values swapped for
odd numbers, intervals, words; lines deleted, doubled, swapped; keys and sections
renamed; bytes inserted (NUL, ESC, 0xff), files truncated, re-encoded as UTF-16, keys and
values a hundred thousand bytes long — are checked two ways:

- all of them through thom's own checks (config_check: load_config and check_output, as
  thom_mpi CONFIG -o OUTPUT does before any run), in-process: no crash (nothing thrown
  but a ConfigError or a FileError), every refusal one short printable line
  `CONFIG:LINE: ...` (or `OUTPUT: ...`), the output untouched (an existing file unchanged,
  a missing one not created, no temporary left);
- a seeded sample of them through thom_mpi itself, each given a second before SIGTERM:
  exit status 0, 2 or 3 (3: a verification disagreement) when it ends by itself, 143
  within a few seconds of SIGTERM, never a signal death; status 2 with exactly one line
  `thom_mpi: ...` and the output untouched; a complete or interrupted result file whose
  content digest verifies otherwise.

The same seed gives the same mutations. Exit status 0 when nothing is wrong, 1 otherwise
(each problem printed with the mutation that caused it, its file kept under --work).

usage: config_fuzz.py --check CONFIG_CHECK --thom THOM_MPI --work DIR --analysis DIR
                      [--seed N] [--mutations N] [--runs N] SEED.cfg...
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

NUMBERS = ["0", "-0", "1", "-1", "0.5", "-0.5", "2", "1e-400", "1e400", "1e300", "-1e300", "1e-300",
           "5e-324", "2.2250738585072014e-308", "1e-320", "nan", "inf", "-inf", "0x1p3", "1e", ".", "-", "+1",
           "1.", ".5", "3.14159265358979324", "6.2831853", "7", "100", "1e6", "1e7", "1e-9", "2.5e-10",
           "123456789012345678901234567890", "0." + "1" * 400, "1,5", "1 5", "1e+308", "-1e-308"]
INTERVALS = ["[0, 1]", "[1, 0]", "[-1, 1]", "[ ]", "[]", "[1]", "[1,2,3]", "[-1e300, 1e300]", "[0.5, 3] / 4",
             "[0.5, 3] / 0", "[0.5, 3] / 100000", "[0.5, 3] / -1", "[0.5, 3] / 1e3", "[-3.1415, 3.1415]",
             "[-3.14159265358979324, 3.14159265358979324]", "[-10, -9]", "[1, 1]", "[0.7, 0.70000000000000001]",
             "[2, 1] / 2", "[0, 0]", "[1e-400, 1]", "[0.2, 1e6]", "[0.1, 0.2", "0.1, 0.2]", "[0.5, 3] / 2 / 2",
             "[0.5, 3] / 40000", "[-0.1, 0.1]", "[3, 3.2]"]
WORDS = ["yes", "no", "YES", "true", "krawczyk", "hansen-sengupta", "#", ";", "=", "[search]", "\0",
         "\x1b[31m", "caf\u00e9", "\xff", "\t", "\r", "/dev/null", "../x.h5", "\u202e"]
KEYS = ["d2", "d3", "d4", "r2", "r3", "beta2", "beta3", "theta2", "theta3", "cusp_precision", "node_precision", "floor",
        "band_width", "newton", "cusps", "nodes", "singular_set_precision", "file", "flush_seconds",
        "checkpoint_seconds", "refine_depth", "verify", "D2", "d5", "precision", "Cusps", "", " ", "d2 d3"]
SECTIONS = ["[manipulator]", "[search]", "[output]", "[sweep]", "[Search]", "[collision]", "[", "[]",
            "[ search ]", "[[sweep]]", "manipulator]"]
BYTES = [b"\0", b"\x1b", b"\xff", b"\xfe", b"\r", b"\t", b"=", b"[", b"]", b"#", b";", b"\x7f", b"\xc3",
         b"\xe2\x80\xae", b"\n", b"\\"]

# A refusal: one line naming the config and its line, or the output.
LINE_LIMIT = 1200


def cheap(text):
    """A seed made quick to search: coarse precisions, no output file of its own."""
    out, section = [], ""
    for line in text.splitlines():
        key = line.split("=")[0].strip()
        if line.startswith("["):
            section = line.strip()
        if key == "file" or (section == "[search]" and key in ("cusp_precision", "node_precision")):
            continue
        out.append(line)
        if line.strip() == "[search]":
            out += ["cusp_precision = 1e-2", "node_precision = 1e-2"]
    if "[search]" not in text:
        out += ["[search]", "cusp_precision = 1e-2", "node_precision = 1e-2"]
    return ("\n".join(out) + "\n").encode()


class Mutator:
    def __init__(self, rng):
        self.r = rng

    def value(self):
        pool = self.r.choice([NUMBERS, NUMBERS, INTERVALS, WORDS])
        return self.r.choice(pool)

    def mutate(self, data):
        for _ in range(self.r.choice([1, 1, 1, 2, 2, 3])):
            data = self.r.choice(self.OPERATORS)(self, data)
        return data

    def lines(self, data):
        return data.split(b"\n")

    def pick(self, lines, with_value=False):
        idx = [i for i, l in enumerate(lines) if not with_value or b"=" in l]
        return self.r.choice(idx) if idx else None

    def set_value(self, data):
        lines = self.lines(data)
        i = self.pick(lines, True)
        if i is None:
            return data
        key = lines[i].split(b"=")[0]
        lines[i] = key + b"= " + self.value().encode("utf-8", "surrogateescape")
        return b"\n".join(lines)

    def scale_number(self, data):
        nums = list(re.finditer(rb"-?\d+(\.\d+)?(e-?\d+)?", data))
        if not nums:
            return data
        m = self.r.choice(nums)
        new = self.r.choice([b"-" + m.group(), m.group() + b"e300", m.group() + b"e-300", b"0", m.group() * 3,
                             m.group() + b"00000000000000000001", b"1" + m.group()])
        return data[:m.start()] + new + data[m.end():]

    def delete_line(self, data):
        lines = self.lines(data)
        if len(lines) > 1:
            del lines[self.r.randrange(len(lines))]
        return b"\n".join(lines)

    def duplicate_line(self, data):
        lines = self.lines(data)
        i = self.r.randrange(len(lines))
        lines.insert(self.r.randrange(len(lines) + 1), lines[i])
        return b"\n".join(lines)

    def swap_lines(self, data):
        lines = self.lines(data)
        i, j = self.r.randrange(len(lines)), self.r.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
        return b"\n".join(lines)

    def insert_key(self, data):
        lines = self.lines(data)
        line = f"{self.r.choice(KEYS)} = {self.value()}".encode("utf-8", "surrogateescape")
        lines.insert(self.r.randrange(len(lines) + 1), line)
        return b"\n".join(lines)

    def rename_key(self, data):
        lines = self.lines(data)
        i = self.pick(lines, True)
        if i is None:
            return data
        key, _, value = lines[i].partition(b"=")
        new = self.r.choice([key.upper(), key + b"x", key[:-2], self.r.choice(KEYS).encode() + b" "])
        lines[i] = new + b"=" + value
        return b"\n".join(lines)

    def section(self, data):
        lines = self.lines(data)
        heads = [i for i, l in enumerate(lines) if l.startswith(b"[")]
        sec = self.r.choice(SECTIONS).encode()
        if heads and self.r.random() < 0.6:
            lines[self.r.choice(heads)] = sec
        else:
            lines.insert(self.r.randrange(len(lines) + 1), sec)
        return b"\n".join(lines)

    def insert_bytes(self, data):
        at = self.r.randrange(len(data) + 1)
        return data[:at] + b"".join(self.r.choice(BYTES) for _ in range(self.r.randint(1, 4))) + data[at:]

    def flip_byte(self, data):
        if not data:
            return data
        at = self.r.randrange(len(data))
        return data[:at] + bytes([data[at] ^ (1 << self.r.randrange(8))]) + data[at + 1:]

    def truncate(self, data):
        return data[:self.r.randrange(len(data) + 1)]

    def encode(self, data):
        text = data.decode("utf-8", "replace")
        return self.r.choice([text.encode("utf-16"), text.encode("utf-16-le"), b"\xef\xbb\xbf" + data,
                              data.replace(b"\n", b"\r\n"), data.replace(b"\n", b"\r")])

    def long(self, data):
        lines = self.lines(data)
        n = self.r.choice([1000, 100_000])
        blob = self.r.choice([b"k" * n, b"9" * n, b"\x1b" * n, b"[" + b"1," * (n // 2) + b"]"])
        where = self.r.choice(["key", "value", "line"])
        line = blob + b" = 1" if where == "key" else b"d2 = " + blob if where == "value" else blob
        lines.insert(self.r.randrange(len(lines) + 1), line)
        return b"\n".join(lines)

    OPERATORS = [set_value, set_value, set_value, scale_number, scale_number, delete_line, duplicate_line,
                 swap_lines, insert_key, insert_key, rename_key, section, insert_bytes, flip_byte, truncate,
                 encode, long]


def snapshot(d):
    """Names, sizes, bytes and mtimes of a folder's files."""
    out = {}
    for name in sorted(os.listdir(d)):
        p = os.path.join(d, name)
        st = os.stat(p)
        out[name] = (st.st_size, st.st_mtime_ns, open(p, "rb").read())
    return out


def check_refusal(message, config, output):
    """Problems with a one-line refusal (bytes, without the 'thom_mpi: ' prefix)."""
    problems = []
    if b"\n" in message or b"\r" in message:
        problems.append("more than one line")
    if not all(32 <= b < 127 for b in message):
        problems.append("unprintable bytes")
    if len(message) > LINE_LIMIT:
        problems.append(f"a line of {len(message)} bytes")
    text = message.decode("latin-1")
    if not (re.match(re.escape(config) + r":\d+: \S", text) or text.startswith(output + ": ")):
        problems.append("not in the form CONFIG:LINE: ... or OUTPUT: ...")
    return problems


def in_process(check, jobs):
    """Runs config_check on [(config, output)]; returns [(kind, message bytes)]."""
    feed = "".join(f"{c}\t{o}\n" for c, o in jobs).encode()
    r = subprocess.run([check], input=feed, capture_output=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"config_check exit status {r.returncode}: {r.stderr[-2000:]!r}")
    out, results, pos = r.stdout, [], 0
    while pos < len(out):
        end = out.index(b"\n", pos)
        head = out[pos:end].decode()
        if head == "ok":
            results.append(("ok", b""))
            pos = end + 1
            continue
        kind, n = head.split()
        msg = out[end + 1:end + 1 + int(n)]
        results.append((kind, msg))
        pos = end + 1 + int(n) + 1
    if len(results) != len(jobs):
        raise RuntimeError(f"config_check answered {len(results)} of {len(jobs)} configs")
    return results


def end_to_end(thom, config, output, digest_of):
    """thom_mpi CONFIG -o OUTPUT, SIGTERM after a second; returns (problems, outcome)."""
    folder = os.path.dirname(output)
    before = snapshot(folder)
    proc = subprocess.Popen([thom, config, "-o", output, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    signalled = False
    # 5 s; more for the sanitizer build (.ci/sanitizers), several times slower.
    grace = float(os.environ.get("THOM_SIGTERM_GRACE", "5"))
    try:
        out, err = proc.communicate(timeout=1.0)
    except subprocess.TimeoutExpired:
        signalled, t0 = True, time.time()
        proc.send_signal(signal.SIGTERM)
        try:
            out, err = proc.communicate(timeout=grace)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            return [f"still running {grace:g} s after SIGTERM"], "hang"
        stop_seconds = time.time() - t0
    code, problems = proc.returncode, []
    for bad in (b"terminate called", b"Sanitizer", b"runtime error", b"Traceback", b"Aborted"):
        if bad in err or bad in out:
            problems.append(f"{bad.decode()!r} in the output")
    if code < 0:
        # SIGTERM before the handlers exist (thom still checking its input, on a loaded
        # machine) ends it at once, which is right as long as nothing was written.
        if signalled and -code == signal.SIGTERM and snapshot(folder) == before:
            return problems, "stopped before starting"
        return problems + [f"killed by signal {-code}"], "signal"
    if signalled and code not in (128 + signal.SIGTERM, 0, 2, 3):
        problems.append(f"exit status {code} after SIGTERM")
    elif not signalled and code not in (0, 2, 3):
        problems.append(f"exit status {code}")
    if code == 2:
        lines = err.split(b"\n")
        if len(lines) != 2 or lines[1] != b"" or not lines[0].startswith(b"thom_mpi: "):
            problems.append(f"status 2 with stderr {err[:300]!r}")
        else:
            problems += check_refusal(lines[0][len(b"thom_mpi: "):], config, output)
        if snapshot(folder) != before:
            problems.append("refused, but the output folder changed")
        return problems, "refused"
    expected = "interrupted" if code == 128 + signal.SIGTERM else "complete"
    # Prompt: 3 s in the plain build (grace 5 s), in proportion for the sanitizer build.
    if code == 128 + signal.SIGTERM and stop_seconds > 0.6 * grace:
        problems.append(f"{stop_seconds:.1f} s to stop after SIGTERM")
    try:
        status, ok = digest_of(output)
        if status != expected or not ok:
            problems.append(f"result file status {status!r} (expected {expected!r}), digest {'ok' if ok else 'wrong'}")
    except Exception as e:  # noqa: BLE001 (any failure to read is the problem)
        problems.append(f"result file unreadable: {' '.join(str(e).split())[:200]}")
    leftovers = [n for n in os.listdir(folder) if ".tmp-" in n]
    if leftovers:
        problems.append(f"temporary files left: {leftovers}")
    return problems, expected


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", required=True)
    ap.add_argument("--thom", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--analysis", required=True)
    ap.add_argument("--seed", type=int, default=13)
    ap.add_argument("--mutations", type=int, default=2500)
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("seeds", nargs="+")
    a = ap.parse_args()
    sys.path.insert(0, a.analysis)
    import h5py
    from thom_analysis import digest

    def digest_of(path):
        with h5py.File(path, "r") as f:
            status = f.attrs["status"]
            status = status.decode() if isinstance(status, bytes) else status
            return status, digest.content_digest(f) == digest.stored_digest(f)

    if os.getuid() == 0:
        os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    os.environ["HDF5_USE_FILE_LOCKING"] = "FALSE"
    t_start = time.time()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    rng = random.Random(a.seed)
    mutator = Mutator(rng)
    seeds = [cheap(open(p, encoding="utf-8").read()) for p in sorted(a.seeds)]

    # ---- every mutation through thom's checks, in-process
    jobs, sentinels = [], {}
    for i in range(a.mutations):
        folder = os.path.join(a.work, f"m{i:05d}")
        os.makedirs(folder)
        config = os.path.join(folder, "job.cfg")
        with open(config, "wb") as f:
            f.write(mutator.mutate(rng.choice(seeds)))
        output = os.path.join(folder, "out.h5")
        if i % 3 == 0:  # an existing result file must survive a refusal untouched
            with open(output, "wb") as f:
                f.write(b"previous result %d" % i)
        jobs.append((config, output))
        sentinels[folder] = snapshot(folder)
    results = in_process(a.check, jobs)
    problems, kinds = [], {"ok": 0, "refused": 0}
    for (config, output), (kind, message) in zip(jobs, results):
        folder = os.path.dirname(config)
        found = []
        if kind == "crash":
            found.append(message.decode("latin-1")[:300])
        elif kind == "refused":
            found += check_refusal(message, config, output)
        kinds[kind] = kinds.get(kind, 0) + 1
        if snapshot(folder) != sentinels[folder]:
            found.append("the output folder changed")
        problems += [f"{config}: {p} [{message[:200]!r}]" for p in found]
    t_check = time.time() - t_start
    print(f"{a.mutations} mutations through thom's checks in {t_check:.1f} s: {kinds['ok']} accepted, "
          f"{kinds['refused']} refused, {len(problems)} problems")

    # ---- a seeded sample through thom_mpi (accepted and refused ones alike)
    order = list(range(a.mutations))
    random.Random(a.seed + 1).shuffle(order)
    accepted = [i for i in order if results[i][0] == "ok"]
    refused = [i for i in order if results[i][0] != "ok"]
    sample = accepted[: a.runs * 2 // 3] + refused[: a.runs - min(len(accepted), a.runs * 2 // 3)]
    outcomes = {}
    for i in sample:
        config, output = jobs[i]
        found, outcome = end_to_end(a.thom, config, output, digest_of)
        outcomes[outcome] = outcomes.get(outcome, 0) + 1
        problems += [f"{config} (thom_mpi): {p}" for p in found]
        if outcome == "refused" and results[i][0] == "ok":
            problems.append(f"{config}: thom_mpi refused what its checks accepted")
    print(f"{len(sample)} of them run by thom_mpi in {time.time() - t_start - t_check:.1f} s: " +
          ", ".join(f"{n} {k}" for k, n in sorted(outcomes.items())))
    for p in problems:
        print("FAIL:", p)
    print(f"total {time.time() - t_start:.1f} s")
    if not problems:  # keep the files of failures only
        shutil.rmtree(a.work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
