"""What the simulation is asked for: today's model with its parameters randomised (`today`).

A variant adds keys to the plan of every set-up (plans.write_plan): top-level keys, [set] values,
[vary] ranges, and baseline ranges it leaves out. `available` lists the variants the given
`bearing` binary can run (the rig's variables are in `bearing variables` or they are not)."""

import subprocess
from dataclasses import dataclass, field


@dataclass
class Variant:
    name: str
    description: str
    # sensor noise RMS (m/s2), log-uniform: today's healthy rig gives ~0.1-3 m/s2 RMS at the sensor
    # (varying compliance and the resonator), a fault several times that; SNR from clean to buried
    noise_rms: tuple = (0.05, 5.0)
    top_keys: dict = field(default_factory=dict)
    set_keys: dict = field(default_factory=dict)
    vary_keys: dict = field(default_factory=dict)
    drop_vary: tuple = ()
    needs: tuple = ()  # variable names the binary must know

    def top(self, setup):
        return dict(self.top_keys)

    def set(self, setup):
        return dict(self.set_keys)

    def vary(self, setup):
        return dict(self.vary_keys)


VARIANTS = {
    "today": Variant("today", "today's model (main), every parameter of the plan randomised"),
}
NAMES = list(VARIANTS)


def get(name):
    if name not in VARIANTS:
        raise SystemExit(f"sim2real: unknown variant '{name}' (known: {', '.join(NAMES)})")
    return VARIANTS[name]


def available(bearing):
    r = subprocess.run([str(bearing), "variables"], capture_output=True, text=True)
    known = r.stdout
    return [n for n, v in VARIANTS.items() if all(x in known for x in v.needs)]
