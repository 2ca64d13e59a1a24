"""The real recordings and the rig set-ups they come from.

A set-up is one machine configuration: the data set and channel (CWRU drive end / fan end, MFPT,
HIT-SM MFS), the bearing, the sampling rate and the shaft speed (records within 1 % of each other
share a set-up). Every recording's sidecar gives these; only they, never the label, choose what
is simulated. The label is read here only to score the classifier at the end."""

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

INCH_M = 0.0254
SPEED_CLUSTER_REL = 0.01  # records whose shaft speeds differ by less than this share a set-up

# the sidecars' labels -> the sweep's class names (runs.csv `label`)
LABELS = {"normal": "healthy", "outer": "outer_race", "inner": "inner_race", "ball": "ball"}
CLASSES = ["healthy", "outer_race", "inner_race", "ball"]


@dataclass
class Recording:
    name: str
    csv: Path
    fs_hz: float
    shaft_hz: float
    label: str  # one of CLASSES; used for scoring only
    family: str  # data set and channel: CWRU-DE, CWRU-FE, MFPT, HITMFS
    designation: str
    n_balls: int
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float

    def samples(self):
        return np.loadtxt(self.csv, dtype=np.float64)


@dataclass
class Setup:
    key: str
    family: str
    fs_hz: float
    shaft_hz: float  # mean over its recordings
    geometry: dict  # bearing.* in SI, as a --bearing file takes it
    orders: dict  # fault frequencies in orders of shaft speed (kinematic, no slip)
    recordings: list = field(default_factory=list)


def family_of(name):
    if name.startswith("MFPT"):
        return "MFPT"
    if name.startswith("HITMFS"):
        return "HITMFS"
    return "CWRU-" + ("FE" if "_FE" in name else "DE")


def read_recording(sidecar: Path) -> Recording:
    d = json.loads(sidecar.read_text())
    b = d["bearing"]
    n = b.get("n_balls", b.get("n_rollers"))
    db = b.get("ball_diameter_in", b.get("roller_diameter_in"))
    return Recording(
        name=d["name"], csv=sidecar.with_name(d["samples_file"]), fs_hz=float(d["fs_hz"]),
        shaft_hz=float(d["shaft_hz"]), label=LABELS[d["label"]], family=family_of(d["name"]),
        designation=b["designation"], n_balls=int(n), ball_diameter_m=db * INCH_M,
        pitch_diameter_m=b["pitch_diameter_in"] * INCH_M,
        contact_angle_rad=np.deg2rad(b.get("contact_angle_deg", 0.0)))


def kinematic_orders(n_balls, ball_d, pitch_d, contact_angle):
    """Fault frequencies per shaft revolution (outer race fixed, no slip)."""
    r = ball_d / pitch_d * np.cos(contact_angle)
    ftf = 0.5 * (1 - r)
    return {"FTF": ftf, "BPFO": n_balls * ftf, "BPFI": n_balls * 0.5 * (1 + r),
            "BSF2": pitch_d / ball_d * (1 - r * r)}  # 2 x ball spin: a ball spall meets both races


def group_setups(recordings):
    by_machine = {}
    for r in sorted(recordings, key=lambda r: (r.family, r.designation, r.fs_hz, r.shaft_hz)):
        by_machine.setdefault((r.family, r.designation, r.fs_hz), []).append(r)
    setups = []
    for (family, _, fs), recs in by_machine.items():
        clusters = []
        for r in recs:  # sorted by speed
            if clusters and r.shaft_hz <= clusters[-1][0].shaft_hz * (1 + SPEED_CLUSTER_REL):
                clusters[-1].append(r)
            else:
                clusters.append([r])
        for c in clusters:
            r0 = c[0]
            shaft = float(np.mean([r.shaft_hz for r in c]))
            geometry = {"bearing.n_balls": r0.n_balls, "bearing.ball_diameter": r0.ball_diameter_m,
                        "bearing.pitch_diameter": r0.pitch_diameter_m,
                        "bearing.contact_angle": r0.contact_angle_rad}
            key = f"{family}-{fs / 1000:g}k-{shaft * 60:.0f}rpm"
            setups.append(Setup(key=key, family=family, fs_hz=fs, shaft_hz=shaft, geometry=geometry,
                                orders=kinematic_orders(r0.n_balls, r0.ball_diameter_m,
                                                        r0.pitch_diameter_m, r0.contact_angle_rad),
                                recordings=c))
    return setups


def load_setups(recordings_dir: Path):
    recs = [read_recording(p) for p in sorted(Path(recordings_dir).glob("*.json"))]
    if not recs:
        raise SystemExit(f"sim2real: no recording sidecars (*.json) in {recordings_dir}")
    return group_setups(recs)
