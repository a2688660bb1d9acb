"""thom_report: figures and tables of one thom result file.

Bad input is reported as one line 'thom_report: FILE: reason' with exit status 2.
"""

import argparse
import os
import sys

from . import collision, figures, sweep_map, tables
from .h5file import ThomFileError, load

PROG = "thom_report"


def report(path, out_dir, posture=None, theta1=None, sections=()):
    """Writes every figure and table of `path` into out_dir; returns the paths."""
    result = load(path)
    stem = os.path.join(out_dir, result.name)
    written = []
    if result.is_sweep:
        if not sections:
            written += figures.save(sweep_map.sweep_figure(result), f"{stem}_sweep_map")
        for section in sections:  # one map per --section
            tag = "_".join(f"{n}_{v:g}" for n, v in section.items())
            written += figures.save(sweep_map.sweep_figure(result, section), f"{stem}_sweep_map_{tag}")
        regions = sweep_map.region_table(result)
        written += regions.write(f"{stem}_regions")
        print(regions.to_markdown())
    else:
        written += figures.save(figures.case_figure(result), f"{stem}_fig2")
        analysis = collision.read(path)
        if analysis is not None:
            written += figures.save(collision.joint_figure(result, analysis, theta1), f"{stem}_collision")
            written += figures.save(collision.robot_figure(result, analysis, posture), f"{stem}_robot")
    written += tables.summary_table(result).write(f"{stem}_table2")
    roots = tables.roots_table(result)
    written += _write_text(f"{stem}_roots.md", tables.roots_markdown(roots))
    written += _write_text(f"{stem}_roots.csv", roots.to_csv())
    return written


def _write_text(path, text):
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(text)
    return [path]


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog=PROG, description="Fig. 2, Table-2-like tables and sweep maps of a thom result file.")
    parser.add_argument("file", metavar="OUTPUT.h5", help="result file written by thom_mpi")
    parser.add_argument("-o", dest="out_dir", metavar="DIR", default=".",
                        help="folder for the figures and tables (default: current folder)")
    parser.add_argument("--posture", metavar="T1,T2,T3", default=None,
                        help="joint point of the robot picture (default: the posture-change certificate)")
    parser.add_argument("--theta1", metavar="T", type=float, default=None,
                        help="theta1 of the slice of a 3-D collision paving")
    parser.add_argument("--section", metavar="NAME=VALUE", action="append", default=[],
                        help="a sweep of more than two parameters: the map of the cells whose NAME range "
                             "holds VALUE (repeatable: one map each; default: the middle of each extra range)")
    args = parser.parse_args(argv)
    sections = []
    for text in args.section:
        try:
            name, value = text.split("=")
            sections.append({name.strip(): float(value)})
        except ValueError:
            return _fail(text, "--section expects NAME=VALUE, e.g. r2=0.5")
    posture = None
    if args.posture is not None:
        try:
            posture = tuple(float(v) for v in args.posture.split(","))
            if len(posture) != 3:
                raise ValueError
        except ValueError:
            return _fail(args.posture, "--posture expects three numbers T1,T2,T3")
    try:
        os.makedirs(args.out_dir, exist_ok=True)
    except OSError as e:
        return _fail(args.out_dir, f"cannot create output folder ({e.strerror or e})")
    try:
        for path in report(args.file, args.out_dir, posture, args.theta1, sections):
            print(path)
    except ThomFileError as e:
        return _fail(e.path, e.reason)
    except ValueError as e:  # a --section naming no swept parameter
        return _fail(args.file, str(e))
    except OSError as e:  # writing the outputs
        return _fail(e.filename or args.out_dir, f"cannot write ({e.strerror or e})")
    except Exception as e:  # a bug of this tool, still reported on one line
        return _fail(args.file, f"internal error: {type(e).__name__}: {' '.join(str(e).split())}", 1)
    return 0


def _fail(path, reason, status=2):
    print(f"{PROG}: {path}: {reason}", file=sys.stderr)
    return status
