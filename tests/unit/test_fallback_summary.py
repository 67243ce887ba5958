"""Every run's summary carries its fallback and parse-failure rates (above 5% of decisions it warns) and its
decision latency."""

from leapad_service.evaluation.summary import fallback_warning, summarize
from leapad_service.schemas import CaseResult, CaseStatus


def result(decisions, fallbacks, parse_failures):
    return CaseResult(case="c", case_id="c", agent="heuristic-lm", seed=1, status=CaseStatus.SCORED, ds=90.0,
                      rc=100.0, is_=90.0, decisions=decisions, fallbacks=fallbacks, parse_failures=parse_failures)


def test_rates_and_the_warning():
    quiet = summarize([result(100, 2, 1), result(100, 3, 3)])
    assert (quiet.decisions, quiet.fallbacks, quiet.parse_failures) == (200, 5, 4)
    assert quiet.fallback_rate == 0.025 and quiet.parse_failure_rate == 0.02
    assert fallback_warning(quiet) is None
    loud = summarize([result(100, 6, 6)])
    assert loud.fallback_rate == 0.06
    assert "6.0% of 100 decisions" in fallback_warning(loud)
    assert fallback_warning(summarize([])) is None


def test_the_summary_carries_the_median_of_the_cases_latency_p50():
    cases = [result(10, 0, 0).model_copy(update={"decision_latency_ms_p50": p}) for p in (30.0, 45.0, 400.0)]
    failed = cases[0].model_copy(update={"status": CaseStatus.FAILED, "decision_latency_ms_p50": 9000.0})
    assert summarize([*cases, failed]).decision_latency_ms_p50 == 45.0  # a failed case's times do not count
