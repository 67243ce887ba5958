"""The figures of one episode beyond the Driving Score: surrogate safety from SUMO's SSM device, efficiency and
comfort from the ego's motion (definitions, units and references in docs/metrics.md). ``schemas`` re-exports them."""

from __future__ import annotations

from pydantic import BaseModel, Field


class SSMResult(BaseModel):
    """Surrogate safety of one episode, read from SUMO's SSM output for the ego (sim/ssm.py; docs/metrics.md).

    Extremes are over the conflicts SUMO logged (an encounter with one measure past its threshold); None where
    no logged conflict has a value for the measure (PET: none at unregulated junctions or along a lane).
    """

    conflicts: int = Field(0, description="conflicts SUMO logged for the ego (one per encounter with a foe)")
    ttc_conflicts: int = Field(0, description="...whose minimum TTC is below the TTC threshold")
    drac_conflicts: int = Field(0, description="...whose maximum DRAC is above the DRAC threshold")
    pet_conflicts: int = Field(0, description="...whose PET is below the PET threshold")
    min_ttc_s: float | None = Field(None, description="smallest time to collision [s]")
    max_drac: float | None = Field(None, description="largest deceleration rate to avoid a crash [m/s^2]")
    min_pet_s: float | None = Field(None, description="smallest post-encroachment time [s]")
    thresholds: dict[str, float] = Field(default_factory=dict, description="TTC [s], DRAC [m/s^2], PET [s] as used")
    file: str = Field("", description="SUMO's SSM output, relative to the run directory where it lies inside it")


class MotionMetrics(BaseModel):
    """Efficiency and comfort of one episode from the ego's state at every simulation step (sim/motion.py;
    definitions with units in docs/metrics.md)."""

    mean_speed: float = Field(0.0, description="route distance driven / time under control [m/s]")
    speed_limit: float = Field(0.0, description="length-weighted mean speed limit of the route's lanes [m/s]")
    speed_limit_ratio: float | None = Field(None, description="mean speed / speed limit")
    jerk_rms: float = Field(0.0, description="root mean square of the longitudinal jerk [m/s^3]")
    jerk_max: float = Field(0.0, description="largest absolute longitudinal jerk [m/s^3]")
    decel_max: float = Field(0.0, description="largest deceleration [m/s^2]")
    hard_brakes: int = Field(0, description="braking events with a deceleration above the hard-braking threshold")
    lat_acc_max: float = Field(0.0, description="largest absolute lateral acceleration [m/s^2]")
    milestones_s: list[float] = Field(default_factory=list, description="time after the start at which RC first "
                                      "reached 5, 10, ..., 100 percent (as far as it got) [s]")
