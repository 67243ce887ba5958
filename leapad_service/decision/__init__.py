"""Deciding agents: the Agent protocol and its implementations."""
