"""Calibrated confidence for System I: temperature scaling fitted on the validation split (Guo et al. 2017,
"On calibration of modern neural networks"), so that the gate's threshold on a probability means what it says."""

from __future__ import annotations

import numpy as np

#: temperatures tried, log-spaced: a softmax sharper (T < 1) or flatter (T > 1) than the trained one
_GRID = np.exp(np.linspace(np.log(0.25), np.log(8.0), 61))


def softmax(logits: np.ndarray, temperature: float = 1.0) -> np.ndarray:
    """Row-wise softmax of ``logits / temperature``."""
    z = np.asarray(logits, dtype=np.float64) / temperature
    z = z - z.max(axis=-1, keepdims=True)
    e = np.exp(z)
    probs: np.ndarray = e / e.sum(axis=-1, keepdims=True)
    return probs


def nll(logits: np.ndarray, labels: np.ndarray, temperature: float) -> float:
    """Mean negative log-likelihood of ``labels`` under the tempered softmax."""
    p = softmax(logits, temperature)[np.arange(len(labels)), labels]
    return float(-np.log(np.maximum(p, 1e-12)).mean())


def expected_calibration_error(logits: np.ndarray, labels: np.ndarray, temperature: float = 1.0,
                               bins: int = 10) -> float:
    """ECE: the confidence-weighted gap between confidence and accuracy over equal-width confidence bins."""
    p = softmax(logits, temperature)
    conf, correct = p.max(axis=1), p.argmax(axis=1) == labels
    edges = np.linspace(0.0, 1.0, bins + 1)
    which = np.clip(np.digitize(conf, edges[1:-1]), 0, bins - 1)
    return float(sum(abs(conf[which == b].mean() - correct[which == b].mean()) * (which == b).mean()
                     for b in range(bins) if (which == b).any()))


def fit_temperature(logits: np.ndarray, labels: np.ndarray) -> float:
    """The temperature that minimises the validation NLL (1.0 when there is nothing to fit on)."""
    if len(labels) == 0:
        return 1.0
    losses = [nll(logits, labels, t) for t in _GRID]
    return round(float(_GRID[int(np.argmin(losses))]), 4)
