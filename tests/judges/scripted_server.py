"""A real HTTP server on loopback that answers chat completions from a per-request script.

This is the stand-in for a hosted API (OpenAI, Moonshot) wherever the wire matters (tests whose names say
"canned stand-in" use an in-process one): it speaks the same format over a real socket, so the openai SDK,
timeouts, retries and connection errors are exercised for real. It counts
requests, records their bodies and headers, and tracks the peak number of requests in flight.
"""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass
class Step:
    status: int = 200
    content: str | None = '{"justification": "steady lane keep at constant speed", "score": 5}'
    body: Any = None  # raw JSON body for non-200 replies (or to override the chat completion)
    headers: dict[str, str] = field(default_factory=dict)
    delay_s: float = 0.0
    drop: bool = False  # close the connection without answering


def reply_step(score: Any = 5, justification: str = "the plan does what it says", **kw) -> Step:
    return Step(content=json.dumps({"justification": justification, "score": score}), **kw)


def chat_body(content: str, model: str = "stand-in") -> dict:
    return {
        "id": "chatcmpl-stand-in",
        "object": "chat.completion",
        "created": 0,
        "model": model,
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 321, "completion_tokens": 17, "total_tokens": 338},
    }


class ScriptedServer:
    """``script`` is consumed one step per request; when it runs out, ``default`` answers."""

    def __init__(self, script: list[Step] | None = None, default: Step | None = None, responder=None) -> None:
        self.script = list(script or [])
        self.default = default or Step()
        self.responder = responder  # optional fn(request_json) -> Step, overrides the script
        self.requests: list[dict] = []
        self.headers: list[dict[str, str]] = []
        self.in_flight = 0
        self.peak_in_flight = 0
        self._lock = threading.Lock()
        outer = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args):  # keep test output clean
                pass

            def do_POST(self):
                length = int(self.headers.get("content-length") or 0)
                raw = self.rfile.read(length)
                try:
                    req = json.loads(raw or b"{}")
                except json.JSONDecodeError:
                    req = {}
                with outer._lock:
                    outer.requests.append(req)
                    outer.headers.append({k.lower(): v for k, v in self.headers.items()})
                    outer.in_flight += 1
                    outer.peak_in_flight = max(outer.peak_in_flight, outer.in_flight)
                    if outer.responder is not None:
                        step = outer.responder(req)
                    else:
                        step = outer.script.pop(0) if outer.script else outer.default
                try:
                    if step.delay_s:
                        time.sleep(step.delay_s)
                    if step.drop:
                        self.close_connection = True
                        return
                    if step.body is not None:
                        body = step.body
                    elif step.status == 200:
                        body = chat_body(step.content or "", req.get("model", "stand-in"))
                    else:
                        body = {"error": {"message": f"scripted {step.status}", "type": "server_error"}}
                    data = json.dumps(body).encode()
                    self.send_response(step.status)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(data)))
                    for k, v in step.headers.items():
                        self.send_header(k, v)
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (timeout test)
                finally:
                    with outer._lock:
                        outer.in_flight -= 1

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.base_url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        self._thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)

    @property
    def count(self) -> int:
        with self._lock:
            return len(self.requests)

    def __enter__(self) -> ScriptedServer:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
