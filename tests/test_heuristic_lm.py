"""The language-model backend of the Heuristic Process, end to end on a tiny model built here from a config
(random weights, a tokenizer trained locally on the exported bank): nothing is downloaded."""

import json
import subprocess
import sys

import pytest
from test_heuristic import small_bank  # noqa: F401  (the shared accumulated bank fixture)

from leapad_service.learning.hf import HFGenerator, few_shot_messages, train_hf
from leapad_service.memory.portable import write_jsonl

pytestmark = pytest.mark.sumo

TEMPLATE = ("{% for m in messages %}<|{{ m['role'] }}|>\n{{ m['content'] }}\n{% endfor %}"
            "{% if add_generation_prompt %}<|assistant|>\n{% endif %}")


def tiny_model(folder, texts):
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers
    from transformers import GPT2Config, GPT2LMHeadModel, PreTrainedTokenizerFast

    tok = Tokenizer(models.BPE(unk_token="<unk>"))
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tok.decoder = decoders.ByteLevel()
    tok.train_from_iterator(texts, trainers.BpeTrainer(vocab_size=600, special_tokens=["<pad>", "<unk>", "<eos>"],
                                                       initial_alphabet=pre_tokenizers.ByteLevel.alphabet()))
    fast = PreTrainedTokenizerFast(tokenizer_object=tok, pad_token="<pad>", unk_token="<unk>", eos_token="<eos>")
    fast.chat_template = TEMPLATE
    fast.save_pretrained(folder)
    config = GPT2Config(vocab_size=len(fast), n_positions=4096, n_embd=48, n_layer=2, n_head=2,
                        bos_token_id=fast.eos_token_id, eos_token_id=fast.eos_token_id, pad_token_id=fast.pad_token_id)
    GPT2LMHeadModel(config).save_pretrained(folder)


def test_sft_then_few_shot_driving(small_bank, constructed_cases, tmp_path):  # noqa: F811
    bank, _ = small_bank
    data = tmp_path / "bank.jsonl"
    write_jsonl(bank.iter_samples(), data)
    records = [json.loads(line) for line in data.read_text().splitlines()]
    texts = [m["content"] for r in records for m in r["messages"]]
    tiny_model(tmp_path / "base", texts)
    metrics = train_hf(data, tmp_path / "base", tmp_path / "sft", epochs=3, lr=3e-3, batch_size=8,
                       max_length=768, max_examples=48)
    assert metrics["last_loss"] < metrics["first_loss"] * 0.8
    assert (tmp_path / "sft" / "leapad_sft.json").exists()
    gen = HFGenerator(tmp_path / "sft", max_new_tokens=24)
    memories = list(bank.iter_samples())[:2]
    messages = few_shot_messages("Critical objects:\n- none", memories)
    assert [m["role"] for m in messages] == ["system", "user", "assistant", "user", "assistant", "user"]
    assert messages[2]["content"].startswith("## Reasoning")
    assert isinstance(gen(messages), str)
    out = tmp_path / "eval"
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "eval", str(constructed_cases["clean"]),
                           "--agent", "heuristic-lm", "--model", str(tmp_path / "sft"), "--memory", bank.cfg.url,
                           "--shots", "1", "--out", str(out)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    case = json.loads((out / "results.json").read_text())["cases"][0]
    assert case["status"] == "scored" and case["decisions"] > 0
    frames = [json.loads(line) for f in (out / "frames").iterdir() for line in f.read_text().splitlines()]
    # a tiny model rarely writes the strict format: every frame is its parsed answer or a recorded fallback
    assert all(f["backend"] == "heuristic-lm" or "unparsable heuristic-lm reply" in (f["fallback"] or "")
               for f in frames)
    assert case["fallbacks"] == sum(1 for f in frames if f["fallback"])
