"""The Heuristic Process's lightweight model: a scene encoder plus attention over the retrieved memories.

The current scene (its critical objects, ego state and caption words) and each of the k retrieved memories
(their scenes, the decision the Analytic Process took there, and their similarity) go through the same
encoder; the current scene attends over the memories, and a small head maps both to the four meta-actions.
About 60K parameters: a decision takes a fraction of a millisecond on one CPU core.
"""

from __future__ import annotations

import torch
from torch import nn

from leapad_service.learning.features import ACTIONS, EGO_DIM, OBJECT_DIM


class SceneEncoder(nn.Module):
    """Objects (max-pooled), ego state and a bag of caption words -> one vector."""

    def __init__(self, vocab_size: int, hidden: int) -> None:
        super().__init__()
        self.objects = nn.Sequential(nn.Linear(OBJECT_DIM, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU())
        self.ego = nn.Sequential(nn.Linear(EGO_DIM, hidden), nn.ReLU())
        self.words = nn.EmbeddingBag(vocab_size, hidden, mode="mean", padding_idx=0)
        self.mix = nn.Sequential(nn.Linear(3 * hidden, hidden), nn.ReLU())

    def forward(self, objects: torch.Tensor, mask: torch.Tensor, ego: torch.Tensor, tokens: torch.Tensor) -> torch.Tensor:
        """``objects`` B x N x F, ``mask`` B x N, ``ego`` B x E, ``tokens`` B x T -> B x hidden."""
        per_object = self.objects(objects)
        # an absent object must never win the max: push it far below any real activation
        pooled = (per_object - (1.0 - mask.unsqueeze(-1)) * 1e4).max(dim=1).values
        pooled = torch.where(mask.sum(dim=1, keepdim=True) > 0, pooled, torch.zeros_like(pooled))
        mixed: torch.Tensor = self.mix(torch.cat([pooled, self.ego(ego), self.words(tokens)], dim=-1))
        return mixed


class HeuristicNet(nn.Module):
    """Scene + k memories -> logits over AC, DC, IDLE, STOP (and the attention paid to each memory)."""

    def __init__(self, vocab_size: int, hidden: int = 64) -> None:
        super().__init__()
        self.hidden = hidden
        self.encoder = SceneEncoder(vocab_size, hidden)
        self.decision = nn.Embedding(len(ACTIONS), hidden)
        self.memory = nn.Sequential(nn.Linear(2 * hidden + 1, hidden), nn.ReLU())
        self.query = nn.Linear(hidden, hidden, bias=False)
        self.head = nn.Sequential(nn.Linear(2 * hidden + 1, hidden), nn.ReLU(), nn.Linear(hidden, len(ACTIONS)))

    def encode(self, scene: dict[str, torch.Tensor]) -> torch.Tensor:
        """Scenes -> vectors; a memory's encoding depends on nothing else, so it can be computed once."""
        encoded: torch.Tensor = self.encoder(scene["objects"], scene["mask"], scene["ego"], scene["tokens"])
        return encoded

    def forward(
        self, scene: dict[str, torch.Tensor], memories: dict[str, torch.Tensor]
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``scene`` tensors of shape B x ...; ``memories`` B x K x ... (or their ``encoded`` scenes, B x K x
        hidden, see :meth:`encode`) plus ``decision`` B x K, ``score`` B x K and ``present`` B x K (1 for a real
        memory). Returns (logits B x 4, attention B x K)."""
        h = self.encode(scene)
        b, k = memories["present"].shape
        if k == 0:
            ctx = torch.zeros_like(h)
            attention = memories["present"]
            have = torch.zeros(b, 1)
        else:
            if "encoded" in memories:
                m_scene = memories["encoded"]
            else:
                flat = {name: memories[name].reshape(b * k, *memories[name].shape[2:])
                        for name in ("objects", "mask", "ego", "tokens")}
                m_scene = self.encode(flat).reshape(b, k, -1)
            m = self.memory(torch.cat([m_scene, self.decision(memories["decision"]),
                                       memories["score"].unsqueeze(-1)], dim=-1))
            logits = torch.einsum("bh,bkh->bk", self.query(h), m) / self.hidden**0.5
            present = memories["present"]
            logits = logits.masked_fill(present == 0, -1e4)
            attention = torch.softmax(logits, dim=-1) * present
            ctx = torch.einsum("bk,bkh->bh", attention, m)
            have = (present.sum(dim=1, keepdim=True) > 0).float()
        return self.head(torch.cat([h, ctx, have], dim=-1)), attention
