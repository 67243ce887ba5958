"""Loading a Hugging Face causal LM and its tokenizer from a local folder (never downloads).

Used by System I's language-model backend for every model alike: a downloaded checkpoint such as the paper's
Qwen1.5-1.8B-Chat, a LoRA fine-tune merged back into it, or the small model the project trains from scratch.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

#: used when a tokenizer has no chat template of its own
FALLBACK_TEMPLATE = (
    "{% for m in messages %}<|{{ m['role'] }}|>\n{{ m['content'] }}\n{% endfor %}"
    "{% if add_generation_prompt %}<|assistant|>\n{% endif %}"
)


def pick_device(device: str = "auto") -> str:
    """``auto``: the first CUDA GPU where there is one, else the CPU."""
    if device != "auto":
        return device
    import torch

    return "cuda" if torch.cuda.is_available() else "cpu"


def load_tokenizer(path: str | Path) -> Any:
    """The tokenizer of a local folder, with a chat template and a padding token."""
    from transformers import AutoTokenizer

    tokenizer = AutoTokenizer.from_pretrained(str(path), local_files_only=True)
    if not tokenizer.chat_template:
        tokenizer.chat_template = FALLBACK_TEMPLATE
    if tokenizer.pad_token is None:
        tokenizer.pad_token = tokenizer.eos_token
    return tokenizer


def load(path: str | Path, device: str = "cpu", bf16: bool = False) -> tuple[Any, Any]:
    """(tokenizer, model) from a local folder; the model in eval mode on ``device`` (bf16 if asked)."""
    import torch
    from transformers import AutoModelForCausalLM

    tokenizer = load_tokenizer(path)
    dtype = torch.bfloat16 if bf16 else torch.float32
    model = AutoModelForCausalLM.from_pretrained(str(path), local_files_only=True, dtype=dtype)
    # PreTrainedModel.to is decorated with functools.wraps(nn.Module.to): its stub's _Wrapped loses the binding of self
    model.to(device)  # type: ignore[arg-type]
    model.eval()
    return tokenizer, model
