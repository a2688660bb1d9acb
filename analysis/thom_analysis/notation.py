"""How parameters, intervals and angles are written in figures and tables (the paper's
notation: [p] is the smallest interval containing the decimal p)."""

import numpy as np

from .h5file import PARAMETER_NAMES

_SYMBOLS = {"d2": r"d_2", "d3": r"d_3", "d4": r"d_4", "r2": r"r_2", "r3": r"r_3",
            "beta2": r"\beta_2", "beta3": r"\beta_3"}


def symbol(name):
    """Mathtext for a parameter name: 'beta2' -> '$\\beta_2$'."""
    return f"${_SYMBOLS.get(name, name)}$"


def number(x):
    """Shortest decimal that reads back as the double x."""
    return np.format_float_positional(float(x), trim="-")


def interval(lo, hi):
    """'1.5' for a point, '[0.7]' for the tightest interval around a decimal that is not
    a double, '[2, 2.001]' otherwise."""
    lo, hi = float(lo), float(hi)
    if lo == hi:
        return number(lo)
    if np.nextafter(lo, np.inf) == hi:
        for digits in range(1, 18):
            text = f"{(lo + hi) / 2:.{digits}g}"
            if lo <= float(text) <= hi:
                return f"[{text}]"
    return f"[{number(lo)}, {number(hi)}]"


def parameters_title(parameters, skip=()):
    """'$d_2$ = 1, $d_3$ = 1.5, ...'; the twist offsets only when not zero, and the
    parameters named in `skip` (swept ones) left out."""
    parts = []
    for name, (lo, hi) in zip(PARAMETER_NAMES, parameters):
        if name in skip or (name.startswith("beta") and lo == hi == 0.0):
            continue
        parts.append(f"{symbol(name)} = {interval(lo, hi)}")
    return ", ".join(parts)


def pi_ticks(lo, hi):
    """Tick positions and labels at multiples of pi/2 inside [lo, hi]."""
    names = {-4: r"$-2\pi$", -3: r"$-3\pi/2$", -2: r"$-\pi$", -1: r"$-\pi/2$", 0: "0",
             1: r"$\pi/2$", 2: r"$\pi$", 3: r"$3\pi/2$", 4: r"$2\pi$"}
    ks = [k for k in range(-4, 5) if lo - 1e-3 <= k * np.pi / 2 <= hi + 1e-3]
    return [k * np.pi / 2 for k in ks], [names[k] for k in ks]
