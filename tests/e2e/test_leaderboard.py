"""The leaderboard, the two-run comparison and the evaluation plots in a real browser (Playwright driving Debian's
Chromium against the API on loopback), over runs of three agents on the built cases."""

import re
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest
import uvicorn

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.evaluation.evaluate import evaluate

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
pytestmark = [pytest.mark.sumo, pytest.mark.slow,  # a real browser on a served API: seconds a page
              pytest.mark.skipif(not Path(CHROMIUM).exists(), reason="Debian's chromium is not installed (.ci/run installs it)")]
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
KEY = "board-key"
CASES = ["clean", "rear_end", "red_light", "signalized"]
AGENTS = ["sumo", "analytic", "always-ac"]
#: a mean with its interval as the pages print them: "87.5 [80.1, 93.2]"
INTERVAL = re.compile(r"^[-+]?\d+(\.\d+)? \[[-+]?\d+(\.\d+)?, [-+]?\d+(\.\d+)?\]$")
REPR = re.compile(r"\{'[^']*': |\['[^']*'(, |\])|Interval\(")
PNG = b"\x89PNG\r\n\x1a\n"


class LiveServer:
    """The app served by uvicorn in a thread on a free loopback port."""

    def __init__(self, app):
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        self.url = f"http://127.0.0.1:{sock.getsockname()[1]}"
        port = sock.getsockname()[1]
        sock.close()
        self.server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="error"))
        self.thread = threading.Thread(target=self.server.run, daemon=True)

    def __enter__(self):
        self.thread.start()
        deadline = time.time() + 20
        while not self.server.started and time.time() < deadline:
            time.sleep(0.05)
        assert self.server.started
        return self

    def __exit__(self, *exc):
        self.server.should_exit = True
        self.thread.join(timeout=10)


@pytest.fixture(scope="module")
def board(constructed_cases, tmp_path_factory):
    root = tmp_path_factory.mktemp("board")
    settings = Settings(memory={"url": f"sqlite:///{root / 'bank.db'}"}, reflection={"queue_path": str(root / "q.db")},
                        api={"api_key": KEY, "runs_dir": str(root / "runs" / "api"), "runs_root": str(root / "runs"),
                             "uploads_dir": str(root / "uploads")})
    cases = [str(constructed_cases[c]) for c in CASES]
    summaries = {a: evaluate(cases, a, root / "runs" / a, settings, progress=False)[1] for a in AGENTS}
    with LiveServer(create_app(settings)) as server:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 1500, "height": 1000})
            page.goto(f"{server.url}/admin/login")
            page.fill("input[name=api_key]", KEY)
            page.click("button[type=submit]")
            page.wait_for_url("**/admin/memory")
            yield server.url, page, root, summaries
            browser.close()


def _loaded_images(page):
    """The natural width of every <img> once each has loaded or failed (0: a broken image)."""
    deadline = time.time() + 60
    while True:
        widths = page.locator("img").evaluate_all("imgs => imgs.map(i => i.complete ? i.naturalWidth : -1)")
        if -1 not in widths or time.time() > deadline:
            return widths
        time.sleep(0.2)


def _column(page, cls):
    return [t.strip() for t in page.locator(f"#leaderboard td.{cls}").all_inner_texts()]


def test_the_leaderboard_has_a_row_per_run_with_intervals_and_sorts(board):
    url, page, root, summaries = board
    page.goto(f"{url}/admin/leaderboard")
    runs = page.locator("#leaderboard tr[data-run]").evaluate_all("rows => rows.map(r => r.dataset.run)")
    assert sorted(runs) == sorted(AGENTS)
    ds = _column(page, "ds")
    assert all(INTERVAL.match(cell) for cell in ds), ds
    means = [float(cell.split()[0]) for cell in ds]
    assert means == sorted(means, reverse=True)  # DS, highest first by default
    by_run = dict(zip(runs, means))
    assert by_run == pytest.approx({a: s.ds_mean for a, s in summaries.items()}, abs=0.06)
    ssm = dict(zip(runs, _column(page, "ssm")))
    assert INTERVAL.match(ssm["always-ac"]) and float(ssm["always-ac"].split()[0]) > 0  # it drives into the car
    page.click("th[data-column=ds] a")  # the sorted column again: ascending
    assert [float(c.split()[0]) for c in _column(page, "ds")] == sorted(means)
    page.click("th[data-column=run] a")
    names = page.locator("#leaderboard tr[data-run]").evaluate_all("rows => rows.map(r => r.dataset.run)")
    assert names == sorted(AGENTS, reverse=True)
    widths = _loaded_images(page)
    assert widths and all(w > 0 for w in widths), widths  # the SSM distributions
    text = page.locator("main").inner_text()
    assert not REPR.search(text) and "None" not in page.locator("td").all_inner_texts()
    page.screenshot(path=str(root / "leaderboard.png"), full_page=True)


def test_the_comparison_pairs_routes_and_names_what_changed(board):
    url, page, root, _ = board
    page.goto(f"{url}/admin/leaderboard")
    page.select_option("#pick select[name=a]", "always-ac")
    page.select_option("#pick select[name=b]", "analytic")
    page.click("#compare")
    page.wait_for_url("**/admin/compare?*")
    assert page.locator("#run-a").inner_text() == "always-ac" and page.locator("#run-b").inner_text() == "analytic"
    assert page.locator("#expert").inner_text() == "sumo"  # found by itself: sumo's run on the same cases and seed
    ds = page.locator("#measures tr[data-measure=ds] td")
    assert all(INTERVAL.match(ds.nth(i).inner_text().strip()) for i in (2, 3, 4))
    assert page.locator("#measures tr[data-measure=speed_vs_expert]").count() == 1
    changes = page.locator("#changes").inner_text()
    assert "collision gone" in changes and "rear_end" in changes  # always-ac hits the standing car, analytic stops
    assert page.locator("#per-case tr").count() >= 3  # header and the routes that moved
    page.locator("#per-case a.profile").first.click()
    page.wait_for_selector("#speed-plot")
    widths = _loaded_images(page)
    assert len(widths) == 3 and all(w > 0 for w in widths), widths  # speed profile and two DS-per-route plots
    assert page.locator("a[download='speed-profile.png']").count() == 1
    text = page.locator("main").inner_text()
    assert not REPR.search(text) and "None" not in [c.strip() for c in page.locator("td").all_inner_texts()]
    page.screenshot(path=str(root / "compare.png"), full_page=True)


def test_the_plots_are_png_files_to_save(board):
    url, page, _, _ = board
    for path in ("/admin/plots/ds.png?run=analytic", "/admin/plots/ssm.png?run=always-ac&run=sumo",
                 "/admin/plots/speed.png?case=rear_end/case&run=analytic&run=sumo"):
        reply = page.request.get(url + path)
        assert reply.status == 200, (path, reply.text()[:200])
        assert reply.headers["content-type"] == "image/png" and reply.body().startswith(PNG)
    assert page.request.get(f"{url}/admin/plots/ds.png?run=..%2Fbank.db").status == 404
    assert page.request.get(f"{url}/admin/plots/speed.png?case=nope&run=analytic").status == 404
    assert page.request.get(f"{url}/admin/leaderboard?sort=nope").status == 422
