"""The scene, heuristic and analytic services; requests and replies are the loop's schemas.

The hot endpoints (``/v1/scene``, ``/v1/decide``, ``/v1/scene-decide``) are answered in front of FastAPI
(:mod:`.fast_paths`): the raw body validated by pydantic-core's JSON parser in one pass, the reply written
by the models' own serialisers. FastAPI serves the rest (``/health``, the OpenAPI document, which describes
the hot endpoints too). CPU-bound work runs on the event loop, so a call does not hop to a thread;
parallelism comes from ``leapad serve ... --workers N`` processes. The LLM decider blocks on the network,
so it runs in threads. The heuristic service decides the requests in flight in batches (:mod:`.batching`) with
the attention model, and one at a time in a thread with the language model, each episode's KV cache apart.
"""

from __future__ import annotations

import logging
import threading
from collections import OrderedDict
from collections.abc import Awaitable, Callable
from pathlib import Path

from fastapi import FastAPI
from fastapi.concurrency import run_in_threadpool
from pydantic import BaseModel

from leapad_service import __version__
from leapad_service.config import Settings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import Decision, Observation, SceneDescription
from leapad_service.services.batching import BatchStats, DecisionBatcher
from leapad_service.services.fast_paths import FastPaths, Handler, parse
from leapad_service.services.openapi import HotRoute, document_routes
from leapad_service.services.wire import (
    DecideRequest,
    SceneDecideReply,
    SceneDecideRequest,
    SceneReply,
    decision_json,
    scene_decide_json,
    scene_reply_json,
)

_EPISODES = 256  # rules state kept for this many concurrent episodes
#: decides on a scene for an episode id, awaited (on the loop, in a thread, or through a batcher)
AsyncDecide = Callable[[SceneDescription, str], Awaitable[Decision]]

log = logging.getLogger(__name__)


class Health(BaseModel):
    """Liveness and what the service is."""

    status: str = "ok"
    service: str
    version: str = __version__


def _base(name: str) -> FastAPI:
    app = FastAPI(title=f"leapad {name} service", version=__version__)
    log.info("%s service built (leapad %s)", name, __version__)

    @app.get("/health", response_model=Health)
    def health() -> Health:
        return Health(service=name)

    return app


def _serve(app: FastAPI, settings: Settings, handlers: dict[str, Handler],
           docs: dict[str, HotRoute]) -> FastPaths:
    document_routes(app, docs)
    return FastPaths(app, handlers, settings.services.max_body_bytes)


def scene_app(settings: Settings) -> FastPaths:
    """Perception snapshot in, scene description (critical objects, text, caption) out."""
    builder = SceneBuilder(settings.perception)

    async def scene(body: bytes) -> bytes:
        """Observation -> the scene without the observation's own ego state and route (the caller has them)."""
        return scene_reply_json(builder.describe(parse(Observation, body)))

    return _serve(_base("scene"), settings, {"/v1/scene": scene},
                  {"/v1/scene": HotRoute(Observation, SceneReply, "the scene understanding of an observation")})


def _decider(app: FastAPI, settings: Settings, decide: AsyncDecide) -> FastPaths:
    """Serve ``/v1/decide`` (scene -> decision) and ``/v1/scene-decide`` (observation -> scene and decision)."""
    builder = SceneBuilder(settings.perception)

    async def run(scene: SceneDescription, episode: str) -> Decision:
        decision = await decide(scene, episode)
        if decision.fallback:
            log.warning("episode %s: fallback: %s", episode or "-", decision.fallback)
        return decision

    async def decide_scene(body: bytes) -> bytes:
        """{scene, episode} -> the decision (without the scene it was made on)."""
        req = parse(DecideRequest, body)
        return decision_json(await run(req.scene, req.episode))

    async def scene_decide(body: bytes) -> bytes:
        """{observation, episode} -> scene understanding and the decision in one round trip."""
        req = parse(SceneDecideRequest, body)
        scene = builder.describe(req.observation)
        return scene_decide_json(scene, await run(scene, req.episode))

    return _serve(app, settings, {"/v1/decide": decide_scene, "/v1/scene-decide": scene_decide},
                  {"/v1/decide": HotRoute(DecideRequest, Decision, "a decision on a described scene"),
                   "/v1/scene-decide": HotRoute(SceneDecideRequest, SceneDecideReply,
                                                "scene understanding and a decision in one round trip")})


def analytic_app(settings: Settings) -> FastPaths:
    """Scene in, the Analytic Process's decision out (rules backend state kept per episode)."""
    app = _base("analytic")
    if settings.analytic.backend == "llm":
        from leapad_service.decision.analytic.agent import AnalyticAgent

        agent = AnalyticAgent(settings)

        async def ask(scene: SceneDescription, episode: str) -> Decision:
            decision: Decision = await run_in_threadpool(agent.decide_scene, scene)
            return decision

        return _decider(app, settings, ask)
    reasoners: OrderedDict[str, RuleReasoner] = OrderedDict()

    async def decide(scene: SceneDescription, episode: str) -> Decision:
        r = reasoners.get(episode)
        if r is None:
            r = reasoners[episode] = RuleReasoner(settings.analytic.rules, settings.v_max,
                                                  settings.scoring.stop_sign_zone_m)
            while len(reasoners) > _EPISODES:
                reasoners.popitem(last=False)
        reasoners.move_to_end(episode)
        return r.decide(scene)

    return _decider(app, settings, decide)


def heuristic_app(settings: Settings) -> FastPaths:
    """Scene in, the Heuristic Process's decision out. The model folder says which System I: a `leapad train`
    checkpoint (or a folder of them) is the attention model, whose requests in flight are decided in batches
    of up to ``LEAPAD_SERVICES__MAX_BATCH``; a Hugging Face folder (``config.json``, e.g. from `leapad
    train-lm`) is the language model, which decides one request at a time in a thread, keeping each
    episode's KV cache apart."""
    app = _base("heuristic")
    if is_language_model(settings.heuristic.model):
        return _decider(app, settings, _language_model(settings))
    from leapad_service.learning.heuristic import HeuristicAgent

    agent = HeuristicAgent(settings)
    cfg = settings.services
    batcher = DecisionBatcher(agent.decide_scenes, cfg.max_batch, cfg.batch_wait_ms / 1000.0)

    async def decide(scene: SceneDescription, episode: str) -> Decision:
        return await batcher.decide(scene)

    @app.get("/v1/batches", response_model=BatchStats)
    def batches() -> BatchStats:
        """How the decisions were batched since the service started (per worker process)."""
        return batcher.stats

    return _decider(app, settings, decide)


def is_language_model(model: str | None) -> bool:
    """True for a Hugging Face model folder (the language-model System I), False for a `leapad train`
    checkpoint or a folder of them."""
    path = Path(model or "")
    return (path / "config.json").is_file() and not (path / "checkpoint.json").is_file()


def _language_model(settings: Settings) -> AsyncDecide:
    from leapad_service.learning.heuristic_llm import LanguageModelHeuristicAgent

    agent = LanguageModelHeuristicAgent(settings)
    lock = threading.Lock()  # one model, one decision at a time; the event loop stays free meanwhile

    def decide_now(scene: SceneDescription, episode: str) -> Decision:
        with lock:
            return agent.decide_scene(scene, episode)

    async def decide(scene: SceneDescription, episode: str) -> Decision:
        decision: Decision = await run_in_threadpool(decide_now, scene, episode)
        return decision

    return decide
