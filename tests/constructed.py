"""Small hand-built SUMO cases with one known hazard each, made with netconvert from plain XML.

Each builder writes a complete case (net, routes, additional files, .sumocfg) into a directory and returns
the .sumocfg path. The ego drives west to east over junction B: A --AB--> B --BC--> C, with a side road
N --NB--> B --BS--> S crossing it.
"""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

from leapad_service.sim.launch import sumo_binary

NODES = """<nodes>
 <node id="A" x="0" y="0"/> <node id="B" x="200" y="0" type="{btype}"/> <node id="C" x="400" y="0"/>
 <node id="N" x="200" y="100"/> <node id="S" x="200" y="-100"/>
</nodes>"""
EDGES = """<edges>
 <edge id="AB" from="A" to="B" numLanes="1" speed="13.89" priority="{main}"/>
 <edge id="BC" from="B" to="C" numLanes="1" speed="13.89" priority="{main}"/>
 <edge id="NB" from="N" to="B" numLanes="1" speed="13.89" priority="2"/>
 <edge id="BS" from="B" to="S" numLanes="1" speed="13.89" priority="2"/>
</edges>"""
EGO = """<vType id="ego_type" accel="2.6" decel="4.5" emergencyDecel="9" length="4.5" maxSpeed="8.3"/>
 <vehicle id="ego" type="ego_type" depart="{depart}" departSpeed="0" departLane="best">
  <route edges="AB BC"/>
 </vehicle>"""


def netconvert(workdir: Path, btype: str, main_priority: int = 1, sidewalks: bool = False) -> Path:
    """Build the cross-shaped network with junction B of type ``btype``."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "n.nod.xml").write_text(NODES.format(btype=btype))
    (workdir / "e.edg.xml").write_text(EDGES.format(main=main_priority))
    net = workdir / "net.net.xml"
    cmd = [str(Path(sumo_binary()).with_name("netconvert")), "-n", "n.nod.xml", "-e", "e.edg.xml",
           "-o", net.name, "--no-turnarounds", "--tls.default-type", "static"]
    if sidewalks:
        cmd += ["--sidewalks.guess", "--crossings.guess"]
    subprocess.run(cmd, cwd=workdir, check=True, capture_output=True)
    return net


def write_case(workdir: Path, others: str = "", depart: float = 0.0, additional: str | None = None) -> Path:
    """Write the ego's route file, one for ``others`` (SUMO wants each file in departure order) and a .sumocfg."""
    (workdir / "ego.rou.xml").write_text(f"<routes>\n {EGO.format(depart=depart)}\n</routes>\n")
    routes = "ego.rou.xml"
    if others:
        (workdir / "others.rou.xml").write_text(f"<routes>\n {others}\n</routes>\n")
        routes += ",others.rou.xml"
    add = ""
    if additional is not None:
        (workdir / "case.add.xml").write_text(f"<additional>\n{additional}\n</additional>\n")
        add = '<additional-files value="case.add.xml"/>'
    cfg = workdir / "case.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="net.net.xml"/><route-files value="{routes}"/>{add}'
        "</input></configuration>\n"
    )
    return cfg


def tls_link_count(net: Path, tls_id: str = "B") -> int:
    """Number of signal links of ``tls_id`` (the length of its state strings)."""
    for tl in ET.parse(net).getroot().iter("tlLogic"):
        if tl.get("id") == tls_id:
            return len(tl.find("phase").get("state"))
    raise ValueError(f"no tlLogic {tls_id} in {net}")


def clean(workdir: Path) -> Path:
    """An empty road through a priority junction on the major road."""
    netconvert(workdir, "priority", main_priority=3)
    return write_case(workdir)


def rear_end(workdir: Path) -> Path:
    """A car standing in the ego lane 120 m ahead for the whole episode."""
    netconvert(workdir, "priority", main_priority=3)
    lead = ('<vehicle id="lead" depart="0" departPos="110" departSpeed="0"><route edges="AB BC"/>'
            '<stop lane="AB_0" endPos="115" duration="10000"/></vehicle>')
    return write_case(workdir, others=lead, depart=1.0)


def pedestrian(workdir: Path) -> Path:
    """A careless pedestrian (ignores approaching vehicles) on the crossing over the ego's road at B."""
    netconvert(workdir, "priority", main_priority=3, sidewalks=True)
    person = ('<vType id="careless_ped" vClass="pedestrian" maxSpeed="0.5" jmIgnoreFoeProb="1" '
              'jmIgnoreFoeSpeed="100" jmCrossingGap="0"/>'
              '<person id="ped" type="careless_ped" depart="10" departPos="95">'
              '<walk edges="NB BS" arrivalPos="5"/></person>')
    return write_case(workdir, others=person)


def red_light(workdir: Path) -> Path:
    """Junction B's light stays red for everybody."""
    net = netconvert(workdir, "traffic_light")
    n = tls_link_count(net)
    program = f'<tlLogic id="B" type="static" programID="all_red" offset="0"><phase duration="9999" state="{"r" * n}"/></tlLogic>'
    return write_case(workdir, additional=program)


def stop_sign(workdir: Path) -> Path:
    """The ego's road is the minor road of a priority_stop junction."""
    netconvert(workdir, "priority_stop", main_priority=1)
    return write_case(workdir)


def signalized(workdir: Path) -> Path:
    """A normal fixed-time signal at B (the expert must wait for green)."""
    netconvert(workdir, "traffic_light")
    return write_case(workdir)


TWO_WAY_EDGES = """<edges>
 <edge id="AB" from="A" to="B" numLanes="2" speed="13.89" spreadType="center" bidi="BA"/>
 <edge id="BA" from="B" to="A" numLanes="2" speed="13.89" spreadType="center" bidi="AB"/>
</edges>"""


def two_way_road(workdir: Path, oncoming_pos: float | None, oncoming_speed: float = 0.0) -> Path:
    """A 300 m road of two lanes that both directions share (SUMO bidi edges: AB_1 is BA_0). The ego departs
    in AB_0 at 50 m, 5 m/s; an oncoming car departs in BA_0 at ``oncoming_pos`` (its own lane's coordinates)
    with ``oncoming_speed``, standing there for the episode if that is 0."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "n.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/><node id="B" x="300" y="0"/></nodes>')
    (workdir / "e.edg.xml").write_text(TWO_WAY_EDGES)
    cmd = [str(Path(sumo_binary()).with_name("netconvert")), "-n", "n.nod.xml", "-e", "e.edg.xml",
           "-o", "net.net.xml", "--no-turnarounds"]
    subprocess.run(cmd, cwd=workdir, check=True, capture_output=True)
    ego = ('<vehicle id="ego" depart="0" departPos="50" departSpeed="5" departLane="0">'
           '<route edges="AB"/></vehicle>')
    oncoming = ""
    if oncoming_pos is not None:
        stop = "" if oncoming_speed else f'<stop lane="BA_0" endPos="{oncoming_pos + 5}" duration="1000"/>'
        oncoming = (f'<vehicle id="oncoming" depart="0" departPos="{oncoming_pos}" departSpeed="{oncoming_speed}" '
                    f'departLane="0"><route edges="BA"/>{stop}</vehicle>')
    (workdir / "r.rou.xml").write_text(f"<routes>\n {ego}\n {oncoming}\n</routes>\n")
    cfg = workdir / "case.sumocfg"
    cfg.write_text('<configuration><input><net-file value="net.net.xml"/><route-files value="r.rou.xml"/>'
                   "</input></configuration>\n")
    return cfg
