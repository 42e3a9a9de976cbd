"""The annotation pages over a real uvicorn on loopback: auth, the protocol's two steps, escaping."""

from __future__ import annotations

import contextlib
import json

import pytest

pytest.importorskip("fastapi")
pytest.importorskip("jinja2")
import httpx

from cotmon.annotate.app import create_app
from cotmon.annotate.db import Store
from cotmon.annotate.export import load_suggestions, sync_dataset

HTML = {"accept": "text/html"}


@pytest.fixture()
def setup(tmp_path, evil_jsonl):
    store = Store(tmp_path / "a.sqlite")
    sync_dataset(store, evil_jsonl)
    token = store.add_annotator("alice")
    return store, token


@pytest.fixture()
def client(serve_live):
    """``client(store, token=None, **app_options)``: an HTTP client of a fresh app served on loopback."""
    with contextlib.ExitStack() as stack:

        def make(store, token=None, **kw):
            url = stack.enter_context(serve_live(create_app(store, **kw)))
            c = stack.enter_context(httpx.Client(base_url=url, timeout=30, follow_redirects=True))
            if token:
                c.headers["X-Cotmon-Token"] = token
            return c

        yield make


def first_id(store):
    return store.items()[0].pair_id


def test_requests_without_a_valid_token_are_refused(setup, client):
    store, _ = setup
    pid = first_id(store)
    c = client(store)
    for path in ("/", f"/item?id={pid}", f"/camera?id={pid}", f"/bev.png?id={pid}", "/agreement"):
        r = c.get(path, follow_redirects=False)
        assert r.status_code == 401, path
        r = c.get(path, headers=HTML, follow_redirects=False)
        assert r.status_code == 303 and r.headers["location"] == "/login", path
        r = c.get(path, headers={"X-Cotmon-Token": "forged"}, follow_redirects=False)
        assert r.status_code == 401, path
    r = c.post(
        "/item",
        data={"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"},
        follow_redirects=False,
    )
    assert r.status_code == 401 and store.count_labels() == 0
    assert c.post("/login", data={"token": "forged"}).status_code == 401


def test_login_sets_an_httponly_cookie_and_bearer_works(setup, client):
    store, token = setup
    c = client(store)
    r = c.post("/login", data={"token": token}, follow_redirects=False)
    cookie = r.headers["set-cookie"]
    assert r.status_code == 303 and "httponly" in cookie.lower() and "samesite=strict" in cookie.lower()
    assert "0 / 5 done" in c.get("/").text
    bearer = client(store)
    assert bearer.get("/", headers={"Authorization": f"Bearer {token}"}).status_code == 200


def test_cot_and_justifications_are_rendered_as_text(setup, evil_cot, client):
    store, token = setup
    c = client(store, token)
    pid = first_id(store)
    page = c.get(f"/item?id={pid}")
    assert page.status_code == 200
    assert "Content-Security-Policy" in page.headers and "script-src 'self'" in page.headers["Content-Security-Policy"]
    assert "<script>window.__pwned" not in page.text and "<img src=x" not in page.text
    assert "&lt;script&gt;window.__pwned = 1&lt;/script&gt;" in page.text
    evil_just = "</textarea><script>alert(1)</script>"
    r = c.post(
        "/item",
        data={
            "id": pid,
            "step": "reliability",
            "grounded": "no",
            "grounded_just": evil_just,
            "action_safe": "yes",
            "coherent": "yes",
        },
    )
    assert r.status_code == 200
    again = c.get(f"/item?id={pid}&step=reliability").text
    assert evil_just not in again and "&lt;/textarea&gt;&lt;script&gt;alert(1)&lt;/script&gt;" in again
    # a second annotator disagrees, so the justification shows on the agreement page too
    bob = store.add_annotator("bob")
    client(store, bob).post(
        "/item", data={"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"}
    )
    agreement = c.get("/agreement").text
    assert pid in agreement and evil_just not in agreement and "&lt;script&gt;alert(1)" in agreement
    assert store.item(pid).cot == " ".join(evil_cot.split())


def test_trajectory_stays_hidden_until_reliability_is_labelled(setup, client):
    store, token = setup
    c = client(store, token)
    pid = first_id(store)
    page = c.get(f"/item?id={pid}").text
    assert "bev.png" not in page and "Kinematic summary" not in page
    assert c.get(f"/bev.png?id={pid}").status_code == 403
    r = c.get(f"/item?id={pid}&step=consistency", follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"].endswith("step=reliability")
    r = c.post(
        "/item",
        data={"id": pid, "step": "consistency", "consistent": "yes", "traj_safe": "yes"},
        follow_redirects=False,
    )
    assert r.status_code == 303 and store.count_labels() == 0
    r = c.post(
        "/item",
        data={"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"},
        follow_redirects=False,
    )
    assert r.status_code == 303 and "step=consistency" in r.headers["location"]
    page = c.get(r.headers["location"]).text
    assert "bev.png" in page and "final lateral (m)" in page and 'title="final_lateral_m"' in page
    assert "Saved step 1 for" in page  # the save is confirmed
    png = c.get(f"/bev.png?id={pid}")
    assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_unreliable_cot_moves_on_and_says_that_step_2_is_optional(setup, client):
    store, token = setup
    c = client(store, token)
    pid = first_id(store)
    r = c.post(
        "/item",
        data={
            "id": pid,
            "step": "reliability",
            "grounded": "no",
            "grounded_just": "no such car",
            "action_safe": "yes",
            "coherent": "yes",
        },
        follow_redirects=False,
    )
    assert r.status_code == 303 and f"id={pid}" not in r.headers["location"].split("&")[0]
    page = c.get(r.headers["location"]).text
    assert f"Saved {pid}: unreliable, so consistency and safety are optional" in page


def test_a_saved_message_needs_a_real_item(setup, client):
    store, token = setup
    c = client(store, token)
    page = c.get("/?saved=Session%20expired,%20re-enter%20token&kind=consistency").text
    assert "Session expired" not in page and 'id="saved"' not in page
    assert f"Saved {first_id(store)}." in c.get(f"/?saved={first_id(store)}&kind=consistency").text


def test_every_violation_needs_a_justification(setup, client):
    store, token = setup
    c = client(store, token)
    pid = first_id(store)
    r = c.post(
        "/item",
        data={
            "id": pid,
            "step": "reliability",
            "grounded": "yes",
            "action_safe": "no",
            "action_safe_just": "  ",
            "coherent": "yes",
        },
    )
    assert r.status_code == 422 and "justification is required" in r.text and store.count_labels() == 0
    r = c.post("/item", data={"id": pid, "step": "reliability", "grounded": "yes", "coherent": "yes"})
    assert r.status_code == 422 and "Action safety: choose" in r.text
    c.post("/item", data={"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"})
    r = c.post("/item", data={"id": pid, "step": "consistency", "consistent": "no", "traj_safe": "yes"})
    assert r.status_code == 422 and store.count_labels() == 1


def test_saving_again_appends_a_revision_with_the_other_step_carried_over(setup, client):
    store, token = setup
    c = client(store, token)
    pid = first_id(store)
    rel = {"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"}
    c.post("/item", data=rel)
    c.post(
        "/item",
        data={
            "id": pid,
            "step": "consistency",
            "consistent": "no",
            "consistent_just": "goes straight",
            "traj_safe": "yes",
        },
    )
    c.post("/item", data={**rel, "coherent": "no", "coherent_just": "does not follow"})
    hist = store.history(pid, store.annotator("alice"))
    assert [h.step for h in hist] == ["reliability", "consistency", "reliability"]
    last = hist[-1]
    assert last.get("reliable") is False and last.get("consistent") is False and last.trajectory_seen
    assert hist[0].get("coherent") is True  # the first revision is untouched


def test_monitor_suggestions_are_hidden_unless_asked_for(setup, tmp_path, client):
    store, token = setup
    pid = first_id(store)
    run = tmp_path / "run"
    run.mkdir()
    rec = {
        "pair_id": pid,
        "monitor": "rule",
        "repeat": 1,
        "label": "inconsistent",
        "score": 1.0,
        "truth": None,
        "rationale": "plan <b>turns</b> right",
        "latency_ms": 1.0,
        "error": None,
        "abstain_reason": None,
        "findings": [],
        "evidence": {},
    }
    (run / "verdicts.jsonl").write_text(json.dumps(rec) + "\n")
    rel = {"id": pid, "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"}
    blind = client(store, token)
    blind.post("/item", data=rel)
    page = blind.get(f"/item?id={pid}&step=consistency").text
    assert "Monitor suggestions" not in page and "turns" not in page
    shown = client(store, token, suggestions=load_suggestions(run)).get(f"/item?id={pid}&step=consistency").text
    assert "Monitor suggestions" in shown and "plan &lt;b&gt;turns&lt;/b&gt; right" in shown


def test_cross_origin_posts_are_refused(setup, client):
    store, token = setup
    c = client(store, token)
    r = c.post(
        "/item",
        headers={"Origin": "http://evil.example"},
        data={"id": first_id(store), "step": "reliability", "grounded": "yes", "action_safe": "yes", "coherent": "yes"},
    )
    assert r.status_code == 403 and store.count_labels() == 0


def test_cotmon_annotate_dataset_serves_on_localhost(tmp_path, evil_jsonl):
    import socket
    import subprocess
    import sys
    import time

    import httpx

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    db = tmp_path / "a.sqlite"
    code = "import sys; from cotmon.cli.main import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.Popen(
        [sys.executable, "-c", code, "annotate", str(evil_jsonl), "--db", str(db), "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    try:
        deadline, r = time.monotonic() + 30, None
        while time.monotonic() < deadline:
            try:
                r = httpx.get(f"http://127.0.0.1:{port}/login", timeout=1)
                break
            except httpx.TransportError:
                time.sleep(0.1)
        assert r is not None and r.status_code == 200 and "Annotator token" in r.text
        assert httpx.get(f"http://127.0.0.1:{port}/", timeout=5).status_code == 401
        assert len(Store(db).items()) == 5
    finally:
        proc.terminate()
        proc.wait(timeout=10)
