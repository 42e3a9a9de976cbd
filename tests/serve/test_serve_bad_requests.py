"""Bad requests get a 4xx with a one-line reason, and the service keeps answering good ones in between."""

from __future__ import annotations

import json

import httpx
import pytest

from cotmon.client import Client, ServiceError, pair_payload

pytestmark = pytest.mark.needs_dev_data


@pytest.fixture(scope="module")
def good_body(dev_dataset) -> bytes:
    return json.dumps(pair_payload(dev_dataset.pairs[0])).encode()


def _bad_bodies(good: bytes) -> list[tuple[str, bytes, dict, int, str]]:
    """(case, body, query, expected status, words the detail must contain)."""
    obj = json.loads(good)
    nan = json.loads(good)
    nan["trajectory"]["xy_rig_m"][3] = [float("nan"), 0.0]  # json.dumps writes the NaN literal
    not_number = json.loads(good)
    not_number["trajectory"]["xy_rig_m"][2] = [{}, 1.0]
    empty_cot = dict(obj, cot="   ")
    backwards = json.loads(good)
    backwards["trajectory"]["timestamps_us"][5] = 0
    return [
        ("malformed JSON", b'{"pair_id": "x", "cot": ', {}, 400, "malformed JSON"),
        ("not an object", b"[1, 2, 3]", {}, 422, "invalid request"),
        ("NaN coordinate", json.dumps(nan).encode(), {}, 422, "trajectory.xy_rig_m: point 3 is not finite"),
        ("object as coordinate", json.dumps(not_number).encode(), {}, 422, "expected a list of [x, y] numbers"),
        ("empty CoT", json.dumps(empty_cot).encode(), {}, 422, "chain-of-thought is empty"),
        ("timestamps go back", json.dumps(backwards).encode(), {}, 422, "timestamps must increase"),
        ("unknown field", json.dumps(dict(obj, colour="red")).encode(), {}, 422, "colour"),
        ("10 MB body", b" " * (10 * 1024 * 1024), {}, 413, "larger than the limit"),
        ("unknown monitor", good, {"monitor": "oracle"}, 404, "known monitors"),
        ("networked monitor not enabled", good, {"monitor": "llm"}, 403, "not enabled"),
        ("unknown scene", json.dumps(dict(obj, scene_id="scn-nope")).encode(), {}, 404, "upload the scene"),
        (
            "monitor named twice",
            json.dumps(dict(obj, monitor="rule")).encode(),
            {"monitor": "rule-paper"},
            422,
            "named twice",
        ),
    ]


def test_bad_requests_interleaved_with_good_ones(rule_url, good_body):
    with httpx.Client(base_url=rule_url, timeout=30) as http:
        expected = http.post("/v1/check", content=good_body, headers={"Content-Type": "application/json"}).json()
        for case, body, query, status, words in _bad_bodies(good_body):
            resp = http.post("/v1/check", content=body, params=query, headers={"Content-Type": "application/json"})
            assert resp.status_code == status, (case, resp.text[:300])
            detail = resp.json()["detail"]
            assert words in detail and "\n" not in detail, (case, detail)
            ok = http.post("/v1/check", content=good_body, headers={"Content-Type": "application/json"})
            assert ok.status_code == 200, (case, ok.text[:300])
            assert {k: v for k, v in ok.json().items() if k != "latency_ms"} == {
                k: v for k, v in expected.items() if k != "latency_ms"
            }
        wrong_type = http.post("/v1/check", content=good_body, headers={"Content-Type": "text/plain"})
        assert wrong_type.status_code == 415 and "application/json" in wrong_type.json()["detail"]
        metrics = http.get("/metrics").text
    assert 'endpoint="/v1/check",status="413"' in metrics and 'endpoint="/v1/check",status="200"' in metrics


@pytest.fixture(scope="module")
def token_url(serve_live):
    from cotmon.serve import create_app

    with serve_live(create_app("rule", token="s3cret", budget_ms=5000)) as url:
        yield url


def test_a_token_is_required_when_configured(token_url, dev_dataset):
    pair = dev_dataset.pairs[0]
    for token in (None, "wrong"):
        with Client(token_url, token=token) as svc, pytest.raises(ServiceError) as err:
            svc.check(pair)
        assert err.value.status == 401 and "bearer token" in err.value.detail
        with Client(token_url, token=token) as svc, pytest.raises(ServiceError) as err:
            svc.metrics()
        assert err.value.status == 401
    with Client(token_url, token="s3cret") as svc:
        assert svc.check(pair).pair_id == pair.pair_id
        assert "cotmon_verdicts_total" in svc.metrics()
        assert svc.health().status == "ok"
    with Client(token_url) as svc:
        assert svc.health().status == "ok"  # liveness probes need no token
