"""bearing simulate against the C/SUNDIALS peer and the SciPy reference model, in one run.

    python benches/c_peer.py --peer DIR [--rounds 7] [--bearing target/release/bearing]
                             [--bearing-before OTHER/bearing]

DIR holds the peer (peer.c and its SUNDIALS build: see its README; the lead's checkout has it
at ../shared/benchmarks/c_peer, also read from $BEARING_C_PEER). The peer is compiled into
target/c_peer (gcc -O3 -march=native, as its README says) when missing or older than peer.c.

The case is the peer's: OR3, slip 0, 25 Hz, 50 N, 1 s sampled at 51.2 kHz, sensor.ay. Each
round runs every contender once as a whole process, in turn, and reads its CPU time (user +
system) from os.wait4; the figures are medians over the rounds, and only their ratios mean
anything on a shared machine. Accuracy first: each contender's a_ry against one tight run of
bearing simulate (rtol 1e-10) over t >= 0.05 s, the relative RMS difference the peer's README
calls equal accuracy (3.1e-4 for the peer's settings, 3.0e-4 for bearing simulate's defaults).
bearing simulate runs twice per round, writing CSV and writing `--out .npy` (binary float64, as
the peer writes; the same values, checked): the CSV's text formatting is a fifth of its work.
The SciPy reference model (tests/python/reference_model.py, DOP853 at bearing's default
tolerances, OR3 with its default slip) runs 0.05 s and 0.15 s per round: the difference is its
cost per simulated second; --no-scipy leaves it out. --bearing-before runs a second build of
bearing simulate (CSV) in the same rounds, to compare two builds within one run; its CSV must
be byte-equal to the first's. --exponential adds bearing simulate with solver.method =
exponential (CSV and .npy) at the loosest of EXPONENTIAL_RTOLS whose a_ry error is at most the
peer's (one run of each, before the rounds), so that it is timed at the peer's accuracy.
"""
import argparse
import os
import shlex
import statistics
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEER_ARGS = "--rtol 3e-7 --atol-x 3e-13 --atol-v 3e-9"
FS = 51200.0
# The SciPy model's durations (s): their difference is its cost per simulated second without
# the interpreter's and NumPy's start-up, which a 0.1 s run scaled to 1 s counts ten times.
SCIPY_DURATIONS = (0.05, 0.15)
# --exponential: the tolerances tried for solver.method = exponential, loosest first.
EXPONENTIAL_RTOLS = (3e-6, 2e-6, 1.5e-6, 1e-6, 7e-7, 5e-7, 3e-7, 2e-7, 1e-7)


def build_peer(peer_dir):
    exe = os.path.join(ROOT, "target", "c_peer")
    src = os.path.join(peer_dir, "peer.c")
    if os.path.exists(exe) and os.path.getmtime(exe) >= os.path.getmtime(src):
        return exe
    lib = os.path.join(peer_dir, "sundials-6.4.1", "lib")
    cmd = ["gcc", "-std=c11", "-O3", "-march=native",
           "-I" + os.path.join(peer_dir, "sundials-6.4.1", "include"), "-o", exe, src]
    cmd += [os.path.join(lib, f"libsundials_{n}.a") for n in ("arkode", "nvecserial", "generic")]
    subprocess.run(cmd + ["-lm"], check=True)
    return exe


def cpu_of(argv):
    """Runs argv to completion; its CPU seconds (user + system)."""
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    text = p.stdout.read().decode()
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{argv[0]} failed: {text}")
    return usage.ru_utime + usage.ru_stime


def csv_signal(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, usecols=1)


def relative_rms(a, reference):
    n = min(len(a), len(reference))
    skip = int(0.05 * FS)
    a, b = a[skip:n], reference[skip:n]
    return float(np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2)))


def exponential_at_accuracy(base, tight, target, out):
    """The loosest rtol of EXPONENTIAL_RTOLS at which bearing simulate's solver.method =
    exponential has an a_ry error at most `target`: (its --set arguments, rtol, error)."""
    for rtol in EXPONENTIAL_RTOLS:
        sets = ["--set", "solver.method=exponential", "--set", f"solver.rel_tol={rtol:g}"]
        subprocess.run(base + sets + ["--out", out("exp-search.csv")], check=True)
        err = relative_rms(csv_signal(out("exp-search.csv")), tight)
        if err <= target:
            return sets, rtol, err
    sys.exit(f"solver.method = exponential misses the peer's accuracy {target:.2e} at every rtol")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--peer", default=os.environ.get("BEARING_C_PEER"))
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--bearing", default=os.path.join(ROOT, "target", "release", "bearing"))
    ap.add_argument("--bearing-before", default=None,
                    help="another build of bearing, alternated in the same rounds (CSV)")
    ap.add_argument("--python", default=os.environ.get("BEARING_PYTHON") or sys.executable)
    ap.add_argument("--no-scipy", action="store_true")
    ap.add_argument("--set", action="append", default=[],
                    help="extra --set NAME=VALUE for bearing simulate (e.g. a solver scheme)")
    ap.add_argument("--exponential", action="store_true",
                    help="also time solver.method = exponential at the peer's accuracy")
    a = ap.parse_args()
    if not a.peer:
        sys.exit("give --peer DIR (or $BEARING_C_PEER): the C peer's folder")
    peer = build_peer(a.peer)
    tmp = tempfile.mkdtemp(prefix="bearing-c-peer-")
    out = lambda name: os.path.join(tmp, name)
    sets = [x for s in a.set for x in ("--set", s)]
    base = [a.bearing, "simulate", "--case", "OR3", "--set", "slip.amplitude=0",
            "--duration", "1", "--outputs", "sensor.ay", "--quiet"]
    rust = base + sets + ["--out"]
    contenders = {
        "c_peer": [peer, *shlex.split(PEER_ARGS), "--out", out("peer.f64")],
        "bearing": rust + [out("rust.csv")],
        # the same run written as binary float64, as the peer writes (no text to format)
        "bearing .npy": rust + [out("rust.npy")],
    }
    if a.bearing_before:
        contenders["bearing before"] = [a.bearing_before, *rust[1:], out("before.csv")]
    if not a.no_scipy:
        for d in SCIPY_DURATIONS:
            contenders[f"scipy {d} s"] = [
                a.python, os.path.join(ROOT, "tests", "python", "reference_model.py"),
                "--case", "OR3", "--duration", str(d), "--rtol", "5e-7", "--atol-pos", "5e-13",
                "--atol-vel", "5e-9", "--out", out("scipy.csv")]

    # the reference: the default scheme, tight (whatever --set gives the contender)
    subprocess.run(base + ["--set", "solver.rel_tol=1e-10", "--out", out("tight.csv")],
                   check=True)
    tight = csv_signal(out("tight.csv"))
    if a.exponential:
        subprocess.run(contenders["c_peer"], check=True, stdout=subprocess.DEVNULL)
        target = relative_rms(np.fromfile(out("peer.f64"), dtype="<f8"), tight)
        exp_sets, exp_rtol, _ = exponential_at_accuracy(base, tight, target, out)
        contenders["bearing exp"] = base + exp_sets + ["--out", out("exp.csv")]
        contenders["bearing exp .npy"] = base + exp_sets + ["--out", out("exp.npy")]
    cpu = {name: [] for name in contenders}
    for _ in range(a.rounds):
        for name, argv in contenders.items():
            cpu[name].append(cpu_of(argv))
    err_peer = relative_rms(np.fromfile(out("peer.f64"), dtype="<f8"), tight)
    err_rust = relative_rms(csv_signal(out("rust.csv")), tight)
    npy = np.load(out("rust.npy"))
    assert np.array_equal(npy[:, 1], csv_signal(out("rust.csv"))), ".npy and CSV differ"
    if a.bearing_before:
        with open(out("before.csv"), "rb") as f, open(out("rust.csv"), "rb") as g:
            assert f.read() == g.read(), "the two builds' CSVs differ"
    med = {name: statistics.median(v) for name, v in cpu.items()}
    print(f"OR3, slip 0, 1 s at 51.2 kHz; {a.rounds} alternating rounds, CPU time medians")
    print(f"  c_peer  {med['c_peer'] * 1e3:8.1f} ms   a_ry error vs rtol 1e-10: {err_peer:.2e}")
    print(f"  bearing {med['bearing'] * 1e3:8.1f} ms   a_ry error vs rtol 1e-10: {err_rust:.2e}")
    print(f"  bearing {med['bearing .npy'] * 1e3:8.1f} ms   the same run, --out .npy (same values)")
    print(f"  c_peer / bearing = {med['c_peer'] / med['bearing']:.2f} (CSV),"
          f" {med['c_peer'] / med['bearing .npy']:.2f} (.npy)")
    if a.bearing_before:
        print(f"  bearing {med['bearing before'] * 1e3:8.1f} ms   --bearing-before (CSV, the same bytes):"
              f" c_peer / it = {med['c_peer'] / med['bearing before']:.2f}")
    if a.exponential:
        err_exp = relative_rms(csv_signal(out("exp.csv")), tight)
        assert np.array_equal(np.load(out("exp.npy"))[:, 1], csv_signal(out("exp.csv")))
        print(f"  bearing {med['bearing exp'] * 1e3:8.1f} ms   solver.method = exponential, rtol"
              f" {exp_rtol:g} (the loosest at the peer's accuracy): a_ry error {err_exp:.2e}")
        print(f"  bearing {med['bearing exp .npy'] * 1e3:8.1f} ms   the same, --out .npy")
        print(f"  c_peer / bearing exponential = {med['c_peer'] / med['bearing exp']:.2f} (CSV),"
              f" {med['c_peer'] / med['bearing exp .npy']:.2f} (.npy)")
    if not a.no_scipy:
        short, long = (med[f"scipy {d} s"] for d in SCIPY_DURATIONS)
        span = SCIPY_DURATIONS[1] - SCIPY_DURATIONS[0]
        marginal = (long - short) / span
        whole = long / SCIPY_DURATIONS[1]
        print(f"  SciPy reference model: {marginal:.2f} s CPU per simulated second (the difference"
              f" of its {SCIPY_DURATIONS} s runs), {whole:.2f} s with its start-up"
              f" ({SCIPY_DURATIONS[1]} s run scaled)")
        print(f"  scipy / bearing = {marginal / med['bearing']:.0f} (per simulated second),"
              f" {whole / med['bearing']:.0f} (start-up included)")
    for f in os.listdir(tmp):
        os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)


if __name__ == "__main__":
    main()
