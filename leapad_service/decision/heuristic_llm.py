"""The Heuristic Process with a real small language model: few-shot chat prompt over retrieved memories."""

from __future__ import annotations

from typing import ClassVar

from leapad_service.config import Settings
from leapad_service.decision.analytic.prompts import ReplyFormatError, parse_reply, prompt_id
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.learning.hf import HFGenerator, few_shot_messages
from leapad_service.learning.train import CheckpointError
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, Decision, Observation


class LanguageModelHeuristicAgent:
    """System I as a fine-tuned causal LM (e.g. Qwen1.5-1.8B after `leapad train-lm`); a reply that does not
    parse is answered by the rules reasoner, and the frame records why."""

    name: ClassVar[str] = "heuristic-lm"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        hs = settings.heuristic
        if not hs.model:
            raise CheckpointError("the heuristic-lm agent needs --model PATH (a Hugging Face model folder)")
        self.generate = HFGenerator(hs.model)
        self.bank = MemoryBank(settings.memory)
        self.filt = SampleFilter(town=hs.memory_town, exclude_town=hs.exclude_town)
        self.shots = hs.shots
        self.scenes = SceneBuilder(settings.perception)
        self.rules = RuleReasoner(settings.analytic.rules, settings.v_max, settings.scoring.stop_sign_zone_m)
        self.prompt_id = prompt_id()

    def reset(self, case: CaseSpec) -> None:
        """Forget the rules fallback's per-episode state."""
        self.rules.reset()

    def decide(self, observation: Observation) -> Decision:
        """Retrieve k memories, prompt the model with them, parse its reply strictly."""
        scene = self.scenes.describe(observation)
        hits = self.bank.search(scene.caption, self.shots, self.filt) if self.shots else []
        reply = self.generate(few_shot_messages(scene.text, [h.sample for h in hits]))
        try:
            reasoning, action = parse_reply(reply)
            decision = Decision(action=action, reasoning=reasoning, backend=self.name, model=self.generate.name,
                                prompt_id=self.prompt_id)
        except ReplyFormatError as exc:
            decision = self.rules.decide(scene)
            decision.fallback = f"unparsable {self.name} reply ({exc}): {reply[:80]!r}"
        decision.scene = scene
        return decision
