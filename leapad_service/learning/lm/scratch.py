"""A small System I language model made in the project from nothing downloaded: a byte-level BPE tokenizer
trained on the bank's own text (``tokenizers``) and a decoder-only transformer built from a small
``LlamaConfig`` with random, seeded weights. The result is an ordinary Hugging Face model folder, so
`train-lm`, the prompt builder, the parser and the `heuristic-lm` agent treat it like a downloaded model.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field

from leapad_service.chat_format.shots import COMPACT_SYSTEM_PROMPT, HEURISTIC_SYSTEM_PROMPT
from leapad_service.learning.lm.reply import compact_reply
from leapad_service.memory.bank import MemoryBank, SampleFilter

SCRATCH_FILE = "leapad_scratch.json"
SPECIAL = ["<|pad|>", "<|end|>", "<|system|>", "<|user|>", "<|assistant|>"]
CHAT_TEMPLATE = (
    "{% for m in messages %}<|{{ m['role'] }}|>\n{{ m['content'] }}<|end|>\n{% endfor %}"
    "{% if add_generation_prompt %}<|assistant|>\n{% endif %}"
)


class ScratchConfig(BaseModel):
    """Size of the tokenizer and the transformer."""

    seed: int = 0
    vocab_size: int = Field(2048, ge=300)
    hidden: int = Field(128, ge=16)
    layers: int = Field(2, ge=1)
    heads: int = Field(4, ge=1)
    intermediate: int = Field(384, ge=16)
    context: int = Field(2048, ge=128, description="position limit, and so the prompt budget")
    digits: Literal["merged", "single"] = Field(
        "merged", description="merged: frequent numbers become single tokens; single: every digit is a token")


def bank_texts(bank: MemoryBank, filt: SampleFilter = SampleFilter()) -> list[str]:
    """What the model will read and write: the system prompt, every scene D and compact reply."""
    texts = [HEURISTIC_SYSTEM_PROMPT, COMPACT_SYSTEM_PROMPT]
    for s in bank.iter_samples(filt):
        texts += [s.scene_text, compact_reply(s.reasoning, s.decision, s.scene)]
    return texts


def train_tokenizer(texts: list[str], vocab_size: int, digits: str = "merged") -> Any:
    """A byte-level BPE on ``texts``. With ``digits="merged"`` frequent numbers become single tokens, which keeps
    prompts and replies short; with ``"single"`` every digit is its own token, so two numbers are compared
    digit by digit instead of through the embeddings of hundreds of number tokens."""
    from tokenizers import Regex, Tokenizer, decoders, models, pre_tokenizers, trainers
    from transformers import PreTrainedTokenizerFast

    tok = Tokenizer(models.BPE())
    byte_level = pre_tokenizers.ByteLevel(add_prefix_space=False)
    # a digit keeps the space before it, as a word does: " 13.9" is " 1", "3", ".", "9"
    tok.pre_tokenizer = byte_level if digits == "merged" else pre_tokenizers.Sequence(
        [pre_tokenizers.Split(Regex(" ?[0-9]"), behavior="isolated"), byte_level])
    tok.decoder = decoders.ByteLevel()
    tok.train_from_iterator(texts, trainers.BpeTrainer(vocab_size=vocab_size, special_tokens=SPECIAL,
                                                       initial_alphabet=pre_tokenizers.ByteLevel.alphabet(),
                                                       show_progress=False))
    fast = PreTrainedTokenizerFast(tokenizer_object=tok, pad_token="<|pad|>", eos_token="<|end|>",
                                   additional_special_tokens=SPECIAL[2:])
    fast.chat_template = CHAT_TEMPLATE
    return fast


def build_scratch_model(bank: MemoryBank, out: Path, cfg: ScratchConfig = ScratchConfig(),
                        filt: SampleFilter = SampleFilter()) -> dict[str, Any]:
    """Write a tokenizer trained on ``bank`` and a randomly initialised small Llama to ``out``."""
    import torch
    from transformers import LlamaConfig, LlamaForCausalLM

    texts = bank_texts(bank, filt)
    if len(texts) < 3:
        raise ValueError("the bank is empty: accumulate experience before building a model on its text")
    tokenizer = train_tokenizer(texts, cfg.vocab_size, cfg.digits)
    torch.manual_seed(cfg.seed)
    config = LlamaConfig(vocab_size=len(tokenizer), hidden_size=cfg.hidden, intermediate_size=cfg.intermediate,
                         num_hidden_layers=cfg.layers, num_attention_heads=cfg.heads, num_key_value_heads=cfg.heads,
                         max_position_embeddings=cfg.context, tie_word_embeddings=True,
                         pad_token_id=tokenizer.pad_token_id, eos_token_id=tokenizer.eos_token_id,
                         bos_token_id=tokenizer.eos_token_id)
    model = LlamaForCausalLM(config)
    out.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(out))
    tokenizer.save_pretrained(str(out))
    info = {"kind": "leapad-scratch-lm", "config": cfg.model_dump(), "texts": len(texts),
            "vocabulary": len(tokenizer), "parameters": sum(p.numel() for p in model.parameters())}
    (out / SCRATCH_FILE).write_text(json.dumps(info, indent=2) + "\n")
    return info
