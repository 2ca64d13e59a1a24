"""What the simulation is asked for: today's model with its parameters randomised (`today`);
with the rig's variables in the binary, our own draws of them (`rig`, and `rig-no-X` with one
realism feature left out: the ablation); with `randomize = "field"` in the sweep, its own draws
(`field`, `field-no-X` with the feature switched off by [set] values).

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
    """Four modes of the transfer path: mode 1 the machine frame's (the housing rocking and
    bending on its foundation, 40-400 Hz: it carries the shaft-synchronous lines), modes 2-4 the
    housing's, 300 Hz to 0.4 f_s (at most 20 kHz: an accelerometer chain's anti-alias corner and
    mounted resonance); damping 1-8 % of critical (bolted steel structures); accelerance 0.1-3
    m/s2 per N (0.3-10 kg modal mass). The bare resonator's share on the sensor 5-100 %."""
    top = min(0.4 * fs_hz, 20_000.0)
    out = {}
    for k in range(1, 5):
        lo, hi = (40.0, 400.0) if k == 1 else (300.0, top)
        out[f"rig.mode{k}.frequency"] = {"loguniform": [lo, hi]}
        out[f"rig.mode{k}.damping"] = {"loguniform": [0.01, 0.08]}
        out[f"rig.mode{k}.gain"] = {"loguniform": [0.1, 3.0]}
    out["rig.resonator.gain"] = {"loguniform": [0.05, 1.0]}
    return out


# The rig's realism features as plan ranges over the rig.* variables (our own draws, for a binary
# that has the variables; the same physical grounds as the sweep's `randomize = "field"`), one
# group per feature so that the ablation can leave one group out:
RIG_GROUPS = {
    "shaft": {  # unbalance of ISO 21940-11 grades G1-G16 on 2-50 kg rotors at 10-30 Hz;
                # misalignment (2x) and looseness forces of the same order as the 1x force
        "rig.shaft.unbalance": {"loguniform": [1e-5, 3e-3]},
        "rig.shaft.misalignment": {"loguniform": [0.05, 50.0]},
        "rig.shaft.looseness": {"loguniform": [0.02, 20.0]},
        "rig.shaft.looseness_decay": {"uniform": [0.3, 0.8]},
    },
    "background": {  # process and structure-borne force noise through the modes (1e-7-1e-3
                     # N2/Hz), foundation and process drift 0.01-0.5 m/s2 below 5-100 Hz
        "rig.background.force_psd": {"loguniform": [1e-7, 1e-3]},
        "rig.background.lowfreq_rms": {"loguniform": [0.01, 0.5]},
        "rig.background.lowfreq_corner": {"loguniform": [5.0, 100.0]},
    },
    "speed": {  # induction-motor slip and load ripple: 0.1-1 % RMS up to 0.2-5 Hz
        "rig.speed.fluctuation_rms": {"loguniform": [1e-3, 1e-2]},
        "rig.speed.fluctuation_frequency": {"loguniform": [0.2, 5.0]},
    },
    "wander": {  # a ball's spin axis drifts 0.1-1 rad per pass; 10-38 % of passes strike
        "rig.ball.wander": {"loguniform": [0.1, 1.0]},
        "rig.ball.strike_halfangle": {"uniform": [0.15, 0.6]},
    },
}
# with a rig, the background is the rig's; the sensor chain adds its own white floor (IEPE
# accelerometer and 16-24-bit acquisition at 10-100 mV/g): 0.005-0.1 m/s2 RMS
RIG_SENSOR_FLOOR = (0.005, 0.1)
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
                      "(examples/sim2real/variants.py)", noise_rms=RIG_SENSOR_FLOOR, needs=RIG_NEEDS),
}
FIELD_OFF = {  # [set] values that switch one feature off under randomize = "field"
    "shaft": {"rig.shaft.unbalance": 0.0, "rig.shaft.misalignment": 0.0, "rig.shaft.looseness": 0.0},
    "modes": {**{f"rig.mode{k}.gain": 0.0 for k in range(1, 5)}, "rig.resonator.gain": 1.0},
    "background": {"rig.background.force_psd": 0.0, "rig.background.lowfreq_rms": 0.0},
    "speed": {"rig.speed.fluctuation_rms": 0.0},
    "wander": {"rig.ball.wander": 0.0},
}
# randomize = "field" draws the sensor floor too (docs/sweep.md): the plan leaves it alone
VARIANTS["field"] = Variant("field", 'today\'s ranges plus randomize = "field" (the sweep\'s own rig draws)',
                            noise_rms=None, top_keys={"randomize": "field"}, needs=RIG_NEEDS)
ABLATIONS = {"shaft": "shaft-synchronous lines", "modes": "transfer-path modes (and what they carry)",
             "background": "coloured background", "speed": "speed fluctuation",
             "wander": "ball spin-axis wander"}
for _g, _what in ABLATIONS.items():
    VARIANTS[f"rig-no-{_g}"] = RigVariant(f"rig-no-{_g}", f"rig without the {_what}", needs=RIG_NEEDS,
                                          noise_rms=RIG_SENSOR_FLOOR, without=(_g,))
for _g, _what in ABLATIONS.items():
    VARIANTS[f"field-no-{_g}"] = Variant(f"field-no-{_g}", f"field without the {_what}", noise_rms=None,
                                         top_keys={"randomize": "field"}, set_keys=FIELD_OFF[_g],
                                         needs=RIG_NEEDS)
NAMES = list(VARIANTS)


def get(name):
    if name not in VARIANTS:
        raise SystemExit(f"sim2real: unknown variant '{name}' (known: {', '.join(NAMES)})")
    return VARIANTS[name]


def _sweep_knows_field(bearing):
    """Whether this binary's `bearing sweep` takes `randomize = "field"` (a dry run)."""
    import tempfile
    from pathlib import Path
    with tempfile.TemporaryDirectory() as d:
        plan = Path(d) / "plan.toml"
        plan.write_text('duration = 0.01\nrandomize = "field"\n')
        r = subprocess.run([str(bearing), "sweep", str(plan), "--out", str(Path(d) / "out"), "--dry-run"],
                           capture_output=True, text=True)
        return r.returncode == 0


def available(bearing):
    """The variants this binary can run; with `randomize = "field"`, its variants replace our
    own rig draws."""
    known = subprocess.run([str(bearing), "variables"], capture_output=True, text=True).stdout
    names = [n for n, v in VARIANTS.items() if all(x in known for x in v.needs)]
    field = _sweep_knows_field(bearing)
    return [n for n in names if n.startswith("field") == field or n == "today"]
