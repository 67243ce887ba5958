"""Drive one case in sumo-gui over TraCI and take a TraCI screenshot of the followed ego mid-episode.

Run as ``python gui_probe.py CASE SHOT.png`` under an X display (the tests use Xvfb); prints the result as JSON.
The GUI is chosen when the loop is first imported, so this runs in its own process.
"""

import os
import sys

os.environ["LEAPAD_GUI"] = "true"

from leapad_service.agents.registry import make_agent  # noqa: E402
from leapad_service.config import Settings  # noqa: E402
from leapad_service.sim.case import load_case  # noqa: E402
from leapad_service.sim.episode import run_episode  # noqa: E402
from leapad_service.sim.sumo_api import libsumo  # noqa: E402


class Screenshot:
    """Any agent, plus a screenshot of sumo-gui's view at its ``at``-th decision."""

    def __init__(self, agent, path: str, at: int = 20) -> None:
        self.agent, self.path, self.at, self.n = agent, path, at, 0
        self.name, self.native_driver, self.perceives = agent.name, agent.native_driver, agent.perceives

    def reset(self, case):
        self.agent.reset(case)

    def decide(self, observation):
        self.n += 1
        if self.n == self.at:
            libsumo.gui.screenshot(libsumo.gui.DEFAULT_VIEW, self.path)  # drawn after the next step
        return self.agent.decide(observation)

    def close(self):
        self.agent.close()


if __name__ == "__main__":
    case, shot = sys.argv[1], sys.argv[2]
    settings = Settings(gui=True, gui_delay_ms=0)
    out = run_episode(load_case(case), Screenshot(make_agent("analytic", settings), shot), settings, seed=1)
    try:
        libsumo.close()
    except Exception as exc:  # an episode with SUMO's SSM device closes the simulation itself (to write its file)
        if "Not connected" not in str(exc):
            raise
    print(out.result.model_dump_json())
