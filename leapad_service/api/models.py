"""Request and response models of the REST API (typed at the boundary; OpenAPI documents them)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field, model_validator

from leapad_service.schemas import MetaAction, SampleSource

MAX_LIMIT = 500
#: a database key: SQLite and PostgreSQL keys are signed 64-bit
Key = Annotated[int, Field(ge=1, le=2**63 - 1)]
#: a case reference: absolute inside a case root, relative to one, or relative to the API's working directory
CaseRef = Annotated[str, Field(min_length=1, max_length=1024, pattern=r"^[^\x00-\x1f]+$")]
#: agent names are short identifiers (the registry's names)
AgentName = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")]
RunStatus = Literal["running", "finished", "failed", "stopped"]


class Page(BaseModel):
    """A page of a list."""

    items: list[Any]
    total: int
    offset: int
    limit: int


class RunRequest(BaseModel):
    """Start an evaluation or an accumulation over cases inside the configured case roots.

    Nothing here reaches the command line as an option: cases become resolved paths after ``--``, the agent
    must be a registered name, and the memory bank is the server's own.
    """

    model_config = {"extra": "forbid"}

    kind: Literal["eval", "accumulate"] = "eval"
    cases: list[CaseRef] = Field(min_length=1, max_length=1000)
    agent: AgentName = "analytic"
    seed: int | None = Field(None, ge=0, le=2**31 - 1)
    workers: int = Field(1, ge=1, le=64)


#: a confidence threshold of the gate
Threshold = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]
#: the gate sweep's thresholds when a request names none (those of `leapad experiment gate`)
DEFAULT_THRESHOLDS = [0.0, 0.4, 0.5, 0.6, 0.7, 0.8]


class ExperimentRequest(BaseModel):
    """Start an experiment as a run over cases inside the configured case roots: ``loop`` (System I alone,
    after reflecting on its failures, then gated; `leapad experiment loop`) or ``gate`` (DS against escalation
    rate over confidence thresholds; `leapad experiment gate`).

    System I's model is the server's own (LEAPAD_HEURISTIC__MODEL), as is the memory bank (the loop works on a
    copy of it). Nothing here reaches the command line as an option: every field is validated and written by
    the server into an option of its own choosing, and the cases become resolved paths after ``--``.
    """

    model_config = {"extra": "forbid"}

    experiment: Literal["loop", "gate"] = "loop"
    cases: list[CaseRef] = Field(min_length=1, max_length=1000)
    agent: Literal["heuristic", "heuristic-lm"] = Field("heuristic", description="System I")
    seeds: int = Field(3, ge=1, le=20, description="SUMO seeds 1..N per round (loop) or per threshold (gate)")
    workers: int = Field(1, ge=1, le=64)
    thresholds: list[Threshold] | None = Field(None, min_length=1, max_length=20, description=(
        "gate only: the confidence thresholds (default 0, 0.4, 0.5, 0.6, 0.7, 0.8)"))

    @model_validator(mode="after")
    def _thresholds_for_the_gate(self) -> ExperimentRequest:
        if self.thresholds is not None and self.experiment != "gate":
            raise ValueError("thresholds belong to the gate experiment")
        return self

    def conditions(self) -> int:
        """The runs over every case and seed the experiment makes: its three rounds, or System I alone and
        gated at each threshold."""
        return 3 if self.experiment == "loop" else 1 + len(self.thresholds or DEFAULT_THRESHOLDS)


class RunInfo(BaseModel):
    """A run's state and progress (an experiment's ``kind`` is its name, ``done`` counts its episodes over every
    round and seed, and its ``summary`` is the experiment's summary once it is written)."""

    id: str
    kind: str
    agent: str
    status: RunStatus
    done: int
    total: int
    summary: dict[str, Any] | None = None
    note: str | None = None
    damaged: str | None = Field(None, description="what is wrong with the run's results file, if it is damaged")


class IdsRequest(BaseModel):
    """Samples to withdraw or restore."""

    ids: list[Key] = Field(min_length=1, max_length=10_000)


class SearchRequest(BaseModel):
    """A similarity search."""

    query: str = Field(min_length=1, max_length=10_000)
    k: int = Field(3, ge=1, le=100)
    town: str | None = Field(None, max_length=128)
    source: SampleSource | None = None
    include_withdrawn: bool = False


class EditRequest(BaseModel):
    """New reasoning, decision or caption for a sample."""

    reasoning: str | None = Field(None, min_length=1, max_length=100_000)
    decision: MetaAction | None = None
    caption: str | None = Field(None, min_length=1, max_length=10_000)


class ChangedResponse(BaseModel):
    """How many samples an operation changed."""

    changed: int


class ImportResponse(BaseModel):
    """What an import read and added."""

    read: int
    added: int


class CaseUpload(BaseModel):
    """An accepted case bundle: its name and the case references a run can use."""

    name: str
    cases: list[str]
