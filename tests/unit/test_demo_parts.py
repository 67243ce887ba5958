"""The demo's pure parts: the stage cache and its keys, the report (tables, lift, PNG), the route split."""

import sqlite3

from leapad_service.config import Settings
from leapad_service.pipelines.benchmark import split_test_routes
from leapad_service.pipelines.demo_report import lift, lift_table, plot, route_row, seed_row, table
from leapad_service.pipelines.stage_cache import StageCache, code_version, stage_key
from leapad_service.schemas import RunSummary

CASES = [("towns/t/short/00", "a" * 64), ("towns/t/short/01", "b" * 64)]


def test_stage_keys_follow_what_changes_results_only():
    base = Settings()
    key = stage_key("bank", CASES, base, seed=42)
    assert key == stage_key("bank", CASES[::-1], base, seed=42)  # the case order does not matter
    moved = base.model_copy(update={"workers": 4, "memory": base.memory.model_copy(update={"url": "sqlite:///x"})})
    assert stage_key("bank", CASES, moved, seed=42) == key  # where output goes and how many workers: no
    assert stage_key("bank", CASES, base.model_copy(update={"v_max": 9.0}), seed=42) != key
    assert stage_key("bank", [CASES[0], ("towns/t/short/01", "c" * 64)], base, seed=42) != key  # contents
    assert stage_key("bank", CASES, base, seed=7) != key
    assert stage_key("sumo", CASES, base, seed=42) != key
    assert len(code_version()) == 64 and code_version() == code_version()


def test_the_cache_round_trips_files_folders_and_databases(tmp_path):
    db = tmp_path / "src.db"
    with sqlite3.connect(db) as c:
        c.execute("CREATE TABLE t (x)")
        c.execute("INSERT INTO t VALUES (7)")
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "results.json").write_text("{}")
    cache = StageCache(tmp_path / "cache")
    assert not cache.restore("bank", "k1", {"bank.db": tmp_path / "out.db"})
    cache.store("bank", "k1", {"bank.db": db, "results": tmp_path / "results"}, {"note": 1})
    assert cache.has("bank", "k1") and not cache.has("bank", "k2")
    assert cache.restore("bank", "k1", {"bank.db": tmp_path / "out" / "bank.db", "results": tmp_path / "out" / "r"})
    with sqlite3.connect(tmp_path / "out" / "bank.db") as c:
        assert c.execute("SELECT x FROM t").fetchall() == [(7,)]
    assert (tmp_path / "out" / "r" / "results.json").read_text() == "{}"
    assert not StageCache(None).restore("bank", "k1", {"bank.db": tmp_path / "x.db"})


def _summary(ds: float, scored: int = 10) -> RunSummary:
    return RunSummary(cases=scored, scored=scored, failed=0, ds_mean=ds, ds_std=1.0, rc_mean=100.0, is_mean=ds)


def test_the_report_says_what_the_spread_is_over_and_plots(tmp_path):
    rows = [route_row("sumo", _summary(100.0), "sumo/results.md"),
            seed_row("heuristic (System I, 3 training seeds)", [_summary(80), _summary(90), _summary(100)],
                     "heuristic-before-seed{0,1,2}/results.md")]
    lines = table(rows)
    assert lines[2].startswith("| sumo | 100.0 ± 1.0 |") and "10 routes" in lines[2]
    assert "| 90.0 ± 8.2 |" in lines[3] and "3 training seeds x 10 routes" in lines[3]
    lifts = [lift("held-out: routes no reflection touched", [_summary(80), _summary(84)], [_summary(90), _summary(90)])]
    assert lift_table(lifts)[2].endswith("| +8.0 |")
    plot(rows, lifts, tmp_path / "s.png")
    assert (tmp_path / "s.png").read_bytes()[:4] == b"\x89PNG"


def test_test_routes_alternate_into_reflection_and_held_out():
    cases = [f"/x/{i:02d}.sumocfg" for i in range(5)]
    ids = {c: (f"t/{c[-10:-8]}", "h") for c in cases}
    reflect, held = split_test_routes(cases[::-1], ids)
    assert reflect == cases[0::2] and held == cases[1::2]


def test_an_evaluation_with_nothing_left_to_do_prints_nothing(tmp_path, capfd):
    """The demo's stages resume: one whose cases are all scored must not print an empty progress bar."""
    from leapad_service.evaluation.evaluate import evaluate
    from leapad_service.evaluation.results import ResultsStore, RunHeader
    from leapad_service.schemas import CaseResult, CaseStatus

    store = ResultsStore(tmp_path / "r", RunHeader(agent="sumo", seed=42), resume=False)
    store.add(CaseResult(case="/x/t/a.sumocfg", case_id="t/a", agent="sumo", seed=42, status=CaseStatus.SCORED), [])
    _, summary = evaluate(["/x/t/a.sumocfg"], "sumo", tmp_path / "r", Settings(), resume=True, progress=True)
    assert summary.scored == 1
    assert capfd.readouterr().err == ""
