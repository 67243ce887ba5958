"""The fast lane (``pytest -m "not slow"``): which tests took too long to stay in it unmarked."""

from __future__ import annotations

from collections.abc import Iterable

#: a test that takes longer than this on the 2-core CI machine is marked ``slow`` (pyproject.toml's marker)
SLOW_SECONDS = 3.0


def slow_offenders(runs: Iterable[tuple[str, float, bool]],
                   threshold: float = SLOW_SECONDS) -> list[tuple[str, float]]:
    """(nodeid, seconds) of the tests over ``threshold`` that are not marked slow, slowest first.

    ``runs`` holds (nodeid, seconds, marked slow) per report; a test's setup, call and teardown are summed,
    since a slow fixture costs the fast lane as much as a slow call.
    """
    seconds: dict[str, float] = {}
    marked: set[str] = set()
    for nodeid, duration, is_slow in runs:
        seconds[nodeid] = seconds.get(nodeid, 0.0) + duration
        if is_slow:
            marked.add(nodeid)
    over = [(nodeid, s) for nodeid, s in seconds.items() if s > threshold and nodeid not in marked]
    return sorted(over, key=lambda row: (-row[1], row[0]))
