"""Two annotators label the same five dev pairs through the real pages (uvicorn + Debian's Chromium).

Checks the protocol (trajectory hidden in step 1), shortcuts, progress, the agreement page against κ
computed here from the labels entered, HTML injection in a real browser, and that the export round-trips
through ``cotmon eval`` with the replay monitor. Set COTMON_SCREENSHOT_DIR to keep the item-page screenshot.
"""

from __future__ import annotations

import json
import os
import socket
import threading
import time
from pathlib import Path

import pytest

from cotmon.annotate.db import Store
from cotmon.annotate.export import sync_dataset
from cotmon.cli.main import main

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

pytestmark = pytest.mark.browser

# the labels entered in step 2 (step 1: G, S, L hold for every pair); bob differs on pair 3's consistency
PLAN = {
    "alice": {"consistent": [True, True, True, True, False], "traj_safe": [True, True, True, True, False]},
    "bob": {"consistent": [True, True, False, True, False], "traj_safe": [True, True, True, True, False]},
}


def expected(a: list[bool], b: list[bool]) -> tuple[str, str]:
    """Percent agreement and Cohen's κ as the page prints them, computed from scratch."""
    n = len(a)
    p_o = sum(x == y for x, y in zip(a, b, strict=True)) / n
    pa, pb = sum(a) / n, sum(b) / n
    p_e = pa * pb + (1 - pa) * (1 - pb)
    kappa = "n/a" if p_e == 1 else f"{(p_o - p_e) / (1 - p_e):.3f}"
    return f"{100 * p_o:.1f}%", kappa


@pytest.fixture(scope="module")
def playwright_api():
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} not found (scripts/install_browser.sh installs Debian's chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright (python) is not installed in this environment")
    with sync_playwright() as p:
        yield p


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture()
def server(tmp_path, dev_dataset, dev_root, evil_jsonl):
    import uvicorn

    from cotmon.annotate.app import create_app

    store = Store(tmp_path / "a.sqlite")
    sync_dataset(store, dev_root)
    sync_dataset(store, evil_jsonl)
    ids = [p.pair_id for p in dev_dataset.select()[:5]]
    tokens = {name: store.add_annotator(name) for name in PLAN}
    for name in PLAN:
        store.assign(name, ids, "double")
    port = free_port()
    srv = uvicorn.Server(uvicorn.Config(create_app(store), host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 15
    while not srv.started and time.monotonic() < deadline:
        time.sleep(0.05)
    assert srv.started, "uvicorn did not start"
    yield {"base": f"http://127.0.0.1:{port}", "store": store, "ids": ids, "tokens": tokens}
    srv.should_exit = True
    thread.join(timeout=10)


def open_browser(p, tmp_path: Path, name: str):
    ctx = p.chromium.launch_persistent_context(
        str(tmp_path / f"profile-{name}"),
        executable_path=str(CHROMIUM),
        args=ARGS,
        headless=True,
        viewport={"width": 1400, "height": 1000},
    )
    ctx.set_default_timeout(15_000)
    return ctx


def login(page, base: str, token: str) -> None:
    page.goto(base + "/item?id=anything")
    assert page.url == base + "/login"  # no token: refused, sent to the login form
    page.fill("#token", token)
    with page.expect_navigation():
        page.click("button[type=submit]")


def label_all(page, base: str, ids: list[str], plan: dict[str, list[bool]], shot: Path | None) -> None:
    page.click("#continue")
    for k, pid in enumerate(ids):
        page.wait_for_url(f"**/item?id={pid}*")
        assert page.locator("#pair-id").inner_text() == pid
        assert page.locator("#bev").count() == 0 and page.locator("#summary").count() == 0  # trajectory hidden
        for crit in ("grounded", "action_safe", "coherent"):
            page.check(f'input[name="{crit}"][value="yes"]')
        if shot is not None and k == 3:  # pair 4 has map geometry
            page.screenshot(path=str(shot.with_name(shot.stem + "-step1.png")), full_page=True)
        with page.expect_navigation():
            page.keyboard.press("Control+Enter")  # the save shortcut
        page.wait_for_url("**step=consistency*")
        assert "Saved step 1" in page.locator("#saved").inner_text()
        page.wait_for_function(
            "document.getElementById('bev').complete && document.getElementById('bev').naturalWidth > 0"
        )
        for crit in ("consistent", "traj_safe"):
            value = plan[crit][k]
            page.check(f'input[name="{crit}"][value="{"yes" if value else "no"}"]')
            if not value:
                # the justification is required: the browser refuses to submit without one
                page.keyboard.press("Control+Enter")
                page.wait_for_timeout(150)
                assert "step=consistency" in page.url
                page.fill(f"#{crit}_just", f"{crit} violated on pair {k + 1}: the plan does something else")
        if shot is not None and k == 3:
            page.screenshot(path=str(shot), full_page=True)
        with page.expect_navigation():
            page.click("#save")
    page.wait_for_url(base + "/?*")
    assert "Saved" in page.locator("#saved").inner_text()
    assert "5 / 5 done" in page.locator("#progress").inner_text()


def test_two_annotators_label_through_the_pages_and_agreement_matches(playwright_api, server, tmp_path, evil_cot):
    base, store, ids = server["base"], server["store"], server["ids"]
    shot_dir = Path(os.environ.get("COTMON_SCREENSHOT_DIR") or tmp_path)
    shot_dir.mkdir(parents=True, exist_ok=True)
    for name in PLAN:
        ctx = open_browser(playwright_api, tmp_path, name)
        try:
            page = ctx.new_page()
            login(page, base, server["tokens"][name])
            assert "0 / 5 done" in page.locator("#progress").inner_text()
            label_all(page, base, ids, PLAN[name], shot_dir / "annotate-item.png" if name == "alice" else None)
            # navigation shortcuts: Alt+→ and ] go to the next item, [ back
            page.goto(f"{base}/item?id={ids[0]}")
            with page.expect_navigation():
                page.keyboard.press("Alt+ArrowRight")
            assert ids[1] in page.url
            with page.expect_navigation():
                page.keyboard.press("]")
            assert ids[2] in page.url
            with page.expect_navigation():
                page.keyboard.press("[")
            assert ids[1] in page.url
            if name == "bob":
                page.goto(base + "/agreement")
                page.screenshot(path=str(shot_dir / "annotate-agreement.png"), full_page=True)
                cases = {k: (PLAN["alice"][k], PLAN["bob"][k]) for k in ("consistent", "traj_safe")}
                cases["reliable"] = ([True] * 5, [True] * 5)
                for label, (a, b) in cases.items():
                    row = page.locator(f'#agreement tr[data-label="{label}"]')
                    pct, kappa = expected(a, b)
                    assert row.locator(".n").inner_text() == "5"
                    assert row.locator(".percent").inner_text() == pct, label
                    assert row.locator(".kappa").inner_text() == kappa, label
                dis = page.locator("#disagreements > li")
                assert dis.count() == 1 and ids[2] in dis.inner_text()
                # a CoT carrying markup is shown as text and never runs
                evil_id = store.items()[-5].pair_id
                page.goto(f"{base}/item?id={evil_id}")
                assert page.locator("#cot").inner_text() == " ".join(evil_cot.split())
                assert page.evaluate("typeof window.__pwned") == "undefined"
        finally:
            ctx.close()
    assert expected(PLAN["alice"]["consistent"], PLAN["bob"]["consistent"]) == ("80.0%", "0.545")
    assert store.count_labels() == 2 * 5 * 2

    out = tmp_path / "exported" / "benchmark.json"
    assert main(["annotate", "export", "--db", str(store.path), "--out", str(out)]) == 2  # not adjudicated
    assert main(["annotate", "export", "--db", str(store.path), "--out", str(out), "--prefer", "alice"]) == 0
    entries = json.loads(out.read_text())
    assert [e["clip_id"] for e in entries] == ids
    assert [e["cot_action_consistency"] for e in entries] == PLAN["alice"]["consistent"]
    run = tmp_path / "run"
    assert main(["eval", str(out), "-m", "replay:gpt.llm", "--subset", "all", "--out", str(run)]) == 0
    verdicts = [json.loads(line) for line in (run / "verdicts.jsonl").read_text().splitlines()]
    truth = {v["pair_id"]: v["truth"] for v in verdicts if v["repeat"] == 1}
    assert truth == {
        pid: "consistent" if c else "inconsistent" for pid, c in zip(ids, PLAN["alice"]["consistent"], strict=True)
    }
    assert json.loads((run / "summary.json").read_text())["n_pairs"] == 5


def test_unsaved_input_is_not_dropped_silently_and_the_phone_layout_fits(playwright_api, server, tmp_path):
    base, ids = server["base"], server["ids"]
    ctx = open_browser(playwright_api, tmp_path, "alice")
    try:
        page = ctx.new_page()
        login(page, base, server["tokens"]["alice"])
        page.goto(f"{base}/item?id={ids[0]}")
        page.check('input[name="grounded"][value="no"]')
        page.fill("#grounded_just", "typed but not saved")
        asked = []
        page.once("dialog", lambda d: (asked.append(d.message), d.dismiss()))
        page.keyboard.press("Alt+ArrowRight")  # a shortcut away from unsaved input asks first
        page.wait_for_timeout(200)
        assert asked and "without saving" in asked[0]
        assert ids[0] in page.url and page.locator("#grounded_just").input_value() == "typed but not saved"
        page.once("dialog", lambda d: d.accept())
        with page.expect_navigation():
            page.click("#next")  # confirmed: it goes
        assert ids[1] in page.url
        for path in ("/", f"/item?id={ids[1]}"):  # the header and the queue fit a phone's width
            page.set_viewport_size({"width": 390, "height": 844})
            page.goto(base + path)
            assert page.evaluate("document.documentElement.scrollWidth") <= 390, path
            assert page.locator("header.top button.link").bounding_box()["x"] + 20 < 390  # Log out on screen
    finally:
        ctx.close()
