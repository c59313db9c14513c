"""A mind factory for ``triune run examples/my_mind.py:build --steps 5``.

``triune run`` calls ``build(seed=...)`` and steps the mind it returns, printing
what ran, what was written and what was broadcast in each cycle.
"""

from triune import GlobalWorkspace, Mind, codelet


def build(seed: int = 0) -> Mind:
    mind = Mind(seed=seed)
    mind.create_memory_object("light", 0.0)
    mind.create_memory_object("bright", False)

    @codelet(inputs=["light"], outputs=["light"], group="body_interface")
    def eye(level: float) -> float:
        return round(float(eye.rng.uniform(0.0, 1.0)), 3)  # a seeded sensor

    @codelet(inputs=["light"], outputs=["bright"], group="perception", activation=0.5)
    def brightness(level: float) -> bool:
        return level > 0.5

    mind.insert_codelet(eye)
    mind.insert_codelet(brightness)
    mind.insert_codelet(GlobalWorkspace())
    return mind
