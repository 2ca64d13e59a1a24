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


def _modes(fs_hz):
    """Four modes of the transfer path: mode 1 a low structural mode (the housing on its
    foundation, 50-1500 Hz, which carries the shaft-synchronous lines), modes 2-4 anywhere from
    0.5 kHz to 0.45 f_s (at most 20 kHz); damping 1-10 % of critical; accelerance 0.05-5 m/s2 per
    N (modal masses 0.2-20 kg seen at the sensor)."""
    top = min(0.45 * fs_hz, 20_000.0)
    out = {}
    for k in range(1, 5):
        lo, hi = (50.0, 1500.0) if k == 1 else (500.0, top)
        out[f"rig.mode{k}.frequency"] = {"loguniform": [lo, hi]}
        out[f"rig.mode{k}.damping"] = {"uniform": [0.01, 0.10]}
        out[f"rig.mode{k}.gain"] = {"loguniform": [0.05, 5.0]}
    out["rig.resonator.gain"] = {"uniform": [0.0, 1.0]}
    return out


# The rig's realism features as plan ranges (our own draws over the rig.* variables, for a binary
# with the rig's variables but before `randomize = "field"`), one group per feature so that
# the ablation leaves one group out:
RIG_GROUPS = {
    "shaft": {  # unbalance (ISO 1940 G2.5-G40 for 2-20 kg rotors), misalignment 2x, looseness
        "rig.shaft.unbalance": {"loguniform": [1e-5, 3e-3]},
        "rig.shaft.misalignment": {"loguniform": [1.0, 200.0]},
        "rig.shaft.looseness": {"loguniform": [0.5, 100.0]},
        "rig.shaft.looseness_decay": {"uniform": [0.3, 0.9]},
    },
    "background": {  # structural/process force noise through the modes, low-frequency drift
        "rig.background.force_psd": {"loguniform": [1e-5, 1e-1]},
        "rig.background.lowfreq_rms": {"loguniform": [0.01, 1.0]},
        "rig.background.lowfreq_corner": {"uniform": [20.0, 500.0]},
    },
    "speed": {  # induction motors and belt drives: 0.01-0.5 % speed ripple below 10 Hz
        "rig.speed.fluctuation_rms": {"loguniform": [1e-4, 5e-3]},
        "rig.speed.fluctuation_frequency": {"uniform": [0.5, 10.0]},
    },
    "wander": {  # a ball's spin axis drifts between passes of its spall
        "rig.ball.wander": {"loguniform": [0.05, 1.0]},
        "rig.ball.strike_halfangle": {"uniform": [0.1, 0.6]},
    },
}
RIG_NEEDS = ("rig.mode1.gain", "rig.shaft.unbalance", "rig.background.force_psd",
             "rig.speed.fluctuation_rms", "rig.ball.wander")


@dataclass
class RigVariant(Variant):
    """today's ranges plus the rig's, our own draws; `without` leaves a feature's group out
    ("modes": the transfer path, and with it what travels on it: shaft lines, force noise)."""
    without: tuple = ()

    def vary(self, setup):
        out = {"rig.seed": {"choice": list(range(1, 1001))}}
        if "modes" not in self.without:
            out.update(_modes(setup.fs_hz))
        for g, keys in RIG_GROUPS.items():
            if g not in self.without:
                out.update(keys)
        return out


VARIANTS = {
    "today": Variant("today", "today's model (main), every parameter of the plan randomised"),
    "rig": RigVariant("rig", "today's ranges plus the rig's variables drawn from our ranges "
                      "(examples/sim2real/variants.py)", needs=RIG_NEEDS),
}
ABLATIONS = {"shaft": "shaft-synchronous lines", "modes": "transfer-path modes (and what they carry)",
             "background": "coloured background", "speed": "speed fluctuation",
             "wander": "ball spin-axis wander"}
for _g, _what in ABLATIONS.items():
    VARIANTS[f"rig-no-{_g}"] = RigVariant(f"rig-no-{_g}", f"rig without the {_what}", needs=RIG_NEEDS,
                                          without=(_g,))
NAMES = list(VARIANTS)


def get(name):
    if name not in VARIANTS:
        raise SystemExit(f"sim2real: unknown variant '{name}' (known: {', '.join(NAMES)})")
    return VARIANTS[name]


def available(bearing):
    r = subprocess.run([str(bearing), "variables"], capture_output=True, text=True)
    known = r.stdout
    return [n for n, v in VARIANTS.items() if all(x in known for x in v.needs)]
