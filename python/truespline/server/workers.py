"""Solves in worker processes that are ended at the time limit.

A solve is Rust code that cannot be interrupted from Python, so a thread
left running past the limit keeps its CPU and memory. Each solve therefore
runs in a process of a pebble ``ProcessPool``: at the limit pebble ends
that process and starts a fresh one, so the work stops with the answer.
At most ``processes + queue`` solves are admitted at a time (the queue is
8 per process unless given); beyond that the server answers 503 with
``Retry-After`` at once, and a queued solve waits at most one more limit. The worker returns the
encoded JSON body, so a large answer is encoded outside the event loop.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import json
import multiprocessing
import os
import signal
from collections.abc import Callable
from typing import Any

import pebble


class Busy(Exception):
    """Every solve slot is taken: answer 503 with Retry-After."""


class TimeLimit(Exception):
    """The solve ran past the limit; its process was ended."""


def encode(doc: Any) -> bytes:
    """JSON bytes as Starlette's JSONResponse renders them (NaN refused)."""
    return json.dumps(doc, ensure_ascii=False, allow_nan=False, indent=None, separators=(",", ":")).encode()


def run_request(work: Callable[[Any], Any], req: Any) -> tuple[int, bytes]:
    """``work(req)`` encoded, in the worker: (200, body), or (400, error body)
    for the core's refusals (TruesplineError is a ValueError) and TypeError."""
    # pebble ends a worker with SIGTERM and a Python handler, which would run
    # only when the Rust solve returns the main thread: die at once instead.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        return 200, encode(work(req))
    except (ValueError, TypeError) as e:
        return 400, encode({"error": str(e)})


class Workers:
    """A lazily started pool of ``processes`` solver processes."""

    def __init__(self, time_limit: float, processes: int | None = None, queue: int | None = None):
        self.time_limit = time_limit
        self.processes = processes or os.cpu_count() or 1
        self.capacity = self.processes + (8 * self.processes if queue is None else queue)
        self._admitted = 0
        self._pool: pebble.ProcessPool | None = None

    def _started(self) -> pebble.ProcessPool:
        if self._pool is None:
            # forkserver: workers fork from a clean process with the package
            # imported, not from the server's threads; fast to replace.
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload(["truespline.server.app"])
            self._pool = pebble.ProcessPool(max_workers=self.processes, context=ctx)
        return self._pool

    async def run(self, work: Callable[[Any], Any], req: Any) -> tuple[int, bytes]:
        """The status and body of ``work(req)`` in a worker; :class:`Busy`
        beyond capacity, :class:`TimeLimit` past the limit."""
        if self._admitted >= self.capacity:
            raise Busy
        self._admitted += 1
        try:
            future = self._started().schedule(run_request, args=(work, req), timeout=self.time_limit)
            # The solve's own limit counts from its start; queued, it may wait
            # one more limit. Cancelling the wrapper cancels the pebble future,
            # which ends the process if the solve had started.
            try:
                return await asyncio.wait_for(asyncio.wrap_future(future), 2 * self.time_limit)
            except (concurrent.futures.TimeoutError, asyncio.TimeoutError):
                raise TimeLimit from None
        finally:
            self._admitted -= 1

    def close(self) -> None:
        """End every worker (at server shutdown)."""
        if self._pool is not None:
            self._pool.stop()
            self._pool.join()
            self._pool = None
