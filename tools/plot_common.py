"""What ROTA's plotting scripts share (run with Debian's /usr/bin/python3)."""
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    """Write through a temporary file so a reader never sees a half-written PNG."""
    tmp = f"{path}.tmp{os.getpid()}.png"
    try:
        fig.savefig(tmp, dpi=150, bbox_inches="tight", pad_inches=0.15)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)


def branch_style(k):
    """Colour, line style and marker of curve k of a family: the ten colours of the cycle, then
    again with dashed lines and squares, then dotted with triangles, so that no two look alike."""
    lines, markers = ["-", "--", ":"], ["o", "s", "^"]
    return dict(color=f"C{k % 10}", linestyle=lines[(k // 10) % 3], marker=markers[(k // 10) % 3])
