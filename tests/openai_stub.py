"""A small OpenAI-compatible chat-completions server for tests, answering with scripted replies.

Each scripted entry is ``("reply", text)``, ``("status", code)``, ``("sleep", seconds, text)`` or
``("raw", json_text)``; when the script runs out the last entry repeats. Every request body is kept.
"""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


class OpenAIStub:
    """Runs on 127.0.0.1 on a free port; ``base_url`` ends in /v1 like a real endpoint."""

    def __init__(self, script: list[tuple]) -> None:
        self.script = list(script)
        self.requests: list[dict] = []
        self.headers: list[dict] = []
        stub = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):  # keep test output quiet
                pass

            def do_POST(self):
                body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))) or b"{}")
                stub.requests.append(body)
                stub.headers.append(dict(self.headers))
                entry = stub.script.pop(0) if len(stub.script) > 1 else stub.script[0]
                if self.path != "/v1/chat/completions":
                    return self._send(404, json.dumps({"error": "not found"}))
                kind = entry[0]
                if kind == "status":
                    return self._send(entry[1], json.dumps({"error": "scripted failure"}))
                if kind == "raw":
                    return self._send(200, entry[1])
                if kind == "sleep":
                    time.sleep(entry[1])
                    text = entry[2]
                else:
                    text = entry[1]
                payload = {"id": "x", "object": "chat.completion", "model": body.get("model"),
                           "choices": [{"index": 0, "finish_reason": "stop",
                                        "message": {"role": "assistant", "content": text}}]}
                self._send(200, json.dumps(payload))

            def _send(self, code, text):
                data = text.encode()
                try:
                    self.send_response(code)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):  # the client gave up (timeout tests)
                    pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.server.server_address[1]}/v1"

    def __enter__(self) -> OpenAIStub:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.server.shutdown()
        self.server.server_close()
