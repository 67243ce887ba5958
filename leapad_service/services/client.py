"""The loop's side of service mode: an agent that calls the services, with a fallback chain.

decider service (heuristic) -> analytic service -> the rules reasoner in this process -> a safe STOP.
Every fallback is recorded on the decision (and so on the frame) and counted in the case's results.
"""

from __future__ import annotations

import uuid
from typing import ClassVar

import httpx
from pydantic import ValidationError

from leapad_service.config import Settings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, Decision, MetaAction, Observation, SceneDescription


class ServiceAgent:
    """Decides through the HTTP services; never hangs (timeouts) and never crashes an episode (fallbacks)."""

    name: ClassVar[str] = "service"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        self.cfg = settings.services
        # one pooled keep-alive client for every service
        self.http = httpx.Client(timeout=self.cfg.timeout_s,
                                 limits=httpx.Limits(max_keepalive_connections=8, max_connections=16))
        self.scenes = SceneBuilder(settings.perception)
        self.rules = RuleReasoner(settings.analytic.rules, settings.v_max, settings.scoring.stop_sign_zone_m)
        self.episode = uuid.uuid4().hex

    def reset(self, case: CaseSpec) -> None:
        """A new episode id: the services keep per-episode state under it."""
        self.episode = uuid.uuid4().hex
        self.rules.reset()

    def _scene(self, observation: Observation, notes: list[str]) -> SceneDescription:
        if self.cfg.scene_url:
            for _ in range(2):  # describing a scene is idempotent: one retry
                try:
                    r = self.http.post(f"{self.cfg.scene_url}/v1/scene", content=observation.model_dump_json(),
                                       headers={"content-type": "application/json"})
                    r.raise_for_status()
                    return SceneDescription.model_validate_json(r.content)
                except (httpx.HTTPError, ValidationError) as exc:
                    error = exc
            notes.append(f"scene service: {type(error).__name__}: {str(error)[:120]}")
        return self.scenes.describe(observation)

    def _decide(self, url: str, scene: SceneDescription) -> Decision:
        body = {"scene": scene.model_dump(mode="json"), "episode": self.episode}
        r = self.http.post(f"{url}/v1/decide", json=body)
        r.raise_for_status()
        return Decision.model_validate_json(r.content)

    def decide(self, observation: Observation) -> Decision:
        """Scene from the scene service, decision from the decider, falling back down the chain."""
        notes: list[str] = []
        scene = self._scene(observation, notes)
        for label, url in (("decider", self.cfg.decider_url), ("analytic", self.cfg.analytic_url)):
            if not url:
                continue
            try:
                decision = self._decide(url, scene)
                break
            except (httpx.HTTPError, ValidationError) as exc:
                notes.append(f"{label} service {url}: {type(exc).__name__}: {str(exc)[:120]}")
        else:
            try:
                decision = self.rules.decide(scene)
                notes.append("answered by the rules reasoner in the loop")
            except Exception as exc:  # the last resort must not fail
                decision = Decision(action=MetaAction.STOP, reasoning="Safe stop: no decision maker answered.")
                notes.append(f"rules failed ({exc}): safe STOP")
        if notes:
            decision.fallback = "; ".join(notes)
        decision.scene = scene
        return decision
