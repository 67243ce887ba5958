"""The latency benchmark's replay reads a frame log it did not write: a broken line, a wrong type or a memory
the bank lacks stops it with the file and line, never a traceback or a silently different replay."""

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from repo_paths import ROOT

sys.path.insert(0, str(ROOT / "benchmarks"))
from lm_latency import frame_prompts  # noqa: E402

INDEX = SimpleNamespace(samples=[SimpleNamespace(id=7, scene_text="memory scene")], replies=["## Reasoning\nx"])


def write(tmp_path: Path, *lines: str) -> Path:
    path = tmp_path / "frames.jsonl"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_good_log_replays_its_scenes_with_their_memories(tmp_path):
    path = write(tmp_path, '{"scene": "s1", "memories": [7]}', '{"scene": "", "memories": []}',
                 '{"scene": "s2"}', '{"scene": "s3", "memories": []}')
    prompts = frame_prompts(INDEX, path, decisions=2)
    assert [scene for scene, _ in prompts] == ["s1", "s2"]  # the empty scene is skipped, the limit holds
    assert [s.memory_id for s in prompts[0][1]] == [7] and prompts[1][1] == []


@pytest.mark.parametrize(("line", "message"), [
    ("{not json", ":1: not a frame log line"),
    ('{"scene": "s", "memories": "7"}', ":1: 'memories' is not a list"),
    ('{"scene": "s", "memories": [8]}', ":1: memory 8 is not in the bank"),
    ('{"scene": "s", "memories": ["--help"]}', ":1: memory '--help' is not in the bank"),
    ('{"scene": "s", "memories": [NaN]}', ":1: memory nan is not in the bank"),
])
def test_a_hostile_line_stops_the_replay_with_its_line(tmp_path, line, message):
    with pytest.raises(SystemExit, match=message):
        frame_prompts(INDEX, write(tmp_path, line), decisions=10)
