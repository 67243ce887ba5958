"""The services' hot endpoints answered in front of FastAPI: bounded bodies, clear errors, the rest untouched."""

from fastapi import FastAPI
from fastapi.testclient import TestClient

from leapad_service.schemas import EgoState
from leapad_service.services.fast_paths import BodyError, FastPaths, parse


def _client() -> TestClient:
    app = FastAPI()

    @app.get("/health")
    def health() -> dict[str, str]:
        return {"status": "ok"}

    async def echo(body: bytes) -> bytes:
        return parse(EgoState, body).model_dump_json().encode()

    async def broken(body: bytes) -> bytes:
        raise ZeroDivisionError("a bug")

    async def refuse(body: bytes) -> bytes:
        raise BodyError(409, "not now")

    return TestClient(FastPaths(app, {"/echo": echo, "/broken": broken, "/refuse": refuse}, limit=200),
                      raise_server_exceptions=False)


def test_a_hot_path_answers_and_the_rest_goes_to_fastapi():
    client = _client()
    reply = client.post("/echo", content=b'{"speed": 3.5}')
    assert reply.status_code == 200 and reply.headers["content-type"] == "application/json"
    assert reply.json()["speed"] == 3.5
    assert client.get("/health").json() == {"status": "ok"}
    assert client.get("/nowhere").status_code == 404


def test_bad_bodies_get_4xx_without_their_values():
    client = _client()
    bad = client.post("/echo", content=b'{"speed": "fast-secret"}')
    assert bad.status_code == 422 and "fast-secret" not in bad.text
    assert any("speed" in str(err["loc"]) for err in bad.json()["detail"])
    assert client.post("/echo", content=b"{not json").status_code == 422
    for number in (b"NaN", b"Infinity", b"-Infinity"):
        refused = client.post("/echo", content=b'{"speed": ' + number + b"}")
        assert refused.status_code == 422 and "finite" in refused.text
    assert client.post("/echo", content=b'{"speed": 1.0, "lane_id": "NaN"}').status_code == 200  # a string may
    assert client.post("/echo", content=b" " * 201).status_code == 413

    def chunks():  # no Content-Length: the limit holds while streaming
        for _ in range(10):
            yield b" " * 50

    assert client.post("/echo", content=chunks()).status_code == 413
    assert client.post("/refuse", content=b"{}").json() == {"detail": "not now"}


def test_a_handler_bug_is_a_500_without_its_message_and_another_method_a_405():
    client = _client()
    broken = client.post("/broken", content=b"{}")
    assert broken.status_code == 500 and "a bug" not in broken.text
    wrong = client.get("/echo")
    assert wrong.status_code == 405 and wrong.headers["allow"] == "POST"
