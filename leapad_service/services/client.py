"""The loop's side of service mode: an agent that calls the services, with a fallback chain.

With a scene service configured, one combined call asks the decider for scene and decision together
(``/v1/scene-decide``); if that fails: scene service (or the loop's own scene understanding) -> analytic
service -> the rules reasoner in this process -> a safe STOP. Every fallback is recorded on the decision
(and so on the frame) and counted in the case's results.
"""

from __future__ import annotations

import uuid
from typing import ClassVar

from pydantic import ValidationError

from leapad_service.config import Settings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, Decision, MetaAction, Observation, SceneDescription
from leapad_service.services.transport import CallError, JsonConnection
from leapad_service.services.wire import DecideRequest, SceneDecideReply, SceneDecideRequest, SceneReply

#: what a failed call raises: transport, protocol, error status or an invalid reply
_FAILED = (*CallError, ValidationError)


def _note(label: str, exc: BaseException) -> str:
    return f"{label}: {type(exc).__name__}: {str(exc)[:120]}"


class ServiceAgent:
    """Decides through the HTTP services; never hangs (timeouts) and never crashes an episode (fallbacks)."""

    name: ClassVar[str] = "service"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        self.cfg = cfg = settings.services
        self._connections: dict[str, JsonConnection] = {}
        self.scene_conn = self._connection(cfg.scene_url) if cfg.scene_url else None
        self.deciders = [(label, url, self._connection(url)) for label, url in
                         (("decider", cfg.decider_url), ("analytic", cfg.analytic_url)) if url]
        self.scenes = SceneBuilder(settings.perception)
        self.rules = RuleReasoner(settings.analytic.rules, settings.v_max, settings.scoring.stop_sign_zone_m)
        self.episode = uuid.uuid4().hex

    def _connection(self, url: str) -> JsonConnection:
        # one keep-alive connection per service, shared when two roles name the same URL
        if url not in self._connections:
            self._connections[url] = JsonConnection(url, self.cfg.timeout_s, self.cfg.max_body_bytes)
        return self._connections[url]

    def close(self) -> None:
        """Close the connections to the services."""
        for conn in self._connections.values():
            conn.close()

    def reset(self, case: CaseSpec) -> None:
        """A new episode id: the services keep per-episode state under it."""
        self.episode = uuid.uuid4().hex
        self.rules.reset()

    def _scene(self, observation: Observation, notes: list[str]) -> SceneDescription:
        if self.scene_conn is not None:
            body = observation.model_dump_json().encode()
            for _ in range(2):  # describing a scene is idempotent: one retry
                try:
                    return SceneReply.model_validate_json(self.scene_conn.post("/v1/scene", body)).to_scene(observation)
                except _FAILED as exc:
                    error = exc
            notes.append(_note("scene service", error))
        return self.scenes.describe(observation)

    def _scene_decide(self, conn: JsonConnection, observation: Observation) -> tuple[SceneDescription, Decision]:
        body = SceneDecideRequest.model_construct(observation=observation, episode=self.episode).model_dump_json()
        reply = SceneDecideReply.model_validate_json(conn.post("/v1/scene-decide", body.encode()))
        return reply.scene.to_scene(observation), reply.decision

    def _decide(self, conn: JsonConnection, scene: SceneDescription) -> Decision:
        body = DecideRequest.model_construct(scene=scene, episode=self.episode).model_dump_json()
        return Decision.model_validate_json(conn.post("/v1/decide", body.encode()))

    def decide(self, observation: Observation) -> Decision:
        """Scene and decision from the services, falling back down the chain."""
        notes: list[str] = []
        deciders = self.deciders
        if self.cfg.combined and self.scene_conn is not None and deciders:
            label, url, conn = deciders[0]
            try:
                scene, decision = self._scene_decide(conn, observation)
                return self._finish(decision, scene, notes)
            except _FAILED as exc:
                notes.append(_note(f"{label} service {url}", exc))
                deciders = deciders[1:]
        scene = self._scene(observation, notes)
        for label, url, conn in deciders:
            try:
                return self._finish(self._decide(conn, scene), scene, notes)
            except _FAILED as exc:
                notes.append(_note(f"{label} service {url}", exc))
        try:
            decision = self.rules.decide(scene)
            notes.append("answered by the rules reasoner in the loop")
        except Exception as exc:  # the last resort must not fail
            decision = Decision(action=MetaAction.STOP, reasoning="Safe stop: no decision maker answered.")
            notes.append(f"rules failed ({exc}): safe STOP")
        return self._finish(decision, scene, notes)

    @staticmethod
    def _finish(decision: Decision, scene: SceneDescription, notes: list[str]) -> Decision:
        if notes:
            decision.fallback = "; ".join(notes)
        decision.scene = scene
        return decision
