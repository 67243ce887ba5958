"""The attention model's input: what it reads of each critical object."""

import json

import pytest
from scenes import describe, obj

from leapad_service.learning.features import (
    OBJECT_DIM,
    PATHS,
    RIGHTS_OF_WAY,
    Vocabulary,
    object_features,
    scene_tensors,
)
from leapad_service.learning.train import CHECKPOINT_VERSION, CheckpointError, load_checkpoint
from leapad_service.schemas import ConflictKind, JunctionFoe, PathRelation, RightOfWay, RouteContext


def _features(scene, oid):
    o = next(x for x in scene.objects if x.id == oid)
    return o, object_features(o, scene.ego.speed)


def test_the_path_relation_and_the_stopping_deceleration_are_read():
    far = describe(obj("c", 30.0, lane="e_0", speed=0.0), speed=8.0)
    near = describe(obj("c", 15.0, lane="e_0", speed=0.0), speed=8.0)
    o_far, f_far = _features(far, "c")
    o_near, f_near = _features(near, "c")
    assert len(f_far) == OBJECT_DIM
    assert o_far.path is PathRelation.LEADER
    start = OBJECT_DIM - 10 - len(PATHS) - 4
    assert f_far[start + PATHS.index(PathRelation.LEADER)] == 1.0
    # v^2 / (2 gap): braking for the nearer standing car needs more than twice as much
    assert f_near[-1] > 2 * f_far[-1] > 0
    assert f_far[-1] == pytest.approx(8.0**2 / (2 * o_far.gap) / 10.0, rel=1e-6)
    # standing still, nothing needs braking
    _, f_stand = _features(describe(obj("c", 15.0, lane="e_0", speed=0.0), speed=0.0), "c")
    assert f_stand[-1] == 0.0


def test_a_crossing_vehicle_carries_its_right_of_way_and_conflict_times():
    foe = JunctionFoe(foe_id="x", ego_lane=":J_0_0", foe_lane=":J_4_0", ego_distance=14.0, ego_exit=17.0,
                      foe_distance=14.0, foe_exit=17.0, ego_yields=True, foe_yields=False, ego_link="m",
                      foe_link="M")
    car = obj("x", 18.0, lateral=10.0, angle=180.0, speed=7.0, lane="n_0")
    scene = describe(car, foes=[foe], route=RouteContext(junction_distance=12.0, link_state="m"), speed=6.0)
    o, f = _features(scene, "x")
    assert o.path is PathRelation.CROSSING and o.conflict.kind is ConflictKind.CROSS
    flag = OBJECT_DIM - 10
    assert f[flag - 4 + RIGHTS_OF_WAY.index(RightOfWay.OTHER)] == 1.0  # the ego gives way
    assert f[flag] == 1.0
    assert f[flag + 1] == pytest.approx(14.0 / 60.0) and f[flag + 3] == pytest.approx(14.0 / 60.0)
    # both move towards the area: their arrival times are known, with their flags set
    assert 0.0 < f[flag + 5] < 1.0 and f[flag + 6] == 1.0
    assert 0.0 < f[flag + 7] < 1.0 and f[flag + 8] == 1.0
    # without a conflict the block is the neutral "far away, never" pattern
    _, lead = _features(describe(obj("c", 30.0, lane="e_0", speed=0.0), speed=8.0), "c")
    assert lead[flag] == 0.0 and lead[flag + 6] == 0.0 and lead[flag + 8] == 0.0


def test_scene_tensors_fill_the_structured_part_only_for_the_full_input():
    scene = describe(obj("c", 15.0, lane="e_0", speed=0.0), speed=8.0)
    vocab = Vocabulary.build([scene.caption])
    assert scene_tensors(scene, vocab, "full").objects[0, -1] > 0
    assert not scene_tensors(scene, vocab, "caption").objects.any()


def test_a_checkpoint_of_the_older_feature_layout_is_refused_with_a_clear_message(tmp_path):
    (tmp_path / "model.pt").write_bytes(b"")
    (tmp_path / "checkpoint.json").write_text(json.dumps({"version": CHECKPOINT_VERSION - 1,
                                                          "kind": "leapad-heuristic-net"}))
    with pytest.raises(CheckpointError, match="train it again"):
        load_checkpoint(tmp_path)
