#!/usr/bin/env python
"""Build development cases on real SUMO networks (the scenarios named in a config file).

Usage::

    .venv/bin/python sumo_scenarios/build_realworld.py [--config sumo_scenarios/realworld_cases.json]
        [--only NAME] [--jobs N]

For every network of the config: ego routes (sumolib shortest paths between seeded random edges) of these
kinds, each a ``.sumocfg`` with a short window of the scenario's own demand around the ego's departure:

- ``signals``: through at least one signalised junction;
- ``crossings``: a left or right turn over a pedestrian crossing, with pedestrian demand around that junction
  (``randomTrips.py --pedestrians``; sidewalks, crossings and walking areas guessed by ``netconvert`` where
  the network has none);
- ``ped_turn``: the same, plus pedestrians who step from the kerb onto that crossing while the ego arrives;
- ``ped_standing``: the same, plus pedestrians standing (creeping at 0.05 m/s) on that crossing beside the
  ego's path;
- ``merge_in_junction``: a car of the ego's platoon on the neighbouring lane whose connection joins the ego's
  lane inside the junction, then stops shortly after it.

Every candidate is driven once by SUMO's own driver (the ``sumo`` expert) with the benchmark's loop and
scoring; only candidates it completes without an infraction are kept (``selection.json`` lists them all).
"""
from __future__ import annotations

import argparse
import json
import random
import shutil
import sys
import time
from pathlib import Path

import sumolib

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from builder.candidates import candidate_routes  # noqa: E402  (the bundled builder's route sampler and writers)
from builder.configs import ego_route_xml, sumocfg_xml  # noqa: E402
from realworld_inputs import (  # noqa: E402
    additional_copy,
    demand_window,
    has_crossings,
    lane_lengths,
    pedestrian_demand,
    pedestrianise,
    read_scenario,
    write_gz,
)

PED_KINDS = ("crossings", "ped_turn", "ped_standing")
CRUISE = 6.0  #: speed used to estimate when the ego reaches a junction [m/s]
SLOW_PED = ('<vType id="ped_standing_t" vClass="pedestrian" maxSpeed="0.05" speedDev="0"/>')


class Network:
    """The facts of one network the route samplers need: edges, signals, crossings, merging lanes."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.net = sumolib.net.readNet(str(path))
        full = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
        self.crossings: dict[str, list[tuple[str, set[str]]]] = {}
        for e in full.getEdges(withInternal=True):
            if e.getFunction() == "crossing":
                self.crossings.setdefault(e.getFromNode().getID(), []).append(
                    (e.getID(), {c.getID() for c in e.getCrossingEdges()}))

    def signalised(self, edges: list[str]) -> int:
        """Signalised connections along a path."""
        n = self.net
        return sum(1 for a, b in zip(edges, edges[1:])
                   if any(c.getTLSID() for c in n.getEdge(a).getConnections(n.getEdge(b))))

    def turn_over_crossing(self, edges: list[str]) -> tuple[int, str] | None:
        """The first left/right turn of a path whose exit edge is spanned by a crossing (index of the exit edge
        in the path, the junction), if the exit edge has a reverse edge for pedestrians to cross to."""
        n = self.net
        for i, (a, b) in enumerate(zip(edges, edges[1:])):
            conns = n.getEdge(a).getConnections(n.getEdge(b))
            node = n.getEdge(b).getFromNode().getID()
            if not conns or conns[0].getDirection() not in ("l", "r", "L", "R"):
                continue
            if any(b in spanned for _, spanned in self.crossings.get(node, [])) and self.reverse(b):
                return i + 1, node
        return None

    def reverse(self, edge_id: str):
        """The edge running the other way between the same junctions, if pedestrians may use both."""
        e = self.net.getEdge(edge_id)
        for r in e.getToNode().getOutgoing():
            if r.getToNode() == e.getFromNode() and r.allows("pedestrian") and e.allows("pedestrian"):
                return r
        return None

    def merging_lanes(self) -> list[tuple[str, int, int, str, int]]:
        """(edge A, ego lane, platoon lane, edge B, target lane): two lanes of A whose connections end on the
        same lane of B, both for cars."""
        out = []
        for a in sorted(self.net.getEdges(), key=lambda e: e.getID()):
            if a.getLaneNumber() < 2 or a.getLength() < 60 or not a.allows("passenger"):
                continue
            for b, conns in sorted(a.getOutgoing().items(), key=lambda kv: kv[0].getID()):
                by_target: dict[int, list[int]] = {}
                for c in conns:
                    if c.getFromLane().allows("passenger") and c.getToLane().allows("passenger"):
                        by_target.setdefault(c.getToLane().getIndex(), []).append(c.getFromLane().getIndex())
                for target, sources in sorted(by_target.items()):
                    if len(sources) >= 2:
                        out.append((a.getID(), sorted(sources)[0], sorted(sources)[1], b.getID(), target))
        return out

    def extend(self, edges: list[str], rng: random.Random, length: float) -> list[str]:
        """``edges`` continued along seeded random car successors until about ``length`` metres."""
        n, out = self.net, list(edges)
        total = sum(n.getEdge(e).getLength() for e in out)
        while total < length:
            nxt = sorted((s for s in n.getEdge(out[-1]).getOutgoing() if s.allows("passenger")
                          and s.getID() not in out), key=lambda s: s.getID())
            if not nxt:
                break
            choice = rng.choice(nxt)
            out.append(choice.getID())
            total += choice.getLength()
        return out

    def distance_to(self, edges: list[str], index: int) -> float:
        return sum(self.net.getEdge(e).getLength() for e in edges[:index])


def persons(kind: str, net: Network, edges: list[str], exit_index: int, arrive: float, tag: str) -> str:
    """Scripted pedestrians at the crossing the ego turns over: stepping onto it, or standing on it."""
    b = net.net.getEdge(edges[exit_index])
    r = net.reverse(b.getID())
    if kind == "ped_turn":
        return (f'  <personFlow id="{tag}_out" begin="{arrive - 15:.1f}" end="{arrive + 60:.1f}" period="5">\n'
                f'    <walk from="{b.getID()}" to="{r.getID()}" departPos="1" arrivalPos="{r.getLength() - 1:.1f}"/>\n'
                f'  </personFlow>\n'
                f'  <personFlow id="{tag}_in" begin="{arrive - 12:.1f}" end="{arrive + 60:.1f}" period="5">\n'
                f'    <walk from="{r.getID()}" to="{b.getID()}" departPos="{r.getLength() - 1:.1f}" arrivalPos="2"/>\n'
                f'  </personFlow>\n')
    return "".join(
        f'  <person id="{tag}_{i}" type="ped_standing_t" depart="{arrive - 60 + 5 * i:.1f}"'
        f' departPos="{r.getLength() - 0.5:.1f}">\n    <walk from="{r.getID()}" to="{b.getID()}" arrivalPos="2"/>\n'
        f'  </person>\n' for i in range(3))


def build_network(spec: dict, cfg: dict, root: Path, jobs: int) -> dict:
    """All cases of one network; returns its selection summary."""
    rng = random.Random(f"{cfg['seed']}-{spec['name']}")
    scenario = read_scenario(root / spec["scenario"])
    out = root / cfg["output"] / spec["name"]
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    plain = Network(scenario.net)
    ped_net, shifted = scenario.net, {}
    if any(spec["cases"].get(k) for k in PED_KINDS) and not has_crossings(scenario.net):
        ped_net = out / "net_pedestrians.net.xml.gz"
        shifted = pedestrianise(scenario.net, ped_net)
    ped = plain if ped_net == scenario.net else Network(ped_net)
    extras: dict[str, list[str]] = {"plain": [], "ped": []}
    ped_lengths = lane_lengths(ped_net) if shifted else None
    for path in scenario.additional:
        for variant, moved in (("plain", {}), ("ped", shifted)):
            text = additional_copy(path, moved, ped_lengths if moved else None)
            if text is None:
                continue  # it only defines outputs
            if not moved and text == additional_copy(path, {}) and _writes_nothing(path):
                extras[variant].append(_relative(path, out))  # usable as it is
                continue
            name = f"{variant}_{path.name.removesuffix('.gz')}"
            (out / name).write_text(text)
            extras[variant].append(name)
    lo, hi = cfg["route_length_m"]
    cands = []
    for kind, count in spec["cases"].items():
        net = ped if kind in PED_KINDS else plain
        want = count * cfg["candidates_per_case"]
        if kind == "merge_in_junction":
            pairs = net.merging_lanes()
            rng.shuffle(pairs)
            for a, lane_i, lane_j, b, target in pairs[:want]:
                edges = net.extend([a, b], rng, lo)
                cands.append(dict(kind=kind, edges=edges, merge=(a, lane_i, lane_j, b, target)))
            continue
        found = 0
        for edges, _ in candidate_routes(net.net, rng, lo, hi, True, 40 * want):
            if found >= want:
                break
            if kind == "signals" and net.signalised(edges):
                cands.append(dict(kind=kind, edges=edges))
                found += 1
            elif kind != "signals":
                turn = net.turn_over_crossing(edges)
                if turn is not None:
                    cands.append(dict(kind=kind, edges=edges, turn=turn))
                    found += 1
    cfgs = []
    for n, c in enumerate(cands):
        cid = f"{c['kind']}_{n:03d}"
        depart = round(rng.uniform(*spec["ego_depart_s"]), 1)
        begin, end = depart - cfg["warmup_s"], depart + cfg["window_after_s"]
        moved = shifted if c["kind"] in PED_KINDS else {}
        text, count = demand_window(scenario.routes, begin, end, moved)
        write_gz(out / f"{cid}.demand.rou.xml.gz", text)
        routes = [f"{cid}.demand.rou.xml.gz", f"{cid}.ego.rou.xml"]
        ego = ego_route_xml(c["edges"], depart)
        if "merge" in c:
            a, lane_i, lane_j, b, target = c["merge"]
            pos = max(plain.net.getEdge(a).getLength() - 50.0, 0.0)
            stop = min(25.0, plain.net.getEdge(b).getLength() - 2.0)
            ego = ego.replace('departLane="best"', f'departLane="{lane_i}" departPos="{pos:.1f}"')
            ego = ego.replace("</routes>", (
                f'  <vehicle id="{cid}_platoon" depart="{depart:.1f}" departLane="{lane_j}" departPos="{pos + 9:.1f}"'
                f' departSpeed="0">\n    <route edges="{" ".join(c["edges"])}"/>\n'
                f'    <stop lane="{b}_{target}" endPos="{stop:.1f}" duration="6"/>\n  </vehicle>\n</routes>'))
        (out / f"{cid}.ego.rou.xml").write_text(ego)
        if c["kind"] in PED_KINDS:
            exit_index, node = c["turn"]
            arrive = depart + ped.distance_to(c["edges"], exit_index) / CRUISE
            xy = ped.net.getNode(node).getCoord()
            text_p = pedestrian_demand(ped_net, xy, cfg["pedestrians"]["radius_m"], begin, end,
                                       cfg["pedestrians"]["period_s"], rng.randrange(10**6), f"{cid}_p")
            if c["kind"] != "crossings":
                script = persons(c["kind"], ped, c["edges"], exit_index, arrive, cid)
                vtype = SLOW_PED + "\n" if c["kind"] == "ped_standing" else ""
                text_p = text_p.replace("</routes>", vtype + script + "</routes>", 1)
            (out / f"{cid}.peds.rou.xml").write_text(_sorted_routes(text_p))
            routes.append(f"{cid}.peds.rou.xml")
        net_ref = Path(ped_net if c["kind"] in PED_KINDS else scenario.net)
        net_rel = net_ref.name if net_ref.parent == out else _relative(net_ref, out)
        adds = extras["ped" if c["kind"] in PED_KINDS else "plain"]
        (out / f"{cid}.sumocfg").write_text(sumocfg_xml(net_rel, routes, adds, begin=begin))
        c.update(id=cid, depart=depart, begin=begin, demand=count,
                 length=round(sum(plain.net.getEdge(e).getLength() for e in c["edges"]), 1))
        cfgs.append(out / f"{cid}.sumocfg")
    return _select(out, cands, cfgs, spec, cfg, jobs)


def _writes_nothing(path: Path) -> bool:
    """Whether an additional file defines no output files (it can then be used in place)."""
    return additional_copy(path, {}) is not None and 'file="' not in sumolib.openz(str(path), "rt").read()


def _sorted_routes(text: str) -> str:
    """A route file's top-level elements ordered by departure (SUMO loads them in file order)."""
    import xml.etree.ElementTree as ET
    root = ET.fromstring(text)
    types = [e for e in root if e.tag == "vType"]
    rest = sorted((e for e in root if e.tag != "vType"), key=lambda e: float(e.get("depart", e.get("begin", 0))))
    new = ET.Element("routes")
    new.extend(types + rest)
    ET.indent(new, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(new, encoding="unicode") + "\n"


def _relative(target: Path, start: Path) -> str:
    import os
    return Path(os.path.relpath(target, start)).as_posix()


def _select(out: Path, cands: list[dict], cfgs: list[Path], spec: dict, cfg: dict, jobs: int) -> dict:
    """Drive every candidate with SUMO's own driver; keep the first N clean completions of each kind."""
    from leapad_service.config import Settings
    from leapad_service.evaluation.runner import EpisodeTask, run_tasks
    from leapad_service.schemas import CaseResult

    settings = Settings().model_dump()
    results: dict[str, CaseResult] = {}
    tasks = [EpisodeTask(case=str(c), agent="sumo", seed=cfg["seed"], settings=settings) for c in cfgs]
    run_tasks(tasks, jobs, lambda o: results.__setitem__(Path(o.result.case).stem, o.result))
    kept: dict[str, list[str]] = {}
    rows = []
    for c in cands:
        r = results.get(c["id"])
        clean = (r is not None and r.status.value == "scored" and r.end_reason is not None
                 and r.end_reason.value == "completed" and not r.infractions)
        take = clean and len(kept.setdefault(c["kind"], [])) < spec["cases"][c["kind"]]
        if take:
            kept[c["kind"]].append(c["id"])
        rows.append(dict(id=c["id"], kind=c["kind"], kept=take, length=c["length"], depart=c["depart"],
                         demand=c["demand"], expert_ds=None if r is None else r.ds,
                         expert_end=None if r is None or r.end_reason is None else r.end_reason.value,
                         error=None if r is None else r.error))
        if not take:
            for suffix in (".sumocfg", ".ego.rou.xml", ".demand.rou.xml.gz", ".peds.rou.xml"):
                (out / f"{c['id']}{suffix}").unlink(missing_ok=True)
    summary = {"network": spec["name"], "kept": kept, "candidates": rows}
    (out / "selection.json").write_text(json.dumps(summary, indent=1) + "\n")
    return summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", type=Path, default=HERE / "realworld_cases.json")
    ap.add_argument("--only", help="build one network of the config")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    cfg = json.loads(a.config.read_text())
    root = a.config.resolve().parent
    t0 = time.time()
    for spec in cfg["networks"]:
        if a.only and spec["name"] != a.only:
            continue
        summary = build_network(spec, cfg, root, a.jobs)
        counts = {k: len(v) for k, v in summary["kept"].items()}
        print(f"{spec['name']}: kept {counts} of {len(summary['candidates'])} candidates "
              f"[{time.time() - t0:.0f} s]")


if __name__ == "__main__":
    main()
