"""The Heuristic Process with a causal language model: the few-shot chat prompt over retrieved memories."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import numpy as np

from leapad_service.config import Settings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.learning.features import ACTION_INDEX, ACTIONS
from leapad_service.learning.lm.decode import Stream
from leapad_service.learning.lm.runtime import LMRunner
from leapad_service.learning.lm.scene_fit import fit_scene
from leapad_service.learning.lm.shots import ShotIndex
from leapad_service.learning.memory_mix import MixConfig, mix
from leapad_service.learning.retrieval import EmbeddingCache, resolve_key, scene_key
from leapad_service.learning.train import CheckpointError
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, Decision, Observation, SampleSource, SceneDescription

#: episodes whose state (the KV cache of the last prompt, the rules fallback's) a service keeps; the least
#: recent goes first
EPISODE_STREAMS = 64
#: the reason every unparsable reply's fallback starts with (the run summary counts them)
PARSE_FAILURE = "unparsable heuristic-lm reply"


class LanguageModelHeuristicAgent:
    """System I as a fine-tuned causal LM (`leapad train-lm`); a reply that does not parse, or a prompt that
    cannot fit, is answered by the rules reasoner and the frame records why."""

    name: ClassVar[str] = "heuristic-lm"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        hs = settings.heuristic
        if not hs.model or not Path(hs.model).is_dir():
            raise CheckpointError("the heuristic-lm agent needs --model FOLDER (a Hugging Face model folder, "
                                  "e.g. from `leapad train-lm`)")
        self.runner = LMRunner(hs.model, hs.lm_device, threads=hs.lm_threads)
        bank = MemoryBank(settings.memory)
        encoder, dim = bank.bank_encoder()
        trained = self.runner.meta.get("bank", {})
        if encoder and trained.get("encoder") and (encoder, dim) != (trained["encoder"], trained["dim"]):
            raise CheckpointError(f"{hs.model} was trained on {trained['encoder']} embeddings, the bank holds "
                                  f"{encoder}: re-embed the bank or retrain")
        self.key = resolve_key(hs.retrieval_key, encoder)
        filt = SampleFilter(town=hs.memory_town, exclude_town=hs.exclude_town)
        self.memory = ShotIndex.from_bank(bank, filt, size=hs.memory_size, key=self.key, exact_limit=hs.exact_limit)
        self.encoder = bank.encoder
        bank.close()
        self.shots = hs.shots
        #: ordinary memories reach the LM through its prompt; a close correction also gets its share of the decision
        self.mix = MixConfig(close=hs.lm_correction_close, weight=0.0,
                             correction_weight=hs.correction_weight if hs.memory_mix else 0.0)
        self.scenes = SceneBuilder(settings.perception)
        self.settings = settings
        self.rules = self._new_rules()
        self._embed = EmbeddingCache(self.encoder)
        self._episodes: dict[str, tuple[Stream, RuleReasoner]] = {}

    def _episode(self, episode: str) -> tuple[Stream, RuleReasoner]:
        """The episode's decoding stream and rules fallback (stop signs it has served)."""
        state = self._episodes.pop(episode, None) or (self.runner.decoder.new_stream(), self._new_rules())
        self._episodes[episode] = state  # the most recent last: the least recent is dropped first
        while len(self._episodes) > EPISODE_STREAMS:
            self._episodes.pop(next(iter(self._episodes)))
        return state

    def _new_rules(self) -> RuleReasoner:
        rs = self.settings
        return RuleReasoner(rs.analytic.rules, rs.v_max, rs.scoring.stop_sign_zone_m)

    def reset(self, case: CaseSpec) -> None:
        """Forget the rules fallback's per-episode state."""
        self.rules.reset()

    def close(self) -> None:
        """Release the language model's weights and close the text encoder."""
        self.runner.close()
        self.encoder.close()
        self._embed.clear()
        self._episodes.clear()

    def decide(self, observation: Observation) -> Decision:
        """Describe the scene, then decide on it."""
        return self.decide_scene(self.scenes.describe(observation))

    def decide_scene(self, scene: SceneDescription, episode: str | None = None) -> Decision:
        """Retrieve k memories, prompt the model with them (a scene too long for the context without its
        off-path road users, :mod:`.lm.scene_fit`), parse its reply strictly. ``episode`` (a service
        deciding for many) keeps each episode's decoding state apart, so one episode's prompt does not evict
        the cached prefix of another's."""
        hits = self.memory.neighbours(self._embed(scene_key(scene, self.key)), self.shots) if self.shots else []
        stream, rules = self._episode(episode) if episode is not None else (None, self.rules)
        shots = self.memory.shots(hits)
        answer, left_out = self.runner.answer(scene.text, shots, stream), 0
        if answer.over_budget:  # rare: the scene is fitted only once the runner has refused it whole
            text, left_out = fit_scene(scene, self.runner.scene_tokens, self.runner.prompt_budget)
            if left_out:
                answer = self.runner.answer(text, shots, stream)
        if answer.action is not None:
            used = ", ".join(f"#{s.memory_id} ({s.similarity:.2f})" for s in answer.shots_used) or "none"
            fitted = f"\n{left_out} road users off the ego's path left out to fit the context." if left_out else ""
            decision = Decision(action=answer.action, reasoning=f"{answer.reasoning}\nMemories: {used}.{fitted}",
                                memories=[s.memory_id for s in answer.shots_used if s.memory_id is not None],
                                backend=self.name, model=self.runner.name, prompt_id=self.runner.prompt_id)
            probs = answer.generation.action_probs if answer.generation is not None else None
            if probs is not None:
                self._mix_corrections(decision, probs, hits, scene)
        else:
            decision = rules.decide(scene)
            decision.fallback = f"{PARSE_FAILURE}: {answer.error}: {answer.reply[:80]!r}" if answer.generation \
                else f"heuristic-lm: {answer.error}"
        decision.scene = scene
        return decision

    def _mix_corrections(self, decision: Decision, probs: dict[str, float], hits: list[tuple[int, float]],
                         scene: SceneDescription) -> None:
        """The model's distribution at the decision slot, with the close reflection corrections among its shots
        mixed in (``memory_mix``): a correction the prompt carries but the model's prior outvotes still decides."""
        p_model = np.array([probs.get(a.value, 0.0) for a in ACTIONS])
        # a lane change is no action of the distribution: such a memory takes no part
        voting = [(self.memory.samples[r], sim) for r, sim in hits if self.memory.samples[r].decision in ACTION_INDEX]
        samples = [smp for smp, _ in voting]
        mixed = mix(p_model, np.array([ACTION_INDEX[smp.decision] for smp in samples], dtype=np.int64),
                    np.array([sim for _, sim in voting]),
                    # a correction counts for a scene with the same objects in the same places only
                    np.array([smp.source is SampleSource.REFLECTION and smp.caption == scene.caption
                              for smp in samples], dtype=bool), self.mix)
        action = ACTIONS[int(mixed.probs.argmax())]
        decision.confidence = round(float(mixed.probs.max()), 4)
        decision.action_probs = {a: round(float(p), 4) for a, p in zip(ACTIONS, mixed.probs)}
        decision.memory_shares = {int(s.id): round(float(w), 4) for s, w in zip(samples, mixed.shares) if w > 0}
        if action is not decision.action:
            decision.model_action, decision.action = decision.action, action
            decision.reasoning += f"\nA close correction decided: {action.value} instead of {decision.model_action.value}."
