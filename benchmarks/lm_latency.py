"""Benchmark: decision latency of a language-model System I outside the loop.

    python benchmarks/lm_latency.py MODEL --memory sqlite:///runs/bank/bank.db [--decisions 20] [--shots 3]

Answers bank scenes spread over the whole bank, each with its ``--shots`` nearest memories of other cases
(the agent's path: prompt budget, greedy decoding with the KV cache, strict parse), on one CPU thread. Prints
p50/p90/mean latency (wall, and the process's CPU time, which a machine shared with other jobs inflates
less), the mean prompt, reused-prefix and new token counts, and the unparsable replies.
Consecutive samples here come from different scenes, so little of the prompt is reused: a worst case for
the prefix cache, which in the loop also reuses the shots when consecutive frames retrieve the same ones.
"""

from __future__ import annotations

import argparse
import time

import numpy as np


def main() -> None:
    from leapad_service.config import MemorySettings
    from leapad_service.learning.lm.runtime import LMRunner
    from leapad_service.learning.lm.shots import ShotIndex
    from leapad_service.memory.bank import MemoryBank

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("--memory", required=True)
    parser.add_argument("--decisions", type=int, default=20)
    parser.add_argument("--shots", type=int, default=3)
    args = parser.parse_args()
    runner = LMRunner(args.model, "cpu", threads=1)
    bank = MemoryBank(MemorySettings(url=args.memory))
    index = ShotIndex.from_bank(bank, key=runner.meta.get("retrieval_key", "caption"))
    lat, cpu, gens, failed = [], [], [], 0
    for i in np.linspace(0, len(index) - 1, args.decisions).astype(int):
        hits = index.neighbours(index.vectors[i], args.shots, exclude_case=index.cases[i]) if args.shots else []
        t, c = time.perf_counter(), time.process_time()
        answer = runner.answer(index.samples[i].scene_text, index.shots(hits))
        lat.append(1000.0 * (time.perf_counter() - t))
        cpu.append(1000.0 * (time.process_time() - c))
        failed += answer.action is None
        if answer.generation:
            g = answer.generation
            gens.append((g.prompt_tokens, g.reused_tokens, g.new_tokens))
    a = np.asarray(lat)
    m = np.asarray(gens, dtype=float).mean(0) if gens else [float("nan")] * 3
    print(f"{a.size} decisions, {args.shots} shots: p50 {np.percentile(a, 50):.1f} ms, "
          f"p90 {np.percentile(a, 90):.1f} ms, mean {a.mean():.1f} ms (CPU p50 {np.percentile(cpu, 50):.1f} ms); "
          f"tokens: prompt {m[0]:.0f}, reused {m[1]:.0f}, new {m[2]:.0f}; unparsable {failed}")


if __name__ == "__main__":
    main()
