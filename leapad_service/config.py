"""The one configuration object of leapad-service.

Every tunable lives here and can be set by an environment variable with the ``LEAPAD_`` prefix
(nested fields use ``__``, e.g. ``LEAPAD_PID__KP=4``). Defaults follow the LeapAD paper
(appendix A) and the CARLA leaderboard (``shared/reference/carla-scoring.md``).
"""

from __future__ import annotations

from functools import lru_cache

from pydantic import BaseModel, Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


class PIDSettings(BaseModel):
    """Longitudinal PID gains; the paper's values (appendix A)."""

    kp: float = 5.0
    ki: float = 0.5
    kd: float = 1.0
    buffer: int = Field(40, ge=2, description="frames kept for the integral and derivative terms")


class ScoringSettings(BaseModel):
    """Episode-ending criteria and infraction thresholds, as in the CARLA leaderboard."""

    route_end_tolerance_m: float = Field(10.0, gt=0, description="RC is 100 within this distance of the end [m]")
    blocked_speed: float = Field(0.1, gt=0, description="below this the ego counts as standing [m/s]")
    blocked_time_s: float = Field(180.0, gt=0, description="standing this long ends the episode [s]")
    timeout_base_s: float = Field(300.0, ge=0, description="route timeout: base [s]")
    timeout_speed_fraction: float = Field(
        0.1, gt=0, le=1, description="route timeout adds length / (fraction x speed limit)"
    )
    collision_repeat_s: float = Field(5.0, ge=0, description="a repeat with the same actor within this counts once [s]")
    stop_sign_zone_m: float = Field(4.0, gt=0, description="the ego must stop within this distance of a stop line [m]")
    insertion_timeout_s: float = Field(600.0, gt=0, description="give up if SUMO cannot insert the ego by then [s]")


class Settings(BaseSettings):
    """All settings of leapad-service; read from ``LEAPAD_*`` environment variables."""

    model_config = SettingsConfigDict(env_prefix="LEAPAD_", env_nested_delimiter="__", extra="ignore")

    step_length: float = Field(0.1, gt=0, le=1.0, description="SUMO step [s]")
    decision_hz: float = Field(2.0, gt=0, description="how often the agent is asked for a decision [Hz]")
    v_max: float = Field(8.3, gt=0, description="ego target speed cap [m/s] (paper: 8.3)")
    ego_id: str = "ego"
    seed: int = 42
    workers: int = Field(1, ge=1)
    pid: PIDSettings = PIDSettings()
    scoring: ScoringSettings = ScoringSettings()
    sumo_extra_args: list[str] = Field(default_factory=list, description="extra sumo command-line options")
    time_to_teleport_s: float = Field(300.0, description="SUMO --time-to-teleport for background jams")

    @model_validator(mode="after")
    def _decision_period_fits_step(self) -> Settings:
        steps = self.decision_steps
        if steps < 1:
            raise ValueError(
                f"decision_hz={self.decision_hz} is faster than the simulation step {self.step_length} s"
            )
        return self

    @property
    def decision_steps(self) -> int:
        """Simulation steps between two agent decisions."""
        return round(1.0 / (self.decision_hz * self.step_length))


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process-wide settings, read once from the environment."""
    return Settings()
