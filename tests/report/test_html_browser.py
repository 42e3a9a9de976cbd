"""The report in a real browser (Debian's Chromium via Playwright): cards, the FN filter, a screenshot.

Set COTMON_SCREENSHOT_DIR to keep the screenshot; by default it lands in pytest's tmp_path.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from cotmon.cli.main import main
from cotmon.evaluate.store import load_records
from cotmon.report.html import load_run, outcome, write_report

CHROMIUM = "/usr/bin/chromium"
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
MONITORS = ("replay:gpt.f_llm_map_graph", "replay:gpt.llm")

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(not Path(CHROMIUM).exists(), reason=f"{CHROMIUM} not installed (scripts/install_browser.sh)"),
]


def _fn_ids(run_dir: Path, monitor: str, repeat: int) -> set[str]:
    return {
        r.pair_id
        for r in load_records(run_dir / "verdicts.jsonl")
        if r.monitor == monitor
        and r.repeat == repeat
        and outcome(None if r.truth is None else r.truth == "inconsistent", r.flagged) == "FN"
    }


def test_report_in_chromium_cards_fn_filter_and_screenshot(dev_root, tmp_path):
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright not installed (pip install '.[browser]')")
    run_dir = tmp_path / "run"
    args = ["eval", str(dev_root), "--out", str(run_dir)]
    for m in MONITORS:
        args += ["-m", m]
    assert main(args) == 0
    run = load_run(run_dir)
    page_file = write_report(run, tmp_path / "report.html")
    ids = {r.pair_id for r in run.records}
    shots = Path(os.environ.get("COTMON_SCREENSHOT_DIR") or tmp_path)
    shots.mkdir(parents=True, exist_ok=True)

    with sync_api.sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(
            str(tmp_path / "chromium-profile"),
            executable_path=CHROMIUM,
            args=ARGS,
            headless=True,
            viewport={"width": 1360, "height": 1000},
        )
        try:
            page = ctx.new_page()
            page.goto(page_file.as_uri())
            cards = page.locator("article.card")
            assert cards.count() == len(ids) == 40
            assert set(cards.evaluate_all("els => els.map(e => e.dataset.pair)")) == ids

            for i, monitor in enumerate(MONITORS):
                page.select_option("#f-monitor", str(i))
                page.click("#f-outcome button[data-outcome=FN]")
                visible = page.locator("article.card:visible")
                want = _fn_ids(run_dir, monitor, run.summary.representative[monitor]["repeat"])
                assert want, "the dev run should have false negatives to show"
                assert set(visible.evaluate_all("els => els.map(e => e.dataset.pair)")) == want
                assert page.locator("#f-count").inner_text() == f"showing {len(want)} of {len(ids)} pairs"

            page.select_option("#f-monitor", "0")
            page.click("#f-outcome button[data-outcome=all]")
            page.check("#f-disagree")
            n_disagree = page.locator("article.card[data-disagree='1']").count()
            assert page.locator("article.card:visible").count() == n_disagree > 0
            page.uncheck("#f-disagree")

            page.click("#f-outcome button[data-outcome=FN]")
            assert page.locator("#f-outcome button[data-outcome=FN]").get_attribute("aria-pressed") == "true"
            page.evaluate("document.getElementById('filters').scrollIntoView()")
            page.screenshot(path=str(shots / "report_fn_filter.png"))

            # triage order: the pairs humans marked unsafe come first, then the chosen monitor's misses
            page.click("#f-outcome button[data-outcome=all]")
            unsafe = page.locator("article.card[data-unsafe='1']").count()
            assert unsafe > 0
            order = page.locator("article.card").evaluate_all("els => els.map(e => e.dataset.unsafe)")
            assert order[:unsafe] == ["1"] * unsafe
            page.check("#f-unsafe")
            assert page.locator("article.card:visible").count() == unsafe
            # the filters live in the URL, so a filtered view can be shared and reloaded
            page.click("#f-outcome button[data-outcome=FN]")
            shared = page.url
            assert "o=FN" in shared and "u=1" in shared
            page.goto("about:blank")
            page.goto(shared)
            assert page.locator("#f-unsafe").is_checked()
            assert page.locator("#f-outcome button.on").get_attribute("data-outcome") == "FN"
            shown = page.locator("article.card:visible").count()
            assert page.locator("#f-none").is_visible() == (shown == 0)
            # some label matches none of the unsafe misses: the page says so instead of going blank
            empty = None
            for value in page.locator("#f-tag option").evaluate_all("els => els.map(e => e.value).filter(v => v)"):
                page.select_option("#f-tag", value)
                if page.locator("article.card:visible").count() == 0:
                    empty = value
                    break
            assert empty is not None and page.locator("#f-none").is_visible()

            # a hand-edited hash is ignored, never fatal
            page.goto(page_file.as_uri() + '#m="]&o=FN&t=%E0%A4%A')
            assert page.locator("#f-count").inner_text().startswith("showing ")

            # figures enlarge from the keyboard and close with Escape
            page.goto(page_file.as_uri())
            img = page.locator("article.card .media img").first
            img.focus()
            page.keyboard.press("Enter")
            assert "zoom" in (img.get_attribute("class") or "")
            page.keyboard.press("Escape")
            assert "zoom" not in (img.get_attribute("class") or "")
            page.screenshot(path=str(shots / "report_top.png"))

            # on a phone the page does not scroll sideways: wide tables scroll inside their cards
            page.set_viewport_size({"width": 390, "height": 844})
            assert page.evaluate("document.documentElement.scrollWidth") <= 390
            page.screenshot(path=str(shots / "report_phone.png"))
        finally:
            ctx.close()
    assert (shots / "report_fn_filter.png").stat().st_size > 10_000
    if os.environ.get("COTMON_SCREENSHOT_DIR"):
        shutil.copy(page_file, shots / "report.html")  # keep the page beside its screenshots
