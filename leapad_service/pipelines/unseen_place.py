"""What the experiments on an unseen place start from: which cases are evaluated, which are the place's other
routes (driven for memory), which town the training-town memory must not hold, and the banks built from them."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from leapad_service.config import Settings, with_overrides
from leapad_service.evaluation.accumulate import accumulate, town_of
from leapad_service.evaluation.adapt import bank_url, copy_samples
from leapad_service.evaluation.cases import expand_cases
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.pipelines.benchmark import TEST_TOWN, routes_folder
from leapad_service.pipelines.experiment_setup import Progress, benchmark_cases, no_progress
from leapad_service.sim.case import CaseError


class OverlappingCasesError(CaseError):
    """A case would be both evaluated and driven for memory: the evaluated routes must be new to System I."""


@dataclass
class PlaceCases:
    """The cases of an unseen place."""

    cases: list[str]  #: the evaluated cases
    roots: dict[str, str]  #: their scenario roots
    memory_cases: list[str]  #: the place's other cases
    town: str | None  #: the town the training-town memory must not hold


def place_cases(cases: list[str] | None, memory_cases: list[str] | None, town: str | None) -> PlaceCases:
    """The evaluated cases (default: the test town's short routes), the memory cases (default: its long routes)
    and the town to keep out of the training-town memory (default: the evaluated cases' town, if they share
    one); :class:`OverlappingCasesError` where a case would be both evaluated and driven for memory."""
    defaults = not cases and not memory_cases
    selected = benchmark_cases(cases)
    memory = expand_cases(memory_cases or [routes_folder(TEST_TOWN, "long")])
    both = sorted({str(Path(c).resolve()) for c in selected.cases} & {str(Path(c).resolve()) for c in memory})
    if both:
        raise OverlappingCasesError(f"{len(both)} case(s) are both evaluated and driven for memory, e.g. {both[0]}: "
                                    "the evaluated routes must be new to System I")
    if town is None:
        towns = {town_of(c) for c in selected.cases}
        town = TEST_TOWN if defaults else (towns.pop() if len(towns) == 1 else None)
    return PlaceCases(selected.cases, selected.roots, memory, town)


@dataclass
class PlaceInputs:
    """What an experiment on an unseen place runs on."""

    settings: Settings  #: System I's model and the training towns' bank in memory.url
    out: Path
    place: PlaceCases
    agent: str = "heuristic"  #: System I: heuristic or heuristic-lm
    seeds: list[int] = field(default_factory=lambda: [1, 2])  #: SUMO seeds per condition
    workers: int = 2
    shots: int = 3


@dataclass
class PlaceBanks:
    """The banks an experiment on an unseen place compares; :meth:`close` them when done."""

    train: MemoryBank  #: the training towns' memory
    town: MemoryBank  #: the Analytic Process's memory of the place
    merged: MemoryBank  #: the training towns' memory without the place, plus the place's

    def close(self) -> None:
        """Close every bank."""
        for bank in (self.train, self.town, self.merged):
            bank.close()


def merged_bank(settings: Settings, path: Path, parts: list[tuple[MemoryBank, SampleFilter]]) -> MemoryBank:
    """A bank at ``path`` holding ``parts`` ((bank, filter) pairs), made once."""
    bank = MemoryBank(with_overrides(settings, memory=bank_url(path)).memory)
    if bank.count() == 0:
        for source, filt in parts:
            copy_samples(source, bank, filt)
    return bank


def open_place(inputs: PlaceInputs, merged_file: str, progress: Progress = no_progress) -> PlaceBanks:
    """Open the banks, gathering (once) the Analytic Process's memory of the place's other routes."""
    base, out, place = inputs.settings, inputs.out, inputs.place
    out.mkdir(parents=True, exist_ok=True)
    train = MemoryBank(base.memory)
    town = MemoryBank(with_overrides(base, memory=bank_url(out / "town_bank.db")).memory)
    if town.count() == 0:
        progress(f"the Analytic Process drives the place's {len(place.memory_cases)} other routes for memory")
        accumulate(place.memory_cases, town, base, out / "town_accumulation", run_id=f"adapt-{place.town or 'place'}",
                   workers=inputs.workers)
    merged = merged_bank(base, out / merged_file, [(train, SampleFilter(exclude_town=place.town)),
                                                   (town, SampleFilter())])
    return PlaceBanks(train, town, merged)
