"""Stage 4: route selection.  Sample candidates, simulate each with the expert and always-ac, keep routes on
which the expert is clean (and, for short routes, had to slow down), preferring routes where always-ac
commits infractions; write the kept routes' case files and ``selection.json``."""
from __future__ import annotations

import json
import random
import shutil
from pathlib import Path
from typing import Any

from .candidates import candidate_routes, long_routes
from .configs import ego_route_xml, sumocfg_xml
from .episodes import infraction_counts, is_clean, score_candidates, slowed_down
from .specs import EXPERT, NAIVE, SEED, WARMUP, TownSpec
from .sumo_tools import write

SHORT_M = (70, 300)    #: short route length window [m]
LONG_M = (1000, 2500)  #: long route length window [m]
KINDS = ("short", "long")


def _write_case(folder: Path, cid: str, edges: list[str], depart: float) -> Path:
    """The ego route and the .sumocfg of one case of a town (next to its net and background demand)."""
    write(folder / f"{cid}.ego.rou.xml", ego_route_xml(edges, depart))
    cfg = folder / f"{cid}.sumocfg"
    write(cfg, sumocfg_xml("../net.net.xml", ["../background.rou.xml", f"{cid}.ego.rou.xml"]))
    return cfg


def _choose(town: TownSpec, meta: dict[str, dict[str, Any]], by: dict[str, dict[str, Any]],
            rng: random.Random) -> dict[str, list[str]]:
    """The selection rule: expert clean and (short routes) forced to slow down; order seeded-randomly, then
    (stable) by always-ac DS ascending, so routes where always-ac commits infractions come first."""
    chosen = {}
    for kind, need in (("short", town.n_short), ("long", town.n_long)):
        ids = [c for c in meta if meta[c]["kind"] == kind]
        ok = [c for c in ids if is_clean(by[c][EXPERT]) and (slowed_down(by[c][EXPERT]) or kind == "long")]
        rng.shuffle(ok)
        ok.sort(key=lambda c: round(by[c][NAIVE].result.ds, 3))
        chosen[kind] = ok[:need]
    return chosen


def select_routes(town: TownSpec, d: Path, jobs: int) -> dict[str, Any]:
    """Select the town's short and long ego routes into ``d/short`` and ``d/long``; returns the summary
    also written to ``d/selection.json``."""
    import sumolib

    net = sumolib.net.readNet(str(d / "net.net.xml"))
    # one generator for sampling, departures and ordering, seeded per town: a town rebuilds alone identically
    rng = random.Random(f"{SEED}-{town.name}")
    work = d / "_cand"
    work.mkdir()
    shorts = candidate_routes(net, rng, *SHORT_M, True, town.n_cand)
    longs = long_routes(net, rng, *LONG_M, town.n_long * 3)
    cands = [("short", i, e, length) for i, (e, length) in enumerate(shorts)] + \
            [("long", i, e, length) for i, (e, length) in enumerate(longs)]
    cfgs: list[Path] = []
    meta: dict[str, dict[str, Any]] = {}
    for kind, i, edges, length in cands:
        cid = f"{kind}{i:03d}"
        depart = round(rng.uniform(*WARMUP), 1)
        cfgs.append(_write_case(work, cid, edges, depart))
        meta[cid] = dict(kind=kind, edges=edges, length=length, depart=depart)
    by = score_candidates(cfgs, jobs)
    chosen = _choose(town, meta, by, rng)
    summary: dict[str, Any] = {}
    for kind in KINDS:
        kd = d / kind
        kd.mkdir()
        rows = []
        for n, cid in enumerate(chosen[kind]):
            m = meta[cid]
            _write_case(kd, f"{n:02d}", m["edges"], m["depart"])
            expert, naive = by[cid][EXPERT].result, by[cid][NAIVE]
            counts = infraction_counts(naive)
            rows.append(dict(route=f"{kind}/{n:02d}", length=round(m["length"], 1), depart=m["depart"],
                             expert_ds=round(expert.ds, 1), aa_ds=round(naive.result.ds, 1),
                             **{f"aa_{k}": v for k, v in counts.items()}))
        summary[kind] = rows
        of_kind = [c for c in meta if meta[c]["kind"] == kind]
        summary[kind + "_candidates"] = dict(total=len(of_kind),
                                             expert_clean=sum(1 for c in of_kind if is_clean(by[c][EXPERT])))
    shutil.rmtree(work)
    write(d / "selection.json", json.dumps(summary, indent=1) + "\n")
    return summary
