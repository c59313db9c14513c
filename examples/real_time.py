"""Real-time mode: each codelet runs in its own thread at its own period.

Run it: ``python examples/real_time.py``; watch it:
``triune inspect examples/real_time.py:build --real-time``.
"""

import time

from triune import Mind, codelet


def build(seed: int = 0) -> Mind:
    """A clock codelet 100 times a second, and a watcher woken by each of its ticks."""
    mind = Mind(seed=seed)
    mind.create_memory_object("ticks", 0)
    seen = mind.create_memory_object("seen", [])

    @codelet(inputs=["ticks"], outputs=["ticks"], period=0.01)  # 100 times a second
    def clock(count: int) -> int:
        return count + 1

    @codelet(inputs=["ticks"], outputs=["seen"], on_change=True, period=0.0)  # at each tick
    def watcher(count: int) -> list[int]:
        return [*seen.info[-4:], count]

    mind.insert_codelet(clock)
    mind.insert_codelet(watcher)
    return mind


if __name__ == "__main__":
    mind = build()
    with mind.running():
        time.sleep(0.5)
    ticks, seen = mind.memory("ticks").info, mind.memory("seen").info
    print(f"{ticks} ticks in 0.5 s; the watcher saw the last ones: {seen}")
    print("failures:", mind.errors or "none")
