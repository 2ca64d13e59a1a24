"""The checks and studies of the ROSS rotor on BearingElement FMUs (RESULTS.md is made from these).

    venv/bin/python examples/ross_rotor/studies.py all --out-dir examples/ross_rotor

Rotor: ROSS's ``rotor_example()`` (6 Timoshenko shaft elements of 0.25 m, 50 mm steel; disks of
32.6 kg at nodes 2 and 4), its two linear bearings (nodes 0 and 6) replaced by BearingElement FMUs:
A at node 0 with an outer-race spall in the load zone, B at node 6 healthy. ROSS's gravity (-y).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from scipy.signal import butter, sosfiltfilt

import ross_bearings as rb

import ross as rs

DISKS = (2, 4)


def example_rotor(alpha=8.0501, beta=1.0e-5):
    """ROSS's ``rotor_example()`` with the shaft material damping of ROSS's
    ``rotor_example_with_damping()`` (Rayleigh: alpha M + beta K per shaft element). Undamped, the
    finite-element shaft's kHz modes ring for ever after every spall impact; a real shaft damps them."""
    ex = rs.rotor_example()
    shaft = [rs.ShaftElement(e.L, e.idl, e.odl, material=e.material, shear_effects=True, rotary_inertia=True,
                             gyroscopic=True, alpha=alpha, beta=beta) for e in ex.shaft_elements]
    return rs.Rotor(shaft, ex.disk_elements, ex.bearing_elements)


def example_stations(slip=None):
    """Bearing A (spall) at node 0, B at node 6; slip.amplitude overridden when given."""
    stations = rb.faulty_and_healthy(0, 6)
    if slip is not None:
        for st in stations:
            st.params["slip.amplitude"] = slip
    return stations


def example_setup(fmu_dir=rb.FMU_DIR, slip=None):
    """The example rotor, its stations and the extracted BearingElement FMU."""
    return example_rotor(), example_stations(slip), rb.Fmu(Path(fmu_dir) / "BearingElement.fmu")


# ---- static equilibrium ------------------------------------------------------------------------

def static_check(rotor, stations, element, speed):
    """FMU equilibrium vs ROSS linear bearings. Tangent stiffness gives the *incremental* static
    response (what a linearisation at the load promises): +5 % weight on both models. The absolute
    sag of the journals differs by the Hertz law (Q ~ delta^1.5: tangent = 1.5 x secant stiffness)
    and the shaft's own bending (statically determinate reactions) agrees."""
    q0, f0, kc = rb.static_equilibrium(rotor, stations, element, speed)
    lin = rb.linear_reference(rotor, stations, kc)
    q_lin = rb.linear_static(lin, rotor)[: rotor.ndof]
    W = rotor.gravitational_force()
    q1, _, _ = rb.static_equilibrium(rotor, stations, element, speed, weight=1.05 * W)
    dy_fmu = (q1 - q0)[1::rotor.number_dof]
    dy_lin = 0.05 * q_lin[1::rotor.number_dof]
    ja, jb = (st.dofs(rotor)[1] for st in stations)
    bending = lambda q: q[1::rotor.number_dof] - np.interp(rotor.nodes_pos, [rotor.nodes_pos[0], rotor.nodes_pos[-1]],
                                                           [q[ja], q[jb]])
    return {
        "weight_N": float(-W[1::rotor.number_dof].sum()),
        "reactions_N": [float(f[1]) for f in f0],
        "journal_y_um": [float(q0[d] * 1e6) for d in (ja, jb)],
        "disk_y_um": [float(q0[rotor.number_dof * n + 1] * 1e6) for n in DISKS],
        "tangent_stiffness_N_per_m": [k.tolist() for k in kc],
        "linear_journal_y_um": [float(q_lin[d] * 1e6) for d in (ja, jb)],
        "linear_disk_y_um": [float(q_lin[rotor.number_dof * n + 1] * 1e6) for n in DISKS],
        "bending_disk_um": [float(bending(q0)[n] * 1e6) for n in DISKS],
        "linear_bending_disk_um": [float(bending(q_lin)[n] * 1e6) for n in DISKS],
        "increment_5pct_fmu_um": {"journals": [float(dy_fmu[0] * 1e6), float(dy_fmu[-1] * 1e6)],
                                  "disks": [float(dy_fmu[n] * 1e6) for n in DISKS]},
        "increment_5pct_linear_um": {"journals": [float(dy_lin[0] * 1e6), float(dy_lin[-1] * 1e6)],
                                     "disks": [float(dy_lin[n] * 1e6) for n in DISKS]},
        "equilibrium": (q0, f0, kc),
    }


# ---- critical speeds ---------------------------------------------------------------------------

def whirl_poles(z, dt, order=8):
    """ESPRIT on a complex whirl signal z = x + i y: signed frequencies (Hz; > 0 forward whirl),
    damping ratios and amplitudes of `order` damped exponentials."""
    N = len(z)
    L = N // 2
    X = np.lib.stride_tricks.sliding_window_view(z, L).T  # (L, N - L + 1)
    U = np.linalg.svd(X, full_matrices=False)[0][:, :order]
    lam = np.linalg.eigvals(np.linalg.lstsq(U[:-1], U[1:], rcond=None)[0])
    s = np.log(lam) / dt
    V = lam[None, :] ** np.arange(N)[:, None]
    amp = np.abs(np.linalg.lstsq(V, z, rcond=None)[0])
    return s.imag / (2 * np.pi), -s.real / np.abs(s), amp


def ring_down(rotor, stations, element, speed, duration, h=1 / rb.FS, impulse=0.02, equilibrium=None):
    """Free response of the coupled model at constant speed after a force impulse (N s) on the
    disks, x and y, in one step; small (a few um of whirl), as a linearisation is compared:
    returns (t, complex whirl of disk 1, run)."""
    dofs = [rotor.number_dof * n + k for n in DISKS for k in (0, 1)]

    def kick(t):
        F = np.zeros((len(t), rotor.ndof))
        F[1, dofs] = impulse / h * np.array([1.0, 1.0, 1.0, 1.0])
        return F

    run = rb.run_coupled(rotor, stations, element, duration, h, speed, force=kick, predictor=1,
                         record=("sensor.ay",), equilibrium=equilibrium)
    y = run.q - run.q0
    z = y[:, rotor.number_dof * DISKS[0]] + 1j * y[:, rotor.number_dof * DISKS[0] + 1]
    return run.t, z, run


def first_mode_frequencies(t, z, band=(5.0, 60.0), fs_out=512.0, order=6):
    """Forward and backward whirl frequency (Hz) of the strongest lightly damped poles in `band`
    (damping ratio below 0.2: ESPRIT's noise poles are heavily damped): the whirl signal
    band-limited, decimated, ESPRIT."""
    fs = 1 / (t[1] - t[0])
    sos = butter(6, band[1], btype="lowpass", fs=fs, output="sos")
    zf = sosfiltfilt(sos, z.real) + 1j * sosfiltfilt(sos, z.imag)
    step = int(round(fs / fs_out))
    zd = zf[step::step]  # the impulse sample left out
    f, zeta, amp = whirl_poles(zd - zd.mean(), step / fs, order)
    inband = (np.abs(f) > band[0]) & (np.abs(f) < band[1]) & (zeta > -0.01) & (zeta < 0.2)
    fwd = [(a, fr) for a, fr in zip(amp[inband], f[inband]) if fr > 0]
    bwd = [(a, fr) for a, fr in zip(amp[inband], f[inband]) if fr < 0]
    return max(fwd)[1], -max(bwd)[1]


def linear_modes(lin, speed, n=4):
    m = lin.run_modal(speed=speed, num_modes=12)
    return m.wd[:n] / (2 * np.pi), list(m.whirl_direction()[:n])


def critical_check(rotor, stations, element, duration=0.25, equilibrium=None):
    """First critical speeds: ROSS linear bearings (the FMU's tangent stiffness, housing, mass) by
    ROSS's run_critical_speed; the FMU model's whirl frequencies from a ring-down at that speed,
    and its critical speed by Campbell: Omega* = Omega_c + (w_FMU(Omega_c) - Omega_c)/(1 - dw/dOmega),
    the slope dw/dOmega from ROSS's Campbell diagram of the linear model."""
    if equilibrium is None:
        equilibrium = rb.static_equilibrium(rotor, stations, element, 2 * np.pi * 20)
    q0, f0, kc = equilibrium
    lin = rb.linear_reference(rotor, stations, kc)
    crit = lin.run_critical_speed(num_modes=12)
    wd = crit.wd()[:2] / (2 * np.pi)
    whirl = list(crit.whirl_direction)[:2]
    speed_hz = wd[whirl.index("Forward")] if "Forward" in whirl else wd.max()
    omega = 2 * np.pi * speed_hz
    lin_at, lin_whirl = linear_modes(lin, omega, 2)
    d = 0.02 * omega
    slope = (linear_modes(lin, omega + d, 2)[0] - linear_modes(lin, omega - d, 2)[0]) * 2 * np.pi / (2 * d)
    eq = rb.static_equilibrium(rotor, stations, element, omega)
    t, z, run = ring_down(rotor, stations, element, omega, duration, equilibrium=eq)
    f_fwd, f_bwd = first_mode_frequencies(t, z)
    i_fwd = lin_whirl.index("Forward") if "Forward" in lin_whirl else 1
    i_bwd = 1 - i_fwd
    s_fwd = slope[i_fwd]
    crit_fmu_fwd = speed_hz + (f_fwd - speed_hz) / (1 - s_fwd)
    return {
        "ross_linear_critical_hz": wd.tolist(), "ross_linear_whirl": whirl,
        "speed_hz": float(speed_hz),
        "ross_linear_at_speed_hz": {"forward": float(lin_at[i_fwd]), "backward": float(lin_at[i_bwd])},
        "fmu_at_speed_hz": {"forward": float(f_fwd), "backward": float(f_bwd)},
        "campbell_slope_forward": float(s_fwd),
        "fmu_forward_critical_hz": float(crit_fmu_fwd),
        "deviation_forward": float(crit_fmu_fwd / speed_hz - 1),
        "deviation_backward_at_speed": float(f_bwd / lin_at[i_bwd] - 1),
        "ring_down_cpu_s": run.cpu_s, "ring_down_s": duration,
        "max_disk_whirl_um": float(np.max(np.abs(z)) * 1e6),
    }


# ---- convergence -------------------------------------------------------------------------------

def convergence(rotor, stations, element, duration=0.1, speed_hz=20.0, steps=(4, 2, 1), ref=0.25, unbalance=5e-4,
                schemes=(("tangent", 2, True),)):
    """Relative RMS error of journal A's y (from equilibrium) and of bearing A's sensor.ay at
    h = s/51200 against the run at ref/51200 (tangent scheme with the momentum correction), on
    the common grid, the first 10 ms (the unbalance's start) left out. ``schemes``: (scheme,
    predictor, momentum) triples; a run whose FMU step fails (deflection limit: the coupling went
    unstable) is reported as such."""
    omega = 2 * np.pi * speed_hz
    eq = rb.static_equilibrium(rotor, stations, element, omega)

    def load(t):
        return rotor.unbalance_force_over_time([DISKS[0]], [unbalance], [0.0], omega, t).T

    def run(s, scheme, predictor, momentum):
        try:
            return rb.run_coupled(rotor, stations, element, duration, s / rb.FS, omega, force=load,
                                  predictor=predictor, equilibrium=eq, scheme=scheme, momentum=momentum)
        except Exception as e:  # fmpy raises on the failed fmi2DoStep
            return str(e)

    r = run(ref, "tangent", 2, True)
    dof = stations[0].dofs(rotor)[1]
    rows, runs = [], {"ref": r}
    for scheme, predictor, momentum in schemes:
        for s in steps:
            out = run(s, scheme, predictor, momentum)
            runs[scheme, predictor, momentum, s] = out
            row = {"scheme": scheme, "predictor": predictor, "momentum": momentum, "h_times_51200": s}
            if isinstance(out, str):
                rows.append({**row, "failed": out})
                continue
            k = int(round(s / ref))
            keep = out.t >= 0.01
            ref_y = (r.q[::k, dof] - r.q0[dof])[: len(out.t)][keep]
            ref_a = r.bearings["outputs"][0]["sensor.ay"][::k][: len(out.t)][keep]
            y = (out.q[:, dof] - out.q0[dof])[keep]
            a = out.bearings["outputs"][0]["sensor.ay"][keep]
            rows.append({**row, "journal_y": rb.rel_rms(y, ref_y), "sensor_ay": rb.rel_rms(a, ref_a),
                         "cpu_per_sim_s": out.cpu_s / duration, "wall_per_sim_s": out.wall_s / duration})
    return rows, runs


# ---- run-up ------------------------------------------------------------------------------------

def run_up(rotor, stations, element, f0=10.0, f1=30.0, duration=1.0, unbalance=5e-4, h=1 / rb.FS):
    """Linear speed ramp f0 -> f1 Hz over the run: ROSS gets the speed per step (gyroscopic and
    Ksdt terms), the FMUs their shaft.speed; the unbalance by ROSS's unbalance_force_over_time.
    The same run-up of ROSS's linear reference (Rotor.run_time_response, Newmark) for comparison:
    returns (coupled run, speed(t), linear displacements from equilibrium)."""
    speed = lambda t: 2 * np.pi * (f0 + (f1 - f0) * t / duration)

    def load(t):
        return rotor.unbalance_force_over_time([DISKS[0]], [unbalance], [0.0], speed(t), t).T

    run = rb.run_coupled(rotor, stations, element, duration, h, speed, force=load,
                         record=("sensor.ay", "freq.bpfo", "outer.y"))
    _, _, kc = rb.static_equilibrium(rotor, stations, element, speed(0.0))
    lin = rb.linear_reference(rotor, stations, kc)
    F = np.zeros((len(run.t), lin.ndof))
    F[:, : rotor.ndof] = load(run.t)
    y_lin = lin.run_time_response(speed(run.t), F, run.t, method="newmark", tol=1e-9).yout[:, : rotor.ndof]
    return run, speed, y_lin


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", choices=["static", "critical", "convergence", "runup", "all"])
    ap.add_argument("--out-dir", default="ross_results")
    ap.add_argument("--fmu-dir", default=str(rb.FMU_DIR))
    ap.add_argument("--duration", type=float, help="override the study's simulated time")
    args = ap.parse_args(argv)
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rotor, stations, element = example_setup(args.fmu_dir)
    results = {}
    if args.study in ("static", "all"):
        s = static_check(rotor, stations, element, 2 * np.pi * 20)
        s.pop("equilibrium")
        results["static"] = s
        print(json.dumps(s, indent=1))
    if args.study in ("critical", "all"):
        c = critical_check(rotor, stations, element, **({"duration": args.duration} if args.duration else {}))
        results["critical"] = c
        print(json.dumps(c, indent=1))
    if args.study in ("convergence", "all"):
        rows, _ = convergence(rotor, example_stations(slip=0.0), element,
                              schemes=tuple((sc, p, m) for m in (True, False) for sc in ("tangent", "add_to_RHS")
                                            for p in (2, 1)),
                              **({"duration": args.duration} if args.duration else {}))
        results["convergence"] = rows
        for row in rows:
            print(row)
    if args.study in ("runup", "all"):
        import runup_plot

        run, speed, y_lin = run_up(rotor, stations, element, **({"duration": args.duration} if args.duration else {}))
        results["runup"] = runup_plot.analyse(run, rotor, stations, speed, out, y_linear=y_lin)
        print(json.dumps(results["runup"], indent=1))
    (out / f"results_{args.study}.json").write_text(json.dumps(results, indent=1))
    element.close()


if __name__ == "__main__":
    main()
