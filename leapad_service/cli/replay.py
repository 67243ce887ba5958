"""``leapad replay``: an animated GIF of a case's bird's-eye replay from the frames its run recorded.

Each frame is drawn by the dashboard's replay renderer (the same picture as its run page), and Pillow strings
them together; nothing is simulated again.
"""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from leapad_service.errors import RunError
from leapad_service.evaluation.results import frames_file_name, frames_path


class ReplayError(RunError, ValueError):
    """A replay that cannot be made; the message says why."""


class ReplayInfo(BaseModel):
    """What was written."""

    path: Path
    frames: int
    seconds: float  #: simulated time the replay covers


def _case_record(run_dir: Path, case: str) -> dict[str, Any]:
    results = run_dir / "results.json"
    if not results.is_file():
        raise ReplayError(f"{run_dir} is not a results directory (no results.json)")
    cases: list[dict[str, Any]] = json.loads(results.read_text(encoding="utf-8")).get("cases", [])
    for record in cases:
        if case in (record.get("case"), record.get("case_id")):
            return record
    known = ", ".join(r.get("case_id", "?") for r in cases[:10])
    raise ReplayError(f"no case '{case}' in {results} (its cases: {known}{', ...' if len(cases) > 10 else ''})")


def recorded_frames(run_dir: Path, case: str) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The case's result record and its recorded frames that carry a scene (what the bird's-eye view draws)."""
    record = _case_record(run_dir, case)
    path = frames_path(run_dir, record["case"])
    if not path.is_file():
        raise ReplayError(f"no frames recorded for {record['case_id']} ({path})")
    with path.open(encoding="utf-8") as fh:
        frames = [f for f in map(json.loads, fh) if f.get("scene_data")]
    if not frames:
        raise ReplayError(f"the frames of {record['case_id']} have no scenes to draw (agent "
                          f"'{record.get('agent')}' does not describe scenes; use a perceiving agent)")
    return record, frames


def write_replay(run_dir: str | Path, case: str, out: str | Path | None = None, fps: float = 4.0,
                 every: int = 1) -> ReplayInfo:
    """Draw every ``every``-th recorded frame of ``case`` in ``run_dir`` and write them as a GIF playing at
    ``fps`` frames per second (frames are 1 / decision rate apart in simulated time) to ``out``, by default
    ``run_dir/replay/<case>.gif``."""
    from PIL import Image

    from leapad_service.dashboard.replay import render_replay

    if fps <= 0 or every < 1:
        raise ReplayError("--fps must be positive and --every at least 1")
    record, frames = recorded_frames(Path(run_dir), case)
    frames = frames[::every]
    images = [Image.open(io.BytesIO(render_replay(f, record["case"]))).convert("RGB") for f in frames]
    out = Path(out) if out else Path(run_dir) / "replay" / frames_file_name(record["case_id"]).replace(".jsonl", ".gif")
    out.parent.mkdir(parents=True, exist_ok=True)
    # one adaptive palette per frame keeps the lanes' greys and the boxes' colours exact
    images[0].save(out, format="GIF", save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0)
    return ReplayInfo(path=out, frames=len(images), seconds=round(frames[-1]["time"] - frames[0]["time"], 2))
