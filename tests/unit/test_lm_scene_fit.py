"""A scene too long for the language model's context loses its off-path road users, farthest first."""

from scenes import describe, obj

from leapad_service.learning.lm.scene_fit import fit_scene, off_path
from leapad_service.schemas import ObjectCategory


def words(text):
    return len(text.split())


def _scene():
    far = [obj(f"far{i}", 10.0 + 2 * i, lateral=8.0, lane="x_0", speed=0.0) for i in range(4)]
    return describe(obj("lead", 12.0, lane="e_0", speed=2.0),
                    obj("ped", 20.0, lateral=8.0, category=ObjectCategory.PEDESTRIAN, speed=0.0), *far, speed=5.0)


def test_a_scene_that_fits_is_left_as_it_is():
    scene = _scene()
    assert fit_scene(scene, words, 10_000) == (scene.text, 0)


def test_off_path_road_users_go_farthest_first_until_the_scene_fits():
    scene = _scene()
    spare = [o for o in scene.objects if off_path(o)]
    assert sorted(o.id for o in spare) == ["far0", "far1", "far2", "far3"]  # the leader and pedestrian stay
    per_object = (words(scene.text) - words(fit_scene(scene, words, 0)[0])) / 4
    text, left_out = fit_scene(scene, words, int(words(scene.text) - 1.5 * per_object))
    assert left_out == 2 and "far3" not in text and "far2" not in text and "far1" in text and "far0" in text
    assert "lead" in text and "ped" in text


def test_when_leaving_them_all_out_is_not_enough_the_shortest_text_comes_back():
    scene = _scene()
    text, left_out = fit_scene(scene, words, 1)
    assert left_out == 4 and words(text) > 1 and "lead" in text and "far" not in text
