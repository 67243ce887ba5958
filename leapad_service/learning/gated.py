"""System I behind the gate: its proposal stands unless it breaks a hard constraint of the scene or System I is
not confident of it; then System II (the Analytic Process, rules or LLM) decides that frame, and the frame
records that it was escalated and why."""

from __future__ import annotations

from typing import cast

from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.decision.gate import WAITING, check
from leapad_service.schemas import CaseSpec, Decision, Observation, SceneDescription
from leapad_service.sim.agent import Agent


class GatedAgent:
    """``system1`` gated by :func:`~leapad_service.decision.gate.check`, with ``system2`` deciding what fails it.

    It takes System I's name, so a gated run reads as that agent's run; the frames say which process decided.
    """

    native_driver = False
    perceives = True

    def __init__(self, system1: Agent, settings: Settings, system2: AnalyticAgent | None = None) -> None:
        self.system1 = system1
        self.system2 = system2 or AnalyticAgent(settings)
        self.name = system1.name
        self._rules, self._gate, self._v_max = settings.analytic.rules, settings.gate, settings.v_max
        #: the ego's waiting time when System II last answered that the current wait goes on
        self._wait_confirmed_s: float | None = None

    def reset(self, case: CaseSpec) -> None:
        """Reset both processes for a new episode."""
        self.system1.reset(case)
        self.system2.reset(case)
        self._wait_confirmed_s = None

    def close(self) -> None:
        """Close both processes."""
        self.system1.close()
        self.system2.close()

    def decide(self, observation: Observation) -> Decision:
        """System I proposes on the observation; the gate decides who answers."""
        return self._gated(self.system1.decide(observation))

    def decide_scene(self, scene: SceneDescription) -> Decision:
        """The same on an already described scene (what the heuristic service receives)."""
        return self._gated(self.system1.decide_scene(scene))  # type: ignore[attr-defined]

    def _gated(self, proposal: Decision) -> Decision:
        scene = proposal.scene
        if scene is None or proposal.fallback:  # nothing to check, or a fallback (the rules) already answered
            return proposal
        waited = scene.ego.waiting_s
        if self._wait_confirmed_s is not None and waited < self._wait_confirmed_s:
            self._wait_confirmed_s = None  # the ego drove since: a new wait
        verdict = check(proposal.action, proposal.confidence, scene, self._rules, self._gate, self._v_max,
                        proposal.action_probs, self._wait_confirmed_s)
        if not verdict.escalate:
            return proposal
        decision = self.system2.decide_scene(scene)
        if waited >= self._rules.patience_s and decision.action in WAITING:
            self._wait_confirmed_s = waited
        reasons = "; ".join(verdict.reasons)
        decision.reasoning = (f"Escalated to System II ({reasons}); System I had proposed {proposal.action.value}."
                              f"\n{decision.reasoning}")
        return decision.model_copy(update={"escalated": True, "escalation": reasons, "proposal": proposal.action,
                                           "confidence": proposal.confidence, "action_probs": proposal.action_probs,
                                           "memories": proposal.memories})


def behind_gate(system1: Agent, settings: Settings) -> Agent:
    """System I behind the gate to System II, unless the settings switch it off (``--no-gate``)."""
    if not settings.gate.enabled:
        return system1
    return cast(Agent, GatedAgent(system1, settings))


# The two factories are the built-in agents `heuristic` and `heuristic-lm` (pyproject.toml's leapad.agents entry
# points). Their agents are imported on demand: torch takes seconds to load, and `leapad agents` reads these
# docstrings without building anything.


def gated_heuristic(settings: Settings) -> Agent:
    """The Heuristic Process (System I): k retrieved memories plus the distilled model (--model, --memory,
    --shots), behind the gate to System II unless --no-gate."""
    from leapad_service.learning.heuristic import HeuristicAgent

    return behind_gate(HeuristicAgent(settings), settings)


def gated_heuristic_lm(settings: Settings) -> Agent:
    """The Heuristic Process on a fine-tuned causal LM with the few-shot chat prompt (--model FOLDER), behind the
    gate to System II unless --no-gate."""
    from leapad_service.learning.heuristic_llm import LanguageModelHeuristicAgent

    return behind_gate(LanguageModelHeuristicAgent(settings), settings)
