"""Information parity between the teachers: the rules reasoner decides from the scene alone, and everything it
reads is rendered in the scene text D that an LLM teacher (and a language-model System I) reads."""

import ast
import copy
import enum
from pathlib import Path

import pytest
from pydantic import BaseModel
from scenes import describe, obj

import leapad_service.decision.analytic.rules as rules_module
from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.text import scene_text
from leapad_service.schemas import (
    JunctionFoe,
    LaneKind,
    ObjectCategory,
    PathCrossing,
    PerceivedLight,
    PerceivedStopSign,
    RouteContext,
)


class Recorder:
    """A read-only view of a model that notes every field read through it."""

    def __init__(self, model: BaseModel, seen: set[tuple[str, str]]) -> None:
        object.__setattr__(self, "_model", model)
        object.__setattr__(self, "_seen", seen)

    def __getattr__(self, name):
        model = object.__getattribute__(self, "_model")
        seen = object.__getattribute__(self, "_seen")
        if name in type(model).model_fields:
            seen.add((type(model).__name__, name))
        return _wrap(getattr(model, name), seen)

    def __setattr__(self, name, value):
        raise AssertionError(f"the reasoner wrote {name} into the scene")


def _wrap(value, seen):
    if isinstance(value, BaseModel):
        return Recorder(value, seen)
    if isinstance(value, list):
        return [_wrap(v, seen) for v in value]
    return value


def scenes():
    """Scenes that reach every rule: leaders, a junction conflict, pedestrians at a crossing, lights, a served
    stop sign, a standing vehicle to pass, a long wait."""
    crossing = PathCrossing(lane_id=":J_c0_0", distance=14.0, position=3.0, length=8.0, width=4.0, angle=0.0,
                            start=(12.0, -3.0), end=(12.0, 5.0), ego_link="m")
    foe = JunctionFoe(foe_id="x", ego_lane=":J_1_0", foe_lane=":J_5_0", ego_distance=16.0, ego_exit=19.0,
                      foe_distance=9.0, foe_exit=12.0, ego_yields=True, foe_yields=False, ego_link="m", foe_link="M")
    merge = foe.model_copy(update={"foe_id": "m", "merge": True, "foe_distance": 5.0, "foe_exit": 10.0})
    ped = obj("p", 12.0, lateral=0.6, category=ObjectCategory.PEDESTRIAN, kind=LaneKind.CROSSING, speed=0.0,
              lane=":J_c0_0")
    walker = obj("w", 14.0, lateral=-3.0, category=ObjectCategory.PEDESTRIAN, kind=LaneKind.CROSSING, speed=1.3,
                 angle=0.0, lane=":J_c0_0")
    cross = obj("x", 18.0, lateral=10.0, angle=180.0, speed=7.0, lane="n_0")
    merger = obj("m", 12.0, lateral=3.2, speed=5.0, lane="o_0")
    route = RouteContext(junction_distance=12.0, link_state="m", lanes_left=1, future_lanes=["f_0"])
    yield describe(ped, walker, cross, merger, route=route, speed=6.0, crossings=[crossing], foes=[foe, merge])
    yield describe(obj("lead", 15.0, lane="e_0", speed=3.0), lights=[PerceivedLight(id="tl", state="y", distance=25)],
                   speed=8.0)
    yield describe(stops=[PerceivedStopSign(id="s", distance=2.0, stopped=True)],
                   route=RouteContext(junction_distance=2.0, link_state="s"), speed=0.0)
    parked = describe(obj("parked", 7.0, lane="e_0", speed=0.0),
                      route=RouteContext(junction_distance=80.0, link_state="M", lanes_left=1, lane_change=-1),
                      speed=0.0, waiting=20.0)
    yield parked
    yield describe(ped, route=route, speed=0.0, crossings=[crossing], waiting=12.0)
    # oncoming in the ego's lane: inside a junction, and before one with a lane beside to leave it for
    towards = obj("o", 50.0, lane="e_0", angle=270.0, speed=7.7)
    yield describe(towards, route=RouteContext(in_junction=True, junction_exit=10.0, link_state="m"), speed=8.0)
    yield describe(towards, route=RouteContext(junction_distance=80.0, lanes_right=1, link_state="M"), speed=8.0)
    # a car standing alongside before a merge, long waited for
    beside = foe.model_copy(update={"foe_id": "a", "merge": True, "ego_distance": 14.0, "foe_distance": 11.0,
                                    "foe_exit": 16.0, "ego_link": "G", "foe_link": ""})
    yield describe(obj("a", 6.0, lateral=3.2, speed=0.0, lane="n_0"), foes=[beside],
                   route=RouteContext(junction_distance=1.0, link_state="G"), speed=0.0, waiting=9.0)


def reasoner():
    return RuleReasoner(RulesSettings(), v_max=8.3, stop_zone_m=4.0)


def _perturb(value, field_info):
    if isinstance(value, bool):
        return not value
    if isinstance(value, enum.Enum):
        return next(m for m in type(value) if m is not value)
    if isinstance(value, int | float):
        return value + 7.3 if isinstance(value, float) else value + 1
    if isinstance(value, str):
        return value + "x" if value else "G"
    if value is None:
        return 7.3
    if isinstance(value, BaseModel):
        return None  # a sub-model read for its presence; its own fields are checked one by one
    raise TypeError(f"cannot perturb {value!r}")


def _instances(model: BaseModel, name: str):
    """Every sub-model of ``model`` whose class is called ``name``."""
    if type(model).__name__ == name:
        yield model
    for field in type(model).model_fields:
        value = getattr(model, field)
        for v in value if isinstance(value, list) else [value]:
            if isinstance(v, BaseModel):
                yield from _instances(v, name)


def test_every_field_the_reasoner_reads_is_rendered_in_the_scene_text():
    checked = set()
    for scene in scenes():
        seen: set[tuple[str, str]] = set()
        reasoner().decide(Recorder(scene, seen))
        assert ("SceneDescription", "text") not in seen and ("SceneDescription", "caption") not in seen
        for model_name, field in sorted(seen):
            holder = next(_instances(scene, model_name))
            value = getattr(holder, field)
            if isinstance(value, list) or (isinstance(value, BaseModel)
                                           and type(holder).model_fields[field].default is not None):
                continue  # the objects list, the ego, the route: their own fields are checked one by one
            changed = False
            for i, _ in enumerate(_instances(scene, model_name)):
                twin = copy.deepcopy(scene)
                target = list(_instances(twin, model_name))[i]
                setattr(target, field, _perturb(getattr(target, field), None))
                if scene_text(twin) != scene_text(scene):
                    changed = True
                    break
            assert changed, f"the reasoner reads {model_name}.{field}, which the scene text D does not show"
            checked.add((model_name, field))
    # the test must have looked at the decisive fields
    assert {("Conflict", "right_of_way"), ("Conflict", "other_distance"), ("EgoState", "waiting_s"),
            ("CriticalObject", "gap"), ("RouteContext", "junction_distance"), ("RouteContext", "junction_exit"),
            ("RouteContext", "lanes_right")} <= checked


def test_the_reasoner_keeps_no_state_between_decisions():
    all_scenes = list(scenes())
    alone = [reasoner().decide(s) for s in all_scenes]
    r = reasoner()
    before = copy.deepcopy(vars(r))
    in_a_row = [r.decide(s) for s in reversed(all_scenes)][::-1]
    assert [d.model_dump() for d in alone] == [d.model_dump() for d in in_a_row]
    assert vars(r) == before


#: the rules reasoner's modules: the reasoner and the rules, kinematics and releases it is made of
REASONER = ("rules", "bounds", "vehicle_rules", "road_user_rules", "deadlock", "passing")


def test_the_reasoner_imports_nothing_that_could_see_the_simulation():
    imported = set()
    for name in REASONER:
        tree = ast.parse((Path(rules_module.__file__).parent / f"{name}.py").read_text())
        imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    own = {f"leapad_service.decision.analytic.{name}" for name in REASONER}
    allowed = {"__future__", "math", "dataclasses", "leapad_service.config", "leapad_service.schemas",
               "leapad_service.perception.text", "leapad_service.perception.relations"} | own
    assert imported <= allowed, imported - allowed
    assert own - {"leapad_service.decision.analytic.rules"} <= imported  # the list above names every module


@pytest.mark.parametrize("scene", list(scenes()), ids=lambda s: s.caption[:40])
def test_the_text_is_a_pure_function_of_the_structured_scene(scene):
    assert scene.text == scene_text(scene)
    assert scene.text.startswith("Critical objects:") and "Route:" in scene.text
