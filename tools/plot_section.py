#!/usr/bin/python3
"""Standard plots of a ROTA cross-section analysis.

Usage: /usr/bin/python3 tools/plot_section.py DIR NAME

Reads DIR/NAME_nodes.csv and DIR/NAME_elements.csv, as written by `rota section -o DIR`
(src/rota/output/section_output.cpp), and writes
  DIR/NAME_mesh.png     the mesh coloured by material and by ply angle;
  DIR/NAME_warping.png  the warping of the six unit stress-resultant cases, when the nodes file
                        carries the u1_/u2_/u3_ columns.
Exits with status 2 and a one-line message on a missing or malformed file.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import save  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from matplotlib.ticker import ScalarFormatter  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402

CASES = ["extension", "shear_x2", "shear_x3", "torsion", "bending_x2", "bending_x3"]
CASE_TITLES = {
    "extension": "extension, unit N1",
    "shear_x2": "shear, unit T2",
    "shear_x3": "shear, unit T3",
    "torsion": "torsion, unit M1",
    "bending_x2": "bending, unit M2",
    "bending_x3": "bending, unit M3",
}
ELEMENT_TAIL = ["material", "ply_angle_deg", "wall_angle_deg", "region"]
# Boundary order of an element's nodes: corners, with the 8-node mid-sides between them.
OUTLINE = {4: [0, 1, 2, 3], 8: [0, 4, 1, 5, 2, 6, 3, 7]}
# Triangles of an element for the colour maps: the 8-node split goes through the mid-sides so
# every node's value is used.
TRIANGLES = {
    4: [(0, 1, 2), (0, 2, 3)],
    8: [(0, 4, 7), (1, 5, 4), (2, 6, 5), (3, 7, 6), (4, 5, 6), (4, 6, 7)],
}
AXIS_LABELS = ("x2 (chordwise)", "x3 (flapwise)")


class InputError(Exception):
    """A missing or malformed input file; the message names the file and the problem."""


# ---------------------------------------------------------------------------------------------
# Reading


def read_table(path):
    """Header and rows of a CSV file (quoted fields allowed)."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")
    if not rows:
        raise InputError(f"{path} is empty")
    header = [c.strip() for c in rows[0]]
    for line, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise InputError(f"{path}:{line}: {len(r)} fields, the header has {len(header)}")
    return header, rows[1:]


def number(text, path, line, column):
    try:
        x = float(text)
    except ValueError:
        raise InputError(f"{path}:{line}: {column} is not a number: {text!r}")
    if not math.isfinite(x):
        raise InputError(f"{path}:{line}: {column} is not finite: {text!r}")
    return x


def read_nodes(path):
    """Node coordinates (n x 2), a map from 1-based id to row, and the warping (or None):
    a dict case -> (n x 3) array of u1, u2, u3."""
    header, rows = read_table(path)
    if header[:3] != ["node", "x2", "x3"]:
        raise InputError(f"{path}: header must start with node,x2,x3 (found {','.join(header[:3])})")
    warping_columns = [f"u{d}_{c}" for c in CASES for d in (1, 2, 3)]
    has_warping = len(header) > 3
    if has_warping and header[3:] != warping_columns:
        raise InputError(f"{path}: after node,x2,x3 expected the 18 warping columns "
                         f"{','.join(warping_columns[:3])},... in the order {','.join(CASES)}")
    if not rows:
        raise InputError(f"{path}: no nodes")
    values = np.array([[number(c, path, i + 2, header[j]) for j, c in enumerate(r)]
                       for i, r in enumerate(rows)])
    index = {}
    for i, node_id in enumerate(values[:, 0]):
        if node_id != int(node_id) or node_id < 1:
            raise InputError(f"{path}:{i + 2}: node id must be a positive integer")
        if int(node_id) in index:
            raise InputError(f"{path}:{i + 2}: node {int(node_id)} is listed twice")
        index[int(node_id)] = i
    xy = values[:, 1:3]
    warping = None
    if has_warping:
        warping = {c: values[:, 3 + 3 * k:6 + 3 * k] for k, c in enumerate(CASES)}
    return xy, index, warping


def read_elements(path, node_index):
    """Elements as a dict of arrays: conn (m x k, 0-based rows of the nodes table), material
    (names), ply (deg)."""
    header, rows = read_table(path)
    k = len(header) - 1 - len(ELEMENT_TAIL)
    expected = ["element"] + [f"n{j}" for j in range(1, k + 1)] + ELEMENT_TAIL
    if k not in OUTLINE or header != expected:
        raise InputError(f"{path}: header must be element,n1..n4 (or n1..n8),{','.join(ELEMENT_TAIL)}")
    if not rows:
        raise InputError(f"{path}: no elements")
    conn = np.empty((len(rows), k), dtype=int)
    ply = np.empty(len(rows))
    material = []
    for i, r in enumerate(rows):
        line = i + 2
        for j in range(k):
            node_id = r[1 + j].strip()
            if not node_id.isdigit() or int(node_id) not in node_index:
                raise InputError(f"{path}:{line}: n{j + 1} = {node_id!r} is not a node of the nodes file")
            conn[i, j] = node_index[int(node_id)]
        material.append(r[1 + k].strip())
        ply[i] = number(r[2 + k], path, line, "ply_angle_deg")
    return {"conn": conn, "material": np.array(material), "ply": ply}


# ---------------------------------------------------------------------------------------------
# Geometry helpers


def polygons(xy, conn):
    """Element outlines (m x k x 2), mid-side nodes in boundary order."""
    return xy[conn[:, OUTLINE[conn.shape[1]]]]


def triangulation(xy, conn):
    tri = np.concatenate([conn[:, list(t)] for t in TRIANGLES[conn.shape[1]]])
    return Triangulation(xy[:, 0], xy[:, 1], tri)


def boundary_edges(conn):
    """Node chains (corner, [mid-side,] corner) of the element edges used by one element only:
    the outer and inner contours of the section."""
    order = OUTLINE[conn.shape[1]]
    step = 2 if conn.shape[1] == 8 else 1
    count = {}
    chains = []
    for element in conn:
        ring = list(element[order]) + [element[order[0]]]
        for a in range(0, len(ring) - 1, step):
            chain = tuple(ring[a:a + step + 1])
            key = frozenset((chain[0], chain[-1]))
            count[key] = count.get(key, 0) + 1
            chains.append((key, chain))
    return [chain for key, chain in chains if count[key] == 1]


def element_sizes(polys):
    """Square root of each element's area (shoelace formula)."""
    x, y = polys[..., 0], polys[..., 1]
    area = 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
    return np.sqrt(area)


def extent(xy):
    return max(np.ptp(xy[:, 0]), np.ptp(xy[:, 1]), 1e-300)


def is_thin_walled(polys, xy):
    """True when the typical element is too small to see at full-section scale."""
    return np.median(element_sizes(polys)) < 0.02 * extent(xy)


def zoom_window(xy, polys):
    """A square at the upper-right-most node (a corner of a box, the trailing edge of an
    aerofoil), some ten elements across, enough to show a wall's thickness and its plies."""
    corner = xy[np.argmax(xy[:, 0] + xy[:, 1])]
    half = np.clip(6 * np.median(element_sizes(polys)), 0.03 * extent(xy), 0.09 * extent(xy))
    return corner[0] - 1.6 * half, corner[0] + 0.4 * half, corner[1] - 1.6 * half, corner[1] + 0.4 * half


# ---------------------------------------------------------------------------------------------
# Drawing


def setup_axes(ax, xy, title):
    """Equal-aspect axes framing the points xy."""
    ax.set_aspect("equal")
    ax.set_xlabel(AXIS_LABELS[0])
    ax.set_ylabel(AXIS_LABELS[1])
    ax.set_title(title, fontsize=10)
    pad = 0.04 * extent(xy)
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    ax.grid(True, linewidth=0.3, alpha=0.4)
    ax.set_axisbelow(True)


def setup_detail(ax, full_ax, window, title):
    """A magnified corner in its own panel, its frame marked on the full view."""
    x0, x1, y0, y1 = window
    ax.set_aspect("equal")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel(AXIS_LABELS[0])
    ax.set_title(title + ", corner magnified", fontsize=10)
    full_ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, linewidth=0.9,
                                edgecolor="0.15", linestyle="--"))


def inside(xy, window):
    x0, x1, y0, y1 = window
    return xy[(xy[:, 0] >= x0) & (xy[:, 0] <= x1) & (xy[:, 1] >= y0) & (xy[:, 1] <= y1)]


def draw_nodes(ax, xy):
    """Node dots, left out when so many that they would hide the elements."""
    if len(xy) > 2000:
        return
    ax.plot(xy[:, 0], xy[:, 1], ".", color="k", markersize=1.5 if len(xy) <= 400 else 0.8)


def material_colours(names):
    cmap = plt.get_cmap("tab10" if len(names) <= 10 else "tab20")
    return {n: cmap(i % cmap.N) for i, n in enumerate(names)}


def material_collection(polys, elements, style):
    names = sorted(set(elements["material"]))
    colour = material_colours(names)
    faces = [colour[m] for m in elements["material"]]
    handles = [Patch(facecolor=colour[n], edgecolor="k", linewidth=0.4, label=n or "(unnamed)")
               for n in names]
    return PolyCollection(polys, facecolors=faces, **style), handles


def ply_collection(polys, ply, style):
    limit = max(np.max(np.abs(ply)), 1.0)  # centred on 0 so +theta and -theta read as opposites
    c = PolyCollection(polys, cmap="RdBu_r", norm=TwoSlopeNorm(vcenter=0.0, vmin=-limit, vmax=limit),
                       **style)
    c.set_array(ply)
    return c


def mesh_title(name, xy, conn):
    return f"Section {name}: {len(conn)} elements ({conn.shape[1]}-node), {len(xy)} nodes"


def is_wide(xy):
    """Wide sections (aerofoils) have their panels stacked vertically."""
    return np.ptp(xy[:, 0]) > 2.0 * max(np.ptp(xy[:, 1]), 1e-300)


def aspect(xy):
    return float(np.clip(np.ptp(xy[:, 0]) / max(np.ptp(xy[:, 1]), 1e-300), 0.3, 12.0))


def mesh_axes(xy, thin):
    """Figure and axes of the mesh plot. Returns (fig, rows) with one row per panel kind
    (material, ply angle), each a tuple (full view, magnified corner or None, key), where the
    key axes hold the legend or the colour bar. Explicit key axes keep the panels aligned."""
    a = aspect(xy)
    row = 3.8  # inches per panel row; widths follow from the section's aspect ratio
    key = 1.5  # inches for a legend or colour bar
    if thin:
        ratio = min(a, 3.0)
        widths = [row * ratio, row, key]
        grid_shape, cells = (2, 3), [((0, 0), (0, 1), (0, 2)), ((1, 0), (1, 1), (1, 2))]
        height = 2 * row + 1.0
    elif is_wide(xy):
        widths = [min(9.0, 2.2 * a), key]
        grid_shape, cells = (2, 2), [((0, 0), None, (0, 1)), ((1, 0), None, (1, 1))]
        height = 2 * widths[0] / a + 1.8
    else:
        w = row * min(a, 2.0)
        widths = [w, key, w, key]
        grid_shape, cells = (1, 4), [((0, 0), None, (0, 1)), ((0, 2), None, (0, 3))]
        height = row + 1.4
    fig = plt.figure(figsize=(sum(widths) + 1.2, height), constrained_layout=True)
    grid = fig.add_gridspec(*grid_shape, width_ratios=widths)
    rows = []
    for full, detail, legend in cells:
        axes = [fig.add_subplot(grid[c]) if c else None for c in (full, detail, legend)]
        axes[2].axis("off")
        rows.append(tuple(axes))
    return fig, rows


def plot_mesh(path, name, xy, elements):
    conn = elements["conn"]
    polys = polygons(xy, conn)
    thin = is_thin_walled(polys, xy)
    fig, rows = mesh_axes(xy, thin)
    # Thin edges; at full scale of a thin wall lighter still, so the fill colours show.
    full_style = {"edgecolor": (0, 0, 0, 0.3), "linewidth": 0.1} if thin else \
        {"edgecolor": (0, 0, 0, 0.6), "linewidth": 0.3}
    detail_style = {"edgecolor": (0, 0, 0, 0.6), "linewidth": 0.35}
    window = zoom_window(xy, polys) if thin else None

    def draw(kind, style):
        if kind == "material":
            return material_collection(polys, elements, style)
        return ply_collection(polys, elements["ply"], style), None

    for kind, (full, detail, key) in zip(("material", "ply angle"), rows):
        collection, handles = draw(kind, full_style)
        setup_axes(full, xy, kind)
        full.add_collection(collection)
        if detail is not None:
            detail.add_collection(draw(kind, detail_style)[0])
            setup_detail(detail, full, window, kind)
            draw_nodes(detail, inside(xy, window))
        elif not thin:
            draw_nodes(full, xy)
        if handles:
            key.legend(handles=handles, title="material", loc="center left", fontsize=8,
                       title_fontsize=8, frameon=False)
        else:
            bar = fig.colorbar(collection, cax=key.inset_axes([0.12, 0.1, 0.14, 0.8]))
            bar.set_label("ply angle (deg), from x1 toward s")
    fig.suptitle(mesh_title(name, xy, conn))
    save(fig, path)


def inplane_scale(xy, uv):
    """Factor making the largest in-plane warping displacement 8 % of the section size."""
    peak = np.max(np.hypot(uv[:, 0], uv[:, 1]))
    return 0.08 * extent(xy) / peak if peak > 0 else 0.0


def draw_warping_case(fig, ax, xy, tri, chains, u, title):
    u1 = u[:, 0]
    limit = np.max(np.abs(u1))
    limit = limit if limit > 0 else 1.0
    image = ax.tripcolor(tri, u1, shading="gouraud", cmap="RdBu_r", vmin=-limit, vmax=limit)
    # Undeformed contour faint, deformed contour (in-plane warping, magnified) solid.
    ax.add_collection(LineCollection([xy[list(c)] for c in chains], colors="0.55", linewidths=0.4))
    scale = inplane_scale(xy, u[:, 1:3])
    if scale > 0:
        moved = xy + scale * u[:, 1:3]
        ax.add_collection(LineCollection([moved[list(c)] for c in chains], colors="k", linewidths=0.7))
        note = f"in-plane (u2, u3) magnified x{scale:.3g}"
    else:
        note = "no in-plane warping"
    ax.text(0.02, 0.02, note, transform=ax.transAxes, fontsize=7,
            bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.5})
    setup_axes(ax, np.vstack([xy, moved]) if scale > 0 else xy, title)
    formatter = ScalarFormatter(useMathText=True)
    formatter.set_powerlimits((-2, 3))
    bar = fig.colorbar(image, cax=ax.inset_axes([1.03, 0.0, 0.04, 1.0]), format=formatter)
    bar.set_label("out-of-plane warping u1", fontsize=8)
    bar.ax.tick_params(labelsize=7)


def plot_warping(path, name, xy, elements, warping):
    conn = elements["conn"]
    tri = triangulation(xy, conn)
    chains = boundary_edges(conn)
    # Panel heights follow the section's aspect ratio, so the figure carries no empty bands.
    rows, cols, width = (3, 2, 13.0) if is_wide(xy) else (2, 3, 17.0)
    height = rows * (0.8 * width / cols / aspect(xy) + 1.3) + 0.6
    size = (width, float(np.clip(height, 5.0, 12.0)))
    fig, axes = plt.subplots(rows, cols, figsize=size, constrained_layout=True)
    for ax, case in zip(axes.flat, CASES):
        draw_warping_case(fig, ax, xy, tri, chains, warping[case], CASE_TITLES[case])
    fig.suptitle(f"Section {name}: warping per unit stress resultant "
                 f"(colour: u1; black outline: in-plane u2, u3; grey: undeformed)")
    save(fig, path)


def main(argv):
    if len(argv) != 3:
        raise InputError("usage: plot_section.py DIR NAME")
    directory, name = argv[1], argv[2]
    base = os.path.join(directory, name)
    xy, node_index, warping = read_nodes(base + "_nodes.csv")
    elements = read_elements(base + "_elements.csv", node_index)
    plot_mesh(base + "_mesh.png", name, xy, elements)
    written = [base + "_mesh.png"]
    if warping is not None:
        plot_warping(base + "_warping.png", name, xy, elements, warping)
        written.append(base + "_warping.png")
    print("plot_section.py: wrote " + ", ".join(written), file=sys.stderr)


if __name__ == "__main__":
    try:
        main(sys.argv)
    except InputError as e:
        print(f"plot_section.py: error: {e}", file=sys.stderr)
        sys.exit(2)
