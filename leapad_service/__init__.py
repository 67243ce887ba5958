"""leapad-service: closed-loop SUMO co-simulation for knowledge-driven driving agents (LeapAD)."""

__version__ = "0.1.0"
