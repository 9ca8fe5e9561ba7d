"""A request body slower than RAILDYN_MIN_BODY_RATE is dropped (issue 28): against a real
``raildyn serve`` (uvicorn), a raw socket that trickles or stalls its body is answered 408
and disconnected within the head start, while /health stays fast; a body that keeps up, even
in pauses shorter than the head start, is served as usual."""

from __future__ import annotations

import json
import socket
import threading
import time

import httpx
import pytest

from app.settings import BODY_GRACE_SECONDS
from tests.service.harness import Server

pytestmark = pytest.mark.timeout(120)

BODY = json.dumps({"preset": "mit-conventional-new"}).encode()
PATIENCE = 2.0
"""Seconds beyond the head start allowed for the 408 to come back on a shared machine."""


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    directory = tmp_path_factory.mktemp("slow-body")
    server = Server(f"sqlite:///{directory / 'raildyn.db'}", directory / "serve.log",
                    env={"RAILDYN_MIN_BODY_RATE": "1000"})
    yield server
    server.stop()


def _open(server: Server, length: int) -> socket.socket:
    """A connection that has sent the head of ``POST /analyses/stability`` and no body."""
    sock = socket.create_connection(("127.0.0.1", server.port), timeout=30)
    sock.sendall(b"POST /analyses/stability HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                 b"Content-Type: application/json\r\n"
                 + f"Content-Length: {length}\r\n\r\n".encode())
    return sock


def _read_until_closed(sock: socket.socket) -> bytes:
    """Everything the server sends until it closes the connection."""
    data = b""
    while chunk := sock.recv(65536):
        data += chunk
    return data


def _trickle(sock: socket.socket, body: bytes, interval: float, stop: threading.Event) -> None:
    for byte in body:
        if stop.wait(interval):
            return
        try:
            sock.sendall(bytes([byte]))
        except OSError:  # the server has closed the connection: that is the point
            return


def _health_latencies(server: Server, stop: threading.Event, out: list[float]) -> None:
    with httpx.Client(base_url=server.url, timeout=30) as client:
        while not stop.is_set():
            started = time.monotonic()
            assert client.get("/health").status_code == 200
            out.append(time.monotonic() - started)
            stop.wait(0.1)


@pytest.mark.parametrize("interval", [0.25, None], ids=["trickled", "stalled"])
def test_a_slow_body_is_answered_408_and_disconnected_in_time(server, interval):
    stop, latencies = threading.Event(), []
    sock = _open(server, len(BODY))
    started = time.monotonic()
    threads = [threading.Thread(target=_health_latencies, args=(server, stop, latencies))]
    if interval is not None:  # 4 bytes/s against a minimum of 1000 bytes/s
        threads.append(threading.Thread(target=_trickle, args=(sock, BODY, interval, stop)))
    for thread in threads:
        thread.start()
    try:
        answer = _read_until_closed(sock)
        elapsed = time.monotonic() - started
    finally:
        stop.set()
        for thread in threads:
            thread.join()
        sock.close()
    head, _, body = answer.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 408 "), answer
    assert b"application/problem+json" in head.lower()
    assert json.loads(body)["title"] == "Request body too slow"
    assert BODY_GRACE_SECONDS - 0.5 < elapsed < BODY_GRACE_SECONDS + PATIENCE
    assert latencies and max(latencies) < 1.0, latencies


def test_a_body_that_keeps_up_is_served(server):
    sock = _open(server, len(BODY))
    try:
        half = len(BODY) // 2
        sock.sendall(BODY[:half])
        time.sleep(BODY_GRACE_SECONDS / 2)  # a pause within the head start
        sock.sendall(BODY[half:])
        head = sock.recv(65536)
    finally:
        sock.close()
    assert head.startswith(b"HTTP/1.1 202 "), head
    assert server.client.post("/analyses/stability", content=BODY, headers={
        "Content-Type": "application/json"}).status_code == 202
