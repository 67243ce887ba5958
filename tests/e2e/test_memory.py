"""The memory bank on real SQLite, FAISS and the offline WordLlama encoder."""

import json
import multiprocessing
import subprocess
import sys
import time

import numpy as np
import pytest
from bank_samples import CAPTIONS
from sqlalchemy import create_engine, inspect

from leapad_service.chat_format.records import ImportFormatError, read_jsonl, to_chat_record, write_jsonl
from leapad_service.config import MemorySettings
from leapad_service.memory.bank import EncoderMismatchError, MemoryBank, SampleFilter, SampleNotFoundError
from leapad_service.memory.encoders import WordLlamaEncoder, normalise
from leapad_service.memory.index import VectorIndex
from leapad_service.memory.migrate import current_revision, head_revision, upgrade_database
from leapad_service.schemas import MemorySampleIn, MetaAction, SampleSource


@pytest.fixture(scope="module")
def encoder():
    return WordLlamaEncoder()


def sample(i, caption, decision, town, **kw):
    return MemorySampleIn(scene_text=f"Critical objects:\n- {caption}", caption=caption, reasoning=f"because {i}",
                          decision=decision, town=town, case=f"case{i}", run_id="r1", sim_time=float(i), **kw)


def make_bank(tmp_path, encoder, name="bank", **cfg):
    return MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / name}.db", **cfg), encoder)


@pytest.fixture
def bank(tmp_path, encoder):
    b = make_bank(tmp_path, encoder)
    b.add([sample(i, *c) for i, c in enumerate(CAPTIONS)])
    yield b
    b.close()


def test_round_trip_through_sqlite_and_faiss(bank):
    for caption, decision, town in CAPTIONS:
        top = bank.search(caption, k=1)[0]
        assert top.sample.caption == caption and top.score == pytest.approx(1.0, abs=1e-5)
        assert top.sample.decision.value == decision and top.sample.town == town
    hits = bank.search("car, ego lane, 5-10m", k=3)
    assert len(hits) == 3 and hits[0].sample.caption == "car, ego lane, 10-20m"
    assert hits[0].score >= hits[1].score >= hits[2].score
    s = bank.get(hits[0].sample.id)
    assert s.reasoning.startswith("because") and s.encoder == "wordllama-l2_supercat-256" and s.dim == 256


def test_filters_by_town_and_source(bank):
    assert {h.sample.town for h in bank.search("car", k=8, filt=SampleFilter(town="town_b"))} == {"town_b"}
    assert bank.search("car", k=3, filt=SampleFilter(source=SampleSource.REFLECTION)) == []
    items, total = bank.list(SampleFilter(decision="STOP"), limit=2)
    assert total == 3 and len(items) == 2


def test_deletion_keeps_ids_right(bank):
    ids = {h.sample.caption: h.sample.id for h in bank.search("x", k=len(CAPTIONS))}
    gone = [ids["car, ego lane, 10-20m"], ids["pedestrian, crossing, 5-10m"]]
    assert bank.delete(gone) == 2
    for caption, *_ in CAPTIONS:
        hits = bank.search(caption, k=len(CAPTIONS))
        assert not {h.sample.id for h in hits} & set(gone)
        if ids[caption] not in gone:
            assert hits[0].sample.id == ids[caption] and hits[0].sample.caption == caption
    with pytest.raises(SampleNotFoundError):
        bank.get(gone[0])


def test_withdraw_and_restore_change_retrieval(bank):
    target = bank.search("stop sign, ego lane, 0-5m", k=1)[0].sample.id
    assert bank.withdraw([target]) == 1 and bank.withdraw([target]) == 0
    assert target not in {h.sample.id for h in bank.search("stop sign, ego lane, 0-5m", k=8)}
    only = bank.search("stop sign, ego lane, 0-5m", k=3, filt=SampleFilter(withdrawn_only=True))
    assert [h.sample.id for h in only] == [target]
    assert bank.restore([target]) == 1
    assert bank.search("stop sign, ego lane, 0-5m", k=1)[0].sample.id == target
    assert bank.stats()["withdrawn"] == 0


def test_dedup_key_makes_adds_idempotent(tmp_path, encoder):
    b = make_bank(tmp_path, encoder)
    first = b.add([sample(1, "car, ego lane, 10-20m", "DC", "t", dedup_key="k1"),
                   sample(1, "car, ego lane, 10-20m", "DC", "t", dedup_key="k1")])
    again = b.add([sample(1, "car, ego lane, 10-20m", "DC", "t", dedup_key="k1")])
    assert first[0] == first[1] == again[0] and b.count() == 1


def test_corrupted_and_stale_index_files_are_rebuilt(tmp_path, encoder):
    b = make_bank(tmp_path, encoder)
    b.add([sample(i, *c) for i, c in enumerate(CAPTIONS)])
    b.close()
    path = b.index_path
    path.write_bytes(b"not a faiss index")
    reopened = make_bank(tmp_path, encoder)
    assert "checksum" in reopened.index_status
    assert reopened.search("stop sign, ego lane, 0-5m", k=1)[0].sample.caption == "stop sign, ego lane, 0-5m"
    reopened.close()
    assert make_bank(tmp_path, encoder).index_status == "loaded"
    # another writer changes the database but not this index file: the change log tells what to catch up
    writer = make_bank(tmp_path, encoder, index_path=str(tmp_path / "other.faiss"))
    writer.add([sample(99, "truck, ego lane, 5-10m", "STOP", "t")])
    writer.close()
    stale = make_bank(tmp_path, encoder)
    assert stale.index_status == "loaded, caught up 1 change"
    assert stale.search("truck, ego lane, 5-10m", k=1)[0].sample.caption == "truck, ego lane, 5-10m"


def test_encoders_and_dimensions_are_never_mixed(tmp_path, encoder):
    b = make_bank(tmp_path, encoder)
    b.add([sample(0, "car, ego lane, 10-20m", "DC", "t")])
    small = WordLlamaEncoder(dim=64)
    other = make_bank(tmp_path, small)
    with pytest.raises(EncoderMismatchError, match="leapad memory reembed"):
        other.add([sample(1, "bus, ego lane, 5-10m", "STOP", "t")])
    assert other.reembed(small) == 1
    assert other.stats()["dim"] == 64
    assert other.search("car, ego lane, 10-20m", k=1)[0].score == pytest.approx(1.0, abs=1e-5)


def _writer(url, n):
    b = MemoryBank(MemorySettings(url=url, index_path=url.removeprefix("sqlite:///") + ".writer.faiss"))
    for i in range(n):
        b.add([MemorySampleIn(scene_text=f"s{i}", caption=f"car, ego lane, {i}-{i + 5}m", reasoning="r",
                              decision="DC", town="w")])
        time.sleep(0.01)
    b.close()


@pytest.mark.slow
def test_a_second_process_reads_while_one_writes(tmp_path, encoder):
    url = f"sqlite:///{tmp_path / 'shared'}.db"
    reader = MemoryBank(MemorySettings(url=url, refresh_s=0.0), encoder)
    reader.add([sample(0, "red traffic light, ego lane, 20-40m", "STOP", "r")])
    proc = multiprocessing.get_context("spawn").Process(target=_writer, args=(url, 40))
    proc.start()
    seen = set()
    while proc.is_alive():
        hits = reader.search("car, ego lane, 10-15m", k=5)
        assert all(h.sample.caption for h in hits)
        seen |= {h.sample.town for h in hits}
    proc.join()
    assert proc.exitcode == 0
    reader.refresh(force=True)
    assert reader.count() == 41 and reader.stats()["index"]["vectors"] == 41
    assert "w" in seen or reader.search("car, ego lane, 10-15m", k=1)[0].sample.town == "w"


def test_migrations_upgrade_an_empty_database(tmp_path):
    db = tmp_path / "empty.db"
    db.touch()
    engine = create_engine(f"sqlite:///{db}")
    assert current_revision(engine) is None
    upgrade_database(engine)
    assert current_revision(engine) == head_revision() and head_revision() is not None
    assert {"memory_samples", "bank_meta", "reflection_jobs", "alembic_version"} <= set(inspect(engine).get_table_names())
    out = subprocess.run([sys.executable, "-m", "leapad_service.cli", "db", "upgrade", "--memory",
                          f"sqlite:///{tmp_path / 'cli.db'}"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and f"revision {head_revision()}" in out.stdout


def test_export_import_round_trip_and_bad_files(bank, tmp_path, encoder):
    path = tmp_path / "bank.jsonl"
    assert write_jsonl(bank.iter_samples(), path) == len(CAPTIONS)
    record = json.loads(path.read_text().splitlines()[0])
    assert [m["role"] for m in record["messages"]] == ["system", "user", "assistant"]
    assert record["messages"][2]["content"].startswith("## Reasoning\n") and "\n## Decision\n" in record["messages"][2]["content"]
    fresh = make_bank(tmp_path, encoder, name="fresh")
    fresh.add(list(read_jsonl(path)))
    fresh.add(list(read_jsonl(path)))  # importing twice adds nothing
    assert fresh.count() == len(CAPTIONS)
    assert {s.caption for s in fresh.iter_samples()} == {c for c, *_ in CAPTIONS}
    assert {s.source for s in fresh.iter_samples()} == {SampleSource.IMPORT}
    bad = tmp_path / "bad.jsonl"
    bad.write_text(path.read_text() + '{"messages": [{"role": "user", "content": "x"}]}\n')
    with pytest.raises(ImportFormatError, match=f"bad.jsonl:{len(CAPTIONS) + 1}"):
        list(read_jsonl(bad))
    garbled = to_chat_record(bank.get(1))
    garbled["messages"][2]["content"] = "just go"
    bad.write_text(json.dumps(garbled) + "\n")
    with pytest.raises(ImportFormatError, match="assistant turn"):
        list(read_jsonl(bad))


def test_ivf_index_for_large_banks_supports_removal():
    rng = np.random.default_rng(1)
    vecs = normalise(rng.standard_normal((3000, 32)).astype(np.float32))
    ids = np.arange(10, 3010)
    index = VectorIndex.build(ids, vecs, 32, exact_limit=1000, nprobe=64)
    assert index.kind == "ivf" and index.count == 3000
    assert index.search(vecs[5], 1)[0][0] == 15
    assert index.remove([15, 16]) == 2
    assert 15 not in {i for i, _ in index.search(vecs[5], 10)}
    flat = VectorIndex.build(ids[:100], vecs[:100], 32, exact_limit=1000)
    assert flat.kind == "flat" and flat.search(vecs[7], 1)[0][0] == 17


def test_samples_carry_their_decision_type():
    assert sample(0, "x", "AC", "t").decision is MetaAction.AC
