"""Whether sumo-gui can open a window here: checked before a run starts, because sumo-gui itself only says
``unable to open display`` after TraCI has waited for it for a minute."""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

X11_SOCKETS = Path("/tmp/.X11-unix")
_LOCAL = re.compile(r"^(unix)?:(\d+)(\.\d+)?$")

NO_DISPLAY_HINT = ("run it on a virtual display (`xvfb-run -a leapad eval ... --gui`, Debian package xvfb) or drive "
                   "without --gui and watch the episode afterwards (`leapad replay RUN CASE` writes a GIF)")


def display_problem(env: Mapping[str, str], sockets: Path = X11_SOCKETS) -> str | None:
    """Why no window can be opened with this environment, or None when a display is there to try.

    A local X display (``:N``) must have its socket; a remote one (``host:N``) or Wayland is trusted as given.
    """
    if env.get("WAYLAND_DISPLAY"):
        return None
    display = env.get("DISPLAY", "")
    if not display:
        return "there is no display (DISPLAY is not set)"
    local = _LOCAL.match(display)
    if local and not (sockets / f"X{local.group(2)}").exists():
        return f"the display {display} is not running (no {sockets / ('X' + local.group(2))})"
    return None
