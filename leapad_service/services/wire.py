"""The services' wire forms: the loop's own schemas, minus what the caller already holds.

A scene reply carries only what scene understanding adds (critical objects, notices, text, caption); the
ego state, its size and the route context are the request's own, so the caller puts them back
(:meth:`SceneReply.to_scene`) and gets exactly the :class:`SceneDescription` an embedded run builds.
"""

from __future__ import annotations

from pydantic import BaseModel, Field

from leapad_service.schemas import CriticalObject, Decision, Observation, Perception, SceneDescription

#: the fields of a SceneDescription that a scene reply carries; the rest come from the request
SCENE_REPLY_FIELDS = frozenset({"objects", "notices", "text", "caption"})


class SceneReply(BaseModel):
    """A scene description without the echo of the observation it was built from."""

    objects: list[CriticalObject] = Field(default_factory=list)
    notices: list[str] = Field(default_factory=list)
    text: str = ""
    caption: str = ""

    def to_scene(self, observation: Observation) -> SceneDescription:
        """The full scene description, completed from the ``observation`` the request sent."""
        perception = observation.perception or Perception()
        # model_construct: every part is validated already (this reply and the loop's own observation).
        return SceneDescription.model_construct(
            ego=observation.ego, ego_length=perception.ego_length, ego_width=perception.ego_width,
            route=perception.route, objects=self.objects, notices=self.notices, text=self.text,
            caption=self.caption,
        )


def scene_reply_json(scene: SceneDescription) -> bytes:
    """A :class:`SceneReply`'s JSON straight from the full scene (no intermediate model)."""
    return scene.model_dump_json(include=set(SCENE_REPLY_FIELDS)).encode()


class DecideRequest(BaseModel):
    """A scene to decide on; ``episode`` keys per-episode state (stop signs already served)."""

    scene: SceneDescription
    episode: str = Field("", max_length=64)


class SceneDecideRequest(BaseModel):
    """One combined call: the observation to describe and decide on, in one round trip."""

    observation: Observation
    episode: str = Field("", max_length=64)


class SceneDecideReply(BaseModel):
    """The combined call's answer: the decision (without its scene) and the compact scene."""

    decision: Decision
    scene: SceneReply


def decision_json(decision: Decision) -> bytes:
    """A decision's JSON without the scene it was made on (the caller has it)."""
    return decision.model_dump_json(exclude={"scene"}).encode()


def scene_decide_json(scene: SceneDescription, decision: Decision) -> bytes:
    """The combined reply's JSON, assembled from the two parts' own serialisers."""
    return b'{"decision":' + decision_json(decision) + b',"scene":' + scene_reply_json(scene) + b"}"
