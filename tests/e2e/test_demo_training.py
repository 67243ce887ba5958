"""The demo trains its training seeds in parallel worker processes, on the pool that survives worker deaths."""

import pytest
from synthetic import synthetic_bank

from leapad_service.config import MemorySettings
from leapad_service.learning.train import TrainConfig
from leapad_service.pipelines.parallel_training import train_in_workers


@pytest.mark.slow
def test_training_seeds_run_in_workers_and_each_writes_its_checkpoint(tmp_path):
    bank = synthetic_bank(tmp_path / "bank.db")
    bank.close()
    jobs = {seed: (tmp_path / f"seed{seed}", TrainConfig(seed=seed, epochs=1, batch_size=32)) for seed in (0, 1)}
    metrics = train_in_workers(MemorySettings(url=f"sqlite:///{tmp_path / 'bank.db'}"), jobs, workers=2)
    assert sorted(metrics) == [0, 1]
    for seed, (path, _) in jobs.items():
        assert "3_shots" in metrics[seed]["val_accuracy"] and any(path.iterdir())
