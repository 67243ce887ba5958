"""The dashboard's runs: every results folder below the runs root (eval, demo, API), ids that cannot leave it,
damaged files shown as such, a replay only where a scene was recorded (issue: a new user's frictions)."""

import os
from urllib.parse import quote

import pytest
from fastapi.testclient import TestClient
from scenes import describe, obj
from test_dashboard_security import KEY, Tags, log_in

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.dashboard.run_index import MAX_DEPTH, find_run, list_runs, results_folders, run_id_parts
from leapad_service.evaluation.results import ResultsStore, RunHeader, frames_path
from leapad_service.schemas import CaseResult, Frame, Infraction, MemorySampleIn

CASE = "/cases/t/crossing.sumocfg"


def _run(folder, agent="analytic", scene=True, infraction=True):
    store = ResultsStore(folder, RunHeader(agent=agent, seed=1), resume=False)
    infractions = [Infraction(type="collision_vehicle", time=1.5, penalty=0.6, other_id="car7")] if infraction else []
    scene_data = describe(obj("car7", 8.0, lane="e_0")) if scene else None
    store.add(CaseResult(case=CASE, case_id="t/crossing", agent=agent, seed=1, status="scored", ds=60.0,
                         infractions=infractions),
              [Frame(time=t, speed=3.0, target_speed=3.0, progress_m=t, action="AC", latency_ms=1.0,
                     scene_data=scene_data, caption="car, ego lane, 5-10m") for t in (0.5, 1.0, 1.5, 2.0)])
    return folder


@pytest.fixture
def runs(tmp_path):
    """A runs root as the commands leave it: leapad eval's, the demo's several, the API's, deep and odd ones."""
    root = tmp_path / "runs"
    _run(root / "eval")
    _run(root / "demo" / "sumo", agent="sumo")
    _run(root / "demo" / "always-ac", agent="always-ac", scene=False)
    _run(root / "api" / "r-1234")
    _run(root.joinpath(*[f"d{i}" for i in range(MAX_DEPTH)]))  # as deep as listed
    _run(root.joinpath(*[f"deep{i}" for i in range(MAX_DEPTH + 1)]))  # too deep
    outside = _run(tmp_path / "outside")
    os.symlink(outside, root / "linked", target_is_directory=True)
    (root / "results-link").mkdir()
    os.symlink(outside / "results.json", root / "results-link" / "results.json")
    truncated = root / "damaged"
    truncated.mkdir()
    whole = (root / "eval" / "results.json").read_bytes()
    (truncated / "results.json").write_bytes(whole[: len(whole) // 2])
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue_path": str(tmp_path / "q.db")},
                        api={"api_key": KEY, "runs_dir": str(root / "api"), "runs_root": str(root),
                             "uploads_dir": str(tmp_path / "up")})
    client = TestClient(create_app(settings))
    assert log_in(client).status_code == 303
    return client, root.resolve()


@pytest.mark.parametrize("bad", ["", "..", "../outside", "demo/../..", "/etc", "demo//sumo", "./eval", "a\\b",
                                 "a\x00b", "x" * 1025, "/".join(["d"] * (MAX_DEPTH + 1))])
def test_a_run_id_that_could_leave_the_root_is_refused(bad):
    with pytest.raises(ValueError):
        run_id_parts(bad)


def test_run_ids_are_paths_of_folder_names():
    assert run_id_parts("demo/always-ac") == ("demo", "always-ac")
    assert run_id_parts("<img src=x>") == ("<img src=x>",)


def test_every_results_folder_up_to_the_bound_is_listed_and_nothing_through_a_symlink(runs):
    _, root = runs
    ids = [f.relative_to(root).as_posix() for f in results_folders(root)]
    assert sorted(ids) == sorted(["eval", "demo/sumo", "demo/always-ac", "api/r-1234", "damaged",
                                  "/".join(f"d{i}" for i in range(MAX_DEPTH))])
    assert find_run(root, "linked") is None and find_run(root, "results-link") is None
    assert find_run(root, "demo/sumo") == root / "demo" / "sumo"
    entries = {e.id: e for e in list_runs(root)}
    assert entries["damaged"].doc is None and "damaged" in entries["damaged"].damaged
    assert entries["demo/sumo"].doc.run.agent == "sumo" and entries["demo/sumo"].damaged is None


def test_the_runs_page_lists_them_all_and_says_which_is_damaged(runs):
    client, root = runs
    page = client.get("/admin/runs")
    assert page.status_code == 200
    for run_id in ("eval", "demo/sumo", "demo/always-ac", "api/r-1234"):
        assert f'href="/admin/runs/{quote(run_id)}"' in page.text
    assert "linked" not in page.text and "deep0" not in page.text and str(root) in page.text
    assert "results.json is damaged" in page.text
    shown = client.get("/admin/runs/damaged")
    assert shown.status_code == 200 and "results.json is damaged" in shown.text and 'id="cases"' not in shown.text


@pytest.mark.parametrize("path", ["/admin/runs/linked", "/admin/runs/results-link", "/admin/runs/..%2Foutside",
                                  "/admin/runs/demo%2F..%2F..%2Foutside", "/admin/runs/%2Fetc",
                                  f"/admin/runs/{'deep0/deep1/deep2/deep3/deep4/deep5'}",
                                  "/admin/runs/linked/replay.png?case=x&t=1"])
def test_no_url_reaches_a_folder_outside_the_root(runs, path):
    client, _ = runs
    r = client.get(path)
    assert r.status_code == 404 and "no such run" in r.text


def test_an_always_ac_timeline_says_there_is_no_replay_instead_of_a_broken_image(runs):
    client, _ = runs
    page = client.get("/admin/runs/demo/always-ac", params={"case": CASE})
    assert page.status_code == 200 and 'id="timeline"' in page.text
    tags = Tags()
    tags.feed(page.text)
    assert not [a for t, a in tags.found if t == "img"]
    assert "no bird&#39;s-eye replay" in page.text


def test_an_infraction_links_to_the_timeline_with_the_replay_at_its_time(runs):
    client, _ = runs
    page = client.get("/admin/runs/eval").text
    link = f"/admin/runs/eval?case={quote(CASE, safe='/')}&amp;t=1.5"
    assert f'href="{link}"' in page
    timeline = client.get(link.replace("&amp;", "&")).text
    src = f"/admin/runs/eval/replay.png?case={quote(CASE, safe='')}&amp;t=1.5"
    assert f'src="{src}"' in timeline
    image = client.get(src.replace("&amp;", "&"))
    assert image.status_code == 200 and image.content[:4] == b"\x89PNG"


def test_a_damaged_frame_log_is_shown_as_damaged_not_a_500(runs):
    client, root = runs
    log = frames_path(root / "eval", CASE)
    log.write_text(log.read_text()[:-40], encoding="utf-8")
    page = client.get("/admin/runs/eval", params={"case": CASE})
    assert page.status_code == 200 and "frame log is damaged" in page.text and "<img" not in page.text
    image = client.get("/admin/runs/eval/replay.png", params={"case": CASE, "t": 1.0})
    assert image.status_code == 409 and "damaged" in image.text


def test_a_damaged_frame_log_on_a_sample_page_is_a_message_not_a_500(runs):
    client, root = runs
    [sid] = client.app.state.leapad.bank.add([MemorySampleIn(scene_text="s", caption="c", reasoning="r",
                                                             decision="STOP")])
    log = frames_path(root / "eval", CASE)
    log.write_text('{"time": 1.0, "memories":[' + str(sid), encoding="utf-8")  # cut inside the memories list
    page = client.get(f"/admin/memory/{sid}")
    assert page.status_code == 200 and "frame log below the runs root is damaged" in page.text
