"""The language-model System I's prompt: the budget never cuts the system prompt or the current scene, the
compact reply round-trips through the strict parser, decoding stops at the decision, and the lean forward
pass matches the Hugging Face model."""

import pytest
import torch

from leapad_service.chat_format.prompt import parse_reply
from leapad_service.chat_format.shots import Shot, messages
from leapad_service.learning.lm.decode import decision_complete
from leapad_service.learning.lm.fastllama import FastLlama, supports
from leapad_service.learning.lm.prompt import PromptBudgetError, fit_shots
from leapad_service.learning.lm.reply import compact_reply
from leapad_service.schemas import MetaAction


def words(msgs):
    return sum(len(m["content"].split()) + 2 for m in msgs)


def test_budget_drops_whole_shots_least_similar_first_and_never_cuts_system_or_scene():
    shots = [Shot("alpha " * 50, "## Reasoning\nx\n## Decision\nAC", 0.9, 1),
             Shot("beta " * 50, "## Reasoning\ny\n## Decision\nDC", 0.5, 2),
             Shot("gamma " * 50, "## Reasoning\nz\n## Decision\nSTOP", 0.7, 3)]
    system, scene = "system rules " * 20, "current scene " * 30
    full = words(messages(scene, shots, system))
    kept, n = fit_shots(scene, shots, words, full, system)
    assert [s.memory_id for s in kept] == [1, 2, 3] and n == full
    kept, n = fit_shots(scene, shots, words, full - 1, system)
    assert [s.memory_id for s in kept] == [1, 3]  # the least similar went first, order kept
    kept, n = fit_shots(scene, shots, words, full - 120, system)
    assert [s.memory_id for s in kept] == [1]
    msgs = messages(scene, kept, system)
    assert msgs[0]["content"] == system and msgs[-1]["content"] == scene and n <= full - 120
    kept, _ = fit_shots(scene, shots, words, words(messages(scene, [], system)), system)
    assert kept == []
    with pytest.raises(PromptBudgetError, match="system prompt and the current scene"):
        fit_shots(scene, shots, words, words(messages(scene, [], system)) - 1, system)


def test_compact_reply_names_the_key_object_and_the_binding_rule():
    from synthetic import sample

    s = sample(1, 0, 6.0, 2.0)
    reply = compact_reply(s.reasoning, s.decision, s.scene)
    reasoning, action = parse_reply(reply)
    assert action is MetaAction.STOP
    assert reasoning.startswith("Key object: car, ego lane, gap 6.0 m, stopped.")
    assert "Rule: car: gap 6.0 m" in reasoning and "car1x0" not in reply
    assert reasoning.endswith(f"\nEgo: speed {s.scene.ego.speed:.1f} m/s, target {s.scene.ego.target_speed:.1f} m/s.")
    free = compact_reply("The light is red. I must wait at the line.", MetaAction.STOP, None)
    assert parse_reply(free)[0] == "Key object: none.\nRule: I must wait at the line."


def test_decoding_stops_once_the_decision_is_whole():
    assert not decision_complete("## Reasoning\nKey object: none.\n## Decision\n")
    assert not decision_complete("## Reasoning\nx\n## Decision\nID")
    assert decision_complete("## Reasoning\nx\n## Decision\nIDLE")
    assert decision_complete("## Reasoning\nx\n## Decision\nMAYBE\n")


@pytest.mark.parametrize("arch", ["llama", "qwen2"])
def test_lean_forward_matches_the_hugging_face_model(arch):
    from transformers import LlamaConfig, LlamaForCausalLM, Qwen2Config, Qwen2ForCausalLM

    torch.manual_seed(0)
    common = dict(vocab_size=97, hidden_size=32, intermediate_size=64, num_hidden_layers=2, num_attention_heads=4,
                  num_key_value_heads=2, max_position_embeddings=256)
    model = LlamaForCausalLM(LlamaConfig(**common)) if arch == "llama" else \
        Qwen2ForCausalLM(Qwen2Config(**common, use_sliding_window=False))
    model.eval()
    assert supports(model)
    ids = torch.randint(0, 97, (1, 40))
    with torch.inference_mode():
        ref = model(input_ids=ids).logits[0]
        fast = FastLlama(model)
        first, cache = fast.forward(ids[0, :25].tolist(), None)
        last, cache = fast.forward(ids[0, 25:].tolist(), cache)
        step, cache = fast.forward([5], cache)
        ref_step = model(input_ids=torch.cat([ids, torch.tensor([[5]])], 1)).logits[0, -1]
        # a drafted pass: one row of logits per fed token
        rows, _ = fast.forward(ids[0, 30:].tolist(), cache.crop(30), every=True)
    torch.testing.assert_close(rows, ref[30:], atol=1e-4, rtol=1e-4)
    torch.testing.assert_close(first, ref[24], atol=1e-4, rtol=1e-4)
    torch.testing.assert_close(last, ref[-1], atol=1e-4, rtol=1e-4)
    torch.testing.assert_close(step, ref_step, atol=1e-4, rtol=1e-4)


def test_the_lean_cache_grows_and_crops_without_changing_the_logits():
    from transformers import LlamaConfig, LlamaForCausalLM

    from leapad_service.learning.lm.fastllama import KVCache

    torch.manual_seed(1)
    model = LlamaForCausalLM(LlamaConfig(vocab_size=61, hidden_size=32, intermediate_size=64, num_hidden_layers=2,
                                         num_attention_heads=4, num_key_value_heads=2, max_position_embeddings=128))
    model.eval()
    ids = torch.randint(0, 61, (1, 30))
    with torch.inference_mode():
        ref = model(input_ids=ids).logits[0]
        fast = FastLlama(model)
        cache = KVCache(2, 2, 8, torch.float32, room=4)  # room for 4 positions: every prompt below outgrows it
        _, cache = fast.forward(ids[0, :10].tolist(), cache)
        grown, cache = fast.forward(ids[0, 10:30].tolist(), cache)
        assert cache.k.shape[2] >= 30 and cache.length == 30
        # the next prompt shares the first 12 tokens: keep them, feed the rest
        again, cache = fast.forward(ids[0, 12:30].tolist(), cache.crop(12))
        with pytest.raises(ValueError, match="context"):
            fast.forward([1] * 99, cache)
    torch.testing.assert_close(grown, ref[-1], atol=1e-4, rtol=1e-4)
    torch.testing.assert_close(again, ref[-1], atol=1e-4, rtol=1e-4)


def test_a_claimed_huge_context_allocates_only_what_prompts_use():
    from transformers import LlamaConfig, LlamaForCausalLM

    torch.manual_seed(2)
    # a model folder's config is a file like any other: its context length must not decide the allocation
    model = LlamaForCausalLM(LlamaConfig(vocab_size=61, hidden_size=32, intermediate_size=64, num_hidden_layers=1,
                                         num_attention_heads=4, num_key_value_heads=4,
                                         max_position_embeddings=10**9))
    model.eval()
    fast = FastLlama(model)
    assert fast.cos.shape[0] == 1024 and fast.new_cache().k.shape[2] == 1024
    ids = torch.randint(0, 61, (1, 1100))  # past the first tables and cache: both grow
    with torch.inference_mode():
        ref = model(input_ids=ids).logits[0, -1]
        last, cache = fast.forward(ids[0].tolist(), None)
    assert 1100 <= fast.cos.shape[0] <= 2048 and cache.k.shape[2] >= 1100
    torch.testing.assert_close(last, ref, atol=1e-4, rtol=1e-4)


@pytest.mark.parametrize("threads", [-1, 10**6])
def test_the_lm_thread_setting_is_bounded(threads):
    from pydantic import ValidationError

    from leapad_service.config import HeuristicSettings

    with pytest.raises(ValidationError, match="lm_threads"):
        HeuristicSettings(lm_threads=threads)
    assert HeuristicSettings().lm_threads == 1


def test_an_end_of_turn_before_the_decision_is_never_chosen():
    from transformers import LlamaConfig, LlamaForCausalLM

    from leapad_service.learning.lm.decode import GreedyDecoder
    from leapad_service.learning.lm.scratch import train_tokenizer

    tok = train_tokenizer(["## Reasoning\nKey object: none.\n## Decision\nAC IDLE DC STOP"] * 3, 300)
    model = LlamaForCausalLM(LlamaConfig(vocab_size=len(tok), hidden_size=16, intermediate_size=32,
                                         num_hidden_layers=1, num_attention_heads=2, max_position_embeddings=64))
    decoder = GreedyDecoder(model.eval(), tok, 8)
    logits = torch.zeros(len(tok))
    logits[tok.eos_token_id], logits[7] = 5.0, 3.0  # the model would end the turn; its next choice is token 7
    new: list[int] = []
    assert decoder._step_done(new, logits) is None and new == [7]
