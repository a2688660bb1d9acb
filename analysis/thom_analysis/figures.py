"""The paper's Fig. 2 for one case: the singular set in joint space (theta2, theta3) with
cusps c_i, node pairs n_i / n_i' and internal-motion bands, and its image in the half
cross-section (rho, z) of the workspace with cusps C_i and nodes N_i.

Every plotted family carries a matplotlib gid (GIDS) so that tests and callers can find
and count it in the returned Figure.
"""

import numpy as np
from matplotlib import patheffects
from matplotlib.collections import PatchCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from . import notation

GIDS = {
    "singular_joint": "singular-set-joint",
    "singular_workspace": "singular-set-workspace",
    "band": "internal-motion-band",
    "indeterminate": "indeterminate-cusp",
    "cusps_joint": "cusps-joint",
    "cusps_workspace": "cusps-workspace",
    "nodes_joint": "nodes-joint",
    "nodes_workspace": "nodes-workspace",
    "cusp_label_joint": "cusp-label-joint",
    "cusp_label_workspace": "cusp-label-workspace",
    "node_label_joint": "node-label-joint",
    "node_label_workspace": "node-label-workspace",
}

SINGULAR = "#3b6ea8"
CUSP = "#c0392b"
NODE = "#1e8449"
BAND = "#e67e22"
INDETERMINATE = "#8e44ad"
# Above this many boxes the coverings are rasterised so that the PDF stays small.
RASTER_BOXES = 4000
PANEL_HEIGHT = 4.6  # inches


def mid(boxes):
    """Midpoints of boxes [..., 2] (last axis lo, hi)."""
    return boxes.mean(axis=-1)


def rho_boxes(workspace):
    """(rho^2, z) boxes -> (rho, z) boxes; rho = sqrt(rho^2) is monotone, rho^2 >= 0."""
    out = np.array(workspace, dtype=float, copy=True)
    out[:, 0] = np.sqrt(np.maximum(out[:, 0], 0.0))
    return out


def case_figure(result):
    """Fig. 2 of the paper for a case file; returns a matplotlib Figure."""
    fig = Figure(figsize=(11.0, PANEL_HEIGHT + 1.4), layout="constrained")
    grid = fig.add_gridspec(2, 2, height_ratios=(1.0, 0.09))
    joint_ax, work_ax = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    legend_ax = fig.add_subplot(grid[1, :])
    legend_ax.axis("off")
    handles = []
    handles += _draw_joint(joint_ax, result)
    _draw_workspace(work_ax, result)
    # Both panels have equal aspect: give each the width its data needs, and the
    # figure the width of both (no gap between the panels).
    widths = np.clip([np.ptp(ax.get_xlim()) / np.ptp(ax.get_ylim())
                      for ax in (joint_ax, work_ax)], 0.4, 2.5)
    grid.set_width_ratios(widths)
    fig.set_size_inches(PANEL_HEIGHT * widths.sum() + 2.2, PANEL_HEIGHT + 1.4)
    title = notation.parameters_title(result.parameters)
    status = result.attrs.get("status", "")
    if status != "complete":
        title += f"   (run {status})"
    fig.suptitle(title, fontsize=12)
    legend_ax.legend(handles=handles, loc="center", ncol=min(len(handles), 4),
                     fontsize=9, frameon=False)
    return fig


def _draw_joint(ax, result):
    (t2lo, t2hi), (t3lo, t3hi) = result.joint_box()
    handles = []
    singular = result.singular_set.joint
    if len(singular):
        _boxes(ax, singular, GIDS["singular_joint"], SINGULAR, fill=True)
        precision = result.singular_set_precision()
        size = f" of size {notation.number(precision)}" if precision else ""
        handles.append(Patch(facecolor=SINGULAR, edgecolor=SINGULAR,
                             label=f"singular set: {len(singular)} covering boxes{size}"))
    else:
        handles.append(Patch(facecolor="none", edgecolor="none",
                             label="singular set not in file (set singular_set_precision)"))
    for band in result.internal_motion.joint:
        # A band is ~1e-4 wide: a thick edge keeps it visible at figure scale.
        ax.add_patch(Rectangle((band[0, 0], band[1, 0]), band[0, 1] - band[0, 0],
                               band[1, 1] - band[1, 0], facecolor=BAND, edgecolor=BAND,
                               alpha=0.45, linewidth=4, gid=GIDS["band"], zorder=2))
    if len(result.internal_motion.joint):
        handles.append(Patch(facecolor=BAND, alpha=0.45,
                             label=f"internal-motion bands ({len(result.internal_motion.joint)})"))
    indeterminate = result.indeterminate.cusp
    if len(indeterminate):
        _boxes(ax, indeterminate, GIDS["indeterminate"], INDETERMINATE, fill=False)
        handles.append(Patch(facecolor="none", edgecolor=INDETERMINATE,
                             label=f"undecided boxes of the cusp search ({len(indeterminate)})"))
    cusps = mid(result.cusps.joint)
    ax.plot(cusps[:, 0], cusps[:, 1], "o", color=CUSP, markersize=6, zorder=4,
            gid=GIDS["cusps_joint"])
    nodes = mid(result.nodes.joint)  # [N, 2 points, 2]
    points = nodes.reshape(-1, 2)
    ax.plot(points[:, 0], points[:, 1], "s", color=NODE, markersize=6, zorder=4,
            gid=GIDS["nodes_joint"])
    handles.append(Line2D([], [], marker="o", linestyle="none", color=CUSP,
                          label=f"cusps ({len(cusps)})"))
    handles.append(Line2D([], [], marker="s", linestyle="none", color=NODE,
                          label=f"nodes ({len(nodes)} pairs)"))
    pad2, pad3 = 0.02 * (t2hi - t2lo), 0.02 * (t3hi - t3lo)
    ax.set_xlim(t2lo - pad2, t2hi + pad2)
    ax.set_ylim(t3lo - pad3, t3hi + pad3)
    ax.add_patch(Rectangle((t2lo, t3lo), t2hi - t2lo, t3hi - t3lo, fill=False,
                           edgecolor="0.4", linestyle="--", linewidth=0.8))
    centre = ((t2lo + t2hi) / 2, (t3lo + t3hi) / 2)
    _labels(ax, cusps, [f"$c_{{{i}}}$" for i in range(1, len(cusps) + 1)], CUSP,
            GIDS["cusp_label_joint"], centre)
    names = [name for i in range(1, len(nodes) + 1) for name in (f"$n_{{{i}}}$", f"$n_{{{i}}}'$")]
    _labels(ax, points, names, NODE, GIDS["node_label_joint"], centre)
    ax.set_xticks(*notation.pi_ticks(t2lo - pad2, t2hi + pad2))
    ax.set_yticks(*notation.pi_ticks(t3lo - pad3, t3hi + pad3))
    ax.set_xlabel(r"$\theta_2$ (rad)")
    ax.set_ylabel(r"$\theta_3$ (rad)")
    ax.set_aspect("equal")
    ax.set_title("joint space", fontsize=11)
    return handles


def _draw_workspace(ax, result):
    singular = result.singular_set.workspace
    if len(singular):
        _boxes(ax, rho_boxes(singular), GIDS["singular_workspace"], SINGULAR, fill=True)
    cusps = mid(rho_boxes(result.cusps.workspace))
    nodes = mid(rho_boxes(result.nodes.workspace))
    ax.plot(cusps[:, 0], cusps[:, 1], "o", color=CUSP, markersize=6, zorder=4,
            gid=GIDS["cusps_workspace"])
    ax.plot(nodes[:, 0], nodes[:, 1], "s", color=NODE, markersize=6, zorder=4,
            gid=GIDS["nodes_workspace"])
    points = np.concatenate([cusps, nodes])
    # Limits from the singular set (rho >= 0): it bounds the workspace; without it,
    # from the reach of the arm.
    if len(singular):
        r = rho_boxes(singular)
        extent = np.concatenate([points, r[:, :, 0], r[:, :, 1]])
        lo, hi = extent.min(axis=0), extent.max(axis=0)
        pad = 0.06 * max(hi - lo) + 0.05
        ax.set_xlim(max(lo[0] - pad, 0.0), hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    else:
        reach = max(_reach(result.parameters), np.abs(points).max(initial=0.0) * 1.1)
        ax.set_xlim(0, reach)
        ax.set_ylim(-reach, reach)
    centre = points.mean(axis=0) if len(points) else (0.0, 0.0)
    _labels(ax, cusps, [f"$C_{{{i}}}$" for i in range(1, len(cusps) + 1)], CUSP,
            GIDS["cusp_label_workspace"], centre)
    _labels(ax, nodes, [f"$N_{{{i}}}$" for i in range(1, len(nodes) + 1)], NODE,
            GIDS["node_label_workspace"], centre)
    ax.set_xlabel(r"$\rho = \sqrt{x^2 + y^2}$")
    ax.set_ylabel(r"$z$")
    ax.set_aspect("equal")
    ax.set_title("workspace half cross-section", fontsize=11)


def _boxes(ax, boxes, gid, color, fill):
    rects = [Rectangle((b[0, 0], b[1, 0]), b[0, 1] - b[0, 0], b[1, 1] - b[1, 0]) for b in boxes]
    coll = PatchCollection(rects, gid=gid, zorder=1,
                           facecolor=color if fill else "none", edgecolor=color,
                           linewidth=0.3 if fill else 0.8, alpha=0.8 if fill else 1.0)
    coll.set_rasterized(len(rects) > RASTER_BOXES)
    ax.add_collection(coll)
    ax.update_datalim(np.concatenate([boxes[:, :, 0], boxes[:, :, 1]]))


def _labels(ax, points, texts, color, gid, centre):
    """Labels pushed away from `centre` (the middle of the panel's points), so that
    labels of neighbouring points part instead of overlapping."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    for (x, y), text in zip(points, texts):
        dx, dy = x - centre[0], y - centre[1]
        norm = np.hypot(dx, dy)
        dx, dy = (dx / norm, dy / norm) if norm > 0 else (0.6, 0.8)
        # Near a border of the panel the label goes inwards instead.
        if (dx > 0 and x > x1 - 0.1 * (x1 - x0)) or (dx < 0 and x < x0 + 0.1 * (x1 - x0)):
            dx = -dx
        if (dy > 0 and y > y1 - 0.1 * (y1 - y0)) or (dy < 0 and y < y0 + 0.1 * (y1 - y0)):
            dy = -dy
        ax.annotate(text, (x, y), xytext=(9 * dx, 9 * dy), textcoords="offset points",
                    ha="left" if dx >= 0 else "right", va="bottom" if dy >= 0 else "top",
                    color=color, fontsize=12, gid=gid, zorder=5,
                    path_effects=[patheffects.withStroke(linewidth=3, foreground="white")])


def _reach(parameters):
    """A bound on rho and |z|: the sum of all lengths."""
    return float(np.abs(parameters[:5]).max(axis=1).sum())


def save(fig, stem):
    """Writes <stem>.png and <stem>.pdf; returns the paths."""
    paths = [f"{stem}.png", f"{stem}.pdf"]
    fig.savefig(paths[0], dpi=150)
    fig.savefig(paths[1])
    return paths
