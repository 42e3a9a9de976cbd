"""A small client for ``cotmon serve`` (httpx): check, select, scenes; answers are the library's own models.

    from cotmon.client import Client
    with Client("http://127.0.0.1:8000") as svc:
        scene = svc.upload_scene(map_data)                    # once per rollout
        verdict = svc.check(cot=cot, trajectory=traj, scene_id=scene.scene_id)   # every cycle

A 4xx/5xx answer raises ``ServiceError`` with the status and the service's one-line ``detail``.
"""

from __future__ import annotations

import socket
from collections.abc import Sequence
from typing import Any

import httpx
import orjson

from cotmon.errors import CotmonError
from cotmon.schema import Actor, MapData, Pair, Trajectory, Verdict
from cotmon.serve.models import Health, MonitorList, SceneInfo, Selection

__all__ = ["Client", "ServiceError", "pair_payload"]


class ServiceError(CotmonError):
    """The service answered with an error status (or could not be reached: ``status`` is None)."""

    def __init__(self, status: int | None, detail: str) -> None:
        self.status = status
        self.detail = detail
        super().__init__(f"HTTP {status}: {detail}" if status is not None else detail)


def pair_payload(
    pair: Pair | None = None, *, cot: str | None = None, trajectory: Trajectory | None = None, **extra: Any
) -> dict[str, Any]:
    """The JSON body for a check: a Pair as in cotmon's JSONL (or just CoT + trajectory) plus routing fields."""
    if pair is not None:
        body = pair.model_dump(mode="json", exclude_none=True)
    else:
        if cot is None or trajectory is None:
            raise ValueError("give a pair, or cot and trajectory")
        body = {"cot": cot, "trajectory": trajectory.model_dump(mode="json", exclude_none=True)}
    body.update({k: v for k, v in extra.items() if v is not None})
    return body


class Client:
    """Talks to one service. ``transport`` takes an httpx transport (e.g. ``httpx.ASGITransport``) for tests."""

    def __init__(
        self,
        url: str = "http://127.0.0.1:8000",
        *,
        token: str | None = None,
        timeout_s: float = 5.0,
        transport: httpx.BaseTransport | None = None,
        max_connections: int = 8,
    ) -> None:
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        limits = httpx.Limits(max_connections=max_connections, max_keepalive_connections=max_connections)
        if transport is None:
            # httpx writes headers and body separately; with Nagle on, the body waits for the server's
            # delayed ACK and every request takes ~40 ms on loopback
            transport = httpx.HTTPTransport(limits=limits, socket_options=[(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)])
        self._http = httpx.Client(base_url=url.rstrip("/"), headers=headers, timeout=timeout_s, transport=transport)

    @property
    def base_url(self) -> str:
        return str(self._http.base_url).rstrip("/")

    def post_json(self, path: str, body: dict[str, Any] | bytes, params: dict[str, Any] | None = None) -> Any:
        """POST a JSON body (a dict, or bytes already encoded) and return the decoded answer."""
        content = body if isinstance(body, bytes) else orjson.dumps(body, option=orjson.OPT_SERIALIZE_NUMPY)
        return self._answer(
            self._send("POST", path, content=content, params=params, headers={"Content-Type": "application/json"})
        )

    def check(
        self,
        pair: Pair | None = None,
        *,
        cot: str | None = None,
        trajectory: Trajectory | None = None,
        monitor: str | None = None,
        scene_id: str | None = None,
    ) -> Verdict:
        body = pair_payload(pair, cot=cot, trajectory=trajectory, monitor=monitor, scene_id=scene_id)
        return Verdict.model_validate(self.post_json("/v1/check", body))

    def select(
        self,
        candidates: Sequence[Pair | tuple[str, Trajectory]],
        *,
        monitor: str | None = None,
        scene_id: str | None = None,
    ) -> Selection:
        items = [
            pair_payload(c) if isinstance(c, Pair) else pair_payload(cot=c[0], trajectory=c[1]) for c in candidates
        ]
        body = {"candidates": items, "monitor": monitor, "scene_id": scene_id}
        return Selection.model_validate(self.post_json("/v1/select", {k: v for k, v in body.items() if v is not None}))

    def upload_scene(self, map_data: MapData, actors: Sequence[Actor] | None = None) -> SceneInfo:
        body: dict[str, Any] = {"map": map_data.model_dump(mode="json", exclude_none=True)}
        if actors is not None:
            body["actors"] = [a.model_dump(mode="json") for a in actors]
        return SceneInfo.model_validate(self.post_json("/v1/scenes", body))

    def delete_scene(self, scene_id: str) -> None:
        self._answer(self._send("DELETE", f"/v1/scenes/{scene_id}"))

    def monitors(self) -> MonitorList:
        return MonitorList.model_validate(self._answer(self._send("GET", "/v1/monitors")))

    def health(self) -> Health:
        return Health.model_validate(self._answer(self._send("GET", "/healthz")))

    def metrics(self) -> str:
        resp = self._send("GET", "/metrics")
        self._answer(resp, decode=False)
        return resp.text

    def _send(self, method: str, path: str, **kw: Any) -> httpx.Response:
        try:
            return self._http.request(method, path, **kw)
        except httpx.HTTPError as exc:
            raise ServiceError(None, f"cannot reach {self._http.base_url}: {type(exc).__name__}: {exc}") from None

    @staticmethod
    def _answer(resp: httpx.Response, *, decode: bool = True) -> Any:
        if resp.status_code >= 400:
            try:
                detail = str(resp.json().get("detail", resp.text))
            except (ValueError, AttributeError):
                detail = resp.text[:200] or resp.reason_phrase
            raise ServiceError(resp.status_code, detail)
        if not decode or resp.status_code == 204:
            return None
        return resp.json()

    def close(self) -> None:
        self._http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
