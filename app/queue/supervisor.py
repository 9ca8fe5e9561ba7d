"""``raildyn worker --concurrency N``: N worker processes, restarted when they die.

With a :class:`~app.queue.worker.Lifetime` that ends (a batch allocation), a worker that
exits by itself with status 0 is done and is not restarted; the supervisor returns when all
its workers are done. A worker killed or crashed is restarted as always (a restarted worker
keeps the same ``claim_until``: an epoch time, not a duration)."""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass
from multiprocessing.process import BaseProcess

from app.queue.worker import Lifetime, Task, WorkerProcess
from app.settings import Settings

log = logging.getLogger("raildyn.worker")

RESTART_DELAY_SECONDS = 1.0
"""First pause before restarting a dead worker, so a crashing job cannot spin the CPU."""
MAX_RESTART_DELAY_SECONDS = 60.0
"""The pause doubles for each worker that dies young, up to this, s (no respawn storm)."""
SUPERVISE_SECONDS = 0.2
"""How often the supervisor looks at its workers, s."""
STABLE_SECONDS = 30.0
"""A worker that lived this long died of something new: its restart pause starts over, s."""


def worker_main(settings_json: str, tasks: Mapping[str, Task], supervisor_pid: int,
                lifetime: Lifetime) -> None:
    """Entry point of one worker process (spawned: a fresh interpreter; ``tasks`` arrive
    pickled by reference, so their modules are imported here)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the supervisor stops us with SIGTERM
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    WorkerProcess(Settings.model_validate_json(settings_json), tasks,
                  parent_pid=supervisor_pid, lifetime=lifetime).run()


def start_worker(settings: Settings, tasks: Mapping[str, Task],
                 lifetime: Lifetime) -> BaseProcess:
    process = multiprocessing.get_context("spawn").Process(
        target=worker_main,
        args=(settings.model_dump_json(), dict(tasks), os.getpid(), lifetime),
        name="raildyn-worker",
    )
    process.start()
    return process


@dataclass
class Slot:
    """One of the supervisor's worker processes, restarted with a growing pause if it dies
    young (a worker that cannot start would otherwise be respawned every second, forever)."""

    settings: Settings
    tasks: Mapping[str, Task]
    lifetime: Lifetime
    process: BaseProcess
    started: float
    delay: float = RESTART_DELAY_SECONDS
    restart_at: float | None = None

    @classmethod
    def start(cls, settings: Settings, tasks: Mapping[str, Task],
              lifetime: Lifetime = Lifetime()) -> Slot:
        return cls(settings, tasks, lifetime, start_worker(settings, tasks, lifetime),
                   time.monotonic())

    @property
    def done(self) -> bool:
        """The worker ended by itself (its lifetime is over: exit status 0)."""
        ends = self.lifetime != Lifetime()
        return ends and self.restart_at is None and self.process.exitcode == 0

    def check(self, now: float) -> None:
        """Schedule the restart of a dead worker (one log line), or carry it out when due."""
        if self.restart_at is None:
            if self.process.is_alive() or self.done:
                return
            if now - self.started >= STABLE_SECONDS:
                self.delay = RESTART_DELAY_SECONDS
            self.restart_at = now + self.delay
            log.warning("worker pid %s exited with %s; restarting in %.0f s", self.process.pid,
                        self.process.exitcode, self.delay)
            self.delay = min(2 * self.delay, MAX_RESTART_DELAY_SECONDS)
        elif now >= self.restart_at:
            self.process = start_worker(self.settings, self.tasks, self.lifetime)
            self.started, self.restart_at = now, None


def supervise(settings: Settings, concurrency: int, tasks: Mapping[str, Task],
              stop: threading.Event | None = None, lifetime: Lifetime | None = None) -> None:
    """Keep ``concurrency`` workers running ``tasks`` (job kind -> task, built by the command
    that starts them) alive until SIGTERM/SIGINT (or ``stop``), then stop them; with a
    ``lifetime`` that ends, return when every worker has ended by itself.

    A worker that dies (killed, or crashed by a job) is restarted (:class:`Slot`); its job
    is reclaimed by some worker after its lease expires (see :func:`app.queue.jobs.claim`).
    """
    stop = stop or threading.Event()
    if threading.current_thread() is threading.main_thread():
        for signum in (signal.SIGTERM, signal.SIGINT):
            signal.signal(signum, lambda *_: stop.set())
    lifetime = lifetime or Lifetime()
    slots = [Slot.start(settings, tasks, lifetime) for _ in range(concurrency)]
    while not stop.wait(SUPERVISE_SECONDS):
        for slot in slots:
            if not stop.is_set():
                slot.check(time.monotonic())
        if all(slot.done for slot in slots):
            log.info("all %d workers ended by themselves", len(slots))
            return
    for slot in slots:
        slot.process.terminate()
    for slot in slots:
        slot.process.join()
