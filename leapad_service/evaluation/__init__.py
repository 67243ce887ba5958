"""Batch evaluation: expanding case lists, writing and resuming results, summaries."""
