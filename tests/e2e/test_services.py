"""Service mode end to end: real uvicorn servers on loopback, the loop calling them, and the fallbacks."""

import socket
import threading
import time
from pathlib import Path

import pytest
import uvicorn
from fastapi import FastAPI
from fastapi.responses import PlainTextResponse

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.perception.scene import SceneBuilder
from leapad_service.services.apps import analytic_app, scene_app
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

pytestmark = pytest.mark.sumo


class Server:
    """A uvicorn server in a thread, on a free loopback port."""

    def __init__(self, app):
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        self.port = sock.getsockname()[1]
        sock.close()
        self.server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=self.port, log_level="error"))
        self.thread = threading.Thread(target=self.server.run, daemon=True)

    @property
    def url(self):
        return f"http://127.0.0.1:{self.port}"

    def __enter__(self):
        self.thread.start()
        deadline = time.time() + 20
        while not self.server.started and time.time() < deadline:
            time.sleep(0.05)
        assert self.server.started
        return self

    def __exit__(self, *exc):
        self.server.should_exit = True
        self.thread.join(timeout=10)


def garbage_app(delay=0.0):
    app = FastAPI()

    @app.post("/v1/decide")
    def decide():
        time.sleep(delay)
        return PlainTextResponse("{not json", media_type="application/json")

    return app


def drive(case, settings, agent):
    return run_episode(load_case(case), make_agent(agent, settings), settings, seed=3)


@pytest.fixture(scope="module")
def services():
    settings = Settings()
    with Server(scene_app(settings)) as scene, Server(analytic_app(settings)) as analytic:
        yield scene.url, analytic.url


def with_services(**services):
    return Settings(services={"timeout_s": 0.5, **services})


@pytest.mark.parametrize("case", ["signalized", "stop_sign", "pedestrian"])
def test_service_mode_matches_the_embedded_mode(constructed_cases, services, case):
    scene_url, analytic_url = services
    embedded = drive(constructed_cases[case], Settings(), "analytic")
    served = drive(constructed_cases[case], with_services(scene_url=scene_url, decider_url=analytic_url,
                                                          analytic_url=None), "service")
    assert served.result.fallbacks == 0
    assert [f.action for f in served.frames] == [f.action for f in embedded.frames]
    for key in ("ds", "rc", "is_", "sim_time_s", "decisions", "infractions"):
        assert getattr(served.result, key) == getattr(embedded.result, key)


@pytest.mark.slow
def test_dead_slow_or_garbage_deciders_fall_back_and_are_counted(constructed_cases, services):
    scene_url, analytic_url = services
    embedded = drive(constructed_cases["signalized"], Settings(), "analytic")
    dead = drive(constructed_cases["signalized"], with_services(scene_url=scene_url, decider_url="http://127.0.0.1:9",
                                                                analytic_url=analytic_url), "service")
    assert dead.result.fallbacks == dead.result.decisions > 0
    assert all("decider service" in f.fallback for f in dead.frames)
    assert dead.result.ds == embedded.result.ds and dead.result.infractions == []
    with Server(garbage_app()) as bad, Server(garbage_app(delay=1.0)) as slow:
        settings = Settings(decision_hz=1.0, services={"timeout_s": 0.2, "decider_url": bad.url,
                                                       "analytic_url": slow.url})
        out = drive(constructed_cases["clean"], settings, "service")
    assert out.result.fallbacks == out.result.decisions
    assert all("rules reasoner in the loop" in f.fallback for f in out.frames)
    assert any("ValidationError" in f.fallback for f in out.frames)
    assert any("Timeout" in f.fallback for f in out.frames)
    assert out.result.infractions == [] and out.result.status.value == "scored"


def test_a_decider_killed_mid_episode_hands_over_to_the_analytic_service(constructed_cases, services):
    scene_url, analytic_url = services
    inner = analytic_app(Settings())
    served = {"n": 0}

    async def die_after_20_decisions(scope, receive, send):
        if scope["type"] == "http":
            served["n"] += 1
            if served["n"] >= 20:
                doomed.server.should_exit = True  # the service goes down mid-episode
        await inner(scope, receive, send)

    doomed = Server(die_after_20_decisions)
    doomed.__enter__()
    out = drive(constructed_cases["signalized"], with_services(scene_url=scene_url, decider_url=doomed.url,
                                                               analytic_url=analytic_url), "service")
    doomed.thread.join(timeout=10)
    assert 0 < out.result.fallbacks < out.result.decisions
    assert out.frames[0].fallback is None and out.frames[-1].fallback.startswith("decider service")
    assert out.result.status.value == "scored" and out.result.infractions == []


@pytest.mark.slow
def test_leapad_serve_with_worker_processes_answers_like_the_embedded_scene(tmp_path):
    import subprocess
    import sys

    from observations import observation

    from leapad_service.services.transport import JsonConnection
    from leapad_service.services.wire import SceneReply

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", "scene", "--port", str(port),
                             "--workers", "2"], stderr=subprocess.PIPE)
    try:
        conn, obs, deadline = JsonConnection(f"http://127.0.0.1:{port}", 5.0, 1 << 20), observation(), time.time() + 90
        while True:
            try:
                reply = conn.post("/v1/scene", obs.model_dump_json().encode())
                break
            except OSError:
                assert time.time() < deadline and proc.poll() is None, "the service did not start"
                time.sleep(0.3)
        expected = SceneBuilder(Settings().perception).describe(obs)
        assert SceneReply.model_validate_json(reply).to_scene(obs).model_dump() == expected.model_dump()
        children = Path(f"/proc/{proc.pid}/task/{proc.pid}/children").read_text().split()
        assert len(children) >= 2  # uvicorn's supervisor runs the two workers
    finally:
        proc.terminate()
        proc.wait(timeout=30)
