"""Typed data models shared by every boundary: the loop, the agents, the results files and (later) the services."""

from __future__ import annotations

import math
from collections.abc import Iterable
from datetime import datetime
from enum import StrEnum
from pathlib import Path
from typing import Any, Self

from pydantic import BaseModel, ConfigDict, Field, FiniteFloat, field_validator, model_validator

from leapad_service.metrics_models import MotionMetrics, SSMResult  # noqa: F401  (re-exported)
from leapad_service.perception_models import (  # noqa: F401  (re-exported: every boundary imports from here)
    Conflict,
    ConflictKind,
    JunctionFoe,
    LaneKind,
    Manoeuvre,
    ObjectCategory,
    PathCrossing,
    PathRelation,
    PerceivedLight,
    PerceivedObject,
    PerceivedStopSign,
    Perception,
    RightOfWay,
    RouteContext,
)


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


class InfractionType(StrEnum):
    """Infraction kinds of the CARLA leaderboard that SUMO can produce."""

    COLLISION_PEDESTRIAN = "collision_pedestrian"
    COLLISION_VEHICLE = "collision_vehicle"
    COLLISION_STATIC = "collision_static"
    RED_LIGHT = "red_light"
    STOP_SIGN = "stop_sign"


class Infraction(BaseModel):
    """One infraction event, as recorded in the results."""

    type: InfractionType
    time: float
    penalty: float
    other_id: str | None = None
    other_type: str | None = None
    lane: str = ""
    x: float = 0.0
    y: float = 0.0
    progress_m: float = Field(0.0, description="the ego's progress along its route at the time [m]")
    detail: str = ""
    struck: bool = Field(False, description="collisions: the other ran into the ego (SUMO's victim was the ego)")


class EndReason(StrEnum):
    """Why an episode stopped."""

    COMPLETED = "completed"
    BLOCKED = "agent_blocked"
    TIMEOUT = "route_timeout"
    EGO_LOST = "ego_removed"  # SUMO removed the ego before the route end (e.g. teleport after a jam)
    ERROR = "error"


class CaseStatus(StrEnum):
    """Whether a case produced a score."""

    SCORED = "scored"
    FAILED = "failed"


class FailureKind(StrEnum):
    """Why a case could not be scored (``CaseResult.error`` has the details); None on a scored case."""

    CASE_ERROR = "case_error"  # the case itself cannot be run: missing or invalid files, a bad route
    AGENT = "agent"  # the agent could not be built in the worker (a model file, a memory bank, a service)
    CRASHED = "crashed"  # an exception while the episode ran: an agent or simulation bug
    WORKER_DIED = "worker_died"  # the worker process (or Ray task) died running it, twice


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


class SampleSource(StrEnum):
    """Where a memory sample came from."""

    ANALYTIC = "analytic"
    REFLECTION = "reflection"
    IMPORT = "import"
    RELABEL = "relabel"  #: the Analytic Process's decision on a scene that System I met (DAgger)


def _non_finite_at(value: object, path: str = "") -> str | None:
    """Where a NaN or infinity hides inside nested JSON-like data (None when there is none)."""
    if isinstance(value, float) and not math.isfinite(value):
        return path or "value"
    items: Iterable[tuple[object, object]]
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list | tuple):
        items = enumerate(value)
    else:
        return None
    for key, item in items:
        found = _non_finite_at(item, f"{path}.{key}" if path else str(key))
        if found:
            return found
    return None


class MemorySampleIn(BaseModel):
    """A memory sample to store: scene D, reasoning R, decision S and where it came from.

    Every number is finite (NaN and infinity are not JSON and break the database and exports) and every text
    is capped at its column's size.
    """

    source: SampleSource = SampleSource.ANALYTIC
    town: str = Field("", max_length=128)
    case: str = Field("", max_length=512, description="the case file's path where it was recorded (provenance only)")
    case_id: str = Field("", max_length=512, description="portable case id: the path below its scenario root")
    case_hash: str = Field("", max_length=64, description="SHA-256 of the case's contents (sim.case_identity)")
    run_id: str = Field("", max_length=64)
    sim_time: FiniteFloat = 0.0
    scene_text: str = Field(min_length=1, max_length=100_000)
    scene: SceneDescription | None = None
    caption: str = Field(min_length=1, max_length=10_000)
    reasoning: str = Field(min_length=1, max_length=100_000)
    decision: MetaAction
    prompt_id: str | None = Field(None, max_length=64)
    model: str | None = Field(None, max_length=128)
    route_ds: FiniteFloat | None = None
    corrects_id: int | None = Field(None, ge=1, le=2**63 - 1)
    corrects_time: FiniteFloat | None = None
    job_id: str | None = Field(None, max_length=64)
    event: dict[str, Any] | None = None
    dedup_key: str | None = Field(None, max_length=256, description="idempotency key: a second add with it is a no-op")

    @field_validator("dedup_key", mode="before")
    @classmethod
    def _empty_key_is_no_key(cls, value: object) -> object:
        # an empty key would make every key-less sample collide on the unique index
        return value or None

    @model_validator(mode="after")
    def _only_finite_numbers(self) -> Self:
        where = _non_finite_at(self.event, "event") or (
            _non_finite_at(self.scene.model_dump(), "scene") if self.scene is not None else None)
        if where:
            raise ValueError(f"{where} must be a finite number (NaN and infinity are not allowed)")
        return self


class MemorySample(MemorySampleIn):
    """A stored memory sample."""

    id: int
    created_at: datetime
    withdrawn: bool = False
    ego: EgoState | None = None
    encoder: str = ""
    dim: int = 0


class SearchHit(BaseModel):
    """A retrieved memory sample and its cosine similarity to the query."""

    sample: MemorySample
    score: float


class CaseResult(BaseModel):
    """The outcome of one case (one route) for one agent."""

    model_config = ConfigDict(populate_by_name=True)

    case: str = Field(description="the case file as given (provenance: may be an absolute path)")
    case_id: str = Field(description="portable case id: the path below its scenario root, without suffix")
    case_hash: str = Field("", description="SHA-256 of the case's contents; empty if it could not be read")
    agent: str
    seed: int
    status: CaseStatus
    end_reason: EndReason | None = None
    error: str | None = None
    failure_kind: FailureKind | None = Field(None, description="why a failed case was not scored; None if scored")
    ds: float = 0.0
    rc: float = 0.0
    is_: float = Field(0.0, alias="is", serialization_alias="is", description="infraction score [%]")
    infractions: list[Infraction] = Field(default_factory=list)
    route_length_m: float = 0.0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    decisions: int = 0
    fallbacks: int = Field(0, description="decisions a fallback answered (e.g. an LLM reply that stayed unparsable)")
    parse_failures: int = Field(0, description="of those, decisions whose model reply did not parse")
    escalations: int = Field(0, description="decisions the gate handed from System I to System II")
    decision_latency_ms_mean: float = 0.0
    decision_latency_ms_p50: float = 0.0
    decision_latency_ms_p99: float = 0.0
    cache_lookups: int = Field(0, description="decisions that asked the LLM response cache")
    cache_hits: int = Field(0, description="...and were answered from it")
    ssm: SSMResult | None = Field(None, description="surrogate safety from SUMO's SSM device; None when it was off")
    motion: MotionMetrics | None = Field(None, description="efficiency and comfort; None for a case not driven")


class RunSummary(BaseModel):
    """Aggregates over the scored cases of a run (CARLA's global statistics)."""

    cases: int
    scored: int
    failed: int
    ds_mean: float = 0.0
    ds_std: float = 0.0
    rc_mean: float = 0.0
    rc_std: float = 0.0
    is_mean: float = 0.0
    is_std: float = 0.0
    km_driven: float = 0.0
    infractions: dict[str, int] = Field(default_factory=dict)
    infractions_per_km: dict[str, float] = Field(default_factory=dict)
    cache_lookups: int = Field(0, description="decisions that asked the LLM response cache")
    cache_hits: int = 0
    cache_hit_rate: float | None = Field(None, description="hits / lookups; None when no decision used the cache")
    decisions: int = Field(0, description="decisions over the scored cases")
    fallbacks: int = Field(0, description="decisions a fallback answered")
    parse_failures: int = Field(0, description="decisions whose model reply did not parse")
    fallback_rate: float = Field(0.0, description="fallbacks / decisions")
    parse_failure_rate: float = Field(0.0, description="parse failures / decisions")
    escalations: int = Field(0, description="decisions the gate handed from System I to System II")
    escalation_rate: float = Field(0.0, description="escalations / decisions")
    decision_latency_ms_p50: float = Field(0.0, description="median over the scored cases of their latency p50")
    success_rate: float = Field(0.0, description="scored cases completed with no infraction / scored cases")
    ssm_conflicts: int = Field(0, description="SSM conflicts over the scored cases")
    ssm_conflicts_per_km: float | None = Field(None, description="...per km driven; None when no case recorded SSM")
    speed_limit_ratio_mean: float | None = Field(None, description="mean over the scored cases of mean speed / "
                                                 "speed limit")
    hard_brakes_per_km: float | None = Field(None, description="hard-braking events per km driven")


class CaseSpec(BaseModel):
    """A resolved SUMO case: which files make it up and which vehicle is the ego."""

    path: Path = Field(description="the file the user named (.sumocfg or .rou.xml)")
    case_id: str = Field(description="portable case id: the path below its scenario root, without suffix")
    case_hash: str = Field("", description="SHA-256 of the case's contents (sim.case_identity)")
    net_file: Path
    route_files: list[Path]
    additional_files: list[Path] = Field(default_factory=list)
    ego_id: str = "ego"
    ego_edges: list[str] = Field(default_factory=list)
    begin: float = 0.0
    ego_route: list[str] = Field(default_factory=list, description="edges of an ego the loop adds (--ego-route)")
    ego_depart_by: float | None = Field(None, description="latest planned ego departure [s]; None: at run time")
    config_step_length: float | None = Field(None, description="the step length the .sumocfg asks for [s]")
