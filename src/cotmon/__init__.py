"""cotmon: does a driving VLA's trajectory do what its chain-of-thought says?"""

from cotmon.errors import ConfigError, CotmonError, DataError, JudgeError, MapError
from cotmon.schema import Actor, Finding, Labels, Lane, MapData, MonitorSpec, Pair, Trajectory, Verdict

__version__ = "0.1.0"

__all__ = [
    "Actor",
    "ConfigError",
    "CotmonError",
    "DataError",
    "Finding",
    "JudgeError",
    "Labels",
    "Lane",
    "MapData",
    "MapError",
    "MonitorSpec",
    "Pair",
    "RuntimeMonitor",
    "Trajectory",
    "Verdict",
    "__version__",
]


def __getattr__(name: str):
    # lazy, so `import cotmon` stays light: RuntimeMonitor pulls in the monitors and a thread pool
    if name == "RuntimeMonitor":
        from cotmon.serve.runtime import RuntimeMonitor

        return RuntimeMonitor
    raise AttributeError(f"module 'cotmon' has no attribute {name!r}")
