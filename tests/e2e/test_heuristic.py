"""The Heuristic Process: training is seeded and reproducible, inference matches, the agent drives SUMO."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest
import torch

from leapad_service.config import MemorySettings, Settings
from leapad_service.evaluation.accumulate import accumulate
from leapad_service.learning.heuristic import HeuristicAgent
from leapad_service.learning.inference import NumpyHeuristic
from leapad_service.learning.memory_set import MemorySet, evenly_spaced, scene_arrays
from leapad_service.learning.train import (
    CHECKPOINT_VERSION,
    CheckpointError,
    TrainConfig,
    load_checkpoint,
    train,
    untrained_checkpoint,
)
from leapad_service.memory.bank import MemoryBank
from leapad_service.services.wire import DecideRequest

pytestmark = pytest.mark.sumo


@pytest.fixture(scope="module")
def small_bank(constructed_cases, tmp_path_factory):
    root = tmp_path_factory.mktemp("heuristic")
    url = f"sqlite:///{root / 'bank.db'}"
    bank = MemoryBank(MemorySettings(url=url))
    cases = [str(constructed_cases[c]) for c in ("pedestrian", "red_light", "stop_sign", "signalized", "rear_end")]
    accumulate(cases, bank, Settings(scoring={"blocked_time_s": 40.0}), root / "drive", run_id="t", workers=2,
               progress=False)
    assert bank.count() > 50
    return bank, root


def test_training_is_reproducible_and_writes_a_versioned_checkpoint(small_bank):
    bank, root = small_bank
    cfg = TrainConfig(epochs=3, seed=7, val_fraction=0.0)
    m1 = train(bank, root / "a", cfg)
    m2 = train(bank, root / "b", cfg)
    w1 = torch.load(root / "a" / "model.pt", weights_only=True)
    w2 = torch.load(root / "b" / "model.pt", weights_only=True)
    assert all(torch.equal(w1[k], w2[k]) for k in w1)
    assert m1["train_loss"] == m2["train_loss"] and len(m1["train_loss"]) == 3
    meta = json.loads((root / "a" / "checkpoint.json").read_text())
    assert meta["version"] == CHECKPOINT_VERSION and meta["config"]["seed"] == 7 and meta["vocabulary"]
    assert meta["bank"]["encoder"].startswith("wordllama") and meta["metrics"]["samples"] == bank.count()
    other = train(bank, root / "c", TrainConfig(epochs=3, seed=8, val_fraction=0.0))
    assert other["train_loss"] != m1["train_loss"]


def test_numpy_inference_matches_the_torch_model(small_bank):
    bank, root = small_bank
    train(bank, root / "n", TrainConfig(epochs=2, seed=1, val_fraction=0.0))
    model, vocab, _ = load_checkpoint(root / "n")
    data, _ = MemorySet.from_bank(bank, vocab)
    net = NumpyHeuristic(model)
    rows = np.arange(min(20, len(data)))
    codes = net.encode(data.objects, data.mask, data.ego, data.tokens)
    with torch.inference_mode():
        torch_codes = model.encode({k: torch.from_numpy(getattr(data, k)) for k in ("objects", "mask", "ego", "tokens")})
    np.testing.assert_allclose(codes, torch_codes.numpy(), rtol=1e-4, atol=1e-5)
    for i in rows:
        hits = data.neighbours(data.vectors[i], 3)
        scene = {k: getattr(data, k)[i:i + 1] for k in ("objects", "mask", "ego", "tokens")}
        mem_arrays = data.memory_arrays([hits], 3)
        idx = np.asarray([[r for r, _ in hits]])
        logits, att = net.forward(net.encode(**scene), codes[idx], data.decisions[idx], mem_arrays["score"],
                                  mem_arrays["present"])
        mem = {k: torch.from_numpy(v) for k, v in mem_arrays.items()}
        with torch.inference_mode():
            t_logits, t_att = model({k: torch.from_numpy(v) for k, v in scene.items()}, mem)
        np.testing.assert_allclose(logits, t_logits.numpy(), rtol=1e-4, atol=1e-4)
        np.testing.assert_allclose(att, t_att.numpy(), rtol=1e-4, atol=1e-5)


def test_a_folder_of_checkpoints_is_an_ensemble_that_averages_its_members(small_bank):
    bank, root = small_bank
    for seed in (0, 1):
        train(bank, root / "ens" / f"seed{seed}", TrainConfig(epochs=2, seed=seed, val_fraction=0.0))

    def agent(path):
        return HeuristicAgent(Settings(memory={"url": bank.cfg.url}, heuristic={"model": str(path), "shots": 2}))

    def codes(a, scene):
        return [m.net.encode(**scene_arrays([scene], m.vocab, a.mode)) for m in a.members]

    ens, first, second = agent(root / "ens"), agent(root / "ens" / "seed0"), agent(root / "ens" / "seed1")
    assert len(ens.members) == 2 and ens.model_name.endswith("@seed0+seed1") and len(first.members) == 1
    differ = 0
    for sample in list(bank.iter_samples())[:30]:
        hits = [ens.retrieve(sample.scene)]
        p_ens, _ = ens.probabilities(codes(ens, sample.scene), hits)
        p1, _ = first.probabilities(codes(first, sample.scene), hits)
        p2, _ = second.probabilities(codes(second, sample.scene), hits)
        np.testing.assert_allclose(p_ens, (p1 + p2) / 2, rtol=1e-6)
        differ += not np.allclose(p1, p2, atol=1e-3)
        assert ens.decide_scene(sample.scene).model == ens.model_name
    assert differ  # two seeds are two models, so the average is not one of them
    for a in (ens, first, second):
        a.close()


@pytest.mark.slow
def test_heuristic_agent_drives_with_grounded_reasoning(small_bank, constructed_cases, tmp_path):
    bank, root = small_bank
    train(bank, root / "drive_model", TrainConfig(epochs=8, seed=0, val_fraction=0.0))
    out = tmp_path / "eval"
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "eval", str(constructed_cases["clean"]),
                           "--agent", "heuristic", "--model", str(root / "drive_model"), "--memory", bank.cfg.url,
                           "--shots", "2", "--out", str(out), "--no-gate"], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    case = json.loads((out / "results.json").read_text())["cases"][0]
    assert case["status"] == "scored" and case["decisions"] > 0
    frames = [json.loads(line) for f in (out / "frames").iterdir() for line in f.read_text().splitlines()]
    assert {f["backend"] for f in frames} == {"heuristic"}  # System I alone decided every frame
    assert all(f["reasoning"].count("Memory #") == 2 for f in frames)
    assert all("Decision " in f["reasoning"] for f in frames)
    # the decision lists the memories it retrieved, the same as its reasoning names, and they are the bank's
    assert all(f["memories"] == [int(m) for m in re.findall(r"Memory #(\d+) ", f["reasoning"])] for f in frames)
    bank_ids = {s.id for s in bank.iter_samples()}
    assert {m for f in frames for m in f["memories"]} <= bank_ids


def test_untrained_and_broken_checkpoints(small_bank, tmp_path):
    bank, _ = small_bank
    untrained_checkpoint(tmp_path / "u", bank, TrainConfig(seed=3))
    model, vocab, meta = load_checkpoint(tmp_path / "u")
    assert meta["metrics"] == {"untrained": True} and len(vocab) > 2
    with pytest.raises(CheckpointError, match="not a heuristic checkpoint"):
        load_checkpoint(tmp_path / "nothing")
    assert list(evenly_spaced(10, 4)) == [0, 3, 6, 9] and list(evenly_spaced(3, 5)) == [0, 1, 2]


@pytest.mark.slow
def test_shots_experiment_runs_one_model_per_training_seed(small_bank, constructed_cases, tmp_path):
    bank, root = small_bank
    out = tmp_path / "shots"
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "experiment", "shots", "--memory",
                           bank.cfg.url, "--train-seeds", "2", "--seeds", "1", "--workers", "2",
                           "--cases", str(constructed_cases["clean"]), "--out", str(out)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    table = (out / "table.md").read_text()
    assert all(f"| {k} shots |" in table for k in range(4)) and "Paper (DS)" in table
    assert "2 training seeds x 1 SUMO seed" in table
    assert (out / "plot.png").read_bytes()[:4] == b"\x89PNG"
    rows = json.loads((out / "summary.json").read_text())["rows"]
    assert [[r["train_seed"] for r in row["seeds"]] for row in rows] == [[0, 1]] * 4
    models = {r["model"] for row in rows for r in row["seeds"]}
    assert models == {str(out / "models" / "seed0"), str(out / "models" / "seed1")}
    assert json.loads((out / "models" / "seed1" / "checkpoint.json").read_text())["config"]["seed"] == 1


def test_fine_tuning_continues_from_a_checkpoint_and_weights_corrections(small_bank, tmp_path):
    from leapad_service.schemas import MemorySampleIn, SampleSource

    bank, root = small_bank
    train(bank, tmp_path / "base", TrainConfig(epochs=2, seed=0, val_fraction=0.0))
    first = next(iter(bank.iter_samples()))
    bank.add([MemorySampleIn(**first.model_dump(include=set(MemorySampleIn.model_fields) - {"dedup_key", "source"}),
                             source=SampleSource.REFLECTION, dedup_key="corr-1")])
    m = train(bank, tmp_path / "tuned", TrainConfig(epochs=1, seed=0, val_fraction=0.0,
                                                    init_from=str(tmp_path / "base")))
    base_vocab = json.loads((tmp_path / "base" / "checkpoint.json").read_text())["vocabulary"]
    tuned = json.loads((tmp_path / "tuned" / "checkpoint.json").read_text())
    assert tuned["vocabulary"] == base_vocab and tuned["config"]["init_from"] == str(tmp_path / "base")
    assert m["reflection_samples"] == 1 and m["train_samples"] == m["samples"] + 4  # seen 5 times


@pytest.mark.slow
def test_adapt_on_any_place_gathers_its_memory_and_refuses_an_evaluated_memory_case(small_bank, constructed_cases,
                                                                                   tmp_path):
    bank, root = small_bank
    train(bank, root / "adapt_model", TrainConfig(epochs=2, seed=0, val_fraction=0.0))
    out = tmp_path / "adapt"
    common = [sys.executable, "-m", "leapad_service.cli", "experiment", "adapt", "--model", str(root / "adapt_model"),
              "--memory", bank.cfg.url, "--seeds", "1", "--workers", "1", "--out", str(out)]
    clash = subprocess.run([*common, "--cases", str(constructed_cases["clean"]),
                            "--memory-cases", str(constructed_cases["clean"])], capture_output=True, text=True,
                           timeout=300)
    said = " ".join(re.sub(r"[│╭╮╰╯─]", " ", clash.stderr).split())  # the error box wraps the message
    assert clash.returncode == 2 and "both evaluated and driven for memory" in said
    assert not (out / "town_bank.db").exists()  # refused before anything was driven
    # the pedestrian case is new to System I: its own samples leave (a); the clean case, absent from the
    # training bank, is the place's other route
    proc = subprocess.run([*common, "--cases", str(constructed_cases["pedestrian"]),
                           "--memory-cases", str(constructed_cases["clean"]), "--no-reflection", "--reference"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    table = (out / "table.md").read_text()
    labels = ["model alone (0 shots)", "(a) training-town memory", "(b) + this town's other routes",
              "Analytic Process (reference)"]
    assert all(f"| {label} |" in table for label in labels) and "reflection corrections" not in table
    banks = json.loads((out / "banks.json").read_text())
    assert banks["memory_cases"] == 1 and banks["evaluated_cases"] == 1 and banks["c"] is None
    assert banks["excluded_town"] == "pedestrian" and banks["a"] < bank.count()
    assert banks["b"] > banks["a"]  # the place's own memory was gathered and added


@pytest.mark.slow
def test_a_batch_of_scenes_gets_the_decisions_each_scene_gets_alone(small_bank):
    bank, root = small_bank
    train(bank, root / "batch", TrainConfig(epochs=2, seed=3, val_fraction=0.0))
    agent = HeuristicAgent(Settings(memory={"url": bank.cfg.url}, heuristic={"model": str(root / "batch"), "shots": 3}))
    scenes = [s.scene for s in list(bank.iter_samples())[:24]]
    alone = [agent.decide_scene(scene) for scene in scenes]
    together = agent.decide_scenes(scenes)
    assert agent.decide_scenes([]) == []
    assert len(together) == len(scenes)
    for a, b in zip(alone, together, strict=True):
        assert (a.action, a.memories, a.objects) == (b.action, b.memories, b.objects)
        assert a.action_probs == pytest.approx(b.action_probs, abs=1e-3)
        assert a.memory_shares == pytest.approx(b.memory_shares, abs=1e-3)  # rounded: the last digit may differ
        assert b.scene is not None and a.scene is not None and a.scene.text == b.scene.text
    agent.close()


@pytest.mark.slow
def test_the_heuristic_service_batches_concurrent_requests_and_answers_each_as_alone(small_bank):
    import asyncio

    import httpx

    from leapad_service.schemas import Decision
    from leapad_service.services.apps import heuristic_app

    bank, root = small_bank
    train(bank, root / "served", TrainConfig(epochs=2, seed=4, val_fraction=0.0))
    settings = Settings(memory={"url": bank.cfg.url}, heuristic={"model": str(root / "served"), "shots": 3})
    scenes = [s.scene for s in list(bank.iter_samples())[:16]]
    alone = HeuristicAgent(settings)
    expected = [alone.decide_scene(scene) for scene in scenes]
    app = heuristic_app(settings)

    async def concurrently():
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://service") as client:
            replies = await asyncio.gather(*(client.post("/v1/decide", content=DecideRequest(
                scene=scene, episode="e").model_dump_json()) for scene in scenes))
            return replies, (await client.get("/v1/batches")).json()

    replies, stats = asyncio.run(concurrently())
    assert all(r.status_code == 200 for r in replies)
    got = [Decision.model_validate_json(r.content) for r in replies]
    assert [(d.action, d.memories) for d in got] == [(d.action, d.memories) for d in expected]
    assert stats["decisions"] == 16 and stats["largest"] > 1 and stats["batches"] < 16
    alone.close()
