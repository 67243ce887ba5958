"""Hostile case bundles, built by the tests: a small valid case, and one probe per way an upload can reach
outside its bundle, write files, or blow up the server's memory.

A bundle is a dict of zip member name -> bytes, ``city/...``; :func:`zipped` packs it. The valid case needs no
SUMO to pass the upload check (the network is only looked for and hashed there).
"""

from __future__ import annotations

import gzip
import io
import zipfile

NET = b'<?xml version="1.0"?>\n<net version="1.20"><location netOffset="0,0"/></net>\n'
ROUTES = (b'<routes><route id="r" edges="a b"/><vehicle id="ego" route="r" depart="0"/></routes>\n')


def sumocfg(extra: str = "", additional: str = "", routes: str = "routes.rou.xml", net: str = "net.net.xml") -> bytes:
    """A .sumocfg of the valid case, with ``extra`` options and ``additional`` files."""
    add = f'<additional-files value="{additional}"/>' if additional else ""
    return (f'<configuration><input><net-file value="{net}"/><route-files value="{routes}"/>{add}</input>'
            f'{extra}</configuration>').encode()


def valid() -> dict[str, bytes]:
    """The case every probe starts from: it passes the upload check."""
    return {"city/case.sumocfg": sumocfg(), "city/net.net.xml": NET, "city/routes.rou.xml": ROUTES}


def zipped(files: dict[str, bytes]) -> bytes:
    """The bundle as a zip archive."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in files.items():
            zf.writestr(name, data)
    return buf.getvalue()


def config_outputs(outside: str) -> dict[str, bytes]:
    """Point 1: the config names outputs and a log outside (SUMO would write them as the API's user)."""
    extra = (f'<output><fcd-output value="{outside}/fcd.xml"/><summary-output value="../../../summary.xml"/>'
             f'<save-configuration value="{outside}/saved.sumocfg"/><output-prefix value="{outside}/p-"/></output>'
             f'<report><log value="{outside}/log.txt"/></report><time><end value="3"/></time>')
    return {**valid(), "city/case.sumocfg": sumocfg(extra)}


def additional_output(outside: str) -> dict[str, bytes]:
    """Point 1: an additional file's edge data written outside."""
    add = f'<additional><edgeData id="d" file="{outside}/edgedata.xml"/></additional>'.encode()
    return {**valid(), "city/case.sumocfg": sumocfg(additional="out.add.xml"), "city/out.add.xml": add}


def device_output(outside: str) -> dict[str, bytes]:
    """Point 1: a vehicle type's SSM device file, set by a generic parameter in the route file."""
    routes = (f'<routes><vType id="t"><param key="has.ssm.device" value="true"/><param key="device.ssm.file" '
              f'value="{outside}/ssm.xml"/></vType><route id="r" edges="a b"/>'
              '<vehicle id="ego" type="t" route="r" depart="0"/></routes>').encode()
    return {**valid(), "city/routes.rou.xml": routes}


def include_outside(target: str) -> dict[str, bytes]:
    """Point 2: an include before the ego that points outside the bundle."""
    routes = f'<routes><include href="{target}"/><route id="r" edges="a b"/><vehicle id="ego" route="r" depart="0"/></routes>'
    return {**valid(), "city/routes.rou.xml": routes.encode()}


def additional_outside(target: str) -> dict[str, bytes]:
    """Point 2: an additional file outside the bundle."""
    return {**valid(), "city/case.sumocfg": sumocfg(additional=target)}


def expanded_name() -> dict[str, bytes]:
    """Point 2: SUMO expands ${VAR} in file names, so a name with one may point anywhere."""
    return {**valid(), "city/case.sumocfg": sumocfg(additional="${HOME}/x.add.xml")}


def gzip_bomb_config(elements: int = 5_000_000) -> dict[str, bytes]:
    """Point 3: a gzipped .sumocfg of millions of elements (a few kilobytes in the zip)."""
    body = b"<configuration>" + b"<x/>" * elements + b"</configuration>"
    return {**valid(), "city/case.sumocfg": gzip.compress(body, 9)}


def gzip_bomb_routes(megabytes: int) -> dict[str, bytes]:
    """Point 3: a gzipped route file that decompresses to ``megabytes`` of blanks before the ego."""
    body = b"<routes>" + b" " * (megabytes << 20) + ROUTES.removeprefix(b"<routes>")
    return {**valid(), "city/routes.rou.xml": gzip.compress(body, 9)}


def huge_element(megabytes: int = 64) -> dict[str, bytes]:
    """Point 3: one top-level element with millions of children (plain XML, well inside the size caps)."""
    child = b'<param key="k" value="v"/>'
    routes = (b'<routes><vType id="t">' + child * ((megabytes << 20) // len(child)) + b"</vType>"
              + ROUTES.removeprefix(b"<routes>"))
    return {**valid(), "city/routes.rou.xml": routes}


def huge_attribute(megabytes: int = 64) -> dict[str, bytes]:
    """Point 3: one attribute of ``megabytes`` (expat holds a whole tag before it reports it)."""
    routes = b'<routes><vType id="' + b"x" * (megabytes << 20) + b'"/>' + ROUTES.removeprefix(b"<routes>")
    return {**valid(), "city/routes.rou.xml": routes}


def include_fanout() -> dict[str, bytes]:
    """Point 3: includes that fan out (each file includes the next twice: 2^12 reads of a tiny bundle)."""
    files = valid()
    for n in range(12):
        files[f"city/inc{n}.xml"] = f'<routes><include href="inc{n + 1}.xml"/><include href="inc{n + 1}.xml"/></routes>'.encode()
    files["city/inc12.xml"] = b"<routes/>"
    files["city/routes.rou.xml"] = b'<routes><include href="inc0.xml"/>' + ROUTES.removeprefix(b"<routes>")
    return files


def external_dtd() -> dict[str, bytes]:
    """Point 4: an external DTD inside the bundle, named by the route file (sumo would resolve it)."""
    routes = b'<?xml version="1.0"?>\n<!DOCTYPE routes SYSTEM "routes.dtd">\n' + ROUTES
    return {**valid(), "city/routes.rou.xml": routes, "city/routes.dtd": b'<!ENTITY x SYSTEM "/etc/hostname">'}


def entity_bomb() -> dict[str, bytes]:
    """Point 4: the billion laughs in the network file."""
    lol = "".join(f'<!ENTITY l{n} "{f"&l{n - 1};" * 10}">' for n in range(1, 10))
    net = f'<?xml version="1.0"?><!DOCTYPE net [<!ENTITY l0 "lol">{lol}]><net a="&l9;"/>'.encode()
    return {**valid(), "city/net.net.xml": net}
