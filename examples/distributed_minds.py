"""Two minds in two processes share memory objects through Redis (triune.stores.RedisStore).

The body (a second process) heats the room while ``heating`` is on; the mind here perceives
the temperature the body wrote, then turns the heating off, and the body obeys.

Needs the ``redis`` extra and a Redis server, on 127.0.0.1:6379 or at the URL given:

    python examples/distributed_minds.py [redis://127.0.0.1:6379/0]
"""

from __future__ import annotations

import subprocess
import sys

from triune import Mind, codelet
from triune.stores import RedisStore

NAMESPACE = "example-thermostat"


def body(url: str, cycles: int) -> None:
    """The body's mind: one codelet that warms the room by 1.5 °C a cycle while heating."""
    with RedisStore(url, namespace=NAMESPACE) as store:
        mind = Mind(store=store)
        mind.create_memory_object("temperature")  # adopts the shared value
        mind.create_memory_object("heating")

        @codelet(inputs=["temperature", "heating"], outputs=["temperature"])
        def heater(t: float, heating: bool) -> float | None:
            return t + 1.5 if heating else None  # None: nothing written

        mind.insert_codelet(heater, group="body_interface")
        for _ in range(cycles):
            cycle = mind.step()
            print(f"  body: cycle {cycle}, temperature {mind.memory('temperature').info}")


def run_body(url: str, cycles: int) -> None:
    out = subprocess.run(
        [sys.executable, __file__, url, "--body", str(cycles)],
        capture_output=True,
        text=True,
        check=True,
    )
    print(out.stdout, end="")


def main(url: str) -> None:
    with RedisStore(url, namespace=NAMESPACE) as store:
        store.drop()  # a clean start, whatever an earlier run left
        mind = Mind(store=store)
        temperature = mind.create_memory_object("temperature", 18.0)
        heating = mind.create_memory_object("heating", True)
        mind.create_memory_object("too_cold")

        @codelet(inputs=["temperature"], outputs=["too_cold"])
        def perception(t: float) -> bool:
            return t < 20.0

        mind.insert_codelet(perception, group="perception")

        run_body(url, cycles=4)
        store.sync()  # every write the body made has reached this mind
        mind.step()
        print(
            f"mind: temperature {temperature.info} after {temperature.version} writes, "
            f"too_cold {mind.memory('too_cold').info}"
        )
        heating.set(False)
        print("mind: heating off")
        run_body(url, cycles=2)
        store.sync()
        print(f"mind: temperature {temperature.info} after {temperature.version} writes")
        store.drop()


if __name__ == "__main__":
    arguments = sys.argv[1:]
    address = arguments[0] if arguments and not arguments[0].startswith("--") else None
    address = address or "redis://127.0.0.1:6379/0"
    if "--body" in arguments:
        body(address, int(arguments[arguments.index("--body") + 1]))
    else:
        main(address)
