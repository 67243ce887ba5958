"""The loop's HTTP client for the services: one keep-alive connection per service, JSON POSTs.

Built on the standard library's ``http.client`` because it writes a request's headers and body in one
``send``: httpx writes them in two, and on a loaded machine each extra write can hand the CPU to the
service before the body has left (benchmarks/services.py measured about 3 ms per call with httpx against
0.6 ms here). The bodies are the loop's pydantic models, serialised and validated by the caller.
"""

from __future__ import annotations

import http.client
from urllib.parse import urlsplit

from leapad_service.errors import ServiceError

#: the errors a call can raise: transport failures and timeouts (OSError), protocol errors, bad replies
CallError = (OSError, http.client.HTTPException)

#: what a keep-alive connection the service has closed looks like on the next request
_STALE = (http.client.RemoteDisconnected, BrokenPipeError, ConnectionResetError)
_HEADERS = {"Content-Type": "application/json", "Accept": "application/json"}


class ServiceReplyError(ServiceError, http.client.HTTPException):
    """The service answered with an error status, or with a body larger than allowed."""


class JsonConnection:
    """A keep-alive connection to one service; not thread-safe (one episode loop uses it at a time)."""

    def __init__(self, base_url: str, timeout_s: float, max_reply_bytes: int) -> None:
        parts = urlsplit(base_url)
        if parts.scheme not in ("http", "https") or not parts.hostname:
            raise ValueError(f"a service URL must be http(s)://host[:port][/prefix], not {base_url!r}")
        self._factory = http.client.HTTPSConnection if parts.scheme == "https" else http.client.HTTPConnection
        self._host, self._port = parts.hostname, parts.port
        self._prefix = parts.path.rstrip("/")
        self.timeout_s = timeout_s
        self.max_reply_bytes = max_reply_bytes
        self._conn: http.client.HTTPConnection | None = None

    def close(self) -> None:
        """Drop the connection (the next call opens a new one)."""
        if self._conn is not None:
            self._conn.close()
            self._conn = None

    def post(self, path: str, body: bytes) -> bytes:
        """POST ``body`` to ``path``; returns the reply body of a 2xx answer.

        A keep-alive connection the service closed meanwhile is reopened once; any other failure raises
        one of :data:`CallError` and leaves no half-read connection behind.
        """
        reused = self._conn is not None
        try:
            return self._once(path, body)
        except _STALE:
            if not reused:
                raise
        return self._once(path, body)  # the idle connection had been closed by the service: once more

    def _once(self, path: str, body: bytes) -> bytes:
        if self._conn is None:
            self._conn = self._factory(self._host, self._port, timeout=self.timeout_s)
        try:
            self._conn.request("POST", self._prefix + path, body, _HEADERS)
            reply = self._conn.getresponse()
            data = self._read(reply)
        except BaseException:
            self.close()
            raise
        if reply.will_close:
            self.close()
        if not 200 <= reply.status < 300:
            raise ServiceReplyError(f"HTTP {reply.status}: {data[:120]!r}")
        return data

    def _read(self, reply: http.client.HTTPResponse) -> bytes:
        declared = reply.getheader("Content-Length")
        if declared is not None and declared.isdigit() and int(declared) > self.max_reply_bytes:
            raise ServiceReplyError(f"reply of {declared} bytes is over the limit of {self.max_reply_bytes}")
        data = reply.read(self.max_reply_bytes + 1)
        if len(data) > self.max_reply_bytes:
            raise ServiceReplyError(f"reply is over the limit of {self.max_reply_bytes} bytes")
        return data
