"""The model of a resolved SUMO case."""

from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel, Field


class CaseSpec(BaseModel):
    """A resolved SUMO case: which files make it up and which vehicle is the ego."""

    path: Path = Field(description="the file the user named (.sumocfg or .rou.xml)")
    case_id: str = Field(description="portable case id: the path below its scenario root, without suffix")
    case_hash: str = Field("", description="SHA-256 of the case's contents (sim.case_identity)")
    net_file: Path
    route_files: list[Path]
    additional_files: list[Path] = Field(default_factory=list)
    ego_id: str = "ego"
    ego_edges: list[str] = Field(default_factory=list)
    begin: float = 0.0
    ego_route: list[str] = Field(default_factory=list, description="edges of an ego the loop adds (--ego-route)")
    ego_depart_by: float | None = Field(None, description="latest planned ego departure [s]; None: at run time")
    config_step_length: float | None = Field(None, description="the step length the .sumocfg asks for [s]")
