"""Benchmark: decision latency of a language-model System I outside the loop.

    python benchmarks/lm_latency.py MODEL --memory sqlite:///runs/bank/bank.db [--decisions 20] [--shots 3]
    python benchmarks/lm_latency.py MODEL --memory URL --frames RUN/frames/CASE.jsonl [--decisions 200]
    ... [--draft 0 --draft 8] [--rounds 2]

Without ``--frames`` it answers bank scenes spread over the whole bank, each with its ``--shots`` nearest
memories of other cases (the agent's path: prompt budget, greedy decoding with the KV cache, strict parse).
Consecutive samples then come from different scenes, so little of the prompt is reused: a worst case for
the prefix cache. With ``--frames`` it replays a recorded drive of ``leapad eval`` instead: its scenes in
order, each with the memories that frame retrieved (looked up by id in ``--memory``), which is what the 2 Hz
loop asks of the model.

``--draft`` sets how many drafted tokens a forward pass may check (0: one token a pass, plain greedy
decoding); several values are interleaved round by round in one process, so they share the machine's load.
Prints, per value and round, p50/p90/mean latency (wall, and the thread's CPU time, which a machine shared
with other jobs inflates less), the mean prompt, reused-prefix and new token counts, the forward passes and
the unparsable replies, and the mean time of feeding the prompt's new tokens (the prefill; the rest is the
reply's decoding, the prompt's rendering and the parse); and whether every value gave the same replies.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np


def bank_prompts(index, decisions: int, shots: int) -> list[tuple[str, list]]:
    """Bank scenes spread over the bank, each with its nearest memories of other cases."""
    prompts = []
    for i in np.linspace(0, len(index) - 1, decisions).astype(int):
        hits = index.neighbours(index.vectors[i], shots, exclude_case=index.cases[i]) if shots else []
        prompts.append((index.samples[i].scene_text, index.shots(hits)))
    return prompts


def frame_prompts(index, path: Path, decisions: int) -> list[tuple[str, list]]:
    """A recorded drive's scenes in order, with the memories each frame retrieved."""
    from leapad_service.chat_format.shots import Shot

    rows = {s.id: i for i, s in enumerate(index.samples)}
    prompts = []
    with path.open() as f:
        for number, line in enumerate(f, 1):
            try:
                frame = json.loads(line)
            except json.JSONDecodeError as exc:
                raise SystemExit(f"{path}:{number}: not a frame log line ({exc.msg})") from None
            if not isinstance(frame, dict) or not isinstance(frame.get("scene"), str) or not frame["scene"]:
                continue  # a line without a scene (none was described at that step) is no decision to replay
            memories = frame.get("memories") or []
            if not isinstance(memories, list):
                raise SystemExit(f"{path}:{number}: 'memories' is not a list of memory ids")
            shots = []
            for memory_id in memories:
                if not isinstance(memory_id, int) or memory_id not in rows:
                    raise SystemExit(f"{path}:{number}: memory {memory_id!r} is not in the bank given by --memory")
                i = rows[memory_id]
                shots.append(Shot(index.samples[i].scene_text, index.replies[i], 1.0, memory_id))
            prompts.append((frame["scene"], shots))
            if len(prompts) == decisions:
                break
    return prompts


def _count(text: str) -> int:
    value = int(text)
    if not 0 <= value <= 64:
        raise argparse.ArgumentTypeError(f"{value} is not in 0..64")
    return value


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is not a positive count")
    return value


def main() -> None:
    from leapad_service.config import MemorySettings
    from leapad_service.learning.lm.runtime import LMRunner
    from leapad_service.learning.lm.shots import ShotIndex
    from leapad_service.memory.bank import MemoryBank

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("--memory", required=True)
    parser.add_argument("--decisions", type=_positive, default=20)
    parser.add_argument("--shots", type=int, default=3)
    parser.add_argument("--frames", type=Path, help="a frames JSONL of `leapad eval --out RUN` to replay")
    parser.add_argument("--draft", type=_count, action="append", help="drafted tokens a pass may check (repeatable)")
    parser.add_argument("--rounds", type=_positive, default=1)
    args = parser.parse_args()
    runner = LMRunner(args.model, "cpu", threads=1)
    bank = MemoryBank(MemorySettings(url=args.memory))
    index = ShotIndex.from_bank(bank, key=runner.meta.get("retrieval_key", "caption"))
    prompts = frame_prompts(index, args.frames, args.decisions) if args.frames else \
        bank_prompts(index, args.decisions, args.shots)
    where = f"{len(prompts)} frames of {args.frames.name}" if args.frames else \
        f"{len(prompts)} bank scenes, {args.shots} shots"
    replies: dict[int, list[str]] = {}
    for rnd in range(args.rounds):
        for draft in args.draft or [runner.decoder.draft_tokens]:
            runner.decoder.draft_tokens = draft
            lat, cpu, gens, failed, texts = [], [], [], 0, []
            for scene, shots in prompts:
                t, c = time.perf_counter(), time.thread_time()
                answer = runner.answer(scene, shots)
                lat.append(1000.0 * (time.perf_counter() - t))
                cpu.append(1000.0 * (time.thread_time() - c))
                failed += answer.action is None
                texts.append(answer.reply)
                if answer.generation:
                    g = answer.generation
                    gens.append((g.prompt_tokens, g.reused_tokens, g.new_tokens, g.forward_passes, g.prefill_ms))
            replies.setdefault(draft, texts)
            a = np.asarray(lat)
            m = np.asarray(gens, dtype=float).mean(0) if gens else [float("nan")] * 5
            print(f"round {rnd + 1}, draft {draft}: {where}: p50 {np.percentile(a, 50):.1f} ms, "
                  f"p90 {np.percentile(a, 90):.1f} ms, mean {a.mean():.1f} ms (CPU p50 {np.percentile(cpu, 50):.1f} ms, "
                  f"mean {np.mean(cpu):.1f} ms); tokens: prompt {m[0]:.0f}, reused {m[1]:.0f}, new {m[2]:.0f}; "
                  f"passes {m[3]:.1f}; prefill of the new prompt tokens {m[4]:.1f} ms mean; unparsable {failed}",
                  flush=True)
    if len(replies) > 1:
        same = [sum(x == y for x, y in zip(texts, next(iter(replies.values())))) for texts in replies.values()]
        print("replies identical to the first value's: " + ", ".join(
            f"draft {d}: {n}/{len(prompts)}" for d, n in zip(replies, same)))


if __name__ == "__main__":
    main()
