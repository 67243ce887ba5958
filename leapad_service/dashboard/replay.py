"""The bird's-eye replay: one recorded frame drawn over the network's lanes (PNG, matplotlib)."""

from __future__ import annotations

import io
import logging
import math
from functools import lru_cache
from typing import Any

log = logging.getLogger(__name__)


@lru_cache(maxsize=8)
def _net(path: str) -> Any:  # a sumolib Net (sumolib is untyped)
    import sumolib

    return sumolib.net.readNet(path, withInternal=True)


def render_replay(frame: dict[str, Any], case: str) -> bytes:
    """Bird's-eye PNG of one recorded frame: lanes of the network near the ego, the ego and its critical objects."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from leapad_service.sim.case import load_case

    scene = frame["scene_data"]
    ego = scene["ego"]
    ex, ey, ang = ego["x"], ego["y"], math.radians(ego["angle"])
    hx, hy = math.sin(ang), math.cos(ang)
    cx, cy = ex - hx * scene["ego_length"] / 2, ey - hy * scene["ego_length"] / 2
    fig, ax = plt.subplots(figsize=(6, 6), dpi=80)
    try:
        net = _net(str(load_case(case).net_file))
        for edge in net.getEdges(withInternal=True):
            for lane in edge.getLanes():
                shape = lane.getShape()
                if any(math.hypot(x - cx, y - cy) < 70 for x, y in shape):
                    xs, ys = zip(*shape)
                    ax.plot(xs, ys, color="#bbbbbb", linewidth=max(lane.getWidth() * 2.2, 1), solid_capstyle="butt",
                            zorder=1)
    except Exception as exc:  # a replay without lanes is still worth showing
        log.warning("replay of %s drawn without lanes: %s", case, exc)

    def box(x: float, y: float, heading_deg: float, length: float, width: float, color: str, label: str) -> None:
        a = math.radians(heading_deg)
        fx, fy = math.sin(a), math.cos(a)
        lx, ly = -fy, fx
        pts = [(x + fx * length / 2 * s1 + lx * width / 2 * s2, y + fy * length / 2 * s1 + ly * width / 2 * s2)
               for s1, s2 in ((1, 1), (1, -1), (-1, -1), (-1, 1))]
        ax.add_patch(Polygon(pts, closed=True, color=color, zorder=3))
        ax.text(x, y + width, label, fontsize=7, ha="center", zorder=4)

    box(cx, cy, ego["angle"], scene["ego_length"], scene["ego_width"], "#d62728", "ego")
    for obj in scene["objects"]:
        b = obj.get("box")
        if not b:
            continue
        wx = cx + b["x"] * hx - b["y"] * hy
        wy = cy + b["x"] * hy + b["y"] * hx
        color = "#1f77b4" if obj["category"] != "pedestrian" else "#2ca02c"
        box(wx, wy, ego["angle"] + b["heading"], b["length"], b["width"], color, obj["id"])
    ax.set_xlim(cx - 45, cx + 45)
    ax.set_ylim(cy - 45, cy + 45)
    ax.set_aspect("equal")
    ax.set_title(f"t={frame['time']:.1f} s  {frame['action']}  {frame.get('caption', '')[:60]}", fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()
