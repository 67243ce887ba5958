"""The Heuristic Process (System I) as an agent: retrieve the top-k memories, let the distilled model decide."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from leapad_service.config import Settings
from leapad_service.learning.calibration import softmax
from leapad_service.learning.features import ACTIONS, Vocabulary
from leapad_service.learning.inference import NumpyHeuristic
from leapad_service.learning.memory_mix import MixConfig, mix, unit_rows
from leapad_service.learning.memory_set import MemorySet, scene_arrays
from leapad_service.learning.retrieval import EmbeddingCache, resolve_key, scene_key
from leapad_service.learning.train import CheckpointError, load_checkpoint
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import CaseSpec, CriticalObject, Decision, MetaAction, Observation, SceneDescription


def key_object(scene: SceneDescription) -> CriticalObject | None:
    """The object the decision most plausibly hinges on: the nearest with a gap in the path, else the nearest."""
    in_path = [o for o in scene.objects if o.gap is not None]
    pool = in_path or scene.objects
    return min(pool, key=lambda o: o.gap if o.gap is not None else o.distance) if pool else None


def checkpoint_paths(path: Path) -> list[Path]:
    """The checkpoint folder itself, or, for a folder of checkpoints (``leapad demo``'s ``heuristic/`` with one
    per training seed), each of them in name order: an ensemble."""
    if (path / "checkpoint.json").is_file() or not path.is_dir():
        return [path]
    members = sorted(p for p in path.iterdir() if (p / "checkpoint.json").is_file())
    return members or [path]


def _encode_memories(net: NumpyHeuristic, m: MemorySet, batch: int = 2048) -> np.ndarray:
    parts = [net.encode(m.objects[i:i + batch], m.mask[i:i + batch], m.ego[i:i + batch], m.tokens[i:i + batch])
             for i in range(0, len(m), batch)]
    return np.concatenate(parts) if parts else np.zeros((0, net.hidden), dtype=np.float32)


@dataclass(frozen=True)
class _Member:
    """One checkpoint of the agent, with its memories encoded by its own vocabulary and weights."""

    net: NumpyHeuristic
    vocab: Vocabulary
    memory: MemorySet
    codes: np.ndarray
    temperature: float  #: the softmax temperature calibrated on its validation split (1.0 for older checkpoints)


class HeuristicAgent:
    """System I: fast decisions from experience; every decision says which memories and object it used."""

    name: ClassVar[str] = "heuristic"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, settings: Settings) -> None:
        hs = settings.heuristic
        if not hs.model:
            raise CheckpointError("the heuristic agent needs a model: --model PATH (a `leapad train` checkpoint)")
        self.model_path = Path(hs.model)
        paths = checkpoint_paths(self.model_path)
        loaded = [load_checkpoint(p) for p in paths]
        self.meta = loaded[0][2]
        bank = MemoryBank(settings.memory)
        name, dim = bank.bank_encoder()
        configs = {(m.get("config", {}).get("input", "full"), m.get("config", {}).get("retrieval_key", "auto"))
                   for _, _, m in loaded}
        if len(configs) > 1:
            raise CheckpointError(f"{self.model_path}: the checkpoints read different inputs or retrieval keys "
                                  f"({sorted(configs)}); an ensemble needs one")
        for path, (_, _, meta) in zip(paths, loaded, strict=True):
            trained = meta.get("bank", {})
            if name and trained.get("encoder") and (name, dim) != (trained["encoder"], trained["dim"]):
                raise CheckpointError(f"{path} was trained on {trained['encoder']} embeddings, the bank "
                                      f"holds {name}: re-embed the bank or retrain")
        filt = SampleFilter(town=hs.memory_town, exclude_town=hs.exclude_town)
        config = self.meta.get("config", {})
        self.mode = config.get("input", "full")
        # the checkpoint's own key unless the settings name one
        key = hs.retrieval_key if hs.retrieval_key != "auto" else config.get("retrieval_key", "auto")
        self.key = resolve_key(key, name)
        self.members: list[_Member] = []
        for model, vocab, meta in loaded:
            memory, _ = MemorySet.from_bank(bank, vocab, filt, size=hs.memory_size, exact_limit=hs.exact_limit,
                                            mode=self.mode, key=self.key)
            net = NumpyHeuristic(model)
            temperature = float(meta.get("metrics", {}).get("calibration", {}).get("temperature", 1.0))
            self.members.append(_Member(net, vocab, memory, _encode_memories(net, memory), temperature))
        # every member's memory set holds the same samples in the same (content) order: one retrieval serves all
        self.memory = self.members[0].memory
        if any(not np.array_equal(m.memory.ids, self.memory.ids) for m in self.members[1:]):
            raise CheckpointError(f"{self.model_path}: the members' memory sets differ")
        self.encoder = bank.encoder
        bank.close()
        mixing = self.meta.get("metrics", {}).get("memory_mix", {})
        self.mix = MixConfig(close=float(mixing.get("close", MixConfig.close)),
                             weight=float(mixing.get("weight", 0.0)) if hs.memory_mix else 0.0,
                             correction_weight=hs.correction_weight if hs.memory_mix else 0.0)
        #: the first member's encodings of the memories, unit length: closeness as the model sees it
        self.units = unit_rows(self.members[0].codes)
        self.corrected = self.memory.reflected if self.memory.reflected is not None \
            else np.zeros(len(self.memory), dtype=bool)
        self.shots = hs.shots
        self.scenes = SceneBuilder(settings.perception)
        self._embed = EmbeddingCache(self.encoder)
        names = "+".join(p.name for p in paths)
        self.model_name = f"{self.meta.get('kind')}@{names}"

    def reset(self, case: CaseSpec) -> None:
        """Nothing per episode: the model and memories are fixed while driving."""

    def close(self) -> None:
        """Close the text encoder (an embeddings endpoint keeps HTTP connections) and drop cached embeddings."""
        self.encoder.close()
        self._embed.clear()

    def decide(self, observation: Observation) -> Decision:
        """Describe the scene, retrieve k memories, run the model, and explain the choice."""
        return self.decide_scene(self.scenes.describe(observation))

    def decide_scene(self, scene: SceneDescription) -> Decision:
        """Decide on an already described scene (what the heuristic service receives). An ensemble averages its
        members' action probabilities (and attention, for the explanation)."""
        return self.decide_scenes([scene])[0]

    def decide_scenes(self, scenes: list[SceneDescription]) -> list[Decision]:
        """Decide on several scenes in one pass of the model (the heuristic service's batches); each decision
        is the one :meth:`decide_scene` makes on its scene alone."""
        if not scenes:
            return []
        hits = self.retrieve_many(scenes)
        codes = [m.net.encode(**scene_arrays(scenes, m.vocab, self.mode)) for m in self.members]
        p_model, attention = self.probabilities(codes, hits)
        return [self._decision(scene, found, p, att[:len(found)], close)
                for scene, found, p, att, close in zip(scenes, hits, p_model, attention,
                                                       self.closest(codes[0], scenes), strict=True)]

    def _decision(self, scene: SceneDescription, hits: list[tuple[int, float]], p_model: np.ndarray,
                  attention: np.ndarray, close: tuple[np.ndarray, np.ndarray]) -> Decision:
        rows = [r for r, _ in hits]
        mixed = mix(p_model, self.memory.decisions[close[0]], close[1], self._applies(close[0], scene), self.mix)
        probs = mixed.probs
        action, alone = ACTIONS[int(probs.argmax())], ACTIONS[int(p_model.argmax())]
        shares = {int(self.memory.ids[r]): round(float(w), 4) for r, w in zip(close[0], mixed.shares) if w > 0}
        decision = Decision(action=action, reasoning=self._explain(scene, hits, attention, probs, action, shares),
                            memories=[int(self.memory.ids[r]) for r in rows], backend="heuristic",
                            model=self.model_name, scene=scene, confidence=round(float(probs.max()), 4),
                            action_probs={a: round(float(p), 4) for a, p in zip(ACTIONS, probs)},
                            memory_shares=shares, model_action=alone if alone is not action else None)
        obj = key_object(scene)
        decision.objects = [obj.id] if obj else []
        return decision

    def closest(self, codes: np.ndarray, scenes: list[SceneDescription]) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per scene, (rows, cosines) of the ``shots`` memories closest to it by the model's own encoding of the
        structured scenes (``codes``: the first member's, B x hidden), most similar first (none at 0 shots or
        with the mix off)."""
        k = min(self.shots, len(self.memory))
        if k == 0 or (self.mix.weight <= 0 and self.mix.correction_weight <= 0):
            return [(np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.float32)) for _ in scenes]
        sims_all = unit_rows(codes) @ self.units.T
        out = []
        for scene, sims in zip(scenes, sims_all, strict=True):
            top = np.argpartition(-sims, k - 1)[:k] if k < len(sims) else np.arange(len(sims))
            top = top[np.argsort(-sims[top], kind="stable")]
            fixes: np.ndarray | list[int] = (np.flatnonzero(self._applies(np.flatnonzero(self.corrected), scene))
                                             if self.corrected.any() else [])
            if len(fixes):
                # corrections are few among many look-alikes: the closest one made for such a scene always takes
                # part in the vote, where equally close ordinary memories would otherwise fill the k places
                fixes = np.flatnonzero(self.corrected)[fixes]
                best = int(fixes[np.argmax(sims[fixes])])
                if best not in top:
                    top = np.append(top, best)
            out.append((top, sims[top]))
        return out

    def _applies(self, rows: np.ndarray, scene: SceneDescription) -> np.ndarray:
        """Which of ``rows`` are corrections made for a scene like this one: besides the encoding's closeness, the
        same objects in the same places (the caption), so that a correction cannot spread to every scene an
        undiscerning encoding puts near it (an empty road is not the scene a rear-end was corrected on)."""
        return np.array([bool(self.corrected[r]) and self.memory.captions[r] == scene.caption for r in rows],
                        dtype=bool)

    def retrieve(self, scene: SceneDescription) -> list[tuple[int, float]]:
        """The top-k memories for ``scene``: (row in the memory set, similarity)."""
        return self.retrieve_many([scene])[0]

    def retrieve_many(self, scenes: list[SceneDescription]) -> list[list[tuple[int, float]]]:
        """:meth:`retrieve` for each of ``scenes``, their texts embedded in one call of the encoder."""
        vectors = self._embed.many([scene_key(scene, self.key) for scene in scenes])
        return [self.memory.neighbours(vector, self.shots) for vector in vectors]

    def probabilities(self, codes: list[np.ndarray],
                      hits: list[list[tuple[int, float]]]) -> tuple[np.ndarray, np.ndarray]:
        """The action probabilities (B x 4, in ``ACTIONS`` order) and the attention over each scene's ``hits``
        (B x k, zero past a scene's own hits), averaged over the members; ``codes``: each member's encoding
        of the scenes (B x hidden)."""
        k = max((len(found) for found in hits), default=0)
        idx = np.zeros((len(hits), k), dtype=np.int64)
        scores = np.zeros((len(hits), k), dtype=np.float32)
        present = np.zeros((len(hits), k), dtype=np.float32)
        for i, found in enumerate(hits):
            for j, (row, score) in enumerate(found):
                idx[i, j], scores[i, j], present[i, j] = row, score, 1.0
        probs = np.zeros((len(hits), len(ACTIONS)), dtype=np.float64)
        attention = np.zeros((len(hits), k), dtype=np.float64)
        for m, h in zip(self.members, codes, strict=True):
            logits, att = m.net.forward(h, m.codes[idx], m.memory.decisions[idx], scores, present)
            probs += softmax(logits, m.temperature)
            attention += att
        return probs / len(self.members), attention / len(self.members)

    def _explain(self, scene: SceneDescription, hits: list[tuple[int, float]], attention: np.ndarray,
                 probs: np.ndarray, action: MetaAction,
                 shares: dict[int, float]) -> str:
        lines = []
        obj = key_object(scene)
        if obj is not None:
            where = f"gap {obj.gap:.0f} m" if obj.gap is not None else f"{obj.distance:.0f} m away"
            state = f" ({obj.state})" if obj.state else ""
            lines.append(f"Key object: {obj.category.value}{state} {obj.id} in the {obj.lane.value}, {where}.")
        else:
            lines.append("No critical objects around.")
        for j, (row, score) in enumerate(hits):
            lines.append(
                f"Memory #{int(self.memory.ids[row])} (similarity {score:.2f}, weight {attention[j]:.2f}): "
                f"'{self.memory.captions[row]}' -> {ACTIONS[self.memory.decisions[row]].value}."
            )
        if not hits:
            lines.append("No memories retrieved: deciding from the scene alone.")
        if shares:
            lines.append("Close memories in the decision: " + ", ".join(f"#{i} (share {w:.2f})"
                                                                          for i, w in shares.items()) + ".")
        lines.append(f"Ego speed {scene.ego.speed:.1f} m/s, target {scene.ego.target_speed:.1f} m/s. "
                     f"Decision {action.value} (confidence {probs.max():.2f}).")
        return "\n".join(lines)
