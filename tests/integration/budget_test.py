#!/usr/bin/python3
"""Bounded work units (issue 11): a run whose units are cut at a small [search]
item_budget gives exactly the result of a run without budget, serially and with 1 and 3
workers, and the cuts happened. Jobs: a robot on which one item dominates (budget_case.cfg)
and the rank test's sweep (sweep_ranks.cfg, cells handed out whole and cut). Every result
dataset and count attribute compared (compare_results.py; the config text and path aside:
they hold the budget), the undecided-box tables also row for row (they are written in a canonical
order), and the work counts: more items run with the budget than without (cut items
come back as new ones).

usage: budget_test.py THOM_MPI MPIEXEC CASE_CFG SWEEP_CFG WORKDIR"""
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "resume"))
import compare_results  # noqa: E402
import jobs  # noqa: E402  (sets the Open MPI root variables)

TIMEOUT = 300
BUDGET = 300  # boxes: the case's large items (thousands of boxes) and the sweep's cells are cut
ORDERED = ["indeterminate/cusp", "indeterminate/cusp_reason", "indeterminate/node", "indeterminate/pair"]


def with_budget(src, dest, budget):
    text = open(src).read()
    text = re.sub(r"^\[search\]\n", f"[search]\nitem_budget = {budget}\n", text, count=1, flags=re.M)
    if "item_budget" not in text:
        raise jobs.TestFailure(f"{src}: no [search] section to put item_budget in")
    with open(dest, "w") as f:
        f.write(text)
    return dest


def run(cmd, log):
    with open(log, "w") as f:
        code = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=TIMEOUT).returncode
    if code != 0:
        raise jobs.TestFailure(f"{' '.join(cmd)}: exit status {code}; log {log}:\n{open(log).read()[-2000:]}")


def units(path):
    with h5py.File(path, "r") as f:
        return int(f["balance/items"][()].sum())


def job(thom, mpiexec, cfg, name, workdir):
    plain = with_budget(cfg, os.path.join(workdir, f"{name}_nobudget.cfg"), 0)
    cut = with_budget(cfg, os.path.join(workdir, f"{name}_budget.cfg"), BUDGET)
    reference = os.path.join(workdir, f"{name}_nobudget.h5")
    run([thom, plain, "-o", reference, "--quiet"], reference + ".log")
    outs = []
    for label, prefix in (("serial", []), ("np2", [mpiexec, "-np", "2"]),
                          ("np4", [mpiexec, "--oversubscribe", "-np", "4"])):
        out = os.path.join(workdir, f"{name}_budget_{label}.h5")
        run(prefix + [thom, cut, "-o", out, "--quiet"], out + ".log")
        outs.append(out)
    problems = []
    if compare_results.main_with([reference] + outs, ignore=("config", "config_path")) != 0:
        problems.append(f"{name}: a run with item_budget = {BUDGET} differs from the run without budget")
    with h5py.File(reference, "r") as f:
        want = {k: f[k][()] for k in ORDERED}
    for out in outs:
        with h5py.File(out, "r") as f:
            for k in ORDERED:
                if not np.array_equal(f[k][()], want[k]):
                    problems.append(f"{out}: /{k} not in the reference's order")
    n0, n1 = units(reference), units(outs[0])
    print(f"{name}: {n0} items run without budget, {n1} serially with item_budget = {BUDGET}")
    if n1 <= n0:
        problems.append(f"{name}: no unit was cut at item_budget = {BUDGET} ({n1} items run, {n0} without budget)")
    return problems


def main():
    if len(sys.argv) != 6:
        print(__doc__)
        return 2
    thom, mpiexec, case, sweep, workdir = sys.argv[1:]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    try:
        problems = job(thom, mpiexec, case, "case", workdir) + job(thom, mpiexec, sweep, "sweep", workdir)
    except (jobs.TestFailure, subprocess.TimeoutExpired) as e:
        problems = [str(e)]
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
