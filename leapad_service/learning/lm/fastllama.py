"""A lean forward pass for Llama-family decoders (Llama, Qwen2, Mistral) for System I's 2 Hz decisions on
the CPU.

A decision is a batch of one and a few dozen new tokens: the framework's per-module dispatch then costs more
than the arithmetic. The trained weights are read from the Hugging Face model and the same computation
(RMSNorm, rotary positions, grouped-query attention with a KV cache, SwiGLU) is written out with plain
tensor ops; the tests check the logits match the Hugging Face model's. The cache is preallocated with room
that grows, so keeping the longest prompt prefix shared with the previous decision is setting a length.
"""

from __future__ import annotations

from typing import Any

import torch
import torch.nn.functional as F

SUPPORTED = {"llama", "qwen2", "mistral"}


def supports(model: Any) -> bool:
    """True for a model this forward reproduces (plain rotary positions, no sliding window in reach)."""
    cfg = model.config
    scaling = getattr(cfg, "rope_scaling", None) or {}
    rope_type = (getattr(cfg, "rope_parameters", None) or {}).get("rope_type", scaling.get("rope_type", "default"))
    window = getattr(cfg, "sliding_window", None)
    uses_window = bool(getattr(cfg, "use_sliding_window", window is not None)) and window is not None \
        and window < cfg.max_position_embeddings
    return getattr(cfg, "model_type", "") in SUPPORTED and rope_type == "default" and not uses_window \
        and getattr(cfg, "hidden_act", "silu") == "silu"


def _theta(cfg: Any) -> float:
    params = getattr(cfg, "rope_parameters", None) or {}
    return float(params.get("rope_theta", getattr(cfg, "rope_theta", 10000.0)))


class KVCache:
    """Keys and values of every layer in buffers with room to spare, so a decoding step writes one position in
    place instead of concatenating; keeping a prefix is setting :attr:`length`. The room doubles when a
    prompt needs more (sizing it for a large model's whole context up front would take gigabytes)."""

    def __init__(self, layers: int, n_kv: int, head_dim: int, dtype: torch.dtype, room: int = 1024) -> None:
        self.k = torch.zeros(layers, n_kv, room, head_dim, dtype=dtype)
        self.v = torch.zeros_like(self.k)
        self.length = 0

    def reserve(self, positions: int) -> None:
        """Make room for ``positions`` positions, keeping what is cached."""
        room = self.k.shape[2]
        if positions <= room:
            return
        room = max(positions, 2 * room)
        for name in ("k", "v"):
            old = getattr(self, name)
            grown = old.new_zeros(old.shape[0], old.shape[1], room, old.shape[3])
            grown[:, :, :self.length] = old[:, :, :self.length]
            setattr(self, name, grown)

    def crop(self, n: int) -> KVCache:
        """Keep the first ``n`` positions (the buffers are reused)."""
        self.length = min(n, self.length)
        return self


class FastLlama:
    """Inference-only copy of a Llama-family causal LM's weights, with the forward pass written out."""

    def __init__(self, model: Any) -> None:
        cfg = model.config
        base = model.model
        self.n_heads = cfg.num_attention_heads
        self.n_kv = getattr(cfg, "num_key_value_heads", None) or self.n_heads
        self.head_dim = getattr(cfg, "head_dim", None) or cfg.hidden_size // self.n_heads
        self.eps = cfg.rms_norm_eps
        self.positions = cfg.max_position_embeddings
        self.embed = base.embed_tokens.weight.detach()
        self.norm = base.norm.weight.detach()
        self.lm_head = model.lm_head.weight.detach()
        self.dtype = self.embed.dtype
        self.hidden = self.embed.shape[1]
        q_size, kv_size = self.n_heads * self.head_dim, self.n_kv * self.head_dim
        self.split = (q_size, kv_size, kv_size)  # the fused projection's parts (its bias is built from them)
        self.layers = []
        # one matrix product each for q, k, v and for gate, up: a step's cost is the number of calls
        for layer in base.layers:
            att, mlp = layer.self_attn, layer.mlp
            biases = [_bias(att.q_proj), _bias(att.k_proj), _bias(att.v_proj)]
            qkv_bias = None if all(b is None for b in biases) else torch.cat([
                b if b is not None else torch.zeros(n, dtype=self.dtype) for b, n in zip(biases, self.split)])
            self.layers.append((
                layer.input_layernorm.weight.detach(), layer.post_attention_layernorm.weight.detach(),
                torch.cat([att.q_proj.weight, att.k_proj.weight, att.v_proj.weight]).detach(), qkv_bias,
                att.o_proj.weight.detach(), _bias(att.o_proj),
                torch.cat([mlp.gate_proj.weight, mlp.up_proj.weight]).detach(), mlp.down_proj.weight.detach(),
            ))
        self.inv_freq = 1.0 / (_theta(cfg) ** (torch.arange(0, self.head_dim, 2, dtype=torch.float32) / self.head_dim))
        self.cos = self.sin = torch.empty(0, self.head_dim, dtype=self.dtype)
        self._rotary(min(1024, self.positions))

    def _rotary(self, positions: int) -> None:
        """Make the rotary tables cover ``positions`` (they grow like the cache: a config's context length
        alone never decides what is allocated)."""
        if positions <= self.cos.shape[0]:
            return
        positions = min(self.positions, max(positions, 2 * self.cos.shape[0]))
        freqs = torch.outer(torch.arange(positions, dtype=torch.float32), self.inv_freq)
        emb = torch.cat((freqs, freqs), dim=-1)
        self.cos, self.sin = emb.cos().to(self.dtype), emb.sin().to(self.dtype)

    def new_cache(self) -> KVCache:
        """An empty cache."""
        return KVCache(len(self.layers), self.n_kv, self.head_dim, self.dtype, room=min(1024, self.positions))

    def _rms(self, x: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
        if self.dtype == torch.float32:
            return F.rms_norm(x, (self.hidden,), w, self.eps)
        # half precision: normalise in float32 and scale after rounding back, as the Hugging Face model does
        return F.rms_norm(x.float(), (self.hidden,), eps=self.eps).to(self.dtype) * w

    def _rope(self, x: torch.Tensor, cos: torch.Tensor, sin: torch.Tensor) -> torch.Tensor:
        half = x.shape[-1] // 2
        rotated = torch.cat((-x[..., half:], x[..., :half]), dim=-1)
        return torch.addcmul(x * cos, rotated, sin)

    def forward(self, ids: list[int], cache: KVCache | None, every: bool = False) -> tuple[torch.Tensor, KVCache]:
        """Logits of the last position after feeding ``ids`` on top of ``cache`` (grown in place, a new one
        when None), or of every fed position (one row each) with ``every``; returns the cache."""
        cache = cache if cache is not None else self.new_cache()
        past, t = cache.length, len(ids)
        end = past + t
        if end > self.positions:
            raise ValueError(f"{end} positions exceed the model's context of {self.positions}")
        cache.reserve(end)
        self._rotary(end)
        x = self.embed[torch.tensor(ids)]
        cos, sin = self.cos[past:end], self.sin[past:end]
        mask = torch.ones(t, end, dtype=torch.bool).tril(diagonal=past) if t > 1 else None
        rep = self.n_heads // self.n_kv
        for i, (in_norm, post_norm, qkv_w, qkv_b, o_w, o_b, gate_up, down) in enumerate(self.layers):
            qkv = F.linear(self._rms(x, in_norm), qkv_w, qkv_b).view(t, self.n_heads + 2 * self.n_kv, self.head_dim)
            # one rotation for the query and key heads together
            qk = self._rope(qkv[:, :self.n_heads + self.n_kv].transpose(0, 1), cos, sin)
            q = qk[:self.n_heads]
            cache.k[i, :, past:end] = qk[self.n_heads:]
            cache.v[i, :, past:end] = qkv[:, self.n_heads + self.n_kv:].transpose(0, 1)
            k, v = cache.k[i, :, :end], cache.v[i, :, :end]
            if rep > 1:
                k, v = k.repeat_interleave(rep, dim=0), v.repeat_interleave(rep, dim=0)
            a = F.scaled_dot_product_attention(q.unsqueeze(0), k.unsqueeze(0), v.unsqueeze(0), attn_mask=mask)[0]
            x = x + F.linear(a.transpose(0, 1).reshape(t, -1), o_w, o_b)
            gate, up = F.linear(self._rms(x, post_norm), gate_up).chunk(2, dim=-1)
            x = x + F.linear(F.silu(gate) * up, down)
        cache.length = end
        if every:
            return F.linear(self._rms(x, self.norm), self.lm_head), cache
        return F.linear(self._rms(x[-1:], self.norm), self.lm_head)[0], cache


def _bias(linear: Any) -> torch.Tensor | None:
    return None if linear.bias is None else linear.bias.detach()
