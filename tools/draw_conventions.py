#!/usr/bin/python3
"""Draws docs/img/section_axes_and_ply_angle.png: ROTA's section axes, the contour direction s,
the wall normal n and the ply angle theta (the conventions of src/rota/section/material.hpp:
ply_axes, and of the box builder: s runs counter-clockwise seen from the blade tip).

Usage: /usr/bin/python3 tools/draw_conventions.py [OUTPUT.png]
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle  # noqa: E402

OUTPUT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs",
                                      "img", "section_axes_and_ply_angle.png"))
WALL = "#c9d6e8"   # wall fill
S_COLOUR = "#c0392b"   # contour direction s
N_COLOUR = "#1e7b3c"   # wall normal n
FIBRE = "#7d3c98"      # fibre direction
AXIS = "k"


def arrow(ax, start, end, colour, width=1.6, head=12, **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=head, color=colour,
                                 linewidth=width, shrinkA=0, shrinkB=0, **kw))


def x1_symbol(ax, centre, r):
    """x1 toward the viewer: a circle with a dot (an arrow tip seen head-on)."""
    ax.add_patch(Circle(centre, r, fill=False, linewidth=1.6, color=AXIS))
    ax.add_patch(Circle(centre, 0.28 * r, color=AXIS))


def blank(ax):
    ax.set_aspect("equal")
    ax.axis("off")


def draw_section(ax):
    """The box from the blade tip: axes, s on each wall, n, wall angle beta."""
    b, h, t = 0.953 / 2, 0.530 / 2, 0.05  # Chandra box proportions; wall thickness exaggerated
    ax.add_patch(Rectangle((-b, -h), 2 * b, 2 * h, facecolor=WALL, edgecolor="k", linewidth=1.2))
    ax.add_patch(Rectangle((-b + t, -h + t), 2 * (b - t), 2 * (h - t), facecolor="white",
                           edgecolor="k", linewidth=1.2))

    # Section axes at the origin (the box centre here).
    arrow(ax, (0, 0), (0.22, 0), AXIS, width=1.8, head=14)
    arrow(ax, (0, 0), (0, 0.15), AXIS, width=1.8, head=14)
    ax.text(0.23, 0.0, "x2\n(chordwise)", fontsize=10, va="center")
    ax.text(0.015, 0.155, "x3 (flapwise)", fontsize=10, va="center")
    x1_symbol(ax, (0, 0), 0.02)
    ax.text(-0.03, -0.03, "x1 toward the viewer\n(blade root to tip)", fontsize=9, ha="right",
            va="top")

    # Counter-clockwise s along each wall (drawn inside the wall), its wall angle beta (from x2
    # toward x3), and the normal n = x1 x s, which for this direction points into the box.
    m = t / 2
    walls = [  # (mid-line point, s direction, label, label position, alignment)
        ((0.12, h - m), (-1, 0), "top: s = −x2, β = 180°", (0.12, h + 0.045), "center"),
        ((-b + m, 0.0), (0, -1), "left:\ns = −x3\nβ = 270°", (-b - 0.035, 0.0), "right"),
        ((-0.12, -h + m), (1, 0), "bottom: s = +x2, β = 0°", (-0.12, -h - 0.045), "center"),
        ((b - m, 0.0), (0, 1), "right:\ns = +x3\nβ = 90°", (b + 0.035, 0.0), "left"),
    ]
    for (px, py), (sx, sy), label, (lx, ly), align in walls:
        L = 0.2
        head = (px + sx * L / 2, py + sy * L / 2)
        arrow(ax, (px - sx * L / 2, py - sy * L / 2), head, S_COLOUR, width=2.4, head=15)
        nx, ny = -sy, sx  # x1 x s: s turned +90 deg in the section plane, into the box
        ax.text(head[0] + 0.03 * sx, head[1] + 0.03 * sy, "s", color=S_COLOUR, fontsize=13,
                fontweight="bold", ha="center", va="center")
        back = 0.2 if sy == 0 else 0.13  # behind the s arrow, clear of the corners
        base = (px - sx * back + m * nx, py - sy * back + m * ny)  # on the inner surface
        arrow(ax, base, (base[0] + 0.07 * nx, base[1] + 0.07 * ny), N_COLOUR, width=1.8, head=12)
        ax.text(base[0] + 0.07 * nx - 0.025 * sx, base[1] + 0.07 * ny - 0.025 * sy, "n",
                color=N_COLOUR, fontsize=12, fontweight="bold", ha="center", va="center")
        ax.text(lx, ly, label, fontsize=9.5, ha=align, va="center", color="0.15")

    ax.text(0.0, -h - 0.13,
            "s runs counter-clockwise seen from the tip; n = x1 × s points into the box.\n"
            "Wall plies are listed from the outer surface inward.",
            fontsize=9.5, ha="center", va="top", color="0.15")
    ax.set_xlim(-b - 0.17, b + 0.17)
    ax.set_ylim(-h - 0.25, h + 0.1)
    blank(ax)
    ax.set_title("Section seen from the blade tip", fontsize=12, pad=4)


def into_page(ax, centre, r, label):
    """A vector pointing away from the viewer: a circle with a cross."""
    ax.add_patch(Circle(centre, r, fill=False, linewidth=1.4, color=N_COLOUR if label == "n" else AXIS))
    for sgn in (1, -1):
        ax.plot([centre[0] - 0.7 * r, centre[0] + 0.7 * r],
                [centre[1] - 0.7 * sgn * r, centre[1] + 0.7 * sgn * r],
                color=N_COLOUR if label == "n" else AXIS, linewidth=1.4)
    ax.text(centre[0] + 1.6 * r, centre[1], label, fontsize=11, va="center",
            color=N_COLOUR if label == "n" else AXIS, fontweight="bold")


def draw_angle_sketch(ax, horizontal, normal, title, note, theta_deg=35.0):
    """A ply plane with x1 up and `horizontal` (s, or x2) to the right, so its normal points into
    the page, and a fibre rotated by +theta from x1 toward the horizontal axis."""
    w = 1.0
    ax.add_patch(Polygon([(-w, -w), (w, -w), (w, w), (-w, w)], closed=True, facecolor=WALL,
                         edgecolor="0.4", linewidth=1.0))
    # Fibre lines, parallel, at +theta from x1 toward the horizontal axis.
    th = math.radians(theta_deg)
    d = (math.sin(th), math.cos(th))
    for k in range(-4, 5):
        off = 0.42 * k
        c = (off * math.cos(th), -off * math.sin(th))  # shift perpendicular to the fibre
        ax.plot([c[0] - 3 * d[0], c[0] + 3 * d[0]], [c[1] - 3 * d[1], c[1] + 3 * d[1]],
                color=FIBRE, linewidth=0.8, alpha=0.45, clip_path=ax.patches[-1])
    arrow(ax, (0, 0), (0, 0.9), AXIS, width=1.8, head=13)
    arrow(ax, (0, 0), (0.9, 0), S_COLOUR if horizontal == "s" else AXIS, width=1.8, head=13)
    arrow(ax, (0, 0), (0.85 * d[0], 0.85 * d[1]), FIBRE, width=2.4, head=14)
    ax.text(-0.05, 0.92, "x1", fontsize=11, ha="right", va="top")
    ax.text(0.92, -0.06, horizontal, fontsize=12, ha="right", va="top",
            color=S_COLOUR if horizontal == "s" else AXIS, fontweight="bold")
    ax.text(0.86 * d[0] + 0.04, 0.86 * d[1] + 0.02, "fibre", color=FIBRE, fontsize=10, va="bottom")
    # Angle arc from x1 toward the horizontal axis.
    arc = [(0.42 * math.sin(a), 0.42 * math.cos(a)) for a in [th * i / 20 for i in range(21)]]
    ax.plot(*zip(*arc), color=FIBRE, linewidth=1.2)
    ax.text(0.62 * math.sin(th / 2), 0.62 * math.cos(th / 2), "+θ", color=FIBRE, fontsize=12,
            fontweight="bold", ha="center", va="center")
    into_page(ax, (-0.72, -0.72), 0.09, normal)
    ax.text(0, -1.12, note, fontsize=8.5, ha="center", va="top", color="0.15")
    ax.set_xlim(-1.15, 1.15)
    ax.set_ylim(-1.75, 1.15)
    blank(ax)
    ax.set_title(title, fontsize=11, pad=4)


def mini_box(ax, x0, labels, caption, detail):
    """A small box with the ply angle written on each wall, for the CUS/CAS layups."""
    b, h, t = 0.6, 0.34, 0.07
    ax.add_patch(Rectangle((x0 - b, -h), 2 * b, 2 * h, facecolor=WALL, edgecolor="k", linewidth=1))
    ax.add_patch(Rectangle((x0 - b + t, -h + t), 2 * (b - t), 2 * (h - t), facecolor="white",
                           edgecolor="k", linewidth=1))
    top, bottom, left, right = labels
    kw = {"fontsize": 11, "ha": "center", "va": "center", "color": FIBRE, "fontweight": "bold"}
    ax.text(x0, h + 0.11, top, **kw)
    ax.text(x0, -h - 0.11, bottom, **kw)
    if left:
        ax.text(x0 - b - 0.14, 0, left, **kw)
        ax.text(x0 + b + 0.14, 0, right, **kw)
    ax.text(x0, 0.02, caption, fontsize=11, ha="center", va="center", fontweight="bold")
    ax.text(x0, -h - 0.32, detail, fontsize=9, ha="center", va="top", color="0.15")


def draw_layups(ax):
    mini_box(ax, -0.95, ("+θ", "+θ", "+θ", "+θ"), "CUS",
             "same θ on all walls\n(extension-twist)")
    mini_box(ax, 0.95, ("+θ", "−θ", "±θ", "±θ"), "CAS",
             "+θ top, −θ bottom, ±θ sides\n(flap bending-twist)")
    ax.set_xlim(-1.85, 1.85)
    ax.set_ylim(-1.05, 0.6)
    blank(ax)
    ax.set_title("Box layups, with θ as defined above", fontsize=11, pad=4)


def main(argv):
    out = argv[1] if len(argv) > 1 else OUTPUT
    fig = plt.figure(figsize=(14, 6.2))
    grid = fig.add_gridspec(2, 3, width_ratios=[2.1, 1, 1], height_ratios=[1.35, 1], wspace=0.04,
                            hspace=0.1, left=0.01, right=0.99, top=0.91, bottom=0.02)
    draw_section(fig.add_subplot(grid[:, 0]))
    draw_angle_sketch(fig.add_subplot(grid[0, 1]), "s", "n", "Ply angle θ (box, tube, contour)",
                      "one wall unrolled, seen from outside;\nθ from x1 toward s, in the wall plane")
    draw_angle_sketch(fig.add_subplot(grid[0, 2]), "x2", "x3", "Fibre angle (rectangle, mesh)",
                      "the (x1, x2) plane, seen from below;\nangle from x1 toward x2 (s = x2, β = 0)")
    draw_layups(fig.add_subplot(grid[1, 1:]))
    fig.suptitle("ROTA section conventions: axes, contour direction s, wall normal n, ply angle θ",
                 fontsize=13)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=150)
    plt.close(fig)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
