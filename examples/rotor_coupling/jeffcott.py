"""A Jeffcott rotor on two BearingElement FMUs: a disk with an unbalance at the middle of a flexible
massless shaft, the journals at its ends each carried by one bearing (two FMU instances), gravity
along +y (the bearings' default load direction, load.angle = pi/2). Co-simulated with the
stiffness-corrected coupling of cosim.py; optionally a run-up (shaft.speed changing in time).

    python examples/rotor_coupling/jeffcott.py --duration 0.5 --out-dir out/rotor_results
    python examples/rotor_coupling/jeffcott.py --speed-profile ramp:10:40:1.5 --out-dir out/rotor_results

The speed profile is written as for `bearing simulate --speed-profile`: `constant` (at --speed-hz)
or `ramp:F0_HZ:F1_HZ:T_S`; the older `--run-up F0_HZ:F1_HZ:T_S` is still accepted (deprecated).
Progress and what was written go to stderr/stdout as the run goes (about 30 s a simulated second).

Writes jeffcott_<tag>.csv (time, disk and journal displacements, bearing forces, sensor.ay of both
bearings), and with matplotlib installed plots: the orbit/time signals, and for a run-up the
envelope spectrogram (fault lines rising with speed) and the order-domain envelope spectrum (the
envelope resampled by shaft angle: the lines stand still at their orders).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim import FMU_DIR, BearingInstance, Fmu, LinearHost, cosimulate  # noqa: E402
import orders  # noqa: E402

G = 9.81
FS = 51200.0


class Jeffcott:
    """DOFs q = [x_d, y_d, x_a, y_a, x_b, y_b]: disk, journal A, journal B.

    The shaft's midspan stiffness k_s acts on the disk's deflection from the chord of the journals,
    u = x_d - (x_a + x_b)/2, so K = k_s * w w^T per direction with w = (1, -1/2, -1/2); damping
    c = beta K (shaft material) + c_d on the disk (air). Loads: the weights along +y and the
    rotating unbalance m_u e (w^2 (cos th, sin th) + w' (-sin th, cos th)) on the disk."""

    def __init__(self, disk_mass=8.0, journal_mass=0.5, shaft_stiffness=None, critical_hz=32.0,
                 beta=2.0e-5, disk_damping=20.0, unbalance=2.0e-5, speed=None):
        self.md, self.mj = disk_mass, journal_mass
        self.ks = shaft_stiffness if shaft_stiffness else disk_mass * (2 * np.pi * critical_hz) ** 2
        self.unbalance = unbalance
        self.speed = speed  # Speed profile: .omega(t), .angle(t), .alpha(t)
        w = np.array([1.0, -0.5, -0.5])
        K3 = self.ks * np.outer(w, w)
        M = np.diag([disk_mass, disk_mass, journal_mass, journal_mass, journal_mass, journal_mass])
        K = np.zeros((6, 6))
        for d in (0, 1):  # x and y blocks on the interleaved DOFs
            idx = [d, 2 + d, 4 + d]
            K[np.ix_(idx, idx)] = K3
        C = beta * K
        C[0, 0] += disk_damping
        C[1, 1] += disk_damping
        self.host = LinearHost(M=M, C=C, K=K, journals=[(2, 3), (4, 5)], force=self.force,
                               names=["disk.x", "disk.y", "journalA.x", "journalA.y", "journalB.x", "journalB.y"])

    def weights(self):
        return np.array([0.0, self.md * G, 0.0, self.mj * G, 0.0, self.mj * G])

    def force(self, t):
        f = self.weights()
        if self.speed is not None and self.unbalance:
            th, w, a = self.speed.angle(t), self.speed.omega(t), self.speed.alpha(t)
            f[0] += self.unbalance * (w * w * np.cos(th) - a * np.sin(th))
            f[1] += self.unbalance * (w * w * np.sin(th) + a * np.cos(th))
        return f


class Ramp:
    """Shaft speed ramp from f0 to f1 Hz over [0, T], constant after."""

    def __init__(self, f0, f1=None, T=1.0):
        self.w0, self.w1, self.T = 2 * np.pi * f0, 2 * np.pi * (f0 if f1 is None else f1), T
        self.a = (self.w1 - self.w0) / T

    def omega(self, t):
        return self.w0 + self.a * min(t, self.T)

    def alpha(self, t):
        return self.a if t < self.T else 0.0

    def angle(self, t):
        tt = min(t, self.T)
        return self.w0 * tt + 0.5 * self.a * tt * tt + self.w1 * max(0.0, t - self.T)


def equilibrium(rotor: Jeffcott, element: Fmu, params, speed0, iterations=30, tol=1e-13):
    """Static equilibrium of the rotor on its bearings (weights only): Newton's method on
    K q = W + S^T f(S q), each bearing force from a fresh BearingElement initialised at the journal
    position (housing and resonator then in equilibrium with it, docs/interface.md); the Jacobian uses
    the directional derivatives in series with the housing spring."""
    host = rotor.host
    S = np.zeros((4, 6))
    for b, (ix, iy) in enumerate(host.journals):
        S[2 * b, ix] = S[2 * b + 1, iy] = 1.0
    W = rotor.weights()
    # start: the journals sit 2 um into the load direction, the disk sags on the shaft
    q = np.zeros(6)
    q[[3, 5]] = 2.0e-6
    q[1] = q[3] + W[1] / rotor.ks
    k_o = params.get("outer.stiffness", 3.13e8)
    for _ in range(iterations):
        f = np.empty(4)
        Kb = np.zeros((4, 4))
        for b in range(2):
            x = S[2 * b:2 * b + 2] @ q
            br = BearingInstance(element, params, journal0=x, speed0=speed0)
            f[2 * b:2 * b + 2] = br.force()
            kc = -br.stiffness()  # contact tangent stiffness (housing fixed)
            br.close()
            # in series with the housing spring: the housing follows in a static problem
            Kb[2 * b:2 * b + 2, 2 * b:2 * b + 2] = -np.linalg.solve(np.eye(2) + kc / k_o, kc)
        R = host.K @ q - W - S.T @ f
        J = host.K - S.T @ Kb @ S
        dq = np.linalg.solve(J, -R)
        q = q + dq
        if np.max(np.abs(dq)) < tol:
            break
    return q


def run(args):
    element = Fmu(Path(args.fmu_dir) / "BearingElement.fmu")
    params = {"slip.amplitude": args.slip, "sensor.noise_rms": args.noise}
    if args.fault != "healthy":
        loc = {"outer": 1, "inner": 2, "ball": 3}[args.fault]
        params.update({"fault.location": loc, "fault.width": args.fault_width, "fault.depth": args.fault_depth})
    ramp = speed_profile(args)
    speed = Ramp(*ramp) if ramp else Ramp(args.speed_hz)
    rotor = Jeffcott(unbalance=args.unbalance, critical_hz=args.critical_hz, speed=speed)
    say("static equilibrium of the rotor on its bearings (Newton) ...")
    q0 = equilibrium(rotor, element, params, speed.omega(0.0))
    print(f"static equilibrium: disk y {q0[1]:.4e} m, journals y {q0[3]:.4e} / {q0[5]:.4e} m")
    bearings = [BearingInstance(element, {**params, "slip.seed": k, "sensor.noise_seed": k},
                                journal0=q0[[2 * k + 2, 2 * k + 3]], speed0=speed.omega(0.0))
                for k in range(2)]
    h = 1.0 / FS
    start = time.monotonic()
    last = [-1e9]

    def progress(t, t_end):
        # a line at the start, at the end, and about every 3 s of wall time in between
        now = time.monotonic()
        if t == 0 or t >= t_end - h / 2 or now - last[0] >= 3:
            last[0] = now
            say(f"co-simulating ({args.scheme} coupling, 2 BearingElements): t = {t:.3f} of {t_end:g} s "
                f"({100 * t / t_end:.0f} %, {now - start:.0f} s elapsed)")

    res = cosimulate(rotor.host, bearings, np.concatenate([q0, np.zeros(6)]), args.duration, h,
                     args.scheme, speed=speed.omega if ramp else None,
                     record=("sensor.ay", "freq.bpfo", "freq.bpfi"), progress=progress)
    for br in bearings:
        br.close()
    element.close()
    tag = args.tag or ("runup" if ramp else "steady")
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cols = {"time": res.time}
    for i, n in enumerate(rotor.host.names):
        cols[n] = res.q[:, i]
    for b, ab in enumerate("AB"):
        cols[f"bearing{ab}.fx"] = res.forces[:, 2 * b]
        cols[f"bearing{ab}.fy"] = res.forces[:, 2 * b + 1]
        cols[f"bearing{ab}.sensor.ay"] = res.outputs[b]["sensor.ay"]
        cols[f"bearing{ab}.freq.bpfo"] = res.outputs[b]["freq.bpfo"]
        cols[f"bearing{ab}.freq.bpfi"] = res.outputs[b]["freq.bpfi"]
    cols["shaft.speed"] = np.array([speed.omega(t) for t in res.time])
    cols["shaft.angle"] = np.array([speed.angle(t) for t in res.time])
    csv = out / f"jeffcott_{tag}.csv"
    np.savetxt(csv, np.column_stack(list(cols.values())), delimiter=",", header=",".join(cols), comments="")
    print(f"wrote {csv}")
    say("envelope spectrogram and order spectrum ...")
    summary = orders.analyse(cols, fs=FS, out=out, tag=tag, fault=args.fault, plot=not args.no_plot)
    return cols, summary


def say(message):
    print(f"jeffcott: {message}", file=sys.stderr, flush=True)


def speed_profile(args):
    """(f0_hz, f1_hz, t_s) of the ramp, or None for a constant speed; a bad profile ends the run
    with one line."""
    text = args.speed_profile
    if args.run_up:
        say(f"--run-up is deprecated: use --speed-profile ramp:{args.run_up}")
        if text != "constant":
            sys.exit(f"jeffcott: --run-up and --speed-profile {text} both set the speed: give one")
        text = f"ramp:{args.run_up}"
    if text == "constant":
        return None
    try:
        f0, f1, t = (float(v) for v in text.removeprefix("ramp:").split(":"))
        if not text.startswith("ramp:") or not t > 0:
            raise ValueError
    except ValueError:
        sys.exit(f"jeffcott: --speed-profile {text!r} is invalid: use constant or ramp:F0_HZ:F1_HZ:T_S (T_S > 0)")
    return f0, f1, t


def main_parser():
    ap = argparse.ArgumentParser(description="Jeffcott rotor on two BearingElement FMUs")
    ap.add_argument("--duration", type=float, default=0.5)
    ap.add_argument("--speed-hz", type=float, default=25.0, help="constant shaft speed in Hz (with --speed-profile constant)")
    ap.add_argument("--speed-profile", default="constant",
                    help="constant, or ramp:F0_HZ:F1_HZ:T_S: shaft speed linear from F0 to F1 Hz over T_S s, then held "
                         "(the syntax of bearing simulate --speed-profile)")
    ap.add_argument("--run-up", help="deprecated: F0_HZ:F1_HZ:T_S, the same as --speed-profile ramp:F0_HZ:F1_HZ:T_S")
    ap.add_argument("--critical-hz", type=float, default=32.0, help="disk-on-shaft critical speed (rigid bearings)")
    ap.add_argument("--unbalance", type=float, default=2.0e-5, help="m_u e of the disk, kg m")
    ap.add_argument("--fault", default="outer", choices=["healthy", "outer", "inner", "ball"])
    ap.add_argument("--fault-width", type=float, default=1.0e-3)
    ap.add_argument("--fault-depth", type=float, default=0.75e-3)
    ap.add_argument("--slip", type=float, default=0.01, help="slip.amplitude, rad")
    ap.add_argument("--noise", type=float, default=0.0, help="sensor.noise_rms, m/s^2")
    ap.add_argument("--scheme", default="corrected", choices=["jacobi", "gauss-seidel", "corrected"])
    ap.add_argument("--fmu-dir", default=str(FMU_DIR))
    ap.add_argument("--out-dir", default="out/rotor_results", help="where to write (default out/rotor_results, ignored by git)")
    ap.add_argument("--tag")
    ap.add_argument("--no-plot", action="store_true")
    return ap


def main(argv=None):
    run(main_parser().parse_args(argv))


if __name__ == "__main__":
    main()
