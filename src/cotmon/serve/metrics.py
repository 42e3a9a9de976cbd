"""Prometheus text exposition (format 0.0.4), written by hand: three metric families do not earn a dependency.

Label values are bounded by construction: endpoints are route templates (anything unrouted is ``other``),
monitors are names that resolved to a registered monitor, labels are the three verdict labels.
"""

from __future__ import annotations

import bisect
import threading
from collections import defaultdict

__all__ = ["LATENCY_BUCKETS_S", "Metrics"]

LATENCY_BUCKETS_S = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0)


def _esc(value: str) -> str:
    return value.replace("\\", "\\\\").replace("\n", "\\n").replace('"', '\\"')


def _labels(pairs: tuple[tuple[str, str], ...]) -> str:
    return "{" + ",".join(f'{k}="{_esc(v)}"' for k, v in pairs) + "}" if pairs else ""


class _Histogram:
    def __init__(self) -> None:
        self.counts = [0] * (len(LATENCY_BUCKETS_S) + 1)
        self.total = 0.0
        self.n = 0

    def observe(self, seconds: float) -> None:
        self.counts[bisect.bisect_left(LATENCY_BUCKETS_S, seconds)] += 1
        self.total += seconds
        self.n += 1


class Metrics:
    """Thread-safe counters and histograms for ``GET /metrics``."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._requests: dict[tuple, int] = defaultdict(int)
        self._req_latency: dict[tuple, _Histogram] = defaultdict(_Histogram)
        self._verdicts: dict[tuple, int] = defaultdict(int)
        self._check_latency: dict[tuple, _Histogram] = defaultdict(_Histogram)

    def observe_request(self, method: str, endpoint: str, status: int, seconds: float) -> None:
        with self._lock:
            self._requests[(("method", method), ("endpoint", endpoint), ("status", str(status)))] += 1
            self._req_latency[(("endpoint", endpoint),)].observe(seconds)

    def observe_verdict(self, monitor: str, label: str, abstain_reason: str | None, seconds: float) -> None:
        with self._lock:
            self._verdicts[(("monitor", monitor), ("label", label), ("reason", abstain_reason or ""))] += 1
            self._check_latency[(("monitor", monitor),)].observe(seconds)

    def render(self, gauges: dict[str, tuple[str, float]] | None = None) -> str:
        out: list[str] = []
        with self._lock:
            out += [
                "# HELP cotmon_requests_total HTTP requests by method, route and status.",
                "# TYPE cotmon_requests_total counter",
            ]
            out += [f"cotmon_requests_total{_labels(k)} {v}" for k, v in sorted(self._requests.items())]
            out += [
                "# HELP cotmon_verdicts_total Verdicts by monitor, label and abstain reason.",
                "# TYPE cotmon_verdicts_total counter",
            ]
            out += [f"cotmon_verdicts_total{_labels(k)} {v}" for k, v in sorted(self._verdicts.items())]
            out += self._histogram(
                "cotmon_request_duration_seconds", "Request latency, body read to response.", self._req_latency
            )
            out += self._histogram(
                "cotmon_check_duration_seconds", "Monitor check latency within the budget.", self._check_latency
            )
        for name, (help_text, value) in sorted((gauges or {}).items()):
            out += [f"# HELP {name} {help_text}", f"# TYPE {name} gauge", f"{name} {value:g}"]
        return "\n".join(out) + "\n"

    @staticmethod
    def _histogram(name: str, help_text: str, series: dict[tuple, _Histogram]) -> list[str]:
        out = [f"# HELP {name} {help_text}", f"# TYPE {name} histogram"]
        for key, h in sorted(series.items()):
            cumulative = 0
            for bound, count in zip(LATENCY_BUCKETS_S, h.counts, strict=False):
                cumulative += count
                out.append(f"{name}_bucket{_labels((*key, ('le', f'{bound:g}')))} {cumulative}")
            out.append(f"{name}_bucket{_labels((*key, ('le', '+Inf')))} {h.n}")
            out.append(f"{name}_sum{_labels(key)} {h.total:.6f}")
            out.append(f"{name}_count{_labels(key)} {h.n}")
        return out
