"""Benchmark: the closed loop's own overhead over raw libsumo stepping, on one case, in one run.

Runs the same case alternately (a) as a closed-loop episode with a trivial constant agent (``always-ac``:
state reading, scoring, the executor's PID and its commands, decisions at 2 Hz) and (b) as bare
``libsumo.simulationStep()`` calls that replay the ego commands (speed, lane changes) recorded in (a), so
both runs simulate exactly the same traffic. Prints steps/s of each (best and median of the repeats) and
their ratio, by wall time and by CPU time (libsumo runs in this process, so CPU time is the part of the
figure that other users of a shared machine do not move), and the loop's time outside
``simulationStep`` measured inside the same episodes.

Each repeat also drives the same closed-loop episode over TraCI (a plain ``sumo`` behind a socket, the way
TraCI-based platforms step SUMO) in a child process started once per case (``LEAPAD_TRACI=true``), and the
libsumo/TraCI steps/s ratio is printed (``--no-traci`` skips it).

    python benchmarks/loop_overhead.py [CASE.sumocfg ...] [--repeats 11] [--no-traci]

By default it runs the test town's first long route and a pedestrian-dense route (ped_crossings).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import libsumo

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.sim import sumo_api
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode
from leapad_service.sim.world import SumoWorld

TOWNS = Path(__file__).resolve().parent.parent / "sumo_scenarios/towns"
#: the test town's first long route, and a pedestrian-dense one (1800 persons walking and crossing)
DEFAULT_CASES = [str(TOWNS / "grid_signals/long/00.sumocfg"), str(TOWNS / "ped_crossings/long/00.sumocfg")]


class RecordingWorld(SumoWorld):
    """A SumoWorld that logs, for every step, the commands the loop sent to SUMO before it."""

    log: list[list[tuple[str, float]]] = []
    step_s: list[float] = []  #: wall time of each simulationStep

    def __init__(self, settings: Settings) -> None:
        super().__init__(settings)
        self._pending: list[tuple[str, float]] = []

    def step(self) -> None:
        RecordingWorld.log.append(self._pending)
        self._pending = []
        t0 = time.perf_counter()
        super().step()
        RecordingWorld.step_s.append(time.perf_counter() - t0)

    def command_speed(self, speed: float) -> None:
        if speed != self._commanded:
            self._pending.append(("speed", speed))
        super().command_speed(speed)

    def change_lane(self, direction: int) -> bool:
        asked = super().change_lane(direction)
        if asked:
            self._pending.append(("lane", direction))
        return asked


@dataclass
class Run:
    """One measured run of a case."""

    steps: int
    wall_s: float
    cpu_s: float
    sumo_s: float = 0.0  #: wall time inside simulationStep (closed loop only)


def closed_loop(spec, settings: Settings, seed: int, agent: str) -> tuple[Run, list]:
    """One episode; returns its measurement and the commands sent before each of its steps."""
    import leapad_service.sim.episode as episode

    RecordingWorld.log, RecordingWorld.step_s = [], []
    episode.SumoWorld = RecordingWorld  # record the commands without touching the loop's code
    try:
        out = run_episode(spec, make_agent(agent, settings), settings, seed)
    finally:
        episode.SumoWorld = SumoWorld
    n = out.steps
    run = Run(n, out.loop_wall_s, out.loop_cpu_s, sum(RecordingWorld.step_s[-n:]) if n else 0.0)
    return run, RecordingWorld.log[-n:] if n else []


def raw_replay(world: SumoWorld, spec, settings: Settings, seed: int, commands: list) -> Run:
    """Bare simulationStep calls replaying ``commands`` from the ego's insertion."""
    ego, v = settings.ego_id, libsumo.vehicle
    world.start(spec, seed)
    world.wait_for_ego()
    v.setMaxSpeed(ego, settings.v_max)
    v.setSpeedMode(ego, 32)
    v.setLaneChangeMode(ego, 0)
    t0, c0 = time.perf_counter(), time.process_time()
    for step_commands in commands:
        for kind, value in step_commands:
            if kind == "speed":
                v.setSpeed(ego, value)
            else:
                v.changeLaneRelative(ego, int(value), settings.step_length)
        libsumo.simulationStep()
    return Run(len(commands), time.perf_counter() - t0, time.process_time() - c0)


class TraciChild:
    """A child process that drives closed-loop episodes over TraCI, one per request, for interleaved timing."""

    def __init__(self, case: str, seed: int, agent: str) -> None:
        env = {**os.environ, "LEAPAD_TRACI": "true"}
        self.proc = subprocess.Popen([sys.executable, __file__, "--traci-child", case, "--seed", str(seed),
                                      "--agent", agent],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env, text=True)

    def run(self) -> Run:
        """One episode; its figures as the child measured them."""
        self.proc.stdin.write("run\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError("the TraCI child exited")
        return Run(**json.loads(line))

    def close(self) -> None:
        """End the child (and with it its sumo)."""
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def traci_child(case: str, seed: int, agent: str) -> None:
    """The child's side: an episode per line on stdin, its Run as a JSON line on stdout."""
    if not sumo_api.TRACI:
        raise SystemExit("the TraCI child needs LEAPAD_TRACI=true")
    # sumo inherits fds 1 and 2 and reports there the world's person-or-vehicle probes of collision partners
    # ("Person 'car1' is not known"): give it /dev/null, keep the replies and Python's errors on copies
    replies = os.fdopen(os.dup(1), "w")
    sys.stderr = os.fdopen(os.dup(2), "w")
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    settings = Settings()
    spec = load_case(case, ego_id=settings.ego_id)
    for _ in sys.stdin:
        run, _ = closed_loop(spec, settings, seed, agent)
        print(json.dumps(run.__dict__), file=replies, flush=True)
    sumo_api.libsumo.close()


def measure(case: str, settings: Settings, repeats: int, seed: int, agent: str, traci: bool) -> tuple[list[Run], ...]:
    """(raw runs, loop runs, TraCI loop runs) of ``repeats`` alternating runs of ``case``."""
    spec = load_case(case, ego_id=settings.ego_id)
    world = SumoWorld(settings)
    child = TraciChild(case, seed, agent) if traci else None
    raw, loop, over_traci = [], [], []
    try:
        for _ in range(repeats):
            run, commands = closed_loop(spec, settings, seed, agent)
            loop.append(run)
            raw.append(raw_replay(world, spec, settings, seed, commands))
            if child is not None:
                over_traci.append(child.run())
                if over_traci[-1].steps != run.steps:
                    raise RuntimeError(f"TraCI drove {over_traci[-1].steps} steps, libsumo {run.steps}")
    finally:
        if child is not None:
            child.close()
    return raw, loop, over_traci


def report(case: str, raw: list[Run], loop: list[Run], over_traci: list[Run]) -> None:
    """Print one case's figures."""
    print(f"case {case}: {loop[0].steps} steps per episode, {len(loop)} repeats")
    for name, runs in (("raw libsumo", raw), ("closed loop", loop)):
        wall = [r.steps / r.wall_s for r in runs]
        cpu = [r.steps / r.cpu_s for r in runs]
        print(f"  {name:12s} wall: best {max(wall):7.1f} steps/s, median {statistics.median(wall):7.1f} "
              f"(all: {', '.join(f'{r:.0f}' for r in wall)}); CPU: median {statistics.median(cpu):7.1f} steps/s")
    best = min(r.wall_s for r in loop) / min(r.wall_s for r in raw)
    median = statistics.median(r.wall_s for r in loop) / statistics.median(r.wall_s for r in raw)
    cpu = statistics.median(lo.cpu_s / ra.cpu_s for lo, ra in zip(loop, raw))
    outside = statistics.median(1.0 - r.sumo_s / r.wall_s for r in loop)
    print(f"  loop/raw time: wall best {best:.3f}, wall median {median:.3f}, CPU median of pairs {cpu:.3f} -> "
          f"loop overhead {100 * (best - 1):+.1f}% (wall best), {100 * (median - 1):+.1f}% (wall median), "
          f"{100 * (cpu - 1):+.1f}% (CPU); target <= 12%")
    print(f"  inside the loop's own episodes: {100 * outside:.1f}% of its wall time is outside simulationStep "
          f"(median)", flush=True)
    if over_traci:
        rates = [r.steps / r.wall_s for r in over_traci]
        ratio = statistics.median(t.wall_s / lo.wall_s for lo, t in zip(loop, over_traci))
        print(f"  TraCI loop   wall: best {max(rates):7.1f} steps/s, median {statistics.median(rates):7.1f} "
              f"(all: {', '.join(f'{r:.0f}' for r in rates)})")
        print(f"  libsumo/TraCI loop steps/s: median of pairs {ratio:.2f}x, best/best "
              f"{min(r.wall_s for r in over_traci) / min(r.wall_s for r in loop):.2f}x; target >= 5x")
        extra = statistics.median((t.wall_s - lo.wall_s) / lo.steps for lo, t in zip(loop, over_traci))
        step = statistics.median(lo.sumo_s / lo.steps for lo in loop)
        print(f"  TraCI adds {1000 * extra:.3f} ms per step (median of pairs), where SUMO's own step takes "
              f"{1000 * step:.3f} ms in the libsumo loop", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", default=DEFAULT_CASES)
    parser.add_argument("--repeats", type=int, default=11)
    parser.add_argument("--seed", type=int, default=42)
    parser.add_argument("--agent", default="always-ac",
                        help="the loop's agent (always-ac: constant, no perception; a perceiving one such as "
                             "analytic adds the context subscriptions and the scene to both clients)")
    parser.add_argument("--no-traci", action="store_true", help="skip the TraCI comparison")
    parser.add_argument("--traci-child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.traci_child:
        return traci_child(args.traci_child, args.seed, args.agent)
    settings = Settings()
    print(f"agent {args.agent}; load average at start: {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    for case in args.cases:
        report(case, *measure(case, settings, args.repeats, args.seed, args.agent, not args.no_traci))
    print(f"load average at end: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
