"""Tables of a result file: a Table-2-like run summary (the paper's Table 2: per search
its precision, what it found, indeterminate boxes and time) and the certified roots
with their joint and workspace coordinates. Markdown for reading, CSV for machines
(CSV numbers are full-precision doubles)."""

import csv
import io

import numpy as np

from . import notation


class Table:
    def __init__(self, columns, rows, title=""):
        self.columns = list(columns)
        self.rows = [list(r) for r in rows]
        self.title = title

    def column(self, name):
        i = self.columns.index(name)
        return [r[i] for r in self.rows]

    def to_csv(self):
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(self.columns)
        for row in self.rows:
            writer.writerow([_csv_cell(v) for v in row])
        return out.getvalue()

    def to_markdown(self):
        cells = [[_md_cell(v) for v in r] for r in self.rows]
        lines = [f"**{self.title}**", ""] if self.title else []
        lines.append("| " + " | ".join(self.columns) + " |")
        lines.append("|" + "|".join("---" for _ in self.columns) + "|")
        lines += ["| " + " | ".join(r) + " |" for r in cells]
        return "\n".join(lines) + "\n"

    def write(self, stem):
        """Writes <stem>.md and <stem>.csv; returns the paths."""
        paths = [f"{stem}.md", f"{stem}.csv"]
        with open(paths[0], "w", encoding="utf-8") as f:
            f.write(self.to_markdown())
        with open(paths[1], "w", encoding="utf-8", newline="") as f:
            f.write(self.to_csv())
        return paths


def _csv_cell(v):
    if isinstance(v, float):
        return repr(v)
    return "" if v is None else str(v)


def _md_cell(v):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


SUMMARY_COLUMNS = [
    "case", "status", "ranks",
    "cusp precision", "cusps", "cusp indeterminate", "cusps proved", "cusp seconds",
    "node precision", "nodes", "node indeterminate", "pair indeterminate", "nodes proved",
    "node seconds",
    "wall seconds", "cusp boxes", "node boxes",
]


def summary_table(result):
    """One row like a line of the paper's Table 2 (counts over all cells of a sweep)."""
    a = result.attrs
    optional = (lambda key: int(a[key]) if key in a else None)

    def count(found, k):  # a single case whose search did not run has no count
        if result.searched is None or result.searched[k] not in (0, 4):
            return len(found)
        return "not searched" + (" (may straddle the onset of internal motion)" if result.searched[k] == 4 else "")
    row = [
        result.name, a["status"], int(a["ranks"]),
        float(a["cusp_precision"]), count(result.cusps.joint, 0), len(result.indeterminate.cusp),
        bool(a["cusps_proved"]), float(a["cusp_seconds"]),
        float(a["node_precision"]), count(result.nodes.joint, 1), len(result.indeterminate.node),
        len(result.indeterminate.pair), bool(a["nodes_proved"]), float(a["node_seconds"]),
        float(a["wall_seconds"]), optional("cusp_boxes"), optional("node_boxes"),
    ]
    title = f"{result.name}: {_plain(notation.parameters_title(result.parameters))}"
    return Table(SUMMARY_COLUMNS, [row], title=title)


ROOT_COLUMNS = ["cell", "root", "image",
                "theta2 lo", "theta2 hi", "theta3 lo", "theta3 hi",
                "rho2 lo", "rho2 hi", "rho", "z lo", "z hi"]


def roots_table(result):
    """One row per cusp c_i (image C_i) and per node point n_i, n_i' (image N_i). rho is
    sqrt of the midpoint of rho^2."""
    rows = []
    for i, (j, w, c) in enumerate(zip(result.cusps.joint, result.cusps.workspace,
                                      result.cusps.cell), start=1):
        rows.append(_root_row(int(c), f"c{i}", f"C{i}", j, w))
    for i, (pair, w, c) in enumerate(zip(result.nodes.joint, result.nodes.workspace,
                                         result.nodes.cell), start=1):
        rows.append(_root_row(int(c), f"n{i}", f"N{i}", pair[0], w))
        rows.append(_root_row(int(c), f"n{i}'", f"N{i}", pair[1], w))
    return Table(ROOT_COLUMNS, rows, title=f"{result.name}: certified cusps and nodes")


def _root_row(cell, name, image, joint, workspace):
    rho = float(np.sqrt(max(workspace[0].mean(), 0.0)))
    return [cell, name, image, *map(float, joint.ravel()), float(workspace[0, 0]),
            float(workspace[0, 1]), rho, float(workspace[1, 0]), float(workspace[1, 1])]


def roots_markdown(table):
    """The roots table for reading: midpoints to 12 digits and the enclosure width."""
    cols = ["cell", "root", "image", "theta2", "theta3", "rho^2", "rho", "z", "max width"]
    rows = []
    for r in table.rows:
        d = dict(zip(table.columns, r))
        widths = [d["theta2 hi"] - d["theta2 lo"], d["theta3 hi"] - d["theta3 lo"],
                  d["rho2 hi"] - d["rho2 lo"], d["z hi"] - d["z lo"]]
        rows.append([d["cell"], d["root"], d["image"],
                     f"{(d['theta2 lo'] + d['theta2 hi']) / 2:.12g}",
                     f"{(d['theta3 lo'] + d['theta3 hi']) / 2:.12g}",
                     f"{(d['rho2 lo'] + d['rho2 hi']) / 2:.12g}", f"{d['rho']:.12g}",
                     f"{(d['z lo'] + d['z hi']) / 2:.12g}", f"{max(widths):.2g}"])
    return Table(cols, rows, title=table.title).to_markdown()


def _plain(title):
    """Mathtext title -> plain text for tables."""
    return (title.replace("$", "").replace("\\beta_", "beta").replace("_", ""))
