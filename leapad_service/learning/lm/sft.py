"""Supervised fine-tuning of a causal LM as System I, on examples built exactly like inference prompts.

Each example is a bank sample: its scene D as the current scene, 0..k retrieved memories of *other* cases as
shots (the number drawn per example and epoch, so one model serves every k), the prompt fitted to the
context by dropping the least similar shots, and the sample's compact reply (key object, binding rule,
decision) as the target; the loss is on that assistant turn only. On a GPU the default is LoRA (peft) in
bf16 with gradient checkpointing; on the CPU a small model is fine-tuned in full, in fp32. AdamW with a
cosine schedule after a linear warm-up and gradient accumulation; seeded.
"""

from __future__ import annotations

import json
import logging
import math
import random
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, Field

from leapad_service.chat_format.prompt import prompt_id
from leapad_service.chat_format.shots import COMPACT_SYSTEM_PROMPT, HEURISTIC_SYSTEM_PROMPT, messages
from leapad_service.config import mask_url
from leapad_service.fitloop import Epoch, FitPlan, fit, seed_everything
from leapad_service.learning.hf import load, pick_device
from leapad_service.learning.lm.prompt import PromptBudgetError, chat_counter, fit_shots, prompt_ids
from leapad_service.learning.lm.runtime import META_FILE, LMRunner, context_length
from leapad_service.learning.lm.scratch import SCRATCH_FILE
from leapad_service.learning.lm.shots import ShotIndex
from leapad_service.learning.retrieval import RetrievalKey, resolve_key
from leapad_service.learning.train import _split
from leapad_service.memory.bank import MemoryBank, SampleFilter

log = logging.getLogger(__name__)


class LMTrainConfig(BaseModel):
    """Hyper-parameters of a System I language-model fine-tuning run."""

    seed: int = 0
    epochs: int = 1
    lr: float = 2e-4
    batch_size: int = Field(8, ge=1)
    grad_accum: int = Field(1, ge=1, description="batches per optimizer step")
    warmup_ratio: float = Field(0.05, ge=0, lt=1)
    weight_decay: float = 0.0
    shots: int = Field(3, ge=0, description="the most memories a training prompt holds")
    val_fraction: float = Field(0.1, ge=0, lt=1, description="share of cases held out for validation")
    val_decisions: int = Field(200, ge=0, description="validation samples decoded after training")
    max_samples: int | None = Field(None, description="train on this many samples, evenly spaced")
    town: str | None = None
    exclude_town: str | None = None
    lora: Literal["auto", "on", "off"] = Field("auto", description="auto: LoRA on a GPU, full fine-tuning on the CPU")
    lora_r: int = Field(16, ge=1)
    lora_alpha: int = Field(32, ge=1)
    lora_dropout: float = Field(0.05, ge=0, lt=1)
    gradient_checkpointing: Literal["auto", "on", "off"] = "auto"
    device: str = "auto"
    threads: int = Field(1, ge=1, description="CPU torch threads (1 is bit-reproducible)")
    context: int | None = Field(None, ge=64, description="prompt + reply tokens (default: the model's context)")
    time_limit_s: float | None = Field(None, gt=0, description="stop after this long (the schedule still ends)")
    retrieval_key: RetrievalKey = "auto"
    system_prompt: Literal["auto", "paper", "compact"] = Field(
        "auto", description="auto: compact for a model built from scratch (leapad_scratch.json), else the paper's")


def system_prompt_for(base: Path, choice: str) -> str:
    """The system prompt text a run fine-tunes with."""
    if choice == "auto":
        choice = "compact" if (base / SCRATCH_FILE).is_file() else "paper"
    return COMPACT_SYSTEM_PROMPT if choice == "compact" else HEURISTIC_SYSTEM_PROMPT


def _examples(tokenizer: Any, index: ShotIndex, memory: ShotIndex, rows: np.ndarray, shots: int, budget: int,
              rng: random.Random, neigh: dict[int, list[tuple[int, float]]], system: str
              ) -> tuple[list[tuple[list[int], list[int]]], int]:
    """The epoch's examples, and how many samples were left out because their scene alone overflows the
    context (the model can never answer those; at inference they are fallbacks, counted in the summary)."""
    count = chat_counter(tokenizer)
    eos = tokenizer.eos_token_id
    out, too_long = [], 0
    for i in rows:
        n = rng.randint(0, shots)
        sample = index.samples[i]
        hits = neigh[int(i)][:n]
        try:
            used, _ = fit_shots(sample.scene_text, memory.shots(hits), count, budget, system)
        except PromptBudgetError:
            too_long += 1
            continue
        p = prompt_ids(tokenizer, messages(sample.scene_text, used, system))
        r = tokenizer(index.replies[i], add_special_tokens=False)["input_ids"] + [eos]
        out.append((p + r, [-100] * len(p) + r))
    return out, too_long


def _batches(examples: list[tuple[list[int], list[int]]], batch_size: int, rng: random.Random) -> list[list[int]]:
    """Shuffled batches of similar lengths (less padding), in shuffled order."""
    order = list(range(len(examples)))
    rng.shuffle(order)
    chunk = batch_size * 32
    batches = []
    for start in range(0, len(order), chunk):
        part = sorted(order[start:start + chunk], key=lambda i: len(examples[i][0]))
        batches += [part[j:j + batch_size] for j in range(0, len(part), batch_size)]
    rng.shuffle(batches)
    return batches


def _prepare_model(model: Any, cfg: LMTrainConfig, device: str) -> tuple[Any, bool, bool]:
    use_lora = cfg.lora == "on" or (cfg.lora == "auto" and device == "cuda")
    ckpt = cfg.gradient_checkpointing == "on" or (cfg.gradient_checkpointing == "auto" and device == "cuda")
    if ckpt:
        model.gradient_checkpointing_enable(gradient_checkpointing_kwargs={"use_reentrant": False})
        model.config.use_cache = False
    if use_lora:
        from peft import LoraConfig, get_peft_model

        model = get_peft_model(model, LoraConfig(r=cfg.lora_r, lora_alpha=cfg.lora_alpha, lora_dropout=cfg.lora_dropout,
                                                 target_modules="all-linear", task_type="CAUSAL_LM"))
        if ckpt:
            model.enable_input_require_grads()
    return model, use_lora, ckpt


def train_lm(bank: MemoryBank, base: Path, out: Path, cfg: LMTrainConfig,
             progress: Callable[[int, int, int, float], object] | None = None) -> dict[str, Any]:
    """Fine-tune the causal LM at ``base`` on ``bank`` and write a complete model folder to ``out``."""
    import torch
    from transformers import get_cosine_schedule_with_warmup

    t0, cpu0 = time.perf_counter(), time.process_time()
    device = pick_device(cfg.device)
    seed_everything(cfg.seed, cfg.threads if device == "cpu" else None)
    bf16 = device == "cuda" and torch.cuda.is_bf16_supported()
    tokenizer, model = load(base, device, bf16=bf16)
    context = cfg.context or context_length(model, tokenizer)
    filt = SampleFilter(town=cfg.town, exclude_town=cfg.exclude_town)
    index = ShotIndex.from_bank(bank, filt, size=cfg.max_samples, key=cfg.retrieval_key)
    if len(index) < 10:
        raise ValueError(f"the bank holds {len(index)} usable samples; train-lm needs at least 10")
    val = _split(index.cases, cfg.val_fraction)
    train_rows, val_rows = np.flatnonzero(~val), np.flatnonzero(val)
    if not len(train_rows):
        raise ValueError("every case landed in the validation split: lower val_fraction")
    # shots come from the training rows only, and never from the example's own case
    memory = index.subset(train_rows)
    neigh = {int(i): memory.neighbours(index.vectors[i], cfg.shots, exclude_case=index.cases[i])
             for i in range(len(index))}
    reply_lengths = [len(tokenizer(index.replies[i], add_special_tokens=False)["input_ids"]) + 1 for i in train_rows]
    max_new_tokens = int(math.ceil(max(reply_lengths) * 1.25)) + 4
    budget = context - max_new_tokens
    system = system_prompt_for(Path(base), cfg.system_prompt)
    model, use_lora, ckpt = _prepare_model(model, cfg, device)
    model.train()
    params = [p for p in model.parameters() if p.requires_grad]
    opt = torch.optim.AdamW(params, lr=cfg.lr, betas=(0.9, 0.95), weight_decay=cfg.weight_decay)
    steps_per_epoch = math.ceil(math.ceil(len(train_rows) / cfg.batch_size) / cfg.grad_accum)
    total_steps = steps_per_epoch * cfg.epochs
    sched = get_cosine_schedule_with_warmup(opt, int(cfg.warmup_ratio * total_steps), total_steps)
    rng = random.Random(cfg.seed)
    pad = tokenizer.pad_token_id
    examples: list[tuple[list[int], list[int]]] = []
    too_long = tokens_seen = 0

    def layout(epoch: int) -> Epoch[list[tuple[list[int], list[int]]]]:
        nonlocal examples, too_long
        examples, too_long = _examples(tokenizer, index, memory, train_rows, cfg.shots, budget, rng, neigh, system)
        if not examples:
            raise ValueError(f"no training sample's scene fits the {budget} prompt tokens the context leaves: "
                             "use a model with a longer context")
        if too_long and epoch == 0:
            log.warning("train-lm: %d of %d samples left out, their scene alone exceeds the %d prompt tokens of "
                        "the context", too_long, len(train_rows), budget)
        return Epoch([[examples[i] for i in ids] for ids in _batches(examples, cfg.batch_size, rng)], len(examples))

    def batch_loss(batch: list[tuple[list[int], list[int]]]) -> tuple[torch.Tensor, int]:
        nonlocal tokens_seen
        width = max(len(ids) for ids, _ in batch)
        input_ids = torch.tensor([ids + [pad] * (width - len(ids)) for ids, _ in batch], device=device)
        labels = torch.tensor([lab + [-100] * (width - len(lab)) for _, lab in batch], device=device)
        # Right padding needs no attention mask in a causal LM (no real token attends to a later pad), and
        # without one the attention runs its fused causal kernel instead of a masked one several times slower.
        with torch.autocast(device_type="cuda", dtype=torch.bfloat16, enabled=bf16):
            loss: torch.Tensor = model(input_ids=input_ids, labels=labels).loss
        tokens_seen += sum(len(ids) for ids, _ in batch)
        return loss, len(batch)

    plan = FitPlan(epochs=cfg.epochs, grad_accum=cfg.grad_accum, clip_norm=1.0,
                   deadline=t0 + cfg.time_limit_s if cfg.time_limit_s else None)
    run = fit(opt, layout, batch_loss, plan, scheduler=sched,
              on_step=(lambda p: progress(p.epoch, p.step, total_steps, p.loss)) if progress else None)
    if run.stopped_early:
        log.warning("train-lm stopped at its time limit after %d of %d steps", run.steps, total_steps)
    losses = run.batch_losses
    train_s, train_cpu = time.perf_counter() - t0, time.process_time() - cpu0
    if use_lora:
        model = model.merge_and_unload()
    if ckpt:
        model.gradient_checkpointing_disable()
        model.config.use_cache = True
    model.eval()
    out.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(out))
    tokenizer.save_pretrained(str(out))
    name, dim = bank.bank_encoder()
    meta = {
        "kind": "leapad-heuristic-lm", "created": datetime.now(UTC).isoformat(), "base": str(base),
        "max_new_tokens": max_new_tokens, "context": context, "shots": cfg.shots, "system_prompt": system,
        "prompt_id": prompt_id(system),
        "retrieval_key": resolve_key(cfg.retrieval_key, name), "config": cfg.model_dump(),
        "bank": {"url": mask_url(bank.cfg.url), "revision": bank.revision(), "encoder": name, "dim": dim},
        "training": {"device": device, "bf16": bf16, "lora": use_lora, "gradient_checkpointing": ckpt,
                     "examples_per_epoch": len(examples), "too_long_for_context": too_long,
                     "val_samples": int(len(val_rows)),
                     "steps": run.steps, "planned_steps": total_steps, "stopped_at_time_limit": run.stopped_early,
                     "first_loss": round(losses[0], 4), "last_loss": round(float(np.mean(losses[-20:])), 4),
                     "tokens": tokens_seen, "seconds": round(train_s, 1),
                     "cpu_seconds": round(train_cpu, 1),
                     "reply_tokens_max": max(reply_lengths), "reply_tokens_mean": round(float(np.mean(reply_lengths)), 1),
                     "trainable_parameters": sum(p.numel() for p in params),
                     "parameters": sum(p.numel() for p in model.parameters())},
    }
    (out / META_FILE).write_text(json.dumps(meta, indent=2) + "\n")
    if cfg.val_decisions and len(val_rows):
        meta["validation"] = validate(LMRunner(out, device), index, memory, val_rows[:cfg.val_decisions], cfg.shots)
        (out / META_FILE).write_text(json.dumps(meta, indent=2) + "\n")
    return meta


def validate(runner: LMRunner, index: ShotIndex, memory: ShotIndex, rows: np.ndarray, shots: int) -> dict[str, Any]:
    """Decision accuracy and parse-failure rate on held-out samples, with 0 and with ``shots`` shots."""
    out = {}
    for k in sorted({0, shots}):
        correct = failed = 0
        for i in rows:
            hits = memory.neighbours(index.vectors[i], k, exclude_case=index.cases[i])
            answer = runner.answer(index.samples[i].scene_text, memory.shots(hits))
            failed += answer.action is None
            correct += answer.action is not None and answer.action == index.samples[i].decision
        out[f"{k}_shots"] = {"decisions": int(len(rows)), "accuracy": round(correct / max(len(rows), 1), 4),
                             "parse_failure_rate": round(failed / max(len(rows), 1), 4)}
    return out
