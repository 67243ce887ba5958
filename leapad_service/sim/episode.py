"""One closed-loop episode: SUMO steps, the agent decides at its rate, the executor drives, scoring watches."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree.ElementTree import ParseError

from leapad_service.config import Settings
from leapad_service.schemas import CaseResult, CaseSpec, Frame, SSMResult
from leapad_service.sim.agent import Agent
from leapad_service.sim.episode_steps import (
    DecisionStep,
    EgoGone,
    case_result,
    decision_counts,
    ego_gone,
    ending_events,
    infraction_events,
)
from leapad_service.sim.executor import ActionExecutor
from leapad_service.sim.history import ReflectionEvent
from leapad_service.sim.launch import finish_case, follow_ego, ssm_measures
from leapad_service.sim.motion import MotionRecorder, motion_metrics
from leapad_service.sim.scoring import ScoreKeeper, route_timeout_s
from leapad_service.sim.ssm import read_ssm, ssm_file
from leapad_service.sim.world import SumoWorld

log = logging.getLogger(__name__)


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
    decide = DecisionStep(agent, settings.perception, seed)
    executor = ActionExecutor(settings, setup.limits)
    executor.reset(world.speed)
    motion = MotionRecorder(setup.time)
    events: list[ReflectionEvent] = []
    facts = world.facts()
    lane_change = 0
    period = settings.decision_steps
    first_step, loop0, cpu0 = world.step_count, time.perf_counter(), time.process_time()
    while True:
        if world.step_count % period == 0:
            observation = world.observe(facts, executor.target_speed, agent.perceives)
            decision = decide(observation, facts, executor.target_speed)
            if not native:
                lane_change = executor.apply(decision.action) or world.route_lane_offset()
        if not native:
            # The route lane request stays pending until the target lane has room.
            if lane_change and world.change_lane(1 if lane_change > 0 else -1):
                lane_change = 0
            world.command_speed(executor.next_speed(world.speed))
        world.step()
        gone = ego_gone(world)
        if gone is not None:
            if gone is EgoGone.TELEPORTED:
                log.warning("SUMO teleported the ego at t=%.1f s: the episode ends where it stood", world.time())
            if gone is EgoGone.ARRIVED:
                scorer.arrived()
            else:
                scorer.lost()
            break
        facts = world.facts()
        motion.add(facts.time, facts.speed, world.heading)
        events += infraction_events(spec, scorer.update(facts), facts.progress_m, decide.history)
        motion.reached(facts.time, scorer.rc)
        if scorer.end_reason is not None:
            break
    loop_wall, loop_cpu = time.perf_counter() - loop0, time.process_time() - cpu0
    sim_time = world.time() - setup.time
    motion.reached(world.time(), scorer.rc)  # an arrival completes the route after the last recorded step
    ssm = surrogate_safety(spec, settings, seed)
    events += ending_events(spec, decide.frames, scorer)
    result = case_result(
        spec, agent.name, seed, scorer, decision_counts(decide.frames, decide.latencies),
        route_length_m=route_length, sim_time_s=sim_time, wall_time_s=time.perf_counter() - wall0, ssm=ssm,
        motion=motion_metrics(motion, distance_m=scorer.rc / 100.0 * route_length, duration_s=sim_time,
                              speed_limit=setup.speed_limit))
    log.info("episode end: %s after %.1f s, DS %.1f (RC %.1f, IS %.1f), %d infractions, %d decisions, %d fallbacks, "
             "wall %.1f s", result.end_reason.value if result.end_reason else "?", result.sim_time_s, result.ds,
             result.rc, result.is_, len(result.infractions), result.decisions, result.fallbacks, result.wall_time_s)
    return EpisodeOutput(result=result, frames=decide.frames, events=events, steps=world.step_count - first_step,
                         loop_wall_s=loop_wall, loop_cpu_s=loop_cpu)
