"""The API answers the project errors a route lets through in one place (api.errors, issue 30): a missing thing
is 404 with its message, whichever route asked, and no route maps a project error to a status by hand."""

import ast

from fastapi.testclient import TestClient
from repo_paths import ROOT

from leapad_service.api.app import create_app
from leapad_service.api.errors import STATUS
from leapad_service.config import Settings
from leapad_service.errors import LeapadError, NotFoundError

KEY = {"X-API-Key": "secret-key"}


def _api(tmp_path) -> TestClient:
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue_path": str(tmp_path / "q.db")},
                        api={"api_key": "secret-key", "runs_dir": str(tmp_path / "runs"), "case_roots": [str(tmp_path)],
                             "uploads_dir": str(tmp_path / "uploads")})
    return TestClient(create_app(settings), headers=KEY)


def test_a_missing_thing_is_404_with_its_message(tmp_path):
    api = _api(tmp_path)
    for method, path, kwargs, detail in [
        ("get", "/v1/memory/999", {}, "no memory sample 999"),
        ("patch", "/v1/memory/999", {"json": {"reasoning": "x"}}, "no memory sample 999"),
        ("delete", "/v1/memory/999", {}, "no memory sample 999"),
        ("get", "/v1/runs/nope", {}, "no run nope"),
        ("post", "/v1/runs/nope/stop", {}, "no run nope"),
        ("get", "/v1/runs/nope/results", {}, "no run nope"),
        ("get", "/v1/runs/nope/frames", {"params": {"case": "a"}}, "no run nope"),
        ("get", "/v1/jobs/nope", {}, "no job nope"),
    ]:
        r = getattr(api, method)(path, **kwargs)
        assert (r.status_code, r.json()) == (404, {"detail": detail}), (path, r.text)
        assert r.headers["x-content-type-options"] == "nosniff"  # the security headers as on any answer


def test_the_status_table_is_of_project_errors_with_not_found_first():
    assert all(issubclass(cls, LeapadError) for cls, _, _ in STATUS)
    assert STATUS[0][:2] == (NotFoundError, 404)
    assert len({cls for cls, _, _ in STATUS}) == len(STATUS)  # one answer per class


def test_no_route_maps_a_project_error_to_a_status_by_hand():
    for path in sorted((ROOT / "leapad_service" / "api" / "routes").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ExceptHandler):
                caught = ast.unparse(node.type) if node.type else ""
                raised = [ast.unparse(n.exc) for n in ast.walk(node) if isinstance(n, ast.Raise) and n.exc]
                # health's readiness catches everything (503): that is what it is about, not a project error
                if caught != "Exception":
                    assert not any("HTTPException" in r for r in raised), (path.name, caught, raised)
