"""The parts of an episode that need no SUMO: one decision step and the frame it records, how the ego left the
simulation, the reflection events infractions and failed endings leave, and what the episode's decisions add
up to in its result. ``sim.episode`` drives SUMO and calls them in order."""

from __future__ import annotations

import logging
import time
from enum import StrEnum
from typing import Protocol, TypedDict

import numpy as np

from leapad_service.config import PerceptionSettings
from leapad_service.schemas import (
    CaseResult,
    CaseSpec,
    CaseStatus,
    Decision,
    EndReason,
    Frame,
    Infraction,
    MotionMetrics,
    Observation,
    SSMResult,
)
from leapad_service.sim.agent import Agent
from leapad_service.sim.history import HistoryQueue, ReflectionEvent, ending_event
from leapad_service.sim.noise import PerceptionNoise
from leapad_service.sim.scoring import ScoreKeeper, StepFacts
from leapad_service.sim.tracking import DetectionTracker

#: the episode's records keep the loop's logger name, which log set-ups select them by
log = logging.getLogger("leapad_service.sim.episode")

#: at or below this the ego counts as waiting, for the history of a blocked ending [m/s]
WALKING_PACE = 1.0


def frame_record(facts: StepFacts, target_speed: float, decision: Decision, latency_ms: float) -> Frame:
    """The frame a decision leaves: the ego's state when it was asked, the decision and its scene."""
    scene = decision.scene
    # model_construct: these values come from the loop itself; validating them costs the hot path.
    return Frame.model_construct(
        time=facts.time, speed=facts.speed, target_speed=target_speed,
        progress_m=facts.progress_m, action=decision.action, reasoning=decision.reasoning,
        latency_ms=round(latency_ms, 4), scene=scene.text if scene else "", scene_data=scene,
        caption=scene.caption if scene else "", objects=decision.objects, memories=decision.memories,
        backend=decision.backend, model=decision.model, prompt_id=decision.prompt_id,
        fallback=decision.fallback, cache_hit=decision.cache_hit, confidence=decision.confidence,
        action_probs=decision.action_probs,
        escalated=decision.escalated, escalation=decision.escalation, proposal=decision.proposal,
        memory_shares=decision.memory_shares, model_action=decision.model_action,
    )


class DecisionStep:
    """One decision of the agent: its observation through the noise model and the detection tracker, the
    decision timed, its frame kept (every frame, and the 1 Hz history reflection reads)."""

    def __init__(self, agent: Agent, cfg: PerceptionSettings, seed: int) -> None:
        self.agent = agent
        self.noise = PerceptionNoise(cfg.noise, seed)
        self.tracker = DetectionTracker(cfg.track_coast_s, cfg.range_m)
        self.frames: list[Frame] = []
        self.latencies: list[float] = []  #: unrounded, for the latency figures [ms]
        self.history = HistoryQueue()
        self.fallbacks = 0

    def __call__(self, observation: Observation, facts: StepFacts, target_speed: float) -> Decision:
        """The agent's decision on ``observation``, made when the ego was as ``facts`` and ``target_speed`` say."""
        if observation.perception is not None and self.noise.enabled:
            observation.perception = self.noise.apply(observation.perception, observation.ego)
        if observation.perception is not None:
            observation.perception = self.tracker.update(observation.perception, observation.ego, facts.time)
        t0 = time.perf_counter()
        decision = self.agent.decide(observation)
        latency_ms = (time.perf_counter() - t0) * 1000.0
        self.latencies.append(latency_ms)
        self.frames.append(frame_record(facts, target_speed, decision, latency_ms))
        self.history.offer(self.frames[-1])
        if decision.fallback:
            self.fallbacks += 1  # the first is news; the rest of the episode's are in the end line and the frames
            log.log(logging.WARNING if self.fallbacks == 1 else logging.DEBUG, "fallback at t=%.1f s: %s",
                    facts.time, decision.fallback)
        return decision


class EgoGone(StrEnum):
    """How the ego left the simulation."""

    TELEPORTED = "teleported"  #: SUMO moved it away (it stood jammed): the episode ends where it stood
    ARRIVED = "arrived"  #: removed at its route's end
    LOST = "lost"  #: removed before it


class EgoWatch(Protocol):
    """What :func:`ego_gone` asks the world."""

    def ego_teleported(self) -> bool:
        """Whether SUMO teleported the ego in the last step."""

    def ego_present(self) -> bool:
        """Whether the ego is still in the simulation."""

    def ego_arrived(self) -> bool:
        """Whether the ego reached its route's end."""


def ego_gone(world: EgoWatch) -> EgoGone | None:
    """How the ego left the simulation in the last step; None while it drives on."""
    if world.ego_teleported():
        return EgoGone.TELEPORTED
    if world.ego_present():
        return None
    return EgoGone.ARRIVED if world.ego_arrived() else EgoGone.LOST


def infraction_events(spec: CaseSpec, infractions: list[Infraction], progress_m: float,
                      history: HistoryQueue) -> list[ReflectionEvent]:
    """One reflection event per new infraction, with the history that led to it (none where no frame described a
    scene: only agents that describe scenes leave something to reflect on)."""
    for infraction in infractions:
        log.info("infraction at t=%.1f s: %s %s", infraction.time, infraction.type.value, infraction.other_id or "")
    if not history.frames:
        return []
    return [ReflectionEvent(case=str(spec.path), case_id=spec.case_id, case_hash=spec.case_hash,
                            infraction=infraction, progress_m=progress_m, history=history.snapshot())
            for infraction in infractions]


def ending_events(spec: CaseSpec, frames: list[Frame], scorer: ScoreKeeper) -> list[ReflectionEvent]:
    """The event of an episode that failed without an infraction (blocked, timed out, lost): the wait and what
    the others did meanwhile. After an infraction, standing is its consequence, and the infraction's own event
    is what to learn from."""
    end = scorer.end_reason
    if end is None or end not in (EndReason.BLOCKED, EndReason.TIMEOUT, EndReason.EGO_LOST) or scorer.infractions:
        return []
    ending = ending_event(frames, end, case=str(spec.path), case_id=spec.case_id,
                          case_hash=spec.case_hash, standing_speed=WALKING_PACE)
    return [ending] if ending is not None else []


class DecisionCounts(TypedDict):
    """What an episode's decisions add up to in its :class:`CaseResult`."""

    decisions: int
    fallbacks: int
    escalations: int
    decision_latency_ms_mean: float
    decision_latency_ms_p50: float
    decision_latency_ms_p99: float
    cache_lookups: int
    cache_hits: int


def decision_counts(frames: list[Frame], latencies: list[float]) -> DecisionCounts:
    """Decisions, fallbacks, escalations and cache use of ``frames``; the latency figures of ``latencies`` (0 for
    an episode that decided nothing)."""
    lat = np.asarray(latencies) if latencies else np.zeros(1)
    return DecisionCounts(
        decisions=len(frames), fallbacks=sum(1 for f in frames if f.fallback),
        escalations=sum(1 for f in frames if f.escalated),
        decision_latency_ms_mean=round(float(lat.mean()), 4),
        decision_latency_ms_p50=round(float(np.percentile(lat, 50)), 4),
        decision_latency_ms_p99=round(float(np.percentile(lat, 99)), 4),
        cache_lookups=sum(1 for f in frames if f.cache_hit is not None),
        cache_hits=sum(1 for f in frames if f.cache_hit),
    )


def case_result(spec: CaseSpec, agent: str, seed: int, scorer: ScoreKeeper, counts: DecisionCounts, *,
                route_length_m: float, sim_time_s: float, wall_time_s: float, ssm: SSMResult | None,
                motion: MotionMetrics) -> CaseResult:
    """The scored result of an episode that ran to its end."""
    return CaseResult(
        case=str(spec.path), case_id=spec.case_id, case_hash=spec.case_hash, agent=agent, seed=seed,
        status=CaseStatus.SCORED, end_reason=scorer.end_reason,
        ds=round(scorer.driving_score, 4), rc=round(scorer.rc, 4), is_=round(scorer.infraction_score * 100.0, 4),
        infractions=scorer.infractions, route_length_m=round(route_length_m, 2),
        sim_time_s=round(sim_time_s, 2), wall_time_s=round(wall_time_s, 3), **counts, ssm=ssm, motion=motion,
    )
