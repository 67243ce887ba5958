"""Bootstrap confidence intervals of a mean: bias-corrected and accelerated (BCa, Efron 1987), the method
``scipy.stats.bootstrap`` uses by default (tests/unit/test_bootstrap.py checks the two agree on fixed data).

Route scores are skewed (many routes at 100, a few far below), which is where BCa's corrections matter and a
plain percentile interval is too narrow on the low side. Seeded: the same data give the same interval.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

#: scipy.stats.bootstrap's default number of resamples
RESAMPLES = 9999
CONFIDENCE = 0.95
SEED = 0
_NORMAL = NormalDist()


@dataclass(frozen=True)
class Interval:
    """A mean with its confidence interval over ``n`` values (``low``/``high`` None with fewer than two)."""

    mean: float
    low: float | None
    high: float | None
    n: int

    def text(self, digits: int = 1, signed: bool = False) -> str:
        """``87.5 [80.1, 93.2]`` (``signed``, for a difference: ``+2.5 [-1.0, +6.0]``), the mean alone where there is
        no interval, ``-`` where there are no values."""
        if self.n == 0:
            return "-"
        fmt = f"{{:{'+' if signed else ''}.{digits}f}}"
        if self.low is None or self.high is None:
            return fmt.format(self.mean)
        return f"{fmt.format(self.mean)} [{fmt.format(self.low)}, {fmt.format(self.high)}]"


def _acceleration(jackknife: np.ndarray) -> float:
    """BCa's acceleration from the jackknife estimates (the statistic with one value left out each)."""
    d = jackknife.mean() - jackknife
    denominator = 6.0 * float((d**2).sum()) ** 1.5
    return float((d**3).sum()) / denominator if denominator > 0 else 0.0


def bootstrap_ratio(numerators: Sequence[float], denominators: Sequence[float], *, confidence: float = CONFIDENCE,
                    resamples: int = RESAMPLES, seed: int = SEED) -> Interval | None:
    """sum(numerators) / sum(denominators) with its BCa bootstrap interval, the pairs resampled together (e.g.
    infractions and km per route: infractions per km, weighted by distance as the leaderboard's).

    None where the denominators sum to zero; fewer than two pairs give no interval, a constant ratio the
    degenerate interval at it.
    """
    num = np.asarray(numerators, dtype=float)
    den = np.asarray(denominators, dtype=float)
    if num.size == 0 or den.sum() <= 0:
        return None
    estimate = float(num.sum() / den.sum())
    if num.size < 2:
        return Interval(estimate, None, None, 1)
    # every pair at the estimate (cross-multiplied: a zero denominator needs a zero numerator): every resample is it
    if np.allclose(num * den.sum(), num.sum() * den, rtol=1e-12, atol=1e-12):
        return Interval(estimate, estimate, estimate, int(num.size))
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, num.size, size=(resamples, num.size))
    with np.errstate(divide="ignore", invalid="ignore"):
        stats = num[idx].sum(axis=1) / den[idx].sum(axis=1)
    stats = stats[np.isfinite(stats)]  # resamples drawing only zero-distance routes have no ratio
    # bias correction: where the estimate falls in the bootstrap distribution (ties count half, as scipy's)
    share = (np.count_nonzero(stats < estimate) + np.count_nonzero(stats <= estimate)) / (2.0 * stats.size)
    z0 = _NORMAL.inv_cdf(min(max(share, 1e-12), 1.0 - 1e-12))
    with np.errstate(divide="ignore", invalid="ignore"):
        jackknife = (num.sum() - num) / (den.sum() - den)
    a = _acceleration(jackknife[np.isfinite(jackknife)])
    tail = (1.0 - confidence) / 2.0
    levels = [_NORMAL.cdf(z0 + (z0 + z) / (1.0 - a * (z0 + z)))
              for z in (_NORMAL.inv_cdf(tail), _NORMAL.inv_cdf(1.0 - tail))]
    low, high = np.percentile(stats, [100.0 * levels[0], 100.0 * levels[1]])
    return Interval(estimate, float(low), float(high), int(num.size))


def bootstrap_mean(values: Sequence[float], *, confidence: float = CONFIDENCE, resamples: int = RESAMPLES,
                   seed: int = SEED) -> Interval:
    """The mean of ``values`` with its BCa bootstrap interval at ``confidence`` (an empty list: mean 0, no
    interval)."""
    interval = bootstrap_ratio(values, [1.0] * len(values), confidence=confidence, resamples=resamples, seed=seed)
    return interval or Interval(0.0, None, None, 0)
