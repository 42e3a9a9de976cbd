"""The annotation web app: FastAPI with server-rendered Jinja pages (autoescaped), no front-end build.

Protocol (paper §III-B): the reliability step (G, S, L) shows the camera frame and the CoT with the
trajectory hidden — the BEV plot and kinematics are refused until this annotator has saved a reliability
label for the item; the consistency/safety step then shows the trajectory. Every save appends a revision.
Every page, image and form post needs a valid annotator token (login cookie, ``X-Cotmon-Token`` or a
bearer header); the CSP forbids inline script, so CoT text can only ever be text.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, quote, urlsplit

from fastapi import FastAPI, Request
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, RedirectResponse, Response
from fastapi.staticfiles import StaticFiles
from jinja2 import Environment, FileSystemLoader, select_autoescape

from cotmon.annotate.agreement import agreement_table, disagreements
from cotmon.annotate.db import Annotator, Item, LabelRow, Store
from cotmon.annotate.rubric import AGREEMENT_LABELS, CONSISTENCY, LABEL_TITLES, RELIABILITY, TRAJECTORY_SAFETY
from cotmon.schema import Pair

COOKIE = "cotmon_annotator"
HERE = Path(__file__).parent
CSP = (
    "default-src 'none'; img-src 'self'; style-src 'self'; script-src 'self'; form-action 'self'; "
    "frame-ancestors 'none'; base-uri 'none'"
)
STEPS = ("reliability", "consistency")


class NotLoggedIn(Exception):
    pass


def _env() -> Environment:
    env = Environment(
        loader=FileSystemLoader(HERE / "templates"),
        autoescape=select_autoescape(["html"]),
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["q"] = lambda s: quote(str(s), safe="")
    env.filters["yesno"] = lambda v: "—" if v is None else ("yes" if v else "no")
    env.filters["pct"] = lambda v: "n/a" if v is None else f"{v:.1f}%"
    env.filters["num"] = lambda v, nd=3: "n/a" if v is None else f"{v:.{nd}f}"
    env.filters["readable"] = readable_key
    return env


_UNITS = (("_ms2", " (m/s²)"), ("_deg", " (°)"), ("_ms", " (m/s)"), ("_mps", " (m/s)"), ("_m", " (m)"), ("_s", " (s)"))


_SAVED = {
    "reliable": "Saved step 1 for {id}: reliable. Now judge consistency and safety.",
    "unreliable": "Saved {id}: unreliable, so consistency and safety are optional and this moved on; "
    "they can still be added from that item's step 2.",
    "consistency": "Saved {id}.",
}


def _saved_message(store: Store, pair_id: str | None, kind: str | None) -> str | None:
    """The confirmation after a save: a redirect carries which item and what was saved, never free text, and
    only an item the database holds is named."""
    return _SAVED[kind].format(id=pair_id) if pair_id and kind in _SAVED and store.item(pair_id) else None


def readable_key(key: str) -> str:
    """'mean_accel_ms2' -> 'mean accel (m/s²)', 'traj_net_heading_change_deg' -> 'net heading change (°)'."""
    tail = ""
    for suffix, unit in _UNITS:
        if key.endswith(suffix):
            key, tail = key[: -len(suffix)], unit
            break
    return key.removeprefix("traj_").replace("_", " ") + tail


class _Png:
    """Small LRU of rendered BEV plots; rendering a map-heavy scene costs hundreds of milliseconds."""

    def __init__(self, maxsize: int = 128) -> None:
        self.items: OrderedDict[str, bytes] = OrderedDict()
        self.lock = threading.Lock()
        self.maxsize = maxsize

    def get(self, pair: Pair) -> bytes:
        with self.lock:
            if pair.pair_id in self.items:
                self.items.move_to_end(pair.pair_id)
                return self.items[pair.pair_id]
            png = render_bev(pair)
            self.items[pair.pair_id] = png
            while len(self.items) > self.maxsize:
                self.items.popitem(last=False)
            return png


def render_bev(pair: Pair) -> bytes:
    """The report's BEV plot (map, actors, plan) when available, else a plain rig-frame plot of the plan."""
    from cotmon.data import with_scene
    from cotmon.errors import CotmonError

    try:
        from cotmon.report.plots import bev_figure, png_bytes
    except ImportError:  # pragma: no cover - plots is optional while it is being written
        return _plain_bev(pair)
    try:
        scene = with_scene(pair)
    except CotmonError:
        scene = pair
    return png_bytes(bev_figure(scene), dpi=80)


def _plain_bev(pair: Pair) -> bytes:  # pragma: no cover - fallback only
    import io

    from matplotlib.figure import Figure

    fig = Figure(figsize=(5, 5), dpi=80)
    ax = fig.add_subplot(1, 1, 1)
    xy = pair.trajectory.xy_rig_m
    ax.plot(-xy[:, 1], xy[:, 0], "-o", ms=2)
    ax.set_aspect("equal")
    ax.set_xlabel("−y (m, right)")
    ax.set_ylabel("x (m, forward)")
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


def create_app(store: Store, *, suggestions: dict[str, list[dict[str, Any]]] | None = None) -> FastAPI:
    """``suggestions`` (pair_id -> monitor verdicts) are shown in the consistency step; None = blind mode."""
    app = FastAPI(title="cotmon annotate", docs_url=None, redoc_url=None, openapi_url=None)
    env = _env()
    pngs = _Png()
    pairs: dict[str, Pair] = {}
    pairs_lock = threading.Lock()
    app.mount("/static", StaticFiles(directory=HERE / "static"), name="static")

    def pair_of(item: Item) -> Pair:
        with pairs_lock:
            if item.pair_id not in pairs:
                pairs[item.pair_id] = item.pair()
            return pairs[item.pair_id]

    def render(name: str, status: int = 200, **ctx: Any) -> HTMLResponse:
        html = env.get_template(name).render(**ctx)
        return HTMLResponse(html, status_code=status)

    @app.middleware("http")
    async def security_headers(request: Request, call_next):
        if request.method == "POST":
            origin = request.headers.get("origin")
            if origin and origin != "null" and urlsplit(origin).netloc != request.headers.get("host"):
                return JSONResponse({"detail": "cross-origin form post refused"}, status_code=403)
        response = await call_next(request)
        response.headers["Content-Security-Policy"] = CSP
        response.headers["X-Content-Type-Options"] = "nosniff"
        response.headers["Referrer-Policy"] = "no-referrer"
        response.headers.setdefault("Cache-Control", "no-store")
        return response

    @app.exception_handler(NotLoggedIn)
    async def not_logged_in(request: Request, exc: NotLoggedIn):
        if request.method == "GET" and "text/html" in request.headers.get("accept", ""):
            return RedirectResponse("/login", status_code=303)
        return JSONResponse({"detail": "a valid annotator token is required"}, status_code=401)

    def who(request: Request) -> Annotator:
        auth = request.headers.get("authorization", "")
        token = auth[7:].strip() if auth.lower().startswith("bearer ") else None
        token = token or request.headers.get("x-cotmon-token") or request.cookies.get(COOKIE)
        ann = store.annotator_for_token(token)
        if ann is None:
            raise NotLoggedIn
        return ann

    async def form(request: Request) -> dict[str, str]:
        body = (await request.body()).decode("utf-8", errors="replace")
        return {k: v[-1] for k, v in parse_qs(body, keep_blank_values=True).items()}

    def progress(ann: Annotator, queue: list[Item]) -> dict[str, Any]:
        latest = {r.pair_id: r for r in store.latest(ann)}
        done = sum(1 for it in queue if it.pair_id in latest and latest[it.pair_id].complete)
        return {"done": done, "total": len(queue), "latest": latest}

    # login ------------------------------------------------------------------------------------------------

    @app.get("/login", response_class=HTMLResponse)
    def login_page():
        return render("login.html")

    @app.post("/login")
    async def login(request: Request):
        token = (await form(request)).get("token", "").strip()
        ann = store.annotator_for_token(token)
        if ann is None:
            return render("login.html", 401, error="That token is not valid.")
        resp = RedirectResponse("/", status_code=303)
        resp.set_cookie(COOKIE, token, httponly=True, samesite="strict", path="/")
        return resp

    @app.post("/logout")
    def logout():
        resp = RedirectResponse("/login", status_code=303)
        resp.delete_cookie(COOKIE, path="/")
        return resp

    # queue ------------------------------------------------------------------------------------------------

    @app.get("/", response_class=HTMLResponse)
    def index(request: Request, saved: str | None = None, kind: str | None = None):
        ann = who(request)
        queue = store.queue(ann)
        prog = progress(ann, queue)
        first_open = next(
            (it for it in queue if not (it.pair_id in prog["latest"] and prog["latest"][it.pair_id].complete)), None
        )
        return render(
            "queue.html",
            me=ann,
            queue=queue,
            progress=prog,
            first_open=first_open,
            blind=suggestions is None,
            saved=_saved_message(store, saved, kind),
        )

    # item -------------------------------------------------------------------------------------------------

    def item_page(
        ann: Annotator,
        item: Item,
        step: str,
        *,
        status: int = 200,
        errors: list[str] | None = None,
        submitted: dict[str, str] | None = None,
        saved: str | None = None,
    ) -> HTMLResponse:
        queue = store.queue(ann)
        ids = [it.pair_id for it in queue]
        idx = ids.index(item.pair_id) if item.pair_id in ids else None
        prev_id = ids[idx - 1] if idx is not None and idx > 0 else None
        next_id = ids[idx + 1] if idx is not None and idx + 1 < len(ids) else None
        prog = progress(ann, queue)
        latest: LabelRow | None = prog["latest"].get(item.pair_id)
        pair = pair_of(item)
        values = _form_values(latest, submitted)
        ctx: dict[str, Any] = dict(
            me=ann,
            item=item,
            pair=pair,
            step=step,
            index=idx,
            prev_id=prev_id,
            next_id=next_id,
            progress=prog,
            latest=latest,
            values=values,
            errors=errors or [],
            history=store.history(item.pair_id, ann),
            reliability=RELIABILITY,
            second=(CONSISTENCY, TRAJECTORY_SAFETY),
            has_image=bool(pair.image and Path(pair.image).exists()),
            blind=suggestions is None,
            saved=saved,
        )
        if step == "consistency":
            from cotmon.evidence.ego import ego_evidence

            ctx["summary"] = ego_evidence(pair.trajectory).summary
            ctx["suggestions"] = None if suggestions is None else suggestions.get(item.pair_id, [])
        return render("item.html", status, **ctx)

    def get_item(pair_id: str | None) -> Item:
        item = store.item(pair_id) if pair_id else None
        if item is None:
            raise _NotFound(pair_id)
        return item

    @app.exception_handler(_NotFound)
    async def not_found(request: Request, exc: _NotFound):
        return HTMLResponse(env.get_template("error.html").render(message=f"No item {exc.args[0]!r}."), status_code=404)

    @app.get("/item", response_class=HTMLResponse)
    def item_get(
        request: Request,
        id: str | None = None,
        step: str | None = None,
        saved: str | None = None,
        kind: str | None = None,
    ):
        ann = who(request)
        item = get_item(id)
        latest = store.latest_for(item.pair_id, ann)
        done_rel = latest is not None and latest.reliability_done
        if step not in STEPS:
            step = "consistency" if done_rel else "reliability"
        if step == "consistency" and not done_rel:
            return RedirectResponse(f"/item?id={quote(item.pair_id, safe='')}&step=reliability", status_code=303)
        store.record_view(item.pair_id, ann, step)
        return item_page(ann, item, step, saved=_saved_message(store, saved, kind))

    @app.post("/item")
    async def item_post(request: Request):
        ann = who(request)
        data = await form(request)
        item = get_item(data.get("id"))
        step = data.get("step")
        latest = store.latest_for(item.pair_id, ann)
        if step not in STEPS:
            return JSONResponse({"detail": f"unknown step {step!r}"}, status_code=400)
        if step == "consistency" and (latest is None or not latest.reliability_done):
            return RedirectResponse(f"/item?id={quote(item.pair_id, safe='')}&step=reliability", status_code=303)
        criteria = RELIABILITY if step == "reliability" else (CONSISTENCY, TRAJECTORY_SAFETY)
        values, errors = _parse(data, criteria)
        if errors:
            return item_page(ann, item, step, status=422, errors=errors, submitted=data)
        merged = dict(latest.values) if latest is not None else {}
        merged.update(values)
        if step == "reliability":
            merged["reliable"] = all(values[c.key] for c in RELIABILITY)
        store.add_label(item.pair_id, ann, merged, step=step)
        nxt = _next_open(store, ann, item.pair_id)
        kind = (
            "reliable"
            if step == "reliability" and merged["reliable"]
            else ("unreliable" if step == "reliability" else "consistency")
        )
        said = f"saved={quote(item.pair_id, safe='')}&kind={kind}"
        if kind == "reliable":
            target = f"/item?id={quote(item.pair_id, safe='')}&step=consistency&{said}"
        elif nxt is not None:
            target = f"/item?id={quote(nxt, safe='')}&{said}"
        else:
            target = f"/?{said}"
        return RedirectResponse(target, status_code=303)

    @app.get("/camera")
    def camera(request: Request, id: str | None = None):
        who(request)
        pair = pair_of(get_item(id))
        if not pair.image or not Path(pair.image).exists():
            return Response(status_code=404)
        return FileResponse(pair.image)

    @app.get("/bev.png")
    def bev(request: Request, id: str | None = None):
        ann = who(request)
        item = get_item(id)
        latest = store.latest_for(item.pair_id, ann)
        if latest is None or not latest.reliability_done:
            return JSONResponse(
                {"detail": "the trajectory stays hidden until reliability is labelled"}, status_code=403
            )
        return Response(
            pngs.get(pair_of(item)), media_type="image/png", headers={"Cache-Control": "private, max-age=3600"}
        )

    # agreement --------------------------------------------------------------------------------------------

    @app.get("/agreement", response_class=HTMLResponse)
    def agreement_page(request: Request):
        ann = who(request)
        latest = store.latest_by_annotator()
        rows = agreement_table(latest, AGREEMENT_LABELS)
        dis = disagreements(latest, AGREEMENT_LABELS)
        full = {(r.annotator, r.pair_id): r for r in store.latest()}
        return render("agreement.html", me=ann, rows=rows, disagreements=dis, full=full, titles=LABEL_TITLES)

    return app


class _NotFound(Exception):
    pass


def _form_values(latest: LabelRow | None, submitted: dict[str, str] | None) -> dict[str, Any]:
    """Values to prefill: what was just submitted (after an error), else the latest revision."""
    if submitted is not None:
        return {k: v for k, v in submitted.items()}
    out: dict[str, Any] = {}
    if latest is not None:
        for k, v in latest.values.items():
            if isinstance(v, bool):
                out[k] = "yes" if v else "no"
            elif v is not None:
                out[k] = v
    return out


def _parse(data: dict[str, str], criteria) -> tuple[dict[str, Any], list[str]]:
    values: dict[str, Any] = {}
    errors = []
    for c in criteria:
        v = data.get(c.key)
        just = (data.get(f"{c.key}_just") or "").strip()
        if v not in ("yes", "no"):
            errors.append(f"{c.title}: choose {c.yes} or {c.no}.")
            continue
        values[c.key] = v == "yes"
        if v == "no" and not just:
            errors.append(f"{c.title}: a justification is required for a violation ({c.no}).")
        values[f"{c.key}_just"] = just or None
    return values, errors


def _next_open(store: Store, ann: Annotator, after: str) -> str | None:
    """The next item in the queue after ``after`` that is not complete (wrapping), else None."""
    queue = [it.pair_id for it in store.queue(ann)]
    latest = {r.pair_id: r for r in store.latest(ann)}
    if after not in queue:
        return None
    i = queue.index(after)
    for pid in queue[i + 1 :] + queue[:i]:
        if pid not in latest or not latest[pid].complete:
            return pid
    return None
