"""Loading a SUMO case: a .sumocfg, or a route file plus a network, with one vehicle named as the ego.

The ego is a vehicle, trip or flow member of the case's demand (``ego_id``), or a vehicle the loop adds on
``ego_route``. Files are read as SUMO reads them (gzipped or not, ``<include>``s, paths relative to the file
that names them), see :mod:`leapad_service.sim.case_files`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from leapad_service.config import Settings
from leapad_service.schemas import CaseSpec
from leapad_service.sim.case_files import (
    CaseError,
    confine,
    file_names,
    iter_with_files,
    parse_root,
    split_file_list,
    sumo_time,
)
from leapad_service.sim.case_identity import identify
from leapad_service.sim.ego_demand import defines_vehicle, find_ego

__all__ = ["CaseError", "case_id_of", "check_contained", "config_files", "load_case", "load_case_for",
           "read_sumocfg"]

#: SUMO option names with their synonyms and one-letter abbreviations, as a .sumocfg may spell them
_OPTION_NAMES = {
    "net-file": ("net-file", "net", "n"),
    "route-files": ("route-files", "routes", "r"),
    "additional-files": ("additional-files", "additional", "a"),
    "begin": ("begin", "b"),
    "end": ("end", "e"),
    "step-length": ("step-length",),
}
_CANONICAL = {name: canonical for canonical, names in _OPTION_NAMES.items() for name in names}
_ROUTE_SUFFIXES = (".xml", ".xml.gz")


def read_sumocfg(path: Path) -> dict[str, str]:
    """Every option of a .sumocfg (the first value of each), the loader's own by their canonical names.

    Options are the elements with a ``value``, in their sections or directly below the root; the config is
    parsed within :mod:`.case_files`' bounds.
    """
    root = parse_root(path, "SUMO config")
    found: dict[str, str] = {}
    for el in root.iter():
        if el is not root and (value := el.get("value")) is not None:
            found.setdefault(_CANONICAL.get(el.tag, el.tag), value)
    return found


def config_files(path: Path, roots: Sequence[Path] | None = None) -> tuple[Path | None, list[Path], list[Path]]:
    """(net, route files, additional files) a .sumocfg names, relative to its folder; with ``roots`` each must
    lie inside them (checked on the names, before anything opens them)."""
    return _files_of(read_sumocfg(path), path.parent, roots)


def _files_of(options: dict[str, str], base: Path,
              roots: Sequence[Path] | None) -> tuple[Path | None, list[Path], list[Path]]:
    net = options.get("net-file")
    net_file = confine(base / net, roots, "net-file", net) if net else None
    routes = split_file_list(options.get("route-files", ""), base, roots, "route file")
    additional = split_file_list(options.get("additional-files", ""), base, roots, "additional file")
    return net_file, routes, additional


def check_contained(path: Path, roots: Sequence[Path]) -> None:
    """Refuse a .sumocfg that reads or writes anything outside ``roots``, or writes at all.

    Every file it names, every file those include (checked before it is opened) and every file their
    elements name (rerouter definitions, images) must lie inside ``roots``; a route or additional file may
    not name an output (detectors, edge data, device files: :func:`.case_files.file_names`), since the loop
    runs SUMO for its own measurements. The network is read too, for its includes and a DTD.
    """
    net_file, routes, additional = config_files(path, roots)
    for kind, files in (("net-file", [net_file] if net_file else []), ("additional file", additional),
                        ("route file", routes)):
        for file in files:
            for where, el in iter_with_files(file, kind, roots):
                for tag, name, writes in file_names(el):
                    if writes:
                        raise CaseError(f"{kind} {file.name}: <{tag}> writes '{name[:200]}': a case may not name "
                                        "outputs (the loop records what it measures); remove it")
                    confine(where.parent / name, roots, f"<{tag}> file", name)


def case_id_of(path: str | Path) -> str:
    """A case's id: its path as given, without the SUMO suffix (unique across towns and route sets)."""
    text = Path(path).as_posix()
    for suffix in (".sumocfg", ".rou.xml.gz", ".rou.xml", ".xml.gz", ".xml"):
        if text.endswith(suffix):
            return text.removesuffix(suffix)
    return text


def load_case(path: str | Path, ego_id: str = "ego", net: str | Path | None = None,
              ego_route: list[str] | None = None, ego_depart: float | None = None,
              root: str | Path | None = None, roots: Sequence[Path] | None = None) -> CaseSpec:
    """Resolve a case file into a :class:`CaseSpec`, checking that every file exists and the ego is defined.

    ``path`` is a ``.sumocfg``, or a route file (``.rou.xml``, gzipped or not) together with ``net``.
    ``ego_route`` (edge ids; gaps between them are filled with the shortest path when SUMO starts) adds the
    ego as a new vehicle departing at ``ego_depart`` (default: when the case begins) instead of taking
    ``ego_id`` from the case's demand. ``root`` is the directory the user named (the fallback scenario root
    of the portable case id, see ``sim.case_identity``). With ``roots``, every file the case names must lie
    inside them, checked before it is opened (see :func:`check_contained` for the full check of an upload).
    """
    path = Path(path)
    if not path.is_file():
        raise CaseError(f"case file not found: {path}")
    config_step = None
    if path.name.endswith(".sumocfg"):
        options = read_sumocfg(path)
        net_file, route_files, additional = _files_of(options, path.parent, roots)
        begin = sumo_time(options.get("begin"), f"{path}: begin") or 0.0
        config_step = sumo_time(options.get("step-length"), f"{path}: step-length")
        if net is not None:
            net_file = confine(Path(net), roots, "--net", str(net))
        if net_file is None:
            raise CaseError(f"{path} names no net-file")
    elif path.name.endswith(_ROUTE_SUFFIXES):
        if net is None:
            raise CaseError(f"{path} is a route file: give the network with --net")
        net_file, route_files, additional, begin = Path(net).resolve(), [path.resolve()], [], 0.0
    else:
        raise CaseError(f"unsupported case file {path}: expected .sumocfg or .rou.xml")
    if not net_file.is_file():
        raise CaseError(f"network file not found: {net_file}")
    for extra in [*additional, *route_files]:
        if not extra.is_file():
            kind = "additional file" if extra in additional else "route file"
            raise CaseError(f"{kind} not found: {extra}")
    demand = [*additional, *route_files]  # SUMO loads additional files first: they may define routes and types
    depart_by: float | None
    if ego_route:
        if defines_vehicle(demand, ego_id):
            raise CaseError(f"--ego-route adds a vehicle '{ego_id}', but {path} already has one: "
                            "choose another --ego-id, or drop --ego-route to drive the existing one")
        depart = begin if ego_depart is None else ego_depart
        if depart < begin:
            raise CaseError(f"the ego would depart at {depart:g} s, before the case begins at {begin:g} s")
        edges, depart_by = list(ego_route), depart
    else:
        if not route_files:
            raise CaseError(f"{path} names no route files (or add the ego with --ego-route)")
        found = find_ego(demand, ego_id, begin)
        edges, depart_by = found.edges, found.depart_by
    identity = identify(path, net_file, route_files, additional, ego_id=ego_id, begin=begin, named_root=root,
                        ego_route=list(ego_route or []), ego_depart=depart_by if ego_route else None)
    return CaseSpec(
        path=path, case_id=identity.case_id, case_hash=identity.case_hash, net_file=net_file,
        route_files=route_files, additional_files=additional, ego_id=ego_id, ego_edges=edges, begin=begin,
        ego_route=list(ego_route or []), ego_depart_by=depart_by, config_step_length=config_step,
    )


def load_case_for(path: str | Path, settings: Settings, net: str | Path | None = None,
                  root: str | Path | None = None) -> CaseSpec:
    """:func:`load_case` with the ego ``settings`` choose (``ego_id``, ``ego_route``, ``ego_depart``)."""
    return load_case(path, ego_id=settings.ego_id, net=net, ego_route=settings.ego_route or None,
                     ego_depart=settings.ego_depart, root=root)
