"""The admin dashboard in a real browser: Playwright driving Debian's Chromium against the API on loopback."""

import json
import re
import shutil
import time
from pathlib import Path
from urllib.parse import quote

import pytest
from events import an_event_for_api
from test_services import Server

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.evaluation.results import ResultsStore, RunHeader, frames_path
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.schemas import CaseResult, Frame, MemorySampleIn

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
pytestmark = [pytest.mark.sumo, pytest.mark.slow,  # a real browser on a served API: seconds a page
              pytest.mark.skipif(not Path(CHROMIUM).exists(), reason="Debian's chromium is not installed (.ci/run installs it)")]
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
KEY = "dash-key"
#: what a Python dict or list printed into a page looks like
REPR = re.compile(r"\{'[^']*': |\['[^']*'(, |\])")
CAPTIONS = ["car, ego lane, 5-10m", "red traffic light, ego lane, 20-40m", "pedestrian, crossing, 5-10m",
            "no critical objects", "stop sign, ego lane, 0-5m", "bus, left lane, 10-20m"]


@pytest.fixture(scope="module")
def site(constructed_cases, tmp_path_factory):
    root = tmp_path_factory.mktemp("dashboard")
    settings = Settings(memory={"url": f"sqlite:///{root / 'bank.db'}"}, reflection={"queue_path": str(root / "q.db")},
                        api={"api_key": KEY, "runs_dir": str(root / "runs" / "api"), "runs_root": str(root / "runs"),
                             "uploads_dir": str(root / "uploads")})
    bank = MemoryBank(settings.memory)
    ids = bank.add([MemorySampleIn(scene_text=f"Critical objects:\n- {c}", caption=c, reasoning=f"reason {i}",
                                   decision=["AC", "STOP", "STOP", "AC", "STOP", "IDLE"][i % 6], town=f"town{i % 2}")
                    for i, c in enumerate(CAPTIONS * 10)])
    # as `leapad eval --out runs/run1` and the demo (runs/demo/AGENT) leave them, one after the other
    evaluate([str(constructed_cases["red_light"])], "analytic", root / "runs" / "run1", settings, progress=False)
    evaluate([str(constructed_cases["red_light"])], "always-ac", root / "runs" / "demo" / "always-ac", settings,
             progress=False)
    whole = (root / "runs" / "run1" / "results.json").read_bytes()
    (root / "runs" / "damaged").mkdir()
    (root / "runs" / "damaged" / "results.json").write_bytes(whole[: len(whole) // 2])
    jobs = JobStore(bank)
    job, _ = jobs.submit(an_event_for_api())
    jobs.finish(job, {"samples": ids[:2], "key_frame": 3.5, "corrections": 2})
    with Server(create_app(settings)) as server:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            yield server.url, browser, bank, root, constructed_cases
            browser.close()


def logged_in(browser, url):
    page = browser.new_page()
    page.goto(f"{url}/admin/login")
    page.fill("input[name=api_key]", KEY)
    page.click("button[type=submit]")
    page.wait_for_url("**/admin/memory")
    return page


def test_an_unauthenticated_visitor_is_refused(site):
    url, browser, *_ = site
    page = browser.new_page()
    page.goto(f"{url}/admin/memory")
    assert page.url.endswith("/admin/login") and page.locator("#samples").count() == 0
    assert page.request.post(f"{url}/admin/memory/1/withdraw").status == 401
    page.fill("input[name=api_key]", "wrong")
    page.click("button[type=submit]")
    assert "wrong API key" in page.content()


def test_filter_and_similarity_search(site):
    url, browser, bank, root, _ = site
    page = logged_in(browser, url)
    assert page.locator("#samples tr[data-id]").count() == 50  # first page
    page.select_option("select[name=decision]", "STOP")
    page.click("#apply")
    decisions = page.locator("#samples tr[data-id] .tag").all_inner_texts()
    assert decisions and set(decisions) == {"STOP"}
    page.fill("input[name=similar]", "pedestrian, crossing, 5-10m")
    page.select_option("select[name=decision]", "")
    page.click("#apply")
    first = page.locator("#samples tr[data-id]").first
    assert "pedestrian, crossing, 5-10m" in first.inner_text()
    page.screenshot(path=str(root / "memory.png"))


def test_withdraw_then_restore_changes_retrieval(site):
    url, browser, bank, *_ = site
    target = bank.search("stop sign, ego lane, 0-5m", k=1)[0].sample.id
    page = logged_in(browser, url)
    page.on("dialog", lambda d: d.accept())
    page.goto(f"{url}/admin/memory/{target}")
    page.click("#toggle")
    page.wait_for_selector("#state:has-text('withdrawn')")
    bank.refresh(force=True)
    assert target not in [h.sample.id for h in bank.search("stop sign, ego lane, 0-5m", k=20)]
    page.click("#toggle")
    page.wait_for_selector("#state:has-text('active')")
    bank.refresh(force=True)
    assert target in [h.sample.id for h in bank.search("stop sign, ego lane, 0-5m", k=20)]


def test_edit_reindexes(site):
    url, browser, bank, root, _ = site
    target = bank.search("bus, left lane, 10-20m", k=1)[0].sample.id
    page = logged_in(browser, url)
    page.goto(f"{url}/admin/memory/{target}")
    page.fill("#edit-caption", "truck, right lane, 40-60m")
    page.click("#save")
    page.wait_for_selector("#caption:has-text('truck, right lane')")
    bank.refresh(force=True)
    assert bank.search("truck, right lane, 40-60m", k=1)[0].sample.id == target
    page.screenshot(path=str(root / "sample.png"), full_page=True)


def test_a_run_page_shows_its_timeline_and_replay(site):
    url, browser, bank, root, cases = site
    page = logged_in(browser, url)
    page.goto(f"{url}/admin/runs")
    page.click("text=run1")
    assert page.locator("#cases tr").count() == 2
    page.locator("#cases a").first.click()
    rows = page.locator("#timeline tr").count()
    assert rows > 20
    # wait_for_function evaluates a string in the page, which the dashboard's CSP rightly forbids
    deadline = time.time() + 30
    while page.locator("#replay").evaluate("img => img.naturalWidth") == 0 and time.time() < deadline:
        time.sleep(0.2)
    assert page.locator("#replay").evaluate("img => img.naturalWidth") > 0
    page.screenshot(path=str(root / "run.png"))
    page.goto(f"{url}/admin/jobs")
    assert page.locator("#jobs").count() == 1
    page.goto(f"{url}/admin/charts")
    assert page.locator("svg").count() == 3
    assert bank.count(SampleFilter()) == 60


def _image_widths(page):
    """The natural width of every <img> once each has loaded or failed (0: a broken image)."""
    deadline = time.time() + 30
    while True:
        widths = page.locator("img").evaluate_all("imgs => imgs.map(i => i.complete ? i.naturalWidth : -1)")
        if -1 not in widths or time.time() > deadline:
            return widths
        time.sleep(0.2)


def test_every_page_renders_without_a_broken_image_or_a_python_repr(site):
    url, browser, bank, root, cases = site
    page = logged_in(browser, url)
    case = quote(str(cases["red_light"]), safe="")
    sample = next(bank.iter_samples()).id
    job = JobStore(bank).list()[0].id
    pages = {"memory": "/admin/memory", "sample": f"/admin/memory/{sample}", "runs": "/admin/runs",
             "run": "/admin/runs/run1", "timeline": f"/admin/runs/run1?case={case}",
             "always-ac": f"/admin/runs/demo/always-ac?case={case}", "damaged": "/admin/runs/damaged",
             "jobs": "/admin/jobs", "job": f"/admin/jobs/{job}", "charts": "/admin/charts"}
    for name, path in pages.items():
        assert page.goto(url + path).status == 200, name
        widths = _image_widths(page)
        assert all(w > 0 for w in widths), (name, widths)
        text = page.locator("main").inner_text()
        assert not REPR.search(text), (name, REPR.search(text))
        assert "None" not in [c.strip() for c in page.locator("td, dd").all_inner_texts()], name
        page.screenshot(path=str(root / f"page-{name}.png"), full_page=True)
    assert page.goto(f"{url}/admin/runs/run1?case={case}") and len(_image_widths(page)) == 1  # the replay


def test_the_runs_page_lists_every_results_folder_and_says_what_it_cannot_show(site):
    url, browser, *_ = site
    page = logged_in(browser, url)
    page.goto(f"{url}/admin/runs")
    assert {"run1", "demo/always-ac", "damaged"} == set(page.locator("#runs td:first-child a").all_inner_texts())
    assert "results.json is damaged" in page.locator("#runs td.damaged").inner_text()
    page.click("text=demo/always-ac")
    page.locator("#cases a").first.click()
    assert page.locator("#timeline tr").count() > 20
    assert page.locator("img").count() == 0
    assert "no bird's-eye replay" in page.locator("#no-replay").inner_text()
    page.goto(f"{url}/admin/runs/damaged")
    assert "results.json is damaged" in page.locator("#damaged").inner_text()
    assert page.goto(f"{url}/admin/runs/..%2F..%2Fbank.db").status == 404


def _svg_texts(locator):
    return locator.evaluate_all("ts => ts.map(t => t.textContent)")  # SVG text has no innerText


def test_charts_label_their_axes_count_in_integers_and_show_whole_labels_apart(site):
    url, browser, _, root, _ = site
    page = logged_in(browser, url)
    page.goto(f"{url}/admin/charts")
    charts = page.locator("svg.chart")
    assert charts.count() == 3
    for i in range(3):
        chart = charts.nth(i)
        axes = _svg_texts(chart.locator("text.axis"))
        assert len(axes) == 2 and all(t.strip() for t in axes)
        left_of_plot = float(chart.locator("line").last.get_attribute("x1"))
        boxes = chart.locator("text.label").evaluate_all(
            "ts => ts.map(t => { const b = t.getBBox(); return [b.x, b.y, b.width, b.height]; })")
        assert boxes and all(x >= 0 and x + w <= left_of_plot for x, _, w, _ in boxes)
        assert all(y + h <= next_y for (_, y, _, h), (_, next_y, _, _) in zip(boxes, boxes[1:]))
        width = float(chart.get_attribute("width"))
        every = chart.locator("text").evaluate_all("ts => ts.map(t => { const b = t.getBBox(); return [b.x, b.width]; })")
        assert all(0 <= x and x + w <= width for x, w in every)  # nothing cut at the chart's edges
    assert set(_svg_texts(charts.nth(0).locator("text.label"))) == {"run1", "demo/always-ac"}
    assert set(_svg_texts(charts.nth(2).locator("text.label"))) == {"AC", "STOP", "IDLE"}
    counts = [t for i in (1, 2) for t in _svg_texts(charts.nth(i).locator("text.value, text.tick"))]
    assert counts and all(re.fullmatch(r"\d+", c) for c in counts), counts
    page.screenshot(path=str(root / "charts.png"), full_page=True)


def test_a_job_result_reads_as_a_definition_list(site):
    url, browser, bank, *_ = site
    page = logged_in(browser, url)
    used = [s.id for s in bank.iter_samples()][:2]
    for where in ("/admin/jobs", f"/admin/jobs/{JobStore(bank).list()[0].id}"):
        page.goto(url + where)
        result = page.locator("dl.fields").last
        assert result.locator("dt").all_inner_texts() == ["samples", "key frame", "corrections"]
        assert result.locator("dd").all_inner_texts()[1:] == ["3.5", "2"]
        hrefs = result.locator("a").evaluate_all("links => links.map(a => a.getAttribute('href'))")
        assert hrefs == [f"/admin/memory/{i}" for i in used]


def test_memory_links_come_from_the_decisions_memories_field(site):
    url, browser, bank, root, _ = site
    ids = [s.id for s in bank.iter_samples()]
    old, used = ids[0], ids[10]  # e.g. 1 and 11: one id's digits inside another's must not match
    run = root / "runs" / "recorded"
    store = ResultsStore(run, RunHeader(agent="heuristic", seed=0), resume=False)
    store.add(CaseResult(case="recorded-case", case_id="recorded-case", agent="heuristic", seed=0, status="scored"),
              [Frame(time=1.0, speed=2.0, target_speed=2.0, progress_m=1.0, action="AC", latency_ms=1.0,
                     reasoning="Key object: none.", memories=[used])])
    # a frame recorded before decisions listed their memories: its text names one, but it has no field
    legacy = Frame(time=2.0, speed=2.0, target_speed=2.0, progress_m=2.0, action="AC", latency_ms=1.0,
                   reasoning=f"Memory #{old} (similarity 0.90, weight 1.00): 'car' -> AC.").model_dump(mode="json")
    del legacy["memories"]
    with frames_path(run, "recorded-case").open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(legacy) + "\n")
    page = logged_in(browser, url)
    page.goto(f"{url}/admin/runs/recorded?case=recorded-case")
    assert page.locator("#timeline tr").count() == 3
    assert f"Memory #{old} " in page.locator("#timeline").inner_text()
    hrefs = page.locator("#timeline a").evaluate_all("links => links.map(a => a.getAttribute('href'))")
    assert hrefs == [f"/admin/memory/{used}"]
    page.goto(f"{url}/admin/memory/{used}")
    assert page.locator("a[href='/admin/runs/recorded?case=recorded-case']").count() == 1
    page.goto(f"{url}/admin/memory/{old}")
    assert page.locator("a[href^='/admin/runs/recorded']").count() == 0
    assert page.locator("text=no recorded decision used it").count() == 1


def test_the_api_docs_work_offline(site):
    url, browser, *_ = site
    context = browser.new_context()
    requested = []

    def only_this_server(route):
        requested.append(route.request.url)
        if route.request.url.startswith(url):
            return route.continue_()
        return route.abort()  # the network is off: anything from elsewhere fails

    context.route("**/*", only_this_server)
    page = context.new_page()
    page.goto(f"{url}/docs")
    page.wait_for_selector(".opblock-summary-path", timeout=30_000)
    paths = page.locator(".opblock-summary-path").all_inner_texts()
    assert "/v1/memory/search" in paths and "/v1/runs" in paths
    assert requested and all(u.startswith(url) for u in requested)
    context.close()
