"""Running a microservice with uvicorn, in one process or as ``--workers N`` processes.

uvicorn starts worker processes from an import string, so each worker builds its app from the
environment's settings (:func:`~leapad_service.config.get_settings`): the caller puts its command-line
overrides into ``LEAPAD_*`` variables first (:func:`export_overrides`).
"""

from __future__ import annotations

import gc
import os
from collections.abc import Callable

import uvicorn

from leapad_service.config import Settings, get_settings
from leapad_service.logs import setup_logging
from leapad_service.services.apps import analytic_app, heuristic_app, scene_app
from leapad_service.services.fast_paths import FastPaths

APPS = {"scene": scene_app, "analytic": analytic_app, "heuristic": heuristic_app}


def export_overrides(model: str | None = None, memory: str | None = None) -> None:
    """Hand the command line's choices to worker processes through the environment they inherit."""
    for name, value in (("LEAPAD_HEURISTIC__MODEL", model), ("LEAPAD_MEMORY__URL", memory)):
        if value is not None:
            os.environ[name] = value


def _built(factory: Callable[[Settings], FastPaths], settings: Settings) -> FastPaths:
    app = factory(settings)
    # what is built now (the app, a model and its memories) lives as long as the process: kept out of the
    # garbage collector's scans, which every burst of a decision's small objects would otherwise repeat
    gc.freeze()
    return app


def _worker_settings() -> Settings:
    # a worker process starts with logging unconfigured: the parent's set-up does not reach it
    settings = get_settings()
    setup_logging(settings.log_level, settings.log_format, settings.access_log)
    return settings


def scene_from_env() -> FastPaths:
    """The scene service of a worker process."""
    return _built(scene_app, _worker_settings())


def analytic_from_env() -> FastPaths:
    """The analytic service of a worker process."""
    return _built(analytic_app, _worker_settings())


def heuristic_from_env() -> FastPaths:
    """The heuristic service of a worker process."""
    return _built(heuristic_app, _worker_settings())


def serve(service: str, settings: Settings, host: str, port: int, workers: int) -> None:
    """Serve ``service`` until interrupted; uvloop and httptools are used when installed (uvicorn[standard])."""
    # log_config=None: uvicorn's records go through the package's logging set-up (text or JSON lines)
    if workers == 1:
        uvicorn.run(_built(APPS[service], settings), host=host, port=port, log_config=None, access_log=settings.access_log)
    else:
        uvicorn.run(f"{__name__}:{service}_from_env", factory=True, workers=workers, host=host, port=port,
                    log_config=None, access_log=settings.access_log)
