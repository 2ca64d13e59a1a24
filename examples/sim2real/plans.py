"""The `bearing sweep` plan of one set-up: its geometry (a --bearing file), shaft speed and
sampling rate, the four classes, and every parameter of today's model that a real machine would
not tell us drawn from a plausible range. Nothing here reads a recording's samples or label."""

import math
from pathlib import Path

CASES = ["healthy", "OR2", "IR2", "BALL"]  # the class each run belongs to; its size is redrawn

# Ranges of the baseline plan (today's model). Why each:
# - fault.width 0.2-1.5 mm and depth 0.1-1 mm: incipient to developed spalls of small deep-groove
#   bearings (CWRU's seeded 0.18-0.53 mm, MFPT's and HIT-SM's naturally grown ones);
# - fault.angle: outer-race spalls grow in the load zone (its centre is pi/2), +-1 rad;
# - load.y 20-1500 N log-uniform: a light shaft to a heavily loaded one, under the Hertz limit;
# - slip 0.2-3 % of a ball pitch (the chapter's 1-2 %);
# - the housing mode 0.9-4 kHz, the sensor resonance 5 % of fs to 0.4 fs (at most 20 kHz) with
#   damping ratio about 1-15 %: where accelerometers on bearing housings ring;
# - unbalance 1e-6-1e-4 kg m (ISO 1940 G2.5-G40 for a few-kg rotor at 1500-1800 rpm);
# - radial clearance 0-20 um (C2 to C3 of a 6205).
BASELINE_RANGES = {
    "fault.width": {"uniform": [0.2e-3, 1.5e-3]},
    "fault.depth": {"uniform": [0.1e-3, 1.0e-3]},
    "fault.profile": {"choice": [1, 2]},
    "fault.angle": {"uniform": [math.pi / 2 - 1.0, math.pi / 2 + 1.0]},
    "load.y": {"loguniform": [20.0, 1500.0]},
    "slip.amplitude": {"uniform": [0.002, 0.03]},
    "outer.stiffness": {"loguniform": [3.3e7, 6.6e8]},  # 0.9-4 kHz on the 1.043 kg housing
    "outer.damping": {"loguniform": [500.0, 8000.0]},
    "unbalance.mass_eccentricity": {"loguniform": [1e-6, 1e-4]},
    "bearing.radial_clearance": {"uniform": [0.0, 20e-6]},
}
RESONATOR_MASS_KG = 1.0  # the model's default unit resonator mass


RESONATOR_SUBBANDS = 3  # the sensor-resonance range is cut into this many octave-ish plans


def resonator_ranges(fs_hz, subband, n_subbands=RESONATOR_SUBBANDS):
    """Stiffness and damping of the resonator for one sub-band of 5 % of fs to 0.4 fs (at most
    20 kHz), log-spaced: a plan draws k and c independently, so each sub-band's c range is chosen
    to keep the damping ratio zeta = c / (2 sqrt(k m)) within about 1.5-15 % across it."""
    f_lo, f_hi = 0.05 * fs_hz, min(0.4 * fs_hz, 20_000.0)
    edges = [f_lo * (f_hi / f_lo) ** (i / n_subbands) for i in range(n_subbands + 1)]
    a, b = edges[subband], edges[subband + 1]
    k = lambda f: RESONATOR_MASS_KG * (2 * math.pi * f) ** 2
    c_lo = 2 * 0.03 * math.sqrt(k(a) * RESONATOR_MASS_KG)
    c_hi = 2 * 0.08 * math.sqrt(k(b) * RESONATOR_MASS_KG)
    return {"resonator.stiffness": {"loguniform": [k(a), k(b)]},
            "resonator.damping": {"loguniform": [c_lo, c_hi]}}


def _toml_value(v):
    if hasattr(v, "item"):  # a NumPy scalar
        v = v.item()
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, str):
        return '"' + v + '"'
    return repr(v)


def write_bearing_file(setup, path: Path):
    path.write_text("".join(f"{k} = {_toml_value(v)}\n" for k, v in setup.geometry.items()))
    return path


def duration_s(setup, revs, skip_s):
    """A whole number of samples covering skip_s + revs revolutions."""
    n = math.ceil((skip_s + revs / setup.shaft_hz) * setup.fs_hz)
    return n / setup.fs_hz


def write_plan(setup, path: Path, *, subband, runs_per_class, revs, skip_s, seed, noise_rms,
               extra_top=None, extra_set=None, extra_vary=None, drop_vary=()):
    """extra_top / extra_set / extra_vary: keys added to the plan's top level, [set] and [vary]
    (the rig's variables, randomize = "field"); drop_vary: baseline ranges left out."""
    path.parent.mkdir(parents=True, exist_ok=True)
    bearing = write_bearing_file(setup, path.with_name(path.stem + "-bearing.toml"))
    vary = {"case": CASES}
    vary.update({k: v for k, v in BASELINE_RANGES.items() if k not in drop_vary})
    vary.update({k: v for k, v in resonator_ranges(setup.fs_hz, subband).items() if k not in drop_vary})
    vary["fault.ball"] = {"choice": list(range(1, setup.geometry["bearing.n_balls"] + 1))}
    if noise_rms is not None:  # None: the plan's randomize = "field" draws the sensor floor
        vary["sensor.noise_rms"] = {"loguniform": list(noise_rms)}
    vary.update(extra_vary or {})
    top = {"duration": duration_s(setup, revs, skip_s), "sample_rate": int(setup.fs_hz) if setup.fs_hz == int(setup.fs_hz) else setup.fs_hz,
           "outputs": ["sensor.ay"], "dtype": "float32", "seed": seed, "draws": runs_per_class,
           "bearing": str(bearing.resolve())}
    top.update(extra_top or {})
    lines = [f"# {setup.key}: made by examples/sim2real/plans.py"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in top.items()]
    lines += ["", "[set]", f'"shaft.speed" = "{setup.shaft_hz!r}Hz"']
    lines += [f'"{k}" = {_toml_value(v)}' for k, v in (extra_set or {}).items()]
    lines += ["", "[vary]"] + [f'{k if k == "case" else chr(34) + k + chr(34)} = {_toml_value(v)}'
                                for k, v in vary.items()]
    path.write_text("\n".join(lines) + "\n")
    return path
