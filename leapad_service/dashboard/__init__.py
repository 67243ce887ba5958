"""The admin dashboard under /admin: its own router, Jinja templates and static files, its own error pages."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.responses import RedirectResponse
from fastapi.staticfiles import StaticFiles

from leapad_service.dashboard import auth, leaderboard_pages, memory_pages, run_pages
from leapad_service.dashboard.web import DashboardContext, LoginRequiredError, PageError, login_required, page_error

router = APIRouter(prefix="/admin", include_in_schema=False)
for _part in (auth, memory_pages, run_pages, leaderboard_pages):
    router.include_router(_part.router)


@router.get("")
def admin_root() -> RedirectResponse:
    """The dashboard starts at the memory table."""
    return RedirectResponse("/admin/memory", status_code=303)


def include_dashboard(app: FastAPI, ctx: DashboardContext) -> None:
    """Serve the dashboard from ``app``; its error handlers cover only its own exceptions."""
    app.state.dashboard = ctx
    app.mount("/admin/static", StaticFiles(directory=Path(__file__).parent / "static"), name="dashboard-static")
    app.include_router(router)
    app.add_exception_handler(LoginRequiredError, login_required)
    app.add_exception_handler(PageError, page_error)
