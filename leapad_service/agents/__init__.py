"""Agents by name: the registry that finds every agent, built-in or plugin, through the ``leapad.agents``
entry points and builds it from its name (``registry.py``)."""
