"""The Settings object, read once per process from the environment, and the helpers that change or record it."""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Literal, cast
from urllib.parse import urlsplit, urlunsplit

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from leapad_service.config.sections import (
    AnalyticSettings,
    APISettings,
    GateSettings,
    HeuristicSettings,
    MemorySettings,
    PerceptionSettings,
    PIDSettings,
    ReflectionSettings,
    ScoringSettings,
    ServicesSettings,
    SSMSettings,
)


class Settings(BaseSettings):
    """All settings of leapad-service; read from ``LEAPAD_*`` environment variables."""

    model_config = SettingsConfigDict(env_prefix="LEAPAD_", env_nested_delimiter="__", extra="ignore")

    step_length: float = Field(
        0.1, gt=0, le=1.0, description="SUMO step [s]; replaces a case's own step-length (the loop is tuned on it)"
    )
    decision_hz: float = Field(2.0, gt=0, description="how often the agent is asked for a decision [Hz]")
    v_max: float = Field(8.3, gt=0, description="ego target speed cap [m/s] (paper: 8.3)")
    ego_id: str = Field("ego", description="the ego: a vehicle, trip or flow member ('flow.N') of each case")
    ego_route: list[str] = Field(
        default_factory=list, description="add the ego as a new vehicle on these edges (gaps filled by shortest path)"
    )
    ego_depart: float | None = Field(None, description="with ego_route: its departure (default: the case's begin) [s]")
    ego_type: str = Field("DEFAULT_VEHTYPE", description="with ego_route: the vType of the added ego")
    seed: int = 42
    workers: int = Field(1, ge=1)
    pid: PIDSettings = PIDSettings()
    scoring: ScoringSettings = ScoringSettings()
    ssm: SSMSettings = SSMSettings()
    perception: PerceptionSettings = PerceptionSettings()
    analytic: AnalyticSettings = AnalyticSettings()
    memory: MemorySettings = MemorySettings()
    heuristic: HeuristicSettings = HeuristicSettings()
    gate: GateSettings = GateSettings()
    reflection: ReflectionSettings = ReflectionSettings()
    services: ServicesSettings = ServicesSettings()
    api: APISettings = APISettings()
    sumo_extra_args: list[str] = Field(default_factory=list, description="extra sumo command-line options")
    time_to_teleport_s: float = Field(300.0, description="SUMO --time-to-teleport for background jams")
    gui: bool = Field(False, description="drive in sumo-gui over TraCI (LEAPAD_GUI=true; `leapad eval --gui`)")
    traci: bool = Field(False, description="drive a plain sumo over TraCI instead of libsumo (LEAPAD_TRACI=true): "
                        "slower, for comparisons")
    gui_delay_ms: float = Field(100.0, ge=0, description="sumo-gui's pause per step (100 ms: real time at 0.1 s)")
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = Field(
        "WARNING", description="the package's log level (INFO: every episode's start, end and infractions)"
    )
    log_format: Literal["text", "json"] = Field("text", description="json: one JSON object per line (services)")
    access_log: bool = Field(True, description="the HTTP services log every request (at INFO)")

    @model_validator(mode="after")
    def _decision_period_fits_step(self) -> Settings:
        steps = self.decision_steps
        if steps < 1:
            raise ValueError(
                f"decision_hz={self.decision_hz} is faster than the simulation step {self.step_length} s"
            )
        if abs(steps * self.step_length * self.decision_hz - 1.0) > 1e-6:
            raise ValueError(f"decision_hz={self.decision_hz} needs a step length that divides its period "
                             f"{1.0 / self.decision_hz:g} s; {self.step_length} s does not")
        return self

    @property
    def decision_steps(self) -> int:
        """Simulation steps between two agent decisions."""
        return round(1.0 / (self.decision_hz * self.step_length))


def mask_url(url: str) -> str:
    """``url`` with the password of its user part replaced by ``***`` (database, Redis and HTTP URLs alike), for
    what is written to records and logs."""
    parts = urlsplit(url)
    if parts.password is None:
        return url
    user = parts.username or ""
    host = parts.netloc.rsplit("@", 1)[1]
    return urlunsplit(parts._replace(netloc=f"{user}:***@{host}"))


def recorded_settings(settings: Settings) -> dict[str, Any]:
    """The settings as a run's or a checkpoint's record keeps them: secrets masked (SecretStr fields dump as
    ``**********``) and every URL's password replaced by ``***``."""

    def walk(value: Any) -> Any:
        if isinstance(value, dict):
            return {k: walk(v) for k, v in value.items()}
        if isinstance(value, list):
            return [walk(v) for v in value]
        return mask_url(value) if isinstance(value, str) and "://" in value else value

    return cast(dict[str, Any], walk(settings.model_dump(mode="json")))


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process-wide settings, read once from the environment."""
    return Settings()


def with_overrides(settings: Settings, *, ego_id: str | None = None, backend: str | None = None,
                   model: str | None = None, memory: str | None = None, shots: int | None = None,
                   ego_route: str | None = None, ego_depart: float | None = None, noise: bool | None = None,
                   gate: bool | None = None, learn: bool | None = None, **heuristic: object) -> Settings:
    """Settings with the command line's choices applied (None leaves a setting as configured); every command
    applies its options through this one helper."""
    data = settings.model_dump()
    if noise is not None:
        data["perception"]["noise"]["enabled"] = noise
    if gate is not None:
        data["gate"]["enabled"] = gate
    if learn is not None:
        data["gate"]["learn"] = learn
    if ego_id:
        data["ego_id"] = ego_id
    if ego_route:
        data["ego_route"] = ego_route.replace(",", " ").split()
    if ego_depart is not None:
        data["ego_depart"] = ego_depart
    if backend:
        data["analytic"]["backend"] = backend
    if memory:
        data["memory"]["url"] = memory
    for key, value in {"model": model, "shots": shots, **heuristic}.items():
        if value is not None:
            data["heuristic"][key] = value
    return Settings(**data)
