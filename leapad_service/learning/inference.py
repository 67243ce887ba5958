"""The Heuristic Process's model in NumPy for the 2 Hz decision path.

A decision is a batch of one, or of the few requests a service has in flight: PyTorch's per-module dispatch
then costs more than the arithmetic, so the trained weights are copied into arrays and the same forward pass
is written out here (the tests check it
matches :class:`~leapad_service.learning.model.HeuristicNet` to float precision).
"""

from __future__ import annotations

import numpy as np

from leapad_service.learning.model import HeuristicNet


def _relu(x: np.ndarray) -> np.ndarray:
    out: np.ndarray = np.maximum(x, 0.0)
    return out


class NumpyHeuristic:
    """Inference-only copy of a trained :class:`HeuristicNet`."""

    def __init__(self, model: HeuristicNet) -> None:
        p = {k: v.detach().cpu().numpy().astype(np.float32) for k, v in model.state_dict().items()}
        self.p = p
        self.hidden = model.hidden

    def _lin(self, name: str, x: np.ndarray) -> np.ndarray:
        out: np.ndarray = x @ self.p[f"{name}.weight"].T + self.p[f"{name}.bias"]
        return out

    def encode(self, objects: np.ndarray, mask: np.ndarray, ego: np.ndarray, tokens: np.ndarray) -> np.ndarray:
        """Scenes (B x ...) -> B x hidden, as SceneEncoder.forward."""
        per_object = _relu(self._lin("encoder.objects.2", _relu(self._lin("encoder.objects.0", objects))))
        pooled = (per_object - (1.0 - mask[..., None]) * 1e4).max(axis=1)
        pooled = np.where(mask.sum(axis=1, keepdims=True) > 0, pooled, 0.0)
        e = _relu(self._lin("encoder.ego.0", ego))
        table = self.p["encoder.words.weight"]
        present = tokens != 0
        counts = np.maximum(present.sum(axis=1, keepdims=True), 1)
        words = (table[tokens] * present[..., None]).sum(axis=1) / counts
        words = np.where(present.any(axis=1, keepdims=True), words, 0.0)
        return _relu(self._lin("encoder.mix.0", np.concatenate([pooled, e, words], axis=-1)))

    def forward(self, h: np.ndarray, encoded: np.ndarray, decisions: np.ndarray, scores: np.ndarray,
                present: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A batch of scenes' encodings ``h`` (B x hidden, from :meth:`encode`) and their k memories' encodings
        (B x k x hidden), decisions (B x k), similarities (B x k) and presence (B x k, 0 for a padded place)
        -> (logits B x 4, attention B x k), as HeuristicNet.forward."""
        b, k = present.shape
        if k == 0:
            ctx, attention = np.zeros_like(h), np.zeros((b, 0), dtype=np.float32)
            have = np.zeros((b, 1), dtype=np.float32)
        else:
            dec = self.p["decision.weight"][decisions]
            m = _relu(self._lin("memory.0", np.concatenate([encoded, dec, scores[..., None]], axis=-1)))
            q = h @ self.p["query.weight"].T
            logits = np.einsum("bkh,bh->bk", m, q) / self.hidden**0.5
            logits = np.where(present > 0, logits, -1e4)
            attention = np.exp(logits - logits.max(axis=1, keepdims=True))
            attention = attention / attention.sum(axis=1, keepdims=True) * present
            ctx = np.einsum("bk,bkh->bh", attention, m)
            have = (present.sum(axis=1, keepdims=True) > 0).astype(np.float32)
        x = np.concatenate([h, ctx, have], axis=-1).astype(np.float32)
        return self._lin("head.2", _relu(self._lin("head.0", x))), attention
