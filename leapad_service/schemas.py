"""Typed data models shared by every boundary: the loop, the agents, the results files and (later) the services."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field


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


class Decision(BaseModel):
    """An agent's answer: the meta-action plus why (reasoning R and the objects that drove it)."""

    action: MetaAction
    reasoning: str = ""
    objects: list[str] = Field(default_factory=list, description="ids of the objects that drove the decision")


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
    detail: str = ""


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


class Frame(BaseModel):
    """One decision of one episode: what was seen and what was decided."""

    time: float
    speed: float
    target_speed: float
    progress_m: float
    action: MetaAction
    reasoning: str = ""
    latency_ms: float


class CaseResult(BaseModel):
    """The outcome of one case (one route) for one agent."""

    model_config = ConfigDict(populate_by_name=True)

    case: str
    case_id: str
    agent: str
    seed: int
    status: CaseStatus
    end_reason: EndReason | None = None
    error: str | None = None
    ds: float = 0.0
    rc: float = 0.0
    is_: float = Field(0.0, alias="is", serialization_alias="is", description="infraction score [%]")
    infractions: list[Infraction] = Field(default_factory=list)
    route_length_m: float = 0.0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    decisions: int = 0
    decision_latency_ms_mean: float = 0.0
    decision_latency_ms_p99: float = 0.0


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


class CaseSpec(BaseModel):
    """A resolved SUMO case: which files make it up and which vehicle is the ego."""

    path: Path = Field(description="the file the user named (.sumocfg or .rou.xml)")
    case_id: str
    net_file: Path
    route_files: list[Path]
    additional_files: list[Path] = Field(default_factory=list)
    ego_id: str = "ego"
    ego_edges: list[str] = Field(default_factory=list)
    begin: float = 0.0
