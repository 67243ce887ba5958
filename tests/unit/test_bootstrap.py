"""The bootstrap intervals against scipy.stats.bootstrap (BCa, its default) on fixed data: the mean of skewed route
scores, a ratio of sums resampled in pairs (infractions per km), and the cases with no interval to give."""

import numpy as np
import pytest
from scipy import stats

from leapad_service.evaluation.bootstrap import bootstrap_mean, bootstrap_ratio

#: route DS as a run gives them: many at 100, a few far below
ROUTE_DS = [100, 100, 100, 60, 100, 26.7, 100, 42, 100, 100, 88, 100, 0, 100, 70, 100, 94.2, 100, 55, 100]
INFRACTIONS = [0, 1, 0, 2, 0, 0, 1, 0, 0, 3, 0, 1]
KM = [0.5, 0.3, 0.8, 0.2, 0.4, 0.9, 0.3, 0.6, 0.2, 0.4, 0.7, 0.5]


def _scipy(data, statistic, seed, paired=False):
    res = stats.bootstrap(data, statistic, confidence_level=0.95, n_resamples=9999, paired=paired,
                          random_state=np.random.default_rng(seed))
    return res.confidence_interval.low, res.confidence_interval.high


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_interval_of_a_mean_is_scipys_bca_interval(seed):
    ours = bootstrap_mean(ROUTE_DS, seed=7)  # another seed than scipy's: agreement is not a shared random draw
    low, high = _scipy((np.array(ROUTE_DS),), np.mean, seed)
    width = high - low
    assert ours.mean == pytest.approx(np.mean(ROUTE_DS))
    assert ours.low == pytest.approx(low, abs=0.05 * width) and ours.high == pytest.approx(high, abs=0.05 * width)
    # BCa, not the percentile interval: the long low tail pulls the lower end down
    percentile = stats.bootstrap((np.array(ROUTE_DS),), np.mean, method="percentile", n_resamples=9999,
                                 random_state=np.random.default_rng(seed)).confidence_interval
    assert ours.low < percentile.low - 0.01 * width


def test_a_ratio_of_sums_resamples_its_pairs_together():
    def per_km(num, den, axis=-1):
        return num.sum(axis=axis) / den.sum(axis=axis)

    ours = bootstrap_ratio(INFRACTIONS, KM, seed=11)
    low, high = _scipy((np.array(INFRACTIONS, float), np.array(KM)), per_km, 5, paired=True)
    assert ours.mean == pytest.approx(sum(INFRACTIONS) / sum(KM))
    width = high - low
    assert ours.low == pytest.approx(low, abs=0.05 * width) and ours.high == pytest.approx(high, abs=0.05 * width)


def test_no_interval_from_fewer_than_two_values_and_a_point_from_equal_ones():
    assert (bootstrap_mean([]).n, bootstrap_mean([]).low) == (0, None)
    one = bootstrap_mean([42.0])
    assert (one.mean, one.low, one.high, one.text()) == (42.0, None, None, "42.0")
    same = bootstrap_mean([100.0] * 8)
    assert (same.low, same.high) == (100.0, 100.0)
    assert bootstrap_ratio([1, 2], [0, 0]) is None  # nothing driven: no rate
    assert bootstrap_ratio([0, 0, 0], [1.0, 2.0, 0.0]).text(2) == "0.00 [0.00, 0.00]"


def test_the_same_data_give_the_same_interval():
    assert bootstrap_mean(ROUTE_DS) == bootstrap_mean(list(ROUTE_DS))
    assert bootstrap_mean(ROUTE_DS, seed=1) != bootstrap_mean(ROUTE_DS, seed=2)
