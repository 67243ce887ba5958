"""The sections of the settings: one model per part of the service, nested in ``Settings`` (``settings.py``).

Defaults follow the LeapAD paper (appendix A) and the CARLA leaderboard's driving score
(https://leaderboard.carla.org/#evaluation-and-metrics; ``docs/metrics.md`` says how it is measured here).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, SecretStr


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
    insertion_timeout_s: float = Field(
        600.0, gt=0, description="give up if SUMO has not inserted the ego this long after its planned departure [s]"
    )


class SSMSettings(BaseModel):
    """SUMO's surrogate-safety device (SSM) on the ego: its measures, thresholds and output file.

    The thresholds are SUMO's own defaults; SUMO logs an encounter as a conflict when one of its measures passes
    its threshold (TTC or PET below, DRAC above). docs/metrics.md says what SSM cannot measure.
    """

    enabled: bool = Field(True, description="equip the ego with SUMO's SSM device and record its figures per episode")
    ttc_s: float = Field(3.0, gt=0, description="time-to-collision threshold: a conflict below it [s]")
    drac: float = Field(3.0, gt=0, description="deceleration-rate-to-avoid-a-crash threshold: a conflict above it "
                                               "[m/s^2]")
    pet_s: float = Field(2.0, gt=0, description="post-encroachment-time threshold: a conflict below it [s]")
    range_m: float = Field(50.0, gt=0, description="road users this close to the ego are traced [m]")
    extratime_s: float = Field(5.0, gt=0, description="an encounter is traced this long after it ended (PET needs it) "
                                                      "[s]")
    dir: str | None = Field(None, description="where the device writes its XML, one file per case and seed; unset: "
                                              "DIR/ssm inside a `leapad eval` run directory, a temporary file "
                                              "elsewhere")


class NoiseSettings(BaseModel):
    """Perception-noise model, off by default (``enabled``; ``leapad eval --noise``), to study robustness.

    The defaults are a plausible automotive sensor: 0.5 m range error, 0.3 m/s speed error, one detection in
    twenty missed per frame."""

    enabled: bool = Field(False, description="apply the noise model at all")
    distance_std_m: float = Field(0.5, ge=0, description="std of the range error of each object [m]")
    speed_std: float = Field(0.3, ge=0, description="std of the speed error [m/s]")
    miss_rate: float = Field(0.05, ge=0, le=1, description="probability that an object is not detected in a frame")


class PerceptionSettings(BaseModel):
    """What the ego can perceive and which objects count as critical (paper, appendix B)."""

    range_m: float = Field(70.0, gt=0, description="sensor range [m]")
    field_of_view_deg: float = Field(
        200.0, gt=0, le=360, description="front, left and right cameras together; objects behind are not seen"
    )
    vehicle_near_m: float = Field(20.0, gt=0, description="vehicles and cyclists this close are critical [m]")
    vehicle_ego_lane_m: float = Field(60.0, gt=0, description="...or this close in the ego lane [m]")
    pedestrian_m: float = Field(40.0, gt=0, description="pedestrians this close are critical [m]")
    signal_range_m: float = Field(60.0, gt=0, description="traffic lights and stop signs this close are reported [m]")
    junction_conflict_m: float = Field(
        50.0, ge=0,
        description="beyond the paper's rules: moving cross or oncoming traffic this close while the ego is this "
                    "close to a junction is critical too (a left turn needs it); 0 = the paper's rules only [m]",
    )
    track_coast_s: float = Field(
        1.0, ge=0, description="a road user the detector misses is kept this long at its last speed and heading "
                               "(a tracker's coasting); 0 = every frame stands alone [s]"
    )
    noise: NoiseSettings = NoiseSettings()


class RulesSettings(BaseModel):
    """Parameters of the offline traffic-rule reasoner (the Analytic Process's ``rules`` backend)."""

    comfort_decel: float = Field(2.5, gt=0, description="deceleration a planned stop uses [m/s^2]")
    max_decel: float = Field(7.0, gt=0, description="what an emergency stop can still achieve [m/s^2]")
    reaction_s: float = Field(1.0, ge=0, description="decision period plus executor lag [s]")
    headway_s: float = Field(2.0, gt=0, description="the two-second rule [s]")
    collision_gap_m: float = Field(
        2.5, ge=0, description="SUMO's collision gap: it counts a collision whenever a gap falls below the "
                               "follower's minGap (2.5 m for SUMO's default vehicle types) [m]"
    )
    gap_margin_m: float = Field(
        1.0, ge=0, description="kept above the collision gap when stopping behind a road user, so that range "
                               "noise and the decision period do not carry the ego into SUMO's collision band [m]"
    )
    pedestrian_gap_m: float = Field(4.0, ge=0, description="gap kept to a pedestrian in the path [m]")
    stop_line_margin_m: float = Field(1.0, ge=0, description="stop this far before a stop line [m]")
    yield_margin_s: float = Field(
        1.5, ge=0, description="safety margin between the ego's and a priority vehicle's use of a conflict point [s]"
    )
    pedestrian_margin_s: float = Field(
        1.0, ge=0, description="safety margin between the ego's and a pedestrian's use of the crossing [s]"
    )
    patience_s: float = Field(
        8.0, gt=0, description="bounded waiting: after this long at walking pace, a road user standing still clear "
                               "of the ego's footprint is crept past [s]"
    )
    creep_speed: float = Field(2.0, gt=0, description="the speed of that creep [m/s]")
    overtake_patience_s: float = Field(
        15.0, gt=0, description="after this long behind a vehicle standing with room ahead of it (parked, broken "
                                "down), change to a free neighbouring lane to pass it [s]"
    )

    @property
    def standstill_gap_m(self) -> float:
        """Gap kept to a standing leader: SUMO's collision gap plus the margin above it [m]."""
        return self.collision_gap_m + self.gap_margin_m


class LLMSettings(BaseModel):
    """An OpenAI-compatible chat-completions endpoint (GPT-4-class services, vLLM, llama.cpp, Ollama)."""

    base_url: str = Field("http://127.0.0.1:8000/v1", description="up to and including /v1")
    model: str = "gpt-4o"
    api_key: SecretStr = SecretStr("")
    timeout_s: float = Field(30.0, gt=0)
    retries: int = Field(3, ge=0, description="retries of a failed HTTP call, with exponential backoff")
    backoff_s: float = Field(0.5, ge=0, description="first backoff; doubles each retry")
    temperature: float = Field(0.0, ge=0, le=2)
    max_tokens: int = Field(512, gt=0)
    fallback: Literal["rules", "error"] = Field(
        "rules", description="what answers when the reply stays unparsable or the endpoint fails"
    )
    cache: bool = Field(True, description="reuse the answer to an identical prompt (only at temperature 0)")
    cache_dir: str | None = Field(
        None, description="the response cache's directory, shared by the processes that name it; None: "
                          "DIR/llm-cache inside a `leapad eval` run directory, no cache elsewhere")
    cache_size_mb: int = Field(256, gt=0, description="least recently used answers are dropped beyond this")


class AnalyticSettings(BaseModel):
    """The Analytic Process (System II)."""

    backend: Literal["rules", "llm"] = "rules"
    rules: RulesSettings = RulesSettings()
    llm: LLMSettings = LLMSettings()


class EmbeddingsSettings(BaseModel):
    """The text encoder T_e of the memory bank."""

    backend: Literal["wordllama", "openai", "learned"] = "wordllama"
    dim: int | None = Field(None, gt=0, description="wordllama: up to 256 (truncated below); openai: probed")
    path: str | None = Field(None, description="learned: the encoder folder from `leapad train-encoder`")
    base_url: str = Field("http://127.0.0.1:8000/v1", description="openai backend: up to and including /v1")
    model: str = "text-embedding-3-small"
    api_key: SecretStr = SecretStr("")
    timeout_s: float = Field(30.0, gt=0)


class MemorySettings(BaseModel):
    """The memory bank: SQLite (or PostgreSQL) as the truth, a FAISS index file as a cache."""

    url: str = Field("sqlite:///memory/leapad.db", description="SQLAlchemy database URL")
    index_path: str | None = Field(None, description="FAISS index file (default: next to a SQLite database)")
    embeddings: EmbeddingsSettings = EmbeddingsSettings()
    exact_limit: int = Field(
        20_000, ge=0, description="up to this many vectors the index is exact (flat); above, IVF"
    )
    ivf_nprobe: int = Field(16, ge=1, description="IVF lists probed per query")
    search_overfetch: int = Field(4, ge=1, description="candidates fetched per result when filtering")
    refresh_s: float = Field(1.0, ge=0, description="a reader checks the database for others' writes this often [s]")


class HeuristicSettings(BaseModel):
    """The Heuristic Process (System I): a distilled model prompted with retrieved memories."""

    model: str | None = Field(None, description="checkpoint folder written by `leapad train`")
    shots: int = Field(3, ge=0, le=16, description="memories retrieved per decision (paper's best: 3)")
    memory_size: int | None = Field(None, ge=0, description="use this many bank samples, evenly spaced (None: all)")
    memory_town: str | None = Field(None, description="retrieve only memories of this town")
    exclude_town: str | None = Field(None, description="never retrieve memories of this town")
    exact_limit: int = Field(
        2_000, ge=0, description="memories searched exactly up to this many; IVF above (a decision's budget is 1 ms)"
    )
    retrieval_key: Literal["auto", "caption", "scene"] = Field(
        "auto", description="what memories are retrieved by: the caption F_c, the scene text D, or auto (D for the "
                            "learned scene encoder, F_c otherwise)")
    memory_mix: bool = Field(True, description="mix the decisions of the memories closest to the scene (by the "
                                               "model's own encoding) into the model's distribution, with the "
                                               "weights calibrated at training; close corrections decide")
    correction_weight: float = Field(0.75, ge=0, le=1, description="the least share of a decision a close "
                                                                   "reflection correction gets in that mix")
    lm_correction_close: float = Field(0.99, ge=0, le=1, description="heuristic-lm: the least retrieval "
                                       "similarity at which a reflection correction among its shots takes part in "
                                       "the decision")
    lm_device: str = Field("auto", description="heuristic-lm: auto (a GPU where there is one) | cpu | cuda")
    lm_threads: int = Field(1, ge=0, le=256, description="heuristic-lm on the CPU: torch threads per process (0: torch's "
                                                 "default, one per core). 1 suits a small model with an episode "
                                                 "per worker process: more threads per worker only contend")


class GateSettings(BaseModel):
    """The gate from System I to System II: a proposal that breaks a hard constraint of the scene, or that System
    I is not confident of, is decided by the Analytic Process for that frame."""

    enabled: bool = Field(True, description="gate System I's decisions (`leapad eval --no-gate`: System I alone)")
    min_confidence: float = Field(
        0.6, ge=0, le=1, description="escalate when System I's calibrated probability of its action is below this")
    doubt: Literal["caution", "action"] = Field(
        "caution", description="which confidence the threshold applies to: caution, System I's probability that "
                               "no more cautious action is called for (doubt between two speeds that are both safe "
                               "is not escalated); action, its probability of the action it proposed")
    ttc_s: float = Field(2.0, ge=0, description="escalate an action that keeps speed with a time to collision under "
                                                "this [s]")
    wait_recheck_s: float = Field(
        2.0, ge=0, description="once System II has answered that a wait the scene does not explain goes on, ask it "
                               "again only after this much more waiting (how late the end of such a wait is seen) [s]")
    learn: bool = Field(True, description="store System II's answers to escalated frames in the memory bank after "
                                          "the run (online relabelling)")


class ReflectionSettings(BaseModel):
    """Reflection jobs: the backend that reflects and the durable queue they run on."""

    backend: Literal["rules", "llm"] = Field("rules", description="rules: hindsight analysis; llm: the paper's prompt")
    queue: Literal["sqlite", "redis"] = "sqlite"
    queue_path: str | None = Field(None, description="SQLite queue file (default: next to a SQLite memory bank)")
    redis_url: str = "redis://127.0.0.1:6379/0"
    retries: int = Field(2, ge=0, description="retries of a failing job")
    retry_delay_s: float = Field(1.0, ge=0, description="first retry delay; doubles each retry")
    time_limit_s: float = Field(120.0, gt=0, description="a job running longer fails this attempt")
    workers: int = Field(1, ge=1, description="consumer threads")


class ServicesSettings(BaseModel):
    """Service mode: the loop calls the scene and decision services over HTTP instead of in-process."""

    scene_url: str | None = Field(None, description="scene service; None describes scenes in the loop's process")
    decider_url: str = Field("http://127.0.0.1:8102", description="the service that decides (heuristic or analytic)")
    analytic_url: str | None = Field("http://127.0.0.1:8103", description="fallback decider when the first fails")
    timeout_s: float = Field(1.0, gt=0, description="per call; a slower service counts as failed")
    combined: bool = Field(True, description="with a scene service: one scene+decide call to the decider")
    max_body_bytes: int = Field(4_000_000, gt=0, description="largest request a service and reply the loop accept")
    workers: int = Field(1, ge=1, description="`leapad serve`: worker processes per service")
    max_batch: int = Field(32, ge=1, description="the heuristic service decides up to this many requests in "
                                                 "flight in one model pass (1: one by one)")
    batch_wait_ms: float = Field(0.0, ge=0, le=100, description="the heuristic service waits this long for a "
                                                                "batch to fill (0: never; a request waits only "
                                                                "for the batch before it)")
    host: str = "127.0.0.1"
    scene_port: int = 8101
    heuristic_port: int = 8102
    analytic_port: int = 8103


class APISettings(BaseModel):
    """The public REST API and the admin dashboard."""

    api_key: SecretStr = Field(SecretStr(""), description="X-API-Key for every endpoint; empty disables writes")
    read_key: SecretStr = Field(SecretStr(""), description="a second key that may only read (optional)")
    public_read: bool = Field(False, description="let reads through without a key (the bank holds what was learned)")
    runs_dir: str = Field("runs/api", description="where runs started through the API write their results")
    runs_root: str = Field("runs", description="the dashboard lists every results folder below this one, whichever "
                                               "command wrote it (leapad eval, the demo, the API)")
    uploads_dir: str = Field("runs/api-uploads", description="where POST /v1/cases unpacks uploaded case bundles")
    case_roots: list[str] | None = Field(
        None, description="folders a run's cases must lie in (JSON list); default: the bundled scenarios and "
                          "the uploads folder")
    max_body_bytes: int = Field(20_000_000, gt=0, description="larger requests get 413, counted while streaming")
    max_upload_bytes: int = Field(50_000_000, gt=0, description="largest case bundle (zip) POST /v1/cases accepts")
    max_unpacked_bytes: int = Field(500_000_000, gt=0, description="largest total size a case bundle unpacks to")
    max_upload_files: int = Field(2_000, gt=0, description="most files in a case bundle")
    session_ttl_s: float = Field(8 * 3600.0, gt=0, description="a dashboard login lasts this long [s]")
    login_free_attempts: int = Field(5, ge=1, description="wrong logins from one client before the back-off")
    login_backoff_max_s: float = Field(300.0, gt=0, description="longest wait the login back-off imposes [s]")
    trusted_proxies: list[str] = Field(
        default_factory=list, description="addresses (IPs or CIDR networks, JSON list) whose X-Forwarded-For and "
                                          "X-Forwarded-Proto the API believes, for the login back-off and the "
                                          "logs; empty: none, every client is the address it connects from")
    port: int = 8100
