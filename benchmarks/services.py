"""Benchmark: the HTTP services under concurrent clients, and the closed loop in service vs embedded mode.

    python benchmarks/services.py [--model CKPT --memory URL] [--clients 1 8 32] [--requests 400]

Starts `leapad serve scene|analytic[|heuristic]` as separate processes on loopback ports, replays the scenes
of one recorded test-town episode to each service from 1, 8 and 32 concurrent clients (decisions/s and
p50/p99 per call), then drives the same case once embedded and once through the services (steps/s each).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
import numpy as np

from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.learning.experiments import ObservationRecorder
from leapad_service.services.client import ServiceAgent
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

CASE = Path(__file__).resolve().parent.parent / "sumo_scenarios/towns/grid_signals/short/00.sumocfg"


def start(service: str, port: int, extra: list[str]) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", service, "--port", str(port), *extra],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{port}/health", timeout=1).status_code == 200:
                return proc
        except httpx.HTTPError:
            time.sleep(0.2)
    proc.kill()
    raise SystemExit(f"{service} service did not start")


def load(url: str, bodies: list[bytes], clients: int, requests: int) -> tuple[float, float, float]:
    """(decisions/s, p50 ms, p99 ms) of ``requests`` calls spread over ``clients`` threads."""
    lat: list[float] = []
    lock = threading.Lock()

    def worker(n: int) -> None:
        with httpx.Client(timeout=10) as c:
            mine = []
            for i in range(n):
                t = time.perf_counter()
                c.post(url, content=bodies[i % len(bodies)], headers={"content-type": "application/json"})
                mine.append((time.perf_counter() - t) * 1000)
        with lock:
            lat.extend(mine)

    per = max(requests // clients, 1)
    threads = [threading.Thread(target=worker, args=(per,)) for _ in range(clients)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    a = np.asarray(lat)
    return len(a) / wall, float(np.percentile(a, 50)), float(np.percentile(a, 99))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model")
    ap.add_argument("--memory")
    ap.add_argument("--clients", type=int, nargs="+", default=[1, 8, 32])
    ap.add_argument("--requests", type=int, default=400)
    ap.add_argument("--case", default=str(CASE))
    args = ap.parse_args()
    base = Settings()
    procs = {"scene": start("scene", 18101, []), "analytic": start("analytic", 18103, [])}
    if args.model and args.memory:
        procs["heuristic"] = start("heuristic", 18102, ["--model", args.model, "--memory", args.memory])
    try:
        spec = load_case(args.case)
        recorder = ObservationRecorder(AnalyticAgent(base))
        run_episode(spec, recorder, base, 42)
        scenes = [AnalyticAgent(base).scenes.describe(o) for o in recorder.observations]
        bodies = {
            "scene": [o.model_dump_json().encode() for o in recorder.observations],
            "analytic": [('{"scene": %s, "episode": "bench"}' % s.model_dump_json()).encode() for s in scenes],
        }
        bodies["heuristic"] = bodies["analytic"]
        ports = {"scene": (18101, "/v1/scene"), "analytic": (18103, "/v1/decide"), "heuristic": (18102, "/v1/decide")}
        print(f"{'service':10s} {'clients':>7s} {'calls/s':>9s} {'p50 ms':>8s} {'p99 ms':>8s}")
        for name in procs:
            port, path = ports[name]
            for c in args.clients:
                rate, p50, p99 = load(f"http://127.0.0.1:{port}{path}", bodies[name], c, args.requests)
                print(f"{name:10s} {c:7d} {rate:9.1f} {p50:8.2f} {p99:8.2f}")
        served_settings = Settings(services={"scene_url": "http://127.0.0.1:18101",
                                             "decider_url": "http://127.0.0.1:18103", "analytic_url": None})
        embedded_run = run_episode(spec, AnalyticAgent(base), base, 42)
        served = run_episode(spec, ServiceAgent(served_settings), served_settings, 42)
        e_rate = embedded_run.steps / embedded_run.loop_wall_s
        s_rate = served.steps / served.loop_wall_s
        print(f"closed loop on {Path(args.case).name}: embedded {e_rate:.0f} steps/s, service mode {s_rate:.0f} steps/s, "
              f"ratio {s_rate / e_rate:.2f} (target >= 0.5); fallbacks {served.result.fallbacks}, "
              f"same DS {served.result.ds == embedded_run.result.ds}")
    finally:
        for p in procs.values():
            p.terminate()
            p.wait(timeout=10)


if __name__ == "__main__":
    main()
