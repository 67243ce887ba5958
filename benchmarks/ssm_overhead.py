"""Benchmark: what SUMO's SSM device on the ego adds to an episode's wall time (target: at most 10%).

Runs the same case as closed-loop episodes with the device on and off, alternately (so a load change on a shared
machine hits both alike), in this process, and prints per case the median wall and CPU time of each and the
ratio on/off. "On" pays all the device costs: SUMO measuring every encounter within 50 m each step, writing
its output, the simulation closed at the episode's end so that SUMO writes it (the next episode starts a new
one instead of reloading) and the file read back with sumolib. Both must drive identically (same DS, RC and
simulated time): the device only observes.

    python benchmarks/ssm_overhead.py [CASE.sumocfg ...] [--agent analytic] [--repeats 5] [--json OUT]

By default it runs the test town's first long route (dense traffic, signals) and a real-network case (Hamburg).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"
DEFAULT_CASES = [str(SCENARIOS / "towns/grid_signals/long/00.sumocfg"),
                 str(SCENARIOS / "realworld_cases/hamburg/signals_000.sumocfg")]


def _episode(case: str, agent: str, ssm: bool, folder: Path) -> tuple[float, float, tuple, int]:
    settings = Settings(ssm={"enabled": ssm, "dir": str(folder)})
    spec = load_case(case, ego_id=settings.ego_id)
    driver = make_agent(agent, settings)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    out = run_episode(spec, driver, settings, seed=settings.seed)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    driver.close()
    r = out.result
    return wall, cpu, (r.ds, r.rc, r.sim_time_s), (r.ssm.conflicts if r.ssm else -1)


def measure(case: str, agent: str, repeats: int) -> dict:
    """Median wall and CPU time with the device on and off, their ratios, and the conflicts it logged."""
    times: dict[bool, list[tuple[float, float]]] = {True: [], False: []}
    outcomes: dict[bool, set] = {True: set(), False: set()}
    conflicts = -1
    with tempfile.TemporaryDirectory() as tmp:
        _episode(case, agent, False, Path(tmp))  # warm-up: the OS file cache, the agent's imports
        for i in range(repeats):
            for ssm in ((True, False) if i % 2 == 0 else (False, True)):
                wall, cpu, outcome, logged = _episode(case, agent, ssm, Path(tmp))
                times[ssm].append((wall, cpu))
                outcomes[ssm].add(outcome)
                conflicts = logged if ssm else conflicts
    med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in times.items()}
    return {"case": case, "agent": agent, "repeats": repeats, "wall_on_s": round(med[True][0], 3),
            "wall_off_s": round(med[False][0], 3), "wall_ratio": round(med[True][0] / med[False][0], 4),
            "cpu_on_s": round(med[True][1], 3), "cpu_off_s": round(med[False][1], 3),
            "cpu_ratio": round(med[True][1] / med[False][1], 4), "conflicts": conflicts,
            "same_drive": outcomes[True] == outcomes[False] and len(outcomes[True]) == 1}


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and print one line per case (and the JSON with ``--json``)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", default=DEFAULT_CASES)
    parser.add_argument("--agent", default="analytic")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    rows = []
    for case in args.cases:
        row = measure(case, args.agent, args.repeats)
        rows.append(row)
        print(f"{Path(case).parent.name}/{Path(case).name}: wall {row['wall_off_s']:.2f} s -> {row['wall_on_s']:.2f} s "
              f"with SSM ({100 * (row['wall_ratio'] - 1):+.1f}%), CPU {100 * (row['cpu_ratio'] - 1):+.1f}%; "
              f"{row['conflicts']} conflicts logged; same drive: {row['same_drive']}", flush=True)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2) + "\n")
    return 0 if all(r["same_drive"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
