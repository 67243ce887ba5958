"""Benchmark: the HTTP services under concurrent clients, batched System I, and the closed loop in service vs
embedded mode.

    python benchmarks/services.py [--model CKPT --memory URL] [--clients 1 8 32] [--requests 400]
                                  [--workers 1] [--repeats 5] [--in-flight 16] [--json DIR]

Starts `leapad serve scene|analytic[|heuristic] --workers N` as separate processes on loopback ports, replays
the scenes of one recorded test-town episode to each service from 1, 8 and 32 concurrent clients (calls/s and
p50/p99 per call, with the loop's own HTTP client). With a model, it replays the same scenes to two heuristic
services, one deciding one request at a time and one batching the requests in flight, from 1 and from
``--in-flight`` clients (decisions/s, and whether every scene got the same decision from both). Then it drives
the same case alternately embedded and through the services, in each service mode: the scene described in
the loop and decided by the service (the default), the combined scene+decide call, and separate scene and
decide calls; steps/s of each (best and median of the repeats) and their ratios to embedded (of the medians,
and the median of each repeat's own ratio, which a slow moment of the machine moves less). The load average is printed
before and after: a ratio measured above 1.5 per CPU is reported as not a result. ``--json DIR`` writes the
figures as lists of flat records (calls.json, batching.json, batching_model.json, loop.json) for a results
page. With a model it also times the model's own cost per decision in the benchmark's process, one by one and
in batches of ``--in-flight`` (no HTTP).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import numpy as np

from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.evaluation.experiments import ObservationRecorder
from leapad_service.schemas import Decision
from leapad_service.services.client import ServiceAgent
from leapad_service.services.transport import JsonConnection
from leapad_service.services.wire import DecideRequest, SceneDecideRequest
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

CASE = Path(__file__).resolve().parent.parent / "sumo_scenarios/towns/grid_signals/short/00.sumocfg"
PORTS = {"scene": 18101, "heuristic": 18102, "analytic": 18103, "heuristic-1by1": 18104}
BUSY_LOAD_PER_CPU = 1.5


def start(service: str, workers: int, extra: list[str], env: dict[str, str] | None = None,
          port_of: str | None = None) -> subprocess.Popen:
    """`leapad serve SERVICE` on its loopback port, once its /health answers."""
    port = PORTS[port_of or service]
    proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", service, "--port", str(port),
                             "--workers", str(workers), *extra], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, "LEAPAD_ACCESS_LOG": "false", **(env or {})})
    deadline = time.time() + 120
    while time.time() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/health", timeout=1) as r:
                if r.status == 200:
                    return proc
        except OSError:
            time.sleep(0.3)
    proc.kill()
    raise SystemExit(f"{service} service did not start")


def load(url: str, path: str, bodies: list[bytes], clients: int, requests: int,
         replies: dict[int, bytes] | None = None) -> tuple[float, float, float]:
    """(calls/s, p50 ms, p99 ms) of ``requests`` calls spread over ``clients`` threads; ``replies`` collects
    the reply to each body (by its index)."""
    lat: list[float] = []
    lock = threading.Lock()

    def worker(n: int, offset: int) -> None:
        conn, mine = JsonConnection(url, 10.0, 1 << 24), []
        for i in range(n):
            j = (offset + i) % len(bodies)
            t = time.perf_counter()
            reply = conn.post(path, bodies[j])
            mine.append((time.perf_counter() - t) * 1000)
            if replies is not None:
                replies[j] = reply
        conn.close()
        with lock:
            lat.extend(mine)

    per = max(requests // clients, 1)
    threads = [threading.Thread(target=worker, args=(per, k * 7)) for k in range(clients)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    a = np.asarray(lat)
    return len(a) / wall, float(np.percentile(a, 50)), float(np.percentile(a, 99))


def summary(rates: list[float]) -> str:
    return f"best {max(rates):7.1f}, median {statistics.median(rates):7.1f} steps/s"


def busy(load_avg: float) -> bool:
    return load_avg > BUSY_LOAD_PER_CPU * (os.cpu_count() or 1)


def in_process(settings: Settings, scenes: list, batch: int) -> dict[str, object]:
    """The model's own cost per decision, in this process, deciding the scenes one by one and ``batch`` at a
    time (best of 3 passes over them): what batching saves before any HTTP."""
    from leapad_service.learning.heuristic import HeuristicAgent

    agent = HeuristicAgent(settings)
    agent.decide_scenes(scenes)  # the texts' embeddings cached, as in a long-running service
    cost = {}
    for size in (1, batch):
        passes = []
        for _ in range(3):
            t = time.perf_counter()
            for i in range(0, len(scenes), size):
                agent.decide_scenes(scenes[i:i + size])
            passes.append((time.perf_counter() - t) * 1000 / len(scenes))
        cost[size] = min(passes)
    agent.close()
    print(f"  in this process: {cost[1]:.3f} ms a decision one by one, {cost[batch]:.3f} ms in batches of {batch} "
          f"({cost[1] / cost[batch]:.2f}x)")
    return {"service": "in process (no HTTP)", "ms_per_decision_batch_1": round(cost[1], 3),
            f"ms_per_decision_batch_{batch}": round(cost[batch], 3), "ratio": round(cost[1] / cost[batch], 2)}


def batched(bodies: list[bytes], in_flight: int, requests: int) -> list[dict[str, object]]:
    """Decisions/s of the one-by-one and the batched heuristic service from 1 and ``in_flight`` clients, and
    whether both decided every scene alike (one record per service)."""
    print(f"System I service, one by one vs batched, {len(bodies)} recorded scenes:")
    print(f"  {'service':10s} {'clients':>7s} {'decisions/s':>12s} {'p50 ms':>8s}")
    rates, actions = {}, {}
    for name in ("heuristic-1by1", "heuristic"):
        replies: dict[int, bytes] = {}
        for clients in (1, in_flight):
            rate, p50, _ = load(f"http://127.0.0.1:{PORTS[name]}", "/v1/decide", bodies, clients,
                                max(requests, 4 * len(bodies)), replies)
            rates[name, clients] = rate
            print(f"  {name:14s} {clients:3d} {rate:12.1f} {p50:8.2f}", flush=True)
        actions[name] = {j: Decision.model_validate_json(r).action for j, r in replies.items()}
    same = actions["heuristic"] == actions["heuristic-1by1"]
    records: list[dict[str, object]] = [
        {"service": name, "decisions_per_s_1_client": round(rates[name, 1], 1),
         f"decisions_per_s_{in_flight}_clients": round(rates[name, in_flight], 1),
         "ratio": round(rates[name, in_flight] / rates[name, 1], 2), "same_decisions": same}
        for name in ("heuristic-1by1", "heuristic")]
    print(f"  {in_flight} in flight / 1 client: batched {rates['heuristic', in_flight] / rates['heuristic', 1]:.2f}x "
          f"(target >= 8), one by one {rates['heuristic-1by1', in_flight] / rates['heuristic-1by1', 1]:.2f}x; "
          f"same decisions on all {len(actions['heuristic'])} scenes: {same}")
    return records


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model")
    ap.add_argument("--memory")
    ap.add_argument("--clients", type=int, nargs="+", default=[1, 8, 32])
    ap.add_argument("--requests", type=int, default=400)
    ap.add_argument("--workers", type=int, default=1, help="worker processes per service")
    ap.add_argument("--repeats", type=int, default=5, help="closed-loop episodes per mode")
    ap.add_argument("--in-flight", type=int, default=16, help="clients against the batched System I service")
    ap.add_argument("--case", default=str(CASE))
    ap.add_argument("--json", type=Path, help="folder to write the figures to, as JSON records")
    args = ap.parse_args()
    tables: dict[str, list[dict[str, object]]] = {"calls": [], "batching": [], "batching_model": [], "loop": []}
    base = Settings()
    start_load = os.getloadavg()[0]
    print(f"load average at start: {start_load:.2f} on {os.cpu_count()} CPUs; {args.workers} worker(s)/service")
    procs = {"scene": start("scene", args.workers, []), "analytic": start("analytic", args.workers, [])}
    if args.model and args.memory:
        model = ["--model", args.model, "--memory", args.memory]
        procs["heuristic"] = start("heuristic", args.workers, model)
        procs["heuristic-1by1"] = start("heuristic", args.workers, model, {"LEAPAD_SERVICES__MAX_BATCH": "1"},
                                        port_of="heuristic-1by1")
    try:
        spec = load_case(args.case)
        recorder = ObservationRecorder(AnalyticAgent(base))
        run_episode(spec, recorder, base, 42)
        scenes = [AnalyticAgent(base).scenes.describe(o) for o in recorder.observations]
        decide = [DecideRequest(scene=s, episode="bench").model_dump_json().encode() for s in scenes]
        combined = [SceneDecideRequest(observation=o, episode="bench").model_dump_json().encode()
                    for o in recorder.observations]
        calls = {"scene": [("/v1/scene", [o.model_dump_json().encode() for o in recorder.observations])],
                 "analytic": [("/v1/decide", decide), ("/v1/scene-decide", combined)],
                 "heuristic": [("/v1/decide", decide), ("/v1/scene-decide", combined)]}
        print(f"{'service':10s} {'endpoint':17s} {'clients':>7s} {'calls/s':>9s} {'p50 ms':>8s} {'p99 ms':>8s}")
        for name in ("scene", "analytic", "heuristic"):
            for path, bodies in calls[name] if name in procs else []:
                for c in args.clients:
                    rate, p50, p99 = load(f"http://127.0.0.1:{PORTS[name]}", path, bodies, c, args.requests)
                    print(f"{name:10s} {path:17s} {c:7d} {rate:9.1f} {p50:8.2f} {p99:8.2f}", flush=True)
                    tables["calls"].append({"service": name, "endpoint": path, "clients": c,
                                            "calls_per_s": round(rate, 1), "p50_ms": round(p50, 3),
                                            "p99_ms": round(p99, 3)})
        if "heuristic" in procs:
            tables["batching"] = batched(decide, args.in_flight, args.requests)
            model = Settings(heuristic={"model": args.model}, memory={"url": args.memory})
            tables["batching_model"] = [in_process(model, scenes, args.in_flight)]
        scene_url, decider = f"http://127.0.0.1:{PORTS['scene']}", f"http://127.0.0.1:{PORTS['analytic']}"
        modes = {"embedded": (base, AnalyticAgent(base)),
                 "loop scene": (s := Settings(services={"decider_url": decider, "analytic_url": None}),
                                ServiceAgent(s)),
                 "combined": (s := Settings(services={"scene_url": scene_url, "decider_url": decider,
                                                      "analytic_url": None}), ServiceAgent(s)),
                 "separate": (s := Settings(services={"scene_url": scene_url, "decider_url": decider,
                                                      "analytic_url": None, "combined": False}), ServiceAgent(s))}
        rates: dict[str, list[float]] = {m: [] for m in modes}
        results = {}
        for _ in range(args.repeats):  # alternate, so a change in the machine's load hits every mode alike
            for mode, (settings, agent) in modes.items():
                out = run_episode(spec, agent, settings, 42)
                rates[mode].append(out.steps / out.loop_wall_s)
                results[mode] = out.result
        print(f"closed loop on {Path(args.case).name} (analytic decider), {args.repeats} repeats per mode:")
        for mode in modes:
            print(f"  {mode:10s} {summary(rates[mode])}; fallbacks {results[mode].fallbacks}, "
                  f"same DS as embedded {results[mode].ds == results['embedded'].ds}")
        end_load = os.getloadavg()[0]
        verdict = (f"NOT A RESULT: the load average was {max(start_load, end_load):.2f} on {os.cpu_count()} CPUs"
                   if busy(start_load) or busy(end_load) else "idle machine")
        for mode in ("loop scene", "combined", "separate"):
            best = max(rates[mode]) / max(rates["embedded"])
            median = statistics.median(rates[mode]) / statistics.median(rates["embedded"])
            paired = statistics.median(a / b for a, b in zip(rates[mode], rates["embedded"], strict=True))
            print(f"  service ({mode}) / embedded: best {best:.2f}, median {median:.2f}, median of the repeats' "
                  f"ratios {paired:.2f} (target >= 0.8; {verdict})")
        for mode in modes:
            tables["loop"].append({
                "mode": mode, "repeats": args.repeats, "best_steps_per_s": round(max(rates[mode]), 1),
                "median_steps_per_s": round(statistics.median(rates[mode]), 1),
                "median_ratio": round(statistics.median(rates[mode]) / statistics.median(rates["embedded"]), 3),
                "paired_ratio": round(statistics.median(a / b for a, b in zip(rates[mode], rates["embedded"],
                                                                              strict=True)), 3),
                "same_ds": results[mode].ds == results["embedded"].ds, "fallbacks": results[mode].fallbacks,
                "load_start": round(start_load, 2), "load_end": round(end_load, 2)})
        print(f"load average at end: {end_load:.2f}")
        if args.json:
            args.json.mkdir(parents=True, exist_ok=True)
            for name, records in tables.items():
                if records:
                    (args.json / f"{name}.json").write_text(json.dumps(records, indent=1) + "\n")
    finally:
        for p in procs.values():
            p.terminate()
            p.wait(timeout=30)


if __name__ == "__main__":
    main()
