"""The results models: infractions, why an episode ended, one case's result and a run's summary."""

from __future__ import annotations

from enum import StrEnum

from pydantic import BaseModel, ConfigDict, Field

from leapad_service.metrics_models import MotionMetrics, SSMResult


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
