"""Synchronous computations run in a bounded pool: under forty concurrent contact reports a
real ``raildyn serve`` keeps answering /health and refuses the excess with 503 +
Retry-After instead of holding forty tables in memory (app/api/compute.py). How fast /health
answers meanwhile is a figure of ``python -m benchmarks service`` (docs/benchmarks.md), not
a unit test's: a shared machine's load moves it."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import httpx
import pytest

from tests.service.harness import Server

pytestmark = [pytest.mark.slow, pytest.mark.timeout(240)]

CONCURRENT = 40
MEMORY_LIMIT = 100e6
"""Largest growth of the server's resident memory over the burst, bytes."""
BODY = {"wheel": "s1002", "rail": "uic60", "amplitude": ["3 mm"], "back_to_back": "1362 mm"}


def resident_bytes(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return float(line.split()[1]) * 1024
    raise AssertionError("no VmRSS in /proc")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    directory = tmp_path_factory.mktemp("pool")
    server = Server(f"sqlite:///{directory / 'raildyn.db'}", directory / "serve.log",
                    workers=0)
    yield server
    server.stop()


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads /proc for memory")
def test_forty_concurrent_contact_reports_leave_health_answering(server):
    assert server.client.post("/contact", json=BODY).status_code == 200  # tables cached
    before = resident_bytes(server.popen.pid)
    statuses: list[httpx.Response] = []

    def post() -> None:
        with httpx.Client(base_url=server.url, timeout=60) as client:
            statuses.append(client.post("/contact", json=BODY))

    threads = [threading.Thread(target=post) for _ in range(CONCURRENT)]
    for thread in threads:
        thread.start()
    answered = 0
    with httpx.Client(base_url=server.url, timeout=10) as client:
        while any(t.is_alive() for t in threads):
            assert client.get("/health").status_code == 200
            answered += 1
            time.sleep(0.02)
    for thread in threads:
        thread.join()
    growth = resident_bytes(server.popen.pid) - before

    codes = sorted(r.status_code for r in statuses)
    assert set(codes) <= {200, 503} and codes.count(200) >= 2, codes
    refused = [r for r in statuses if r.status_code == 503]
    assert refused and all(r.headers["Retry-After"].isdigit() for r in refused)
    assert refused[0].headers["content-type"] == "application/problem+json"
    assert answered >= 1  # /health answered while the reports were computing
    assert growth < MEMORY_LIMIT, f"{growth / 1e6:.0f} MB"
