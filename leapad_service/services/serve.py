"""Running a microservice with uvicorn, in one process or as ``--workers N`` processes.

uvicorn starts worker processes from an import string, so each worker builds its app from the
environment's settings (:func:`~leapad_service.config.get_settings`): the caller puts its command-line
overrides into ``LEAPAD_*`` variables first (:func:`export_overrides`).
"""

from __future__ import annotations

import os

import uvicorn
from fastapi import FastAPI

from leapad_service.config import Settings, get_settings
from leapad_service.logs import setup_logging
from leapad_service.services.apps import analytic_app, heuristic_app, scene_app

APPS = {"scene": scene_app, "analytic": analytic_app, "heuristic": heuristic_app}


def export_overrides(model: str | None = None, memory: str | None = None) -> None:
    """Hand the command line's choices to worker processes through the environment they inherit."""
    for name, value in (("LEAPAD_HEURISTIC__MODEL", model), ("LEAPAD_MEMORY__URL", memory)):
        if value is not None:
            os.environ[name] = value


def _worker_settings() -> Settings:
    # a worker process starts with logging unconfigured: the parent's set-up does not reach it
    settings = get_settings()
    setup_logging(settings.log_level, settings.log_format, settings.access_log)
    return settings


def scene_from_env() -> FastAPI:
    """The scene service of a worker process."""
    return scene_app(_worker_settings())


def analytic_from_env() -> FastAPI:
    """The analytic service of a worker process."""
    return analytic_app(_worker_settings())


def heuristic_from_env() -> FastAPI:
    """The heuristic service of a worker process."""
    return heuristic_app(_worker_settings())


def serve(service: str, settings: Settings, host: str, port: int, workers: int) -> None:
    """Serve ``service`` until interrupted; uvloop and httptools are used when installed (uvicorn[standard])."""
    # log_config=None: uvicorn's records go through the package's logging set-up (text or JSON lines)
    if workers == 1:
        uvicorn.run(APPS[service](settings), host=host, port=port, log_config=None, access_log=settings.access_log)
    else:
        uvicorn.run(f"{__name__}:{service}_from_env", factory=True, workers=workers, host=host, port=port,
                    log_config=None, access_log=settings.access_log)
