"""Typed data models shared by every boundary: the loop, the agents, the results files and (later) the services.

Every boundary imports them from here, so the models of the sensor reports (``perception_models``) and of an
episode's safety and motion measures (``metrics_models``) are re-exported with the package's own: driving
(observation, scene, decision, frame), results (infractions, case results, run summaries), memory (the bank's
samples) and cases (a resolved SUMO case).
"""

from leapad_service.metrics_models import MotionMetrics, SSMResult
from leapad_service.perception_models import (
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
from leapad_service.schemas.cases import CaseSpec
from leapad_service.schemas.driving import (
    Box,
    CriticalObject,
    Decision,
    EgoState,
    Frame,
    LaneRelation,
    MetaAction,
    Motion,
    Observation,
    SceneDescription,
    TrafficLightAhead,
)
from leapad_service.schemas.memory import MemorySample, MemorySampleIn, SampleSource, SearchHit
from leapad_service.schemas.results import (
    CaseResult,
    CaseStatus,
    EndReason,
    FailureKind,
    Infraction,
    InfractionType,
    RunSummary,
)

__all__ = [
    "Box",
    "CaseResult",
    "CaseSpec",
    "CaseStatus",
    "Conflict",
    "ConflictKind",
    "CriticalObject",
    "Decision",
    "EgoState",
    "EndReason",
    "FailureKind",
    "Frame",
    "Infraction",
    "InfractionType",
    "JunctionFoe",
    "LaneKind",
    "LaneRelation",
    "Manoeuvre",
    "MemorySample",
    "MemorySampleIn",
    "MetaAction",
    "Motion",
    "MotionMetrics",
    "ObjectCategory",
    "Observation",
    "PathCrossing",
    "PathRelation",
    "PerceivedLight",
    "PerceivedObject",
    "PerceivedStopSign",
    "Perception",
    "RightOfWay",
    "RouteContext",
    "RunSummary",
    "SSMResult",
    "SampleSource",
    "SceneDescription",
    "SearchHit",
    "TrafficLightAhead",
]
