"""Which input makes memories matter: the attention model trained on the caption alone, the scene text alone,
or the full structured scene; held-out decision accuracy at 0..3 shots (by whole cases) and, if asked, DS."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from leapad_service.config import Settings
from leapad_service.evaluation.experiments import Condition, heuristic_settings, run_conditions
from leapad_service.learning.train import TrainConfig, train
from leapad_service.memory.bank import MemoryBank
from leapad_service.pipelines.experiment_setup import Progress, no_progress


@dataclass
class InputAblationInputs:
    """What the inputs experiment compares."""

    settings: Settings  #: the bank in memory.url
    out: Path
    inputs: list[str] = field(default_factory=lambda: ["caption", "text", "full"])
    seeds: int = 2  #: training seeds 1..N per input, and SUMO seeds 1..N per closed-loop condition
    epochs: int = 12
    retrieval_key: str = "auto"
    cases: list[str] = field(default_factory=list)  #: driven at 0 and 3 shots (none: offline accuracy only)
    roots: dict[str, str] = field(default_factory=dict)
    workers: int = 2


def input_ablation(inputs: InputAblationInputs, progress: Progress = no_progress) -> dict[str, Any]:
    """Train (or reuse) a model per input and seed, score them offline and on ``inputs.cases``; writes
    table.md, summary.json and plot.png into ``inputs.out`` and returns the summary."""
    base, out, modes, seeds = inputs.settings, inputs.out, inputs.inputs, inputs.seeds
    out.mkdir(parents=True, exist_ok=True)
    bank = MemoryBank(base.memory)
    offline: dict[str, dict[str, float]] = {}
    conditions = []
    for mode in modes:
        accs = []
        for seed in range(1, seeds + 1):
            path = out / f"model_{mode}_seed{seed}"
            meta_path = path / "checkpoint.json"
            if meta_path.exists():
                metrics = json.loads(meta_path.read_text())["metrics"]
            else:
                progress(f"inputs: training on the {mode} input, seed {seed}")
                metrics = train(bank, path, TrainConfig(seed=seed, epochs=inputs.epochs, input=mode,
                                                        val_fraction=0.3, retrieval_key=inputs.retrieval_key))
            accs.append(metrics["val_accuracy"])
        offline[mode] = {k: round(sum(a[k] for a in accs) / len(accs), 4) for k in accs[0]}
        model = str(out / f"model_{mode}_seed1")
        conditions += [Condition(f"{mode}, {k} shots", "heuristic", heuristic_settings(
            base, model=model, shots=k, retrieval_key=inputs.retrieval_key)) for k in (0, 3)]
    bank.close()
    lines = ["", "Held-out decision accuracy (30% of cases held back, mean over seeds):", "",
             "| input | " + " | ".join(offline[modes[0]]) + " |", "|---|" + "---:|" * len(offline[modes[0]])]
    lines += [f"| {m} | " + " | ".join(f"{v:.3f}" for v in offline[m].values()) + " |" for m in modes]
    if inputs.cases:
        run_conditions("inputs", conditions, inputs.cases, list(range(1, seeds + 1)), out, inputs.workers,
                       roots=inputs.roots)
    else:
        (out / "table.md").write_text("# Experiment: inputs\n")
        plot_offline(offline, out / "plot.png")
    with (out / "table.md").open("a") as f:
        f.write("\n".join(lines) + "\n")
    summary: dict[str, Any] = (json.loads((out / "summary.json").read_text()) if inputs.cases
                               else {"experiment": "inputs"})
    summary["offline_val_accuracy"] = offline
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def plot_offline(offline: dict[str, dict[str, float]], path: Path) -> None:
    """Held-out decision accuracy against shots, one line per input."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.4), dpi=120)
    for mode, accs in offline.items():
        ax.plot(range(len(accs)), list(accs.values()), marker="o", label=mode)
    ax.set_xlabel("shots")
    ax.set_ylabel("held-out decision accuracy")
    ax.legend()
    ax.set_title("which input makes memories matter")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
