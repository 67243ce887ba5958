"""Inputs of the real-network case builder (``build_realworld.py``): a scenario's own files, a network with
pedestrian infrastructure, short windows of its real demand, and pedestrian demand from SUMO's tools.

Nothing here knows any particular network: everything comes from the scenario's .sumocfg named in the
builder's config file.
"""
from __future__ import annotations

import gzip
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import sumo
import sumolib
from sumolib.miscutils import parseTime

BIN = Path(sumo.SUMO_HOME) / "bin"
RANDOM_TRIPS = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
_DEMAND_TAGS = {"vehicle", "trip", "person", "personFlow", "container", "containerFlow"}
_FLOW_TAGS = {"flow", "personFlow", "containerFlow"}
_KEEP_TAGS = {"vType", "vTypeDistribution", "route", "routeDistribution"}
_LANE_REF = re.compile(r"^(?P<edge>.+)_(?P<index>\d+)$")


@dataclass
class Scenario:
    """The files a scenario's .sumocfg names."""

    config: Path
    net: Path
    routes: list[Path]
    additional: list[Path]
    begin: float
    end: float | None
    extra: dict[str, str] = field(default_factory=dict)


def _files(value: str | None, base: Path) -> list[Path]:
    return [(base / p.strip()).resolve() for p in (value or "").split(",") if p.strip()]


def read_scenario(config: Path) -> Scenario:
    """The net, route and additional files and the time window of a scenario's .sumocfg."""
    root = ET.parse(sumolib.openz(str(config), "rb")).getroot()
    values = {el.tag: el.get("value") for el in root.iter() if el.get("value") is not None}
    base = config.parent
    net = _files(values.get("net-file"), base)
    if not net:
        raise ValueError(f"{config} names no net-file")
    return Scenario(
        config=config, net=net[0], routes=_files(values.get("route-files"), base),
        additional=_files(values.get("additional-files"), base),
        begin=parseTime(values.get("begin", "0")), end=parseTime(values["end"]) if values.get("end") else None,
    )


def write_gz(path: Path, text: str) -> None:
    """Gzip ``text`` reproducibly (no timestamp or name in the header)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as gz:
        gz.write(text.encode())


def has_crossings(net_path: Path) -> bool:
    """Whether a network already has pedestrian crossings."""
    with sumolib.openz(str(net_path), "rb") as fh:
        for _, el in ET.iterparse(fh):
            if el.tag == "edge" and el.get("function") == "crossing":
                return True
            el.clear()
    return False


def pedestrianise(src: Path, out: Path) -> dict[str, int]:
    """A copy of ``src`` with sidewalks, crossings and walking areas guessed by netconvert; returns the edges
    whose lanes moved up by one (a sidewalk became their lane 0) and by how much."""
    with tempfile.TemporaryDirectory() as tmp:
        plain = Path(tmp) / "net.net.xml"
        subprocess.run([str(BIN / "netconvert"), "-s", str(src), "-o", str(plain), "--sidewalks.guess", "true",
                        "--crossings.guess", "true", "--walkingareas", "true", "--no-warnings", "true"],
                       check=True, capture_output=True, text=True)
        text = re.sub(r"<!--.*?-->\s*", "", plain.read_text(), flags=re.S)  # dates and absolute paths
        write_gz(out, text)
    before = {e.getID(): e.getLaneNumber() for e in sumolib.net.readNet(str(src)).getEdges()}
    after = sumolib.net.readNet(str(out))
    return {e.getID(): 1 for e in after.getEdges()
            if e.getID() in before and e.getLaneNumber() == before[e.getID()] + 1
            and e.getLanes()[0].allows("pedestrian") and not e.getLanes()[0].allows("passenger")}


def shift_lanes(el: ET.Element, shifted: dict[str, int]) -> None:
    """Renumber the ``lane`` references of an element tree after sidewalks were added below them."""
    for node in el.iter():
        ref = node.get("lane")
        match = _LANE_REF.match(ref) if ref else None
        if match and match.group("edge") in shifted:
            node.set("lane", f"{match.group('edge')}_{int(match.group('index')) + shifted[match.group('edge')]}")


def _top_level(path: Path):
    """The top-level elements of a (possibly gzipped) route or additional file, one at a time, with the
    contents of ``<include href=.../>`` files in their place."""
    with sumolib.openz(str(path), "rb") as fh:
        depth = 0
        for event, el in ET.iterparse(fh, events=("start", "end")):
            if event == "start":
                depth += 1
                continue
            depth -= 1
            if depth == 1 and el.tag == "include":
                yield from _top_level(path.parent / el.get("href", ""))
            elif depth == 1:
                yield el


def _time(el: ET.Element, attr: str, default: float) -> float:
    value = el.get(attr)
    try:
        return parseTime(value) if value is not None else default
    except ValueError:
        return default  # 'triggered' and similar departures: keep their place in the file order


def demand_window(files: list[Path], begin: float, end: float, shifted: dict[str, int]) -> tuple[str, int]:
    """The real demand departing in [begin, end) (flows overlapping it) as one sorted route file; returns the
    file's text and the number of departures it holds."""
    defs: list[str] = []
    items: list[tuple[float, int, str]] = []
    seen: set[tuple[str, str | None]] = set()
    for path in files:
        for el in _top_level(path):
            if el.tag in _KEEP_TAGS:
                if (el.tag, el.get("id")) not in seen:  # SUMO refuses a second definition of an id
                    seen.add((el.tag, el.get("id")))
                    defs.append(ET.tostring(el, encoding="unicode"))
            elif el.tag in _FLOW_TAGS:
                if _time(el, "begin", 0.0) < end and _time(el, "end", float("inf")) > begin:
                    shift_lanes(el, shifted)
                    items.append((_time(el, "begin", 0.0), len(items), ET.tostring(el, encoding="unicode")))
            elif el.tag in _DEMAND_TAGS and begin <= _time(el, "depart", begin) < end:
                shift_lanes(el, shifted)
                items.append((_time(el, "depart", begin), len(items), ET.tostring(el, encoding="unicode")))
            el.clear()
    items.sort()
    body = "".join(d.strip() + "\n" for d in defs) + "".join(t.strip() + "\n" for *_, t in items)
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n{body}</routes>\n', len(items)


def additional_copy(path: Path, shifted: dict[str, int], lengths: dict[str, float] | None = None) -> str | None:
    """An additional file without the outputs it would write next to itself (detectors, edge data), lanes
    renumbered and positions kept on their lanes (``lengths``: lane lengths of the network it will run on);
    None when nothing of it is left."""
    keep = []
    for el in _top_level(path):
        if el.get("file") is None:
            shift_lanes(el, shifted)
            if lengths:
                _clamp_positions(el, lengths)
            keep.append(ET.tostring(el, encoding="unicode").strip())
        el.clear()
    if not keep:
        return None
    return '<?xml version="1.0" encoding="UTF-8"?>\n<additional>\n' + "\n".join(keep) + "\n</additional>\n"


def _clamp_positions(el: ET.Element, lengths: dict[str, float]) -> None:
    """Keep stopping places on their lane: guessed crossings shorten lanes at junctions."""
    length = lengths.get(el.get("lane", ""))
    if length is None:
        return
    for attr in ("startPos", "endPos"):
        value = el.get(attr)
        if value is not None and float(value) > length - 0.1:
            el.set(attr, f"{max(length - 0.1, 0.0):.2f}")
    start, end = el.get("startPos"), el.get("endPos")
    if start and end and float(start) > float(end) - 1.0:
        el.set("startPos", f"{max(float(end) - 1.0, 0.0):.2f}")


def lane_lengths(net_path: Path) -> dict[str, float]:
    """Every normal lane's length."""
    return {lane.getID(): lane.getLength() for e in sumolib.net.readNet(str(net_path)).getEdges()
            for lane in e.getLanes()}


def pedestrian_demand(net_path: Path, near: tuple[float, float], radius: float, begin: float, end: float,
                      period: float, seed: int, prefix: str) -> str:
    """Walks from and to the sidewalks within ``radius`` of ``near``, by ``randomTrips.py --pedestrians`` with
    source and destination weights on those sidewalks; returns the person file's text."""
    net = sumolib.net.readNet(str(net_path))
    x0, y0 = near
    edges = sorted(e.getID() for e in net.getEdges() if e.allows("pedestrian") and any(
        (x - x0) ** 2 + (y - y0) ** 2 <= radius * radius for x, y in e.getShape()))
    weights = "".join(f'    <edge id="{e}" value="1"/>\n' for e in edges)
    with tempfile.TemporaryDirectory() as tmp:
        pfx = Path(tmp) / "w"
        for suffix in (".src.xml", ".dst.xml"):
            (pfx.parent / f"w{suffix}").write_text(
                f'<edgedata>\n  <interval begin="0" end="1e9">\n{weights}  </interval>\n</edgedata>\n')
        out = Path(tmp) / "peds.rou.xml"
        # -r too: validating trips writes the routed file to ./routes.rou.xml unless told where
        subprocess.run([sys.executable, str(RANDOM_TRIPS), "-n", str(net_path), "--pedestrians", "-o", str(out),
                        "-r", str(Path(tmp) / "routed.rou.xml"),
                        "-b", str(begin), "-e", str(end), "-p", str(period), "--seed", str(seed),
                        "--weights-prefix", str(pfx), "--prefix", prefix, "--min-distance", "30",
                        "--max-distance", str(3 * radius), "--validate"],
                       check=True, capture_output=True, text=True)
        return re.sub(r"<!--.*?-->\s*", "", out.read_text(), flags=re.S)


