"""The Analytic Process as an agent: scene understanding, then the rules or LLM backend, with fallback."""

from __future__ import annotations

from typing import ClassVar

from leapad_service.config import Settings
from leapad_service.decision.analytic.llm import LLMBackend, LLMError
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, Decision, Observation, SceneDescription


class AnalyticAgent:
    """System II: deliberate decisions from the described scene, recorded with their reasoning."""

    name: ClassVar[str] = "analytic"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.scenes = SceneBuilder(settings.perception)
        self.rules = RuleReasoner(settings.analytic.rules, settings.v_max, settings.scoring.stop_sign_zone_m)
        self.llm = LLMBackend(settings.analytic.llm) if settings.analytic.backend == "llm" else None

    def reset(self, case: CaseSpec) -> None:
        """Forget per-episode state: the rules keep none (every decision depends on its scene alone), an LLM
        backend none either; kept so every decider resets alike."""
        self.rules.reset()

    def close(self) -> None:
        """Close the LLM backend's connections and response cache, if it has a backend."""
        if self.llm is not None:
            self.llm.close()

    def decide(self, observation: Observation) -> Decision:
        """Describe the scene and decide; an LLM failure falls back to the rules if so configured."""
        return self.decide_scene(self.scenes.describe(observation))

    def decide_scene(self, scene: SceneDescription) -> Decision:
        """Decide on an already described scene (what the analytic service receives)."""
        if self.llm is None:
            decision = self.rules.decide(scene)
        else:
            try:
                decision = self.llm.decide(scene)
            except LLMError as exc:
                if self.settings.analytic.llm.fallback != "rules":
                    raise
                decision = self.rules.decide(scene)
                decision.fallback = str(exc)
        decision.scene = scene
        return decision
