"""The driving models: what the agent observes, the scene it understands, what it decides and the frame each
decision leaves in an episode's record."""

from __future__ import annotations

from enum import StrEnum

from pydantic import BaseModel, Field

from leapad_service.perception_models import Conflict, ObjectCategory, PathRelation, Perception, RouteContext


class MetaAction(StrEnum):
    """The agent's vocabulary (paper, appendix A), plus optional lane changes."""

    AC = "AC"  #: raise the target speed by 1 m/s
    DC = "DC"  #: lower the target speed by 1 m/s
    IDLE = "IDLE"  #: keep the target speed
    STOP = "STOP"  #: target speed 0
    LCL = "LCL"  #: change one lane to the left
    LCR = "LCR"  #: change one lane to the right


class EgoState(BaseModel):
    """What the ego knows about itself at one instant."""

    speed: float = Field(description="[m/s]")
    acceleration: float = Field(0.0, description="[m/s^2]")
    target_speed: float = Field(0.0, description="the executor's current target [m/s]")
    x: float = 0.0
    y: float = 0.0
    angle: float = Field(0.0, description="SUMO heading: 0 = north, clockwise [deg]")
    lane_id: str = ""
    lane_index: int = 0
    lane_position: float = Field(0.0, description="distance from the lane start [m]")
    speed_limit: float = Field(13.89, description="of the current lane [m/s]")
    progress_m: float = Field(0.0, description="distance driven along the route [m]")
    route_length_m: float = 0.0
    waiting_s: float = Field(0.0, ge=0, description="time at walking pace or standing since it last drove [s]")


class TrafficLightAhead(BaseModel):
    """The next traffic light on the ego's route."""

    tls_id: str
    state: str = Field(description="SUMO link state: r, y, g, G, ...")
    distance: float = Field(description="to the stop line [m]")


class Observation(BaseModel):
    """Everything the agent may read at a decision step."""

    time: float = Field(description="simulation time [s]")
    step: int
    ego: EgoState
    traffic_light: TrafficLightAhead | None = None
    perception: Perception | None = Field(None, description="sensor reports; only for agents that perceive")


class LaneRelation(StrEnum):
    """Where an object is relative to the ego's lane."""

    EGO_LANE = "ego lane"
    LEFT = "left lane"
    RIGHT = "right lane"
    OPPOSITE = "opposite lane"
    CROSSING = "crossing"
    SIDEWALK = "sidewalk"


class Motion(StrEnum):
    """How an object moves relative to the ego."""

    APPROACHING = "approaching"
    RECEDING = "receding"
    CROSSING = "crossing"
    STOPPED = "stopped"


class Box(BaseModel):
    """An object's footprint in the ego frame: origin at the ego's centre, x forward, y to the left [m]."""

    x: float
    y: float
    length: float
    width: float
    heading: float = Field(description="relative to the ego's heading, clockwise positive [deg]")


class CriticalObject(BaseModel):
    """One object that matters for the ego's decision, with the paper's four attributes."""

    id: str
    category: ObjectCategory
    lane: LaneRelation
    distance: float = Field(description="from the ego's centre to the object's centre, or to a stop line [m]")
    box: Box | None = None
    motion: Motion
    speed: float = 0.0
    gap: float | None = Field(None, description="free distance ahead of the ego's front along its path [m]")
    closing_speed: float = Field(0.0, description="rate at which the gap shrinks [m/s]")
    ttc: float | None = Field(None, description="time to collision at the current speeds [s]")
    state: str | None = Field(None, description="traffic lights: red, yellow or green; stop signs: 'stopped' once obeyed")
    path: PathRelation = Field(PathRelation.NONE, description="how its path meets the ego's")
    conflict: Conflict | None = Field(None, description="where and when the paths meet (not for leaders)")
    reasoning: str = ""


class SceneDescription(BaseModel):
    """The scene-understanding output: critical objects, ego state, notices, text and compressed caption."""

    ego: EgoState
    ego_length: float = 4.5
    ego_width: float = 1.8
    route: RouteContext = RouteContext()
    objects: list[CriticalObject] = Field(default_factory=list)
    notices: list[str] = Field(default_factory=list)
    text: str = ""
    caption: str = Field("", description="F_c: category, lane and distance bin per object, for retrieval")


class Decision(BaseModel):
    """An agent's answer: the meta-action plus why (reasoning R and the objects that drove it)."""

    action: MetaAction
    reasoning: str = ""
    objects: list[str] = Field(default_factory=list, description="ids of the objects that drove the decision")
    memories: list[int] = Field(default_factory=list, description="ids of the memory-bank samples retrieved into "
                                "the decision's prompt (System I's shots), in prompt order; empty for agents "
                                "that retrieve none")
    backend: str | None = Field(None, description="which decision maker produced it")
    model: str | None = Field(None, description="model name, for learned or LLM backends")
    prompt_id: str | None = Field(None, description="hash of the system prompt used")
    fallback: str | None = Field(None, description="why a fallback answered instead of the first choice")
    cache_hit: bool | None = Field(None, description="LLM response cache: True hit, False miss, None not used")
    scene: SceneDescription | None = Field(None, description="the scene the decision was made on")
    confidence: float | None = Field(None, description="System I: its calibrated probability of the action it "
                                     "proposed; None for agents without a distribution")
    action_probs: dict[MetaAction, float] | None = Field(
        None, description="System I: its calibrated distribution over the meta-actions (memories mixed in), from "
                          "which the gate reads how sure it is that its action is cautious enough")
    escalated: bool = Field(False, description="the gate handed this frame to System II, which decided it")
    escalation: str | None = Field(None, description="why the gate escalated (the failed checks, '; '-joined)")
    proposal: MetaAction | None = Field(None, description="escalated frames: the action System I had proposed")
    memory_shares: dict[int, float] = Field(default_factory=dict, description="System I: the memories that took "
                                            "part in the decision (id -> their share of its distribution)")
    model_action: MetaAction | None = Field(None, description="System I: what the model alone would have chosen, "
                                            "where its memories changed the decision")


class Frame(BaseModel):
    """One decision of one episode: what was seen and what was decided."""

    time: float
    speed: float
    target_speed: float
    progress_m: float
    action: MetaAction
    reasoning: str = ""
    latency_ms: float
    scene: str = Field("", description="the scene description D the decision was made on")
    scene_data: SceneDescription | None = Field(None, description="the same scene, structured")
    caption: str = ""
    objects: list[str] = Field(default_factory=list)
    memories: list[int] = Field(default_factory=list, description="the decision's memory-bank samples (Decision)")
    backend: str | None = None
    model: str | None = None
    prompt_id: str | None = None
    fallback: str | None = None
    cache_hit: bool | None = None
    confidence: float | None = None
    action_probs: dict[MetaAction, float] | None = None
    escalated: bool = False
    escalation: str | None = None
    proposal: MetaAction | None = None
    memory_shares: dict[int, float] = Field(default_factory=dict)
    model_action: MetaAction | None = None
