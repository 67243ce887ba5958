"""The LLM backend against a real local OpenAI-compatible HTTP server with recorded replies."""

import pytest
from openai_stub import OpenAIStub
from scenes import EGO_LEN, describe, ego, obj

from leapad_service.chat_format.prompt import SYSTEM_PROMPT, ReplyFormatError, parse_reply, prompt_id
from leapad_service.config import LLMSettings, Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.decision.analytic.llm import LLMBackend, LLMError
from leapad_service.schemas import MetaAction, Observation, Perception, RouteContext

GOOD = "## Reasoning\nA car stands 8 m ahead in my lane, so I must brake.\n## Decision\nSTOP"
MALFORMED = "I think we should probably slow down a bit."
WRONG_ACTION = "## Reasoning\nTurn around.\n## Decision\nREVERSE"


def backend(stub, **kw):
    return LLMBackend(LLMSettings(base_url=stub.base_url, model="test-model", api_key="sk-test", retries=1,
                                  backoff_s=0.01, **kw))


def scene():
    return describe(obj("c", 10.0, lane="e_0", speed=0.0), speed=6.0)


def test_prompt_structure_and_a_good_reply():
    with OpenAIStub([("reply", GOOD)]) as stub:
        d = backend(stub).decide(scene())
    assert d.action is MetaAction.STOP and "brake" in d.reasoning
    assert (d.backend, d.model, d.prompt_id) == ("llm", "test-model", prompt_id())
    body = stub.requests[0]
    assert body["model"] == "test-model" and body["temperature"] == 0.0
    system, user = body["messages"]
    assert system["role"] == "system" and system["content"] == SYSTEM_PROMPT
    for part in ("# Task", "# Meta-actions", "# Traffic rules", "# Output format", "## Reasoning", "## Decision"):
        assert part in system["content"]
    assert user["role"] == "user" and user["content"] == scene().text and "Critical objects:" in user["content"]
    assert stub.headers[0]["Authorization"] == "Bearer sk-test"


def test_malformed_reply_gets_one_repair_request():
    with OpenAIStub([("reply", MALFORMED), ("reply", GOOD)]) as stub:
        d = backend(stub).decide(scene())
    assert d.action is MetaAction.STOP
    assert len(stub.requests) == 2
    repair = stub.requests[1]["messages"]
    assert [m["role"] for m in repair] == ["system", "user", "assistant", "user"]
    assert repair[2]["content"] == MALFORMED and "could not be used" in repair[3]["content"]


def test_still_malformed_after_repair_is_an_error():
    with OpenAIStub([("reply", MALFORMED), ("reply", WRONG_ACTION)]) as stub:
        with pytest.raises(LLMError, match="unparsable reply after one repair"):
            backend(stub).decide(scene())
    assert len(stub.requests) == 2


def test_server_errors_are_retried_with_backoff():
    with OpenAIStub([("status", 503), ("reply", GOOD)]) as stub:
        assert backend(stub).decide(scene()).action is MetaAction.STOP
    assert len(stub.requests) == 2
    with OpenAIStub([("status", 400)]) as stub:  # a client error is not retried
        with pytest.raises(LLMError, match="400"):
            backend(stub).decide(scene())
    assert len(stub.requests) == 1


def test_wrong_response_shape_fails_loudly():
    with OpenAIStub([("raw", '{"choices": []}')]) as stub:
        with pytest.raises(LLMError, match="not a chat completion"):
            backend(stub).decide(scene())


def _agent(stub, **llm):
    settings = Settings(analytic={"backend": "llm", "llm": {"base_url": stub.base_url, "retries": 1,
                                                            "backoff_s": 0.01, **llm}})
    return AnalyticAgent(settings)


def _obs():
    return Observation(time=0.0, step=0, ego=ego(6.0),
                       perception=Perception(objects=[obj("c", 10.0, lane="e_0", speed=0.0)],
                                             route=RouteContext(), ego_length=EGO_LEN))


def test_agent_falls_back_to_rules_and_records_why():
    with OpenAIStub([("reply", MALFORMED)]) as stub:
        d = _agent(stub).decide(_obs())
    assert d.backend == "rules" and d.action is MetaAction.STOP
    assert "unparsable" in d.fallback and d.scene is not None


def test_timeout_falls_back_after_retries():
    with OpenAIStub([("sleep", 1.0, GOOD)]) as stub:
        d = _agent(stub, timeout_s=0.2).decide(_obs())
    assert d.backend == "rules" and "timed out" in d.fallback.lower()
    assert len(stub.requests) == 2


def test_fallback_error_raises():
    with OpenAIStub([("status", 500)]) as stub:
        with pytest.raises(LLMError):
            _agent(stub, fallback="error").decide(_obs())


@pytest.mark.parametrize("text", ["", "## Decision\nAC", "## Reasoning\n\n## Decision\nAC",
                                  "## Reasoning\nok\n## Decision\nAC and then DC"])
def test_parser_is_strict(text):
    with pytest.raises(ReplyFormatError):
        parse_reply(text)


def test_parser_accepts_the_format():
    assert parse_reply("## Reasoning\nclear road\n## Decision\nac.\n") == ("clear road", MetaAction.AC)


def test_the_gate_escalates_to_an_llm_system_ii():
    from leapad_service.learning.gated import GatedAgent
    from leapad_service.schemas import Decision

    class Reckless:
        name, native_driver, perceives = "heuristic", False, True

        def decide_scene(self, s):
            return Decision(action=MetaAction.AC, scene=s, confidence=0.95, backend="heuristic")

        def reset(self, case):
            pass

        def close(self):
            pass

    with OpenAIStub([("reply", GOOD)]) as stub:
        settings = Settings(analytic={"backend": "llm", "llm": {"base_url": stub.base_url, "model": "test-model",
                                                                 "retries": 1, "backoff_s": 0.01}})
        gated = GatedAgent(Reckless(), settings)
        decision = gated.decide_scene(scene())  # a standing car 10 m ahead at 6 m/s: AC breaks the leader check
        gated.close()
    assert decision.escalated and decision.proposal is MetaAction.AC and "car c ahead in my path" in decision.escalation
    assert decision.backend == "llm" and decision.action is MetaAction.STOP and len(stub.requests) == 1
