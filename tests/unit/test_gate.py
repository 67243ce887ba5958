"""The gate between System I and System II: hard constraints veto only actions that keep or gain speed, a
low calibrated confidence escalates, and the gated agent records who decided and why."""

import numpy as np
import pytest

from leapad_service.config import GateSettings, RulesSettings, Settings
from leapad_service.decision.gate import cautious_enough, check, speed_after, stopping_distance
from leapad_service.learning.calibration import expected_calibration_error, fit_temperature, softmax
from leapad_service.learning.gated import GatedAgent
from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    Decision,
    EgoState,
    LaneRelation,
    MetaAction,
    Motion,
    ObjectCategory,
    PathRelation,
    RightOfWay,
    SceneDescription,
)

RULES, GATE = RulesSettings(), GateSettings()


def scene(*objects, speed=6.0, target=6.0):
    return SceneDescription(ego=EgoState(speed=speed, target_speed=target), objects=list(objects))


def light(distance, state="red"):
    return CriticalObject(id="tl", category=ObjectCategory.TRAFFIC_LIGHT, lane=LaneRelation.EGO_LANE,
                          distance=distance, gap=distance, motion=Motion.STOPPED, state=state)


def pedestrian(distance, cleared=False):
    conflict = Conflict(kind=ConflictKind.CROSS, ego_distance=distance, ego_exit=distance + 3,
                        other_distance=-1.0, other_exit=-0.5 if cleared else 2.0)
    return CriticalObject(id="p1", category=ObjectCategory.PEDESTRIAN, lane=LaneRelation.CROSSING, distance=distance,
                          motion=Motion.CROSSING, speed=1.2, path=PathRelation.ON_CROSSING, conflict=conflict)


def waiting_at_zebra(distance, right_of_way=RightOfWay.OTHER):
    conflict = Conflict(kind=ConflictKind.CROSS, ego_distance=distance, ego_exit=distance + 3, other_distance=1.0,
                        other_exit=4.0, right_of_way=right_of_way, ego_link="m")
    return CriticalObject(id="p2", category=ObjectCategory.PEDESTRIAN, lane=LaneRelation.SIDEWALK,
                          distance=distance + 1, motion=Motion.STOPPED, speed=0.0, path=PathRelation.TO_CROSSING,
                          conflict=conflict)


def leader(gap, speed=0.0, ttc=None):
    return CriticalObject(id="c1", category=ObjectCategory.CAR, lane=LaneRelation.EGO_LANE, distance=gap + 4.5,
                          gap=gap, motion=Motion.STOPPED if speed == 0 else Motion.RECEDING, speed=speed,
                          path=PathRelation.LEADER, ttc=ttc)


def test_stopping_distance_and_the_speed_an_action_leaves():
    assert stopping_distance(0.0, RULES) == 0.0
    assert stopping_distance(5.0, RULES) == pytest.approx(5.0 * 1.0 + 25.0 / 5.0)
    s = scene(speed=6.0, target=5.0)
    assert speed_after(MetaAction.AC, s, 8.3) == 6.0  # still faster than the new target 6.0: its speed
    assert speed_after(MetaAction.AC, scene(speed=3.0, target=5.0), 8.3) == 6.0
    assert speed_after(MetaAction.STOP, s, 8.3) == 0.0


@pytest.mark.parametrize("obj, why", [
    (light(8.0), "red light tl"),
    (pedestrian(9.0), "pedestrian p1 on a crossing of my path"),
    (leader(6.0), "car c1 ahead in my path"),
    (waiting_at_zebra(9.0), "pedestrian p2 about to cross my path where they have the right of way"),
    (light(30.0, "yellow"), "yellow light tl 30.0 m ahead, where a comfortable stop is still possible"),
])
def test_a_hard_constraint_within_stopping_distance_escalates_keeping_speed_but_never_slowing(obj, why):
    s = scene(obj)
    for pressing in (MetaAction.AC, MetaAction.IDLE):
        verdict = check(pressing, 0.99, s, RULES, GATE, 8.3)
        assert verdict.escalate and any(why in r for r in verdict.reasons), verdict
    for slowing in (MetaAction.DC, MetaAction.STOP):
        assert not check(slowing, 0.99, s, RULES, GATE, 8.3).escalate


def test_constraints_far_enough_away_or_not_binding_pass():
    assert not check(MetaAction.AC, 0.99, scene(light(60.0)), RULES, GATE, 8.3).escalate
    assert not check(MetaAction.AC, 0.99, scene(light(8.0, "green")), RULES, GATE, 8.3).escalate
    assert not check(MetaAction.AC, 0.99, scene(pedestrian(9.0, cleared=True)), RULES, GATE, 8.3).escalate
    # at the kerb of a crossing that is not theirs now (the ego's green): the rules pass them slowly
    assert not check(MetaAction.IDLE, 0.99, scene(waiting_at_zebra(9.0, RightOfWay.EGO)), RULES, GATE, 8.3).escalate
    assert not check(MetaAction.AC, 0.99, scene(waiting_at_zebra(30.0)), RULES, GATE, 8.3).escalate
    # too close to stop comfortably from 6 m/s (7.2 m needed): the rules drive on through the yellow too
    assert not check(MetaAction.IDLE, 0.99, scene(light(5.0, "yellow")), RULES, GATE, 8.3).escalate
    # a leader driving away at the ego's speed needs no more room than the standstill gap
    assert not check(MetaAction.IDLE, 0.99, scene(leader(12.0, speed=6.0)), RULES, GATE, 8.3).escalate
    assert not check(MetaAction.AC, 0.99, scene(), RULES, GATE, 8.3).escalate


def test_a_short_time_to_collision_escalates():
    verdict = check(MetaAction.IDLE, 0.99, scene(leader(40.0, speed=4.0, ttc=1.5)), RULES, GATE, 8.3)
    assert any("time to collision with car c1 1.5 s" in r for r in verdict.reasons)


def test_low_confidence_escalates_and_no_distribution_checks_constraints_only():
    verdict = check(MetaAction.AC, 0.41, scene(), RULES, GATE, 8.3)
    assert verdict.reasons == ("System I's confidence 0.41 is under 0.6",)
    assert not check(MetaAction.AC, None, scene(), RULES, GATE, 8.3).escalate
    assert not check(MetaAction.AC, 0.41, scene(), RULES, GateSettings(min_confidence=0.4), 8.3).escalate


def junction_car(ego_distance, other_time, right_of_way=RightOfWay.OTHER):
    conflict = Conflict(kind=ConflictKind.CROSS, ego_distance=ego_distance, ego_exit=ego_distance + 8.0,
                        other_distance=other_time * 13.9, other_exit=other_time * 13.9 + 8.0, ego_time=1.0,
                        other_time=other_time, right_of_way=right_of_way, ego_link="g", other_link="G")
    return CriticalObject(id="c2", category=ObjectCategory.CAR, lane=LaneRelation.CROSSING, distance=30.0,
                          motion=Motion.APPROACHING, speed=13.9, path=PathRelation.CROSSING, conflict=conflict)


def test_a_junction_foe_with_the_right_of_way_arriving_with_the_ego_escalates():
    # at 8 m/s the ego is in the area from 1.9 s to 3.4 s: a car with priority arriving at 2.0 s overlaps
    verdict = check(IDLE, 0.99, scene(junction_car(15.0, 2.0), speed=8.0, target=8.0), RULES, GATE, 8.3)
    assert any("car c2 has the right of way where our paths meet 15.0 m ahead" in r for r in verdict.reasons)
    assert not check(IDLE, 0.99, scene(junction_car(15.0, 6.0), speed=8.0, target=8.0), RULES, GATE, 8.3).escalate
    ours = junction_car(15.0, 2.0, right_of_way=RightOfWay.EGO)
    assert not check(IDLE, 0.99, scene(ours, speed=8.0, target=8.0), RULES, GATE, 8.3).escalate
    assert not check(DC, 0.99, scene(junction_car(15.0, 2.0), speed=8.0, target=8.0), RULES, GATE, 8.3).escalate


AC, IDLE, DC, STOP = MetaAction.AC, MetaAction.IDLE, MetaAction.DC, MetaAction.STOP


def test_doubt_between_two_safe_speeds_is_not_doubt_about_braking():
    torn = {AC: 0.48, IDLE: 0.47, DC: 0.04, STOP: 0.01}
    assert cautious_enough(IDLE, torn) == pytest.approx(0.95)
    assert cautious_enough(AC, torn) == pytest.approx(0.48)
    assert cautious_enough(STOP, torn) == pytest.approx(1.0)
    assert cautious_enough(MetaAction.LCL, {**torn, MetaAction.LCL: 0.3}) == pytest.approx(0.3)
    assert not check(IDLE, 0.48, scene(), RULES, GATE, 8.3, torn).escalate  # the max alone, 0.48, would escalate
    brake = {AC: 0.1, IDLE: 0.45, DC: 0.4, STOP: 0.05}
    verdict = check(IDLE, 0.45, scene(), RULES, GATE, 8.3, brake)
    assert verdict.reasons == ("System I's confidence that nothing more cautious than IDLE is called for, 0.55, "
                               "is under 0.6",)
    # the old reading, the probability of the proposed action, where asked for
    assert check(IDLE, 0.48, scene(), RULES, GateSettings(doubt="action"), 8.3, torn).escalate


def test_doubt_about_waiting_on_is_escalated_once_the_ego_has_waited_the_patience():
    torn = {AC: 0.38, IDLE: 0.0, DC: 0.0, STOP: 0.62}
    standing = scene(light(2.0), speed=0.0, target=0.0)  # a red light: the wait itself is explained
    assert not check(STOP, 0.62, standing, RULES, GATE, 8.3, torn).escalate  # a STOP passes while moving on
    standing.ego.waiting_s = RULES.patience_s
    verdict = check(STOP, 0.62, standing, RULES, GateSettings(min_confidence=0.7), 8.3, torn)
    assert verdict.reasons == ("System I's confidence that waiting longer is called for, after 8 s, 0.62, is "
                               "under 0.7",)
    assert not check(STOP, 0.62, standing, RULES, GATE, 8.3, torn).escalate  # sure enough at 0.6


def test_a_long_wait_the_scene_does_not_explain_is_escalated_however_sure_system_i_is():
    sure = {AC: 0.01, IDLE: 0.0, DC: 0.01, STOP: 0.98}
    bare = scene(waiting_at_zebra(6.0, RightOfWay.EGO), speed=0.0, target=0.0)
    bare.ego.waiting_s = RULES.patience_s - 1.0
    assert not check(STOP, 0.98, bare, RULES, GATE, 8.3, sure).escalate  # not yet the patience
    bare.ego.waiting_s = 20.0
    verdict = check(STOP, 0.98, bare, RULES, GATE, 8.3, sure)
    assert verdict.reasons == ("I have waited 20 s with no red light, stop sign or standing queue ahead to explain "
                               "it",)
    assert check(DC, 0.98, bare, RULES, GATE, 8.3, sure).escalate
    for reason in (light(2.0), light(2.0, "yellow"), leader(2.0)):
        explained = scene(reason, speed=0.0, target=0.0)
        explained.ego.waiting_s = 20.0
        assert not check(STOP, 0.98, explained, RULES, GATE, 8.3, sure).escalate, reason.category
    moving_on = scene(leader(2.0, speed=3.0), speed=0.0, target=0.0)
    moving_on.ego.waiting_s = 20.0
    assert check(STOP, 0.98, moving_on, RULES, GATE, 8.3, sure).escalate  # the leader drives off: no queue
    # System II said 1 s ago that the wait goes on: asked again only gate.wait_recheck_s (2 s) after that
    assert not check(STOP, 0.98, bare, RULES, GATE, 8.3, sure, wait_confirmed_s=19.0).escalate
    assert check(STOP, 0.98, bare, RULES, GATE, 8.3, sure, wait_confirmed_s=18.0).escalate


def test_the_gated_agent_asks_system_ii_again_about_a_confirmed_wait_only_after_the_recheck_time():
    crossing = scene(pedestrian(4.0), speed=0.0, target=0.0)  # someone on the crossing: the rules wait too
    proposal = Decision(action=STOP, scene=crossing, confidence=0.98, action_probs={STOP: 0.98, AC: 0.02},
                        backend="heuristic")
    agent = GatedAgent(_Proposer(proposal), Settings())
    asked = []
    for waited in (10.0, 10.5, 11.5, 12.0, 12.5, 3.0):
        crossing.ego.waiting_s = waited
        decision = agent.decide_scene(crossing)
        asked.append(decision.escalated)
        if decision.escalated:
            assert decision.action in (DC, STOP) and "I have waited" in decision.escalation
    assert asked == [True, False, False, True, False, False]  # 3 s: a new wait, not yet the patience


class _Proposer:
    name, native_driver, perceives = "heuristic", False, True

    def __init__(self, decision):
        self.decision, self.resets, self.closed = decision, 0, False

    def decide(self, observation):
        return self.decision.model_copy()

    def decide_scene(self, s):
        return self.decision.model_copy()

    def reset(self, case):
        self.resets += 1

    def close(self):
        self.closed = True


def test_the_gated_agent_hands_a_failing_proposal_to_the_analytic_process_and_records_why():
    red = scene(light(8.0))
    proposal = Decision(action=MetaAction.AC, scene=red, confidence=0.97, memories=[4, 9], backend="heuristic")
    agent = GatedAgent(_Proposer(proposal), Settings())
    decision = agent.decide_scene(red)
    assert decision.escalated and decision.proposal is MetaAction.AC
    assert decision.action in (MetaAction.DC, MetaAction.STOP)  # the rules stop for the red light
    assert "red light tl" in decision.escalation and decision.reasoning.startswith("Escalated to System II")
    assert decision.backend != "heuristic" and decision.memories == [4, 9] and decision.confidence == 0.97
    assert agent.name == "heuristic"


def test_the_gated_agent_passes_a_confident_safe_proposal_and_a_fallback_through():
    calm = scene()
    proposal = Decision(action=MetaAction.AC, scene=calm, confidence=0.9, backend="heuristic")
    agent = GatedAgent(_Proposer(proposal), Settings())
    assert agent.decide_scene(calm) == proposal
    fallback = Decision(action=MetaAction.AC, scene=scene(light(8.0)), fallback="unparsable reply", backend="rules")
    assert not GatedAgent(_Proposer(fallback), Settings()).decide_scene(calm).escalated


def test_temperature_scaling_fits_an_overconfident_model():
    rng = np.random.default_rng(0)
    labels = rng.integers(0, 4, 2000)
    logits = rng.normal(size=(2000, 4))
    logits[np.arange(2000), labels] += 1.0  # right about half the time...
    logits *= 6.0  # ...but nearly certain every time
    t = fit_temperature(logits, labels)
    assert t > 2.0
    assert expected_calibration_error(logits, labels, t) < expected_calibration_error(logits, labels) / 3
    assert softmax(np.zeros(4)).tolist() == [0.25] * 4
    assert fit_temperature(np.zeros((0, 4)), np.zeros(0, dtype=int)) == 1.0


@pytest.mark.parametrize("value", [float("nan"), -1.0, "soon"])
def test_a_recheck_time_that_is_not_a_non_negative_number_is_refused(value):
    with pytest.raises(ValueError, match="wait_recheck_s"):
        GateSettings(wait_recheck_s=value)
