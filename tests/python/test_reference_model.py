"""Tests of the Python reference model (the oracle) against docs/model.md's reference numbers.

They check the oracle itself, not the Rust code. Kept short (simulations of 0.1-0.2 s, shared
through reference_model.cached_run with test_against_reference.py).
"""
import math

import numpy as np
import pytest

import reference_model as rm


def rel(a, b):
    return abs(a - b) / abs(b)


# ---------------------------------------------------------------------------- static parts
def test_hertz_constants_exact_elliptic_integrals():
    Ki, Ko, K = rm.hertz_constants(rm.Params())
    assert rel(Ki, 2.420e10) < 1e-3
    assert rel(Ko, 9.988e9) < 1e-3
    assert rel(K, 5.154e9) < 1e-3
    # deep-groove outer race f_o = 0.53 (docs/model.md §3)
    assert rel(rm.hertz_constants(rm.Params(outer_raceway="groove"))[2], 8.23e9) < 2e-3
    # Hamrock-Brewe approximations agree within ~2 %
    Ki_hb, Ko_hb, K_hb = rm.hertz_constants(rm.Params(), method="hamrock_brewe")
    assert rel(Ki_hb, Ki) < 0.02 and rel(K_hb, K) < 0.02


def test_chapter_steel_formula_in_mm():
    # K_k = 2.15e5 Σρ^-1/2 δ*^-3/2 in N/mm^1.5 (Σρ in 1/mm) is the steel special case:
    # for the circular outer contact δ* = 1 (κ = 1, ℰ = 𝓕 = π/2).
    p = rm.Params()
    Rb, Rs = p.ball_diameter / 2, (p.pitch_diameter + p.ball_diameter) / 2
    sum_rho_mm = (2 / Rb - 2 / Rs) / 1000.0
    Ko_chapter = 2.15e5 * sum_rho_mm ** -0.5 * 1000 ** 1.5
    assert rel(rm.hertz_constants(p)[1], Ko_chapter) < 0.01


def test_characteristic_frequencies():
    f = rm.frequencies(rm.Params())
    assert abs(f["ftf"] - 9.916) < 1e-3
    assert abs(f["bpfo"] - 118.99) < 1e-2
    assert abs(f["bpfi"] - 181.01) < 1e-2
    assert abs(f["bsf"] - 57.88) < 1e-2


def test_static_equilibrium_ball_at_load_zone_centre():
    m = rm.RollingBearing(rm.Params())
    y0, info = m.static_equilibrium(0.0)
    assert info["residual"] < 1e-18
    assert rel(info["Q"].max(), 18.05) < 0.02
    assert rel(info["delta"].max(), 2.31e-6) < 0.03
    assert abs(info["fraction_through_bearing"] - 0.993) < 0.0005
    # at rest: resonator on the housing, zero velocities
    assert y0[4] == y0[2] and y0[5] == y0[3] and not y0[6:].any()


def test_static_equilibrium_two_balls_straddling():
    m = rm.RollingBearing(rm.Params(phi0=math.pi / 12))
    _, info = m.static_equilibrium(0.0)
    assert rel(info["Q"].max(), 17.18) < 0.01


def test_linearised_modes():
    m = rm.RollingBearing(rm.Params())
    f = m.linear_modes()
    for got, want in zip(f, (535, 698, 2012, 2064, 15133, 15139)):
        assert rel(got, want) < 0.005, (got, want)
    fd = m.linear_modes(damped=True)
    for got, want in zip(fd[[0, 1, 2, 4]], (530, 695, 2010, 15110)):
        assert rel(got, want) < 0.005, (got, want)


def test_spall_geometry_depth_limit():
    # every Table 3.2 spall is deeper than the ball can drop: C_d is the geometric limit
    for case in ("OR1", "OR2", "OR3", "IR1", "IR2", "IR3", "BALL"):
        p = rm.case_params(case)
        g = rm.fault_geometry(p)
        felt = max(g.depth, g.depth_in, g.depth_out)
        assert 0 < felt < p.fault_depth
    g = rm.fault_geometry(rm.case_params("BALL"))
    assert g.depth_out < g.depth_in  # the outer (concave) race feels less than the inner one
    with pytest.raises(ValueError):
        rm.fault_geometry(rm.case_params("OR1", fault_width=8e-3))


@pytest.mark.parametrize("case,ms", [("OR1", 0.386), ("OR2", 0.579), ("OR3", 0.772),
                                     ("IR1", 0.386), ("IR3", 0.772)])
def test_entry_exit_interval_exact(case, ms):
    fm = rm.FaultModel(rm.case_params(case))
    bp = fm.breakpoints(0.0, 0.1)
    p = rm.case_params(case)
    wc, _ = rm.kinematics(p)
    expect = p.fault_width / ((p.pitch_diameter + p.ball_diameter) / 2 * wc)
    assert abs(expect * 1e3 - ms) < 5e-4
    # breakpoints alternate entry / exit: the short gaps are the windows
    gaps = np.diff(bp)
    short = gaps[gaps < 2e-3]
    assert len(short) >= 3
    np.testing.assert_allclose(short, expect, rtol=1e-9)


# ---------------------------------------------------------------------------- dynamics
@pytest.mark.parametrize("case,duration,ms", [("OR1", 0.15, 0.386), ("OR2", 0.1, 0.579),
                                              ("OR3", 0.2, 0.772), ("IR1", 0.13, 0.386),
                                              ("IR3", 0.2, 0.772)])
def test_entry_exit_interval_from_sensor_bursts(case, duration, ms):
    t, out, _ = rm.cached_run(case, duration)
    gaps = rm.burst_intervals(t, out["sensor.ay"])
    assert len(gaps) >= 4
    # burst peaks resolved to well under a sample (19.5 µs)
    assert abs(np.median(gaps) * 1e3 - ms) < 0.01, np.median(gaps) * 1e3


# docs/model.md's references are RMS after 50 ms (over 1 s, we assume); here over the window given, to
# stay fast (docs/reference-model.md has the 1 s values). Outer-race cases are stationary per ball
# pass; inner-race cases need whole shaft turns (40 ms): [0.05, 0.13) = 2 turns for IR1 and
# [0.05, 0.17) = 3 turns for IR3. Measured: OR1 3.838, OR3 6.690, IR1 1.891 (-2.0 %),
# IR3 3.314, healthy 5.08e-5 (-2.2 %).
@pytest.mark.parametrize("case,duration,t_to,want,tol", [
    ("OR1", 0.15, None, 3.84, 0.015),
    ("OR3", 0.2, None, 6.65, 0.015),
    ("IR1", 0.13, 0.13, 1.93, 0.03),
    ("IR3", 0.2, 0.17, 3.30, 0.03),
])
def test_sensor_rms_fault_cases(case, duration, t_to, want, tol):
    t, out, _ = rm.cached_run(case, duration)
    r = rm.sensor_rms(t, out["sensor.ay"], 0.05, t_to)
    assert rel(r, want) < tol, r


def test_sensor_rms_healthy():
    t, out, _ = rm.cached_run("healthy", 0.2)
    r = rm.sensor_rms(t, out["sensor.ay"], 0.05)
    assert rel(r, 5.2e-5) < 0.05, r  # reference 5.2e-5 m/s²; ours 5.06e-5 over [0.05, 1]


def test_dynamic_start_is_at_rest_in_equilibrium():
    # healthy: no spall, so the start must be quiet; the first samples hardly move
    t, out, _ = rm.cached_run("healthy", 0.2)
    assert abs(out["sensor.ay"][0]) < 1e-9
    assert abs(out["contact.fy"][0] - 0.993 * 50) < 0.05


def test_drivers_and_tolerances_agree():
    # the oracle's own error: step-to-sample stepper vs solve_ivp dense output, and 100x tighter
    # tolerances (OR1, 0.065 s; judged after 50 ms like the comparisons)
    t, base, _ = rm.cached_run("OR1", 0.065)
    _, ivp, _ = rm.cached_run("OR1", 0.065, sim_driver="solve_ivp")
    _, tight, _ = rm.cached_run("OR1", 0.065, sim_rtol=1e-11, sim_atol_pos=1e-17, sim_atol_vel=1e-13)
    s = t >= 0.05
    ref = base["sensor.ay"][s]
    for other in (ivp, tight):
        d = other["sensor.ay"][s] - ref
        assert np.sqrt(np.mean(d ** 2)) / np.sqrt(np.mean(ref ** 2)) < 1e-5


def test_ball_path_profile_is_continuous_and_runs():
    p = rm.case_params("OR3", fault_profile="ball_path")
    fm = rm.FaultModel(p)
    bp = fm.breakpoints(0.0, 0.02)
    t_in = bp[1]  # an entry edge (bp[0] is ball 4 leaving the spall it starts in)
    for t_edge in (t_in, bp[2]):
        before = fm.depth_function(*fm.state(t_edge - 1e-6))[0](t_edge)
        after = fm.depth_function(*fm.state(t_edge + 1e-6))[0](t_edge)
        np.testing.assert_allclose(before, after, atol=1e-18)
    mid = 0.5 * (bp[1] + bp[2])
    d = fm.depth_function(*fm.state(mid))[0](mid)
    # in the middle u = W/2: the parabolic ball-path depth, just under the exact sagitta difference
    x = p.fault_width / 2
    assert abs(d.max() - 0.5 * x * x * fm.g.curv_out) < 1e-15
    assert 0.99 * fm.g.depth < d.max() <= fm.g.depth
    t, out, _ = rm.cached_run("OR3", 0.03, fault_profile="ball_path")
    assert np.isfinite(out["sensor.ay"]).all()


def test_command_line_writes_interface_columns(tmp_path):
    f = tmp_path / "ref.csv"
    rm.main(["--case", "BALL", "--duration", "0.002", "--out", str(f)])
    header = f.read_text().splitlines()[0].split(",")
    assert header[:3] == ["time", "sensor.ay", "sensor.ax"]
    for name in ("inner.x", "inner.y", "outer.x", "outer.y", "resonator.x", "resonator.y",
                 "contact.fx", "contact.fy"):
        assert name in header
    data = np.loadtxt(f, delimiter=",", skiprows=1)
    assert data.shape == (int(0.002 * 51200) + 1, len(header))
    np.testing.assert_allclose(np.diff(data[:, 0]), 1 / 51200, rtol=1e-9)


@pytest.mark.parametrize("case", ["healthy", "OR3", "IR3", "BALL"])
def test_initial_state_is_an_equilibrium_with_the_fault(case):
    m = rm.RollingBearing(rm.case_params(case))
    y0, info = m.static_equilibrium(0.0)
    fn, varying = m.fault.depth_function(*m.fault.state(1e-9))
    fn.varying = varying
    acc = m.make_rhs(fn)(0.0, y0)
    assert np.abs(acc).max() < 1e-9  # m/s², against gravity-free loads of ~50 N / 1 kg
    if case in ("OR3", "IR3"):
        # ball 4 (at pi/2) sits in the spall and carries nothing; balls 3 and 5 take it up
        assert info["Q"][3] == 0 and info["Q"][2] > 20


@pytest.mark.parametrize("case,line", [("OR3", "bpfo"), ("IR3", "bpfi")])
def test_envelope_spectrum_line(case, line):
    # docs/model.md §6: the fault shows in the envelope of the resonance band
    from scipy.signal import butter, hilbert, sosfiltfilt
    t, out, _ = rm.cached_run(case, 0.2)
    y = out["sensor.ay"][t >= 0.05]
    sos = butter(4, [8000, 22000], btype="band", fs=51200, output="sos")
    e = np.abs(hilbert(sosfiltfilt(sos, y)))
    e -= e.mean()
    n = 8 * len(e)  # zero-padded: 0.15 s of data
    A = np.abs(np.fft.rfft(e * np.hanning(len(e)), n))
    f = np.fft.rfftfreq(n, 1 / 51200)
    s = (f > 50) & (f < 300)
    peak = f[s][np.argmax(A[s])]
    want = rm.frequencies(rm.case_params(case))[line]
    assert abs(peak - want) < 3.0, peak
