"""Benchmark: the closed loop's own overhead over raw libsumo stepping, on one case, in one run.

Runs the same case alternately (a) as a closed-loop episode with a trivial constant agent (``always-ac``:
state reading, executor, scoring, decisions at 2 Hz) and (b) as raw ``libsumo.simulationStep()`` calls for
the same number of steps from the ego's insertion, and prints steps/s of each and their ratio.

    python benchmarks/loop_overhead.py [CASE.sumocfg] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import libsumo

from leapad_service.config import Settings
from leapad_service.decision.reference import AlwaysAccelerateAgent
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode
from leapad_service.sim.world import EXECUTOR_LANE_CHANGE_MODE, UNSAFE_SPEED_MODE, SumoWorld

DEFAULT_CASE = Path(__file__).resolve().parent.parent / "sumo_scenarios/towns/grid_signals/long/00.sumocfg"


def raw_steps_per_s(world: SumoWorld, settings: Settings, spec, seed: int, steps: int) -> float:
    """Steps/s of bare simulationStep calls after the ego's insertion.

    The ego gets the trivial agent's behaviour without the loop (checks off, one constant speed command),
    so both runs simulate the same traffic.
    """
    world.start(spec, seed)
    world.wait_for_ego()
    ego = settings.ego_id
    libsumo.vehicle.setSpeedMode(ego, UNSAFE_SPEED_MODE)
    libsumo.vehicle.setLaneChangeMode(ego, EXECUTOR_LANE_CHANGE_MODE)
    libsumo.vehicle.setSpeed(ego, settings.v_max)
    t0 = time.perf_counter()
    for _ in range(steps):
        libsumo.simulationStep()
    return steps / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=str(DEFAULT_CASE))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=42)
    args = parser.parse_args()
    settings = Settings()
    spec = load_case(args.case, ego_id=settings.ego_id)
    world = SumoWorld(settings)
    loop_rates, raw_rates = [], []
    for _ in range(args.repeats):
        out = run_episode(spec, AlwaysAccelerateAgent(), settings, args.seed)
        loop_rates.append(out.steps / out.loop_wall_s)
        raw_rates.append(raw_steps_per_s(world, settings, spec, args.seed, out.steps))
    loop, raw = statistics.median(loop_rates), statistics.median(raw_rates)
    print(f"case: {args.case}")
    print(f"steps per episode: {out.steps} (sim {out.result.sim_time_s:.0f} s), repeats: {args.repeats}")
    print(f"raw libsumo:   {raw:8.1f} steps/s (median; all: {', '.join(f'{r:.0f}' for r in raw_rates)})")
    print(f"closed loop:   {loop:8.1f} steps/s (median; all: {', '.join(f'{r:.0f}' for r in loop_rates)})")
    print(f"ratio raw/loop: {raw / loop:.3f}  -> loop overhead {100.0 * (raw / loop - 1.0):+.1f}% (target <= 15%)")


if __name__ == "__main__":
    main()
