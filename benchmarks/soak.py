"""Soak benchmark: the API under mixed load with a CLI writer and a withdraw/restore loop beside it.

    python benchmarks/soak.py [--clients 16] [--seconds 60] [--dir /tmp/leapad-soak]

Starts `leapad serve api` on loopback over a fresh bank, then for the given time runs: N client threads
(create, list, get, search, stats), one thread that withdraws and restores acknowledged samples through the
API, a CLI writer (`leapad memory import` of fresh files, one process per import) and a hostile client (lone
surrogates, filters no endpoint applies, names too long, and the bundles of the hostile-case corpus in
tests/hostile.py, each of which must get a 4xx). At the end it prints the 5xx count, lost writes (acknowledged
samples missing from the database) and whether the search index equals the active rows, both in the server
(its vector count) and in the index file (`leapad db check`).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import hostile  # noqa: E402  (the hostile-case corpus the tests build)

KEY = "soak-key"
CAPTIONS = ["car, ego lane, 5-10m", "red traffic light, ego lane, 20-40m", "pedestrian, crossing, 5-10m",
            "bus, left lane, 10-20m", "stop sign, ego lane, 0-5m", "no critical objects"]


class Tally:
    """Counts shared by the threads."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.requests = self.errors_5xx = self.failures = 0
        self.hostile = self.hostile_accepted = 0
        self.acked: list[int] = []

    def record(self, response: httpx.Response | None) -> None:
        with self.lock:
            self.requests += 1
            if response is None:
                self.failures += 1
            elif response.status_code >= 500:
                self.errors_5xx += 1


def client_loop(base: str, stop: float, tally: Tally, seed: int) -> None:
    rng = random.Random(seed)
    with httpx.Client(base_url=base, headers={"X-API-Key": KEY}, timeout=30) as http:
        n = 0
        while time.time() < stop:
            n += 1
            kind = rng.random()
            try:
                if kind < 0.3:
                    cap = f"{rng.choice(CAPTIONS)}; truck, right lane, {seed}-{n}m"
                    r = http.post("/v1/memory", json={"scene_text": f"s {seed} {n}", "caption": cap, "reasoning": "r",
                                                      "decision": "STOP", "town": "soak",
                                                      "dedup_key": f"soak:{seed}:{n}"})
                    if r.status_code == 201:
                        with tally.lock:
                            tally.acked.append(r.json()["id"])
                elif kind < 0.55:
                    r = http.post("/v1/memory/search", json={"query": rng.choice(CAPTIONS), "k": 3})
                elif kind < 0.8:
                    r = http.get("/v1/memory", params={"limit": 20, "text": rng.choice(["car", "100%", "_"])})
                elif kind < 0.9:
                    r = http.get("/v1/memory/stats")
                else:
                    r = http.get(f"/v1/memory/{rng.randint(1, 2000)}")
            except httpx.HTTPError:
                r = None
            tally.record(r)


def curator_loop(base: str, stop: float, tally: Tally) -> None:
    rng = random.Random(7)
    with httpx.Client(base_url=base, headers={"X-API-Key": KEY}, timeout=30) as http:
        while time.time() < stop:
            with tally.lock:
                pool = list(tally.acked)
            if len(pool) < 5:
                time.sleep(0.1)
                continue
            ids = rng.sample(pool, 3)
            for path in ("/v1/memory/withdraw", "/v1/memory/restore" if rng.random() < 0.7 else None):
                if path:
                    try:
                        tally.record(http.post(path, json={"ids": ids}))
                    except httpx.HTTPError:
                        tally.record(None)


def _hostile_requests(work: Path) -> list[tuple[str, str, dict]]:
    """(method, path, httpx arguments) of requests that must each get a 4xx."""
    surrogate = '"\\ud800"'
    body = {"content-type": "application/json"}
    out = [("post", "/v1/memory", {"content": f'{{"scene_text": {surrogate}, "caption": "c", "reasoning": "r", '
                                              '"decision": "AC"}', "headers": body}),
           ("post", "/v1/memory/search", {"content": f'{{"query": {surrogate}}}', "headers": body}),
           ("post", "/v1/runs", {"json": {"cases": ["c" * 300], "agent": "sumo"}}),
           ("get", "/v1/memory", {"params": {"since": "2024-01-01"}}),
           ("get", "/v1/runs/abc/frames", {"params": {"case": "x" * 1000}})]
    outside = str(work / "outside")
    for n, probe in enumerate([lambda: hostile.additional_output(outside), lambda: hostile.device_output(outside),
                               lambda: hostile.include_outside("/etc/passwd"), hostile.external_dtd,
                               hostile.entity_bomb, hostile.include_fanout, hostile.gzip_bomb_config]):
        out.append(("post", "/v1/cases", {"params": {"name": f"hostile{n}"}, "content": hostile.zipped(probe())}))
    return out


def hostile_loop(base: str, stop: float, tally: Tally, work: Path) -> None:
    requests = _hostile_requests(work)
    with httpx.Client(base_url=base, headers={"X-API-Key": KEY}, timeout=60) as http:
        while time.time() < stop:
            for method, path, kwargs in requests:
                try:
                    r = getattr(http, method)(path, **kwargs)
                except httpx.HTTPError:
                    r = None
                tally.record(r)
                with tally.lock:
                    tally.hostile += 1
                    tally.hostile_accepted += r is not None and r.status_code < 400
                time.sleep(0.05)


def cli_writer(url: str, work: Path, stop: float, env: dict) -> tuple[int, int, int]:
    """Imports of 20 fresh samples each until ``stop``; returns (imports, samples added, failed imports)."""
    n = added = failed = 0
    while time.time() < stop:
        n += 1
        path = work / f"cli-{n}.jsonl"
        with path.open("w") as fh:
            for i in range(20):
                caption = f"{CAPTIONS[i % 6]}; cyclist, sidewalk, cli {n} {i}"
                fh.write(json.dumps({"messages": [{"role": "user", "content": f"cli {n} {i}"},
                                                  {"role": "assistant", "content": "## Reasoning\nr\n## Decision\nDC"}],
                                     "metadata": {"caption": caption, "town": "cli"}}) + "\n")
        out = subprocess.run([sys.executable, "-m", "leapad_service.cli", "memory", "import", str(path), "--memory", url],
                             capture_output=True, text=True, env=env)
        if out.returncode != 0:
            failed += 1
            continue
        added += int(out.stdout.split("added ")[1].split()[0])
    return n, added, failed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--dir", default="/tmp/leapad-soak")
    args = ap.parse_args()
    work = Path(args.dir)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    url = f"sqlite:///{work / 'bank.db'}"
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    env = {**os.environ, "LEAPAD_MEMORY__URL": url, "LEAPAD_API__API_KEY": KEY, "LEAPAD_API__RUNS_DIR": str(work / "runs"),
           "LEAPAD_API__UPLOADS_DIR": str(work / "uploads"), "LEAPAD_REFLECTION__QUEUE_PATH": str(work / "q.db")}
    server = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", "api", "--port", str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=open(work / "server.log", "w"))
    base = f"http://127.0.0.1:{port}"
    deadline = time.time() + 120
    while time.time() < deadline:
        try:
            if httpx.get(f"{base}/ready", timeout=2).status_code == 200:
                break
        except httpx.HTTPError:
            time.sleep(0.5)
    httpx.post(f"{base}/v1/memory", headers={"X-API-Key": KEY}, timeout=60,  # warm the encoder
               json={"scene_text": "warm", "caption": "warm", "reasoning": "r", "decision": "AC"})
    tally = Tally()
    t0 = time.time()
    stop = t0 + args.seconds
    threads = [threading.Thread(target=client_loop, args=(base, stop, tally, i)) for i in range(args.clients)]
    threads.append(threading.Thread(target=curator_loop, args=(base, stop, tally)))
    threads.append(threading.Thread(target=hostile_loop, args=(base, stop, tally, work)))
    cli_result: list[tuple[int, int, int]] = []
    threads.append(threading.Thread(target=lambda: cli_result.append(cli_writer(url, work, stop, env))))
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    elapsed = time.time() - t0
    time.sleep(1.5)  # a server syncs its index with others' writes at most every refresh_s (1 s)
    metrics = dict(line.rsplit(" ", 1) for line in
                   httpx.get(f"{base}/metrics", headers={"X-API-Key": KEY}).text.splitlines() if "{" not in line)
    server.terminate()
    server.wait(timeout=30)
    import sqlite3

    db = sqlite3.connect(work / "bank.db")
    stored = {r[0] for r in db.execute("SELECT id FROM memory_samples")}
    active = db.execute("SELECT count(*) FROM memory_samples WHERE withdrawn = 0").fetchone()[0]
    cli_rows = db.execute("SELECT count(*) FROM memory_samples WHERE town = 'cli'").fetchone()[0]
    imports, cli_added, cli_failed = cli_result[0]
    lost = [i for i in tally.acked if i not in stored]
    check = subprocess.run([sys.executable, "-m", "leapad_service.cli", "db", "check", "--memory", url], env=env,
                           capture_output=True, text=True)
    print(f"{args.clients} clients + curator + CLI writer for {elapsed:.0f} s on loopback")
    print(f"requests {tally.requests} ({tally.requests / elapsed:.0f}/s), 5xx {tally.errors_5xx}, "
          f"transport failures {tally.failures}")
    print(f"hostile requests {tally.hostile}, answered below 400 {tally.hostile_accepted} (each must get a 4xx); "
          f"written outside: {'yes' if (work / 'outside').exists() else 'nothing'}")
    print(f"API writes acknowledged {len(tally.acked)}, lost {len(lost)}; CLI imports {imports} "
          f"({cli_failed} failed), CLI samples reported {cli_added}, stored {cli_rows}, lost {cli_added - cli_rows}")
    print(f"server index vectors {metrics.get('leapad_index_vectors')} vs active rows {active} "
          f"(samples {metrics.get('leapad_memory_samples')}, withdrawn {metrics.get('leapad_memory_withdrawn')})")
    print("index file vs database (leapad db check): " + (check.stdout.strip().splitlines() or ["?"])[-1]
          + ("" if check.returncode == 0 else f"  BAD: {check.stderr.strip()}"))


if __name__ == "__main__":
    main()
