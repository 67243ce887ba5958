"""A learned scene encoder for retrieval, trained contrastively on the bank in the project (offline, seeded).

LeapVAD, the paper's successor, trains a scene encoder contrastively into 256-d scene tokens. This one reads
a scene's text (the description D, or a caption): words through an embedding, and every number through its
value (smooth features at several scales, so a 3 m gap and a 9 m gap differ) gated by the words before it
("gap", "speed", "ahead"). Mean and max pooling, centred and scaled by the bank's statistics (a batch's
while training), and a small MLP give a unit vector. Training is InfoNCE over
two augmented views of each scene (numbers jittered by a few percent, object lines dropped and shuffled),
plus a supervised term that pulls together scenes on which the Analytic Process decided the same. Training
runs in PyTorch; encoding runs the same forward pass in NumPy (one function serves both; tested to match).
"""

from __future__ import annotations

import hashlib
import json
import re
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any

import numpy as np
from pydantic import BaseModel, Field

from leapad_service.fitloop import Epoch, FitPlan, fit, seed_everything

if TYPE_CHECKING:
    import torch

#: An object's id opens its bullet's parentheses (``- car (veh12, 4.5 x 1.8 m): ...``, ``- red traffic light
#: (tls3), 12.0 m ahead``): an arbitrary string, not part of the scene (SUMO ids hold no commas). Only the id
#: goes: the rest of D's parentheses carry data (box offsets, heading, conflict times, link states).
_ID = re.compile(r"^(- [^(\n]*\()[^\n]*?(?=, |\)[:,.]|\)$)", re.MULTILINE)
#: a sign belongs to a number only where it starts a word ("closing at -2.0", "heading +90"), not in "5-10m"
_TOKEN = re.compile(r"(?:(?<![\w.])[-+])?\d+(?:\.\d+)?|[a-z]+")
_NUMBER_SCALES = np.asarray([1.0, 3.0, 10.0, 30.0], dtype=np.float32)
FILES = ("encoder.npz", "encoder.json")
#: the tokenisation and number features an encoder folder was trained with; older folders are refused
FORMAT = 2
#: a NumPy array or a torch tensor: the forward pass is written once for both libraries (``xp``), whose arrays
#: share no static type
_Array = Any
#: a scene text featurised: word ids, number values, number context ids
_Features = tuple[np.ndarray, np.ndarray, np.ndarray]


class EncoderTrainConfig(BaseModel):
    """Hyper-parameters of the contrastive training."""

    seed: int = 0
    dim: int = Field(256, ge=8, description="embedding size")
    hidden: int = Field(128, ge=8)
    epochs: int = Field(20, ge=1)
    batch_size: int = Field(256, ge=8)
    lr: float = 3e-3
    temperature: float = Field(0.1, gt=0)
    decision_weight: float = Field(0.5, ge=0, description="weight of the same-decision (supervised) term")
    jitter: float = Field(0.05, ge=0, description="relative noise on every number of a view")
    drop: float = Field(0.15, ge=0, lt=1, description="probability of dropping an object line in a view")


def tokens(text: str) -> list[str]:
    """Lower-case words and (signed) numbers, object ids removed."""
    return _TOKEN.findall(_ID.sub(r"\1", text.lower()))


def _is_number(tok: str) -> bool:
    return tok[-1].isdigit()


def number_features(values: np.ndarray) -> np.ndarray:
    """Smooth features of numbers at several scales, of their magnitude, and their sign (n x 6)."""
    v = np.asarray(values, dtype=np.float32)[:, None]
    a = np.abs(v)
    return np.concatenate([np.exp(-a / _NUMBER_SCALES), np.log1p(a) / 4.0, np.sign(v)], axis=1)


class Vocab:
    """Words -> ids (0 = unknown)."""

    def __init__(self, words: list[str]) -> None:
        self.words = words
        self.ids = {w: i + 1 for i, w in enumerate(words)}

    def __len__(self) -> int:
        return len(self.words) + 1

    def featurise(self, text: str) -> _Features:
        """(word ids, number values, number context ids): every number's context is the two words before it."""
        words, values, context = [], [], []
        prev = [0, 0]
        for tok in tokens(text):
            if _is_number(tok):
                values.append(float(tok))
                context.append(list(prev))
            else:
                wid = self.ids.get(tok, 0)
                words.append(wid)
                prev = [prev[1], wid]
        return (np.asarray(words or [0], dtype=np.int64), np.asarray(values, dtype=np.float32),
                np.asarray(context, dtype=np.int64).reshape(-1, 2))


def augment(text: str, rng: np.random.Generator, cfg: EncoderTrainConfig) -> str:
    """A view of a scene: object lines shuffled and some dropped, every number jittered."""
    lines = text.split("\n")
    objects = [ln for ln in lines if ln.startswith("- ")]
    rest = [ln for ln in lines if not ln.startswith("- ")]
    if len(objects) > 1:
        keep = [ln for ln in objects if rng.random() >= cfg.drop] or [objects[int(rng.integers(len(objects)))]]
        objects = [keep[i] for i in rng.permutation(len(keep))]
    out = "\n".join(rest[:1] + objects + rest[1:])
    return re.sub(r"\d+(?:\.\d+)?", lambda m: f"{float(m.group()) * float(np.exp(rng.normal(0, cfg.jitter))):.1f}", out)


def pad_batch(feats: list[_Features]) -> dict[str, np.ndarray]:
    """Featurised texts as padded arrays: words B x W with a mask, numbers B x N (values, contexts, mask)."""
    b = len(feats)
    w = max(len(f[0]) for f in feats)
    n = max(max(len(f[1]) for f in feats), 1)
    out: dict[str, np.ndarray] = {
        "words": np.zeros((b, w), dtype=np.int64), "wmask": np.zeros((b, w), dtype=np.float32),
        "values": np.zeros((b, n), dtype=np.float32), "ctx": np.zeros((b, n, 2), dtype=np.int64),
        "nmask": np.zeros((b, n), dtype=np.float32)}
    for i, (words, values, context) in enumerate(feats):
        out["words"][i, :len(words)], out["wmask"][i, :len(words)] = words, 1.0
        out["values"][i, :len(values)], out["ctx"][i, :len(values)], out["nmask"][i, :len(values)] = values, context, 1.0
    out["phi"] = number_features(out["values"].reshape(-1)).reshape(b, n, -1)
    return out


def _pool(p: Mapping[str, _Array], x: Mapping[str, _Array], xp: ModuleType) -> _Array:
    """Pooled token features of a padded batch (B x 3h), for ``xp`` = numpy or torch (same arithmetic)."""
    tanh = np.tanh if xp is np else xp.tanh
    # torch's embedding op has a fast backward; plain indexing's scatter is many times slower on the CPU
    take: Callable[[_Array, _Array], _Array] = (
        (lambda table, idx: table[idx]) if xp is np else (lambda table, idx: xp.nn.functional.embedding(idx, table)))
    w = take(p["word"], x["words"]) * x["wmask"][..., None]
    gate = tanh(x["phi"] @ p["num_w"] + p["num_b"])
    nv = take(p["ctx"], x["ctx"]).mean(2) * gate * x["nmask"][..., None]
    tok = xp.concatenate([w, nv], 1) if xp is np else xp.cat([w, nv], 1)
    mask = xp.concatenate([x["wmask"], x["nmask"]], 1) if xp is np else xp.cat([x["wmask"], x["nmask"]], 1)
    count = mask.sum(1)[:, None]
    mean_w = w.sum(1) / x["wmask"].sum(1)[:, None]
    mean_all = tok.sum(1) / count
    big = (1.0 - mask[..., None]) * 1e4
    mx = (tok - big).max(1) if xp is np else (tok - big).max(1).values
    return xp.concatenate([mean_w, mean_all, mx], 1) if xp is np else xp.cat([mean_w, mean_all, mx], 1)


def pooled_stats(pooled: _Array, xp: ModuleType) -> tuple[_Array, _Array]:
    """The centre and the scale of pooled features over a set of scenes. Most of a scene text is the same in
    every scene (the template's words and constant numbers), so the raw pooled features are one constant vector
    plus small variations: every embedding would start out (and stay) near the same point. Centring removes the
    constant, and one scale for all features (their mean spread) brings the variations to unit size without
    magnifying a feature that barely varies."""
    mean = pooled.mean(0)
    scale = (((pooled - mean) ** 2).mean() + 1e-12) ** 0.5  # + 1e-12: finite where nothing varies
    return mean, scale


def _head(p: Mapping[str, _Array], pooled: _Array, mean: _Array, scale: _Array, xp: ModuleType) -> _Array:
    """Centred and scaled pooled features through the MLP to unit vectors."""
    h = ((pooled - mean) / scale) @ p["l1_w"] + p["l1_b"]
    h = np.maximum(h, 0.0) if xp is np else xp.relu(h)
    out = h @ p["l2_w"] + p["l2_b"]
    if xp is np:
        return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-12)
    return xp.nn.functional.normalize(out, dim=-1)


def _forward(p: Mapping[str, _Array], x: Mapping[str, _Array], xp: ModuleType) -> _Array:
    """The trained encoder on a padded batch (centred and scaled with the bank's statistics)."""
    return _head(p, _pool(p, x, xp), p["norm_mean"], p["norm_scale"], xp)


class LearnedSceneEncoder:
    """The trained encoder as a memory-bank text encoder (the ``learned`` embeddings backend)."""

    def __init__(self, path: str | Path) -> None:
        path = Path(path)
        if not all((path / f).is_file() for f in FILES):
            raise FileNotFoundError(f"{path} is not a learned scene encoder (needs {' and '.join(FILES)}; "
                                    "make one with `leapad train-encoder`)")
        meta = json.loads((path / "encoder.json").read_text())
        if meta.get("format") != FORMAT:
            raise ValueError(f"{path} was trained with an older tokenisation (format {meta.get('format', 1)}, this "
                             f"version reads {FORMAT}): train it again with `leapad train-encoder`")
        with np.load(path / "encoder.npz") as z:
            self.p = {k: z[k].astype(np.float32) for k in z.files}
        self.vocab = Vocab(meta["vocabulary"])
        self.meta = meta
        self.dim = int(meta["dim"])
        self.name = meta["name"]

    def encode(self, texts: list[str]) -> np.ndarray:
        """Unit vectors of ``texts``."""
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        parts = [_forward(self.p, pad_batch([self.vocab.featurise(t) for t in texts[i:i + 512]]), np)
                 for i in range(0, len(texts), 512)]
        return np.concatenate(parts).astype(np.float32)

    def close(self) -> None:
        """Nothing to release: the weights were read into arrays and the files closed."""


def _torch_batch(feats: list[_Features]) -> dict[str, torch.Tensor]:
    import torch

    return {k: torch.from_numpy(v) for k, v in pad_batch(feats).items()}


def _torch_encode(params: Mapping[str, torch.Tensor], feats: list[_Features]) -> _Array:
    import torch

    return _forward(params, _torch_batch(feats), torch)


def train_encoder(texts: list[str], decisions: list[str], out: Path, cfg: EncoderTrainConfig = EncoderTrainConfig(),
                  progress: Callable[[int, int, float], object] | None = None) -> dict[str, Any]:
    """Train on ``texts`` (with the Analytic Process's ``decisions``) and write the encoder folder ``out``."""
    import torch

    if len(texts) < 8:
        raise ValueError(f"{len(texts)} texts are too few to train a scene encoder (at least 8)")
    t0 = time.perf_counter()
    seed_everything(cfg.seed, threads=1)  # bit-reproducible, and small ops gain nothing from more threads
    rng = np.random.default_rng(cfg.seed)
    counts: dict[str, int] = {}
    for t in texts:
        for tok in tokens(t):
            if not _is_number(tok):
                counts[tok] = counts.get(tok, 0) + 1
    vocab = Vocab(sorted(w for w, c in counts.items() if c >= 2))
    h, d = cfg.hidden, cfg.dim
    params = {
        "word": torch.randn(len(vocab), h) * 0.1, "ctx": torch.randn(len(vocab), h) * 0.1,
        "num_w": torch.randn(number_features(np.zeros(1)).shape[1], h) * 0.5, "num_b": torch.zeros(h),
        "l1_w": torch.randn(3 * h, 2 * h) / (3 * h) ** 0.5, "l1_b": torch.zeros(2 * h),
        "l2_w": torch.randn(2 * h, d) / (2 * h) ** 0.5, "l2_b": torch.zeros(d),
    }
    for p in params.values():
        p.requires_grad_(True)
    opt = torch.optim.Adam(params.values(), lr=cfg.lr)
    labels = {a: i for i, a in enumerate(sorted(set(decisions)))}
    y_all = np.asarray([labels[a] for a in decisions])

    def layout(_: int) -> Epoch[np.ndarray]:
        order = rng.permutation(len(texts))
        # a lone scene has no other scene to be told apart from
        return Epoch([rows for rows in (order[s:s + cfg.batch_size] for s in range(0, len(order), cfg.batch_size))
                      if len(rows) >= 2], len(texts))

    def batch_loss(rows: np.ndarray) -> tuple[torch.Tensor, int]:
        za, zb = (_pool(params, _torch_batch([vocab.featurise(augment(texts[i], rng, cfg)) for i in rows]), torch)
                  for _ in range(2))
        # standardised with the batch's statistics while training, the whole bank's once trained
        mean, scale = pooled_stats(torch.cat([za, zb]), torch)
        a, b = _head(params, za, mean, scale, torch), _head(params, zb, mean, scale, torch)
        logits = a @ b.T / cfg.temperature
        target = torch.arange(len(rows))
        loss = (torch.nn.functional.cross_entropy(logits, target)
                + torch.nn.functional.cross_entropy(logits.T, target)) / 2
        if cfg.decision_weight:
            y = torch.from_numpy(y_all[rows])
            same = (y[:, None] == y[None, :]).float()
            log_p = torch.log_softmax(logits, dim=1)
            loss = loss + cfg.decision_weight * -(same * log_p).sum(1).div(same.sum(1)).mean()
        return loss, len(rows)

    history = fit(opt, layout, batch_loss, FitPlan(epochs=cfg.epochs),
                  on_epoch=(lambda p: progress(p.epoch, p.epochs, p.loss)) if progress else None).epoch_losses
    with torch.no_grad():
        pooled = torch.cat([_pool(params, _torch_batch([vocab.featurise(t) for t in texts[i:i + 512]]), torch)
                            for i in range(0, len(texts), 512)])
        params["norm_mean"], params["norm_scale"] = pooled_stats(pooled, torch)
    weights = {k: v.detach().numpy().astype(np.float32) for k, v in params.items()}
    digest = hashlib.sha256(b"".join(weights[k].tobytes() for k in sorted(weights))).hexdigest()[:10]
    meta = {"kind": "leapad-scene-encoder", "format": FORMAT, "name": f"learned-scene-{digest}-{d}", "dim": d,
            "vocabulary": vocab.words, "config": cfg.model_dump(), "loss": history, "samples": len(texts),
            "seconds": round(time.perf_counter() - t0, 1)}
    out.mkdir(parents=True, exist_ok=True)
    np.savez(out / "encoder.npz", **weights)
    (out / "encoder.json").write_text(json.dumps(meta, indent=2) + "\n")
    return meta
