"""The error hierarchy under LeapadError (its families, the 404 mixin), and the failure kinds of unscored cases."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

import leapad_service
from leapad_service import errors
from leapad_service.config import Settings
from leapad_service.errors import BankError, LeapadError, NotFoundError, RunError
from leapad_service.evaluation.results import to_csv, to_markdown
from leapad_service.evaluation.runner import AgentBuildError, EpisodeTask, check_agent, failed_result, run_task
from leapad_service.evaluation.summary import summarize
from leapad_service.memory.bank import SampleNotFoundError
from leapad_service.memory.filters import FilterError
from leapad_service.schemas import CaseResult, CaseStatus, FailureKind
from leapad_service.sim.case import CaseError

PACKAGE = Path(leapad_service.__file__).parent


def _exception_classes() -> dict[str, list[str]]:
    """name -> base names of every class in the package that derives from an exception (by its bases' names)."""
    found: dict[str, list[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef):
                bases = [ast.unparse(b) for b in node.bases]
                if any(re.search(r"(Error|Exception)$", b) for b in bases):
                    found[node.name] = bases
    return found


def test_every_project_exception_derives_from_leapad_error():
    classes = _exception_classes()
    assert len(classes) >= 26, sorted(classes)
    for name, bases in classes.items():
        if name == "LeapadError":
            continue
        # directly, or through another project error (which is itself checked here)
        assert "LeapadError" in bases or any(b in classes for b in bases), (name, bases)


def test_the_documented_hierarchy_lists_exactly_the_package_errors():
    documented = set(re.findall(r"[├└]── (\w+)", errors.__doc__ or ""))
    assert documented == set(_exception_classes()) - {"LeapadError"}


def _documented_parents() -> dict[str, str]:
    """class -> the class the docstring's tree shows it under."""
    parents: dict[str, str] = {}
    stack = ["LeapadError"]  # stack[d]: the latest class at depth d
    for line in (errors.__doc__ or "").splitlines():
        if found := re.search(r"[├└]── (\w+)", line):
            depth = found.start() // 4  # "    ├── " is depth 1, "    │   ├── " depth 2
            del stack[depth:]
            parents[found.group(1)] = stack[-1]
            stack.append(found.group(1))
    return parents


def test_each_class_derives_from_the_class_it_is_documented_under():
    classes = _exception_classes()
    for name, parent in _documented_parents().items():
        assert parent in classes[name], (name, parent, classes[name])


FAMILIES = {"AgentError", "AuthError", "BankError", "CaseError", "ModelError", "RunError", "ServiceError"}


def test_errors_are_grouped_in_families_not_flat():
    # there were 26 directly under LeapadError (issue 30); besides the families only the 404 mixin and the
    # dashboard's page error (it carries its own status)
    top = {name for name, parent in _documented_parents().items() if parent == "LeapadError"}
    assert top - FAMILIES <= {"NotFoundError", "PageError"}, sorted(top)


def test_a_family_adds_no_builtin_base():
    # so ``except RuntimeError`` never starts catching a FilterError because both are bank errors
    families = [c for c in vars(errors).values() if isinstance(c, type) and issubclass(c, LeapadError)]
    assert {c.__name__ for c in families} >= FAMILIES - {"CaseError"} | {"NotFoundError"}
    for family in families:
        assert family is LeapadError or family.__bases__ == (LeapadError,), family
    assert issubclass(CaseError, ValueError)  # the case family: every member was a ValueError already
    assert not issubclass(FilterError, RuntimeError) and issubclass(FilterError, BankError)


def test_not_found_errors_read_as_their_message():
    from leapad_service.api.runs import RunNotFoundError

    missing = SampleNotFoundError("no memory sample 7")
    assert str(missing) == "no memory sample 7"  # a KeyError's own str() would quote it
    assert all(isinstance(missing, c) for c in (BankError, NotFoundError, KeyError, RuntimeError))
    assert all(isinstance(RunNotFoundError("no run x"), c) for c in (RunError, NotFoundError, KeyError))
    assert str(NotFoundError("a", "b")) == "('a', 'b')"


def test_errors_keep_their_builtin_bases():
    assert issubclass(CaseError, ValueError) and issubclass(CaseError, LeapadError)
    assert issubclass(SampleNotFoundError, KeyError) and issubclass(SampleNotFoundError, LeapadError)
    assert issubclass(AgentBuildError, RuntimeError)
    with pytest.raises(ValueError):  # an existing ``except ValueError`` still catches it
        raise CaseError("x")


def test_errors_module_imports_nothing_from_the_package():
    tree = ast.parse(Path(errors.__file__).read_text())
    imported = [ast.unparse(n) for n in ast.walk(tree) if isinstance(n, ast.Import | ast.ImportFrom)]
    assert not [i for i in imported if "leapad_service" in i], imported


def test_a_missing_case_fails_as_a_case_error(tmp_path):
    out = run_task(EpisodeTask(case=str(tmp_path / "absent.sumocfg"), agent="idle", seed=1))
    assert out.result.status is CaseStatus.FAILED
    assert out.result.failure_kind is FailureKind.CASE_ERROR


def test_an_agent_that_cannot_be_built_fails_as_agent(constructed_cases):
    out = run_task(EpisodeTask(case=str(constructed_cases["clean"]), agent="no-such-agent", seed=1))
    assert out.result.failure_kind is FailureKind.AGENT
    assert "no-such-agent" in out.result.error
    with pytest.raises(AgentBuildError):
        check_agent("no-such-agent", Settings())


def test_failure_kind_is_shown_in_csv_and_markdown():
    task = EpisodeTask(case="a/b.sumocfg", agent="idle", seed=3)
    failed = failed_result(task, "crashed: ZeroDivisionError", FailureKind.CRASHED)
    scored = CaseResult(case="c.sumocfg", case_id="c", agent="idle", seed=3, status=CaseStatus.SCORED)
    assert scored.failure_kind is None
    csv_text = to_csv([failed, scored])
    header, row_failed, row_scored = csv_text.splitlines()
    assert header.endswith("failure_kind,error")
    assert row_failed.endswith("crashed,crashed: ZeroDivisionError")
    assert row_scored.endswith(",,")
    md = to_markdown([failed, scored], summarize([failed, scored]), "idle")
    assert "| failed (crashed) |" in md and "| scored |" in md
    # the kind survives the results.json round trip
    assert CaseResult.model_validate(failed.model_dump(mode="json", by_alias=True)).failure_kind is FailureKind.CRASHED
