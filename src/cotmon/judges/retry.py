"""Which judge failures are worth retrying, and how long to wait before the next attempt.

Rate limits (429), server errors (5xx), timeouts and dropped connections are transient; anything else
(400, 401, 404 ...) will fail again identically, so it is reported at once.
"""

from __future__ import annotations

import email.utils
import random
import time
from dataclasses import dataclass
from typing import Any

__all__ = ["RetryPolicy", "is_retryable", "retry_after_s", "status_of"]


@dataclass(frozen=True)
class RetryPolicy:
    """Exponential backoff with full jitter: attempt k waits uniform(0.5, 1.0) * min(max, base * 2**k).

    A server's Retry-After is honoured (capped at ``max_delay_s``) because it knows better than we do.
    """

    max_retries: int = 4
    base_delay_s: float = 1.0
    max_delay_s: float = 60.0

    def delay_s(self, retry_index: int, retry_after: float | None = None, rng: random.Random | None = None) -> float:
        if retry_after is not None and retry_after >= 0:
            return min(retry_after, self.max_delay_s)
        cap = min(self.max_delay_s, self.base_delay_s * (2**retry_index))
        return cap * (0.5 + 0.5 * (rng or random).random())


def status_of(exc: BaseException) -> int | None:
    status = getattr(exc, "status_code", None)
    return int(status) if isinstance(status, int) else None


def is_retryable(exc: BaseException) -> bool:
    import openai  # lazy: the judges package must import without the optional SDK

    if isinstance(exc, openai.APITimeoutError | openai.APIConnectionError):
        return True
    status = status_of(exc)
    return status is not None and (status == 429 or status == 408 or status >= 500)


def retry_after_s(exc: BaseException) -> float | None:
    """Seconds the server asked us to wait (``retry-after-ms`` or ``retry-after``, seconds or HTTP date)."""
    response: Any = getattr(exc, "response", None)
    headers = getattr(response, "headers", None)
    if headers is None:
        return None
    ms = headers.get("retry-after-ms")
    if ms:
        try:
            return float(ms) / 1e3
        except ValueError:
            pass
    raw = headers.get("retry-after")
    if not raw:
        return None
    try:
        return float(raw)
    except ValueError:
        pass
    try:
        when = email.utils.parsedate_to_datetime(raw)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())
