"""Wall time of a 10 s simulation: bearing_fmu.simulate against `bearing simulate` (the CLI
writing its CSV to /dev/null), alternated, best and median of ROUNDS each.

    python python/bearing-fmu/bench/simulate_vs_cli.py [--cli target/release/bearing] [--rounds 7]

Run it with the interpreter of a venv that has the wheel installed. Both do the same work: the
same RunSpec stepped 512 000 times with the sensor computed at each step; the CLI also formats
and writes the CSV, the package fills two float64 arrays."""

import argparse
import statistics
import subprocess
import time
from pathlib import Path

import bearing_fmu as bf

ROOT = Path(__file__).resolve().parents[3]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "bearing"))
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--case", default="OR3")
    ap.add_argument("--duration", type=float, default=10.0)
    a = ap.parse_args()
    cmd = [a.cli, "simulate", "--case", a.case, "--duration", str(a.duration),
           "--outputs", "sensor.ay", "--out", "/dev/null", "--quiet"]
    cli_s, pkg_s = [], []
    bf.simulate(case=a.case, duration=0.1)  # the import and first call out of the figures
    for _ in range(a.rounds):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True)
        cli_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        bf.simulate(case=a.case, duration=a.duration, outputs=["sensor.ay"])
        pkg_s.append(time.perf_counter() - t0)
    best = min(pkg_s) / min(cli_s)
    med = statistics.median(pkg_s) / statistics.median(cli_s)
    print(f"{a.case}, {a.duration:g} s at 51.2 kHz, sensor.ay, {a.rounds} rounds alternated")
    print(f"  bearing simulate (CSV to /dev/null): best {min(cli_s):.3f} s, median {statistics.median(cli_s):.3f} s")
    print(f"  bearing_fmu.simulate (arrays):       best {min(pkg_s):.3f} s, median {statistics.median(pkg_s):.3f} s")
    print(f"  package / CLI: best {best:.3f}, median {med:.3f}")


if __name__ == "__main__":
    main()
