"""Real-time mode: threads per codelet, periods, concurrency, and a stop that really stops."""

from __future__ import annotations

import threading
import time

import pytest

from triune import Codelet, GlobalWorkspace, Mind, codelet
from triune.core import Memory
from triune.errors import StateError, StopTimeoutError

WRITES = 10_000
WRITERS = 8


def triune_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith("triune:")]


def wait_until(condition: object, timeout: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():  # type: ignore[operator]
            return True
        time.sleep(0.005)
    return False


class Writer(Codelet):
    """Writes the shared memory once per run until it has written WRITES times."""

    def __init__(self, name: str) -> None:
        super().__init__(name, outputs=["shared"], period=0.0)
        self.writes = 0

    def calculate_activation(self) -> float:
        return 1.0 if self.writes < WRITES else 0.0

    def proc(self) -> None:
        self.write("shared", self.writes)
        self.writes += 1


def test_eight_threads_writing_one_memory_lose_no_write() -> None:
    mind = Mind()
    shared = mind.create_memory_object("shared")
    calls = 0
    lock = threading.Lock()

    def observer(_memory: Memory) -> None:
        nonlocal calls
        with lock:
            calls += 1

    shared.add_observer(observer)
    writers = [Writer(f"writer{i}") for i in range(WRITERS)]
    for w in writers:
        w.threshold = 0.5
        mind.insert_codelet(w)
    with mind.running():
        assert wait_until(lambda: all(w.writes == WRITES for w in writers), 60.0)
    assert mind.errors == ()
    assert shared.version == WRITERS * WRITES
    assert calls == WRITERS * WRITES
    assert triune_threads() == []


def test_a_10_ms_period_runs_about_100_times_a_second() -> None:
    mind = Mind()
    ticker = mind.insert_codelet(codelet(name="ticker", period=0.01)(lambda: None))
    mind.start()
    time.sleep(1.0)
    mind.stop()
    assert 50 <= ticker.proc_count <= 130


def test_stop_returns_quickly_and_joins_every_thread() -> None:
    mind = Mind()
    for i in range(5):
        mind.insert_codelet(codelet(name=f"slow{i}", period=30.0)(lambda: None))
    mind.insert_codelet(codelet(name="busy", period=0.0)(lambda: None))
    mind.start()
    assert len(triune_threads()) == 6 and mind.mode == "real_time"
    time.sleep(0.05)
    start = time.monotonic()
    mind.stop()
    assert time.monotonic() - start < 1.0
    assert triune_threads() == [] and not mind.is_running


def test_stop_gives_up_after_the_timeout_on_a_stuck_run_and_says_which() -> None:
    release = threading.Event()
    mind = Mind()
    stuck = mind.insert_codelet(codelet(name="stuck", period=0.0)(lambda: release.wait(10)))
    mind.start()
    assert wait_until(lambda: stuck.proc_count == 1)
    start = time.monotonic()
    with pytest.raises(StopTimeoutError, match="still inside a run: stuck"):
        mind.stop(timeout=0.2)
    assert time.monotonic() - start < 1.0 and not mind.is_running
    release.set()
    assert wait_until(lambda: triune_threads() == [])
    assert stuck.proc_count == 1


def test_codelets_can_be_inserted_and_removed_while_running() -> None:
    mind = Mind()
    with mind.running():
        late = mind.insert_codelet(codelet(name="late", period=0.0)(lambda: None))
        assert wait_until(lambda: late.proc_count > 10)
        mind.remove_codelet(late)
        count = late.proc_count
        time.sleep(0.05)
        assert late.proc_count == count and triune_threads() == []


def test_a_codelet_can_remove_itself_while_running() -> None:
    mind = Mind()
    quitter = mind.insert_codelet(
        codelet(name="quitter", period=0.0)(lambda: mind.remove_codelet("quitter"))
    )
    with mind.running():
        assert wait_until(lambda: quitter.mind is None)
    assert wait_until(lambda: triune_threads() == []) and quitter.proc_count == 1


def test_on_change_codelets_wake_on_a_write() -> None:
    mind = Mind()
    x = mind.create_memory_object("x", 0)
    seen: list[int] = []
    mind.insert_codelet(codelet(inputs=["x"], on_change=True, name="watch")(seen.append))
    with mind.running():
        assert wait_until(lambda: seen == [0])
        x.set(1)
        assert wait_until(lambda: seen == [0, 1])
        time.sleep(0.05)
    assert seen == [0, 1]


def test_failures_in_real_time_carry_a_time_and_no_step() -> None:
    mind = Mind()

    def fail() -> None:
        raise RuntimeError("no sensor")

    mind.insert_codelet(codelet(name="fail", period=0.005)(fail))
    before = time.time()
    with mind.running():
        assert wait_until(lambda: mind.failure_count >= 3)
    failure = mind.errors[0]
    assert failure.step is None and failure.time is not None and failure.time >= before
    assert "time" in str(failure)


def test_the_workspace_broadcasts_in_real_time() -> None:
    mind = Mind()
    mind.create_memory_object("m")
    mind.insert_codelet(codelet(outputs=["m"], name="src", activation=0.5, period=0.001)(lambda: 1))
    listener = mind.insert_codelet(codelet(name="listener", period=0.001)(lambda: None))
    workspace = mind.insert_codelet(GlobalWorkspace(period=0.001))
    with mind.running():
        assert wait_until(lambda: listener.broadcast != ())
    assert isinstance(workspace, GlobalWorkspace) and workspace.spotlight is not None
    assert workspace.spotlight.step is None and workspace.spotlight.time is not None
    assert [m.name for m in listener.broadcast] == ["m"]


def test_stepping_while_running_and_starting_twice_are_refused() -> None:
    mind = Mind()
    with mind.running():
        with pytest.raises(StateError, match="stop\\(\\) it before stepping"):
            mind.step()
        with pytest.raises(StateError, match="already running"):
            mind.start()
    mind.stop()  # stopping a stopped mind does nothing
    assert mind.step() == 1


def test_timestamps_are_wall_clock_in_real_time() -> None:
    mind = Mind()
    x = mind.create_memory_object("x")
    mind.insert_codelet(codelet(outputs=["x"], name="w", period=0.0)(lambda: 1))
    before = time.time()
    with mind.running():
        assert wait_until(lambda: x.version > 0)
    assert x.timestamp >= before


@pytest.mark.parametrize("kind", [SystemExit, KeyboardInterrupt])
def test_system_exit_in_a_codelet_is_a_failure_in_real_time_and_the_thread_goes_on(
    kind: type[BaseException],
) -> None:
    mind = Mind()
    runs = []

    @codelet(period=0.001)
    def quitter() -> None:
        runs.append(1)
        if len(runs) == 1:
            raise kind("bye")

    mind.insert_codelet(quitter)
    with mind.running():
        assert wait_until(lambda: len(runs) >= 3)
    assert mind.failure_count == 1 and mind.errors[0].type == kind.__name__
    assert mind.errors[0].phase == "proc" and mind.errors[0].step is None


@pytest.mark.parametrize("kind", [SystemExit, KeyboardInterrupt])
def test_system_exit_in_stepped_mode_is_recorded_then_reaches_the_caller(
    kind: type[BaseException],
) -> None:
    mind = Mind()
    after = []

    @codelet()
    def quitter() -> None:
        raise kind("bye")

    @codelet()
    def later() -> None:
        after.append(1)

    mind.insert_codelet(quitter)
    mind.insert_codelet(later)
    with pytest.raises(kind):
        mind.step()
    assert mind.failure_count == 1 and mind.errors[0].type == kind.__name__
    assert mind.errors[0].step == 1 and after == []  # the rest of that cycle did not run


def test_start_is_refused_while_a_run_outlasting_stop_goes_on() -> None:
    release = threading.Event()
    inside = []

    class Stuck(Codelet):
        def proc(self) -> None:
            inside.append(1)
            release.wait(10)

    mind = Mind()
    mind.insert_codelet(Stuck("stuck", period=0.0))
    mind.start()
    assert wait_until(lambda: inside)
    with pytest.raises(StopTimeoutError):
        mind.stop(timeout=0.05)
    with pytest.raises(StateError, match="cannot start: stuck still inside the run"):
        mind.start()
    assert len(inside) == 1  # no second copy ran
    release.set()
    mind.stop(timeout=5)  # waits for the lingering run
    mind.start()
    mind.stop(timeout=5)
    release.clear()
