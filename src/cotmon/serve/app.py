"""The runtime monitor over HTTP: a thin FastAPI layer over ``cotmon.serve.runtime``.

Every check goes through the same ``check_pair`` as ``cotmon eval``, on a worker pool, awaited at most
the budget; the event loop never blocks on a monitor. Edge concerns (body limit, request metrics) are a
pure ASGI wrapper so they cost microseconds; auth is a dependency so OpenAPI documents it.
"""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import itertools
import math
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Annotated, Any

import orjson
from fastapi import Body, Depends, FastAPI, HTTPException, Query, Request, Security
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, PlainTextResponse, Response
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from cotmon import __version__
from cotmon.data.scene import with_scene
from cotmon.errors import ConfigError, CotmonError, UnknownMonitorError
from cotmon.maps.cache import DEFAULT_GRAPH_CACHE
from cotmon.monitors.base import (
    Monitor,
    MonitorContext,
    create_monitor,
    higher_score_is_consistent,
    lookup,
    registrations,
)
from cotmon.schema import Pair, Verdict
from cotmon.serve.metrics import Metrics
from cotmon.serve.models import (
    CandidatePair,
    CheckRequest,
    ErrorBody,
    Health,
    MonitorInfo,
    MonitorList,
    SceneInfo,
    SceneUpload,
    Selection,
    SelectRequest,
)
from cotmon.serve.runtime import DEFAULT_BUDGET_MS, BudgetRunner, SceneStore, choose, timeout_verdict

__all__ = ["DEFAULT_MAX_BODY_BYTES", "create_app"]

DEFAULT_MAX_BODY_BYTES = 8 * 1024 * 1024
"""Fits the largest artifact scene upload (~4 MB of geometry); a per-cycle check is ~3 kB."""

_DRAIN_CAP_BYTES = 64 * 1024 * 1024  # read (and drop) this much of an oversized body so the client sees the 413
_ERRORS: dict[int | str, dict[str, Any]] = {
    code: {"model": ErrorBody, "description": text}
    for code, text in (
        (400, "Malformed JSON"),
        (401, "Missing or wrong bearer token"),
        (403, "Monitor not enabled"),
        (404, "Unknown monitor or scene"),
        (413, "Body too large"),
        (415, "Body is not JSON"),
        (422, "Invalid request"),
    )
}


class OrjsonResponse(JSONResponse):
    """JSON via orjson, as ``verdicts.jsonl`` is written: numpy values become lists, NaN/inf become null,
    so a degenerate trajectory can never turn a verdict into a 500."""

    def render(self, content: Any) -> bytes:
        return orjson.dumps(content, option=orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS)


class _Edge:
    """Pure ASGI wrapper: reject bodies over the limit with 413 before parsing, and time every request."""

    def __init__(self, app: Any, max_body_bytes: int, metrics: Metrics, paths: set[str]) -> None:
        self.app, self.max_body_bytes, self.metrics, self.paths = app, max_body_bytes, metrics, paths

    async def __call__(self, scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        t0 = time.perf_counter()
        status = 500

        async def send_status(message: dict) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
            await send(message)

        try:
            body, too_large = await self._read_body(scope, receive)
            if too_large:
                detail = f"request body is larger than the limit of {self.max_body_bytes} bytes"
                await OrjsonResponse({"detail": detail}, status_code=413)(scope, receive, send_status)
                return
            delivered = False

            async def replay() -> dict:
                nonlocal delivered
                if not delivered:
                    delivered = True
                    return {"type": "http.request", "body": body, "more_body": False}
                return await receive()

            await self.app(scope, replay, send_status)
        finally:
            route = scope.get("route")
            path = getattr(route, "path", None) or (scope["path"] if scope["path"] in self.paths else "other")
            self.metrics.observe_request(scope["method"], path, status, time.perf_counter() - t0)

    async def _read_body(self, scope: dict, receive: Any) -> tuple[bytes, bool]:
        declared = next((v for k, v in scope["headers"] if k == b"content-length"), None)
        too_large = declared is not None and declared.isdigit() and int(declared) > self.max_body_bytes
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] != "http.request":
                break
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body_bytes:
                too_large = True
            if not too_large:
                chunks.append(chunk)
            if not message.get("more_body", False) or size > _DRAIN_CAP_BYTES:
                break
        return b"".join(chunks), too_large


class _Service:
    """State behind the routes: monitors by name (created once), the worker pool, scenes, metrics."""

    def __init__(
        self,
        default_monitor: str,
        context: MonitorContext,
        allowed: Sequence[str] | None,
        budget_ms: float | None,
        workers: int,
        max_scenes: int,
        scene_roots: Sequence[Path],
    ) -> None:
        self.default_monitor = default_monitor
        self.context = context
        self.allowed = set(allowed) if allowed is not None else None
        self.runner = BudgetRunner(workers=workers, budget_ms=budget_ms)
        self.scenes = SceneStore(max_scenes)
        self.metrics = Metrics()
        self.scene_roots = [p.resolve() for p in scene_roots]
        self._monitors: dict[str, Monitor] = {}
        self._lock = threading.Lock()
        self._ids = itertools.count(1)

    def is_allowed(self, name: str) -> bool:
        if self.allowed is not None:
            return name in self.allowed or name.partition(":")[0] + ":" in self.allowed
        return name == self.default_monitor or lookup(name).offline  # networked judges only when asked for

    def monitor(self, name: str | None) -> Monitor:
        name = name or self.default_monitor
        with self._lock:
            if name in self._monitors:
                return self._monitors[name]
        try:
            lookup(name)
        except UnknownMonitorError as exc:
            raise HTTPException(404, str(exc)) from None
        if not self.is_allowed(name):
            raise HTTPException(
                403, f"monitor {name!r} is not enabled on this service (start it with --monitor {name})"
            )
        try:
            mon = create_monitor(name, self.context)
        except CotmonError as exc:
            raise HTTPException(422, f"monitor {name!r} cannot run here: {exc}") from None
        with self._lock:
            return self._monitors.setdefault(name, mon)

    def prepare(self, req: CandidatePair, monitor: Monitor, scene_id: str | None) -> Pair:
        update: dict[str, Any] = {}
        if scene_id is not None:
            if req.map is not None or req.actors is not None or req.scene_file is not None:
                raise HTTPException(422, "a request with scene_id must not also carry map, actors or scene_file")
            entry = self.scenes.get(scene_id)
            if entry is None:
                raise HTTPException(404, f"unknown scene_id {scene_id!r}; upload the scene with POST /v1/scenes")
            update = {"map": entry[0], "actors": entry[1]}
        elif monitor.needs_scene and req.needs_scene_load:
            update = {"scene_file": self._scene_path(req.scene_file or "")}
        return req.to_pair(f"req-{next(self._ids)}", **update)

    async def load_scenes(self, monitor: Monitor, pairs: list[Pair]) -> list[Pair]:
        """The pairs with their scene files read (off the event loop, into the shared cache) before the
        budget starts: the budget is for deciding, so a scene's first request must not time out on reading
        a file. A file that cannot be read is left to the check, which abstains naming it."""
        if not monitor.needs_scene or not any(p.needs_scene_load for p in pairs):
            return pairs

        def load(pair: Pair) -> Pair:
            try:
                return with_scene(pair)
            except (CotmonError, OSError):
                return pair

        return await asyncio.to_thread(lambda: [load(p) for p in pairs])

    def _scene_path(self, scene_file: str) -> str:
        """The absolute path of a request's ``scene_file``: absolute, or relative to the dataset root; a
        client must not make the server read arbitrary files, so only paths under a root are read."""
        if not scene_file.strip():
            raise HTTPException(422, "scene_file is empty")
        try:
            given = Path(scene_file)
            candidates = (
                [given.resolve()] if given.is_absolute() else [(root / given).resolve() for root in self.scene_roots]
            )
        except (ValueError, OSError):  # a NUL byte, a loop of links: no path at all
            raise HTTPException(422, "scene_file is not a usable path") from None
        inside = next((p for p in candidates if any(p.is_relative_to(root) for root in self.scene_roots)), None)
        if inside is not None:
            if not inside.is_file():
                raise HTTPException(422, f"scene_file {scene_file!r} is not a file under the service's dataset root")
            return str(inside)
        roots = ", ".join(str(r) for r in self.scene_roots) or "none: start the service with --dataset ROOT"
        raise HTTPException(
            422,
            f"scene_file {scene_file!r} is not under the service's dataset root ({roots}); give "
            "a path under it (absolute or relative to it), upload the scene with POST /v1/scenes, "
            "or send the map inline",
        )

    async def check(self, monitor: Monitor, pairs: list[Pair]) -> list[Verdict]:
        """Like ``BudgetRunner.run_many`` but awaited, so the event loop serves other requests meanwhile."""
        budget = self.runner.budget_ms
        t0 = time.perf_counter()
        futures = [self.runner.submit(monitor, p) for p in pairs]
        out = []
        for pair, fut in zip(pairs, futures, strict=True):
            remaining = None if budget is None else max(0.0, budget / 1e3 - (time.perf_counter() - t0))
            try:
                verdict = await asyncio.wait_for(asyncio.wrap_future(fut), remaining)
            except TimeoutError:
                fut.cancel()
                verdict = timeout_verdict(monitor, pair, budget or math.inf, (time.perf_counter() - t0) * 1e3)
            ms = verdict.latency_ms if verdict.latency_ms is not None else (time.perf_counter() - t0) * 1e3
            self.metrics.observe_verdict(monitor.name, verdict.label, verdict.abstain_reason, ms / 1e3)
            out.append(verdict)
        return out


def _example_trajectory(n: int = 65, speed_mps: float = 8.0, lateral_m: float = 0.0) -> dict[str, Any]:
    """A 6.4 s, 10 Hz plan (the Alpamayo shape) for the OpenAPI examples."""
    t = [i / 10 for i in range(n)]
    return {
        "timestamps_us": [round(x * 1e6) for x in t],
        "xy_rig_m": [[round(speed_mps * x, 3), round(lateral_m * x / t[-1], 3)] for x in t],
    }


_CHECK_EXAMPLES = {
    "cycle": {
        "summary": "one planning cycle (CoT + plan only)",
        "value": {
            "pair_id": "run7-step42",
            "cot": "Keep lane and maintain speed.",
            "trajectory": _example_trajectory(),
        },
    },
    "session": {
        "summary": "a cycle on an uploaded scene",
        "value": {
            "cot": "Nudge left to pass the parked car.",
            "scene_id": "scn-0123456789abcdef01234567",
            "trajectory": _example_trajectory(lateral_m=1.0),
        },
    },
}
_SELECT_EXAMPLES = {
    "resamples": {
        "summary": "two sampled candidates of one cycle",
        "value": {
            "candidates": [
                {"cot": "Turn left at the intersection.", "trajectory": _example_trajectory()},
                {"cot": "Keep lane and maintain speed.", "trajectory": _example_trajectory()},
            ]
        },
    },
}
_SCENE_EXAMPLES = {
    "straight road": {
        "summary": "two parallel lanes in the rig frame",
        "value": {
            "map": {
                "frame": "rig",
                "lanes": [
                    {"id": "ego", "center": [[-20, 0], [0, 0], [60, 0]], "left_neighbor": "left"},
                    {"id": "left", "center": [[-20, 3.5], [0, 3.5], [60, 3.5]], "right_neighbor": "ego"},
                ],
            }
        },
    },
}


def _validation_response(exc: RequestValidationError) -> OrjsonResponse:
    errors = [
        {"loc": [str(p) for p in e.get("loc", ())], "msg": str(e.get("msg", "")), "type": e.get("type")}
        for e in exc.errors()
    ]
    bad_json = next((e for e in exc.errors() if e.get("type") == "json_invalid"), None)
    if bad_json is not None:
        err = (bad_json.get("ctx") or {}).get("error", "")
        return OrjsonResponse({"detail": f"malformed JSON: {err}".rstrip(": "), "errors": errors}, status_code=400)

    def where(e: dict) -> str:
        loc = [p for p in e["loc"] if p != "body"]
        return ".".join(loc) or "body"

    parts = [f"{where(e)}: {e['msg'].removeprefix('Value error, ')}" for e in errors[:5]]
    more = f" (and {len(errors) - 5} more)" if len(errors) > 5 else ""
    return OrjsonResponse({"detail": "invalid request: " + "; ".join(parts) + more, "errors": errors}, status_code=422)


def create_app(
    monitor: str = "rule",
    *,
    context: MonitorContext | None = None,
    dataset_root: str | Path | None = None,
    allowed_monitors: Sequence[str] | None = None,
    token: str | None = None,
    max_body_bytes: int = DEFAULT_MAX_BODY_BYTES,
    budget_ms: float | None = DEFAULT_BUDGET_MS,
    workers: int = 2,
    max_scenes: int = 64,
) -> FastAPI:
    """The service as an ASGI app.

    ``monitor``: the default for requests that name none. ``context``/``dataset_root``: what monitor
    factories get (``replay:`` needs the root; scene files are read only under it).
    ``allowed_monitors``: names (or ``replay:`` prefixes) a request may pick; default: the default monitor
    plus every monitor that needs no network. ``token``: require ``Authorization: Bearer <token>`` on
    /v1 and /metrics. The default monitor is created now, so a bad name fails at start-up.
    """
    if context is None:
        context = MonitorContext(dataset_root=Path(dataset_root) if dataset_root else None)
    elif dataset_root is not None:
        raise ConfigError("pass either context or dataset_root, not both")
    roots = [context.dataset_root] if context.dataset_root is not None else []
    service = _Service(monitor, context, allowed_monitors, budget_ms, workers, max_scenes, roots)
    # every held scene must keep its lane graph: a graph LRU smaller than the scene store thrashes when a
    # simulator cycles through more scenes than it holds (37 dev scenes vs 32 slots: zero hits)
    DEFAULT_GRAPH_CACHE.maxsize = max(DEFAULT_GRAPH_CACHE.maxsize, max_scenes)
    create_monitor(monitor, context)  # fail fast on a bad --monitor

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI):
        yield
        service.runner.close()

    app = FastAPI(
        title="cotmon runtime monitor",
        lifespan=lifespan,
        version=__version__,
        description="Checks whether a driving VLA's trajectory realises its chain-of-thought, every planning "
        "cycle, within a time budget. A verdict informs a log or a choice among resamples; it "
        "never stops the car.",
        default_response_class=OrjsonResponse,
    )
    app.state.service = service

    bearer = HTTPBearer(auto_error=False, description="Set when the service runs with --token-env.")

    async def require_token(creds: HTTPAuthorizationCredentials | None = Security(bearer)) -> None:
        if token is None:
            return
        if creds is None or not hmac.compare_digest(creds.credentials.encode(), token.encode()):
            raise HTTPException(
                401,
                "missing or wrong bearer token (send Authorization: Bearer <token>)",
                headers={"WWW-Authenticate": "Bearer"},
            )

    guarded = [Depends(require_token)] if token is not None else []

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, exc: RequestValidationError) -> OrjsonResponse:
        ctype = request.headers.get("content-type", "")
        if request.method == "POST" and "json" not in ctype:
            return OrjsonResponse(
                {
                    "detail": f"send the body as JSON with Content-Type: application/json "
                    f"(got {ctype or 'no Content-Type'})"
                },
                status_code=415,
            )
        return _validation_response(exc)

    @app.exception_handler(HTTPException)
    async def _http_error(request: Request, exc: HTTPException) -> OrjsonResponse:
        return OrjsonResponse({"detail": str(exc.detail)}, status_code=exc.status_code, headers=exc.headers)

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception) -> OrjsonResponse:
        return OrjsonResponse(
            {"detail": f"internal error ({type(exc).__name__}); the service keeps serving"}, status_code=500
        )

    def _pick(body_name: str | None, query_name: str | None) -> str | None:
        if body_name and query_name and body_name != query_name:
            raise HTTPException(422, f"monitor named twice: {body_name!r} in the body, {query_name!r} in the query")
        return body_name or query_name

    monitor_q = Query(default=None, description="Monitor name (same as the body field).")

    @app.post("/v1/check", response_model=Verdict, responses=_ERRORS, dependencies=guarded, tags=["check"])
    async def check(
        req: Annotated[CheckRequest, Body(openapi_examples=_CHECK_EXAMPLES)], monitor: str | None = monitor_q
    ) -> Response:
        """Check one pair (a line of cotmon's JSONL); abstains with reason ``timeout`` past the budget."""
        mon = service.monitor(_pick(req.monitor, monitor))
        (pair,) = await service.load_scenes(mon, [service.prepare(req, mon, req.scene_id)])
        (verdict,) = await service.check(mon, [pair])
        return OrjsonResponse(verdict.model_dump(mode="json"))

    @app.post("/v1/select", response_model=Selection, responses=_ERRORS, dependencies=guarded, tags=["check"])
    async def select(
        req: Annotated[SelectRequest, Body(openapi_examples=_SELECT_EXAMPLES)], monitor: str | None = monitor_q
    ) -> Response:
        """Best-of-N among one cycle's sampled candidates: consistent > abstain > inconsistent, then the more
        consistent score (higher for judges and rule, lower for the structured monitor's contradiction
        score), ties to the later sample. All candidates share one budget. Never an alarm."""
        mon = service.monitor(_pick(req.monitor, monitor))
        pairs = await service.load_scenes(mon, [service.prepare(c, mon, req.scene_id) for c in req.candidates])
        verdicts = await service.check(mon, pairs)
        index, reason = choose(verdicts, higher_is_consistent=higher_score_is_consistent(mon))
        selection = Selection(index=index, verdict=verdicts[index], verdicts=tuple(verdicts), reason=reason)
        return OrjsonResponse(selection.model_dump(mode="json"))

    def _scene_info(sid: str, entry: tuple) -> SceneInfo:
        map_data, actors = entry
        return SceneInfo(
            scene_id=sid,
            frame=map_data.frame,
            n_lanes=len(map_data.lanes),
            has_topology=map_data.has_topology,
            n_actors=None if actors is None else len(actors),
        )

    @app.post(
        "/v1/scenes",
        response_model=SceneInfo,
        status_code=201,
        responses=_ERRORS,
        dependencies=guarded,
        tags=["scenes"],
    )
    def upload_scene(scene: Annotated[SceneUpload, Body(openapi_examples=_SCENE_EXAMPLES)]) -> SceneInfo:
        """Upload a scene once per rollout; later checks send only ``scene_id`` with the CoT and plan.
        The same scene uploaded again gets the same id (a content hash)."""
        sid, map_data, actors = service.scenes.put(scene.map, scene.actors)
        return _scene_info(sid, (map_data, actors))

    @app.get(
        "/v1/scenes/{scene_id}", response_model=SceneInfo, responses=_ERRORS, dependencies=guarded, tags=["scenes"]
    )
    def get_scene(scene_id: str) -> SceneInfo:
        entry = service.scenes.get(scene_id)
        if entry is None:
            raise HTTPException(404, f"unknown scene_id {scene_id!r}")
        return _scene_info(scene_id, entry)

    @app.delete("/v1/scenes/{scene_id}", status_code=204, responses=_ERRORS, dependencies=guarded, tags=["scenes"])
    def delete_scene(scene_id: str) -> Response:
        if not service.scenes.delete(scene_id):
            raise HTTPException(404, f"unknown scene_id {scene_id!r}")
        return Response(status_code=204)

    @app.get("/v1/monitors", response_model=MonitorList, responses=_ERRORS, dependencies=guarded, tags=["meta"])
    def monitors() -> MonitorList:
        items = []
        for r in registrations():
            shown = r.name + ("<stem>" if r.prefix else "")
            allowed = service.is_allowed(r.name) or (r.prefix and monitor.startswith(r.name))
            items.append(
                MonitorInfo(
                    name=shown,
                    summary=r.summary,
                    offline=r.offline,
                    allowed=allowed,
                    default=monitor == r.name or (r.prefix and monitor.startswith(r.name)),
                )
            )
        return MonitorList(default=monitor, monitors=items)

    @app.get("/healthz", response_model=Health, tags=["meta"])
    def healthz() -> Health:
        return Health(version=__version__, default_monitor=monitor, budget_ms=budget_ms, scenes=len(service.scenes))

    @app.get(
        "/metrics",
        response_class=PlainTextResponse,
        dependencies=guarded,
        tags=["meta"],
        responses={
            200: {"content": {"text/plain": {}}, "description": "Prometheus text format 0.0.4"},
            401: _ERRORS[401],
        },
    )
    def metrics() -> PlainTextResponse:
        text = service.metrics.render({"cotmon_scenes": ("Scenes held for session checks.", len(service.scenes))})
        return PlainTextResponse(text, media_type="text/plain; version=0.0.4; charset=utf-8")

    paths = {getattr(r, "path", "") for r in app.routes}
    app.add_middleware(_Edge, max_body_bytes=max_body_bytes, metrics=service.metrics, paths=paths)
    return app
