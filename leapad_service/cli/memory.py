"""``leapad memory ...``, ``leapad db ...`` and ``leapad accumulate``: the memory bank from the command line."""

from __future__ import annotations

import json
import uuid
from pathlib import Path
from typing import Annotated

import typer

from leapad_service.chat_format.records import ImportFormatError, read_jsonl, write_jsonl
from leapad_service.config import Settings, get_settings, with_overrides
from leapad_service.evaluation.cases import CaseSelectionError, select_cases
from leapad_service.evaluation.results import summary_markdown
from leapad_service.memory.bank import EncoderMismatchError, MemoryBank, SampleFilter, SampleNotFoundError
from leapad_service.memory.db import BankDatabase, BankFileError
from leapad_service.memory.encoders import make_encoder
from leapad_service.memory.filters import FilterError

memory_app = typer.Typer(help="Inspect and curate the memory bank.", no_args_is_help=True)
db_app = typer.Typer(help="Database schema (alembic migrations).", no_args_is_help=True)

#: where a command without --memory finds the bank
MEMORY_HELP = ("memory bank database URL (default: LEAPAD_MEMORY__URL, else sqlite:///memory/leapad.db: "
               "memory/leapad.db in the working directory)")
MemoryUrl = Annotated[str | None, typer.Option("--memory", help=MEMORY_HELP)]


def _settings(memory: str | None) -> Settings:
    return with_overrides(get_settings(), memory=memory)


def open_bank(memory: str | None) -> MemoryBank:
    """The bank at ``memory`` (or the configured one), migrated to the current schema."""
    try:
        return MemoryBank(_settings(memory).memory)
    except (EncoderMismatchError, BankFileError) as exc:
        raise typer.BadParameter(str(exc)) from exc


def _filter(town: str | None, source: str | None, decision: str | None, withdrawn: str | None,
            text: str | None) -> SampleFilter:
    try:
        return SampleFilter.from_query({"town": town, "source": source, "decision": decision,
                                        "withdrawn": withdrawn, "text": text})
    except FilterError as exc:
        raise typer.BadParameter(str(exc)) from exc


Town = Annotated[str | None, typer.Option(help="only this town")]
Source = Annotated[str | None, typer.Option(help="only this source: analytic, reflection, import, relabel")]
Decision = Annotated[str | None, typer.Option(help="only this decision: AC, DC, IDLE, STOP")]
Withdrawn = Annotated[str, typer.Option(help="withdrawn samples: exclude, include or only")]


@db_app.command("upgrade")
def db_upgrade(memory: MemoryUrl = None) -> None:
    """Create or migrate the memory bank's database to the newest schema."""
    from leapad_service.memory.migrate import current_revision

    try:
        db = BankDatabase(_settings(memory).memory.url)
    except BankFileError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(f"database at revision {current_revision(db.engine)}")


@db_app.command("check")
def db_check(memory: MemoryUrl = None) -> None:
    """Check the bank's database (file, SQLite integrity, schema revision) and its search index; exit 1 if bad."""
    from leapad_service.memory.migrate import current_revision, head_revision

    url = _settings(memory).memory.url
    try:
        db = BankDatabase(url, upgrade=False)
    except BankFileError as exc:
        typer.echo(f"BAD: {exc}", err=True)
        raise typer.Exit(code=1) from exc
    revision, head = current_revision(db.engine), head_revision()
    typer.echo(f"database {url}: integrity ok, schema revision {revision} (newest {head})")
    if revision != head:
        typer.echo("schema is not current: `leapad db upgrade` (or opening the bank) migrates it")
        return
    bank = MemoryBank(_settings(memory).memory)
    active, indexed = bank.active_ids(), bank.cache.ids()
    typer.echo(f"index: {bank.index_status}; {len(indexed)} vectors for {len(active)} active samples")
    if active != indexed:
        typer.echo(f"BAD: index and database differ ({len(active - indexed)} missing, {len(indexed - active)} extra)",
                   err=True)
        raise typer.Exit(code=1)


@memory_app.command("stats")
def stats_cmd(memory: MemoryUrl = None) -> None:
    """Counts per town, decision and source, the encoder and the index state (JSON)."""
    bank = open_bank(memory)
    typer.echo(json.dumps(bank.stats(), indent=2))


@memory_app.command("search")
def search_cmd(
    query: Annotated[str, typer.Argument(help="a compressed caption or scene text")],
    k: Annotated[int, typer.Option(min=1, help="how many")] = 3,
    town: Town = None, source: Source = None, decision: Decision = None, withdrawn: Withdrawn = "exclude",
    memory: MemoryUrl = None,
) -> None:
    """Top-k samples by cosine similarity of the caption embeddings."""
    bank = open_bank(memory)
    for hit in bank.search(query, k, _filter(town, source, decision, withdrawn, None)):
        s = hit.sample
        typer.echo(f"{hit.score:.4f}  #{s.id} [{s.town}] {s.decision.value:4s} {s.caption}")


@memory_app.command("show")
def show_cmd(sample_id: int, memory: MemoryUrl = None) -> None:
    """One sample in full (JSON)."""
    try:
        sample = open_bank(memory).get(sample_id)
    except SampleNotFoundError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(sample.model_dump_json(indent=2))


@memory_app.command("withdraw")
def withdraw_cmd(ids: list[int], memory: MemoryUrl = None) -> None:
    """Withdraw samples: kept, but never retrieved or exported for training."""
    bank = open_bank(memory)
    n = bank.withdraw(ids)
    bank.close()
    typer.echo(f"withdrew {n} of {len(ids)}")


@memory_app.command("restore")
def restore_cmd(ids: list[int], memory: MemoryUrl = None) -> None:
    """Undo withdrawals."""
    bank = open_bank(memory)
    n = bank.restore(ids)
    bank.close()
    typer.echo(f"restored {n} of {len(ids)}")


@memory_app.command("export")
def export_cmd(
    out: Annotated[Path, typer.Argument(help="JSONL file to write")],
    town: Town = None, source: Source = None, decision: Decision = None, withdrawn: Withdrawn = "exclude",
    text: Annotated[str | None, typer.Option(help="only samples whose scene, caption or reasoning contain it")] = None,
    memory: MemoryUrl = None,
) -> None:
    """Export samples as chat-format JSONL (system/user/assistant), ready for SFT."""
    bank = open_bank(memory)
    n = write_jsonl(bank.iter_samples(_filter(town, source, decision, withdrawn, text)), out)
    typer.echo(f"exported {n} samples to {out}")


@memory_app.command("import")
def import_cmd(
    path: Annotated[Path, typer.Argument(help="chat-format JSONL file", exists=True, dir_okay=False)],
    memory: MemoryUrl = None,
) -> None:
    """Import chat-format JSONL. The whole file is checked first: a bad line imports nothing."""
    try:
        samples = list(read_jsonl(path))
    except ImportFormatError as exc:
        raise typer.BadParameter(f"nothing imported: {exc}") from exc
    bank = open_bank(memory)
    _, added = bank.add_counted(samples)
    bank.close()
    typer.echo(f"read {len(samples)} samples, added {added} (the rest were already in the bank)")


@memory_app.command("reembed")
def reembed_cmd(memory: MemoryUrl = None) -> None:
    """Recompute every embedding with the configured encoder (LEAPAD_MEMORY__EMBEDDINGS__...)."""
    settings = _settings(memory)
    bank = MemoryBank(settings.memory, upgrade=True)
    encoder = make_encoder(settings.memory.embeddings)
    n = bank.reembed(encoder)
    bank.close()
    typer.echo(f"re-embedded {n} samples with {encoder.name} (dim {encoder.dim})")


def accumulate_cmd(
    cases: Annotated[list[str], typer.Argument(help="case files, globs or directories to drive")],
    memory: MemoryUrl = None,
    out: Annotated[Path, typer.Option(help="results directory of the driving run")] = Path("runs/accumulate"),
    workers: Annotated[int | None, typer.Option(min=1, help="parallel SUMO worker processes")] = None,
    run_id: Annotated[str | None, typer.Option(help="id stored with every sample (default: new)")] = None,
    resume: Annotated[bool, typer.Option(help="skip cases already driven in OUT")] = False,
    seed: Annotated[int | None, typer.Option(help="SUMO seed")] = None,
    executor: Annotated[str, typer.Option(help="local worker processes, or ray")] = "local",
    address: Annotated[str | None, typer.Option(help="ray: the cluster address (default: a local Ray)")] = None,
) -> None:
    """The Analytic Process drives the cases and stores its (scene, reasoning, decision) samples."""
    if executor not in ("local", "ray"):
        raise typer.BadParameter("executor must be local or ray")
    from leapad_service.evaluation.accumulate import accumulate

    settings = _settings(memory)
    try:
        selected = select_cases(cases)
    except CaseSelectionError as exc:
        raise typer.BadParameter(str(exc)) from exc
    bank = open_bank(memory)
    run = run_id or uuid.uuid4().hex[:12]
    try:
        summary, added = accumulate(selected.cases, bank, settings, out, run_id=run,
                                    workers=workers or settings.workers, resume=resume, seed=seed,
                                    executor=executor, address=address, roots=selected.roots)
    except CaseSelectionError as exc:
        raise typer.BadParameter(str(exc)) from exc
    bank.close()
    typer.echo(summary_markdown(summary))
    typer.echo(f"run {run}: added {added} samples; bank now {json.dumps(bank.stats()['by_town'])}")
    if summary.failed:
        raise typer.Exit(code=1)


def relabel_cmd(
    runs: Annotated[list[Path], typer.Argument(help="results folders of System I runs (`leapad eval --out`)")],
    memory: MemoryUrl = None,
    run_id: Annotated[str | None, typer.Option(help="id stored with every sample (default: new)")] = None,
) -> None:
    """The Analytic Process decides again on every scene a System I run met, and the bank stores its
    (scene, reasoning, decision) samples (DAgger): experience of the states the student reaches by its own
    errors, which the teacher's drives never visit. Train on the bank afterwards (`leapad train`)."""
    from leapad_service.decision.analytic.agent import AnalyticAgent
    from leapad_service.evaluation.relabel import RelabelError, relabel_run
    from leapad_service.evaluation.results import ResultsFileError

    settings = _settings(memory)
    bank = open_bank(memory)
    teacher = AnalyticAgent(settings)
    run = run_id or uuid.uuid4().hex[:12]
    try:
        for run_dir in runs:
            try:
                s = relabel_run(run_dir, bank, teacher, run_id=run)
            except (RelabelError, ResultsFileError) as exc:
                raise typer.BadParameter(str(exc)) from exc
            typer.echo(f"{run_dir}: {s.cases} cases, {s.frames} frames, the driver decided as the teacher in "
                       f"{s.agreement:.1%}; {s.samples} samples, {s.added} new")
    finally:
        teacher.close()
        bank.close()
    typer.echo(f"run {run}: bank now {json.dumps(bank.stats()['by_source'])}")
