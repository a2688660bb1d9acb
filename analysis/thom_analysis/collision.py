"""The collision analysis of a result file (io/FORMAT.md: /collision, /accessibility,
/paths, /posture_change) and its two pictures:

- joint space: the paving (free boxes by det sign, colliding, undecided) under the
  singular set, the cusps and nodes (filled when collision-free), the paths and the
  posture-change certificate (its chain of boxes and both points); a 3-D paving is
  shown as its slice at one theta1;
- the robot in its workspace at one posture: the stick figure, every capsule of the
  robot and the obstacles (and, with a certificate, the other posture reaching the same
  tip, ghosted).

Every drawn family carries a matplotlib gid (GIDS), so that tests can find it.
"""

from types import SimpleNamespace

import h5py
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from . import notation
from .h5file import ThomFileError, config_section, _decode

GIDS = {
    "free_pos": "paving-free-det-positive",
    "free_neg": "paving-free-det-negative",
    "free_zero": "paving-free-singular",
    "colliding": "paving-colliding",
    "undecided": "paving-undecided",
    "singular": "singular-set-joint",
    "cusps": "cusps-joint",
    "nodes": "nodes-joint",
    "paths": "paths-joint",
    "chain": "certificate-chain",
    "certificate": "certificate-points",
    "robot": "robot-stick-figure",
    "robot_second": "robot-second-posture",
    "capsules": "robot-capsules",
    "obstacles": "obstacles",
}

FREE_POS, FREE_NEG, FREE_ZERO = "#cdeccf", "#d4e4f7", "#b9c9e6"
COLLIDING, UNDECIDED = "#e06c5b", "#f4c542"
SINGULAR, CUSP, NODE, PATH, CHAIN = "#1f4e8c", "#8e1b10", "#1e6b34", "#222222", "#b0179c"
RASTER_BOXES = 3000
BODY_NAMES = ("base", "link1", "link2", "link3")


def read(path):
    """The collision groups of a result file as a namespace, or None without analysis."""
    try:
        with h5py.File(path, "r") as f:
            if "collision" not in f or not int(f["/collision"].attrs.get("analysed", 0)):
                return None
            c = SimpleNamespace()
            c.dimension = int(f["/collision"].attrs["dimension"])
            c.precision = float(f["/collision"].attrs["precision"])
            for group in ("free", "colliding", "undecided"):
                g = SimpleNamespace(box=f[f"/collision/{group}/box"][()],
                                    det_sign=f[f"/collision/{group}/det_sign"][()])
                if group != "free":
                    g.pairs = f[f"/collision/{group}/pairs"][()]
                else:
                    g.component = f["/collision/free/component"][()]
                setattr(c, group, g)
            s = f["/collision/solids"]
            c.solids = SimpleNamespace(segment=s["segment"][()], radius=s["radius"][()],
                                       body=s["body"][()], obstacle=s["obstacle"][()],
                                       names=_names(s["body"].attrs.get("names", "")))
            c.pair_names = _names(f["/collision/pairs"].attrs.get("names", ""))
            c.cusp_access = f["/accessibility/cusps/verdict"][()]
            c.node_access = f["/accessibility/nodes/verdict"][()]
            p = f["/paths"]
            c.paths = SimpleNamespace(waypoints=p["waypoints"][()], of=p["waypoint_of"][()],
                                      collision=p["collision"][()], singular=p["singular"][()],
                                      first=p["first_collision"][()],
                                      names=_names(p["collision"].attrs.get("names", "")))
            pc = f["/posture_change"]
            c.posture = SimpleNamespace(verdict=str(_decode(pc.attrs["verdict"])),
                                        reason=str(_decode(pc.attrs["reason"])),
                                        points=pc["points"][()], chain=pc["chain"][()],
                                        det_sign=int(pc.attrs["det_sign"]))
            return c
    except (KeyError, OSError, ValueError) as e:
        raise ThomFileError(path, f"damaged collision analysis ({' '.join(str(e).split())})")


def _names(value):
    text = str(_decode(value))
    return [n for n in text.split(",") if n]


# ---- joint space

def default_theta1(c):
    """The slice of a 3-D paving: the certificate's theta1, else 0."""
    if c.posture.verdict == "yes" and len(c.posture.points):
        return float(c.posture.points[0, 0].mean())
    return 0.0


def _slice(boxes, theta1, dimension):
    if dimension == 2 or not len(boxes):
        return np.ones(len(boxes), dtype=bool)
    return (boxes[:, 0, 0] <= theta1) & (theta1 <= boxes[:, 0, 1])


def joint_figure(result, c, theta1=None):
    """The paving in (theta2, theta3), under the singular set; returns a Figure."""
    fig = Figure(figsize=(8.6, 8.0), layout="constrained")
    grid = fig.add_gridspec(2, 1, height_ratios=(1.0, 0.14))
    ax, legend_ax = fig.add_subplot(grid[0]), fig.add_subplot(grid[1])
    legend_ax.axis("off")
    if theta1 is None:
        theta1 = default_theta1(c)
    handles = []
    free = c.free
    keep = _slice(free.box, theta1, c.dimension)
    for sign, colour, gid, label in ((1, FREE_POS, GIDS["free_pos"], r"free, $\det Df > 0$"),
                                     (-1, FREE_NEG, GIDS["free_neg"], r"free, $\det Df < 0$"),
                                     (0, FREE_ZERO, GIDS["free_zero"], "free, may meet the singular set")):
        sel = keep & (free.det_sign == sign)
        _boxes(ax, free.box[sel][:, 1:, :], gid, colour, edge=False)
        handles.append(Patch(facecolor=colour, label=f"{label} ({int(sel.sum())})"))
    for group, colour, gid, label in ((c.colliding, COLLIDING, GIDS["colliding"], "colliding"),
                                      (c.undecided, UNDECIDED, GIDS["undecided"], "undecided")):
        sel = _slice(group.box, theta1, c.dimension)
        _boxes(ax, group.box[sel][:, 1:, :], gid, colour, edge=False)
        handles.append(Patch(facecolor=colour, label=f"{label} ({int(sel.sum())})"))
    singular = result.singular_set.joint
    if len(singular):
        _boxes(ax, singular, GIDS["singular"], SINGULAR, edge=False, alpha=0.9, zorder=2)
        handles.append(Patch(facecolor=SINGULAR, label=f"singular set ({len(singular)} boxes)"))
    _roots(ax, result, c, handles)
    _paths(ax, c, handles)
    _certificate(ax, c, handles)
    (t2lo, t2hi), (t3lo, t3hi) = result.joint_box()
    ax.set_xlim(t2lo, t2hi)
    ax.set_ylim(t3lo, t3hi)
    ax.set_xticks(*notation.pi_ticks(t2lo, t2hi))
    ax.set_yticks(*notation.pi_ticks(t3lo, t3hi))
    ax.set_xlabel(r"$\theta_2$ (rad)")
    ax.set_ylabel(r"$\theta_3$ (rad)")
    ax.set_aspect("equal")
    title = "collision paving, " + ("3-D, slice at " + rf"$\theta_1$ = {theta1:.3f}" if c.dimension == 3
                                     else r"2-D ($\theta_1$ drops out)")
    title += f", precision {notation.number(c.precision)}"
    ax.set_title(title, fontsize=11)
    fig.suptitle(notation.parameters_title(result.parameters) +
                 f"\nposture change without a singularity or a collision: {c.posture.verdict}", fontsize=11)
    legend_ax.legend(handles=handles, loc="center", ncol=2, fontsize=8.5, frameon=False)
    return fig


def _boxes(ax, boxes, gid, colour, edge, alpha=1.0, zorder=1):
    rects = [Rectangle((b[0, 0], b[1, 0]), b[0, 1] - b[0, 0], b[1, 1] - b[1, 0]) for b in boxes]
    coll = PatchCollection(rects, gid=gid, zorder=zorder, facecolor=colour, alpha=alpha,
                           edgecolor=colour if not edge else "k", linewidth=0.0 if not edge else 0.4)
    coll.set_rasterized(len(rects) > RASTER_BOXES)
    ax.add_collection(coll)


def _roots(ax, result, c, handles):
    cusps = result.cusps.joint.mean(axis=-1)
    free = c.cusp_access == 0 if len(c.cusp_access) == len(cusps) else np.zeros(len(cusps), bool)
    ax.scatter(cusps[:, 0], cusps[:, 1], s=46, marker="o", zorder=5, gid=GIDS["cusps"],
               facecolors=np.where(free, CUSP, "white"), edgecolors=CUSP, linewidths=1.6)
    for i, (x, y) in enumerate(cusps):
        ax.annotate(f"$c_{{{i + 1}}}$", (x, y), xytext=(5, 5), textcoords="offset points", color=CUSP, fontsize=11)
    nodes = result.nodes.joint.mean(axis=-1).reshape(-1, 2)
    access = c.node_access.reshape(-1) if c.node_access.size == len(nodes) else np.full(len(nodes), 2)
    ax.scatter(nodes[:, 0], nodes[:, 1], s=40, marker="s", zorder=5, gid=GIDS["nodes"],
               facecolors=np.where(access == 0, NODE, "white"), edgecolors=NODE, linewidths=1.6)
    handles.append(Line2D([], [], marker="o", linestyle="none", color=CUSP,
                          label=f"cusps ({len(cusps)}; hollow: not proved collision-free)"))
    handles.append(Line2D([], [], marker="s", linestyle="none", color=NODE, label=f"node points ({len(nodes)})"))


def _paths(ax, c, handles):
    p = c.paths
    if not len(p.collision):
        return
    for k in range(len(p.collision)):
        w = p.waypoints[p.of == k].mean(axis=-1)
        ax.plot(w[:, 1], w[:, 2], "-", color=PATH, linewidth=1.4, zorder=6, gid=GIDS["paths"],
                marker=".", markersize=5)
        name = p.names[k] if k < len(p.names) else str(k)
        verdict = ("collision-free", "colliding", "collision undecided")[int(p.collision[k])]
        ax.annotate(f"{name}: {verdict}", (w[0, 1], w[0, 2]), xytext=(4, -12), textcoords="offset points",
                    fontsize=8, color=PATH)
    handles.append(Line2D([], [], color=PATH, label=f"paths ({len(p.collision)})"))


def _certificate(ax, c, handles):
    pc = c.posture
    if pc.verdict != "yes" or not len(pc.points):
        return
    chain = pc.chain
    _boxes(ax, chain[:, 1:, :], GIDS["chain"], "none", edge=True, zorder=7)
    centres = chain[:, 1:, :].mean(axis=-1)
    ax.plot(centres[:, 0], centres[:, 1], "-", color=CHAIN, linewidth=1.2, zorder=7)
    pts = pc.points[:, 1:, :].mean(axis=-1)
    ax.plot(pts[:, 0], pts[:, 1], "*", color=CHAIN, markersize=13, zorder=8, gid=GIDS["certificate"],
            markeredgecolor="white")
    for (x, y), name in zip(pts, ("$x$", "$x'$")):
        ax.annotate(name, (x, y), xytext=(6, -4), textcoords="offset points", color=CHAIN, fontsize=12)
    handles.append(Line2D([], [], marker="*", color=CHAIN, markersize=10,
                          label=f"posture change: x, x' and {len(chain)} boxes joining them"))


# ---- the robot

def _rx(a):
    ca, sa = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])


def _rz(a):
    ca, sa = np.cos(a), np.sin(a)
    return np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])


def body_frames(params, theta):
    """(rotation, origin) of base, link1, link2, link3 in the world, at theta = (t1, t2, t3)."""
    d2, d3, d4, r2, r3, b2, b3 = params
    t1, t2, t3 = theta
    a2, a3 = np.pi / 2 - b2, -np.pi / 2 + b3
    base = (np.eye(3), np.zeros(3))
    link1 = (_rz(t1), np.zeros(3))
    r = link1[0] @ _rx(a2)
    link2 = (r @ _rz(t2), r @ np.array([d2, 0, 0]))
    r2m = link2[0]
    o = link2[1] + r2m @ np.array([0, 0, -r2])
    r3m = r2m @ _rx(a3)
    o = o + r3m @ np.array([d3, 0, 0])
    link3 = (r3m @ _rz(t3), o)
    return [base, link1, link2, link3]


def tip(params, theta):
    """The tip in the world at theta."""
    frames = body_frames(params, theta)
    return frames[3][1] + frames[3][0] @ np.array([params[2], 0, params[4]])


def _world(frames, body, obstacle, q):
    if obstacle:
        return q
    rot, origin = frames[body]
    return origin + rot @ q


def _capsule(ax, a, b, radius, colour, gid, alpha):
    """A tube of `radius` around [a, b] with spherical ends."""
    axis = b - a
    length = np.linalg.norm(axis)
    u = np.linspace(0, 2 * np.pi, 18)
    if length < 1e-12:
        direction = np.array([0.0, 0.0, 1.0])
    else:
        direction = axis / length
    helper = np.array([1.0, 0, 0]) if abs(direction[0]) < 0.9 else np.array([0, 1.0, 0])
    n1 = np.cross(direction, helper)
    n1 /= np.linalg.norm(n1)
    n2 = np.cross(direction, n1)
    surfaces = []
    if length > 0:
        t = np.array([0.0, length])
        uu, tt = np.meshgrid(u, t)
        pts = (a[:, None, None] + direction[:, None, None] * tt +
               radius * (n1[:, None, None] * np.cos(uu) + n2[:, None, None] * np.sin(uu)))
        surfaces.append(pts)
    v = np.linspace(0, np.pi / 2, 6)
    for end, sign in ((a, -1.0), (b, 1.0)):
        uu, vv = np.meshgrid(u, v)
        pts = (end[:, None, None] + radius * (
            np.cos(vv) * (n1[:, None, None] * np.cos(uu) + n2[:, None, None] * np.sin(uu)) +
            sign * np.sin(vv) * direction[:, None, None]))
        surfaces.append(pts)
    for s in surfaces:
        ax.plot_surface(s[0], s[1], s[2], color=colour, alpha=alpha, linewidth=0, shade=True, gid=gid)


def default_posture(result, c):
    """The certificate's first point, else the first cusp (theta1 = 0), else zeros."""
    if c.posture.verdict == "yes" and len(c.posture.points):
        p = c.posture.points[0].mean(axis=-1)
        return (0.0 if c.dimension == 2 else p[0], p[1], p[2])
    if len(result.cusps.joint):
        t = result.cusps.joint[0].mean(axis=-1)
        return (0.0, t[0], t[1])
    return (0.0, 0.0, 0.0)


def robot_figure(result, c, posture=None):
    """The robot at `posture` (t1, t2, t3) with its capsules and the obstacles."""
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the projection)
    params = result.parameters.mean(axis=1)
    if posture is None:
        posture = default_posture(result, c)
    fig = Figure(figsize=(8.0, 7.4), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    postures = [(tuple(posture), 1.0, GIDS["robot"])]
    if c.posture.verdict == "yes" and len(c.posture.points) and tuple(posture) == default_posture(result, c):
        p2 = c.posture.points[1].mean(axis=-1)
        t1 = p2[0]
        if c.dimension == 2:  # theta1 drops out: turn the other posture onto the same tip
            a, b = tip(params, posture), tip(params, (0.0, p2[1], p2[2]))
            t1 = np.arctan2(a[1], a[0]) - np.arctan2(b[1], b[0])
        postures.append(((t1, p2[1], p2[2]), 0.35, GIDS["robot_second"]))
    extent = [np.zeros(3)]
    for theta, alpha, gid in postures:
        frames = body_frames(params, theta)
        d2, d3, d4, r2, r3 = params[:5]
        chain = [np.zeros(3), frames[2][1], frames[2][1] + frames[2][0] @ np.array([0, 0, -r2]),
                 frames[3][1], frames[3][1] + frames[3][0] @ np.array([0, 0, r3]),
                 frames[3][1] + frames[3][0] @ np.array([d4, 0, r3])]
        chain = np.array(chain)
        extent.append(chain)
        ax.plot(chain[:, 0], chain[:, 1], chain[:, 2], "-o", color="k", alpha=alpha, linewidth=2,
                markersize=3, gid=gid)
        for k in range(len(c.solids.radius)):
            seg = c.solids.segment[k].mean(axis=-1)
            obstacle = bool(c.solids.obstacle[k])
            if obstacle and gid != GIDS["robot"]:
                continue
            a = _world(frames, int(c.solids.body[k]), obstacle, seg[0])
            b = _world(frames, int(c.solids.body[k]), obstacle, seg[1])
            extent.append(np.array([a, b]))
            colour = "#a0522d" if obstacle else "#5b8bd0"
            _capsule(ax, a, b, float(c.solids.radius[k].mean()), colour,
                     GIDS["obstacles"] if obstacle else GIDS["capsules"], 0.45 * alpha if not obstacle else 0.5)
    pts = np.concatenate([np.atleast_2d(e) for e in extent])
    centre = (pts.max(axis=0) + pts.min(axis=0)) / 2
    half = max(np.ptp(pts, axis=0).max() / 2, 0.5) + 0.3
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    t1, t2, t3 = posture
    title = rf"$\theta$ = ({t1:.3f}, {t2:.3f}, {t3:.3f})"
    if len(postures) > 1:
        title += "\nghosted: the other posture of the certificate (same tip)"
    ax.set_title(title, fontsize=11)
    return fig
