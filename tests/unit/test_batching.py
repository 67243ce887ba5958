"""The heuristic service's dynamic batching: requests in flight decided together, each getting its own answer."""

import asyncio

import pytest

from leapad_service.schemas import Decision, EgoState, MetaAction, SceneDescription
from leapad_service.services.batching import DecisionBatcher


def _scene(speed: float) -> SceneDescription:
    return SceneDescription(ego=EgoState(speed=speed, target_speed=speed), text=f"speed {speed}")


class _Model:
    """Decides AC below 5 m/s, DC above, and records the batches it was given."""

    def __init__(self, fail_on: float | None = None) -> None:
        self.batches: list[list[float]] = []
        self.fail_on = fail_on

    def __call__(self, scenes: list[SceneDescription]) -> list[Decision]:
        speeds = [s.ego.speed for s in scenes]
        self.batches.append(speeds)
        if self.fail_on in speeds:
            raise RuntimeError("model failed")
        return [Decision(action=MetaAction.AC if v < 5 else MetaAction.DC, reasoning=f"at {v}") for v in speeds]


async def _requests(batcher: DecisionBatcher, speeds: list[float]) -> list[Decision | BaseException]:
    return await asyncio.gather(*(batcher.decide(_scene(v)) for v in speeds), return_exceptions=True)


def test_requests_in_flight_are_decided_together_each_with_its_own_answer():
    model = _Model()
    batcher = DecisionBatcher(model, max_batch=8)
    speeds = [float(v) for v in range(20)]
    out = asyncio.run(_requests(batcher, speeds))
    assert [d.reasoning for d in out] == [f"at {v}" for v in speeds]  # each request its own scene's decision
    assert [len(b) for b in model.batches] == [8, 8, 4]  # never more than max_batch
    assert batcher.stats.decisions == 20 and batcher.stats.largest == 8 and batcher.stats.batches == 3


def test_a_lone_request_is_not_held_back_for_others():
    model = _Model()
    batcher = DecisionBatcher(model, max_batch=32)

    async def one_by_one():
        return [await batcher.decide(_scene(v)) for v in (1.0, 7.0, 2.0)]

    out = asyncio.run(one_by_one())
    assert [d.action for d in out] == [MetaAction.AC, MetaAction.DC, MetaAction.AC]
    assert model.batches == [[1.0], [7.0], [2.0]]


def test_a_failed_batch_fails_its_requests_and_the_next_batch_is_served():
    model = _Model(fail_on=3.0)
    batcher = DecisionBatcher(model, max_batch=4)

    async def scenario():
        first = await _requests(batcher, [1.0, 2.0, 3.0, 4.0])
        second = await _requests(batcher, [6.0])
        return first, second

    first, second = asyncio.run(scenario())
    assert all(isinstance(r, RuntimeError) for r in first)
    assert isinstance(second[0], Decision) and second[0].action is MetaAction.DC


def test_a_model_that_answers_the_wrong_number_of_decisions_is_an_error_not_a_shuffle():
    batcher = DecisionBatcher(lambda scenes: _Model()(scenes)[:-1], max_batch=4)
    out = asyncio.run(_requests(batcher, [1.0, 2.0]))
    assert all(isinstance(r, RuntimeError) and "2 scenes" in str(r) for r in out)


def test_a_bounded_wait_fills_a_batch_from_requests_that_come_later():
    model = _Model()
    batcher = DecisionBatcher(model, max_batch=8, wait_s=0.05)

    async def staggered():
        async def later(v, delay):
            await asyncio.sleep(delay)
            return await batcher.decide(_scene(v))
        return await asyncio.gather(later(1.0, 0.0), later(2.0, 0.01), later(3.0, 0.02))

    asyncio.run(staggered())
    assert model.batches == [[1.0, 2.0, 3.0]]


@pytest.mark.parametrize("max_batch, wait_s", [(0, 0.0), (4, -1.0)])
def test_nonsense_batch_settings_are_refused(max_batch, wait_s):
    with pytest.raises(ValueError, match="max_batch"):
        DecisionBatcher(_Model(), max_batch=max_batch, wait_s=wait_s)
