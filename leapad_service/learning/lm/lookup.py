"""Draft tokens for speculative greedy decoding, looked up in text the model has already seen.

System I's replies repeat themselves: the format's headings, the phrases of the rules, numbers copied from
the scene, and at 2 Hz most of the previous decision's reply. Where the last few tokens occurred before (in
the prompt, in recent replies or earlier in this reply), the tokens that followed them then are a cheap guess
of what comes next ("prompt lookup decoding"). The decoder checks a guess with one forward pass over all its
tokens and keeps only the prefix the model would have produced itself, so the reply is the greedy reply;
only the number of forward passes changes.
"""

from __future__ import annotations

from collections.abc import Iterable


class NgramLookup:
    """The latest occurrence of every 1..``order``-token n-gram in a token stream, for drafting what follows
    the stream's current suffix."""

    def __init__(self, order: int = 3) -> None:
        if order < 1:
            raise ValueError("the n-gram order must be at least 1")
        self.order = order
        self.tokens: list[int] = []
        # per n: n-gram -> index just past its latest occurrence that has a following token
        self._ends: list[dict[tuple[int, ...], int]] = [{} for _ in range(order)]

    def extend(self, tokens: Iterable[int]) -> None:
        """Append tokens to the stream."""
        tokens = list(tokens)
        if not self.tokens and len(tokens) > self.order:
            # a whole prompt at once: zip builds the n-grams in C, and later occurrences overwrite earlier ones
            self.tokens = tokens
            for n in range(1, self.order + 1):
                grams = zip(*(tokens[j:len(tokens) - n + j] for j in range(n)))
                self._ends[n - 1] = dict(zip(grams, range(n, len(tokens))))
            return
        for token in tokens:
            self.tokens.append(token)
            end = len(self.tokens) - 1  # the n-grams ending here now have a follower
            for n in range(1, min(self.order, end) + 1):
                self._ends[n - 1][tuple(self.tokens[end - n:end])] = end

    def draft(self, limit: int) -> list[int]:
        """Up to ``limit`` tokens that followed the longest earlier occurrence of the stream's suffix; empty
        when even its last token never occurred before."""
        if limit <= 0:
            return []
        for n in range(min(self.order, len(self.tokens)), 0, -1):
            end = self._ends[n - 1].get(tuple(self.tokens[-n:]))
            if end is not None:
                return self.tokens[end:end + limit]
        return []
