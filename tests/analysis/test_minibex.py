"""thom_mpi --export-minibex: the exported Minibex files are translated to Python and
evaluated at random points; the values must lie in thom's own enclosures of the same
systems (minibex_values), so a wrong expression, constant or domain fails."""

import math
import os
import re
import subprocess

import pytest

import thom_runs as runs

# Non-orthogonal (beta, r3) and interval parameters too: every branch of the model.
CONFIGS = {
    "e": runs.case_config("e"),
    "f": runs.case_config("f"),
    "skew": "[manipulator]\nd2 = 1\nd3 = 1.2\nd4 = 0.7\nr2 = 0.4\nr3 = 0.3\nbeta2 = 0.1\n"
            "beta3 = -0.2\n[search]\ntheta2 = [-2, 3]\ntheta3 = [-3, 1.5]\n",
}


def python(expr):
    """Minibex -> Python: chi(a, b, c) (b if a <= 0, else c) becomes a conditional, so that
    the branch not taken is not evaluated (it may divide by zero)."""
    start = expr.find("chi(")
    if start < 0:
        return expr
    args, depth, begin = [], 0, start + 4
    for i in range(start + 3, len(expr)):
        ch = expr[i]
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                args.append(expr[begin:i])
                break
        elif ch == "," and depth == 1:
            args.append(expr[begin:i])
            begin = i + 1
    a, b, c = (python(x) for x in args)
    return expr[:start] + f"(({b}) if ({a}) <= 0 else ({c}))" + python(expr[i + 1:])


def parse(text):
    """Sections of a Minibex file: constants (interval midpoints), variable domains,
    functions (statements, return) and constraints."""
    consts, domains, funcs, ctrs = {}, {}, {}, []
    section, current = None, None
    for raw in text.splitlines():
        line = raw.split("//")[0].strip()
        if not line:
            continue
        if line in ("Constants", "Variables", "Constraints"):
            section = line
            continue
        m = re.fullmatch(r"function (\w+)\((.*)\)", line)
        if m:
            current = funcs[m.group(1)] = {"args": [a.strip() for a in m.group(2).split(",")], "body": []}
            section = "function"
            continue
        if line == "end":
            section = None if section == "function" else "done"
            continue
        assert line.endswith(";"), raw
        line = line[:-1]
        if section == "Constants":
            name, expr = (x.strip() for x in line.split("=", 1))
            consts[name] = interval_mid(expr, consts)
        elif section == "Variables":
            m = re.fullmatch(r"(\w+) in \[(\S+), (\S+)\]", line)
            domains[m.group(1)] = (float(m.group(2)), float(m.group(3)))
        elif section == "function":
            current["body"].append(line)
        elif section == "Constraints":
            ctrs.append(line)
        else:
            raise AssertionError(f"unexpected line {raw!r}")
    return consts, domains, funcs, ctrs


def interval_mid(expr, env):
    m = re.fullmatch(r"\[(\S+), (\S+)\]", expr)
    if m:
        return (float(m.group(1)) + float(m.group(2))) / 2
    return eval(expr, vars(math), dict(env))


def evaluate(func, consts, values):
    env = dict(consts, **dict(zip(func["args"], values)))
    for stmt in func["body"]:
        if stmt.startswith("return "):
            return eval(python(stmt[len("return "):]), vars(math), env)
        name, expr = (x.strip() for x in stmt.split("=", 1))
        env[name] = eval(python(expr), vars(math), env)
    raise AssertionError("no return")


@pytest.mark.parametrize("name", sorted(CONFIGS))
def test_exported_systems_evaluate_as_thom(name):
    d = os.path.join(runs.WORK, f"minibex_{name}")
    os.makedirs(d, exist_ok=True)
    cfg = os.path.join(d, f"{name}.cfg")
    with open(cfg, "w") as f:
        f.write(CONFIGS[name])
    r = subprocess.run([runs.THOM_MPI, "--export-minibex", d, cfg], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    paths = r.stdout.split()
    assert [os.path.basename(p) for p in paths] == [f"{name}_cusp.mbx", f"{name}_ball.mbx"]
    systems = {}
    for kind, path in zip(("cusp", "ball"), paths):
        consts, domains, funcs, ctrs = parse(open(path).read())
        assert len(funcs) == len(ctrs) == {"cusp": 2, "ball": 4}[kind]
        systems[kind] = (consts, domains, funcs)
    consts, domains, _ = systems["cusp"]
    # The joint box is the config's (lo, hi are its decimals' outward doubles).
    cfg_box = {"theta2": (-3.1415, 3.1415), "theta3": (-3.1415, 3.1415)}
    if name == "skew":
        cfg_box = {"theta2": (-2, 3), "theta3": (-3, 1.5)}
    for var, (lo, hi) in cfg_box.items():
        assert domains[var] == pytest.approx((lo, hi), abs=1e-15)
    assert set(systems["ball"][1]) == {"m2", "m3", "r", "phi"}

    out = subprocess.run([os.environ["MINIBEX_VALUES"], cfg, "40", "7"], capture_output=True,
                         text=True, check=True, timeout=60).stdout.splitlines()
    checked = {"cusp": 0, "ball": 0}
    for line in out:
        kind, *numbers = line.split()
        numbers = [float(x) for x in numbers]
        n = {"cusp": 2, "ball": 4}[kind]
        point, bounds = numbers[:n], numbers[n:]
        consts, _, funcs = systems[kind]
        for i in range(n):
            value = evaluate(funcs[f"{kind}{i + 1}"], consts, point)
            lo, hi = bounds[2 * i], bounds[2 * i + 1]
            # Python evaluates at the parameters' midpoints in doubles; thom encloses all.
            tol = 1e-9 * (1 + abs(lo) + abs(hi))
            assert lo - tol <= value <= hi + tol, (kind, i, point, value, lo, hi)
        checked[kind] += 1
    assert checked == {"cusp": 40, "ball": 40}
