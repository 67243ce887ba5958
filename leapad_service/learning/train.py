"""Supervised fine-tuning of the Heuristic Process on the memory bank, seeded and reproducible.

Each training example is a stored sample (scene D -> the Analytic Process's decision S) together with its
top-k most similar *other* memories (never frames of its own case, which at test time would not be in the
bank). The number of shots is drawn from 0..k per example, so one model serves every k. A checkpoint is a
folder with ``model.pt`` and ``checkpoint.json`` (format version, vocabulary, model and training config,
metrics, the bank it came from).
"""

from __future__ import annotations

import json
import time
import zlib
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
from pydantic import BaseModel, Field
from torch import nn

from leapad_service.config import mask_url
from leapad_service.errors import ModelError
from leapad_service.fitloop import Epoch, FitPlan, fit, seed_everything
from leapad_service.learning.calibration import expected_calibration_error, fit_temperature, softmax
from leapad_service.learning.features import ACTIONS, Vocabulary
from leapad_service.learning.memory_mix import MixConfig, calibrate, unit_rows
from leapad_service.learning.memory_set import MemorySet
from leapad_service.learning.model import HeuristicNet
from leapad_service.memory.bank import MemoryBank, SampleFilter

#: each row's nearest memories, (row of the memory set, cosine), by row of the data
Neighbours = list[list[tuple[int, float]]]

CHECKPOINT_VERSION = 2  #: 2: object features carry the path relation, the conflict times and the stopping deceleration


class TrainConfig(BaseModel):
    """Hyper-parameters of a training run."""

    seed: int = 0
    epochs: int = 12
    batch_size: int = 128
    lr: float = 2e-3
    weight_decay: float = 1e-4
    hidden: int = 64
    shots: int = Field(3, ge=0, description="the most memories a training example sees")
    val_fraction: float = Field(0.1, ge=0, lt=1, description="share of cases held out for validation")
    max_samples: int | None = Field(None, description="train on this many samples, evenly spaced (None: all)")
    town: str | None = Field(None, description="train only on this town's samples")
    threads: int = Field(1, ge=1, description="torch threads; 1 keeps runs bit-reproducible (threaded CPU reductions are not)")
    init_from: str | None = Field(None, description="continue from this checkpoint (its vocabulary is kept)")
    reflection_weight: int = Field(5, ge=1, description="corrected (reflection) samples are seen this many times")
    input: Literal["full", "caption", "text"] = Field("full", description="what the model reads of a scene")
    retrieval_key: Literal["auto", "caption", "scene"] = Field("auto", description="what memories are retrieved by")
    exclude_town: str | None = Field(None, description="train without this town's samples")


def _tensors(arrays: dict[str, np.ndarray]) -> dict[str, torch.Tensor]:
    return {k: torch.from_numpy(np.ascontiguousarray(v)) for k, v in arrays.items()}


def _split(cases: np.ndarray, fraction: float, reflected: np.ndarray | None = None) -> np.ndarray:
    """Boolean mask of validation rows: whole cases, chosen by a stable hash of their case key (the case's
    contents, so the split is the same from any checkout). Reflection corrections always train: held out, a
    correction would never be learned."""
    val = np.array([zlib.crc32(c.encode()) % 1000 < fraction * 1000 for c in cases], dtype=bool)
    return val & ~reflected if reflected is not None else val


def _logits(model: HeuristicNet, data: MemorySet, memory: MemorySet, rows: np.ndarray, neigh: Neighbours,
            shots: int) -> np.ndarray:
    """The model's logits on ``data``'s ``rows`` with their neighbours, which are rows of ``memory``."""
    model.eval()
    with torch.inference_mode():
        scene = _tensors({"objects": data.objects[rows], "mask": data.mask[rows], "ego": data.ego[rows],
                          "tokens": data.tokens[rows]})
        mem = _tensors(memory.memory_arrays([neigh[i][:shots] for i in rows], shots))
        logits, _ = model(scene, mem)
    out: np.ndarray = logits.numpy()
    return out


def _accuracy(model: HeuristicNet, data: MemorySet, memory: MemorySet, rows: np.ndarray, neigh: Neighbours,
              shots: int) -> float:
    """Decision accuracy on ``data``'s ``rows`` with their neighbours, which are rows of ``memory``."""
    if not len(rows):
        return float("nan")
    return float((_logits(model, data, memory, rows, neigh, shots).argmax(-1) == data.decisions[rows]).mean())


def encodings(model: HeuristicNet, data: MemorySet, batch: int = 2048) -> np.ndarray:
    """The model's unit-length encodings of every scene of ``data`` (what the memory mix measures closeness by)."""
    model.eval()
    parts = []
    with torch.inference_mode():
        for i in range(0, len(data), batch):
            scene = _tensors({"objects": data.objects[i:i + batch], "mask": data.mask[i:i + batch],
                              "ego": data.ego[i:i + batch], "tokens": data.tokens[i:i + batch]})
            parts.append(model.encode(scene).numpy())
    return unit_rows(np.concatenate(parts)) if parts else np.zeros((0, model.hidden), dtype=np.float32)


def _memory_mix(model: HeuristicNet, data: MemorySet, memory: MemorySet, rows: np.ndarray, neigh: Neighbours,
                shots: int, temperature: float) -> dict[str, Any]:
    """The memory mix calibrated on the validation rows: their nearest training memories by the model's own
    encodings (never of their own case), mixed with the model's calibrated distribution at ``shots``."""
    k = max(shots, 1)
    if not len(rows) or len(memory) < k:
        return {"close": MixConfig().close, "weight": 0.0, "correction_weight": MixConfig().correction_weight,
                "val_samples": 0}
    p_model = softmax(_logits(model, data, memory, rows, neigh, shots), temperature)
    sims = encodings(model, data.subset(rows)) @ encodings(model, memory).T
    sims[data.cases[rows][:, None] == memory.cases[None, :]] = -np.inf
    top = np.argsort(-sims, axis=1)[:, :k]
    _, report = calibrate(p_model, memory.decisions[top], np.take_along_axis(sims, top, 1), data.decisions[rows])
    return report


def _calibration(model: HeuristicNet, data: MemorySet, memory: MemorySet, rows: np.ndarray, neigh: Neighbours,
                 shots: int) -> dict[str, Any]:
    """The softmax temperature fitted on the validation rows at the deployed number of shots, with the expected
    calibration error before and after."""
    if not len(rows):
        return {"temperature": 1.0, "val_samples": 0}
    logits, labels = _logits(model, data, memory, rows, neigh, shots), data.decisions[rows]
    t = fit_temperature(logits, labels)
    return {"temperature": t, "val_samples": int(len(rows)), "shots": shots,
            "ece_before": round(expected_calibration_error(logits, labels), 4),
            "ece_after": round(expected_calibration_error(logits, labels, t), 4)}


def train(bank: MemoryBank, out: Path, cfg: TrainConfig, progress: Callable[[int, int, float], object] | None = None
          ) -> dict[str, Any]:
    """Train on ``bank`` and write the checkpoint folder ``out``; returns the metrics."""
    t0 = time.perf_counter()
    seed_everything(cfg.seed, cfg.threads)
    rng = np.random.default_rng(cfg.seed)
    filt = SampleFilter(town=cfg.town, exclude_town=cfg.exclude_town)
    base = load_checkpoint(Path(cfg.init_from)) if cfg.init_from else None
    data, vocab = MemorySet.from_bank(bank, vocab=base[1] if base else None, filt=filt, size=cfg.max_samples,
                                      mode=cfg.input, key=cfg.retrieval_key)
    if len(data) < 10:
        raise ValueError(f"the bank holds {len(data)} usable samples; train needs at least 10")
    val = _split(data.cases, cfg.val_fraction, data.reflected)
    train_rows, val_rows = np.flatnonzero(~val), np.flatnonzero(val)
    if not len(train_rows):
        raise ValueError("every case landed in the validation split: lower val_fraction")
    # Memories come from the training rows only, and never from the example's own case.
    memory = data.subset(train_rows)
    neigh = [memory.neighbours(data.vectors[i], cfg.shots, exclude_case=data.cases[i]) for i in range(len(data))]
    if base:
        model = base[0]
        model.train()
    else:
        model = HeuristicNet(len(vocab), cfg.hidden)
    # Corrections are few among many ordinary samples: show them more often so they can change behaviour.
    if data.reflected is not None and cfg.reflection_weight > 1:
        extra = train_rows[data.reflected[train_rows]]
        train_rows = np.concatenate([train_rows, np.repeat(extra, cfg.reflection_weight - 1)])
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    counts = np.bincount(data.decisions[train_rows], minlength=len(ACTIONS)).astype(np.float32)
    weights = torch.from_numpy(counts.sum() / np.maximum(counts, 1.0) / len(ACTIONS)).clamp(max=5.0)
    loss_fn = nn.CrossEntropyLoss(weight=weights)

    def layout(_: int) -> Epoch[np.ndarray]:
        model.train()
        order = rng.permutation(train_rows)
        return Epoch([order[s:s + cfg.batch_size] for s in range(0, len(order), cfg.batch_size)], len(train_rows))

    def batch_loss(rows: np.ndarray) -> tuple[torch.Tensor, int]:
        shots = rng.integers(0, cfg.shots + 1, size=len(rows))
        scene = _tensors({"objects": data.objects[rows], "mask": data.mask[rows], "ego": data.ego[rows],
                          "tokens": data.tokens[rows]})
        mem = _tensors(memory.memory_arrays([neigh[i][:n] for i, n in zip(rows, shots)], cfg.shots))
        logits, _ = model(scene, mem)
        return loss_fn(logits, torch.from_numpy(data.decisions[rows])), len(rows)

    history = fit(opt, layout, batch_loss, FitPlan(epochs=cfg.epochs),
                  on_epoch=(lambda p: progress(p.epoch, p.epochs, p.loss)) if progress else None).epoch_losses
    metrics = {
        "train_loss": history,
        "train_accuracy": round(_accuracy(model, data, memory, train_rows, neigh, cfg.shots), 4),
        "val_accuracy": {f"{k}_shots": round(_accuracy(model, data, memory, val_rows, neigh, k), 4)
                         for k in range(cfg.shots + 1)},
        "calibration": (calibration := _calibration(model, data, memory, val_rows, neigh, cfg.shots)),
        "memory_mix": _memory_mix(model, data, memory, val_rows, neigh, cfg.shots, calibration["temperature"]),
        "samples": len(data), "train_samples": int(len(train_rows)), "val_samples": int(len(val_rows)),
        "reflection_samples": int(data.reflected.sum()) if data.reflected is not None else 0,
        "decisions": {a.value: int(c) for a, c in zip(ACTIONS, np.bincount(data.decisions, minlength=4))},
        "seconds": round(time.perf_counter() - t0, 2),
        "parameters": sum(p.numel() for p in model.parameters()),
    }
    save_checkpoint(out, model, vocab, cfg, metrics, bank)
    return metrics


def save_checkpoint(out: Path, model: HeuristicNet, vocab: Vocabulary, cfg: TrainConfig, metrics: dict[str, Any],
                    bank: MemoryBank) -> None:
    """Write ``out/model.pt`` and ``out/checkpoint.json``."""
    out.mkdir(parents=True, exist_ok=True)
    torch.save(model.state_dict(), out / "model.pt")
    name, dim = bank.bank_encoder()
    meta = {
        "version": CHECKPOINT_VERSION, "created": datetime.now(UTC).isoformat(), "kind": "leapad-heuristic-net",
        "hidden": model.hidden, "vocabulary": vocab.tokens, "config": cfg.model_dump(), "metrics": metrics,
        "bank": {"url": mask_url(bank.cfg.url), "revision": bank.revision(), "encoder": name, "dim": dim},
    }
    (out / "checkpoint.json").write_text(json.dumps(meta, indent=2) + "\n")


class CheckpointError(ModelError, ValueError):
    """A checkpoint folder that cannot be loaded; the message says why."""


def load_checkpoint(path: Path) -> tuple[HeuristicNet, Vocabulary, dict[str, Any]]:
    """Model (in eval mode), vocabulary and metadata of a checkpoint folder."""
    meta_path, weights = path / "checkpoint.json", path / "model.pt"
    if not meta_path.is_file() or not weights.is_file():
        raise CheckpointError(f"{path} is not a heuristic checkpoint (needs checkpoint.json and model.pt)")
    meta = json.loads(meta_path.read_text())
    if meta.get("version") != CHECKPOINT_VERSION or meta.get("kind") != "leapad-heuristic-net":
        raise CheckpointError(f"{path}: checkpoint format {meta.get('kind')} v{meta.get('version')} is not "
                              f"leapad-heuristic-net v{CHECKPOINT_VERSION}: its input features differ, train it again "
                              f"with `leapad train`")
    vocab = Vocabulary(meta["vocabulary"])
    model = HeuristicNet(len(vocab), meta["hidden"])
    model.load_state_dict(torch.load(weights, map_location="cpu", weights_only=True))
    model.eval()
    return model, vocab, meta


def untrained_checkpoint(out: Path, bank: MemoryBank, cfg: TrainConfig) -> None:
    """A checkpoint with the architecture and vocabulary but random weights (the "no SFT" baseline)."""
    torch.manual_seed(cfg.seed)
    _, vocab = MemorySet.from_bank(bank, size=cfg.max_samples, mode=cfg.input, key=cfg.retrieval_key)
    save_checkpoint(out, HeuristicNet(len(vocab), cfg.hidden), vocab, cfg, {"untrained": True}, bank)
