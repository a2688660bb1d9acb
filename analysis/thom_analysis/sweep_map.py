"""Classification map of a parameter sweep: the leaf cells of the refinement tree (status
not 'refined') over the first two swept parameters, coloured by their proved
(cusps, nodes) pair; boundary leaves hatched (certified ones — two designs inside proved
with different classes — apart from unexplained ones), undecided cells cross-hatched,
cells where every robot has internal motion marked. One swept parameter gives a 1-D
strip. The region table merges proved cells of one class that share an edge into
regions."""

import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from . import notation
from .h5file import BOUNDARY, PROVED, REFINED, UNDECIDED
from .tables import Table

CERTIFIED = "certified"  # a boundary leaf with two proved designs of different classes, or the onset
GIDS = {PROVED: "sweep-cells-proved", BOUNDARY: "sweep-cells-boundary", CERTIFIED: "sweep-cells-certified",
        UNDECIDED: "sweep-cells-undecided", "internal_motion": "sweep-internal-motion"}
HATCH = {CERTIFIED: "////", BOUNDARY: "..", UNDECIDED: "xx"}
STATUS_NAME = {PROVED: "proved", CERTIFIED: "certified boundary", BOUNDARY: "boundary, unexplained",
               UNDECIDED: "undecided"}


def kind_of(sweep, c):
    """PROVED, CERTIFIED, BOUNDARY (unexplained or without witnesses) or UNDECIDED."""
    status = int(sweep.status[c])
    if status == BOUNDARY and int(sweep.boundary[c]) in (0, 4):  # two designs, or the onset
        return CERTIFIED
    return status


def regions(sweep, cells):
    """Connected components of `cells` (leaves of one class): two cells touch when they
    share an edge (or face) of positive measure."""
    lo, hi = sweep.params[cells, :, 0], sweep.params[cells, :, 1]
    n, dims = len(cells), sweep.params.shape[1]
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    tol = 1e-12
    for i in range(n):
        overlap = np.minimum(hi[i], hi) - np.maximum(lo[i], lo)  # [n, dims]
        touching = (np.abs(overlap) <= tol)
        positive = overlap > tol
        # adjacent: touching along exactly one axis, overlapping along the others
        adjacent = (touching.sum(axis=1) == 1) & (positive.sum(axis=1) == dims - 1)
        for j in np.flatnonzero(adjacent):
            parent[find(i)] = find(int(j))
    return len({find(i) for i in range(n)})


def count_label(n, what):
    """'4 cusps', or 'nodes not searched' for the count -1."""
    return f"{what} not searched" if n < 0 else f"{n} {what}"


def leaves(sweep):
    """Indices of the cells that carry an answer."""
    return np.flatnonzero(sweep.status != REFINED)


def measure(sweep, cells):
    """Length/area/volume of cells over all swept parameters."""
    widths = sweep.params[cells, :, 1] - sweep.params[cells, :, 0]
    return widths.prod(axis=1)


def measure_name(sweep):
    return {1: "length", 2: "area"}.get(sweep.params.shape[1], "volume")


def classes(sweep):
    """Sorted distinct (cusps, nodes) pairs of the proved leaf cells."""
    cells = leaves(sweep)
    cells = cells[sweep.status[cells] == PROVED]
    return sorted({(int(sweep.cusps[c]), int(sweep.nodes[c])) for c in cells})


def class_colors(pairs):
    import matplotlib  # colormaps only; no backend needed
    cmap = matplotlib.colormaps["tab10" if len(pairs) <= 10 else "tab20"]
    return {pair: cmap(i % cmap.N) for i, pair in enumerate(pairs)}


def section_of(sweep, section=None):
    """The leaves drawn and the two axes drawn. A sweep of more than two parameters is
    cut: `section` maps a swept parameter's name to a value (the leaves whose range holds
    it); the parameters not cut, the first two of them, are drawn. Parameters beyond two
    that `section` leaves out are cut at the middle of their range."""
    names = list(sweep.names)
    section = dict(section or {})
    for name in section:
        if name not in names:
            raise ValueError(f"--section {name}: not a swept parameter (swept: {', '.join(names)})")
    free = [i for i, n in enumerate(names) if n not in section]
    for i in free[2:]:
        section[names[i]] = 0.5 * (sweep.params[:, i, 0].min() + sweep.params[:, i, 1].max())
    free = free[:2]
    cells = leaves(sweep)
    for name, value in section.items():
        i = names.index(name)
        cells = cells[(sweep.params[cells, i, 0] <= value) & (value <= sweep.params[cells, i, 1])]
    return cells, free, section


def sweep_figure(result, section=None):
    sweep = result.sweep
    cells, axes, cut = section_of(sweep, section)
    one_d = len(axes) == 1
    fig = Figure(figsize=(9.0, 3.4) if one_d else (8.0, 7.0), layout="constrained")
    ax = fig.subplots()
    x = sweep.params[:, axes[0]]
    y = sweep.params[:, axes[1]] if not one_d else np.tile([0.0, 1.0], (len(x), 1))
    colors = class_colors(classes(sweep))
    handles = []
    kinds = np.array([kind_of(sweep, c) for c in cells], dtype=object)
    for status in (PROVED, CERTIFIED, BOUNDARY, UNDECIDED):
        chosen = cells[kinds == status]
        rects = [Rectangle((x[c, 0], y[c, 0]), x[c, 1] - x[c, 0], y[c, 1] - y[c, 0])
                 for c in chosen]
        if status == PROVED:
            faces = [colors[(int(sweep.cusps[c]), int(sweep.nodes[c]))] for c in chosen]
            coll = PatchCollection(rects, facecolors=faces, edgecolors="0.25",
                                   linewidths=0.4, gid=GIDS[status])
        else:
            coll = PatchCollection(rects, facecolors="0.92", edgecolors="0.35",
                                   linewidths=0.4, hatch=HATCH[status], gid=GIDS[status])
            if len(chosen):
                handles.append(Patch(facecolor="0.92", edgecolor="0.35", hatch=HATCH[status],
                                     label=f"{STATUS_NAME[status]} ({len(chosen)})"))
        ax.add_collection(coll)
    proved = [(int(sweep.cusps[c]), int(sweep.nodes[c])) for c in cells
              if sweep.status[c] == PROVED]
    handles = [Patch(facecolor=color, edgecolor="0.25",
                     label=f"{count_label(pair[0], 'cusps')}, {count_label(pair[1], 'nodes')} "
                           f"({proved.count(pair)} cells)")
               for pair, color in colors.items()] + handles
    moving = cells[sweep.internal_motion[cells] == 1]
    ax.plot(x[moving].mean(axis=1), y[moving].mean(axis=1), "o", markersize=5,
            markerfacecolor="white", markeredgecolor="black", linestyle="none",
            gid=GIDS["internal_motion"])
    if len(moving):
        handles.append(Line2D([], [], marker="o", markerfacecolor="white",
                              markeredgecolor="black", linestyle="none",
                              label=f"internal motion ({len(moving)} cells)"))
    ax.set_xlim(x[cells].min(), x[cells].max())
    ax.set_ylim(y[cells].min(), y[cells].max())
    ax.set_xlabel(notation.symbol(sweep.names[axes[0]]))
    if one_d:
        ax.set_yticks([])
    else:
        ax.set_ylabel(notation.symbol(sweep.names[axes[1]]))
    fixed = notation.parameters_title(sweep.full_params[0], skip=sweep.names)
    if cut:
        fixed += ";  section " + ", ".join(f"{notation.symbol(n)} = {v:g}" for n, v in cut.items())
    share = measure(sweep, cells[kinds == PROVED]).sum() / max(measure(sweep, cells).sum(), 1e-300)
    ax.set_title(f"cusps and nodes over {len(cells)} cells, {100 * share:.1f}% of the {measure_name(sweep)} "
                 f"proved\n{fixed}", fontsize=10)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9,
              frameon=False)
    return fig


def region_table(result):
    """Per (cusps, nodes, internal motion) class of proved leaf cells: cells, regions
    (connected components) and measure; boundary leaves (certified, unexplained) and
    undecided cells on rows of their own; the share of the whole measure per row."""
    sweep = result.sweep
    cells = leaves(sweep)
    size = dict(zip(cells, measure(sweep, cells)))
    whole = float(sum(size.values())) or 1.0
    groups = {}
    for c in cells:
        kind = kind_of(sweep, c)
        if kind == PROVED:
            key = (0, int(sweep.cusps[c]), int(sweep.nodes[c]), int(sweep.internal_motion[c]) == 1)
        else:
            key = ({CERTIFIED: 1, BOUNDARY: 2, UNDECIDED: 3}[kind], None, None, None)
        groups.setdefault(key, []).append(c)
    order = sorted(groups, key=lambda k: (k[0], k[1] or 0, k[2] or 0, bool(k[3])))
    names = {0: "proved", 1: STATUS_NAME[CERTIFIED], 2: STATUS_NAME[BOUNDARY], 3: STATUS_NAME[UNDECIDED]}
    rows = []
    for k in order:
        members = np.array(groups[k])
        total = float(sum(size[c] for c in members))
        rows.append([k[1], k[2], k[3], names[k[0]], len(members), regions(sweep, members) if k[0] == 0 else None,
                     round(total, 6), round(100.0 * total / whole, 2)])
    columns = ["cusps", "nodes", "internal motion", "status", "cells", "regions", measure_name(sweep), "% of " + measure_name(sweep)]
    proved = sum(r[7] for r in rows if r[3] == "proved")
    title = f"{result.name}: regions over ({', '.join(sweep.names)}); {proved:.2f}% proved"
    again = int(np.sum((sweep.retried[cells] == 1) & (sweep.status[cells] == PROVED)))
    if again:
        title += f" ({again} leaves by a second search)"
    return Table(columns, rows, title=title)
