"""Reference agents that need no scene model: the bounds a real agent is compared against."""

from __future__ import annotations

from typing import ClassVar

from leapad_service.config import Settings
from leapad_service.schemas import CaseSpec, Decision, MetaAction, Observation


class _ConstantAgent:
    """Answers every observation with the same action."""

    name: ClassVar[str]
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = False
    action: ClassVar[MetaAction]
    reasoning: ClassVar[str]

    def __init__(self, settings: Settings | None = None) -> None:
        """Take the settings like every agent's factory (the registry passes them); the answer needs none."""

    def reset(self, case: CaseSpec) -> None:
        """Nothing to prepare: the answer never changes."""

    def decide(self, observation: Observation) -> Decision:
        """The constant decision."""
        return Decision(action=self.action, reasoning=self.reasoning)

    def close(self) -> None:
        """Nothing to release."""


class SumoExpertAgent(_ConstantAgent):
    """SUMO's own driver with its safety checks on, capped at v_max: the expert upper bound."""

    name = "sumo"
    native_driver = True
    action = MetaAction.IDLE
    reasoning = "SUMO's car-following and junction model drives."


class AlwaysAccelerateAgent(_ConstantAgent):
    """Accelerates to v_max and never brakes: the lower bound."""

    name = "always-ac"
    action = MetaAction.AC
    reasoning = "Always accelerate."


class IdleAgent(_ConstantAgent):
    """Holds the speed the ego starts with."""

    name = "idle"
    action = MetaAction.IDLE
    reasoning = "Keep the current target speed."
