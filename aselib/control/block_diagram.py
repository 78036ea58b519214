"""Block diagrams drawn with matplotlib (boxes, summing junctions, arrows).

A case study draws its own loops with :class:`Diagram` (e.g. the transport autopilot's,
``aselib.aircraft.transport.autopilot.autopilot_diagram``)."""
from __future__ import annotations

import numpy as np


class Diagram:
    """Minimal block-diagram drawing on a matplotlib Axes in data units (axes hidden).

    Every drawn point is kept in ``anchors`` (saved with the figure).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw on.
    width, height : float, optional
        Extent of the drawing in data units. Defaults 100 and 60.
    fontsize : float, optional
        Font size of the labels, pt. Default 7.5.
    """

    def __init__(self, ax, width: float = 100.0, height: float = 60.0, fontsize: float = 7.5):
        self.ax, self.fs = ax, fontsize
        ax.set_xlim(0, width)
        ax.set_ylim(0, height)
        ax.set_aspect("equal")
        ax.axis("off")
        self.anchors: list[tuple[float, float]] = []   # every drawn point, saved with the figure

    def box(self, x, y, w, h, text, color="#dde8f5"):
        """A rounded box with centred text.

        Parameters
        ----------
        x, y : float
            Centre, data units.
        w, h : float
            Width and height.
        text : str
            Label.
        color : str, optional
            Face colour. Default ``"#dde8f5"``.

        Returns
        -------
        left : tuple of float
            Middle of the left edge.
        right : tuple of float
            Middle of the right edge.
        """
        from matplotlib.patches import FancyBboxPatch

        self.ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.3", fc=color,
                                         ec="0.2", lw=0.8))
        self.ax.text(x, y, text, ha="center", va="center", fontsize=self.fs)
        self.anchors.append((x, y))
        return (x - w / 2, y), (x + w / 2, y)

    def junction(self, x, y, r=1.3, signs=" -"):
        """A summing junction (circle) with the signs of its two inputs.

        Parameters
        ----------
        x, y : float
            Centre, data units.
        r : float, optional
            Radius. Default 1.3.
        signs : str, optional
            Two characters: the sign written at the left input, then at the lower input. Default ``" -"``.

        Returns
        -------
        tuple of float
            The centre (x, y).
        """
        from matplotlib.patches import Circle

        self.ax.add_patch(Circle((x, y), r, fc="white", ec="0.2", lw=0.8))
        self.ax.text(x - 2.4 * r, y + 0.9 * r, signs[0], fontsize=self.fs, ha="center")
        self.ax.text(x + 0.9 * r, y - 2.4 * r, signs[1], fontsize=self.fs, ha="center")
        self.anchors.append((x, y))
        return x, y

    def arrow(self, *points, label=None, label_at=0, dy=1.0):
        """A polyline through `points` ending in an arrow head, with an optional label.

        Parameters
        ----------
        *points : tuple of float
            Two or more (x, y) points.
        label : str, optional
            Text written above one segment.
        label_at : int, optional
            Index of the segment that carries the label. Default 0.
        dy : float, optional
            Vertical offset of the label. Default 1.0.
        """
        pts = np.asarray(points, dtype=float)
        for a, b in zip(pts[:-2], pts[1:-1]):
            self.ax.plot([a[0], b[0]], [a[1], b[1]], color="0.2", lw=0.8)
        self.ax.annotate("", xy=pts[-1], xytext=pts[-2],
                         arrowprops=dict(arrowstyle="-|>", color="0.2", lw=0.8, shrinkA=0, shrinkB=0))
        if label:
            p, q = pts[label_at], pts[label_at + 1]
            self.ax.text((p[0] + q[0]) / 2, (p[1] + q[1]) / 2 + dy, label, ha="center", va="bottom",
                         fontsize=self.fs)
        self.anchors.extend(map(tuple, pts))

    def text(self, x, y, s, **kw):
        """Text at a point in the diagram's font size (unless given).

        Parameters
        ----------
        x, y : float
            Position, data units.
        s : str
            Text.
        **kw
            Passed to ``Axes.text`` (``fontsize`` overrides the diagram's).
        """
        self.ax.text(x, y, s, fontsize=kw.pop("fontsize", self.fs), **kw)

