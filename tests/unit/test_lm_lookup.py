"""Drafts for speculative decoding: the continuation of the latest, longest earlier occurrence of the suffix."""

import random

import pytest

from leapad_service.learning.lm.lookup import NgramLookup


def test_the_draft_continues_the_longest_then_latest_match():
    lookup = NgramLookup(order=3)
    lookup.extend([1, 2, 3, 9, 9, 7, 2, 3, 4, 5, 8, 2, 3])
    # "2 3" occurred twice before the suffix: the latest one continues "4 5"; "8 2 3" never did
    assert lookup.draft(2) == [4, 5]
    lookup.extend([9])
    assert lookup.draft(3) == [9, 7, 2]  # "2 3 9" occurred once, at the start
    lookup.extend([6])
    assert lookup.draft(4) == []  # 6 never occurred before
    assert lookup.draft(0) == []


def test_a_prompt_indexed_at_once_drafts_like_one_fed_token_by_token():
    rng = random.Random(0)
    tokens = [rng.randrange(12) for _ in range(400)]
    bulk, steps = NgramLookup(), NgramLookup()
    bulk.extend(tokens)
    for t in tokens:
        steps.extend([t])
    for _ in range(60):
        nxt = [rng.randrange(12)]
        bulk.extend(nxt)
        steps.extend(nxt)
        assert bulk.draft(6) == steps.draft(6)


def test_the_order_is_at_least_one():
    with pytest.raises(ValueError, match="order"):
        NgramLookup(order=0)
