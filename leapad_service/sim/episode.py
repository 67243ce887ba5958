"""One closed-loop episode: SUMO steps, the agent decides at its rate, the executor drives, scoring watches."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree.ElementTree import ParseError

import numpy as np

from leapad_service.config import Settings
from leapad_service.schemas import CaseResult, CaseSpec, CaseStatus, Decision, EndReason, Frame, SSMResult
from leapad_service.sim.agent import Agent
from leapad_service.sim.executor import ActionExecutor
from leapad_service.sim.history import HistoryQueue, ReflectionEvent, ending_event
from leapad_service.sim.launch import finish_case, follow_ego, ssm_measures
from leapad_service.sim.motion import MotionRecorder, motion_metrics
from leapad_service.sim.noise import PerceptionNoise
from leapad_service.sim.scoring import ScoreKeeper, route_timeout_s
from leapad_service.sim.ssm import read_ssm, ssm_file
from leapad_service.sim.tracking import DetectionTracker
from leapad_service.sim.world import SumoWorld

log = logging.getLogger(__name__)

#: at or below this the ego counts as waiting, for the history of a blocked ending [m/s]
WALKING_PACE = 1.0


@dataclass
class EpisodeOutput:
    """An episode's result plus its per-decision frames (kept apart: frames are large)."""

    result: CaseResult
    frames: list[Frame] = field(default_factory=list)
    events: list[ReflectionEvent] = field(default_factory=list)  #: each infraction with its 10-frame history
    steps: int = 0  #: simulation steps under the agent's control
    loop_wall_s: float = 0.0  #: wall time of those steps, agent and scoring included
    loop_cpu_s: float = 0.0  #: this process's CPU time over them (SUMO's included: libsumo runs in-process)


def surrogate_safety(spec: CaseSpec, settings: Settings, seed: int) -> SSMResult | None:
    """The episode's SSM figures (None with the device off): closes the simulation, so SUMO writes its SSM
    output, and reads it; a temporary output (no run directory) is removed once read."""
    cfg = settings.ssm
    if not cfg.enabled:
        return None
    finish_case()
    path = ssm_file(cfg, spec.case_id, seed)
    if not ssm_measures(spec.ego_id):
        log.warning("no SSM figures for ego '%s': this process's SSM device is on the ego of its first episode "
                    "(SUMO keeps the first --device.ssm.explicit of a process; a new worker process measures it)",
                    spec.ego_id)
        path.unlink(missing_ok=True)
        return None
    try:
        result = read_ssm(path, spec.ego_id, cfg, relative_to=Path(cfg.dir).parent if cfg.dir else None)
    except (OSError, ParseError) as exc:  # the drive is scored all the same; only its SSM figures are missing
        log.warning("no SSM figures: SUMO's SSM output %s cannot be read: %s", path, exc)
        return None
    if not cfg.dir:
        path.unlink(missing_ok=True)
    return result


def run_episode(spec: CaseSpec, agent: Agent, settings: Settings, seed: int) -> EpisodeOutput:
    """Drive ``spec`` with ``agent`` until the route is completed, the ego is blocked or time runs out.

    Raises :class:`~leapad_service.sim.case.CaseError` when SUMO cannot run the case.
    """
    wall0 = time.perf_counter()
    world = SumoWorld(settings)
    world.start(spec, seed)
    world.wait_for_ego()
    agent.reset(spec)
    native = agent.native_driver
    perceives = agent.perceives
    setup = world.take_control(native)
    follow_ego(spec.ego_id)
    route_length = setup.route.length - setup.start_progress_m
    scorer = ScoreKeeper(
        cfg=settings.scoring, route_length_m=route_length, start_time=setup.time,
        start_progress_m=setup.start_progress_m,
        timeout_s=route_timeout_s(settings.scoring, route_length, setup.speed_limit),
    )
    log.info("episode start: agent %s, seed %d, ego '%s' inserted at t=%.1f s, route %.0f m", agent.name, seed,
             spec.ego_id, setup.time, route_length)
    noise = PerceptionNoise(settings.perception.noise, seed)
    tracker = DetectionTracker(settings.perception.track_coast_s, settings.perception.range_m)
    executor = ActionExecutor(settings, setup.limits)
    executor.reset(world.speed)
    frames: list[Frame] = []
    motion = MotionRecorder(setup.time)
    latencies: list[float] = []
    history = HistoryQueue()
    events: list[ReflectionEvent] = []
    facts = world.facts()
    lane_change = 0
    fallbacks = 0
    period = settings.decision_steps
    first_step, loop0, cpu0 = world.step_count, time.perf_counter(), time.process_time()
    while True:
        if world.step_count % period == 0:
            observation = world.observe(facts, executor.target_speed, perceives)
            if observation.perception is not None and noise.enabled:
                observation.perception = noise.apply(observation.perception, observation.ego)
            if observation.perception is not None:
                observation.perception = tracker.update(observation.perception, observation.ego, facts.time)
            t0 = time.perf_counter()
            decision: Decision = agent.decide(observation)
            latency_ms = (time.perf_counter() - t0) * 1000.0
            latencies.append(latency_ms)
            scene = decision.scene
            # model_construct: these values come from the loop itself; validating them costs the hot path.
            frames.append(
                Frame.model_construct(
                    time=facts.time, speed=facts.speed, target_speed=executor.target_speed,
                    progress_m=facts.progress_m, action=decision.action, reasoning=decision.reasoning,
                    latency_ms=round(latency_ms, 4), scene=scene.text if scene else "", scene_data=scene,
                    caption=scene.caption if scene else "", objects=decision.objects, memories=decision.memories,
                    backend=decision.backend, model=decision.model, prompt_id=decision.prompt_id,
                    fallback=decision.fallback, cache_hit=decision.cache_hit, confidence=decision.confidence,
                    action_probs=decision.action_probs,
                    escalated=decision.escalated, escalation=decision.escalation, proposal=decision.proposal,
                    memory_shares=decision.memory_shares, model_action=decision.model_action,
                )
            )
            history.offer(frames[-1])
            if decision.fallback:
                fallbacks += 1  # the first is news; the rest of the episode's are in the end line and the frames
                log.log(logging.WARNING if fallbacks == 1 else logging.DEBUG, "fallback at t=%.1f s: %s",
                        facts.time, decision.fallback)
            if not native:
                lane_change = executor.apply(decision.action) or world.route_lane_offset()
        if not native:
            # The route lane request stays pending until the target lane has room.
            if lane_change and world.change_lane(1 if lane_change > 0 else -1):
                lane_change = 0
            world.command_speed(executor.next_speed(world.speed))
        world.step()
        if world.ego_teleported():
            log.warning("SUMO teleported the ego at t=%.1f s: the episode ends where it stood", world.time())
            scorer.lost()
            break
        if not world.ego_present():
            if world.ego_arrived():
                scorer.arrived()
            else:
                scorer.lost()
            break
        facts = world.facts()
        motion.add(facts.time, facts.speed, world.heading)
        for infraction in scorer.update(facts):
            log.info("infraction at t=%.1f s: %s %s", infraction.time, infraction.type.value, infraction.other_id or "")
            if history.frames:  # only agents that describe scenes leave something to reflect on
                events.append(ReflectionEvent(case=str(spec.path), case_id=spec.case_id, case_hash=spec.case_hash,
                                              infraction=infraction,
                                              progress_m=facts.progress_m, history=history.snapshot()))
        motion.reached(facts.time, scorer.rc)
        if scorer.end_reason is not None:
            break
    loop_wall, loop_cpu = time.perf_counter() - loop0, time.process_time() - cpu0
    sim_time = world.time() - setup.time
    motion.reached(world.time(), scorer.rc)  # an arrival completes the route after the last recorded step
    ssm = surrogate_safety(spec, settings, seed)
    if scorer.end_reason in (EndReason.BLOCKED, EndReason.TIMEOUT, EndReason.EGO_LOST) and not scorer.infractions:
        # a failure without an infraction teaches too: the wait and what the others did meanwhile (after an
        # infraction, standing is its consequence, and the infraction's own event is what to learn from)
        ending = ending_event(frames, scorer.end_reason, case=str(spec.path), case_id=spec.case_id,
                              case_hash=spec.case_hash, standing_speed=WALKING_PACE)
        if ending is not None:
            events.append(ending)
    lat = np.asarray(latencies) if latencies else np.zeros(1)
    result = CaseResult(
        case=str(spec.path), case_id=spec.case_id, case_hash=spec.case_hash, agent=agent.name, seed=seed,
        status=CaseStatus.SCORED,
        end_reason=scorer.end_reason,
        ds=round(scorer.driving_score, 4), rc=round(scorer.rc, 4), is_=round(scorer.infraction_score * 100.0, 4),
        infractions=scorer.infractions, route_length_m=round(route_length, 2),
        sim_time_s=round(sim_time, 2), wall_time_s=round(time.perf_counter() - wall0, 3),
        decisions=len(frames), fallbacks=fallbacks, escalations=sum(1 for f in frames if f.escalated),
        decision_latency_ms_mean=round(float(lat.mean()), 4),
        decision_latency_ms_p50=round(float(np.percentile(lat, 50)), 4),
        decision_latency_ms_p99=round(float(np.percentile(lat, 99)), 4),
        cache_lookups=sum(1 for f in frames if f.cache_hit is not None),
        cache_hits=sum(1 for f in frames if f.cache_hit),
        ssm=ssm, motion=motion_metrics(motion, distance_m=scorer.rc / 100.0 * route_length, duration_s=sim_time,
                                       speed_limit=setup.speed_limit),
    )
    log.info("episode end: %s after %.1f s, DS %.1f (RC %.1f, IS %.1f), %d infractions, %d decisions, %d fallbacks, "
             "wall %.1f s", result.end_reason.value if result.end_reason else "?", result.sim_time_s, result.ds,
             result.rc, result.is_, len(result.infractions), result.decisions, fallbacks, result.wall_time_s)
    return EpisodeOutput(result=result, frames=frames, events=events, steps=world.step_count - first_step,
                         loop_wall_s=loop_wall, loop_cpu_s=loop_cpu)

