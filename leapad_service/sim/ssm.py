"""Surrogate safety from SUMO's own SSM device on the ego: the device's options, where its output goes, and the
episode's figures read back from that output with sumolib.

Nothing here computes a TTC, DRAC or PET: SUMO's device measures every encounter of the ego with another vehicle
and writes a ``<conflict>`` per encounter whose measures passed a threshold (with its extremes as children
``minTTC``, ``maxDRAC`` and ``PET``). SUMO writes that file out only when the simulation closes, so the loop closes
it at the end of an episode that records SSM (:func:`~leapad_service.sim.launch.finish_case`). What SSM cannot
measure (pedestrians, PET without right-of-way) is in docs/metrics.md.
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import sumolib.xml

from leapad_service.config import SSMSettings
from leapad_service.schemas import SSMResult

#: the measures the device logs, in the order of its thresholds option
MEASURES = ("TTC", "DRAC", "PET")


def ssm_file(cfg: SSMSettings, case_id: str, seed: int) -> Path:
    """Where the device writes its output for one episode: ``cfg.dir`` (a run's ``ssm`` folder), or this
    process's temporary folder when no run directory was given."""
    safe = "".join(ch if ch.isalnum() or ch in "-._" else "_" for ch in case_id.strip("/."))
    folder = Path(cfg.dir) if cfg.dir else Path(tempfile.gettempdir()) / f"leapad-ssm-{os.getpid()}"
    return folder / f"{safe}.seed{seed}.xml"


def device_options(ego_id: str, cfg: SSMSettings, path: Path) -> list[str]:
    """SUMO options that equip the ego, and only the ego, with an SSM device writing to ``path``."""
    return [
        "--device.ssm.explicit", ego_id,
        "--device.ssm.measures", " ".join(MEASURES),
        "--device.ssm.thresholds", f"{cfg.ttc_s:g} {cfg.drac:g} {cfg.pet_s:g}",
        "--device.ssm.range", f"{cfg.range_m:g}",
        "--device.ssm.extratime", f"{cfg.extratime_s:g}",
        "--device.ssm.trajectories", "false",  # extremes only: the file stays small and cheap to write
        "--device.ssm.file", str(path),
    ]


def _value(conflict: sumolib.xml.CompoundObject, child: str) -> float | None:
    """The ``value`` of a conflict's extreme (``minTTC``, ``maxDRAC``, ``PET``); None where SUMO wrote NA or none."""
    if not conflict.hasChild(child):
        return None
    raw = conflict.getChild(child)[0].value
    try:
        value = float(raw)
    except (TypeError, ValueError):  # "NA": the measure never had a value in this encounter
        return None
    return value if math.isfinite(value) else None


def read_ssm(path: Path, ego_id: str, cfg: SSMSettings, relative_to: Path | None = None) -> SSMResult:
    """The episode's surrogate-safety figures from SUMO's SSM output at ``path`` (conflicts of ``ego_id`` only).

    Counts are per measure against ``cfg``'s thresholds; ``file`` is ``path`` relative to ``relative_to`` (the
    run directory) when it lies inside it, else empty.
    """
    ttc: list[float] = []
    drac: list[float] = []
    pet: list[float] = []
    conflicts = 0
    for conflict in sumolib.xml.parse(str(path), "conflict"):
        if conflict.ego != ego_id:
            continue
        conflicts += 1
        for values, child in ((ttc, "minTTC"), (drac, "maxDRAC"), (pet, "PET")):
            value = _value(conflict, child)
            if value is not None:
                values.append(value)
    file = ""
    if relative_to is not None and path.resolve().is_relative_to(relative_to.resolve()):
        file = path.resolve().relative_to(relative_to.resolve()).as_posix()
    return SSMResult(
        conflicts=conflicts,
        ttc_conflicts=sum(1 for v in ttc if v < cfg.ttc_s),
        drac_conflicts=sum(1 for v in drac if v > cfg.drac),
        pet_conflicts=sum(1 for v in pet if v < cfg.pet_s),
        min_ttc_s=min(ttc, default=None), max_drac=max(drac, default=None), min_pet_s=min(pet, default=None),
        thresholds={"TTC": cfg.ttc_s, "DRAC": cfg.drac, "PET": cfg.pet_s}, file=file,
    )
