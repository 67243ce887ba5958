"""Dashboard hardening (issue 12): hostile names escaped on every page under a CSP without inline script,
per-login sessions that expire and die at logout, CSRF on every POST, the login back-off, no existence leak."""

import hashlib
import hmac
import re
from html.parser import HTMLParser

import pytest
from events import an_event_for_api
from fastapi.testclient import TestClient

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.dashboard.sessions import LoginThrottle, SessionStore
from leapad_service.evaluation.results import ResultsStore, RunHeader
from leapad_service.jobs.queue import enqueue
from leapad_service.schemas import CaseResult, Frame, MemorySampleIn

KEY = "dash-key"
EVIL = "<img src=x onerror=alert(7)>"


def app_for(tmp_path, **api):
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"}, reflection={"queue_path": str(tmp_path / "q.db")},
                        api={"api_key": KEY, "runs_dir": str(tmp_path / "runs"), "runs_root": str(tmp_path / "runs"),
                             "uploads_dir": str(tmp_path / "up"), **api})
    return settings, create_app(settings)


class Tags(HTMLParser):
    """Every start tag of a page with its attributes, as a browser would parse them."""

    def __init__(self):
        super().__init__()
        self.found = []

    def handle_starttag(self, tag, attrs):
        self.found.append((tag, attrs))


def log_in(client, key=KEY):
    form = client.get("/admin/login").text
    token = re.search(r'name="csrf" value="([^"]+)"', form).group(1)
    return client.post("/admin/login", data={"api_key": key, "csrf": token}, follow_redirects=False)


def csrf_of(client):
    return re.search(r'name="csrf" value="([^"]+)"', client.get("/admin/memory").text).group(1)


@pytest.fixture
def hostile(tmp_path):
    settings, app = app_for(tmp_path)
    bank = app.state.leapad.bank
    [sid] = bank.add([MemorySampleIn(scene_text=EVIL, caption=EVIL, reasoning=f"{EVIL} Memory #1 ", decision="STOP",
                                     town=EVIL[:100], case=EVIL, run_id=EVIL[:60])])
    store = ResultsStore(tmp_path / "runs" / EVIL, RunHeader(agent=EVIL, seed=1), resume=False)
    store.add(CaseResult(case=EVIL, case_id=EVIL, agent=EVIL, seed=1, status="scored", ds=50.0),
              [Frame(time=1.0, speed=1.0, target_speed=1.0, progress_m=1.0, action="STOP", latency_ms=1.0,
                     reasoning=EVIL, caption=EVIL, memories=[sid])])
    not_a_run = tmp_path / "runs" / "zz" / "results.json"  # e.g. a bank some run was pointed at (issue 12, item 1)
    not_a_run.parent.mkdir(parents=True)
    not_a_run.write_bytes(b"SQLite format 3\x00" + bytes(200))
    event = an_event_for_api()
    event.case = EVIL
    enqueue([event], settings, bank)
    return TestClient(app), sid


def test_hostile_names_are_escaped_on_every_page_under_a_strict_csp(hostile):
    client, sid = hostile
    assert log_in(client).status_code == 303
    job = client.app.state.leapad.jobs.list()[0].id
    from urllib.parse import quote

    pages = ["/admin/memory", f"/admin/memory/{sid}", "/admin/runs", f"/admin/runs/{quote(EVIL)}",
             f"/admin/runs/{quote(EVIL)}?case={quote(EVIL)}", "/admin/jobs", f"/admin/jobs/{job}", "/admin/charts",
             f"/admin/memory?text={quote(EVIL)}", "/admin/login"]
    for path in pages:
        r = client.get(path)
        assert r.status_code == 200, (path, r.status_code, r.text[:300])
        assert "<img src=x" not in r.text, path
        tags = Tags()
        tags.feed(r.text)
        assert not [a for t, a in tags.found if t == "img" and dict(a).get("src") == "x"], path
        assert not [t for t, a in tags.found if any(k.startswith("on") for k, _ in a)], f"event handler on {path}"
        assert all(dict(a).get("src") for t, a in tags.found if t == "script"), f"inline script on {path}"
        csp = r.headers["content-security-policy"]
        assert "script-src 'self'" in csp and "unsafe-inline" not in csp.split("script-src")[1].split(";")[0]
    assert "&lt;img src=x" in client.get("/admin/charts").text


def test_sessions_are_per_login_expire_and_die_at_logout(tmp_path):
    _, app = app_for(tmp_path)
    first, second = TestClient(app), TestClient(app)
    a = log_in(first)
    log_in(second)
    cookie = a.headers["set-cookie"]
    assert "HttpOnly" in cookie and "SameSite=strict" in cookie.replace("Strict", "strict") and "Secure" not in cookie
    assert first.cookies["leapad_session"] != second.cookies["leapad_session"]
    old_style = TestClient(app, cookies={"leapad_admin": hmac.new(KEY.encode(), b"leapad-admin", hashlib.sha256).hexdigest(),
                                         "leapad_session": hmac.new(KEY.encode(), b"leapad-admin", hashlib.sha256).hexdigest()})
    assert old_style.get("/admin/memory", follow_redirects=False).status_code == 303
    stolen = first.cookies["leapad_session"]
    assert first.post("/admin/logout", data={"csrf": csrf_of(first)}, follow_redirects=False).status_code == 303
    replay = TestClient(app, cookies={"leapad_session": stolen})
    assert replay.get("/admin/memory", follow_redirects=False).headers["location"] == "/admin/login"
    assert second.get("/admin/memory").status_code == 200  # the other login lives on
    secure = TestClient(app, base_url="https://testserver")
    assert "Secure" in log_in(secure).headers["set-cookie"]
    clock = [0.0]
    store = SessionStore(ttl_s=60, clock=lambda: clock[0])
    sid, _ = store.create()
    assert store.get(sid) is not None
    clock[0] = 61
    assert store.get(sid) is None


def test_every_post_form_needs_its_csrf_token(tmp_path):
    _, app = app_for(tmp_path)
    app.state.leapad.bank.add([MemorySampleIn(scene_text="s", caption="c", reasoning="r", decision="STOP")])
    client = TestClient(app)
    log_in(client)
    token = csrf_of(client)
    for path, data in (("/admin/memory/1/withdraw", {}), ("/admin/memory/bulk", {"ids": "1", "action": "withdraw"}),
                       ("/admin/memory/1/edit", {"decision": "AC", "caption": "x", "reasoning": "y"}),
                       ("/admin/logout", {})):
        assert client.post(path, data=data, follow_redirects=False).status_code == 403, path
        assert client.post(path, data={**data, "csrf": "forged"}, follow_redirects=False).status_code == 403, path
    assert app.state.leapad.bank.get(1).withdrawn is False
    assert client.post("/admin/memory/1/withdraw", data={"csrf": token}, follow_redirects=False).status_code == 303
    assert app.state.leapad.bank.get(1).withdrawn is True
    forged_login = TestClient(app).post("/admin/login", data={"api_key": KEY, "csrf": "x"}, follow_redirects=False)
    assert forged_login.status_code == 403


def test_wrong_keys_back_off_and_existence_is_not_revealed(tmp_path):
    _, app = app_for(tmp_path, login_free_attempts=3)
    app.state.leapad.bank.add([MemorySampleIn(scene_text="s", caption="c", reasoning="r", decision="STOP")])
    client = TestClient(app)
    codes = [log_in(client, "wrong").status_code for _ in range(6)]
    assert codes[:3] == [401, 401, 401] and 429 in codes[3:]
    refused = log_in(client)  # even the right key waits out the back-off
    assert refused.status_code == 429 and int(refused.headers["retry-after"]) >= 1
    visitor = TestClient(app)
    exists = visitor.get("/admin/memory/1", follow_redirects=False)
    missing = visitor.get("/admin/memory/999999", follow_redirects=False)
    assert exists.status_code == missing.status_code == 303 and exists.headers["location"] == missing.headers["location"]
    assert visitor.post("/admin/memory/1/withdraw", data={}).status_code == 401
    clock = [0.0]
    throttle = LoginThrottle(free=2, max_wait_s=8, clock=lambda: clock[0])
    for _ in range(6):
        throttle.failed("c")
    assert throttle.wait_s("c") == 8
    clock[0] = 9
    assert throttle.wait_s("c") == 0


def test_since_garbage_and_aware_dates(tmp_path):
    _, app = app_for(tmp_path)
    app.state.leapad.bank.add([MemorySampleIn(scene_text="s", caption="c", reasoning="r", decision="STOP")])
    client = TestClient(app)
    log_in(client)
    assert client.get("/admin/memory", params={"since": "garbage"}).status_code == 422
    assert client.get("/admin/memory", params={"since": "2020-01-01T00:00:00+05:00"}).status_code == 200
    page = client.get("/admin/memory", params={"since": "2020-01-01"}).text
    assert "1 samples match" in page
    assert "0 samples match" in client.get("/admin/memory", params={"since": "2999-01-01"}).text
