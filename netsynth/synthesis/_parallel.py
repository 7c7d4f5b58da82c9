"""Private: run independent exact fits on several cores, results in their original order.

The exhaustive searches (:func:`netsynth.synthesis.series_parallel`'s six-element scan) fit
hundreds of shapes, each a pure-Python Groebner-basis computation that holds the GIL, so threads
do not help and processes do. :func:`ordered_map` hands the items to a pool of worker processes
and yields the results in the items' order, so the first result a caller accepts is the same as
in a serial run, and stops the pool as soon as the caller stops asking.

The pool is made by ``fork``, and only where that is safe: on a POSIX system, from a process with
a single thread (forking a multi-threaded process can deadlock a child; Python 3.12 warns of
it). A forked child inherits the parent's caches (the shapes' symbolic impedances), which is
why the callers build those first. Elsewhere, and when ``workers`` is 1, the map runs serially
in this process. ``spawn`` is not used: it re-imports the caller's main script in each worker,
which breaks scripts that call netsynth at top level.

The number of workers is ``NETSYNTH_WORKERS`` from the environment when set (an integer >= 1),
else the number of CPUs this process may use.

Stopping. The workers ignore ``SIGINT``: a Ctrl-C at the terminal reaches this process (and the
workers, which are in its process group), raises :class:`KeyboardInterrupt` here, and the pool is
terminated (its workers killed with ``SIGTERM``) and joined before the exception goes on, so no
worker is left behind and none prints a traceback. The same happens when the caller stops
iterating, when a job raises, and when the run's time budget (:mod:`netsynth.synthesis._budget`)
runs out: the parent waits for each result with a timeout (at most :data:`POLL` seconds, less
when the budget ends sooner) and checks the budget between waits, so a job that runs on is cut
within that time.
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.pool
import os
import signal
import threading
from collections.abc import Callable, Generator, Sequence
from typing import Any, TypeVar

from ..errors import InvalidValueError
from . import _budget

__all__ = ["ordered_map", "worker_count", "POLL"]

T = TypeVar("T")
R = TypeVar("R")

#: Longest wait for a worker's result before the time budget is checked again, in seconds.
POLL = 0.2


def worker_count() -> int:
    """Processes to use: ``NETSYNTH_WORKERS`` when set, else the CPUs available to us."""
    text = os.environ.get("NETSYNTH_WORKERS")
    if text is not None:
        try:
            n = int(text)
        except ValueError:
            n = 0
        if n < 1:
            raise InvalidValueError(f"NETSYNTH_WORKERS must be an integer >= 1, got {text!r}")
        return n
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _can_fork() -> bool:
    return "fork" in multiprocessing.get_all_start_methods() and threading.active_count() == 1


def _ignore_sigint() -> None:  # pragma: no cover - runs in the workers
    """Worker initialiser: Ctrl-C is the parent's to handle (it terminates the pool)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _new_pool(n: int) -> tuple[multiprocessing.pool.Pool, Any, list[int]]:
    """A fork pool of ``n`` workers, made while a Ctrl-C is only noted; returns the pool, the
    ``SIGINT`` handler to put back and the signals noted. The caller puts the handler back
    inside the ``try`` that terminates the pool and raises a noted Ctrl-C there
    (:func:`_restore`).

    A Ctrl-C during ``Pool()`` would otherwise raise :class:`KeyboardInterrupt` half-way through
    its construction, before the caller holds the pool to terminate it (its workers forked, its
    handler threads not all started), and the workers would run on. Python runs its signal
    handlers in the main thread whichever thread the system delivers the signal to (numpy's
    BLAS threads included), so a handler that only notes the signal covers every thread; the
    workers inherit it by the fork until their initialiser ignores the signal.
    """
    noted: list[int] = []

    def note(signum: int, frame: Any) -> None:
        noted.append(signum)

    previous = signal.signal(signal.SIGINT, note)
    try:
        pool = multiprocessing.get_context("fork").Pool(n, initializer=_ignore_sigint)
    except BaseException:
        signal.signal(signal.SIGINT, previous)
        raise
    return pool, previous, noted


def _restore(previous: Any, noted: list[int]) -> None:
    """Put the ``SIGINT`` handler back, then deliver a Ctrl-C noted meanwhile to it (Python's
    default raises :class:`KeyboardInterrupt` here)."""
    signal.signal(signal.SIGINT, previous)
    if noted:
        signal.raise_signal(signal.SIGINT)


def ordered_map(
    fn: Callable[[T], R],
    items: Sequence[T],
    workers: int | None = None,
    *,
    where: str = "a parallel search",
) -> Generator[R, None, None]:
    """``fn(item)`` for each item, yielded in order; in worker processes when that is possible.

    ``fn`` must be a module-level function and items and results picklable. When the caller
    stops iterating (``break``), a job raises, Ctrl-C is pressed or the run's time budget runs
    out (:class:`~netsynth.synthesis.TimeBudgetExceeded`, naming ``where``), the pool is
    terminated and joined: no worker outlives the call. Serially, the time budget is checked
    between items.
    """
    n = worker_count() if workers is None else workers
    n = min(n, len(items))
    if n <= 1 or not _can_fork():
        for item in items:
            _budget.check(where)
            yield fn(item)
        return
    _budget.check(where)
    pool, previous, noted = _new_pool(n)
    finished = False
    try:
        _restore(previous, noted)  # a Ctrl-C while the pool was made arrives here
        results = pool.imap(fn, items, chunksize=1)
        for _ in range(len(items)):
            while True:
                left = _budget.remaining()
                wait = POLL if left is None else min(POLL, left + 0.01)
                try:
                    value = results.next(timeout=wait)
                    break
                except multiprocessing.TimeoutError:
                    _budget.check(where)
            yield value
        finished = True
    finally:
        if finished:
            pool.close()
        else:  # stopped early, a job raised, Ctrl-C, or the time budget: kill the workers
            pool.terminate()
        pool.join()
