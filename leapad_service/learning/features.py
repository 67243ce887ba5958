"""Turning a scene description (and retrieved memories) into the Heuristic Process's input tensors.

The lightweight model reads the structured scene D (its critical objects with their four attributes, the ego
state and route context) plus the compressed caption's words, through a vocabulary the project builds from
its own memory bank. Pure numpy: the same code serves training and the 2 Hz decision path.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from leapad_service.schemas import (
    Conflict,
    CriticalObject,
    LaneRelation,
    Manoeuvre,
    MetaAction,
    Motion,
    ObjectCategory,
    PathRelation,
    RightOfWay,
    SceneDescription,
)

#: the Heuristic Process's output vocabulary (the paper's four meta-actions)
ACTIONS = [MetaAction.AC, MetaAction.DC, MetaAction.IDLE, MetaAction.STOP]
ACTION_INDEX = {a: i for i, a in enumerate(ACTIONS)}
MAX_OBJECTS = 12
MAX_TOKENS = 48
MAX_TEXT_TOKENS = 192
#: what the attention model reads of a scene: the structured scene plus the caption's words (``full``), the
#: caption's words alone, or the words and numbers of the scene text D alone
INPUTS = ("full", "caption", "text")
CATEGORIES = list(ObjectCategory)
LANES = list(LaneRelation)
MOTIONS = list(Motion)
COLOURS = ["red", "yellow", "green", "off"]
MANOEUVRES = list(Manoeuvre)
PATHS = list(PathRelation)
RIGHTS_OF_WAY = list(RightOfWay)
LINK_STATES = ["M", "m", "=", "s", "w", "G", "g", "r", "y", "o", "O", "Z", ""]
DIST_SCALE = 60.0  # [m] distances are fed divided by this
SPEED_SCALE = 14.0  # [m/s]
TTC_CAP = 10.0  # [s]
DECEL_CAP = 10.0  # [m/s^2] the deceleration needed to stop before an object is fed divided by this
#: the least room the stopping deceleration is computed for, so that a standing ego at the line stays finite [m]
_MIN_ROOM = 0.5

OBJECT_DIM = len(CATEGORIES) + len(LANES) + len(MOTIONS) + len(COLOURS) + 9 + len(PATHS) + len(RIGHTS_OF_WAY) + 10
EGO_DIM = 5 + len(MANOEUVRES) + len(LINK_STATES) + 2
_TOKEN = re.compile(r"[a-z]+|\d+")


def _one_hot(values: Sequence[object], value: object) -> list[float]:
    return [1.0 if v == value else 0.0 for v in values]


def object_features(obj: CriticalObject, ego_speed: float = 0.0) -> list[float]:
    """Category, lane, motion, light colour, then scaled distance, box, speed, gap, closing speed and TTC; how its
    path meets the ego's, who has the right of way and where and when each reaches the conflict area; and the
    deceleration the ego needs to stop before it. These are what the Analytic Process decides from (the path
    relation, the conflict times, whether a comfortable stop is still possible), so the student reads them
    too instead of inferring them from distances alone."""
    box = obj.box
    gap = obj.gap if obj.gap is not None else DIST_SCALE
    ttc = min(obj.ttc, TTC_CAP) if obj.ttc is not None else TTC_CAP
    c = obj.conflict
    room = obj.gap if obj.gap is not None else (c.ego_distance if c is not None else obj.distance)
    decel = ego_speed * ego_speed / (2.0 * max(room, _MIN_ROOM))
    return [
        *_one_hot(CATEGORIES, obj.category), *_one_hot(LANES, obj.lane), *_one_hot(MOTIONS, obj.motion),
        *_one_hot(COLOURS, obj.state),
        obj.distance / DIST_SCALE,
        (box.x if box else obj.distance) / DIST_SCALE, (box.y if box else 0.0) / 10.0,
        obj.speed / SPEED_SCALE, min(gap, DIST_SCALE) / DIST_SCALE, 1.0 if obj.gap is not None else 0.0,
        obj.closing_speed / SPEED_SCALE, ttc / TTC_CAP, 1.0 if obj.ttc is not None else 0.0,
        *_one_hot(PATHS, obj.path), *_one_hot(RIGHTS_OF_WAY, c.right_of_way if c is not None else None),
        1.0 if c is not None else 0.0,
        *(_conflict_features(c) if c is not None else _NO_CONFLICT),
        min(decel, DECEL_CAP) / DECEL_CAP,
    ]


#: the conflict block of an object whose path does not meet the ego's: every distance far, no arrival time
_NO_CONFLICT = (1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0)


def _conflict_features(c: Conflict) -> list[float]:
    """Where the conflict area lies along each path and when each party reaches it (missing time: capped)."""
    def dist(d: float) -> float:
        return max(min(d, DIST_SCALE), -DIST_SCALE) / DIST_SCALE

    def time(t: float | None) -> list[float]:
        return [min(t, TTC_CAP) / TTC_CAP, 1.0] if t is not None else [1.0, 0.0]

    return [dist(c.ego_distance), dist(c.ego_exit), dist(c.other_distance), dist(c.other_exit),
            *time(c.ego_time), *time(c.other_time)]


def ego_features(scene: SceneDescription) -> list[float]:
    """Speed, target, limit, junction distance and flags, manoeuvre and the next link's state."""
    ego, route = scene.ego, scene.route
    jd = route.junction_distance
    return [
        ego.speed / SPEED_SCALE, ego.target_speed / SPEED_SCALE, ego.speed_limit / SPEED_SCALE,
        min(jd, DIST_SCALE) / DIST_SCALE if jd is not None else 1.0, 1.0 if route.in_junction else 0.0,
        *_one_hot(MANOEUVRES, route.manoeuvre),
        *_one_hot(LINK_STATES, route.link_state if route.link_state in LINK_STATES else ""),
        float(np.sign(route.lane_change)), 1.0 if route.lane_change else 0.0,
    ]


def tokenize(text: str) -> list[str]:
    """Lower-case words and numbers of a caption."""
    return _TOKEN.findall(text.lower())


@dataclass
class Vocabulary:
    """Caption words -> ids, built from the project's own memory bank (0 = padding, 1 = unknown)."""

    tokens: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._ids = {t: i + 2 for i, t in enumerate(self.tokens)}

    @classmethod
    def build(cls, captions: list[str], min_count: int = 1) -> Vocabulary:
        """Every token seen at least ``min_count`` times, in a stable (sorted) order."""
        counts: dict[str, int] = {}
        for caption in captions:
            for tok in tokenize(caption):
                counts[tok] = counts.get(tok, 0) + 1
        return cls(sorted(t for t, c in counts.items() if c >= min_count))

    def __len__(self) -> int:
        return len(self.tokens) + 2

    def encode(self, text: str, width: int = MAX_TOKENS) -> np.ndarray:
        """Fixed-length token ids of ``text``."""
        ids = [self._ids.get(t, 1) for t in tokenize(text)][:width]
        out = np.zeros(width, dtype=np.int64)
        out[: len(ids)] = ids
        return out


@dataclass
class SceneTensors:
    """One scene, ready for the model."""

    objects: np.ndarray  #: MAX_OBJECTS x OBJECT_DIM
    mask: np.ndarray  #: MAX_OBJECTS, 1 where an object is present
    ego: np.ndarray  #: EGO_DIM
    tokens: np.ndarray  #: MAX_TOKENS


def token_width(mode: str) -> int:
    """Token ids per scene for an input mode."""
    return MAX_TEXT_TOKENS if mode == "text" else MAX_TOKENS


def input_text(scene_text: str, caption: str, mode: str) -> str:
    """The words an input mode reads: the scene text D for ``text``, the caption otherwise."""
    return scene_text if mode == "text" else caption


def scene_tensors(scene: SceneDescription, vocab: Vocabulary, mode: str = "full") -> SceneTensors:
    """Features of a scene; the nearest objects first when there are more than fit. Only ``full`` fills the
    structured parts; ``caption`` and ``text`` leave them empty (so the model sees words alone)."""
    if mode not in INPUTS:
        raise ValueError(f"input mode '{mode}' is not one of {', '.join(INPUTS)}")
    objs = np.zeros((MAX_OBJECTS, OBJECT_DIM), dtype=np.float32)
    mask = np.zeros(MAX_OBJECTS, dtype=np.float32)
    ego = np.zeros(EGO_DIM, dtype=np.float32)
    if mode == "full":
        for i, obj in enumerate(sorted(scene.objects, key=lambda o: o.distance)[:MAX_OBJECTS]):
            objs[i] = object_features(obj, scene.ego.speed)
            mask[i] = 1.0
        ego = np.asarray(ego_features(scene), dtype=np.float32)
    return SceneTensors(objs, mask, ego, vocab.encode(input_text(scene.text, scene.caption, mode), token_width(mode)))
