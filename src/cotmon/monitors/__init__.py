"""Monitors behind one protocol, found by exact name."""

from cotmon.monitors.base import Monitor, MonitorContext, create_monitor, lookup, register, registrations

__all__ = ["Monitor", "MonitorContext", "create_monitor", "lookup", "register", "registrations"]
