"""The paper's Tables 3, 4 and 5 on the benchmark: System I with 0..3 shots, with banks of several sizes, and
with memory from the other towns or the test town itself, few-shot and SFT on or off."""

from __future__ import annotations

from typing import Any

from leapad_service.config import with_overrides
from leapad_service.evaluation.accumulate import accumulate
from leapad_service.evaluation.cases import expand_cases
from leapad_service.evaluation.experiments import (
    Condition,
    heuristic_settings,
    memory_size_conditions,
    run_conditions,
    shots_conditions,
    with_models,
    write_report,
)
from leapad_service.learning.train import TrainConfig, untrained_checkpoint
from leapad_service.memory.bank import MemoryBank
from leapad_service.pipelines.benchmark import TEST_TOWN, routes_folder
from leapad_service.pipelines.experiment_setup import (
    ExperimentInputs,
    Progress,
    no_progress,
    seed_models,
    system_one_models,
)

#: the paper's DS per condition, printed under each table for comparison
PAPER_SHOTS = {"0": 51.8, "1": 65.0, "2": 71.2, "3": 72.3}
PAPER_MEMORY_SIZE = {"0": 51.8, "90": 60.7, "900": 66.7, "9000": 72.3}


def shots_experiment(inputs: ExperimentInputs, progress: Progress = no_progress) -> list[dict[str, Any]]:
    """Table 3: System I with 0, 1, 2, 3 shots and the full bank; writes table.md, summary.json and plot.png
    into ``inputs.out`` and returns one row per condition."""
    models = system_one_models(inputs)
    progress(f"shots: {len(models)} System I model(s), {len(inputs.cases)} routes")
    conditions = with_models(shots_conditions(inputs.settings, [0, 1, 2, 3], inputs.agent), models)
    rows = run_conditions("shots", conditions, inputs.cases, inputs.seeds, inputs.out, inputs.workers,
                          roots=inputs.roots)
    write_report("shots", rows, inputs.out, PAPER_SHOTS)
    return rows


def memory_size_experiment(inputs: ExperimentInputs, sizes: list[int], shots: int,
                           progress: Progress = no_progress) -> list[dict[str, Any]]:
    """Table 4: banks of ``sizes`` samples evenly sampled from the full bank, ``shots`` shots (none for an empty
    bank); writes the report into ``inputs.out`` and returns one row per size."""
    models = system_one_models(inputs)
    progress(f"memory-size: banks of {', '.join(map(str, sizes))} samples, {len(models)} System I model(s)")
    conditions = with_models(memory_size_conditions(inputs.settings, sizes, shots, inputs.agent), models)
    rows = run_conditions("memory-size", conditions, inputs.cases, inputs.seeds, inputs.out, inputs.workers,
                          roots=inputs.roots)
    write_report("memory-size", rows, inputs.out, PAPER_MEMORY_SIZE)
    return rows


def generalization_experiment(inputs: ExperimentInputs, progress: Progress = no_progress) -> list[dict[str, Any]]:
    """Table 5: memory from the other towns vs the test town itself, few-shot on/off, SFT on/off.

    The test town's own memory is accumulated by the Analytic Process on its long routes (never the evaluated
    short ones); the no-SFT models have the same architecture and vocabulary with random weights (one per
    training seed).
    """
    base, out = inputs.settings, inputs.out
    out.mkdir(parents=True, exist_ok=True)
    test_url = f"sqlite:///{(out / 'test_town_bank.db').resolve()}"
    test_bank = MemoryBank(with_overrides(base, memory=test_url).memory)
    if test_bank.count() == 0:
        progress("generalization: the Analytic Process drives the test town's long routes for its own memory")
        accumulate(expand_cases([routes_folder(TEST_TOWN, "long")]), test_bank, base,
                   out / "test_town_accumulation", run_id="generalization", workers=inputs.workers)
    test_bank.close()
    sft = seed_models(base, inputs.train_seeds, out)
    untrained_paths = [out / "untrained_model" / f"seed{k}" for k in range(len(sft))]
    bank = MemoryBank(base.memory)
    for k, path in enumerate(untrained_paths):
        if not (path / "model.pt").exists():
            untrained_checkpoint(path, bank, TrainConfig(seed=k))
    bank.close()
    untrained = [str(p) for p in untrained_paths]
    conditions = []
    for mem_label, mem_url, exclude in (("other towns", base.memory.url, TEST_TOWN), ("test town", test_url, None)):
        for sft_label, models in (("SFT", sft), ("no SFT", untrained)):
            for shots in (3, 0):
                s = heuristic_settings(base, shots=shots, exclude_town=exclude)
                s = s.model_copy(update={"memory": s.memory.model_copy(update={"url": mem_url})})
                conditions.append(Condition(f"{mem_label}, {sft_label}, {shots} shots", "heuristic", s, models))
    progress(f"generalization: {len(conditions)} conditions")
    return run_conditions("generalization", conditions, inputs.cases, inputs.seeds, out, inputs.workers,
                          roots=inputs.roots)
