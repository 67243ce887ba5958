"""SFT of the language-model System I on the CPU: a model built here from nothing downloaded (a tokenizer
trained on the bank's text, a small Llama from a config) learns the reply format well enough to stay
below a fallback bound; the LoRA path trains and merges back into a plain model; seeds reproduce."""

import json

import pytest
from synthetic import synthetic_bank

from leapad_service.learning.lm.runtime import META_FILE, LMRunner
from leapad_service.learning.lm.scratch import ScratchConfig, build_scratch_model
from leapad_service.learning.lm.sft import LMTrainConfig, train_lm

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    root = tmp_path_factory.mktemp("lm")
    bank = synthetic_bank(root / "bank.db", cases=18, per_case=10)
    info = build_scratch_model(bank, root / "base", ScratchConfig(hidden=64, layers=2, heads=2, intermediate=128,
                                                                  vocab_size=512, context=1024))
    assert info["parameters"] < 200_000
    return bank, root


@pytest.fixture(scope="module")
def sft(base):
    bank, root = base
    # 6 epochs: after 3 the reply format is not learned yet (last loss ~0.54) and whether the unconditional reply
    # it writes happens to parse is luck of the seed (0-shot failures 0.96/0/0, 3-shot 0/0/0.33 for seeds 0-2);
    # after 6 (loss ~0.1) none fails for seeds 0-2
    return train_lm(bank, root / "base", root / "sft", LMTrainConfig(epochs=6, lr=3e-3, batch_size=4,
                                                                      val_fraction=0.25, val_decisions=24))


def test_tiny_lm_learns_the_format_and_stays_below_the_fallback_bound(base, sft):
    bank, root = base
    meta = sft
    t = meta["training"]
    assert t["lora"] is False and t["device"] == "cpu" and t["last_loss"] < t["first_loss"] * 0.05  # format learned
    assert meta["max_new_tokens"] >= t["reply_tokens_max"]  # the reply budget comes from the training replies
    val = meta["validation"]
    assert val["3_shots"]["parse_failure_rate"] <= 0.1 and val["0_shots"]["parse_failure_rate"] <= 0.1
    runner = LMRunner(root / "sft", "cpu")
    assert runner.system_prompt == meta["system_prompt"] and "Key object" in runner.system_prompt
    answer = runner.answer(next(iter(bank.iter_samples())).scene_text, [])
    assert answer.generation.stopped == "decision" and answer.generation.new_tokens <= runner.max_new_tokens


def test_drafted_decoding_writes_the_greedy_replies_in_fewer_passes(base, sft):
    from leapad_service.chat_format.shots import messages
    from leapad_service.learning.lm.decode import GreedyDecoder
    from leapad_service.learning.lm.prompt import prompt_ids
    from leapad_service.learning.lm.shots import ShotIndex

    bank, root = base
    index = ShotIndex.from_bank(bank)
    runner = LMRunner(root / "sft", "cpu")
    tok, budget = runner.tokenizer, runner.max_new_tokens
    decoders = {"plain": GreedyDecoder(runner.model, tok, budget, draft_tokens=0),
                "drafted": GreedyDecoder(runner.model, tok, budget),
                # the model's own forward and cache, as on a GPU
                "hf plain": GreedyDecoder(runner.model, tok, budget, draft_tokens=0, lean=False),
                "hf drafted": GreedyDecoder(runner.model, tok, budget, lean=False)}
    assert decoders["drafted"].fast is not None and decoders["hf drafted"].fast is None
    passes = dict.fromkeys(decoders, 0)
    for i in range(0, len(index), 9):
        for k in (0, 2):
            hits = index.neighbours(index.vectors[i], k, exclude_case=index.cases[i]) if k else []
            ids = prompt_ids(tok, messages(index.samples[i].scene_text, index.shots(hits), runner.system_prompt))
            gens = {name: d.generate(ids) for name, d in decoders.items()}
            ref = gens["plain"]
            for name, g in gens.items():
                assert (g.text, g.stopped, g.new_tokens) == (ref.text, ref.stopped, ref.new_tokens), name
                passes[name] += g.forward_passes
    # the replies repeat the format and each other: most drafted tokens are kept
    assert passes["drafted"] < passes["plain"] / 2 and passes["hf drafted"] < passes["hf plain"] / 2


def test_lora_on_the_cpu_merges_into_a_plain_model_and_is_seeded(base):
    from transformers import AutoModelForCausalLM

    bank, root = base
    cfg = LMTrainConfig(epochs=1, lr=1e-2, batch_size=8, lora="on", lora_r=4, max_samples=40, val_decisions=0,
                        grad_accum=2, seed=3)
    a = train_lm(bank, root / "base", root / "lora_a", cfg)
    b = train_lm(bank, root / "base", root / "lora_b", cfg)
    assert a["training"]["lora"] is True and a["training"]["trainable_parameters"] < a["training"]["parameters"] / 4
    assert a["training"]["steps"] == a["training"]["planned_steps"] == 3  # 36 examples, batch 8, 2 per step
    assert a["training"]["first_loss"] == b["training"]["first_loss"] and a["training"]["last_loss"] == b["training"]["last_loss"]
    assert not (root / "lora_a" / "adapter_config.json").exists()
    model = AutoModelForCausalLM.from_pretrained(root / "lora_a", local_files_only=True)
    assert type(model).__name__ == "LlamaForCausalLM"
    assert json.loads((root / "lora_a" / META_FILE).read_text())["training"]["lora"] is True


def test_a_scene_too_long_for_the_context_is_left_out_of_training_not_fatal(base):
    import random

    import numpy as np

    from leapad_service.chat_format.shots import COMPACT_SYSTEM_PROMPT, messages
    from leapad_service.learning.hf import load
    from leapad_service.learning.lm.prompt import chat_counter
    from leapad_service.learning.lm.sft import _examples
    from leapad_service.learning.lm.shots import ShotIndex

    bank, root = base
    tokenizer, _ = load(root / "base", "cpu")
    index = ShotIndex.from_bank(bank, size=40)
    count = chat_counter(tokenizer)
    budget = max(count(messages(s.scene_text, [], COMPACT_SYSTEM_PROMPT)) for s in index.samples)
    crowded = index.samples[0]
    index.samples[0] = crowded.model_copy(update={"scene_text": crowded.scene_text * 3})  # a crowded junction
    lengths = [count(messages(s.scene_text, [], COMPACT_SYSTEM_PROMPT)) for s in index.samples]
    rows = np.arange(len(index))
    neigh = {int(i): [] for i in rows}
    examples, too_long = _examples(tokenizer, index, index, rows, 0, budget, random.Random(0), neigh,
                                   COMPACT_SYSTEM_PROMPT)
    assert too_long == sum(n > budget for n in lengths) == 1
    assert len(examples) + too_long == len(index)
    assert all(sum(label == -100 for label in labels) <= budget for _, labels in examples)


def test_each_episode_keeps_its_own_prefix_cache_and_gets_the_same_replies(base, sft):
    from leapad_service.chat_format.shots import messages
    from leapad_service.learning.lm.prompt import prompt_ids
    from leapad_service.learning.lm.shots import ShotIndex

    bank, root = base
    index = ShotIndex.from_bank(bank)
    runner = LMRunner(root / "sft", "cpu")

    def prompt(i):
        hits = index.neighbours(index.vectors[i], 2, exclude_case=index.cases[i])
        return prompt_ids(runner.tokenizer, messages(index.samples[i].scene_text, index.shots(hits),
                                                     runner.system_prompt))

    a, b = prompt(0), prompt(len(index) // 2)
    decoder, alone = runner.decoder, LMRunner(root / "sft", "cpu").decoder
    first_a, first_b = decoder.new_stream(), decoder.new_stream()
    decoder.generate(a, first_a)
    decoder.generate(b, first_b)
    again = decoder.generate(a, first_a)  # episode A's cache survived episode B's decision
    assert again.reused_tokens == len(a) - 1
    shared = decoder.generate(a)  # one stream for both: B's prompt evicted A's
    decoder.generate(b)
    evicted = decoder.generate(a)
    assert evicted.reused_tokens < again.reused_tokens
    assert again.text == evicted.text == shared.text == alone.generate(a).text


def test_the_heuristic_service_serves_a_language_model_per_episode(base, sft):
    from fastapi.testclient import TestClient

    from leapad_service.config import Settings
    from leapad_service.schemas import Decision
    from leapad_service.services.apps import heuristic_app, is_language_model
    from leapad_service.services.wire import DecideRequest

    bank, root = base
    assert is_language_model(str(root / "sft")) and not is_language_model(str(root / "nowhere"))
    client = TestClient(heuristic_app(Settings(heuristic={"model": str(root / "sft"), "shots": 2},
                                               memory={"url": bank.cfg.url})))
    scenes = [s.scene for s in list(bank.iter_samples())[:3]]
    for episode in ("a", "b"):
        for scene in scenes:
            reply = client.post("/v1/decide", content=DecideRequest(scene=scene, episode=episode).model_dump_json())
            assert reply.status_code == 200
            decision = Decision.model_validate_json(reply.content)
            assert decision.backend == "heuristic-lm" or decision.fallback
    assert client.get("/v1/batches").status_code == 404  # batching is the attention model's
