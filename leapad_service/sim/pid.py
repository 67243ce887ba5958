"""Longitudinal PID controller with a sliding error window (the paper's appendix A controller)."""

from __future__ import annotations

from collections import deque


class PIDController:
    """PID over a window of the last ``buffer`` errors.

    As in the TransFuser-family controllers the paper builds on, the integral term is the mean of the
    window (so it cannot wind up without bound) and the derivative is the last difference.
    """

    def __init__(self, kp: float, ki: float, kd: float, buffer: int) -> None:
        self.kp, self.ki, self.kd = kp, ki, kd
        self._window: deque[float] = deque(maxlen=buffer)
        self._sum = 0.0  # running sum of the window: the loop calls step() every simulation step

    def reset(self) -> None:
        """Forget the error history (new episode)."""
        self._window.clear()
        self._sum = 0.0

    def step(self, error: float) -> float:
        """Feed one error sample and return the control output."""
        if len(self._window) == self._window.maxlen:
            self._sum -= self._window[0]
        self._window.append(error)
        self._sum += error
        integral = self._sum / len(self._window)
        derivative = self._window[-1] - self._window[-2] if len(self._window) >= 2 else 0.0
        return self.kp * error + self.ki * integral + self.kd * derivative
