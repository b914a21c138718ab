"""Backends that execute joint commands cycle by cycle: the simulator now, a real controller later."""
