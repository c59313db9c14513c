"""Real-time mode: each codelet runs in its own thread at its own period.

Run it: ``python examples/real_time.py``.
"""

import time

from triune import Mind, codelet

mind = Mind()
ticks = mind.create_memory_object("ticks", 0)
seen = mind.create_memory_object("seen", [])


@codelet(inputs=["ticks"], outputs=["ticks"], period=0.01)  # 100 times a second
def clock(count: int) -> int:
    return count + 1


@codelet(inputs=["ticks"], outputs=["seen"], on_change=True, period=0.0)  # at every new tick
def watcher(count: int) -> list[int]:
    return [*seen.info[-4:], count]


mind.insert_codelet(clock)
mind.insert_codelet(watcher)
with mind.running():
    time.sleep(0.5)
print(f"{ticks.info} ticks in 0.5 s; the watcher saw the last ones: {seen.info}")
print("failures:", mind.errors or "none")
