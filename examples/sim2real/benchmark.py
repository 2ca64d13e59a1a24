#!/usr/bin/env python3
"""The sim-to-real benchmark: classifiers trained only on `bearing sweep` runs, tested on the
real recordings.

    python examples/sim2real/benchmark.py --full            # every set-up, the full sizes
    python examples/sim2real/benchmark.py --runs-per-class 12 --setups MFPT,CWRU-DE-12k

For every set-up of the recordings (data set, bearing, sampling rate, shaft speed; setups.py) a
training set is simulated with that geometry, speed and rate (plans.py), cut into windows of a
fixed number of shaft revolutions, turned into envelope-spectrum features on an order axis
(features.py) and used to train a scikit-learn classifier whose kind and hyper-parameters are
chosen by cross-validation over simulated runs alone, folds split by the sensor-resonance band
(so the score is for a resonance the classifier has not seen). Only then are the recordings read:
each recording is called by the mean class probability of its windows. A domain classifier,
trained to tell simulated from real windows of healthy bearings, gives the AUC.

Nothing of the real recordings but their sidecars' geometry, speed and sampling rate enters the
training; their labels are read in `score` only. See docs/sim2real.md."""

import argparse
import csv
import os
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")  # 2 cores shared: no thread pools fighting
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from features import feature_names, spectral_shape, window_features, windows  # noqa: E402
from plans import RESONATOR_SUBBANDS, write_plan  # noqa: E402
from setups import load_setups  # noqa: E402
import variants as variants_mod  # noqa: E402
import models  # noqa: E402
import report  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SKIP_S = 0.1  # the model's start-up transient (the analysis skips 0.05 s)

FULL = dict(runs_per_class=30, revs=12, hop_revs=6)  # run.sh; the docs' field figures
QUICK = dict(runs_per_class=12, revs=12, hop_revs=6)


def default_recordings():
    env = os.environ.get("BEARING_RECORDINGS")
    return Path(env) if env else ROOT.parent / "shared" / "data" / "recordings"


def default_bearing():
    env = os.environ.get("BEARING_EXE")
    return Path(env) if env else ROOT / "target" / "release" / "bearing"


def simulate_setup(setup, variant, args, workdir: Path):
    """Runs the set-up's sweeps; returns features, labels, run groups and resonance sub-bands."""
    X, D, y, group, sub = [], [], [], [], []
    for sb in range(RESONATOR_SUBBANDS):
        per_class = max(1, -(-args.runs_per_class // RESONATOR_SUBBANDS))
        plan = workdir / setup.key / variant.name / f"plan-{sb}.toml"
        write_plan(setup, plan, subband=sb, runs_per_class=per_class, revs=args.revs, skip_s=SKIP_S,
                   seed=args.seed * 1000 + sb, noise_rms=variant.noise_rms,
                   extra_top=variant.top(setup), extra_set=variant.set(setup),
                   extra_vary=variant.vary(setup), drop_vary=variant.drop_vary)
        out = plan.with_name(f"data-{sb}")
        cmd = [str(args.bearing), "sweep", str(plan), "--out", str(out), "--jobs", str(args.jobs),
               "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"sim2real: {' '.join(cmd)} failed: {r.stderr.strip()}")
        with open(out / "runs.csv", newline="") as fh:
            rows = [row for row in csv.DictReader(fh) if row["status"] == "ok"]
        for row in rows:
            x = np.load(out / row["signal"])[:, 0].astype(np.float64)
            w = windows(x, setup.fs_hz, setup.shaft_hz, args.revs, args.revs, skip_s=SKIP_S)[0]
            X.append(window_features(w, setup.fs_hz, setup.shaft_hz, setup.orders))
            D.append(spectral_shape(w, setup.fs_hz))
            y.append(row["label"])
            group.append(f"{setup.key}/{variant.name}/{sb}/{row['run_id']}")
            sub.append(sb)
    return np.array(X), np.array(D), np.array(y), np.array(group), np.array(sub)


def real_setup(setup, args):
    """The recordings' windows: features and spectral shapes, one list per recording."""
    recs = []
    for rec in setup.recordings:
        x = rec.samples()
        ws = windows(x, rec.fs_hz, rec.shaft_hz, args.revs, args.hop_revs)
        recs.append({"name": rec.name, "label": rec.label,
                     "X": np.array([window_features(w, rec.fs_hz, rec.shaft_hz, setup.orders) for w in ws]),
                     "D": np.array([spectral_shape(w, rec.fs_hz) for w in ws])})
    return recs


def run_variant(setups, variant, args, workdir):
    sims = {}
    t0 = time.time()
    for s in setups:
        sims[s.key] = simulate_setup(s, variant, args, workdir)
        print(f"sim2real: {variant.name}: {s.key}: {len(sims[s.key][2])} simulated runs "
              f"({time.time() - t0:.0f} s)", file=sys.stderr)
    return sims


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--full", action="store_true", help="every set-up, full sizes, every variant")
    p.add_argument("--recordings", type=Path, default=default_recordings())
    p.add_argument("--bearing", type=Path, default=default_bearing(), help="the bearing CLI")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "sim2real")
    p.add_argument("--setups", help="comma-separated prefixes of set-up keys (default: all)")
    p.add_argument("--runs-per-class", type=int, help="simulated runs per class and set-up [12; --full 30]")
    p.add_argument("--revs", type=float, help="window length, shaft revolutions [12]")
    p.add_argument("--hop-revs", type=float, help="hop between a recording's windows, revolutions [6]")
    p.add_argument("--variants", help=f"comma-separated, of {', '.join(variants_mod.NAMES)} "
                   "[today; --full: every one the binary supports]")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--models", default=",".join(models.DEFAULT), help="candidate classifiers")
    args = p.parse_args(argv)
    for k, v in (FULL if args.full else QUICK).items():
        if getattr(args, k) is None:
            setattr(args, k, v)
    if not args.bearing.exists():
        raise SystemExit(f"sim2real: the bearing CLI {args.bearing} does not exist (cargo build --release, or --bearing)")
    if args.variants is None:
        args.variants = ",".join(variants_mod.available(args.bearing)) if args.full else "today"
    setups = load_setups(args.recordings)
    if args.setups:
        want = args.setups.split(",")
        setups = [s for s in setups if any(s.key.startswith(w) for w in want)]
        if not setups:
            raise SystemExit(f"sim2real: no set-up matches --setups {args.setups}")
    args.out.mkdir(parents=True, exist_ok=True)
    work = args.out / "work"
    names = feature_names()
    t0 = time.time()
    # the recordings are read after every simulation and model choice that could look at them
    results = {"setups": [s.key for s in setups], "features": len(names),
               "config": {k: getattr(args, k) for k in ("runs_per_class", "revs", "hop_revs", "seed")},
               "variants": {}}
    sims_by_variant = {v: run_variant(setups, variants_mod.get(v), args, work) for v in args.variants.split(",")}
    choice = {v: models.select(sims, args.models.split(","), args.seed, log=lambda m: print(f"sim2real: {v}: {m}", file=sys.stderr)) for v, sims in sims_by_variant.items()}
    real = {s.key: real_setup(s, args) for s in setups}
    for v, sims in sims_by_variant.items():
        results["variants"][v] = models.score(setups, sims, real, choice[v], args.seed)
        results["variants"][v]["description"] = variants_mod.get(v).description
    results["wall_s"] = round(time.time() - t0, 1)
    report.write(results, args.out)
    print(report.summary(results))
    return results


if __name__ == "__main__":
    main()
