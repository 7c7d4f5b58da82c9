"""netsynth.synthesis._parallel: ordered results from worker processes, and when it stays serial."""

from __future__ import annotations

import math
import os
import threading

import pytest

from netsynth.errors import InvalidValueError
from netsynth.synthesis import _parallel
from netsynth.synthesis._parallel import ordered_map, worker_count


def _pid(_: int) -> int:
    return os.getpid()


def test_results_come_in_the_items_order() -> None:
    items = list(range(40, 0, -1))  # later items are cheaper: they finish first
    assert list(ordered_map(math.factorial, items, workers=2)) == [math.factorial(i) for i in items]


@pytest.mark.skipif(not _parallel._can_fork(), reason="needs fork from a single-threaded process")
def test_two_workers_are_other_processes() -> None:
    pids = set(ordered_map(_pid, list(range(8)), workers=2))
    assert os.getpid() not in pids and 1 <= len(pids) <= 2


def test_stopping_early_shuts_the_pool_down() -> None:
    got = []
    gen = ordered_map(math.factorial, list(range(200)), workers=2)
    for value in gen:
        got.append(value)
        if len(got) == 3:
            break
    gen.close()
    assert got == [1, 1, 2]


def test_a_process_with_threads_runs_serially() -> None:
    stop = threading.Event()
    t = threading.Thread(target=stop.wait)
    t.start()
    try:
        assert not _parallel._can_fork()
        assert set(ordered_map(_pid, [1, 2, 3], workers=2)) == {os.getpid()}
    finally:
        stop.set()
        t.join()


def test_one_worker_is_this_process() -> None:
    assert set(ordered_map(_pid, [1, 2, 3], workers=1)) == {os.getpid()}


def test_worker_count_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("NETSYNTH_WORKERS", "3")
    assert worker_count() == 3
    for bad in ("0", "two", "-1", ""):
        monkeypatch.setenv("NETSYNTH_WORKERS", bad)
        with pytest.raises(
            InvalidValueError, match=f"NETSYNTH_WORKERS must be an integer >= 1, got {bad!r}"
        ):
            worker_count()
    monkeypatch.delenv("NETSYNTH_WORKERS")
    assert worker_count() == len(os.sched_getaffinity(0))


def test_a_ctrl_c_while_the_pool_is_made_leaves_no_worker(monkeypatch: pytest.MonkeyPatch) -> None:
    """A Ctrl-C that arrives while the pool is being made (here: sent to this process right
    after the pool's constructor has forked its workers, before ordered_map holds the pool) is
    only noted while the pool is made and raised once the pool can be terminated: the
    KeyboardInterrupt reaches the caller, no worker is left running, and Python's own handler
    is back. Before, the KeyboardInterrupt escaped from the constructor's frame and the forked
    workers ran on (a ``vehicle study`` Ctrl-C under load once exited by the signal, -2)."""
    import multiprocessing
    import signal

    from netsynth.synthesis import _parallel

    if not _parallel._can_fork():
        pytest.skip("no fork here: the map runs serially")
    ctx = multiprocessing.get_context("fork")
    real = ctx.Pool

    def pool_then_ctrl_c(*args: object, **kwargs: object) -> object:
        pool = real(*args, **kwargs)
        os.kill(os.getpid(), signal.SIGINT)
        return pool

    monkeypatch.setattr(ctx, "Pool", pool_then_ctrl_c)
    with pytest.raises(KeyboardInterrupt):
        list(ordered_map(math.factorial, list(range(50)), workers=2))
    assert multiprocessing.active_children() == []
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
