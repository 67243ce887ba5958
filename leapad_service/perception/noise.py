"""A configurable perception-noise model (range error, speed error, missed detections), seeded per episode."""

from __future__ import annotations

import math
import random

from leapad_service.config import NoiseSettings
from leapad_service.schemas import EgoState, Perception


class PerceptionNoise:
    """Corrupts sensor reports before any agent sees them; identity when every rate is zero."""

    def __init__(self, cfg: NoiseSettings, seed: int) -> None:
        self.cfg = cfg
        self.rng = random.Random(seed)

    @property
    def enabled(self) -> bool:
        """Whether this model changes anything."""
        c = self.cfg
        return c.distance_std_m > 0 or c.speed_std > 0 or c.miss_rate > 0

    def apply(self, perception: Perception, ego: EgoState) -> Perception:
        """A noisy copy: each object may be missed, its range from the ego and its speed perturbed."""
        if not self.enabled:
            return perception
        c, rng = self.cfg, self.rng
        objects = []
        for obj in perception.objects:
            if rng.random() < c.miss_rate:
                continue
            dx, dy = obj.x - ego.x, obj.y - ego.y
            rng_m = math.hypot(dx, dy) or 1e-6
            scale = max(rng_m + rng.gauss(0.0, c.distance_std_m), 0.0) / rng_m if c.distance_std_m else 1.0
            speed = max(obj.speed + rng.gauss(0.0, c.speed_std), 0.0) if c.speed_std else obj.speed
            objects.append(obj.model_copy(update={"x": ego.x + dx * scale, "y": ego.y + dy * scale, "speed": speed}))
        lights = [
            light.model_copy(update={"distance": max(light.distance + rng.gauss(0.0, c.distance_std_m), 0.0)})
            for light in perception.lights
        ] if c.distance_std_m else perception.lights
        return perception.model_copy(update={"objects": objects, "lights": lights})
