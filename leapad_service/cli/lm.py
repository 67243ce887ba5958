"""``leapad lm-init``, ``leapad train-lm`` and ``leapad train-encoder``: the language-model System I and the
learned scene encoder for retrieval."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

Memory = Annotated[str | None, typer.Option(help="memory bank URL (default: settings)")]


def lm_init_cmd(
    memory: Memory = None,
    out: Annotated[Path, typer.Option(help="folder for the new model")] = Path("runs/lm-base"),
    hidden: Annotated[int, typer.Option(min=16)] = 128,
    layers: Annotated[int, typer.Option(min=1)] = 2,
    heads: Annotated[int, typer.Option(min=1)] = 4,
    vocab_size: Annotated[int, typer.Option(min=300)] = 2048,
    context: Annotated[int, typer.Option(min=128, help="position limit (the prompt budget)")] = 2048,
    digits: Annotated[str, typer.Option(help="merged (frequent numbers are one token) | single (a token per "
                                             "digit)")] = "merged",
    seed: Annotated[int, typer.Option()] = 0,
) -> None:
    """Build a small language model from scratch: a tokenizer trained on the bank's text and a randomly
    initialised decoder-only transformer (a Hugging Face Llama), ready for `leapad train-lm --base`."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.learning.lm.scratch import ScratchConfig, build_scratch_model

    try:
        cfg = ScratchConfig(hidden=hidden, layers=layers, heads=heads, intermediate=3 * hidden,
                            vocab_size=vocab_size, context=context, digits=digits, seed=seed)
        info = build_scratch_model(open_bank(memory), out, cfg)
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(f"{out}: tokenizer of {info['vocabulary']} tokens, {info['parameters']} parameters "
               f"(train it: leapad train-lm --base {out})")


def train_lm_cmd(
    base: Annotated[Path, typer.Option(help="local Hugging Face causal-LM folder (model + tokenizer)", exists=True,
                                       file_okay=False)],
    memory: Memory = None,
    out: Annotated[Path, typer.Option(help="folder for the fine-tuned model")] = Path("runs/heuristic-lm"),
    epochs: Annotated[int, typer.Option(min=1)] = 1,
    lr: Annotated[float, typer.Option()] = 2e-4,
    batch_size: Annotated[int, typer.Option(min=1)] = 8,
    grad_accum: Annotated[int, typer.Option(min=1, help="batches per optimizer step")] = 1,
    shots: Annotated[int, typer.Option(min=0, help="most memories per training prompt")] = 3,
    lora: Annotated[str, typer.Option(help="auto (LoRA on a GPU) | on | off")] = "auto",
    device: Annotated[str, typer.Option(help="auto | cpu | cuda | cuda:N")] = "auto",
    threads: Annotated[int, typer.Option(min=1, help="CPU threads (1 is bit-reproducible)")] = 1,
    max_samples: Annotated[int | None, typer.Option(min=10)] = None,
    time_limit: Annotated[float | None, typer.Option(help="stop training after this many seconds")] = None,
    context: Annotated[int | None, typer.Option(min=64, help="prompt + reply tokens of a training example "
                                                             "(default: the model's context)")] = None,
    exclude_town: Annotated[str | None, typer.Option(help="train without this town's samples")] = None,
    seed: Annotated[int, typer.Option()] = 0,
) -> None:
    """Fine-tune a causal LM as System I on the bank: prompts built like inference (0..k shots from other
    cases, fitted to the context), the compact reply as target, loss on it only; LoRA+bf16 on a GPU."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.learning.lm.sft import LMTrainConfig, train_lm

    if lora not in ("auto", "on", "off"):
        raise typer.BadParameter("--lora is auto, on or off")
    cfg = LMTrainConfig(epochs=epochs, lr=lr, batch_size=batch_size, grad_accum=grad_accum, shots=shots, lora=lora,
                        device=device, threads=threads, max_samples=max_samples, time_limit_s=time_limit,
                        context=context, exclude_town=exclude_town, seed=seed)
    try:
        meta = train_lm(open_bank(memory), base, out, cfg,
                        progress=lambda e, s, n, loss: typer.echo(f"epoch {e} step {s}/{n} loss {loss:.3f}")
                        if s % 20 == 0 or s == n else None)
    except (ValueError, OSError) as exc:
        raise typer.BadParameter(str(exc)) from exc
    t = meta["training"]
    typer.echo(f"{out}: {t['steps']} steps on {t['device']} ({'LoRA' if t['lora'] else 'full'}), "
               f"{t['seconds']} s, loss {t['first_loss']:.3f} -> {t['last_loss']:.3f}, reply budget "
               f"{meta['max_new_tokens']} tokens; validation {meta.get('validation')}")


def train_encoder_cmd(
    memory: Memory = None,
    out: Annotated[Path, typer.Option(help="folder for the encoder")] = Path("runs/encoder"),
    epochs: Annotated[int, typer.Option(min=1)] = 20,
    seed: Annotated[int, typer.Option()] = 0,
    exclude_town: Annotated[str | None, typer.Option(help="train without this town's samples")] = None,
) -> None:
    """Train the learned scene encoder (contrastive, seeded) on the bank's scene texts and decisions. Switch a
    bank to it with LEAPAD_MEMORY__EMBEDDINGS__BACKEND=learned LEAPAD_MEMORY__EMBEDDINGS__PATH=OUT
    `leapad memory reembed`."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.memory.bank import SampleFilter
    from leapad_service.memory.scene_encoder import EncoderTrainConfig, train_encoder

    samples = list(open_bank(memory).iter_samples(SampleFilter(exclude_town=exclude_town)))
    try:
        meta = train_encoder([s.scene_text for s in samples], [s.decision.value for s in samples], out,
                             EncoderTrainConfig(epochs=epochs, seed=seed),
                             progress=lambda e, n, loss: typer.echo(f"epoch {e}/{n} loss {loss:.4f}"))
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(f"{out}: encoder {meta['name']} on {meta['samples']} scenes in {meta['seconds']} s")


def lm_diagnose_cmd(
    runs: Annotated[list[Path], typer.Argument(help="results folders of `heuristic-lm` runs (`leapad eval --out`)")],
    model: Annotated[Path | None, typer.Option(help="the model folder, to show how its tokenizer splits numbers",
                                               exists=True, file_okay=False)] = None,
    memory: Memory = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="write the counts to this JSON file")] = None,
) -> None:
    """What the language-model System I got wrong: the Analytic Process decides again on every scene of the
    runs, and each decision unlike the teacher's is put down to the first line of the LM's compact reply that
    differs from the teacher's (key object, rule, numbers), or to a decision its own reasoning does not give;
    fallbacks are counted apart. With --memory, whether the bank holds the situations it met."""
    import json

    from leapad_service.cli.memory import _settings, open_bank
    from leapad_service.decision.analytic.rules import RuleReasoner
    from leapad_service.evaluation.lm_diagnosis import (
        Diagnosis,
        DiagnosisError,
        coverage,
        diagnose_run,
        number_tokens,
        table,
    )
    from leapad_service.evaluation.results import ResultsFileError

    settings = _settings(memory)
    teacher = RuleReasoner(settings.analytic.rules, settings.v_max, settings.scoring.stop_sign_zone_m)
    diagnosis = Diagnosis()
    for run_dir in runs:
        try:
            diagnose_run(run_dir, teacher, diagnosis)
        except (DiagnosisError, ResultsFileError) as exc:
            raise typer.BadParameter(str(exc)) from exc
    report: dict[str, object] = {"runs": [str(r) for r in runs], **diagnosis.summary()}
    typer.echo(table(diagnosis))
    rates = report["line_wrong_rate"]
    typer.echo(f"\nreply lines unlike the teacher's, over all {diagnosis.diagnosed} decisions: {rates}")
    typer.echo(f"teacher -> LM on the disagreements: {report['confusion']}")
    if memory is not None:
        bank = open_bank(memory)
        try:
            held = {(s.caption, s.decision.value) for s in bank.iter_samples()}
        finally:
            bank.close()
        report["coverage"] = coverage(diagnosis, held)
        typer.echo(f"situations (caption, teacher decision) the bank holds: {report['coverage']}")
    if model is not None:
        from transformers import AutoTokenizer

        tok = AutoTokenizer.from_pretrained(str(model), local_files_only=True)
        report["number_tokens"] = number_tokens(diagnosis.references, tok.tokenize)
        typer.echo(f"numbers and the tokenizer: {report['number_tokens']}")
    if json_out is not None:
        json_out.parent.mkdir(parents=True, exist_ok=True)
        json_out.write_text(json.dumps(report, indent=2) + "\n")
