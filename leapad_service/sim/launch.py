"""Starting SUMO on a case: its command line, the one simulation per process, and an ego the loop adds.

The loop always runs SUMO at ``Settings.step_length`` (``LEAPAD_STEP_LENGTH``, default 0.1 s), whatever step
the case's .sumocfg asks for: the executor's PID, the scoring rules (stop-sign speeds, blocked time) and the
decision rate (``decision_hz``, a whole number of steps) are defined on it. A different config step is logged.

SUMO is never handed a case's own .sumocfg (``-c``): every option in one applies, outputs and logs included,
and a case may come from an upload. The loop writes the command line itself from what the case loader
resolved (network, routes, additional files, begin) plus the config's options that only shape the simulation
(:data:`KEPT_OPTIONS`: end, teleports, insertion, pedestrians, routing, ...). Every other option (outputs,
``log``, ``save-configuration``, ``output-prefix``, GUI settings, weight files) is dropped, and the dropped
names are logged. The one output SUMO writes is the loop's own: the ego's SSM device (``Settings.ssm``, see
:mod:`.ssm`) into the run's own directory, complete once :func:`finish_case` has closed the simulation.
"""

from __future__ import annotations

import logging
import os

import sumo

from leapad_service.config import Settings
from leapad_service.schemas import CaseSpec
from leapad_service.sim.case import read_sumocfg
from leapad_service.sim.case_files import CaseError
from leapad_service.sim.ssm import device_options, ssm_file
from leapad_service.sim.sumo_api import GUI, TRACI, libsumo

log = logging.getLogger(__name__)

_started = False
#: the ego SUMO's SSM device goes to in this process: libsumo (SUMO 1.28) reads --device.ssm.explicit at the first
#: simulation of a process and keeps that list for every later one, so only this ego id can be measured here
_ssm_ego: str | None = None
_GUI_ZOOM = 600.0  #: percent; about 100 m around the ego in a default window


def sumo_binary(gui: bool = False) -> str:
    """Path of the ``sumo`` (or ``sumo-gui``) binary shipped by the eclipse-sumo wheel (no SUMO_HOME needed)."""
    return os.path.join(sumo.SUMO_HOME, "bin", "sumo-gui" if gui else "sumo")


#: options of a case's .sumocfg that the loop passes on: they shape the simulation and name no file
KEPT_OPTIONS = frozenset({
    "end", "step-method.ballistic", "extrapolate-departpos", "lateral-resolution", "route-steps",
    "no-internal-links", "ignore-junction-blocker", "ignore-route-errors", "ignore-accidents",
    "intermodal-collision.action", "collision.stoptime", "intermodal-collision.stoptime",
    "collision.check-junctions.mingap", "collision.mingap-factor", "keep-after-arrival", "max-num-vehicles",
    "max-num-persons", "max-num-teleports", "scale", "scale-suffix", "waiting-time-memory", "startup-wait-threshold",
    "max-depart-delay", "sloppy-insert", "eager-insert", "emergency-insert", "insertion-checks",
    "random-depart-offset", "slope-centered", "time-to-impatience", "emergencydecel.warning-threshold",
    "parking.maneuver", "use-stop-ended", "use-stop-started", "routing-algorithm", "replay-rerouting",
})
#: families of such options (a name ending in output, file or prefix is never kept, whatever its family)
KEPT_PREFIXES = ("time-to-teleport.", "lanechange.", "tls.", "railsignal", "default.", "pedestrian.", "weights.",
                 "persontrip.", "railway.", "device.rerouting.", "person-device.rerouting.", "overhead-wire.")
#: what the loader has turned into files and times already, or the loop sets itself: not dropped, replaced
_REPLACED = frozenset({"net-file", "route-files", "additional-files", "begin", "step-length", "seed",
                       "collision.action", "collision.check-junctions", "time-to-teleport", "no-step-log",
                       "no-warnings", "verbose", "duration-log.disable"})


def kept_option(name: str) -> bool:
    """Whether the loop passes a .sumocfg option on to SUMO (see the module docstring)."""
    if name.endswith(("output", "file", "files", "prefix")):
        return False
    return name in KEPT_OPTIONS or name.startswith(KEPT_PREFIXES)


def case_options(spec: CaseSpec) -> tuple[list[str], list[str]]:
    """The case's files and kept options as command-line arguments, and the names of the options dropped."""
    args = ["-n", str(spec.net_file), "-b", repr(spec.begin)]
    if spec.route_files:
        args += ["-r", ",".join(str(p) for p in spec.route_files)]
    if spec.additional_files:
        args += ["-a", ",".join(str(p) for p in spec.additional_files)]
    if not spec.path.name.endswith(".sumocfg"):
        return args, []
    dropped = []
    for name, value in read_sumocfg(spec.path).items():
        if kept_option(name):
            args.append(f"--{name}={value}")  # one argument: a value starting with '-' stays a value
        elif name not in _REPLACED:
            dropped.append(name)
    return args, dropped


def sumo_args(spec: CaseSpec, settings: Settings, seed: int) -> list[str]:
    """Command-line options for one episode of ``spec``: the case's files and kept options, then the loop's."""
    s = settings
    args, dropped = case_options(spec)
    if dropped:
        log.info("case %s: options of its config the loop does not pass on to SUMO: %s", spec.case_id,
                 ", ".join(sorted(dropped)[:20]))
    return args + [
        "--step-length", str(s.step_length),
        "--collision.check-junctions", "true",
        "--collision.action", "warn",  # CARLA goes on after a collision, so must SUMO
        "--seed", str(seed),
        "--time-to-teleport", str(s.time_to_teleport_s),
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--verbose", "false",
        "--duration-log.disable", "true",
        *(["--start", "--quit-on-end", "--delay", str(s.gui_delay_ms)] if GUI else []),
        *(device_options(spec.ego_id, s.ssm, ssm_file(s.ssm, spec.case_id, seed)) if s.ssm.enabled else []),
        *s.sumo_extra_args,
    ]


def start_case(spec: CaseSpec, settings: Settings, seed: int) -> None:
    """Start SUMO on ``spec`` in this process (or reload it) and add the ego if the loop adds it."""
    global _started, _ssm_ego
    if settings.gui != GUI or (settings.gui or settings.traci) != TRACI:
        raise CaseError("the GUI and TraCI are chosen when the loop's modules are first imported: set "
                        "LEAPAD_GUI=true (as `leapad eval --gui` does) or LEAPAD_TRACI=true before")
    if spec.config_step_length is not None and abs(spec.config_step_length - settings.step_length) > 1e-9:
        log.info("case %s: its config asks for %g s steps; the loop runs SUMO at %g s (LEAPAD_STEP_LENGTH)",
                 spec.case_id, spec.config_step_length, settings.step_length)
    args = sumo_args(spec, settings, seed)
    if settings.ssm.enabled:  # SUMO creates the file, not its folder
        ssm_file(settings.ssm, spec.case_id, seed).parent.mkdir(parents=True, exist_ok=True)
        _ssm_ego = spec.ego_id if _ssm_ego is None else _ssm_ego
    try:
        if _started:
            libsumo.load(args)
        else:
            libsumo.start([sumo_binary(GUI), *args])
            _started = True
    except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
        raise CaseError(f"SUMO could not load {spec.path}: {exc}") from exc
    if spec.ego_route:
        add_ego(spec, settings)


def ssm_measures(ego_id: str) -> bool:
    """Whether SUMO's SSM device in this process is on ``ego_id``: over TraCI every simulation is a new SUMO, with
    libsumo only the process's first SSM ego is equipped (see :data:`_ssm_ego`)."""
    return TRACI or _ssm_ego == ego_id


def finish_case() -> None:
    """Close this process's simulation, so that SUMO writes out what it holds back until then (the SSM device's
    conflicts); the next :func:`start_case` starts a new one, which costs about what a reload does."""
    global _started
    if _started:
        libsumo.close()
        _started = False


def add_ego(spec: CaseSpec, settings: Settings) -> None:
    """Add the ego on ``spec.ego_route``: consecutive edges that do not touch are joined by SUMO's shortest path
    for the ego's vehicle type, so a user may give just the origin, a few via edges and the destination."""
    given = spec.ego_route
    edges = [given[0]]
    try:
        for nxt in given[1:]:
            path = libsumo.simulation.findRoute(edges[-1], nxt, vType=settings.ego_type).edges
            if not path:
                raise CaseError(f"--ego-route: no path from edge '{edges[-1]}' to '{nxt}' for vehicle type "
                                f"'{settings.ego_type}'")
            edges += list(path[1:])
        route_id = f"{spec.ego_id}@leapad"
        libsumo.route.add(route_id, edges)
        libsumo.vehicle.add(spec.ego_id, route_id, typeID=settings.ego_type, depart=repr(spec.ego_depart_by),
                            departLane="best", departSpeed="0")
    except libsumo.TraCIException as exc:
        raise CaseError(f"--ego-route {' '.join(given)}: {exc}") from exc
    log.debug("case %s: ego '%s' added on %d edges", spec.case_id, spec.ego_id, len(edges))


def follow_ego(ego_id: str) -> None:
    """In sumo-gui, keep the view on the ego (a no-op with libsumo)."""
    if GUI:
        libsumo.gui.trackVehicle(libsumo.gui.DEFAULT_VIEW, ego_id)
        libsumo.gui.setZoom(libsumo.gui.DEFAULT_VIEW, _GUI_ZOOM)


def insertion_deadline(spec: CaseSpec, settings: Settings, now: float) -> tuple[float, str]:
    """The simulation time by which SUMO must have inserted the ego, and what that time is counted from.

    A full network may delay an insertion, so the grace ``insertion_timeout_s`` runs from the ego's planned
    departure (from the case start when the demand leaves it to run time).
    """
    grace = settings.scoring.insertion_timeout_s
    if spec.ego_depart_by is None or spec.ego_depart_by <= now:
        return now + grace, f"within {grace:g} s of the case start"
    return spec.ego_depart_by + grace, f"within {grace:g} s of its planned departure at {spec.ego_depart_by:g} s"
