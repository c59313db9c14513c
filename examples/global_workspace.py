"""Two coalitions compete for the spotlight; the winner's outputs reach every codelet.

Run it: ``python examples/global_workspace.py``.
"""

from triune import Codelet, GlobalWorkspace, Mind, codelet
from triune.trace import Tracer, format_cycle


class Alarm(Codelet):
    """Hearing: its activation is the loudness it hears."""

    def calculate_activation(self) -> float:
        return min(1.0, float(self.read("sound")) / 100.0)

    def proc(self) -> None:
        self.write("alarm", self.read("sound") > 80, evaluation=self.activation)


class Reporter(Codelet):
    """Speaks about whatever is in the spotlight (it reads only its broadcast list)."""

    def proc(self) -> None:
        self.write("speech", ", ".join(f"{m.name}={m.info!r}" for m in self.broadcast))


mind = Mind(seed=0)
for name in ["light", "seen", "sound", "alarm", "speech"]:
    mind.create_memory_object(name, 0)
mind.insert_codelet(codelet(outputs=["light"], name="eye", activation=0.4)(lambda: 0.7))
mind.insert_codelet(codelet(inputs=["light"], outputs=["seen"], name="see")(lambda v: v > 0.5))
sound = mind.memory("sound")
mind.insert_codelet(codelet(outputs=["sound"], name="ear")(lambda: (sound.info + 30) % 120))
mind.insert_codelet(Alarm("hear", inputs=["sound"], outputs=["alarm"]))
mind.insert_codelet(GlobalWorkspace())
mind.insert_codelet(Reporter("language", outputs=["speech"], group="language"))

tracer = Tracer(mind)
for _ in range(5):
    print(format_cycle(tracer.step()))
    print("  speech    ", mind.memory("speech").info)
