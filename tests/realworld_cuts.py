"""Cases cut from the development networks (sumo_scenarios/realworld/): one junction or road of a real city
network with scripted traffic that brings about one kind of deadlock for a teacher that waits where it should
not. Each builder writes the routes, additional files and a .sumocfg into a directory, names the network by its
path in the repository and returns the .sumocfg path.

The junctions are picked by what SUMO's network says about them, the way a user would find them in their own
city: their link states, internal lanes and lanes shared by both directions. Only the tests name them.
"""

from __future__ import annotations

from pathlib import Path

from repo_paths import ROOT

BERLIN = ROOT / "sumo_scenarios" / "realworld" / "Doerpfeldstr" / "net.net.xml.gz"
EGO_TYPE = ('<vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" '
            'maxSpeed="8.3" sigma="0"/>')
OPTIONS = ('<processing><collision.check-junctions value="true"/><collision.action value="warn"/>'
           '<time-to-teleport value="300"/></processing><report><no-step-log value="true"/></report>')

# A signalised junction where a bicycle lane runs beside the car lane into it; both go straight on onto the same
# single lane, the car lane with a priority green (G), the bicycle lane with a green that must give way (g).
GREEN_MERGE_TLS = "cluster_101333380_1652675105_1704693841_2169462573_#17more"
GREEN_MERGE_GREEN = "ggggGGGgGrrrrrrrrrrrrrrrrrrGGrrrrrrrrrrGrrGG"  #: that junction's phase with G and g as above
GREEN_MERGE_EGO = "-152839428.39 679901152#0 206889086#1 152839448#0 541676219"
GREEN_MERGE_BIKES = "679901152#0 206889086#1 152839448#0"
#: the junction's light turns green for the ego at this time [s]
GREEN_AT = 25.0


def _case(workdir: Path, routes: str, additional: str = "", net: Path = BERLIN) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "routes.rou.xml").write_text(f"<routes>\n{routes}\n</routes>\n")
    add = ""
    if additional:
        (workdir / "case.add.xml").write_text(f"<additional>\n{additional}\n</additional>\n")
        add = '<additional-files value="case.add.xml"/>'
    cfg = workdir / "case.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="routes.rou.xml"/>{add}'
                   f"</input>{OPTIONS}</configuration>\n")
    return cfg


def green_merge_stream(workdir: Path, period: float = 1.5) -> Path:
    """The ego waits at the junction's red light in the car lane; a stream of cyclists (one every ``period``
    seconds) queues beside it in the bicycle lane and keeps coming. At ``GREEN_AT`` both links turn green: the
    ego's with priority, the cyclists', which merge into the ego's lane after the junction, without."""
    red = "r" * len(GREEN_MERGE_GREEN)
    program = (f'<tlLogic id="{GREEN_MERGE_TLS}" type="static" programID="green_merge" offset="0">'
               f'<phase duration="{GREEN_AT:.0f}" state="{red}"/><phase duration="9999" state="{GREEN_MERGE_GREEN}"/>'
               "</tlLogic>")
    routes = (f' {EGO_TYPE}\n <vType id="bike" vClass="bicycle" sigma="0"/>\n'
              f' <flow id="bikes" type="bike" begin="0" end="400" period="{period}" departLane="1" departPos="0" '
              f'departSpeed="max"><route edges="{GREEN_MERGE_BIKES}"/></flow>\n'
              ' <vehicle id="ego" type="ego_type" depart="4" departLane="1" departPos="5" departSpeed="0">'
              f'<route edges="{GREEN_MERGE_EGO}"/></vehicle>')
    return _case(workdir, routes, program)

# A street whose two directions share their inner lane (SUMO bidi lanes; each direction has its own outer lane)
# on both sides of a junction cluster, whose internal lanes for that inner lane are shared as well.
SHARED_EGO = "178028204#4 178028204#9 178028204#9.13 -20553068#3 -20553068#2 -20553068#1 20553015#0"
SHARED_ONCOMING = "-178028204#9 -178028204#9.72"
SHARED_LEFT_TURN = "23913525#0"  #: where the oncoming traffic in the shared lane turns left, across the ego's path
SHARED_STRAIGHT = "-178028204#4 -178028204#3"


def shared_lane_standoff(workdir: Path) -> Path:
    """The ego drives in the shared inner lane towards the junction; oncoming cars come the other way in the
    same lane (to turn left at the junction) one every 6 s, and in their own outer lane one every 5 s."""
    routes = (f' {EGO_TYPE}\n <vType id="car" vClass="passenger" sigma="0"/>\n'
              ' <flow id="shared" type="car" begin="0" end="400" period="6" departLane="2" departPos="15" '
              f'departSpeed="max"><route edges="{SHARED_ONCOMING} {SHARED_LEFT_TURN}"/></flow>\n'
              ' <flow id="own" type="car" begin="0" end="400" period="5" departLane="1" departPos="15" '
              f'departSpeed="max"><route edges="{SHARED_ONCOMING} {SHARED_STRAIGHT}"/></flow>\n'
              ' <vehicle id="ego" type="ego_type" depart="20" departLane="2" departPos="5" departSpeed="0">'
              f'<route edges="{SHARED_EGO}"/></vehicle>')
    return _case(workdir, routes)


def shared_lane_return(workdir: Path) -> Path:
    """The ego in its own outer lane 40 m into the edge before the junction at 8 m/s, its route's lane beside
    it the shared inner one; an oncoming car at 8 m/s that turns left at the junction, so in that lane's other
    direction, about 55 m ahead along the ego's path through the junction (they would meet in under 4 s)."""
    routes = (f' {EGO_TYPE}\n'
              ' <vehicle id="ego" type="ego_type" depart="0" departLane="1" departPos="40" departSpeed="8">'
              f'<route edges="{SHARED_EGO}"/></vehicle>\n'
              ' <vehicle id="oncoming" depart="0" departLane="2" departPos="55" departSpeed="8">'
              f'<route edges="{SHARED_ONCOMING} {SHARED_LEFT_TURN}"/></vehicle>')
    return _case(workdir, routes)
