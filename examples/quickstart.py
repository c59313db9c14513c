"""A mind with two codelets: a sensor and a perception codelet, stepped three times."""

from triune import Mind, codelet

mind = Mind(seed=0)
mind.create_memory_object("temperature", 18.0)
too_cold = mind.create_memory_object("too_cold")


@codelet(inputs=["temperature"], outputs=["temperature"])
def sensor(previous: float) -> float:
    return previous + 1.5  # the room warms up


@codelet(inputs=["temperature"], outputs=["too_cold"])
def perception(temperature: float) -> bool:
    return temperature < 20.0


mind.insert_codelet(sensor, group="body_interface")
mind.insert_codelet(perception, group="perception")
for _ in range(3):
    mind.step()
    print(mind.step_count, mind.memory("temperature").info, too_cold.info)
