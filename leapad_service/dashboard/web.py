"""What every dashboard page shares: its context, the login and CSRF checks, rendering, and its own errors.

The dashboard raises only its own exceptions (:class:`LoginRequiredError`, :class:`PageError`) and handles only those,
so the API's JSON error handling is untouched.
"""

from __future__ import annotations

import hmac
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

from fastapi import Depends, Request
from fastapi.responses import HTMLResponse, RedirectResponse, Response
from jinja2 import Environment, FileSystemLoader, select_autoescape

from leapad_service.config import Settings
from leapad_service.dashboard.present import fields
from leapad_service.dashboard.sessions import Login, LoginThrottle, SessionStore
from leapad_service.errors import AuthError, LeapadError
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank

COOKIE = "leapad_session"
LOGIN_COOKIE = "leapad_login_csrf"
env = Environment(loader=FileSystemLoader(Path(__file__).parent / "templates"),
                  autoescape=select_autoescape(["html"], default=True))
env.filters["fields"] = fields


@dataclass
class DashboardContext:
    """The dashboard's collaborators, built once by the app."""

    settings: Settings
    bank: MemoryBank
    jobs: JobStore
    runs_root: Path
    sessions: SessionStore
    throttle: LoginThrottle

    @classmethod
    def build(cls, settings: Settings, bank: MemoryBank, jobs: JobStore) -> DashboardContext:
        """The context for these settings."""
        cfg = settings.api
        return cls(settings=settings, bank=bank, jobs=jobs, runs_root=Path(cfg.runs_root).resolve(),
                   sessions=SessionStore(cfg.session_ttl_s),
                   throttle=LoginThrottle(cfg.login_free_attempts, cfg.login_backoff_max_s))


class LoginRequiredError(AuthError):
    """No live session: GET pages redirect to the login, other requests get 401."""


class PageError(LeapadError):
    """A dashboard request that cannot be served; shown as an HTML page with its status."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


def get_context(request: Request) -> DashboardContext:
    """The app's dashboard context."""
    ctx: DashboardContext = request.app.state.dashboard
    return ctx


Ctx = Annotated[DashboardContext, Depends(get_context)]


def current_login(request: Request, ctx: Ctx) -> Login:
    """The request's live login; :class:`LoginRequiredError` otherwise."""
    login = ctx.sessions.get(request.cookies.get(COOKIE))
    if login is None:
        raise LoginRequiredError()
    return login


LoginDep = Annotated[Login, Depends(current_login)]


def equal_secrets(given: object, expected: str) -> bool:
    """Constant-time comparison; an empty expected secret matches nothing."""
    return bool(expected) and isinstance(given, str) and hmac.compare_digest(given.encode(), expected.encode())


async def checked_form(request: Request, login: LoginDep) -> Login:
    """A POST from a live session whose form carries that session's CSRF token."""
    form = await request.form()
    if not equal_secrets(form.get("csrf"), login.csrf):
        raise PageError(403, "the form's CSRF token is missing or stale: reload the page and try again")
    return login


CsrfDep = Annotated[Login, Depends(checked_form)]


def render(name: str, login: Login | None = None, status: int = 200, **values: Any) -> HTMLResponse:
    """A page from the package's templates (every value escaped)."""
    html = env.get_template(name).render(csrf=login.csrf if login else None, **values)
    return HTMLResponse(html, status_code=status)


async def login_required(request: Request, _exc: Exception) -> Response:
    """Redirect GETs to the login page; refuse the rest (the handler of :class:`LoginRequiredError`)."""
    if request.method == "GET":
        return RedirectResponse("/admin/login", status_code=303)
    return render("error.html", status=401, message="log in at /admin/login")


async def page_error(_request: Request, exc: Exception) -> Response:
    """The error as a page (the handler of :class:`PageError`)."""
    assert isinstance(exc, PageError)  # Starlette types every handler as one of Exception
    return render("error.html", status=exc.status, message=exc.message)
