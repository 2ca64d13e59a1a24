"""What the simulation is asked for: today's model with its parameters randomised (`today`);
with `randomize = "field"` in the sweep, its draws of every rig parameter on top (`field`), and
`field-no-X` with one realism feature switched off by [set] values (the ablation).

A variant adds keys to the plan of every set-up (plans.write_plan): top-level keys, [set] values,
[vary] ranges, and baseline ranges it leaves out. `available` lists the variants the given
`bearing` binary can run (the rig's variables are in `bearing variables` or they are not)."""

import subprocess
from pathlib import Path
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


RIG_NEEDS = ("rig.mode1.gain", "rig.shaft.unbalance", "rig.background.force_psd",
             "rig.speed.fluctuation_rms", "rig.ball.wander")
DRIVE_NEEDS = RIG_NEEDS + ("rig.drive.carrier_level",)
MOUNT_NEEDS = DRIVE_NEEDS + ("rig.mount.gain",)
# the field that draws the acquisition's filter and the unbalance the bearing carries
FIELD_NEEDS = MOUNT_NEEDS + ("sensor.antialias_hz",)
# The unbalance the bearing carries is the field's own draw (docs/sweep.md): the baseline's
# range of it (plans.py) is left out of every field plan but `field-no-rotor-load`'s.
ROTOR_LOAD = "unbalance.mass_eccentricity"


VARIANTS = {
    "today": Variant("today", "today's model (main), every parameter of the plan randomised"),
}
FIELD_OFF = {  # [set] values that switch one feature off under randomize = "field"
    "shaft": {"rig.shaft.unbalance": 0.0, "rig.shaft.misalignment": 0.0, "rig.shaft.looseness": 0.0},
    "modes": {**{f"rig.mode{k}.gain": 0.0 for k in range(1, 5)}, "rig.resonator.gain": 1.0},
    "background": {"rig.background.force_psd": 0.0, "rig.background.lowfreq_rms": 0.0},
    "speed": {"rig.speed.fluctuation_rms": 0.0},
    "wander": {"rig.ball.wander": 0.0},
    # the drive and the mount are drawn last, in that order: with both off the runs are the
    # field's before the drive, bit for bit, and without the mount those before the mount
    "drive": {"rig.drive.carrier_level": 0.0, "rig.mount.gain": 0.0},
    "mount": {"rig.mount.gain": 0.0},
    # the filter is drawn after the mount and before the rotor load: off, every other draw stays
    "antialias": {"sensor.antialias_hz": 0.0},
}
# randomize = "field" draws the sensor floor too (docs/sweep.md): the plan leaves it alone
VARIANTS["field"] = Variant("field", 'today\'s ranges plus randomize = "field" (the sweep\'s own rig draws)',
                            noise_rms=None, top_keys={"randomize": "field"}, drop_vary=(ROTOR_LOAD,),
                            needs=FIELD_NEEDS)
ABLATIONS = {"shaft": "shaft-synchronous lines", "modes": "transfer-path modes (and what they carry)",
             "background": "coloured background", "speed": "speed fluctuation",
             "wander": "ball spin-axis wander", "drive": "electric drive's tones (and the mount)",
             "mount": "flexible mount (the direct path)", "antialias": "acquisition's anti-alias filter"}
for _g, _what in ABLATIONS.items():
    VARIANTS[f"field-no-{_g}"] = Variant(f"field-no-{_g}", f"field without the {_what}", noise_rms=None,
                                         top_keys={"randomize": "field"}, set_keys=FIELD_OFF[_g],
                                         drop_vary=(ROTOR_LOAD,), needs=FIELD_NEEDS)


# The rotor's unbalance carried by the bearing: `randomize = "field"` draws it (half a 2-50 kg
# rotor's at ISO 21940-11 grades G 1-16 mm/s; docs/sweep.md) where the plan leaves it alone.
# `field-no-rotor-load` keeps the baseline's 1e-6-1e-4 kg m (a rotating force of at most 3.5 N
# at 30 Hz against 20-1500 N of radial load), the field's before the draw; `field-previous`
# also switches the filter off: the runs of `field` before both, bit for bit.
VARIANTS["field-no-rotor-load"] = Variant(
    "field-no-rotor-load", "field with the baseline's unbalance on the bearing (no rotating load at 1x)",
    noise_rms=None, top_keys={"randomize": "field"}, needs=FIELD_NEEDS)
VARIANTS["field-previous"] = Variant(
    "field-previous", "the field before the anti-alias filter and the rotor load (its runs bit for bit)",
    noise_rms=None, top_keys={"randomize": "field"}, set_keys=FIELD_OFF["antialias"], needs=FIELD_NEEDS)


# The fitted rigs of examples/rigs (bearing calibrate on one record of each machine, no label):
# randomize = "field" then draws around the machine's own transfer path and background. Domain
# adaptation (the target's unlabelled samples shape the training data): reported apart.
RIGS_DIR = Path(__file__).resolve().parents[1] / "rigs"
FITTED_RIG = {"CWRU-DE-12k": "cwru_de12", "CWRU-DE-48k": "cwru_de48", "CWRU-FE-12k": "cwru_fe12",
              "HITMFS": "hit_mfs", "MFPT": "mfpt"}


def fitted_rig(setup):
    """The rig file examples/rigs holds for this set-up's machine."""
    for prefix, name in FITTED_RIG.items():
        if setup.key.startswith(prefix):
            return RIGS_DIR / f"{name}.toml"
    raise SystemExit(f"sim2real: no fitted rig in examples/rigs for set-up {setup.key}")


@dataclass
class FittedVariant(Variant):
    def top(self, setup):
        return {**self.top_keys, "rig": str(fitted_rig(setup))}


VARIANTS["field-fitted"] = FittedVariant(
    "field-fitted", 'randomize = "field" around the machine\'s fitted rig (examples/rigs; domain adaptation)',
    noise_rms=None, top_keys={"randomize": "field"}, drop_vary=(ROTOR_LOAD,), needs=FIELD_NEEDS)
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
    """The variants this binary can run."""
    known = subprocess.run([str(bearing), "variables"], capture_output=True, text=True).stdout
    field = _sweep_knows_field(bearing)
    return [n for n, v in VARIANTS.items()
            if all(x in known for x in v.needs) and (field or not n.startswith("field"))]
