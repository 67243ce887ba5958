"""The one configuration object of leapad-service.

Every tunable lives here and can be set by an environment variable with the ``LEAPAD_`` prefix
(nested fields use ``__``, e.g. ``LEAPAD_PID__KP=4``). Defaults follow the LeapAD paper
(appendix A) and the CARLA leaderboard's driving score (https://leaderboard.carla.org/#evaluation-and-metrics;
``docs/metrics.md`` says how it is measured here). The sections are in ``sections.py``; the Settings object, its
loader and the helpers over it in ``settings.py``.
"""

from leapad_service.config.sections import (
    AnalyticSettings,
    APISettings,
    EmbeddingsSettings,
    GateSettings,
    HeuristicSettings,
    LLMSettings,
    MemorySettings,
    NoiseSettings,
    PerceptionSettings,
    PIDSettings,
    ReflectionSettings,
    RulesSettings,
    ScoringSettings,
    ServicesSettings,
    SSMSettings,
)
from leapad_service.config.settings import Settings, get_settings, mask_url, recorded_settings, with_overrides

__all__ = [
    "APISettings",
    "AnalyticSettings",
    "EmbeddingsSettings",
    "GateSettings",
    "HeuristicSettings",
    "LLMSettings",
    "MemorySettings",
    "NoiseSettings",
    "PIDSettings",
    "PerceptionSettings",
    "ReflectionSettings",
    "RulesSettings",
    "SSMSettings",
    "ScoringSettings",
    "ServicesSettings",
    "Settings",
    "get_settings",
    "mask_url",
    "recorded_settings",
    "with_overrides",
]
