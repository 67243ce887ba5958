"""Memory that can change a decision without retraining: a kNN-style mix of System I's action distribution with
the decisions of the memories closest to the scene (Khandelwal et al. 2020, "Generalization through
memorization: nearest neighbor language models").

Closeness is measured where the model itself tells scenes apart: the cosine between its own encodings of the
structured scenes (objects, ego state, words), not between captions that many different scenes share. Only
memories at least ``close`` similar take part. Ordinary memories get the weight calibrated on the validation
split (often 0: the model has learned what they say); a close reflection correction gets at least
``correction_weight`` (above one half, so it decides), because a correction exists precisely where the model's
own prior was wrong.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

#: what the calibration tries: similarity thresholds and weights of ordinary memories
CLOSE_GRID = (0.9, 0.95, 0.98, 0.99, 0.995)
WEIGHT_GRID = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7)


@dataclass(frozen=True)
class MixConfig:
    """How memories enter the decision."""

    close: float = 0.98  #: the least cosine (model encodings) at which a memory takes part
    weight: float = 0.0  #: the share of the decision ordinary close memories get
    correction_weight: float = 0.75  #: the least share a close reflection correction gets


@dataclass(frozen=True)
class Mixed:
    """The mixed distribution and each memory's share in it (0 for memories that were not close)."""

    probs: np.ndarray
    shares: np.ndarray


def unit_rows(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length (zero rows stay zero), as float32."""
    v = np.asarray(vectors, dtype=np.float32)
    norms = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norms == 0, 1.0, norms)


def mix(p_model: np.ndarray, decisions: np.ndarray, sims: np.ndarray, corrected: np.ndarray,
        cfg: MixConfig) -> Mixed:
    """``(1 - w) p_model + w p_memory``, where ``p_memory`` is the similarity-weighted vote of the close memories
    (the close corrections alone, where there is one) and ``w`` their weight."""
    n = len(p_model)
    close = np.asarray(sims) >= cfg.close
    corrected = np.asarray(corrected, dtype=bool) & close
    voters = corrected if corrected.any() else close
    weight = max(cfg.weight, cfg.correction_weight) if corrected.any() else cfg.weight
    shares = np.zeros(len(decisions), dtype=np.float64)
    if not voters.any() or weight <= 0:
        return Mixed(np.asarray(p_model, dtype=np.float64), shares)
    votes = np.where(voters, np.asarray(sims, dtype=np.float64), 0.0)
    shares = weight * votes / votes.sum()
    p_memory = np.bincount(np.asarray(decisions)[voters], weights=shares[voters], minlength=n)
    return Mixed((1.0 - weight) * np.asarray(p_model, dtype=np.float64) + p_memory, shares)


def calibrate(p_model: np.ndarray, decisions: np.ndarray, sims: np.ndarray, labels: np.ndarray,
              correction_weight: float = MixConfig.correction_weight) -> tuple[MixConfig, dict[str, Any]]:
    """The threshold and weight that decide the validation rows best (ties: the smaller weight, the stricter
    threshold), with the accuracies. ``decisions`` and ``sims`` are B x k: each row's nearest memories."""
    none = np.zeros(decisions.shape[1], dtype=bool)
    base = float((p_model.argmax(1) == labels).mean()) if len(labels) else float("nan")
    best, best_acc = MixConfig(correction_weight=correction_weight), base
    for weight in WEIGHT_GRID[1:]:
        for close in sorted(CLOSE_GRID, reverse=True):
            cfg = MixConfig(close, weight, correction_weight)
            chosen = [mix(p_model[i], decisions[i], sims[i], none, cfg).probs.argmax() for i in range(len(labels))]
            acc = float((np.asarray(chosen) == labels).mean()) if len(labels) else float("nan")
            if acc > best_acc + 1e-9:
                best, best_acc = cfg, acc
    return best, {"close": best.close, "weight": best.weight, "correction_weight": correction_weight,
                  "val_accuracy_model": round(base, 4), "val_accuracy_mixed": round(best_acc, 4),
                  "val_samples": int(len(labels))}
