"""The second Heuristic Process backend: a real small causal language model (e.g. the paper's Qwen1.5-1.8B).

Supervised fine-tuning of any Hugging Face causal LM from a local folder on the bank's exported chat JSONL
(plain transformers, loss on the assistant turn only), and the few-shot chat prompt for inference: the system
prompt, the k retrieved memories as earlier user/assistant turns, then the current scene. Nothing is ever
downloaded: every ``from_pretrained`` is ``local_files_only``.
"""

from __future__ import annotations

import json
import random
import time
from pathlib import Path

import numpy as np

from leapad_service.decision.analytic.prompts import SYSTEM_PROMPT
from leapad_service.decision.analytic.rules import format_reply
from leapad_service.schemas import MemorySample

#: used when a tokenizer has no chat template of its own
FALLBACK_TEMPLATE = (
    "{% for m in messages %}<|{{ m['role'] }}|>\n{{ m['content'] }}\n{% endfor %}"
    "{% if add_generation_prompt %}<|assistant|>\n{% endif %}"
)


def load(path: str | Path):
    """(tokenizer, model) from a local folder; the model in eval mode on the CPU."""
    from transformers import AutoModelForCausalLM, AutoTokenizer

    tokenizer = AutoTokenizer.from_pretrained(str(path), local_files_only=True)
    if not tokenizer.chat_template:
        tokenizer.chat_template = FALLBACK_TEMPLATE
    if tokenizer.pad_token is None:
        tokenizer.pad_token = tokenizer.eos_token
    model = AutoModelForCausalLM.from_pretrained(str(path), local_files_only=True)
    model.eval()
    return tokenizer, model


def few_shot_messages(scene_text: str, memories: list[MemorySample], system_prompt: str = SYSTEM_PROMPT) -> list[dict]:
    """The chat prompt: system, then each memory as a solved example, then the current scene."""
    messages = [{"role": "system", "content": system_prompt}]
    for m in memories:
        messages += [{"role": "user", "content": m.scene_text},
                     {"role": "assistant", "content": format_reply(m.reasoning, m.decision)}]
    messages.append({"role": "user", "content": scene_text})
    return messages


def _encode_example(tokenizer, messages: list[dict], max_length: int) -> tuple[list[int], list[int]] | None:
    prompt = tokenizer.apply_chat_template(messages[:-1], add_generation_prompt=True, tokenize=False)
    full = prompt + messages[-1]["content"] + (tokenizer.eos_token or "")
    p_ids = tokenizer(prompt, add_special_tokens=False)["input_ids"]
    ids = tokenizer(full, add_special_tokens=False)["input_ids"]
    if len(ids) > max_length:
        cut = len(ids) - max_length  # keep the answer: drop the prompt's beginning
        ids, p_len = ids[cut:], max(len(p_ids) - cut, 0)
    else:
        p_len = len(p_ids)
    if p_len >= len(ids):
        return None
    return ids, [-100] * p_len + ids[p_len:]


def train_hf(data: Path, base: Path, out: Path, *, epochs: int = 1, lr: float = 5e-5, batch_size: int = 4,
             max_length: int = 1024, seed: int = 0, max_examples: int | None = None, progress=None) -> dict:
    """Fine-tune the causal LM at ``base`` on chat JSONL ``data`` and save it (with its tokenizer) to ``out``."""
    import torch

    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    tokenizer, model = load(base)
    records = [json.loads(line) for line in data.read_text(encoding="utf-8").splitlines() if line.strip()]
    if max_examples:
        records = records[:max_examples]
    examples = [e for r in records if (e := _encode_example(tokenizer, r["messages"], max_length))]
    if not examples:
        raise ValueError(f"{data} holds no usable chat examples")
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=lr)
    losses, t0 = [], time.perf_counter()
    rng = random.Random(seed)
    for epoch in range(epochs):
        order = list(range(len(examples)))
        rng.shuffle(order)
        for start in range(0, len(order), batch_size):
            batch = [examples[i] for i in order[start:start + batch_size]]
            width = max(len(ids) for ids, _ in batch)
            pad = tokenizer.pad_token_id
            input_ids = torch.tensor([ids + [pad] * (width - len(ids)) for ids, _ in batch])
            labels = torch.tensor([lab + [-100] * (width - len(lab)) for _, lab in batch])
            attention = torch.tensor([[1] * len(ids) + [0] * (width - len(ids)) for ids, _ in batch])
            loss = model(input_ids=input_ids, attention_mask=attention, labels=labels).loss
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(float(loss.detach()))
            if progress:
                progress(epoch + 1, len(losses), losses[-1])
    model.eval()
    out.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(out))
    tokenizer.save_pretrained(str(out))
    metrics = {"examples": len(examples), "epochs": epochs, "steps": len(losses), "first_loss": losses[0],
               "last_loss": losses[-1], "seconds": round(time.perf_counter() - t0, 2), "seed": seed, "lr": lr,
               "base": str(base)}
    (out / "leapad_sft.json").write_text(json.dumps(metrics, indent=2) + "\n")
    return metrics


class HFGenerator:
    """Greedy generation of the paper-format reply for a few-shot chat prompt."""

    def __init__(self, path: str | Path, max_new_tokens: int = 96, max_length: int = 2048) -> None:
        self.tokenizer, self.model = load(path)
        self.max_new_tokens = max_new_tokens
        self.max_length = max_length
        self.name = Path(path).name

    def __call__(self, messages: list[dict]) -> str:
        import torch

        prompt = self.tokenizer.apply_chat_template(messages, add_generation_prompt=True, tokenize=False)
        ids = self.tokenizer(prompt, add_special_tokens=False, return_tensors="pt")["input_ids"]
        ids = ids[:, -(self.max_length - self.max_new_tokens):]
        with torch.inference_mode():
            out = self.model.generate(ids, attention_mask=torch.ones_like(ids), max_new_tokens=self.max_new_tokens,
                                      do_sample=False, pad_token_id=self.tokenizer.pad_token_id)
        return self.tokenizer.decode(out[0, ids.shape[1]:], skip_special_tokens=True)
