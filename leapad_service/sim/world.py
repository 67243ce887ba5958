"""The libsumo world: starts a case, reads the ego's state each step and applies the executor's commands.

The modules of the loop that talk to libsumo (or TraCI, see :mod:`.sumo_api`) are this one, :mod:`.sensors`,
:mod:`.lanes`, :mod:`.conflicts` and :mod:`.launch`. One simulation lives per process (libsumo's limit), so
:class:`SumoWorld` reuses it with ``libsumo.load`` between episodes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from leapad_service.config import Settings
from leapad_service.schemas import CaseSpec, EgoState, Observation, Perception, TrafficLightAhead
from leapad_service.sim.case import CaseError
from leapad_service.sim.executor import VehicleLimits
from leapad_service.sim.launch import insertion_deadline, start_case
from leapad_service.sim.route import RouteGeometry
from leapad_service.sim.scoring import ActorKind, Approach, Contact, StepFacts
from leapad_service.sim.sensors import OBJECT_VARS, Sensors
from leapad_service.sim.sumo_api import libsumo
from leapad_service.sim.sumo_ids import is_internal

#: what every step needs (the heading for the comfort figures, sim/motion.py); the rest of the ego's state is
#: read only at decision steps or on events
_EGO_VARS = (libsumo.VAR_SPEED, libsumo.VAR_LANE_ID, libsumo.VAR_LANEPOSITION, libsumo.VAR_ROUTE_INDEX,
             libsumo.VAR_ANGLE)
#: speed mode with every check off (sumo-notes): the agent alone keeps the ego safe
UNSAFE_SPEED_MODE = 32
#: lane-change mode with SUMO's own lane changing off; only the executor's requests happen
EXECUTOR_LANE_CHANGE_MODE = 0
#: extra look-ahead beyond the stop zone at which the next link's state is read [m]; scoring needs the
#: state only inside the stop zone and on the last step before the junction
_APPROACH_MARGIN_M = 1.0
#: a lane with a vehicle standing this close ahead is not changed into [m]; slower than _STANDING it stands [m/s]
_BLOCKED_LANE_M, _STANDING = 15.0, 0.3
#: an oncoming road user that the ego and it would close in on within this long blocks a change into its lane [s]
_ONCOMING_HORIZON_S, _ONCOMING_LOOKAHEAD_M = 4.0, 100.0


@dataclass(frozen=True)
class EgoSetup:
    """What the loop learns about the ego once SUMO has inserted it."""

    route: RouteGeometry
    start_progress_m: float
    limits: VehicleLimits
    speed_limit: float  #: length-weighted mean of the route's lane speed limits [m/s]
    time: float


class SumoWorld:
    """One running SUMO case seen from the ego."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.ego = settings.ego_id
        self._lanes: dict[str, tuple[float, float, str]] = {}  #: length, speed limit, bidi partner ('' if none)
        self.sensors = Sensors(settings)
        self._commanded: float | None = None
        self._prev_lane = ""
        # read once: facts() runs every step
        self._approach_reach = settings.scoring.stop_sign_zone_m + _APPROACH_MARGIN_M
        self._two_steps = 2.0 * settings.step_length
        self._kinds: dict[str, ActorKind] = {}
        self._route: RouteGeometry | None = None
        # libsumo's subscription results by variable; a value's type is its variable's
        self._state: dict[int, Any] = {}
        self._spec: CaseSpec | None = None
        self.step_count = 0
        # SUMO counts time in integer milliseconds and reports ms / 1000: counting them here gives the
        # same float as simulation.getTime() without a call per step.
        self._time_ms = 0
        self._step_ms = 0
        # Two StepFacts filled in turn, so a step allocates none: scoring holds the previous step's.
        self._facts = (StepFacts(0.0, 0.0, "", 0.0), StepFacts(0.0, 0.0, "", 0.0))

    # --- lifecycle -------------------------------------------------------------------------------------------
    def start(self, spec: CaseSpec, seed: int) -> None:
        """Start (or reload) SUMO on ``spec``; raises :class:`CaseError` with SUMO's message on failure."""
        start_case(spec, self.settings, seed)
        self._spec, self.ego = spec, spec.ego_id
        for cache in (self._lanes, self._kinds):
            cache.clear()
        self.sensors.reset(spec.ego_id)
        self._commanded, self._prev_lane, self.step_count = None, "", 0
        self._time_ms = round(libsumo.simulation.getTime() * 1000)
        self._step_ms = round(libsumo.simulation.getDeltaT() * 1000)

    def step(self) -> None:
        """Advance SUMO by one step; SUMO errors (e.g. an unconnected ego route) become :class:`CaseError`."""
        try:
            libsumo.simulationStep()
        except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
            raise CaseError(f"SUMO failed: {exc}") from exc
        self.step_count += 1
        self._time_ms += self._step_ms

    def time(self) -> float:
        """Current simulation time [s] (equal to ``simulation.getTime()``)."""
        return self._time_ms / 1000.0

    def wait_for_ego(self) -> None:
        """Step until SUMO has inserted the ego (the episode starts then)."""
        assert self._spec is not None, "start() comes first"
        deadline, since = insertion_deadline(self._spec, self.settings, self.time())
        while self.ego not in libsumo.simulation.getDepartedIDList():
            if libsumo.simulation.getMinExpectedNumber() == 0:
                raise CaseError(f"the simulation ended without inserting '{self.ego}'")
            if self.time() > deadline:
                raise CaseError(f"SUMO did not insert '{self.ego}' {since}")
            self.step()

    def take_control(self, native: bool) -> EgoSetup:
        """Configure the ego for the agent and subscribe to its state.

        ``native`` leaves SUMO's own driver in charge (safety on) and only caps its speed; otherwise every
        SUMO safety check is turned off and the executor commands the speed.
        """
        v = libsumo.vehicle
        v.setMaxSpeed(self.ego, self.settings.v_max)
        if not native:
            v.setSpeedMode(self.ego, UNSAFE_SPEED_MODE)
            v.setLaneChangeMode(self.ego, EXECUTOR_LANE_CHANGE_MODE)
        edges = list(v.getRoute(self.ego))
        lengths = [libsumo.lane.getLength(f"{e}_0") for e in edges]
        speeds = [libsumo.lane.getMaxSpeed(f"{e}_0") for e in edges]
        self._route = RouteGeometry(edges, lengths)
        v.subscribe(self.ego, _EGO_VARS)
        self._state = v.getSubscriptionResults(self.ego) or self._direct_state()
        start = self._route.progress(
            self._state[libsumo.VAR_ROUTE_INDEX], self._state[libsumo.VAR_LANE_ID],
            self._state[libsumo.VAR_LANEPOSITION],
        )
        total = sum(lengths)
        mean_limit = sum(s * length for s, length in zip(speeds, lengths)) / total if total else 13.89
        return EgoSetup(
            route=self._route, start_progress_m=start, time=self.time(), speed_limit=mean_limit,
            limits=VehicleLimits(accel=v.getAccel(self.ego), decel=v.getEmergencyDecel(self.ego)),
        )

    def _direct_state(self) -> dict[int, Any]:
        v = libsumo.vehicle
        return {
            libsumo.VAR_SPEED: v.getSpeed(self.ego),
            libsumo.VAR_LANE_ID: v.getLaneID(self.ego),
            libsumo.VAR_LANEPOSITION: v.getLanePosition(self.ego),
            libsumo.VAR_ROUTE_INDEX: v.getRouteIndex(self.ego),
            libsumo.VAR_ANGLE: v.getAngle(self.ego),
        }

    # --- per-step reading ------------------------------------------------------------------------------------
    def _lane(self, lane_id: str) -> tuple[float, float, str]:
        info = self._lanes.get(lane_id)
        if info is None:
            lane = libsumo.lane
            info = (lane.getLength(lane_id), lane.getMaxSpeed(lane_id), lane.getBidiLane(lane_id))
            self._lanes[lane_id] = info
        return info

    def ego_present(self) -> bool:
        """Refresh the ego's state; False once SUMO no longer has the ego."""
        state = libsumo.vehicle.getSubscriptionResults(self.ego)
        if not state:
            return False
        self._state = state
        return True

    def ego_teleported(self) -> bool:
        """Whether SUMO took the ego off the road in the last step to teleport it (it stood past
        ``--time-to-teleport``, or could not make a lane change): where it reappears is not a place it drove to."""
        return self.ego in libsumo.simulation.getStartingTeleportIDList()

    def ego_arrived(self) -> bool:
        """Whether the ego left the simulation by arriving at its destination in the last step."""
        return self.ego in libsumo.simulation.getArrivedIDList()

    @property
    def speed(self) -> float:
        """The ego's speed after the last step [m/s]."""
        speed: float = self._state[libsumo.VAR_SPEED]
        return speed

    @property
    def heading(self) -> float:
        """The ego's heading after the last step (SUMO's: 0 = north, clockwise) [deg]."""
        angle: float = self._state[libsumo.VAR_ANGLE]
        return angle

    def facts(self) -> StepFacts:
        """What scoring needs from the last step (call after :meth:`ego_present` returned True).

        The object returned is refilled by the call after next: keep its values, not the object, beyond that.
        """
        st = self._state
        lane_id: str = st[libsumo.VAR_LANE_ID]
        pos: float = st[libsumo.VAR_LANEPOSITION]
        speed: float = st[libsumo.VAR_SPEED]
        approach = None
        if not is_internal(lane_id):
            remaining = self._lane(lane_id)[0] - pos
            if remaining <= self._approach_reach + speed * self._two_steps:
                links = libsumo.vehicle.getNextLinks(self.ego)
                if links:
                    approach = Approach(state=links[0][5], distance=remaining)
        contacts = self._contacts()
        facts = self._facts[self.step_count & 1]
        # Scoring records a position only with a collision or on entering a junction: read it only then.
        if contacts or lane_id != self._prev_lane:
            facts.x, facts.y = libsumo.vehicle.getPosition(self.ego)
        else:
            facts.x = facts.y = 0.0
        self._prev_lane = lane_id
        facts.time, facts.speed, facts.lane_id = self._time_ms / 1000.0, speed, lane_id
        assert self._route is not None, "take_control() comes first"
        facts.progress_m = self._route.progress(st[libsumo.VAR_ROUTE_INDEX], lane_id, pos)
        facts.approach, facts.contacts = approach, contacts
        return facts

    def _contacts(self) -> tuple[Contact, ...]:
        collisions = libsumo.simulation.getCollisions()
        if not collisions:  # the common case: no tuple to build
            return ()
        out = []
        for c in collisions:
            if c.collider == self.ego:
                other, other_type = c.victim, c.victimType
            elif c.victim == self.ego:
                other, other_type = c.collider, c.colliderType
            else:
                continue
            out.append(Contact(other_id=other, kind=self._kind(other), other_type=other_type, sumo_type=c.type,
                               struck=c.victim == self.ego))
        return tuple(out)

    def _kind(self, actor: str) -> ActorKind:
        kind = self._kinds.get(actor)
        if kind is None:
            try:
                libsumo.person.getTypeID(actor)
                kind = ActorKind.PEDESTRIAN
            except libsumo.TraCIException:
                kind = ActorKind.VEHICLE
            self._kinds[actor] = kind
        return kind

    def perceive(self, facts: StepFacts) -> Perception:
        """The sensor reports at a decision step (see :mod:`leapad_service.sim.sensors`)."""
        # One-shot context subscriptions (begin = end = now): SUMO answers them at once and drops them after
        # this step, so it gathers the road users around the ego at decision steps only, not at every step.
        v = libsumo.vehicle
        now, radius = self.time(), self.settings.perception.range_m
        v.subscribeContext(self.ego, libsumo.CMD_GET_VEHICLE_VARIABLE, radius, OBJECT_VARS, now, now)
        v.subscribeContext(self.ego, libsumo.CMD_GET_PERSON_VARIABLE, radius, OBJECT_VARS, now, now)
        return self.sensors.perceive(facts.lane_id, self._state[libsumo.VAR_LANEPOSITION], facts.speed)

    def observe(self, facts: StepFacts, target_speed: float, perceives: bool = False) -> Observation:
        """The agent's view at a decision step."""
        st, v = self._state, libsumo.vehicle
        lane_id = facts.lane_id
        x, y = v.getPosition(self.ego)
        tls = libsumo.vehicle.getNextTLS(self.ego)
        light = TrafficLightAhead(tls_id=tls[0][0], distance=tls[0][2], state=tls[0][3]) if tls else None
        route = self._route
        assert route is not None, "take_control() comes first"
        # model_construct: SUMO's values are already typed; validation would cost every decision step.
        return Observation.model_construct(
            time=facts.time,
            step=self.step_count,
            ego=EgoState.model_construct(
                speed=facts.speed, acceleration=v.getAcceleration(self.ego), target_speed=target_speed,
                x=x, y=y, angle=v.getAngle(self.ego), lane_id=lane_id,
                lane_index=v.getLaneIndex(self.ego), lane_position=st[libsumo.VAR_LANEPOSITION],
                speed_limit=self._lane(lane_id)[1], progress_m=facts.progress_m, route_length_m=route.length,
                waiting_s=self.sensors.waiting(facts.time, facts.speed),
            ),
            traffic_light=light,
            perception=self.perceive(facts) if perceives else None,
        )

    # --- commands --------------------------------------------------------------------------------------------
    def command_speed(self, speed: float) -> None:
        """Make the ego drive at ``speed`` from the next step on."""
        # SUMO keeps a commanded speed until the next command: cruising needs no call per step.
        if speed != self._commanded:
            libsumo.vehicle.setSpeed(self.ego, speed)
            self._commanded = speed

    def route_lane_offset(self) -> int:
        """Lanes to change (+ left, - right) so that the current lane continues along the route."""
        lane_id = self._state[libsumo.VAR_LANE_ID]
        if is_internal(lane_id):
            return 0
        for best in libsumo.vehicle.getBestLanes(self.ego):
            if best[0] == lane_id:
                return int(best[3])
        return 0

    def change_lane(self, direction: int) -> bool:
        """Ask for a one-lane change (+1 left, -1 right) if the target lane has room now; returns if asked."""
        v = libsumo.vehicle
        if direction == 0 or not v.couldChangeLane(self.ego, direction):
            return False
        # A vehicle standing just ahead in the target lane leaves no room to drive there (after passing a
        # parked car, the route's change back waits until the ego is past it).
        leaders = v.getNeighbors(self.ego, 0b011 if direction < 0 else 0b010)
        if any(gap < _BLOCKED_LANE_M and v.getSpeed(other) < _STANDING for other, gap in leaders):
            return False
        if self._oncoming_in(self._state[libsumo.VAR_LANE_ID], direction):
            return False
        v.changeLaneRelative(self.ego, direction, self.settings.step_length)
        return True

    def _oncoming_in(self, lane_id: str, direction: int) -> bool:
        """Whether a road user drives or stands towards the ego, close ahead, in the target lane or its
        continuation along the route: on a two-way (bidi) lane the oncoming traffic shares the lane, and
        SUMO's neighbour query does not report it. The lookahead is the distance both close in
        ``_ONCOMING_HORIZON_S``, at least ``_BLOCKED_LANE_M`` and at most ``_ONCOMING_LOOKAHEAD_M``."""
        v, lane = libsumo.vehicle, libsumo.lane
        edge, index = lane_id.rsplit("_", 1)
        target = f"{edge}_{int(index) + direction}"
        chain: tuple[str, ...] = (target,)
        for best in v.getBestLanes(self.ego):
            if best[0] == target:
                chain += tuple(best[5][1:])  # the continuation starts with the lane itself
                break
        ego_pos, ego_speed = self._state[libsumo.VAR_LANEPOSITION], self._state[libsumo.VAR_SPEED]
        ego_length = v.getLength(self.ego)
        start = 0.0  # where each lane of the chain begins, in the target lane's coordinates
        for lane_ahead in self._with_internal(chain):
            length, _, bidi = self._lane(lane_ahead)
            if start - ego_pos > _ONCOMING_LOOKAHEAD_M:
                break
            if bidi:
                for other in lane.getLastStepVehicleIDs(bidi):
                    front = start + length - v.getLanePosition(other)  # its front, facing the ego
                    ahead = front - ego_pos
                    reach = max(_BLOCKED_LANE_M, (ego_speed + v.getSpeed(other)) * _ONCOMING_HORIZON_S)
                    if front + v.getLength(other) > ego_pos - ego_length and ahead < reach:
                        return True
            start += length
        return False

    def _with_internal(self, chain: tuple[str, ...]) -> list[str]:
        """``chain``'s lanes with the internal lanes that join each to the next: a junction's internal lanes can
        be shared by both directions too, and a vehicle crossing the junction towards the ego is on them."""
        out: list[str] = []
        for lane_id, nxt in zip(chain, (*chain[1:], "")):
            out.append(lane_id)
            for link in libsumo.lane.getLinks(lane_id) if nxt else ():
                if link[0] == nxt:
                    out += self.sensors.lanes.chain(link[4]) if link[4] else ()
                    break
        return out
