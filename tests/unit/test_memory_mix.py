"""Memory that changes a decision without retraining: the kNN-style mix of System I's distribution with the
decisions of its closest memories (by the model's own encoding), calibrated on validation; close corrections
decide, agreeing memories change nothing."""

import numpy as np
import pytest
from synthetic import sample, synthetic_bank

from leapad_service.config import HeuristicSettings, MemorySettings, Settings
from leapad_service.learning.heuristic import HeuristicAgent
from leapad_service.learning.memory_mix import MixConfig, calibrate, mix
from leapad_service.learning.train import TrainConfig, train
from leapad_service.schemas import MetaAction, SampleSource

AC, DC, IDLE, STOP = 0, 1, 2, 3
P = np.array([0.1, 0.1, 0.2, 0.6])  # the model prefers STOP


def test_memories_that_agree_change_nothing_and_far_ones_take_no_part():
    agree = mix(P, np.array([STOP, STOP]), np.array([0.99, 0.99]), np.zeros(2, bool), MixConfig(0.98, 0.5))
    assert agree.probs.argmax() == STOP and agree.shares.sum() == pytest.approx(0.5)
    far = mix(P, np.array([AC, AC]), np.array([0.9, 0.8]), np.ones(2, bool), MixConfig(0.98, 0.5))
    assert np.allclose(far.probs, P) and not far.shares.any()


def test_a_close_correction_decides_even_when_ordinary_memories_have_no_weight():
    out = mix(P, np.array([STOP, AC]), np.array([0.995, 0.99]), np.array([False, True]), MixConfig(0.98, 0.0, 0.75))
    assert out.probs.argmax() == AC
    assert out.shares.tolist() == pytest.approx([0.0, 0.75])
    assert out.probs.sum() == pytest.approx(1.0)


def test_calibration_weighs_memories_that_know_better_and_ignores_ones_that_do_not():
    rng = np.random.default_rng(0)
    labels = rng.integers(0, 4, 400)
    p_model = np.full((400, 4), 0.2)
    p_model[np.arange(400), rng.integers(0, 4, 400)] = 0.4  # the model guesses
    right = np.repeat(labels[:, None], 3, axis=1)
    cfg, report = calibrate(p_model, right, np.full((400, 3), 0.995), labels)
    assert cfg.weight > 0 and report["val_accuracy_mixed"] == 1.0 > report["val_accuracy_model"]
    noise = rng.integers(0, 4, (400, 3))
    p_sure = np.eye(4)[labels] * 0.7 + 0.075
    cfg, report = calibrate(p_sure, noise, np.full((400, 3), 0.995), labels)
    assert cfg.weight == 0.0 and report["val_accuracy_mixed"] == report["val_accuracy_model"] == 1.0


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("mix")
    bank = synthetic_bank(root / "bank.db")
    metrics = train(bank, root / "model", TrainConfig(seed=0, epochs=30, val_fraction=0.3, batch_size=32))
    bank.close()
    return root, metrics


def _agent(root, shots=3):
    settings = Settings(memory=MemorySettings(url=f"sqlite:///{root / 'bank.db'}"),
                        heuristic=HeuristicSettings(model=str(root / "model"), shots=shots))
    return HeuristicAgent(settings)


def test_training_records_the_calibrated_mix_and_temperature(trained):
    _, metrics = trained
    assert metrics["memory_mix"]["val_samples"] > 30 and 0 <= metrics["memory_mix"]["weight"] <= 0.7
    assert metrics["calibration"]["temperature"] > 0


def test_a_reflection_correction_changes_the_decision_without_retraining(trained, tmp_path):
    root, _ = trained
    scene = sample(99, 0, 9.0, 1.0).scene  # a car 9 m ahead: the teacher and the model accelerate
    before = _agent(root).decide_scene(scene)
    assert before.action is MetaAction.AC and before.model_action is None
    correction = sample(99, 1, 9.0, 1.0).model_copy(update={
        "decision": MetaAction.STOP, "source": SampleSource.REFLECTION, "dedup_key": "correction-99",
        "reasoning": "Reflection: the car ahead was about to reverse; stop."})
    from leapad_service.memory.bank import MemoryBank

    bank = MemoryBank(MemorySettings(url=f"sqlite:///{root / 'bank.db'}"))
    (new_id,) = bank.add([correction])
    bank.flush()
    bank.close()
    after = _agent(root).decide_scene(scene)
    assert after.action is MetaAction.STOP and after.model_action is MetaAction.AC
    assert after.memory_shares.get(new_id, 0) >= 0.75
    assert f"#{new_id} (share" in after.reasoning
    assert _agent(root, shots=0).decide_scene(scene).action is MetaAction.AC  # 0 shots: no memories at all


def test_a_correction_does_not_spread_to_a_scene_with_other_objects(trained):
    from leapad_service.memory.bank import MemoryBank
    from leapad_service.schemas import EgoState, SceneDescription

    root, _ = trained
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{root / 'bank.db'}"))
    bank.add([sample(98, 1, 9.0, 1.0).model_copy(update={
        "decision": MetaAction.STOP, "source": SampleSource.REFLECTION, "dedup_key": "correction-98"})])
    bank.flush()
    ids = [s.id for s in bank.iter_samples() if s.source is SampleSource.REFLECTION]
    bank.close()
    empty = SceneDescription(ego=EgoState(speed=1.0, target_speed=1.0, speed_limit=13.9), text="No objects.")
    decision = _agent(root).decide_scene(empty)
    assert ids and not set(decision.memory_shares) & set(ids)  # the correction was made on a car ahead
