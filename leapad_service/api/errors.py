"""The project errors a route lets through, answered in one place: each with its status and its message.

A route raises (or lets through) the error the layer below raised; :func:`add_error_handlers` maps it here,
so no route turns a project error into an ``HTTPException`` by hand. Starlette picks the handler of the most
specific class in the error's MRO, so a subclass may answer otherwise than its family (a bundle that exists
already: 409, any other bundle error: 422). A project error not listed stays a 500, as it was.
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable

from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse

from leapad_service.api.cases import BundleExistsError
from leapad_service.api.runs import RunFilesError
from leapad_service.chat_format.records import ImportFormatError
from leapad_service.errors import LeapadError, NotFoundError
from leapad_service.memory.filters import FilterError
from leapad_service.pipelines.experiment_setup import MissingModelError
from leapad_service.sim.case import CaseError

#: what is shown of an import's error: the line it names and why, never the whole (maybe huge) line
MAX_IMPORT_ECHO = 500

#: (error, status, its detail): the API's answer to each project error a route lets through
STATUS: list[tuple[type[LeapadError], int, Callable[[LeapadError], str]]] = [
    (NotFoundError, 404, str),          # no such sample, run, job, frames
    (CaseError, 422, str),              # a case reference outside the roots, a bundle that is not a case
    (BundleExistsError, 409, str),      # ... but a bundle of that name exists
    (RunFilesError, 409, str),          # a run's results or frame log is damaged
    (FilterError, 422, str),            # a query parameter that makes no filter
    (MissingModelError, 422, str),      # an experiment, and the server has no System I model
    (ImportFormatError, 422, lambda exc: f"nothing imported: {str(exc)[:MAX_IMPORT_ECHO]}"),
]


#: what Starlette calls for an error it hands to a handler
Handler = Callable[[Request, Exception], Awaitable[JSONResponse]]


def _handler(status: int, detail: Callable[[LeapadError], str]) -> Handler:
    async def handle(_request: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, LeapadError)
        return JSONResponse({"detail": detail(exc)}, status_code=status)

    return handle


def add_error_handlers(app: FastAPI) -> None:
    """Answer the project errors of :data:`STATUS` with their status and ``{"detail": message}``."""
    for cls, status, detail in STATUS:
        app.add_exception_handler(cls, _handler(status, detail))
