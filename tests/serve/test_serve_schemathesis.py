"""schemathesis over a real socket: requests generated from the service's own OpenAPI document get no 5xx.

Positive (schema-valid) and negative (schema-violating) requests. Drives schemathesis' strategies with hypothesis directly (its pytest plugin does not load under this
pytest); a bounded number of examples per operation keeps the run short.
"""

from __future__ import annotations

import pytest

schemathesis = pytest.importorskip("schemathesis")
import httpx  # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

pytestmark = pytest.mark.needs_dev_data

EXAMPLES_PER_OPERATION = 25  # per operation and generation mode


def test_generated_requests_never_get_a_server_error(rule_url):
    schema = schemathesis.openapi.from_url(f"{rule_url}/openapi.json")
    operations = [result.ok() for result in schema.get_all_operations()]
    assert {f"{op.method.upper()} {op.path}" for op in operations} >= {
        "POST /v1/check",
        "POST /v1/select",
        "POST /v1/scenes",
        "GET /v1/monitors",
        "GET /healthz",
        "GET /metrics",
    }
    seen: dict[str, set[int]] = {}
    for op in operations:
        for mode in (schemathesis.GenerationMode.POSITIVE, schemathesis.GenerationMode.NEGATIVE):
            if mode is schemathesis.GenerationMode.NEGATIVE and op.method.upper() != "POST":
                continue  # only bodies have a schema to violate (a path segment is any string)
            _fuzz(op, mode, seen.setdefault(f"{op.method.upper()} {op.path}", set()))
    assert all(seen.values()), seen  # every operation was exercised


def _fuzz(op, mode, statuses: set[int]) -> None:
    @given(case=op.as_strategy(generation_mode=mode))
    @settings(
        max_examples=EXAMPLES_PER_OPERATION,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=list(HealthCheck),
    )
    def run(case):
        response = case.call(timeout=10)
        statuses.add(response.status_code)
        assert response.status_code < 500, (case.method, case.path, response.status_code, response.text[:500])

    run()


finite = st.floats(min_value=-1e300, max_value=1e300, allow_nan=False, allow_infinity=False)


@given(
    xy=st.lists(st.tuples(finite, finite), min_size=3, max_size=80),
    steps=st.lists(st.integers(min_value=1, max_value=10**9), min_size=79, max_size=79),
    cot=st.text(min_size=1, max_size=200).filter(str.strip),
)
@settings(max_examples=60, deadline=None, derandomize=True, database=None, suppress_health_check=list(HealthCheck))
def test_valid_but_extreme_pairs_reach_the_monitor_and_get_a_verdict(rule_url, xy, steps, cot):
    """Schema-valid bodies rarely survive the cross-field rules (>= 3 poses, increasing timestamps), so
    this builds valid pairs with extreme geometry (1e300 m, 1 µs steps) to drive the monitor itself."""
    timestamps = [0]
    for step in steps[: len(xy) - 1]:
        timestamps.append(timestamps[-1] + step)
    body = {"cot": cot, "trajectory": {"timestamps_us": timestamps, "xy_rig_m": [list(p) for p in xy]}}
    response = httpx.post(f"{rule_url}/v1/check", json=body, timeout=10)
    assert response.status_code == 200, response.text[:500]
    assert response.json()["label"] in ("consistent", "inconsistent", "abstain")
